/* `horse cut`: the largest ground-stiffness cut a gait survives (the
 * paper's section 2.4.4: 20 % and more at every speed), by a scan and a
 * bisection; with --disturbance, the largest push, pull or step down
 * instead (the robustness maps). */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "interrupt.h"
#include "commands.h"
#include "fork_trials.h"
#include "options.h"
#include "out_file.h"
#include "recovery.h"
#include "reference.h"
#include "run_record.h"

#define OUTPUT_INTERVAL 0.002   /* s, as horse check */
#define MAX_TRIALS 64
#define SCAN_STEPS 10

/* What is disturbed at the change ([ground] change_time, model/horse.h), and
 * the magnitude's unit, default largest trial and tolerance. */
enum kind { KIND_STIFFNESS, KIND_PUSH, KIND_PULL, KIND_STEP, N_KINDS };
typedef struct kind_info {
    const char *name, *unit, *what;
    double max, tolerance, limit;   /* defaults; limit: the largest --max allowed */
} kind_info;
static const kind_info kinds[N_KINDS] = {
    { "stiffness", "fraction", "cut of k_z and k_x", 0.9, 0.02, 0.99 },
    { "push", "m/s", "forward push (velocity added)", 2.0, 0.05, 10.0 },
    { "pull", "m/s", "backward push (velocity taken)", 2.0, 0.05, 10.0 },
    { "step", "m", "step down", 0.3, 0.005, 1.0 },
};


#define MAX_GAITS 64

typedef struct cut_args {
    const char *gaits[MAX_GAITS];
    int n_gaits;
    const char *out;
    const char *disturbance;    /* a kinds[] name, NULL: stiffness */
    const char *sets[CLI_MAX_SETS];
    int n_sets;
    int kind;                   /* enum kind */
    double cut_time, tolerance, max;
    int window, max_cycles;
    int no_fork;
    int help;
} cut_args;

#define ARG(field) offsetof(cut_args, field)

static const opt cut_opts[] = {
    { "--out", OPT_STRING, ARG(out), 0, 0, 0, "FILE.csv", "a file name", NULL,
      "one row per gait (temporary file, then rename); every\n"
      "trial is listed in its comment lines" },
    { "--disturbance", OPT_STRING, ARG(disturbance), 0, 0, 0, "KIND", NULL, NULL, NULL },
    { "--cut-time", OPT_NUMBER, ARG(cut_time), 0, 1e4, 0, "S", "a time", "s",
      "requested time of the cut (default 5 s: after the\n"
      "transient that horse check skips)" },
    { "--window", OPT_INTEGER, ARG(window), 3, 200, 0, "N", "a whole number", NULL,
      "cycles in the stability test (default 20)" },
    { "--max-cycles", OPT_INTEGER, ARG(max_cycles), 0, 200, 0, "M", "a whole number", NULL,
      "latest recovery, cycles after the cut (default 20)" },
    { "--tolerance", OPT_NUMBER, ARG(tolerance), 1e-4, 10, 0, "X", "a number", NULL,
      "bisection stops when the bracket is narrower" },
    { "--max", OPT_NUMBER, ARG(max), 1e-3, 10, 0, "X", "a number", NULL,
      "largest disturbance tried (cut: at most 0.99)" },
    { "--set", OPT_SET, 0, 0, 0, 0, "S.K=V", NULL, NULL,
      "override one key in every gait (repeatable)" },
    { "--no-fork", OPT_FLAG, ARG(no_fork), 0, 0, 0, NULL, NULL, NULL,
      "run every trial from t = 0 in this process (slower;\n"
      "the same results, bit for bit)" },
    { "--help", OPT_HELP, ARG(help), 0, 0, 0, NULL, NULL, NULL, "this text" },
};

