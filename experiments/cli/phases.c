/* `horse phases`: the data of the paper's Figs. 2-5. Limb angles, relative
 * to vertical and to the trunk, over the four intervals of a stride in
 * percent, averaged over consecutive clean cycles, and the onset of
 * retraction of the limb each figure is about. */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "interrupt.h"
#include "commands.h"
#include "options.h"
#include "out_file.h"
#include "reference.h"
#include "run_record.h"
#include "stability.h"

#define PCT_MIN (-25)
#define PCT_MAX 125
#define N_PCT (PCT_MAX - PCT_MIN + 1)
#define DEG (180.0 / 3.14159265358979323846)


/* ------------------------------------------------------------ options */

typedef struct phases_args {
    const char *gait, *out;
    const char *sets[CLI_MAX_SETS];
    int n_sets;
    int cycles, min_cycles;
    double transient, rate, t_end;
    int help;
} phases_args;

#define ARG(field) offsetof(phases_args, field)

static const opt phases_opts[] = {
    { "--out", OPT_STRING, ARG(out), 0, 0, 0, "DIR", "a directory", NULL,
      "output directory (created if missing)" },
    { "--cycles", OPT_INTEGER, ARG(cycles), 1, STABILITY_MAX_CYCLES, 0, "N", "a whole number", NULL,
      "cycles after the transient to choose from (default " CLI_STR(STABILITY_CYCLES) ")" },
    { "--min-cycles", OPT_INTEGER, ARG(min_cycles), 1, STRIDE_MAX - 2, 0, "M", "a whole number",
      NULL, "fewest consecutive clean cycles accepted (default 3)" },
    { "--transient", OPT_NUMBER, ARG(transient), 0, 1e5, 0, "S", "a time", "s",
      "skip cycles starting before S seconds (default " CLI_STR(STABILITY_TRANSIENT_S) ")" },
    { "--rate", OPT_NUMBER, ARG(rate), 100, 1e5, 0, "HZ", "a rate", "Hz",
      "samples per second of the run (default 2000)" },
    { "--time", OPT_NUMBER, ARG(t_end), 1e-3, 1e5, 0, "S", "a time", "s",
      "longest run (default " STABILITY_RUN_LENGTH_TEXT ")" },
    { "--set", OPT_SET, 0, 0, 0, 0, "S.K=V", NULL, NULL,
      "override one gait-file key (repeatable)" },
    { "--help", OPT_HELP, ARG(help), 0, 0, 0, NULL, NULL, NULL, "this text" },
};

static void phases_synopsis(FILE *f)
{
    fprintf(f,
            "usage: horse phases GAIT.ini --out DIR [--cycles N] [--min-cycles M]\n"
            "                    [--transient S] [--rate HZ] [--time S]\n"
            "                    [--set section.key=value]...\n"
            "\n"
            "The data of the paper's Figs. 2-5. Runs the gait, takes the N cycles (hind1\n"
            "touchdown to the next) that start after the transient, and within them the\n"
            "longest run of consecutive clean cycles (each limb lands once, from\n"
            "retraction, in gallop order). For each cycle it resamples every limb's angle,\n"
            "relative to vertical (as the paper plots it) and relative to its trunk\n"
            "segment (what the controller senses), onto percent of four intervals:\n"
            "  fig2 aerial      aerial time: last foot off (0 %%) to hind1 touchdown (100 %%)\n"
            "  fig3 hind        hind1 touchdown to hind2 touchdown\n"
            "  fig4 hind_fore   hind1 touchdown to fore1 touchdown\n"
            "  fig5 fore        fore1 touchdown to fore2 touchdown\n"
            "from %d %% to %d %% in steps of 1 %%, and writes the mean and standard deviation\n"
            "over the cycles. The onset of retraction of the figure's limb (hind1, hind2,\n"
            "fore1, fore2) is given twice, in %% of the interval: when the controller starts\n"
            "retracting it, and the kinematic onset, as a film of a horse shows it: the\n"
            "start of its final swing back before it lands, i.e. going back from its\n"
            "touchdown, the earliest instant from which its angle to vertical decreases at\n"
            "10 %% or more of the fastest rate in the window (from -100 %% of the interval).\n"
            "The horse's onsets (paper, Figs. 2-5: about 80, 60, 70, 70 %%) are written\n"
            "beside them.\n"
            "\n",
            PCT_MIN, PCT_MAX);
}

