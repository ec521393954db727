/* `horse cut`: the largest ground-stiffness cut a gait survives (the
 * paper's section 2.4.4: 20 % and more at every speed), by bisection. */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "interrupt.h"
#include "commands.h"
#include "out_file.h"
#include "recovery.h"
#include "reference.h"
#include "run_record.h"

#define OUTPUT_INTERVAL 0.002   /* s, as horse check */
#define MAX_TRIALS 64

void usage_cut(FILE *f)
{
    fprintf(f,
            "usage: horse cut GAIT.ini... --out FILE.csv [--cut-time S] [--window N]\n"
            "                 [--max-cycles M] [--tolerance F] [--max-cut F]\n"
            "                 [--set section.key=value]...\n"
            "\n"
            "For each gait, the largest cut of the ground stiffness (a fraction of the\n"
            "gait's [ground] k_z, applied to k_z and k_x at the first moment after S with\n"
            "every foot out of the ground, and kept) after which the horse finds a new\n"
            "stable limit cycle, as the paper counts success (section 2.4.4): a window of\n"
            "N cycles, starting at most M cycles after the cut, that passes the paper's\n"
            "stability test (footnote 5; experiments/recovery.h). Found for two criteria:\n"
            "strict (also every cycle of the window clean, as horse check) and the paper's\n"
            "test alone (columns *_paper); a trial serves both. The gait must first pass\n"
            "the criterion without a cut (the baseline). Bisection\n"
            "between 0 and --max-cut down to --tolerance assumes that a gait surviving a\n"
            "cut survives every smaller one. Also tried on their own: the paper's 20 %%\n"
            "and the Fig. 7 cut (964 -> 698 kN/m, 27.6 %%).\n"
            "\n"
            "  --out FILE.csv      one row per gait (temporary file, then rename); every\n"
            "                      trial is listed in its comment lines\n"
            "  --cut-time S        requested time of the cut (default 5 s: after the\n"
            "                      transient that horse check skips)\n"
            "  --window N          cycles in the stability test (default 20)\n"
            "  --max-cycles M      latest recovery, cycles after the cut (default 20)\n"
            "  --tolerance F       bisection stops when the bracket is narrower (default 0.02)\n"
            "  --max-cut F         largest cut tried (default 0.9)\n"
            "  --set S.K=V         override one key in every gait (repeatable)\n"
            "  -h, --help          this text\n"
            "\n"
            "Columns: gait, speed_m_s, k_ground_n_per_m, cut_time_s; then for the strict\n"
            "criterion and again with the suffix _paper: baseline_stable, largest_cut\n"
            "(fraction; nan without a stable baseline), first_failed_cut, failed_by (fell,\n"
            "unstable or none), survived_20pct, recovery_cycles_20pct, survived_fig7,\n"
            "recovery_cycles_fig7 (-1: not recovered); then trials, paper_cut.\n"
            "\n"
            "exit status: 0 done (whatever the gaits survived), 2 bad input, 1 failure,\n"
            "130 interrupted.\n");
}

#define MAX_GAITS 64

typedef struct cut_args {
    const char *gaits[MAX_GAITS];
    int n_gaits;
    const char *out;
    const char *sets[CLI_MAX_SETS];
    int n_sets;
    double cut_time, tolerance, max_cut;
    int window, max_cycles;
    int help;
} cut_args;

static int bad_usage(const char *fmt, const char *what)
{
    fprintf(stderr, "horse cut: ");
    fprintf(stderr, fmt, what);
    fprintf(stderr, "\n\n");
    usage_cut(stderr);
    return HORSE_EXIT_BAD_INPUT;
}