static const opt_command cut_command = {
    "cut",
    "usage: horse cut GAIT.ini... --out FILE.csv [--disturbance KIND]\n"
    "                 [--cut-time S] [--window N] [--max-cycles M]\n"
    "                 [--tolerance X] [--max X] [--set section.key=value]...\n"
    "                 [--no-fork]\n"
    "\n"
    "For each gait, the largest cut of the ground stiffness (a fraction of the\n"
    "gait's [ground] k_z, applied to k_z and k_x at the first moment after S with\n"
    "every foot out of the ground, and kept) after which the horse finds a new\n"
    "stable limit cycle, as the paper counts success (section 2.4.4): a window of\n"
    "N cycles, starting at most M cycles after the cut, that passes the paper's\n"
    "stability test (footnote 5; experiments/lib/recovery.h). Found for two criteria:\n"
    "strict (also every cycle of the window clean, as horse check) and the paper's\n"
    "test alone (columns *_paper); a trial serves both. The gait must first pass\n"
    "the criterion without a cut (the baseline: a change to nothing at the same\n"
    "moment). The cuts tried go up in tenths\n"
    "of --max to the first that fails, then bisect below it down to --tolerance:\n"
    "every tenth below the result survived (survival need not be monotone, so a\n"
    "larger cut may survive again). Also tried on their own: the paper's 20 %\n"
    "and the Fig. 7 cut (964 -> 698 kN/m, 27.6 %).\n"
    "\n"
    "--disturbance KIND makes the same search for another disturbance, at the\n"
    "same moment, the ground stiffness unchanged, for the strict criterion only\n"
    "(each trial's comment line still gives both; defaults: --max, --tolerance):\n"
    "  stiffness  the cut above, a fraction (0.9, 0.02)\n"
    "  push       forward velocity added to the whole horse, m/s (2, 0.05)\n"
    "  pull       the same backward, m/s (2, 0.05)\n"
    "  step       the ground falls by this, a step down crossed in the air, m\n"
    "             (0.3, 0.005)\n"
    "\n"
    "Every trial runs the same first S s or more, up to its disturbance: one\n"
    "process runs that part once and forks there, one child a trial, so a trial\n"
    "costs only its run after the disturbance (--no-fork: each from t = 0).\n"
    "\n",
    "\n"
    "Columns: gait, speed_m_s, k_ground_n_per_m, cut_time_s; then for the strict\n"
    "criterion and again with the suffix _paper: baseline_stable, largest_cut\n"
    "(fraction; nan without a stable baseline), first_failed_cut, failed_by (fell,\n"
    "unstable or none), survived_20pct, recovery_cycles_20pct, survived_fig7,\n"
    "recovery_cycles_fig7 (-1: not recovered); then trials, paper_cut.\n"
    "With a push, pull or step: gait, speed_m_s, disturbance, unit, cut_time_s;\n"
    "then baseline_stable, largest, first_failed, failed_by (strict), trials.\n"
    "\n"
    "exit status: 0 done (whatever the gaits survived), 2 bad input, 1 failure,\n"
    "130 interrupted.\n",
    NULL, NULL,
    cut_opts, sizeof cut_opts / sizeof cut_opts[0],
    ARG(gaits), MAX_GAITS, "gait file", ARG(sets), ARG(n_sets), 0,
};

void usage_cut(FILE *f)
{
    opt_usage(&cut_command, f);
}

static int parse_args(int argc, char **argv, cut_args *a)
{
    memset(a, 0, sizeof *a);
    a->cut_time = 5.0;
    a->tolerance = a->max = NAN;    /* the kind's defaults */
    a->window = 20;
    a->max_cycles = 20;
    int rc = opt_parse(&cut_command, a, argc, argv, &a->n_gaits);
    if (rc)
        return rc;
    a->kind = a->disturbance ? -1 : KIND_STIFFNESS;
    for (int k = 0; k < N_KINDS && a->disturbance; k++)
        if (strcmp(a->disturbance, kinds[k].name) == 0)
            a->kind = k;
    if (a->kind < 0)
        return opt_bad_usage(&cut_command,
                             "--disturbance: '%s' is not stiffness, push, pull or step",
                             a->disturbance);
    if (a->help)
        return HORSE_EXIT_OK;
    if (a->n_gaits == 0)
        return opt_bad_usage(&cut_command, "%s", "no gait file given");
    if (!a->out)
        return opt_bad_usage(&cut_command, "%s", "--out FILE.csv is required");
    const kind_info *k = &kinds[a->kind];
    if (isnan(a->max))
        a->max = k->max;
    if (isnan(a->tolerance))
        a->tolerance = k->tolerance;
    char what[96];
    snprintf(what, sizeof what, "%s is at most %g %s", k->name, k->limit, k->unit);
    if (a->max > k->limit)
        return opt_bad_usage(&cut_command, "--max: a %s", what);
    snprintf(what, sizeof what, "%g %s", 0.5 * a->max, k->unit);
    if (a->tolerance > 0.5 * a->max)
        return opt_bad_usage(&cut_command, "--tolerance: at most half of --max (%s)", what);
    return HORSE_EXIT_OK;
}

