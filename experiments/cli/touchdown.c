/* `horse touchdown`: how each foot meets the ground, per limb and gait. One
 * run per gait; the measures are those of experiments/lib/contact_metrics.h. */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "contact_metrics.h"
#include "interrupt.h"
#include "options.h"
#include "out_file.h"

#define MAX_GAITS 64

typedef struct touchdown_args {
    const char *gaits[MAX_GAITS];
    int n_gaits;
    const char *csv, *tex, *label;
    const char *sets[CLI_MAX_SETS];
    int n_sets;
    double t_end, after, rate;
    int json, help;
} touchdown_args;

#define ARG(field) offsetof(touchdown_args, field)

static const opt touchdown_opts[] = {
    { "--time", OPT_NUMBER, ARG(t_end), 1e-3, 1e5, 0, "S", "a time", "s",
      "length of each run (default 25)" },
    { "--after", OPT_NUMBER, ARG(after), 0, 1e5, 0, "S", "a time", "s",
      "count stances that begin at or after S s (default 5)" },
    { "--csv", OPT_STRING, ARG(csv), 0, 0, 0, "OUT.csv", "a file name", NULL,
      "one row per gait and limb (temporary file, renamed)" },
    { "--tex", OPT_STRING, ARG(tex), 0, 0, 0, "OUT.tex", "a file name", NULL,
      "the means as a LaTeX table (booktabs) for the report" },
    { "--tex-label", OPT_STRING, ARG(label), 0, 0, 0, "KEY", "a LaTeX label", NULL,
      "the table's \\label is tab:KEY (default touchdown)" },
    { "--rate", OPT_NUMBER, ARG(rate), 10, 1e6, 0, "HZ", "a rate", "Hz",
      "samples per second (default 1000)" },
    { "--set", OPT_SET, 0, 0, 0, 0, "S.K=V", NULL, NULL,
      "override one key in every gait (repeatable)" },
    { "--json", OPT_FLAG, ARG(json), 0, 0, 0, NULL, NULL, NULL,
      "print the result as one JSON object" },
    { "--help", OPT_HELP, ARG(help), 0, 0, 0, NULL, NULL, NULL, "this text" },
};

static void touchdown_synopsis(FILE *f)
{
    fprintf(f,
            "usage: horse touchdown GAIT.ini... [--time S] [--after S] [--csv OUT.csv]\n"
            "                       [--tex OUT.tex] [--tex-label KEY] [--rate HZ]\n"
            "                       [--set section.key=value]... [--json]\n"
            "\n"
            "The paper has every limb retract before its foot lands, so that the foot\n"
            "meets the ground at zero relative velocity. One run per gait; every stance\n"
            "(touchdown to lift-off) that begins after --after is measured, and each\n"
            "limb's stances are summed up (mean, smallest, largest):\n"
            "  td_vx, td_vz      the foot's velocity along and normal to the ground at\n"
            "                    touchdown, recorded by the model at the event (m/s;\n"
            "                    + forward, + up)\n"
            "  retract_lead      touchdown minus the start of the retraction that came\n"
            "                    before it in the air (s); from_retraction counts them\n"
            "  touchdown_fz      c_z max(0, -td_vz): the vertical force at the instant of\n"
            "                    first contact on the spring-damper ground (body weights)\n"
            "  impact_fz         largest sampled Fz in the first %g %% of the stance\n"
            "  stance_fz         largest sampled Fz in the rest of it (body weights)\n"
            "  friction          largest |Fx| / Fz while Fz > %g %% of body weight: the\n"
            "                    friction coefficient the ground supplies (at most\n"
            "                    ground.mu on a ground with friction)\n"
            "  impulse_ratio     |integral Fx dt| / integral Fz dt over the stance;\n"
            "  braking, propulsive  integrals of min(Fx, 0) and max(Fx, 0) (body weight s)\n"
            "  slip              the net displacement of the foot's anchor over the\n"
            "                    stance (m; 0 on the no-slip ground)\n"
            "  slid              the distance it slid, the path: a foot that slides\n"
            "                    forward and back has slid both ways, and the Coulomb\n"
            "                    work is mu Fz times it (m). Both are integrated by the\n"
            "                    model and recorded at the lift-off: no sample rate\n"
            "                    enters them\n"
            "Body weight: the model's total mass x g. Sampled values depend on the\n"
            "sample rate: the impact force decays within about a millisecond of\n"
            "touchdown, so at 1 kHz impact_fz falls short of touchdown_fz.\n"
            "\n",
            100 * CONTACT_IMPACT_FRACTION, 100 * CONTACT_LOAD_FRACTION);
}