static int parse_args(int argc, char **argv, cut_args *a)
{
    memset(a, 0, sizeof *a);
    a->cut_time = 5.0;
    a->tolerance = 0.02;
    a->max_cut = 0.9;
    a->window = 20;
    a->max_cycles = 20;
    for (int i = 1; i < argc; i++) {
        const char *arg = argv[i], *v = NULL;
        int missing = 0;
        if (arg[0] != '-') {
            if (a->n_gaits == MAX_GAITS)
                return bad_usage("more than %s gait files", "64");
            a->gaits[a->n_gaits++] = arg;
        } else if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
            a->help = 1;
        } else if (cli_option_value(argc, argv, &i, "--out", &v, &missing)) {
            if (missing || !v[0])
                return bad_usage("%s needs a file name", arg);
            a->out = v;
        } else if (cli_option_value(argc, argv, &i, "--cut-time", &v, &missing)) {
            if (missing || !cli_number(v, 0, 1e4, &a->cut_time))
                return bad_usage("--cut-time: '%s' is not a time in [0, 1e4] s",
                                 missing ? "" : v);
        } else if (cli_option_value(argc, argv, &i, "--tolerance", &v, &missing)) {
            if (missing || !cli_number(v, 1e-4, 0.5, &a->tolerance))
                return bad_usage("--tolerance: '%s' is not a fraction in [1e-4, 0.5]",
                                 missing ? "" : v);
        } else if (cli_option_value(argc, argv, &i, "--max-cut", &v, &missing)) {
            if (missing || !cli_number(v, 0.01, 0.99, &a->max_cut))
                return bad_usage("--max-cut: '%s' is not a fraction in [0.01, 0.99]",
                                 missing ? "" : v);
        } else if (cli_option_value(argc, argv, &i, "--window", &v, &missing)) {
            if (missing || !cli_integer(v, 3, 200, &a->window))
                return bad_usage("--window: '%s' is not a whole number in [3, 200]",
                                 missing ? "" : v);
        } else if (cli_option_value(argc, argv, &i, "--max-cycles", &v, &missing)) {
            if (missing || !cli_integer(v, 0, 200, &a->max_cycles))
                return bad_usage("--max-cycles: '%s' is not a whole number in [0, 200]",
                                 missing ? "" : v);
        } else if (cli_option_value(argc, argv, &i, "--set", &v, &missing)) {
            if (missing)
                return bad_usage("%s needs section.key=value", arg);
            if (a->n_sets == CLI_MAX_SETS)
                return bad_usage("more than %s --set options", "256");
            a->sets[a->n_sets++] = v;
        } else {
            return bad_usage("unknown option '%s'", arg);
        }
    }
    if (a->help)
        return HORSE_EXIT_OK;
    if (a->n_gaits == 0)
        return bad_usage("%s", "no gait file given");
    if (!a->out)
        return bad_usage("%s", "--out FILE.csv is required");
    return HORSE_EXIT_OK;
}

/* Criteria: 0 the paper's test alone (no significant trend), 1 strict (also
 * every cycle of the window clean, as horse check). */
#define N_CRIT 2
static const char *const crit_suffix[N_CRIT] = { "_paper", "" };

typedef struct trial {
    double cut;                 /* fraction */
    int fell;
    int survived[N_CRIT];
    int recovery[N_CRIT];       /* cycles after the cut, -1 none */
    double t_change, t_end;
} trial;

typedef struct trial_ctx {
    const cut_args *a;
    int seen;                   /* strides already examined */
    int done;
    int found[N_CRIT];          /* stride index of the first stable window, -1 */
    int from;
} trial_ctx;

/* After each new stride: look for the windows; the run can stop once the
 * strict window is found (the paper's is found at or before it) or no window
 * in range is left. */
static int examine(const run_record *r, void *user)
{
    trial_ctx *x = user;
    if (r->log->count == x->seen)
        return x->done;
    x->seen = r->log->count;
    if (x->from < 0) {
        double t = recovery_change_time(r, x->a->cut_time);
        if (!isfinite(t))
            return 0;
        x->from = run_record_first_stride(r, t);
        if (x->from < 0)
            return 0;
    }
    stability_report rep;
    for (int c = 0; c < N_CRIT; c++)
        if (x->found[c] < 0)
            x->found[c] = recovery_first_stable(r->log, x->from, x->a->max_cycles, x->a->window,
                                                c, &rep);
    if (x->found[1] >= 0 || r->log->count >= x->from + x->a->max_cycles + x->a->window ||
        r->log->count >= STRIDE_MAX)
        x->done = 1;
    return x->done;
}

static int run_trial(const cut_args *a, const horse_config *base, double cut, trial *t,
                     char *err, size_t errlen)
{
    horse_config cfg = *base;
    if (cut > 0) {
        cfg.ground.change_time = a->cut_time;
        cfg.ground.k_after = (1.0 - cut) * cfg.ground.k_z;
    } else {
        cfg.ground.change_time = -1;
    }
    if (horse_config_check(&cfg, err, errlen) != 0)
        return HORSE_EXIT_BAD_INPUT;
    run_record rec;
    if (run_record_init(&rec, 0) != 0) {
        snprintf(err, errlen, "out of memory");
        return HORSE_EXIT_FAILURE;
    }
    trial_ctx x = { a, 0, 0, { -1, -1 }, -1 };
    rec.stop = examine;
    rec.stop_user = &x;
    double t_end = a->cut_time + (a->max_cycles + a->window + 3) * 1.5 * REF_CYCLE_TIME;
    int rc = run_record_run(&rec, &cfg, t_end, err, errlen);
    if (rc == 0) {
        x.seen = -1;
        examine(&rec, &x);
        memset(t, 0, sizeof *t);
        t->cut = cut;
        t->fell = rec.result.status == HORSE_FELL;
        for (int c = 0; c < N_CRIT; c++) {
            t->survived[c] = x.found[c] >= 0;
            t->recovery[c] = x.found[c] >= 0 ? x.found[c] - x.from : -1;
        }
        t->t_change = recovery_change_time(&rec, a->cut_time);
        t->t_end = rec.result.t_end;
    }
    run_record_free(&rec);
    return rc;
}