/* Criteria: 0 the paper's test alone (no significant trend), 1 strict (also
 * every cycle of the window clean, as horse check). */
#define N_CRIT 2
#define CRIT_STRICT 1
static const char *const crit_suffix[N_CRIT] = { "_paper", "" };

/* The criteria searched for a largest value, strict first: both for the paper's
 * stiffness cut; for a push, pull or step only the strict one (each trial still
 * records both), since a second bisection about doubles the trials. */
static int lowest_crit(int kind)
{
    return kind == KIND_STIFFNESS ? 0 : CRIT_STRICT;
}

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

/* A trial's gait: the change `cut` at the first all-feet-up moment after
 * --cut-time. The baseline (cut = 0) makes a change that changes nothing
 * there, so that it shares the trials' run up to it. */
static horse_config trial_config(const cut_args *a, const horse_config *base, double cut)
{
    horse_config cfg = *base;
    cfg.ground.change_time = a->cut_time;
    cfg.ground.k_after = cfg.ground.k_z;
    cfg.ground.push_vx = cfg.ground.step_down = 0.0;
    switch (a->kind) {
    case KIND_STIFFNESS: cfg.ground.k_after = (1.0 - cut) * cfg.ground.k_z; break;
    case KIND_PUSH: cfg.ground.push_vx = cut; break;
    case KIND_PULL: cfg.ground.push_vx = -cut; break;
    case KIND_STEP: cfg.ground.step_down = cut; break;
    }
    return cfg;
}

/* The trials of one gait share the run up to the change
 * (experiments/lib/fork_trials.h): the template runs the gait with the change
 * time and no change, and each trial makes its own change there. */
typedef struct gait_trials {
    const cut_args *a;
    const horse_config *base;
    trial_ctx x;                /* the template's, carried into each trial */
    fork_trials *ft;            /* NULL until the first trial with a change */
    fork_trial_ops ops;         /* set_change and forked_result, on this */
} gait_trials;

static double trial_end_time(const cut_args *a)
{
    return a->cut_time + (a->max_cycles + a->window + 3) * 1.5 * REF_CYCLE_TIME;
}

static void trial_from_run(const run_record *rec, trial_ctx *x, double cut, trial *t)
{
    x->seen = -1;
    examine(rec, x);
    memset(t, 0, sizeof *t);
    t->cut = cut;
    t->fell = rec->result.status == HORSE_FELL;
    for (int c = 0; c < N_CRIT; c++) {
        t->survived[c] = x->found[c] >= 0;
        t->recovery[c] = x->found[c] >= 0 ? x->found[c] - x->from : -1;
    }
    t->t_change = recovery_change_time(rec, x->a->cut_time);
    t->t_end = rec->result.t_end;
}

/* In a forked trial, at the change: the same change trial_config makes. */
static void set_change(horse_ground_change *c, double cut, void *user)
{
    const gait_trials *g = user;
    horse_config cfg = trial_config(g->a, g->base, cut);
    c->k_after = cfg.ground.k_after;
    c->push_vx = cfg.ground.push_vx;
    c->step_down = cfg.ground.step_down;
}

static void forked_result(const run_record *rec, double cut, void *out, void *user)
{
    gait_trials *g = user;
    trial_from_run(rec, &g->x, cut, out);
}

/* The template of the gait's forked trials: the run with the change time and
 * no change (its record is the template process's own from here). */
static int start_template(gait_trials *g, char *err, size_t errlen)
{
    const cut_args *a = g->a;
    run_record rec;
    if (run_record_init(&rec, 0) != 0) {
        snprintf(err, errlen, "out of memory");
        return HORSE_EXIT_FAILURE;
    }
    g->x = (trial_ctx){ a, 0, 0, { -1, -1 }, -1 };
    rec.stop = examine;
    rec.stop_user = &g->x;
    horse_config cfg = trial_config(a, g->base, 0.0);
    g->ops = (fork_trial_ops){ set_change, forked_result, sizeof(trial), g };
    g->ft = fork_trials_start(&rec, &cfg, trial_end_time(a), &g->ops, err, errlen);
    run_record_free(&rec);
    return g->ft ? 0 : HORSE_EXIT_FAILURE;
}