static const opt_command touchdown_command = {
    "touchdown",
    NULL,
    "\n"
    "CSV columns: gait, speed_m_s (the gait's), mean_speed_m_s (after --after),\n"
    "body_weight_n, limb, stances, from_retraction, then for each measure\n"
    "NAME_mean, NAME_min, NAME_max with NAME td_vx_m_s, td_vz_m_s,\n"
    "retract_lead_s, touchdown_fz_bw, impact_fz_bw, stance_fz_bw, friction,\n"
    "impulse_ratio, braking_bw_s, propulsive_bw_s, slip_m, slid_m.\n"
    "\n"
    "exit status: 0 done, 2 bad input (command line, gait file), 3 a horse fell,\n"
    "1 other failure (integrator, no stance after --after, I/O), 130\n"
    "interrupted.\n",
    touchdown_synopsis, NULL,
    touchdown_opts, sizeof touchdown_opts / sizeof touchdown_opts[0],
    ARG(gaits), MAX_GAITS, "gait file", ARG(sets), ARG(n_sets), 0,
};

void usage_touchdown(FILE *f)
{
    opt_usage(&touchdown_command, f);
}

static int parse_args(int argc, char **argv, touchdown_args *a)
{
    memset(a, 0, sizeof *a);
    a->t_end = 25.0;
    a->after = 5.0;
    a->rate = 1000.0;
    int rc = opt_parse(&touchdown_command, a, argc, argv, &a->n_gaits);
    if (rc || a->help)
        return rc;
    if (a->n_gaits == 0)
        return opt_bad_usage(&touchdown_command, "%s", "no gait file given");
    if (a->after >= a->t_end)
        return opt_bad_usage(&touchdown_command, "%s", "--after must be earlier than --time");
    return HORSE_EXIT_OK;
}

static const char *const limb_name[LIMB_COUNT] = { "hind1", "hind2", "fore1", "fore2" };

/* The measures in the order of the CSV columns and the JSON keys. */
static const struct {
    const char *csv, *json;
    size_t offset;
} measures[] = {
    { "td_vx_m_s", "td_vx", offsetof(contact_limb_summary, td_vx) },
    { "td_vz_m_s", "td_vz", offsetof(contact_limb_summary, td_vz) },
    { "retract_lead_s", "retract_lead", offsetof(contact_limb_summary, retract_lead) },
    { "touchdown_fz_bw", "touchdown_fz", offsetof(contact_limb_summary, touchdown_fz_bw) },
    { "impact_fz_bw", "impact_fz", offsetof(contact_limb_summary, impact_fz_bw) },
    { "stance_fz_bw", "stance_fz", offsetof(contact_limb_summary, stance_fz_bw) },
    { "friction", "friction", offsetof(contact_limb_summary, friction) },
    { "impulse_ratio", "impulse_ratio", offsetof(contact_limb_summary, impulse_ratio) },
    { "braking_bw_s", "braking", offsetof(contact_limb_summary, braking_bw_s) },
    { "propulsive_bw_s", "propulsive", offsetof(contact_limb_summary, propulsive_bw_s) },
    { "slip_m", "slip", offsetof(contact_limb_summary, slip) },
    { "slid_m", "slid", offsetof(contact_limb_summary, slid) },
};
#define N_MEASURES (sizeof measures / sizeof measures[0])

static const contact_stat *stat_of(const contact_limb_summary *s, size_t j)
{
    return (const contact_stat *)((const char *)s + measures[j].offset);
}

typedef struct gait_result {
    char gait[256];
    double speed, mean_speed, body_weight;
    double mu;                  /* ground.mu of the run (0: the no-slip ground) */
    contact_limb_summary limb[LIMB_COUNT];
} gait_result;

/* The run's callbacks: the meter, the mean speed after `after`, interrupts. */
typedef struct run_ctx {
    contact_meter meter;
    double after, t0, x0, t1, x1;
    int started;
} run_ctx;

static void on_event(int kind, int limb, double t, void *user)
{
    contact_meter_event(kind, limb, t, &((run_ctx *)user)->meter);
}

static int on_sample(const horse_sample *s, void *user)
{
    run_ctx *c = user;
    if (s->t >= c->after) {
        if (!c->started) {
            c->t0 = s->t;
            c->x0 = s->com_x;
            c->started = 1;
        }
        c->t1 = s->t;
        c->x1 = s->com_x;
    }
    return contact_meter_sample(s, &c->meter) || interrupt_signal();
}