static const opt_command phases_command = {
    "phases", NULL,
    "\n"
    "Files in DIR (CSV, '#' comment lines first, then a header row; each is\n"
    "written to a temporary file and renamed when complete):\n"
    "  phases_aerial.csv, phases_hind.csv, phases_hind_fore.csv, phases_fore.csv:\n"
    "    percent, then for L in hind1 hind2 fore1 fore2: L_vertical_mean_deg,\n"
    "    L_vertical_sd_deg, L_trunk_mean_deg, L_trunk_sd_deg (deg; + foot forward)\n"
    "  onsets.csv: one row per figure: figure, interval, limb, n_cycles,\n"
    "    interval_mean_s, interval_sd_s, onset_mean_pct, onset_sd_pct,\n"
    "    kinematic_onset_mean_pct, kinematic_onset_sd_pct, partner,\n"
    "    partner_vertical_at_onset_mean_deg, partner_vertical_at_onset_sd_deg,\n"
    "    horse_onset_pct\n"
    "  phases_cycles.csv: the cycles used, with their event times (s)\n"
    "\n"
    "exit status: 0 done, 2 bad input, 3 the horse fell before M consecutive clean\n"
    "cycles, 4 fewer than M consecutive clean cycles, 1 other failure, 130\n"
    "interrupted.\n",
    phases_synopsis, NULL,
    phases_opts, sizeof phases_opts / sizeof phases_opts[0],
    ARG(gait), 1, "gait file", ARG(sets), ARG(n_sets), 0,
};

void usage_phases(FILE *f)
{
    opt_usage(&phases_command, f);
}

static int parse_args(int argc, char **argv, phases_args *a)
{
    memset(a, 0, sizeof *a);
    a->cycles = STABILITY_CYCLES;
    a->min_cycles = 3;
    a->transient = STABILITY_TRANSIENT_S;
    a->rate = 2000.0;
    int n_gaits;
    int rc = opt_parse(&phases_command, a, argc, argv, &n_gaits);
    if (rc)
        return rc;
    if (a->help)
        return HORSE_EXIT_OK;
    if (!a->gait)
        return opt_bad_usage(&phases_command, "%s", "no gait file given");
    if (!a->out)
        return opt_bad_usage(&phases_command, "%s", "--out DIR is required");
    if (a->min_cycles > a->cycles)
        return opt_bad_usage(&phases_command, "%s", "--min-cycles is larger than --cycles");
    if (a->t_end == 0)
        a->t_end = stability_run_length(a->transient, a->cycles);
    return HORSE_EXIT_OK;
}

/* ------------------------------------------------------------ intervals */

enum { IV_AERIAL, IV_HIND, IV_HIND_FORE, IV_FORE, N_IV };

typedef struct interval_def {
    const char *figure, *name, *file;
    const char *from, *to;      /* events bounding the interval (0 % and 100 %) */
    int limb;                   /* the limb whose retraction onset the figure is about */
    int partner;                /* the limb whose angle triggers it, or -1 */
} interval_def;

static const interval_def intervals[N_IV] = {
    { "fig2", "aerial", "phases_aerial.csv", "last foot off", "hind1 touchdown", LIMB_HIND1, -1 },
    { "fig3", "hind", "phases_hind.csv", "hind1 touchdown", "hind2 touchdown", LIMB_HIND2,
      LIMB_HIND1 },
    { "fig4", "hind_fore", "phases_hind_fore.csv", "hind1 touchdown", "fore1 touchdown",
      LIMB_FORE1, -1 },
    { "fig5", "fore", "phases_fore.csv", "fore1 touchdown", "fore2 touchdown", LIMB_FORE2,
      LIMB_FORE1 },
};

static const char *const limb_name[LIMB_COUNT] = { "hind1", "hind2", "fore1", "fore2" };