static int run_trial(gait_trials *g, double cut, trial *t, char *err, size_t errlen)
{
    const cut_args *a = g->a;
    horse_config cfg = trial_config(a, g->base, cut);
    if (horse_config_check(&cfg, err, errlen) != 0)
        return HORSE_EXIT_BAD_INPUT;
    if (!a->no_fork) {
        int rc = g->ft ? 0 : start_template(g, err, errlen);
        return rc ? rc : fork_trials_run(g->ft, cut, t, err, errlen);
    }
    run_record rec;
    if (run_record_init(&rec, 0) != 0) {
        snprintf(err, errlen, "out of memory");
        return HORSE_EXIT_FAILURE;
    }
    trial_ctx x = { a, 0, 0, { -1, -1 }, -1 };
    rec.stop = examine;
    rec.stop_user = &x;
    int rc = run_record_run(&rec, &cfg, trial_end_time(a), err, errlen);
    if (rc == 0)
        trial_from_run(&rec, &x, cut, t);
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
static int try_cut(gait_trials *gt, gait_result *g, double cut, trial *out, char *err,
                   size_t errlen)
{
    for (int j = 0; j < g->n_trials; j++)
        if (g->trials[j].cut == cut) {
            *out = g->trials[j];
            return 0;
        }
    trial t;
    int rc = run_trial(gt, cut, &t, err, errlen);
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

/* The largest disturbance survived, by one criterion. */
static int largest_survived(gait_trials *gt, gait_result *g, int c, char *err, size_t errlen)
{
    const cut_args *a = gt->a;
    crit_result *r = &g->crit[c];
    r->largest = r->first_failed = NAN;
    r->failed_by = "none";
    r->recovery20 = r->recovery7 = -1;
    trial t, t20, t7;
    int rc;
    if ((rc = try_cut(gt, g, 0.0, &t, err, errlen)))
        return rc;
    r->baseline = t.survived[c];
    if (!r->baseline) {
        r->failed_by = why(&t);
        return 0;
    }
    /* The paper's two cuts, reported on their own. */
    if (a->kind == KIND_STIFFNESS) {
        if ((rc = try_cut(gt, g, REF_CUT_SURVIVED, &t20, err, errlen)))
            return rc;
        if ((rc = try_cut(gt, g, 1.0 - REF_GROUND_SOFT / REF_GROUND_STIFF, &t7, err, errlen)))
            return rc;
        r->survived20 = t20.survived[c];
        r->recovery20 = t20.recovery[c];
        r->survived7 = t7.survived[c];
        r->recovery7 = t7.recovery[c];
    }
    /* Up in steps of --max / SCAN_STEPS to the first failure, then bisection
     * below it: survival need not be monotone (a gait can fall at 10 cm and
     * survive 15 cm), and so every step tried below the result survived. */
    double lo = 0.0, hi = NAN;
    const char *failed_by = "none";
    for (int k = 1; k <= SCAN_STEPS && !isfinite(hi); k++) {
        double x = a->max * k / SCAN_STEPS;
        if ((rc = try_cut(gt, g, x, &t, err, errlen)))
            return rc;
        if (t.survived[c]) {
            lo = x;
        } else {
            hi = x;
            failed_by = why(&t);
        }
    }
    if (!isfinite(hi)) {
        r->largest = a->max;
        return 0;
    }
    while (hi - lo > a->tolerance) {
        double mid = 0.5 * (lo + hi);
        if ((rc = try_cut(gt, g, mid, &t, err, errlen)))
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
    gait_trials gt = { .a = a, .base = &cfg };
    for (int c = N_CRIT - 1; c >= lowest_crit(a->kind) && rc == 0; c--)
        rc = largest_survived(&gt, g, c, err, errlen);
    fork_trials_stop(gt.ft);
    return rc;
}

static void num(FILE *f, double v)
{
    if (isfinite(v))
        fprintf(f, ",%.4g", v);
    else
        fputs(",nan", f);
}

/* The paper's table: one row per gait, the stiffness cut's own columns. */
static void write_cut_rows(FILE *f, const cut_args *a, const gait_result *res)
{
    fputs("gait,speed_m_s,k_ground_n_per_m,cut_time_s", f);
    for (int c = N_CRIT - 1; c >= 0; c--) {
        const char *x = crit_suffix[c];
        fprintf(f, ",baseline_stable%s,largest_cut%s,first_failed_cut%s,failed_by%s,"
                   "survived_20pct%s,recovery_cycles_20pct%s,survived_fig7%s,"
                   "recovery_cycles_fig7%s",
                x, x, x, x, x, x, x, x);
    }
    fputs(",trials,paper_cut\n", f);
    for (int g = 0; g < a->n_gaits; g++) {
        const gait_result *r = &res[g];
        fprintf(f, "%s,%g,%g,%g", r->gait, r->speed, r->k_ground, a->cut_time);
        for (int c = N_CRIT - 1; c >= 0; c--) {
            const crit_result *q = &r->crit[c];
            fprintf(f, ",%d", q->baseline);
            num(f, q->largest);
            num(f, q->first_failed);
            fprintf(f, ",%s,%d,%d,%d,%d", q->failed_by, q->survived20, q->recovery20,
                    q->survived7, q->recovery7);
        }
        fprintf(f, ",%d,%g\n", r->n_trials, REF_CUT_SURVIVED);
    }
}

/* A push, pull or step: the magnitude in its unit, the strict criterion only. */
static void write_disturbance_rows(FILE *f, const cut_args *a, const gait_result *res)
{
    fputs("gait,speed_m_s,disturbance,unit,cut_time_s,baseline_stable,largest,first_failed,"
          "failed_by,trials\n", f);
    for (int g = 0; g < a->n_gaits; g++) {
        const gait_result *r = &res[g];
        fprintf(f, "%s,%g,%s,%s,%g", r->gait, r->speed, kinds[a->kind].name,
                kinds[a->kind].unit, a->cut_time);
        const crit_result *q = &r->crit[CRIT_STRICT];
        fprintf(f, ",%d", q->baseline);
        num(f, q->largest);
        num(f, q->first_failed);
        fprintf(f, ",%s,%d\n", q->failed_by, r->n_trials);
    }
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
    if (cli_check_output("cut", a.gaits, a.n_gaits, NULL, a.out))
        return HORSE_EXIT_BAD_INPUT;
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
    const kind_info *k = &kinds[a.kind];
    char head[512];
    snprintf(head, sizeof head,
             "%s requested at t = %g s; success: a %d-cycle window passing the stability test\n"
             "(footnote 5, p < %.2g, every cycle clean) starting at most %d cycles after it;\n"
             "scan in tenths of %g, then bisection to %g %s%s",
             k->what, a.cut_time, a.window, RECOVERY_ALPHA, a.max_cycles, a.max, a.tolerance,
             k->unit,
             a.kind == KIND_STIFFNESS ? "; paper_cut: 20 % or more survived at every speed [paper]"
                                      : "");
    out_provenance(o.f, argc, argv, head);
    for (int g = 0; g < a.n_gaits; g++)
        for (int j = 0; j < res[g].n_trials; j++) {
            const trial *t = &res[g].trials[j];
            fprintf(o.f, "# trial %s %s %.4f %s: %s", res[g].gait, k->name, t->cut, k->unit,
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
    if (a.kind == KIND_STIFFNESS)
        write_cut_rows(o.f, &a, res);
    else
        write_disturbance_rows(o.f, &a, res);
    if (out_file_commit(&o, err, sizeof err) != 0) {
        fprintf(stderr, "horse cut: %s\n", err);
        free(res);
        return HORSE_EXIT_FAILURE;
    }
    for (int g = 0; g < a.n_gaits; g++) {
        const gait_result *r = &res[g];
        for (int c = N_CRIT - 1; c >= lowest_crit(a.kind); c--) {
            const crit_result *q = &r->crit[c];
            const char *name = c ? "strict" : "paper's test";
            if (!q->baseline)
                printf("cut: %s (%s): no stable limit cycle undisturbed (%s); nothing tried\n",
                       r->gait, name, q->failed_by);
            else if (a.kind != KIND_STIFFNESS)
                printf("cut: %s (%s): survives a %s of %.3g %s (fails at %.3g: %s)\n", r->gait,
                       name, k->name, q->largest, k->unit, q->first_failed, q->failed_by);
            else
                printf("cut: %s (%s): survives a cut of %.0f %% (fails at %.0f %%: %s); 20 %%: %s; "
                       "Fig. 7's 27.6 %%: %s\n",
                       r->gait, name, 100 * q->largest, 100 * q->first_failed, q->failed_by,
                       q->survived20 ? "yes" : "no", q->survived7 ? "yes" : "no");
        }
    }
    free(res);
    return HORSE_EXIT_OK;
}