typedef struct crit_result {
    int baseline;
    double largest, first_failed;
    const char *failed_by;
    int survived20, recovery20, survived7, recovery7;
} crit_result;

typedef struct gait_result {
    char gait[256];
    double speed, k_ground;
    crit_result crit[N_CRIT];
    trial trials[MAX_TRIALS];
    int n_trials;
} gait_result;

/* The trial at this cut, run once and kept (both criteria read it). */
static int try_cut(const cut_args *a, const horse_config *cfg, gait_result *g, double cut,
                   trial *out, char *err, size_t errlen)
{
    for (int j = 0; j < g->n_trials; j++)
        if (g->trials[j].cut == cut) {
            *out = g->trials[j];
            return 0;
        }
    trial t;
    int rc = run_trial(a, cfg, cut, &t, err, errlen);
    if (rc)
        return rc;
    if (g->n_trials < MAX_TRIALS)
        g->trials[g->n_trials++] = t;
    *out = t;
    return 0;
}

static const char *why(const trial *t)
{
    return t->fell ? "fell" : "unstable";
}

/* Bisection for one criterion. */
static int bisect(const cut_args *a, const horse_config *cfg, gait_result *g, int c, char *err,
                  size_t errlen)
{
    crit_result *r = &g->crit[c];
    r->largest = r->first_failed = NAN;
    r->failed_by = "none";
    r->recovery20 = r->recovery7 = -1;
    trial t, t20, t7;
    int rc;
    if ((rc = try_cut(a, cfg, g, 0.0, &t, err, errlen)))
        return rc;
    r->baseline = t.survived[c];
    if (!r->baseline) {
        r->failed_by = why(&t);
        return 0;
    }
    if ((rc = try_cut(a, cfg, g, REF_CUT_SURVIVED, &t20, err, errlen)))
        return rc;
    if ((rc = try_cut(a, cfg, g, 1.0 - REF_GROUND_SOFT / REF_GROUND_STIFF, &t7, err, errlen)))
        return rc;
    r->survived20 = t20.survived[c];
    r->recovery20 = t20.recovery[c];
    r->survived7 = t7.survived[c];
    r->recovery7 = t7.recovery[c];
    /* Bracket: lo survived, hi failed; start from the trials made. */
    double lo = 0.0, hi = NAN;
    const char *failed_by = "none";
    const trial *known[2] = { &t20, &t7 };
    for (int j = 0; j < 2; j++) {
        if (known[j]->survived[c] && known[j]->cut > lo)
            lo = known[j]->cut;
        if (!known[j]->survived[c] && !(known[j]->cut >= hi)) {
            hi = known[j]->cut;
            failed_by = why(known[j]);
        }
    }
    if (!isfinite(hi)) {
        if ((rc = try_cut(a, cfg, g, a->max_cut, &t, err, errlen)))
            return rc;
        if (t.survived[c]) {
            r->largest = a->max_cut;
            return 0;
        }
        hi = a->max_cut;
        failed_by = why(&t);
    }
    while (hi - lo > a->tolerance) {
        double mid = 0.5 * (lo + hi);
        if ((rc = try_cut(a, cfg, g, mid, &t, err, errlen)))
            return rc;
        if (t.survived[c]) {
            lo = mid;
        } else {
            hi = mid;
            failed_by = why(&t);
        }
    }
    r->largest = lo;
    r->first_failed = hi;
    r->failed_by = failed_by;
    return 0;
}

static int assess(const cut_args *a, const char *gait, gait_result *g, char *err, size_t errlen)
{
    horse_config cfg;
    int rc = cli_load_config("cut", gait, a->sets, a->n_sets, OUTPUT_INTERVAL, &cfg);
    if (rc)
        return rc;
    memset(g, 0, sizeof *g);
    cli_gait_stem(gait, g->gait, sizeof g->gait);
    g->speed = cfg.gait.speed;
    g->k_ground = cfg.ground.k_z;
    for (int c = N_CRIT - 1; c >= 0; c--)
        if ((rc = bisect(a, &cfg, g, c, err, errlen)))
            return rc;
    return 0;
}

static void num(FILE *f, double v)
{
    if (isfinite(v))
        fprintf(f, ",%.4g", v);
    else
        fputs(",nan", f);
}