typedef struct cycle_times {
    double aerial_start;                /* s, NAN if no aerial phase before the cycle */
    double td[LIMB_COUNT];              /* s, first touchdown of each limb */
    double retract[LIMB_COUNT];         /* s, the retraction start that led to it */
} cycle_times;

static void cycle_events(const run_record *rec, int k, cycle_times *c)
{
    const stride_record *r = &rec->log->strides[k];
    c->aerial_start = run_record_aerial_start(rec, r->t_start);
    for (int i = 0; i < LIMB_COUNT; i++) {
        c->td[i] = r->t_start + r->touchdown_time[i];
        c->retract[i] = r->from_retraction[i] ? r->t_start + r->retract_time[i] : NAN;
    }
}

static void bounds(const cycle_times *c, int iv, double *a, double *b)
{
    switch (iv) {
    case IV_AERIAL:
        *a = c->aerial_start;
        *b = c->td[LIMB_HIND1];
        break;
    case IV_HIND:
        *a = c->td[LIMB_HIND1];
        *b = c->td[LIMB_HIND2];
        break;
    case IV_HIND_FORE:
        *a = c->td[LIMB_HIND1];
        *b = c->td[LIMB_FORE1];
        break;
    default:
        *a = c->td[LIMB_FORE1];
        *b = c->td[LIMB_FORE2];
        break;
    }
    if (!(*b > *a))
        *a = *b = NAN;
}

static double get_vertical(const horse_sample *s, int limb)
{
    return s->angle_vertical[limb];
}

static double get_trunk(const horse_sample *s, int limb)
{
    return s->angle[limb];
}

/* The kinematic onset of retraction, as a film shows it: the start of the
 * limb's final swing back before it lands at t1. With r the rate at which its
 * angle to vertical decreases and r_max the largest r in [t0, t1], going back
 * from t1 (over any samples with r below the threshold just before the
 * touchdown) the earliest instant from which r stays at or above
 * KINEMATIC_FRACTION of r_max. NAN if r_max <= 0. */
#define KINEMATIC_FRACTION 0.1
static double kinematic_onset(const run_record *r, int limb, double t0, double t1)
{
    size_t lo = run_record_sample_at(r, t0), hi = run_record_sample_at(r, t1);
    if (lo < 1)
        lo = 1;
    if (hi + 1 >= r->n_samples)
        hi = r->n_samples >= 2 ? r->n_samples - 2 : 0;
    if (hi <= lo)
        return NAN;
    const horse_sample *s = r->samples;
#define RATE(k) (-(s[(k) + 1].angle_vertical[limb] - s[(k) - 1].angle_vertical[limb]) / \
                 (s[(k) + 1].t - s[(k) - 1].t))
    double r_max = 0;
    for (size_t k = lo; k <= hi; k++)
        r_max = fmax(r_max, RATE(k));
    if (!(r_max > 0))
        return NAN;
    double thr = KINEMATIC_FRACTION * r_max;
    size_t k = hi;
    while (k > lo && RATE(k) < thr)
        k--;
    while (k > lo && RATE(k - 1) >= thr)
        k--;
#undef RATE
    return s[k].t;
}

/* Running mean and standard deviation (Welford). */
typedef struct stat_acc {
    int n;
    double mean, m2;
} stat_acc;

static void acc_add(stat_acc *s, double x)
{
    if (!isfinite(x))
        return;
    s->n++;
    double d = x - s->mean;
    s->mean += d / s->n;
    s->m2 += d * (x - s->mean);
}

static double acc_mean(const stat_acc *s)
{
    return s->n > 0 ? s->mean : NAN;
}

static double acc_sd(const stat_acc *s)
{
    return s->n > 1 ? sqrt(s->m2 / (s->n - 1)) : NAN;
}

static void print_number(FILE *f, double v)
{
    if (isfinite(v))
        fprintf(f, "%.6g", v);
    else
        fputs("nan", f);
}

/* ---------------------------------------------------------------- run */

typedef struct stop_ctx {
    double transient;
    int cycles;
} stop_ctx;

static int enough(const run_record *r, void *user)
{
    const stop_ctx *x = user;
    int first = run_record_first_stride(r, x->transient);
    return (first >= 0 && r->log->count - first >= x->cycles) || r->log->count >= STRIDE_MAX;
}

