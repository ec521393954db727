/* `horse scan`: how a gallop's stability changes with one parameter (param_scan.h):
 * the leading multiplier from simulated strides at each value of a grid of one key,
 * verified by a second, disturbed run, with the changes of verdict bisected. */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "config_params.h"
#include "interrupt.h"
#include "options.h"
#include "out_file.h"
#include "param_scan.h"
#include "stride_map.h"

typedef struct scan_args {
    const char *gait, *vary, *out;
    const char *sets[CLI_MAX_SETS];
    int n_sets;
    double min, max, step, refine, transient, accuracy, eps, tolerance;
    int strides, help;
} scan_args;

#define ARG(field) offsetof(scan_args, field)

static const opt scan_opts[] = {
    { "--vary", OPT_STRING, ARG(vary), 0, 0, 0, "S.K", "a key", NULL,
      "the gait-file key varied, a number (`horse params`;\n"
      "required)" },
    { "--min", OPT_NUMBER, ARG(min), -1e12, 1e12, 0, "V", "a number", NULL,
      "the grid's lowest value (required)" },
    { "--max", OPT_NUMBER, ARG(max), -1e12, 1e12, 0, "V", "a number", NULL,
      "its highest (required)" },
    { "--step", OPT_NUMBER, ARG(step), 0, 1e12, 1, "D", "a step", NULL,
      "the grid: the gait's own value + k D (required)" },
    { "--refine", OPT_NUMBER, ARG(refine), 0, 1e12, 0, "D", "a step", NULL,
      "bisect each change of verdict between grid neighbours\n"
      "until it is located to +-D (default 0: not bisected)" },
    { "--transient", OPT_NUMBER, ARG(transient), 0, 1e4, 0, "S", "a time", "s",
      "before the first value: run S s from the gait's start,\n"
      "to the next hind1 touchdown (default 0)" },
    { "--strides", OPT_INTEGER, ARG(strides), 2, 500, 0, "N", "a whole number", NULL,
      "strides fitted per estimate, after 2 skipped (default 16)" },
    { "--accuracy", OPT_NUMBER, ARG(accuracy), 1e-13, 1e-3, 0, "A", "a number", NULL,
      "integrator accuracy of the estimates (default 1e-10;\n"
      "the fixed-point steps run at 1e-8)" },
    { "--eps", OPT_NUMBER, ARG(eps), 1e-9, 1e-1, 0, "E", "a number", NULL,
      "the disturbance of the two estimates, SI units (default\n"
      "1e-5)" },
    { "--tolerance", OPT_NUMBER, ARG(tolerance), 1e-6, 1, 0, "T", "a number", NULL,
      "estimates a and b agree within T (default 0.02)" },
    { "--out", OPT_STRING, ARG(out), 0, 0, 0, "FILE.csv", "a file name", NULL,
      "one row a value (written to a temporary file, renamed;\n"
      "default: standard output)" },
    { "--set", OPT_SET, 0, 0, 0, 0, "S.K=V", NULL, NULL,
      "override one gait-file key first (repeatable)" },
    { "--help", OPT_HELP, ARG(help), 0, 0, 0, NULL, NULL, NULL, "this text" },
};

static const opt_command scan_command = {
    "scan",
    "usage: horse scan GAIT.ini --vary S.K --min V --max V --step D [--refine D]\n"
    "                  [--transient S] [--strides N] [--accuracy A] [--eps E]\n"
    "                  [--tolerance T] [--out FILE.csv] [--set section.key=value]...\n"
    "\n"
    "How the gallop's stability changes with one key (docs/orbit.md, \"The\n"
    "stability map\"). The grid is the gait's own value first, then down to --min,\n"
    "then up to --max. Each value starts from the cycle of the nearest verified\n"
    "value before it (the gait's start for the first), is brought onto its own\n"
    "cycle, stable or not, by three fixed-point steps of the mode fit (10 strides\n"
    "each, accuracy 1e-8), and then gets two estimates of its leading Floquet\n"
    "multiplier, as horse continue --verify makes them: the cycle disturbed by E in\n"
    "every state entry, with alternating signs (a) and with signs from a fixed\n"
    "sequence (b), 2 touchdowns skipped, N strides fitted at --accuracy.\n"
    "Verdicts: stable (a and b agree within T, in kind too, both below 1), unstable\n"
    "(both above 1), unverified (they disagree), fell, failed (no period-1 gallop:\n"
    "the footfall order or the phases at a touchdown changed). A direction ends\n"
    "after two values in a row that fell or failed. About 40 s of one core a value.\n"
    "\n",
    "\n"
    "exit status: 0 scanned (whatever the verdicts), 1 a failure, 2 bad input,\n"
    "130 interrupted (143 SIGTERM; nothing is written).\n",
    NULL, NULL,
    scan_opts, sizeof scan_opts / sizeof scan_opts[0],
    ARG(gait), 1, "gait file", ARG(sets), ARG(n_sets), 0,
};