int cmd_cut(int argc, char **argv)
{
    cut_args a;
    int rc = parse_args(argc, argv, &a);
    if (rc != HORSE_EXIT_OK || a.help) {
        if (a.help)
            usage_cut(stdout);
        return rc;
    }
    interrupt_install();
    gait_result *res = calloc((size_t)a.n_gaits, sizeof *res);
    if (!res) {
        fprintf(stderr, "horse cut: out of memory\n");
        return HORSE_EXIT_FAILURE;
    }
    char err[1024];
    for (int g = 0; g < a.n_gaits; g++) {
        rc = assess(&a, a.gaits[g], &res[g], err, sizeof err);
        if (rc) {
            if (rc > 128)
                fprintf(stderr, "horse cut: interrupted\n");
            else if (err[0])
                fprintf(stderr, "horse cut: %s: %s\n", a.gaits[g], err);
            free(res);
            return rc;
        }
    }
    out_file o;
    if (out_file_open(&o, NULL, a.out, err, sizeof err) != 0) {
        fprintf(stderr, "horse cut: %s\n", err);
        free(res);
        return HORSE_EXIT_FAILURE;
    }
    char head[512];
    snprintf(head, sizeof head,
             "cut requested at t = %g s; success: a %d-cycle window passing the stability test\n"
             "(footnote 5, p < %.2g, every cycle clean) starting at most %d cycles after the cut;\n"
             "bisection to %g; paper_cut: 20 %% or more survived at every speed [paper]",
             a.cut_time, a.window, RECOVERY_ALPHA, a.max_cycles, a.tolerance);
    out_provenance(o.f, argc, argv, head);
    for (int g = 0; g < a.n_gaits; g++)
        for (int j = 0; j < res[g].n_trials; j++) {
            const trial *t = &res[g].trials[j];
            fprintf(o.f, "# trial %s cut %.4f: %s", res[g].gait, t->cut,
                    t->fell ? "fell" : "upright");
            for (int c = N_CRIT - 1; c >= 0; c--) {
                fprintf(o.f, "; %s: ", c ? "strict" : "paper's test");
                if (t->survived[c])
                    fprintf(o.f, "new limit cycle %d cycles after the cut", t->recovery[c]);
                else
                    fputs("no stable window", o.f);
            }
            if (t->fell)
                fprintf(o.f, " (fell at t = %.3f s)", t->t_end);
            fputc('\n', o.f);
        }
    fputs("gait,speed_m_s,k_ground_n_per_m,cut_time_s", o.f);
    for (int c = N_CRIT - 1; c >= 0; c--) {
        const char *x = crit_suffix[c];
        fprintf(o.f, ",baseline_stable%s,largest_cut%s,first_failed_cut%s,failed_by%s,"
                     "survived_20pct%s,recovery_cycles_20pct%s,survived_fig7%s,"
                     "recovery_cycles_fig7%s",
                x, x, x, x, x, x, x, x);
    }
    fputs(",trials,paper_cut\n", o.f);
    for (int g = 0; g < a.n_gaits; g++) {
        const gait_result *r = &res[g];
        fprintf(o.f, "%s,%g,%g,%g", r->gait, r->speed, r->k_ground, a.cut_time);
        for (int c = N_CRIT - 1; c >= 0; c--) {
            const crit_result *q = &r->crit[c];
            fprintf(o.f, ",%d", q->baseline);
            num(o.f, q->largest);
            num(o.f, q->first_failed);
            fprintf(o.f, ",%s,%d,%d,%d,%d", q->failed_by, q->survived20, q->recovery20,
                    q->survived7, q->recovery7);
        }
        fprintf(o.f, ",%d,%g\n", r->n_trials, REF_CUT_SURVIVED);
    }
    if (out_file_commit(&o, err, sizeof err) != 0) {
        fprintf(stderr, "horse cut: %s\n", err);
        free(res);
        return HORSE_EXIT_FAILURE;
    }
    for (int g = 0; g < a.n_gaits; g++) {
        const gait_result *r = &res[g];
        for (int c = N_CRIT - 1; c >= 0; c--) {
            const crit_result *q = &r->crit[c];
            const char *name = c ? "strict" : "paper's test";
            if (q->baseline)
                printf("cut: %s (%s): survives a cut of %.0f %% (fails at %.0f %%: %s); 20 %%: %s; "
                       "Fig. 7's 27.6 %%: %s\n",
                       r->gait, name, 100 * q->largest, 100 * q->first_failed, q->failed_by,
                       q->survived20 ? "yes" : "no", q->survived7 ? "yes" : "no");
            else
                printf("cut: %s (%s): no stable limit cycle without a cut (%s); nothing cut\n",
                       r->gait, name, q->failed_by);
        }
    }
    free(res);
    return HORSE_EXIT_OK;
}