/* The longest run of consecutive clean strides in [first, first + n). */
static void longest_clean(const stride_log *log, int first, int n, int *start, int *len)
{
    *start = first;
    *len = 0;
    int run = 0;
    for (int k = first; k < first + n; k++) {
        run = log->strides[k].clean ? run + 1 : 0;
        if (run > *len) {
            *len = run;
            *start = k - run + 1;
        }
    }
}

typedef struct phase_data {
    stat_acc angle[N_IV][N_PCT][LIMB_COUNT][2];     /* [.][.][.][0 vertical, 1 trunk], deg */
    stat_acc duration[N_IV];
    stat_acc onset[N_IV], kinematic[N_IV], partner_angle[N_IV];
} phase_data;

static void analyse_cycle(const run_record *rec, const cycle_times *c, phase_data *d)
{
    for (int iv = 0; iv < N_IV; iv++) {
        double a, b;
        bounds(c, iv, &a, &b);
        if (!isfinite(a))
            continue;
        double len = b - a;
        acc_add(&d->duration[iv], len);
        for (int p = 0; p < N_PCT; p++) {
            double t = a + 0.01 * (PCT_MIN + p) * len;
            for (int i = 0; i < LIMB_COUNT; i++) {
                acc_add(&d->angle[iv][p][i][0], DEG * run_record_interp(rec, t, get_vertical, i));
                acc_add(&d->angle[iv][p][i][1], DEG * run_record_interp(rec, t, get_trunk, i));
            }
        }
        const interval_def *def = &intervals[iv];
        double t_on = c->retract[def->limb];
        acc_add(&d->onset[iv], 100.0 * (t_on - a) / len);
        acc_add(&d->kinematic[iv],
                100.0 * (kinematic_onset(rec, def->limb, a - len, b) - a) / len);
        if (def->partner >= 0 && isfinite(t_on))
            acc_add(&d->partner_angle[iv],
                    DEG * run_record_interp(rec, t_on, get_vertical, def->partner));
    }
}

static int write_interval(const char *dir, int iv, const phase_data *d, const char *head,
                          int argc, char **argv, char *err, size_t errlen)
{
    const interval_def *def = &intervals[iv];
    out_file o;
    if (out_file_open(&o, dir, def->file, err, errlen) != 0)
        return -1;
    out_provenance(o.f, argc, argv, head);
    fprintf(o.f,
            "# %s: limb angles against percent of the interval from %s (0 %%) to %s (100 %%);\n"
            "# %d cycles with this interval, its duration %.4f +- %.4f s (mean +- sd).\n"
            "# Angles in degrees, + foot forward: L_vertical to vertical (the paper's figures),\n"
            "# L_trunk to the perpendicular of the limb's trunk segment (what the controller senses).\n",
            def->figure, def->from, def->to, d->duration[iv].n, acc_mean(&d->duration[iv]),
            acc_sd(&d->duration[iv]));
    fputs("percent", o.f);
    for (int i = 0; i < LIMB_COUNT; i++)
        fprintf(o.f, ",%s_vertical_mean_deg,%s_vertical_sd_deg,%s_trunk_mean_deg,%s_trunk_sd_deg",
                limb_name[i], limb_name[i], limb_name[i], limb_name[i]);
    fputc('\n', o.f);
    for (int p = 0; p < N_PCT; p++) {
        fprintf(o.f, "%d", PCT_MIN + p);
        for (int i = 0; i < LIMB_COUNT; i++)
            for (int j = 0; j < 2; j++) {
                fputc(',', o.f);
                print_number(o.f, acc_mean(&d->angle[iv][p][i][j]));
                fputc(',', o.f);
                print_number(o.f, acc_sd(&d->angle[iv][p][i][j]));
            }
        fputc('\n', o.f);
    }
    return out_file_commit(&o, err, errlen);
}