void usage_scan(FILE *f)
{
    opt_usage(&scan_command, f);
}

static int progress(void *user, const scan_point *pts, int n)
{
    const scan_args *a = user;
    const scan_point *p = &pts[n - 1];
    fprintf(stderr, "horse scan: %s = %g%s: %s", a->vary, p->value, p->bisected ? " (bisection)" : "",
            scan_verdict_name(p->verdict));
    if (p->verdict <= SCAN_UNVERIFIED)
        fprintf(stderr, ", max |multiplier| %.4f and %.4f, %s", p->est[0].max_modulus,
                p->est[1].max_modulus, stride_modes_kind(p->est[0].re[0], p->est[0].im[0]));
    else
        fprintf(stderr, ": %s", p->why);
    fprintf(stderr, "\n");
    return 0;
}

static void write_csv(FILE *f, const scan_args *a, int argc, char **argv, const horse_config *cfg,
                      const scan_point *pts, int n)
{
    char head[512];
    snprintf(head, sizeof head,
             "the leading multiplier from simulated strides at each value of %s (docs/orbit.md, "
             "\"The stability map\"); gait speed %.9g m/s; %d strides fitted a run, accuracy "
             "%g, both estimates disturbed by %g, agreement %g",
             a->vary, cfg->gait.speed, a->strides, a->accuracy, a->eps, a->tolerance);
    out_provenance(f, argc, argv, head);
    fprintf(f, "point,speed_m_per_s,value,verdict,bisected,from");
    for (int j = 0; j < 2; j++)
        fprintf(f, ",max_modulus_%c,lead_re_%c,lead_im_%c,kind_%c,fit_residual_%c,modes_%c",
                'a' + j, 'a' + j, 'a' + j, 'a' + j, 'a' + j, 'a' + j);
    for (int k = 0; k < SCAN_SETTLE_STEPS; k++)
        fprintf(f, ",settle_diff_%d", k + 1);
    fprintf(f, ",first_diff_a");
    for (int i = 0; i < HORSE_NQ - 1; i++)
        fprintf(f, ",mode_%s", stride_modes_coordinate(i));
    fprintf(f, ",why\n");
    for (int k = 0; k < n; k++) {
        const scan_point *p = &pts[k];
        fprintf(f, "%d,%.9g,%.9g,%s,%d,%d", k, cfg->gait.speed, p->value,
                scan_verdict_name(p->verdict), p->bisected, p->from);
        for (int j = 0; j < 2; j++) {
            const stride_modes *m = &p->est[j];
            if (m->rank > 0)
                fprintf(f, ",%.8g,%.8g,%.8g,%s,%.3e,%d", m->max_modulus, m->re[0], fabs(m->im[0]),
                        stride_modes_kind(m->re[0], m->im[0]), m->fit_residual, m->rank);
            else
                fprintf(f, ",nan,nan,nan,,nan,0");
        }
        /* The reason has no commas or quotes to escape: the library writes it. */
        char why[sizeof p->why];
        snprintf(why, sizeof why, "%s", p->why);
        for (char *c = why; *c; c++)
            if (*c == ',' || *c == '"' || *c == '\n')
                *c = ';';
        for (int k = 0; k < SCAN_SETTLE_STEPS; k++)
            fprintf(f, ",%.3e", p->settle_diff[k]);
        fprintf(f, ",%.3e", p->est[0].rank > 0 ? p->est[0].first_diff : NAN);
        for (int i = 0; i < HORSE_NQ - 1; i++)
            fprintf(f, ",%.3f", p->est[0].rank > 0 ? p->est[0].lead_mode[i] : NAN);
        fprintf(f, ",%s\n", why);
    }
}

/* The state at the first hind1 touchdown after `transient` s from the gait's start
 * (the start itself when transient is 0). */
static int start_state(const horse_config *cfg, double accuracy, double transient,
                       horse_state *s)
{
    horse_config fine = stride_map_at_accuracy(cfg, accuracy);
    char err[512];
    horse_sim *sim = horse_sim_create(&fine, err, sizeof err);
    if (!sim) {
        fprintf(stderr, "horse scan: %s\n", err);
        return HORSE_EXIT_BAD_INPUT;
    }
    horse_sim_initial_state(sim, s);
    int rc = HORSE_EXIT_OK;
    if (transient > 0) {
        horse_state e;
        horse_result r;
        int st = horse_sim_advance(sim, s, transient, HORSE_UNTIL_TIME, &e, NULL, NULL, &r);
        if (st == HORSE_COMPLETED)
            st = horse_sim_advance(sim, &e, STRIDE_LIMIT, HORSE_UNTIL_HIND1_TOUCHDOWN, s, NULL,
                                   NULL, &r);
        if (st != HORSE_STOPPED) {
            fprintf(stderr, "horse scan: --transient %g: %s (%s at t = %.4f s)\n", transient,
                    r.reason, horse_status_name(st), r.t_end);
            rc = st == HORSE_FELL ? HORSE_EXIT_FELL : HORSE_EXIT_FAILURE;
        }
    }
    horse_sim_destroy(sim);
    return rc;
}