static int measure(const touchdown_args *a, const char *gait, gait_result *out, char *err,
                   size_t errlen)
{
    horse_config cfg;
    int rc = cli_load_config("touchdown", gait, a->sets, a->n_sets, 1.0 / a->rate, &cfg);
    if (rc)
        return rc;
    horse_sim *sim = horse_sim_create(&cfg, err, errlen);
    if (!sim)
        return HORSE_EXIT_FAILURE;
    horse_mass_report mass;
    horse_sim_mass_report(sim, &mass);
    memset(out, 0, sizeof *out);
    cli_gait_stem(gait, out->gait, sizeof out->gait);
    out->speed = cfg.gait.speed;
    out->mu = cfg.ground.mu;
    out->body_weight = mass.total_mass * cfg.body.gravity;
    run_ctx c;
    memset(&c, 0, sizeof c);
    c.after = a->after;
    if (contact_meter_init(&c.meter, out->body_weight, a->after, cfg.ground.c_z, err, errlen)) {
        horse_sim_destroy(sim);
        return HORSE_EXIT_FAILURE;
    }
    horse_result res;
    horse_sim_run(sim, a->t_end, on_sample, on_event, &c, &res);
    horse_sim_destroy(sim);
    rc = HORSE_EXIT_OK;
    if (interrupt_signal()) {
        rc = 128 + interrupt_signal();
        snprintf(err, errlen, "interrupted");
    } else if (res.status == HORSE_FELL) {
        rc = HORSE_EXIT_FELL;
        snprintf(err, errlen, "%s: the horse fell at %.3f s: %s", gait, res.t_end, res.reason);
    } else if (res.status == HORSE_FAILED) {
        rc = HORSE_EXIT_FAILURE;
        snprintf(err, errlen, "%s: %s", gait, res.reason);
    } else if (contact_meter_finish(&c.meter, out->limb, err, errlen) != 0) {
        rc = HORSE_EXIT_FAILURE;
    } else {
        for (int i = 0; i < LIMB_COUNT && rc == HORSE_EXIT_OK; i++)
            if (out->limb[i].stances == 0) {
                rc = HORSE_EXIT_FAILURE;
                snprintf(err, errlen, "%s: %s has no complete stance after %g s", gait,
                         limb_name[i], a->after);
            }
        out->mean_speed = c.t1 > c.t0 ? (c.x1 - c.x0) / (c.t1 - c.t0) : NAN;
    }
    contact_meter_free(&c.meter);
    return rc;
}

static void num(FILE *f, double v)
{
    if (isfinite(v))
        fprintf(f, ",%.6g", v);
    else
        fputs(",nan", f);
}

static void write_csv(FILE *f, const gait_result *r, int n)
{
    fputs("gait,speed_m_s,mean_speed_m_s,body_weight_n,limb,stances,from_retraction", f);
    for (size_t j = 0; j < N_MEASURES; j++)
        fprintf(f, ",%s_mean,%s_min,%s_max", measures[j].csv, measures[j].csv, measures[j].csv);
    fputc('\n', f);
    for (int g = 0; g < n; g++)
        for (int i = 0; i < LIMB_COUNT; i++) {
            const contact_limb_summary *s = &r[g].limb[i];
            fprintf(f, "%s,%g", r[g].gait, r[g].speed);
            num(f, r[g].mean_speed);
            num(f, r[g].body_weight);
            fprintf(f, ",%s,%d,%d", limb_name[i], s->stances, s->from_retraction);
            for (size_t j = 0; j < N_MEASURES; j++) {
                const contact_stat *st = stat_of(s, j);
                num(f, st->mean);
                num(f, st->min);
                num(f, st->max);
            }
            fputc('\n', f);
        }
}