static int write_onsets(const char *dir, const phase_data *d, const char *head, int argc,
                        char **argv, char *err, size_t errlen)
{
    out_file o;
    if (out_file_open(&o, dir, "onsets.csv", err, errlen) != 0)
        return -1;
    out_provenance(o.f, argc, argv, head);
    fputs("# Onset of retraction of each figure's limb, in % of the figure's interval.\n"
          "# onset: the controller starts retracting the limb (its clock or trigger fires);\n"
          "# kinematic_onset: start of the limb's final swing back before its touchdown at 100 %:\n"
          "# the earliest instant from which its angle to vertical falls at >= 10 % of the\n"
          "# fastest rate in [-100 %, 100 %];\n"
          "# partner_vertical_at_onset: angle to vertical of the limb whose perpendicularity to\n"
          "# the trunk triggers the retraction (hind1 for hind2, fore1 for fore2), deg.\n"
          "# horse_onset_pct: the galloping horse, about 80, 60, 70, 70 % [paper] (Figs. 2-5,\n"
          "# Herr & McMahon 2001; paper/sources.md).\n",
          o.f);
    fputs("figure,interval,limb,n_cycles,interval_mean_s,interval_sd_s,onset_mean_pct,"
          "onset_sd_pct,kinematic_onset_mean_pct,kinematic_onset_sd_pct,partner,"
          "partner_vertical_at_onset_mean_deg,partner_vertical_at_onset_sd_deg,horse_onset_pct\n",
          o.f);
    for (int iv = 0; iv < N_IV; iv++) {
        const interval_def *def = &intervals[iv];
        fprintf(o.f, "%s,%s,%s,%d", def->figure, def->name, limb_name[def->limb],
                d->duration[iv].n);
        double v[6] = { acc_mean(&d->duration[iv]), acc_sd(&d->duration[iv]),
                        acc_mean(&d->onset[iv]),    acc_sd(&d->onset[iv]),
                        acc_mean(&d->kinematic[iv]), acc_sd(&d->kinematic[iv]) };
        for (int j = 0; j < 6; j++) {
            fputc(',', o.f);
            print_number(o.f, v[j]);
        }
        fprintf(o.f, ",%s,", def->partner >= 0 ? limb_name[def->partner] : "none");
        print_number(o.f, acc_mean(&d->partner_angle[iv]));
        fputc(',', o.f);
        print_number(o.f, acc_sd(&d->partner_angle[iv]));
        fprintf(o.f, ",%g\n", ref_onset_percent[iv]);
    }
    return out_file_commit(&o, err, errlen);
}

static int write_cycles(const char *dir, const run_record *rec, int start, int len,
                        const char *head, int argc, char **argv, char *err, size_t errlen)
{
    out_file o;
    if (out_file_open(&o, dir, "phases_cycles.csv", err, errlen) != 0)
        return -1;
    out_provenance(o.f, argc, argv, head);
    fputs("# The cycles averaged: index among all strides of the run, and absolute event\n"
          "# times (s): aerial start before the cycle, touchdowns, retraction starts.\n",
          o.f);
    fputs("stride,t_start_s,duration_s,aerial_start_s", o.f);
    for (int i = 0; i < LIMB_COUNT; i++)
        fprintf(o.f, ",%s_touchdown_s", limb_name[i]);
    for (int i = 0; i < LIMB_COUNT; i++)
        fprintf(o.f, ",%s_retract_s", limb_name[i]);
    fputc('\n', o.f);
    for (int k = start; k < start + len; k++) {
        cycle_times c;
        cycle_events(rec, k, &c);
        const stride_record *r = &rec->log->strides[k];
        fprintf(o.f, "%d,%.6f,%.6f,", k, r->t_start, r->duration);
        print_number(o.f, c.aerial_start);
        for (int i = 0; i < LIMB_COUNT; i++) {
            fputc(',', o.f);
            print_number(o.f, c.td[i]);
        }
        for (int i = 0; i < LIMB_COUNT; i++) {
            fputc(',', o.f);
            print_number(o.f, c.retract[i]);
        }
        fputc('\n', o.f);
    }
    return out_file_commit(&o, err, errlen);
}