int cmd_scan(int argc, char **argv)
{
    scan_args a;
    memset(&a, 0, sizeof a);
    scan_settings set = scan_default_settings();
    a.min = a.max = a.step = NAN;
    a.strides = set.strides;
    a.accuracy = set.accuracy;
    a.eps = set.eps;
    a.tolerance = set.tolerance;
    int npos = 0;
    int rc = opt_parse(&scan_command, &a, argc, argv, &npos);
    if (rc)
        return rc;
    if (a.help) {
        usage_scan(stdout);
        return HORSE_EXIT_OK;
    }
    if (npos != 1)
        return opt_bad_usage(&scan_command, "%s", "one gait file is required");
    if (!a.vary || isnan(a.min) || isnan(a.max) || isnan(a.step))
        return opt_bad_usage(&scan_command, "%s", "--vary, --min, --max and --step are required");
    if (!(a.min <= a.max))
        return opt_bad_usage(&scan_command, "%s", "--min must not exceed --max");
    char section[64], key[64];
    const char *dot = strchr(a.vary, '.');
    const horse_param *p = NULL;
    if (dot && dot - a.vary < (long)sizeof section && strlen(dot + 1) < sizeof key) {
        snprintf(section, sizeof section, "%.*s", (int)(dot - a.vary), a.vary);
        snprintf(key, sizeof key, "%s", dot + 1);
        p = horse_param_find(section, key);
    }
    if (!p || p->type != HORSE_PARAM_DOUBLE) {
        fprintf(stderr, "horse scan: --vary %s: no number key of that name (horse params "
                        "lists them)\n", a.vary);
        return HORSE_EXIT_BAD_INPUT;
    }
    horse_config cfg;
    rc = cli_load_config("scan", a.gait, a.sets, a.n_sets, 0, &cfg);
    if (rc)
        return rc;
    double v0 = horse_param_double(p, &cfg);
    if (!(a.min <= v0 && v0 <= a.max)) {
        fprintf(stderr, "horse scan: %s: %s = %g lies outside --min %g --max %g\n", a.gait,
                a.vary, v0, a.min, a.max);
        return HORSE_EXIT_BAD_INPUT;
    }
    /* Both ends of the grid in the key's range before any work. */
    for (int e = 0; e < 2; e++) {
        horse_config c = cfg;
        *(double *)((char *)&c + p->offset) = e ? a.max : a.min;
        if (!horse_param_in_range(p, &c)) {
            char range[128];
            horse_param_range(p, range, sizeof range);
            fprintf(stderr, "horse scan: %s %g: %s must lie in %s\n", e ? "--max" : "--min",
                    e ? a.max : a.min, a.vary, range);
            return HORSE_EXIT_BAD_INPUT;
        }
    }
    if (cli_check_output("scan", NULL, 0, NULL, a.out))
        return HORSE_EXIT_BAD_INPUT;
    set.param = p;
    set.strides = a.strides;
    set.accuracy = a.accuracy;
    set.eps = a.eps;
    set.tolerance = a.tolerance;
    set.refine = a.refine;

    interrupt_install();
    horse_state start;
    if ((rc = start_state(&cfg, a.accuracy, a.transient, &start)))
        return rc;
    static scan_point pts[PARAM_SCAN_MAX];
    int n = 0;
    char err[1024] = "";
    rc = param_scan(&cfg, &start, &set, a.min, a.max, a.step, pts, &n, progress, &a, err,
                    sizeof err);
    if (rc > 128) {
        fprintf(stderr, "horse scan: interrupted after %d values; nothing written\n", n);
        return rc;
    }
    if (rc) {
        fprintf(stderr, "horse scan: %s: %s\n", a.gait, err);
        return rc;
    }
    out_file o;
    if (out_file_open(&o, NULL, a.out ? a.out : "-", err, sizeof err)) {
        fprintf(stderr, "horse scan: %s\n", err);
        return HORSE_EXIT_FAILURE;
    }
    write_csv(o.f, &a, argc, argv, &cfg, pts, n);
    if (out_file_commit(&o, err, sizeof err)) {
        fprintf(stderr, "horse scan: %s\n", err);
        return HORSE_EXIT_FAILURE;
    }
    return HORSE_EXIT_OK;
}