/* One row per gait and limb: the means, in the units of the text output. */
static void write_tex(FILE *f, const touchdown_args *a, const gait_result *r, int n)
{
    fputs("% needs \\usepackage{booktabs}\n"
          "\\begin{table}[htbp]\n\\centering\n\\small\n\\begin{tabular}{rlrrrrrrrrrr}\n"
          "\\toprule\n"
          "$U$ (m/s) & limb & $v_x$ (m/s) & $v_z$ (m/s) & lead (ms) & $F_z^{td}$ & impact & "
          "stance & $\\mu$ & $\\mu_{max}$ & $|I_x|/I_z$ & slid (mm) \\\\\n\\midrule\n",
          f);
    for (int g = 0; g < n; g++) {
        for (int i = 0; i < LIMB_COUNT; i++) {
            const contact_limb_summary *s = &r[g].limb[i];
            if (i == 0)
                fprintf(f, "%.1f", r[g].speed);
            fprintf(f, " & %s & %.2f & %.2f & %.1f & %.2f & %.2f & %.2f & %.2f & %.2f & %.3f & %.1f \\\\\n",
                    limb_name[i], s->td_vx.mean, s->td_vz.mean, 1e3 * s->retract_lead.mean,
                    s->touchdown_fz_bw.mean, s->impact_fz_bw.mean, s->stance_fz_bw.mean,
                    s->friction.mean, s->friction.max, s->impulse_ratio.mean, 1e3 * s->slid.max);
        }
        if (g + 1 < n)
            fputs("\\addlinespace\n", f);
    }
    /* The ground: one mu for every row, or "as in each gait file". */
    double mu = n > 0 ? r[0].mu : 0.0;
    for (int g = 1; g < n; g++)
        if (r[g].mu != mu)
            mu = -1.0;
    char ground[96];
    if (mu == 0.0)
        snprintf(ground, sizeof ground, "the no-slip ground");
    else if (mu > 0.0)
        snprintf(ground, sizeof ground, "ground with friction, $\\mu$ = %g", mu);
    else
        snprintf(ground, sizeof ground, "the ground of each gait file");
    fprintf(f,
            "\\bottomrule\n\\end{tabular}\n\\caption{How the feet meet the ground "
            "(\\texttt{horse touchdown}, %s): means over the stances beginning after %g s of a "
            "%g s run. $v_x$, $v_z$: the foot's velocity at touchdown (the paper: zero); "
            "lead: from the start of retraction to touchdown; forces in body weights: "
            "$F_z^{td}$ at the instant of touchdown ($c_z |v_z|$), impact: the largest sampled "
            "$F_z$ (%g Hz) in the first %g\\,\\%% of the stance, stance: in the rest; "
            "$\\mu$: the largest $|F_x|/F_z$ while $F_z > %g$\\,\\%% of body weight (mean and "
            "largest over the stances); $|I_x|/I_z$: the ratio of the impulses of a stance; "
            "slid: the largest distance a foot slid in a stance (its path; the net displacement "
            "is the CSV's slip).}\n"
            "\\label{tab:%s}\n\\end{table}\n",
            ground, a->after, a->t_end, a->rate, 100 * CONTACT_IMPACT_FRACTION,
            100 * CONTACT_LOAD_FRACTION, a->label ? a->label : "touchdown");
}

static void print_json(FILE *f, const touchdown_args *a, const gait_result *r, int n)
{
    fputs("{\"after_s\": ", f);
    cli_json_number(f, a->after);
    fputs(", \"time_s\": ", f);
    cli_json_number(f, a->t_end);
    fputs(", \"rate_hz\": ", f);
    cli_json_number(f, a->rate);
    fputs(", \"gaits\": [", f);
    for (int g = 0; g < n; g++) {
        fprintf(f, "%s\n  {\"gait\": ", g ? "," : "");
        cli_json_string(f, r[g].gait);
        fputs(", \"speed\": ", f);
        cli_json_number(f, r[g].speed);
        fputs(", \"mean_speed\": ", f);
        cli_json_number(f, r[g].mean_speed);
        fputs(", \"body_weight_n\": ", f);
        cli_json_number(f, r[g].body_weight);
        fputs(", \"limbs\": [", f);
        for (int i = 0; i < LIMB_COUNT; i++) {
            const contact_limb_summary *s = &r[g].limb[i];
            fprintf(f, "%s\n    {\"limb\": \"%s\", \"stances\": %d, \"from_retraction\": %d",
                    i ? "," : "", limb_name[i], s->stances, s->from_retraction);
            for (size_t j = 0; j < N_MEASURES; j++) {
                const contact_stat *st = stat_of(s, j);
                fprintf(f, ", \"%s\": {\"mean\": ", measures[j].json);
                cli_json_number(f, st->mean);
                fputs(", \"min\": ", f);
                cli_json_number(f, st->min);
                fputs(", \"max\": ", f);
                cli_json_number(f, st->max);
                fputc('}', f);
            }
            fputc('}', f);
        }
        fputs("]}", f);
    }
    fputs("\n]}\n", f);
}