int cmd_phases(int argc, char **argv)
{
    phases_args a;
    int rc = parse_args(argc, argv, &a);
    if (rc != HORSE_EXIT_OK || a.help) {
        if (a.help)
            usage_phases(stdout);
        return rc;
    }
    horse_config cfg;
    rc = cli_load_config("phases", a.gait, a.sets, a.n_sets, 1.0 / a.rate, &cfg);
    if (rc)
        return rc;
    char err[1024];
    if (out_mkdir(a.out, err, sizeof err) != 0) {
        fprintf(stderr, "horse phases: %s\n", err);
        return HORSE_EXIT_FAILURE;
    }

    interrupt_install();
    run_record rec;
    if (run_record_init(&rec, 1) != 0) {
        fprintf(stderr, "horse phases: out of memory\n");
        return HORSE_EXIT_FAILURE;
    }
    stop_ctx sc = { a.transient, a.cycles };
    rec.stop = enough;
    rec.stop_user = &sc;
    rc = run_record_run(&rec, &cfg, a.t_end, err, sizeof err);
    if (rc) {
        if (rc == HORSE_EXIT_FAILURE)
            fprintf(stderr, "horse phases: %s: %s\n", a.gait, err);
        else
            fprintf(stderr, "horse phases: interrupted\n");
        run_record_free(&rec);
        return rc;
    }

    int first = run_record_first_stride(&rec, a.transient);
    int n = first < 0 ? 0 : rec.log->count - first;
    if (n > a.cycles)
        n = a.cycles;
    int start = 0, len = 0;
    if (n > 0)
        longest_clean(rec.log, first, n, &start, &len);
    int fell = rec.result.status == HORSE_FELL;
    if (len < a.min_cycles) {
        fprintf(stderr,
                "horse phases: %s: only %d consecutive clean cycles among the %d after %g s "
                "(%d wanted)%s%s\n",
                a.gait, len, n, a.transient, a.min_cycles, fell ? "; the horse fell: " : "",
                fell ? rec.result.reason : "");
        run_record_free(&rec);
        return fell ? HORSE_EXIT_FELL : HORSE_EXIT_UNSTABLE;
    }

    phase_data *d = calloc(1, sizeof *d);
    if (!d) {
        run_record_free(&rec);
        fprintf(stderr, "horse phases: out of memory\n");
        return HORSE_EXIT_FAILURE;
    }
    for (int k = start; k < start + len; k++) {
        cycle_times c;
        cycle_events(&rec, k, &c);
        analyse_cycle(&rec, &c, d);
    }

    char head[1024];
    snprintf(head, sizeof head,
             "gait: %s (speed %g m/s)\n"
             "cycles: %d consecutive clean cycles, strides %d-%d of the run (t = %.3f-%.3f s),\n"
             "the longest such run among the %d cycles starting after %g s; samples every %.3g ms",
             a.gait, cfg.gait.speed, len, start, start + len - 1, rec.log->strides[start].t_start,
             rec.log->strides[start + len - 1].t_end, n, a.transient,
             1e3 * cfg.sim.output_interval);
    rc = 0;
    for (int iv = 0; iv < N_IV && rc == 0; iv++)
        rc = write_interval(a.out, iv, d, head, argc, argv, err, sizeof err);
    if (rc == 0)
        rc = write_onsets(a.out, d, head, argc, argv, err, sizeof err);
    if (rc == 0)
        rc = write_cycles(a.out, &rec, start, len, head, argc, argv, err, sizeof err);
    if (rc != 0) {
        fprintf(stderr, "horse phases: %s\n", err);
        free(d);
        run_record_free(&rec);
        return HORSE_EXIT_FAILURE;
    }
    printf("phases: %s: %d cycles; retraction onsets (controller / kinematic, %% of interval; "
           "horse):\n",
           a.gait, len);
    for (int iv = 0; iv < N_IV; iv++)
        printf("  %s %-9s %-5s %6.1f / %6.1f  (horse %g)\n", intervals[iv].figure,
               intervals[iv].name, limb_name[intervals[iv].limb], acc_mean(&d->onset[iv]),
               acc_mean(&d->kinematic[iv]), ref_onset_percent[iv]);
    free(d);
    run_record_free(&rec);
    return HORSE_EXIT_OK;
}