static void print_text(FILE *f, const touchdown_args *a, const gait_result *r, int n)
{
    for (int g = 0; g < n; g++) {
        fprintf(f,
                "touchdown: %s: %g m/s (mean %.3f m/s after %g s), body weight %.1f N; "
                "means over the stances (largest)\n",
                r[g].gait, r[g].speed, r[g].mean_speed, a->after, r[g].body_weight);
        fprintf(f, "  limb   stances retracted  td_vx m/s  td_vz m/s  lead ms  Fz_td bw  "
                   "impact bw  stance bw  friction   |Ix|/Iz  slip mm  slid mm\n");
        for (int i = 0; i < LIMB_COUNT; i++) {
            const contact_limb_summary *s = &r[g].limb[i];
            fprintf(f,
                    "  %-6s %7d %9d %10.2f %10.2f %8.1f %9.2f %10.2f %10.2f %5.2f (%4.1f) %9.3f "
                    "%8.2f %5.2f (%4.1f)\n",
                    limb_name[i], s->stances, s->from_retraction, s->td_vx.mean, s->td_vz.mean,
                    1e3 * s->retract_lead.mean, s->touchdown_fz_bw.mean, s->impact_fz_bw.mean,
                    s->stance_fz_bw.mean, s->friction.mean, s->friction.max,
                    s->impulse_ratio.mean, 1e3 * s->slip.mean, 1e3 * s->slid.mean,
                    1e3 * s->slid.max);
        }
    }
}

int cmd_touchdown(int argc, char **argv)
{
    touchdown_args a;
    int rc = parse_args(argc, argv, &a);
    if (rc != HORSE_EXIT_OK || a.help) {
        if (a.help)
            usage_touchdown(stdout);
        return rc;
    }
    /* The outputs, before the runs: not an input, their folder there. */
    if (cli_check_output("touchdown", a.gaits, a.n_gaits, NULL, a.csv) ||
        cli_check_output("touchdown", NULL, 0, NULL, a.tex))
        return HORSE_EXIT_BAD_INPUT;
    interrupt_install();
    gait_result *rows = calloc((size_t)a.n_gaits, sizeof *rows);
    if (!rows) {
        fprintf(stderr, "horse touchdown: out of memory\n");
        return HORSE_EXIT_FAILURE;
    }
    char err[1024] = "";
    for (int g = 0; g < a.n_gaits; g++) {
        rc = measure(&a, a.gaits[g], &rows[g], err, sizeof err);
        if (rc) {
            if (rc != HORSE_EXIT_BAD_INPUT)     /* cli_load_config has said why */
                fprintf(stderr, "horse touchdown: %s\n", err);
            free(rows);
            return rc;
        }
    }
    if (a.csv) {
        out_file o;
        if (out_file_open(&o, NULL, a.csv, err, sizeof err) != 0) {
            fprintf(stderr, "horse touchdown: %s\n", err);
            free(rows);
            return HORSE_EXIT_FAILURE;
        }
        /* The header names the metrics' header by its path before the move to
         * experiments/lib/: outputs stay byte-identical across the layout. */
        char head[512];
        snprintf(head, sizeof head,
                 "stances beginning after %g s of a %g s run; %g samples a second; forces in "
                 "body weights (model mass x g);\nimpact: the first %g %% of a stance; "
                 "friction counted while Fz > %g %% of body weight (experiments/contact_metrics.h)",
                 a.after, a.t_end, a.rate, 100 * CONTACT_IMPACT_FRACTION,
                 100 * CONTACT_LOAD_FRACTION);
        out_provenance(o.f, argc, argv, head);
        write_csv(o.f, rows, a.n_gaits);
        if (out_file_commit(&o, err, sizeof err) != 0) {
            fprintf(stderr, "horse touchdown: %s\n", err);
            free(rows);
            return HORSE_EXIT_FAILURE;
        }
    }
    if (a.tex) {
        out_file o;
        if (out_file_open(&o, NULL, a.tex, err, sizeof err) != 0) {
            fprintf(stderr, "horse touchdown: %s\n", err);
            free(rows);
            return HORSE_EXIT_FAILURE;
        }
        fputs("% written by: horse", o.f);
        for (int i = 0; i < argc; i++)
            fprintf(o.f, " %s", argv[i]);
        fputc('\n', o.f);
        write_tex(o.f, &a, rows, a.n_gaits);
        if (out_file_commit(&o, err, sizeof err) != 0) {
            fprintf(stderr, "horse touchdown: %s\n", err);
            free(rows);
            return HORSE_EXIT_FAILURE;
        }
    }
    if (a.json)
        print_json(stdout, &a, rows, a.n_gaits);
    else
        print_text(stdout, &a, rows, a.n_gaits);
    free(rows);
    return HORSE_EXIT_OK;
}
