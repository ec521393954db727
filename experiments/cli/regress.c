/* `horse regress`: numerical regression of the committed gaits. --write
 * runs each gait with the binary's settings and records its gait metrics
 * and energy residual, each with a tolerance derived from the integration
 * error (below), in tests/reference/results.csv; without --write it reruns
 * every gait of such a file and fails naming each quantity that moved
 * beyond its tolerance. docs/regression.md explains the file and the
 * tolerance.
 *
 * The tolerance. Two builds of the same source (another compiler, another
 * libm or Simbody build, other optimisation) differ in roundoff only, but a
 * roundoff change flips, sooner or later, one accept/reject decision of the
 * adaptive step control; from there on the run takes other, equally valid
 * steps, and its result differs from ours by about the integration error at
 * the accuracy A we run at, not by roundoff. (On a stable limit cycle the
 * difference does not grow: the metrics are means over the cycles.) So the
 * tolerance of a quantity Q is made of two measured numbers:
 *   E = |Q(A) - Q(A / 10)|, the integration error of Q at A (the
 *       work-precision study, horse precision, shows Q(A / 10) is ten or
 *       more times closer to the converged value; at a fixed step h: Q(h/2));
 *   S = max |Q_k - Q(A)| over PERTURBATIONS runs whose initial vertical
 *       velocity is changed by k x PERTURB_VZ (k = 1, 2, ...): a roundoff-size
 *       change, which is what another build makes; S is the scatter that
 *       such a change leaves in Q (docs/regression.md: 1e-6 to 2e-5 relative,
 *       sometimes more than E);
 *   tol = SAFETY x max(E, S), SAFETY = 3: a new build is one more draw of
 *       that scatter, and 3 times the largest of the draws seen covers it,
 *   and never below FLOOR_REL x |Q(A)| (see its definition).
 * gcc 12 and clang 14 builds give bit-identical results here (the floating
 * point work is in the shared Simbody library, and x86-64 code has no fused
 * multiply-add by default); the tolerance is for the builds that do not. */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stddef.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "csv_read.h"
#include "gait_metrics.h"
#include "interrupt.h"
#include "orbit_core.h"
#include "options.h"
#include "out_file.h"

#define TRANSIENT 5.0           /* s, as horse check */
#define CYCLES 20
#define SAFETY 3.0
#define PERTURBATIONS 4
#define PERTURB_VZ 1e-12        /* m/s, against about 0.16 m/s: a few units of roundoff */
/* The smallest relative tolerance, a backstop for a quantity that E and S
 * both happen to leave unmoved: a tenth of the smallest scatter seen. */
#define FLOOR_REL 1e-7
#define MAX_GAITS 64
#define DEFAULT_GAIT_DIR "experiments/gaits"


/* The quantities. To add one: a row here with required = 0 (files written
 * before it lack its column) and its value in value(). */
typedef struct quantity {
    const char *column;
    int required;               /* a results file must have the column */
} quantity;

static const quantity quantities[] = {
    { "stride_frequency_hz", 1 },
    { "mean_speed_m_per_s", 1 },
    { "contact_time_s", 1 },
    { "apex_height_m", 1 },
    { "energy_residual", 1 },
    { "floquet_max_abs", 0 },
};
#define N_Q ((int)(sizeof quantities / sizeof quantities[0]))
/* The last quantity comes from the limit cycle (horse orbit), not the run. */
#define Q_FLOQUET (N_Q - 1)

/* A gait's quantities: the run's metrics, and the limit cycle's largest
 * non-trivial Floquet multiplier modulus (NAN when not computed). */
typedef struct measured {
    gait_metrics m;
    double floquet;
} measured;

static double value(const measured *v, int q)
{
    switch (q) {
    case 0: return v->m.stride_frequency;
    case 1: return v->m.mean_speed;
    case 2: return v->m.contact_time;
    case 3: return v->m.apex_height;
    case 4: return v->m.energy_residual;
    case Q_FLOQUET: return v->floquet;
    default: return NAN;
    }
}

/* Columns that are not quantities. */
static const char *const setting_columns[] = { "gait", "integrator", "accuracy", "fixed_step_s" };

typedef struct regress_args {
    const char *write;
    const char *results;
    const char *gait_dir;
    const char *gaits[MAX_GAITS];
    int n_gaits;
    int no_orbit;               /* skip floquet_max_abs (test_orbit checks it) */
    int verbose, help;
} regress_args;

#define ARG(field) offsetof(regress_args, field)

static const opt regress_opts[] = {
    { "--write", OPT_STRING, ARG(write), 0, 0, 0, "FILE", "a file name", NULL,
      "compute and write FILE (temporary file, renamed)" },
    { "--gait-dir", OPT_STRING, ARG(gait_dir), 0, 0, 0, "DIR", "a directory", NULL,
      "where the gait files of RESULTS.csv are" },
    { "--no-orbit", OPT_FLAG, ARG(no_orbit), 0, 0, 0, NULL, NULL, NULL,
      "do not check floquet_max_abs (test_orbit checks it from\n"
      "its own orbit run); with --write, do not compute it (its\n"
      "cells stay empty)" },
    { "--verbose", OPT_FLAG, ARG(verbose), 0, 0, 0, NULL, NULL, NULL,
      "print every comparison, not only failures" },
    { "--help", OPT_HELP, ARG(help), 0, 0, 0, NULL, NULL, NULL,
      "this text" },
};

static void regress_synopsis(FILE *f)
{
    fprintf(f,
            "usage: horse regress --write RESULTS.csv GAIT.ini...\n"
            "       horse regress RESULTS.csv [--gait-dir DIR] [--verbose]\n"
            "\n"
            "Numerical regression check of gaits (docs/regression.md).\n"
            "\n"
            "--write runs each gait with its file's settings (the binary's defaults unless\n"
            "the file has a [sim] section) over the %d cycles `horse check` tests (starting\n"
            "after %g s), and writes one row a gait: its stem, integrator, accuracy and\n"
            "fixed step, then each quantity Q with its tolerance tol_Q:\n"
            "  stride_frequency_hz, mean_speed_m_per_s, contact_time_s (a foot's time in\n"
            "  the ground a cycle, mean over limbs and cycles), apex_height_m (mean\n"
            "  highest centre of mass a cycle), energy_residual (max |energy_balance| over\n"
            "  the run / net actuator work at its end), floquet_max_abs (the largest\n"
            "  non-trivial Floquet multiplier modulus of the limit cycle, horse orbit\n"
            "  --transient %g --average %d --segments %d; where it fails, with 8 segments,\n"
            "  then horse orbit's defaults).\n"
            "tol_Q = %g max(|Q(A) - Q(A/10)|, S) (at a fixed step h: Q(h/2)), at least\n"
            "%g |Q|, with S the largest change of Q over %d runs whose initial vertical\n"
            "velocity is moved by a roundoff-size k x %g m/s: how far two builds that\n"
            "differ in roundoff can disagree (regress.c derives it). It runs each gait\n"
            "%d times; floquet_max_abs has E = |Q(%g) - Q(%g)| at those orbit accuracies\n"
            "and no S (the cycle does not depend on the start).\n"
            "\n"
            "Without --write: for every row of RESULTS.csv, reruns DIR/STEM.ini (DIR\n"
            "default %s) and compares each quantity with the file's; a column\n"
            "this binary does not compute (a later quantity) is named and skipped, and a\n"
            "quantity the file lacks is skipped, except the first five.\n"
            "\n",
            CYCLES, TRANSIENT, ORBIT_REGRESS_TRANSIENT, ORBIT_REGRESS_AVERAGE,
            ORBIT_REGRESS_SEGMENTS, SAFETY, FLOOR_REL, PERTURBATIONS, PERTURB_VZ, 2 + PERTURBATIONS,
            ORBIT_ACCURACY, 10 * ORBIT_ACCURACY, DEFAULT_GAIT_DIR);
}

static void regress_epilog(FILE *f)
{
    fprintf(f,
            "\n"
            "exit status: 0 every quantity within its tolerance (or written), 1 some\n"
            "quantity moved, a run failed or gave fewer than %d cycles (each is named),\n"
            "2 bad input (command line, RESULTS.csv, a gait file missing or invalid, or\n"
            "settings that differ from the file's: regenerate it with make reference),\n"
            "130 interrupted.\n",
            CYCLES);
}

static const opt_command regress_command = {
    "regress", NULL, NULL,
    regress_synopsis, regress_epilog,
    regress_opts, sizeof regress_opts / sizeof regress_opts[0],
    ARG(gaits), MAX_GAITS, "file", 0, 0, 0,
};

void usage_regress(FILE *f)
{
    opt_usage(&regress_command, f);
}

static int parse_args(int argc, char **argv, regress_args *a)
{
    memset(a, 0, sizeof *a);
    int rc = opt_parse(&regress_command, a, argc, argv, &a->n_gaits);
    if (rc)
        return rc;
    if (a->help)
        return HORSE_EXIT_OK;
    if (a->write) {
        if (a->gait_dir)
            return opt_bad_usage(&regress_command, "%s",
                                 "--gait-dir is for checking; --write takes the gait files");
        if (a->n_gaits == 0)
            return opt_bad_usage(&regress_command, "%s", "--write needs the gait files");
    } else {
        if (a->n_gaits != 1)
            return opt_bad_usage(&regress_command, "%s",
                                 "give one RESULTS.csv to check (or --write FILE GAIT.ini...)");
        a->results = a->gaits[0];
        a->n_gaits = 0;
        if (!a->gait_dir)
            a->gait_dir = DEFAULT_GAIT_DIR;
    }
    return HORSE_EXIT_OK;
}

/* The same run at a tenth of the accuracy (half the fixed step). */
static void tighter(const horse_config *c, horse_config *t)
{
    *t = *c;
    if (c->sim.integrator == INTEGRATOR_FIXED)
        t->sim.fixed_step = 0.5 * c->sim.fixed_step;
    else
        t->sim.accuracy = 0.1 * c->sim.accuracy;
}

/* The largest non-trivial Floquet multiplier modulus of the gait's period-1
 * limit cycle: horse orbit's max_modulus with --transient 40 --average 40
 * --segments 16 and otherwise its defaults, the final shooting stage at
 * integrator accuracy ACCURACY (horse orbit's default: 1e-10). Returns an
 * exit status (0: converged, stable or not), with the messages printed
 * naming GAIT. */
static int orbit_max_modulus(const char *gait, const horse_config *cfg, double accuracy,
                             double *max_modulus)
{
    static orbit_solution sol;
    orbit_options a;
    orbit_regress_options(&a, gait, accuracy);
    char msg[1024];
    int rc = orbit_check_autonomous(cfg, msg, sizeof msg);
    if (rc != HORSE_EXIT_OK) {
        fprintf(stderr, "horse orbit: %s: %s\n", gait, msg);
    } else {
        rc = orbit_solve(&a, cfg, &sol, msg, sizeof msg);
        if (rc != HORSE_EXIT_OK)
            fprintf(stderr, "horse orbit: %s\n", msg);
    }
    /* Where that fails (on the soft-neck table Newton stalled just above the
     * tolerance at 7.2 and 7.6 m/s), the same start with horse orbit's 8
     * segments, then horse orbit's own start: one stride after 20 s. The
     * cycle is the same one. */
    orbit_options d;
    orbit_default_options(&d);
    for (int k = 0; k < 2 && rc == HORSE_EXIT_FAILURE; k++) {
        a.segments = d.segments;
        if (k == 1) {
            a.transient = d.transient;
            a.average = d.average;
        }
        fprintf(stderr, "horse regress: %s: again from the mean of %d stride(s) after %g s, "
                        "%d segments\n", gait, a.average, a.transient, a.segments);
        rc = orbit_solve(&a, cfg, &sol, msg, sizeof msg);
        if (rc != HORSE_EXIT_OK)
            fprintf(stderr, "horse orbit: %s\n", msg);
    }
    *max_modulus = rc == HORSE_EXIT_OK ? sol.res.max_modulus : NAN;
    return rc;
}

/* Runs one gait, and with ORBIT_ACC > 0 finds its limit cycle at that
 * accuracy; 0, or an exit status with the message printed. */
static int run(const char *gait, const horse_config *c, double orbit_acc, measured *v)
{
    char err[1024];
    gait_metrics *m = &v->m;
    v->floquet = NAN;
    int rc = gait_metrics_run(c, TRANSIENT, CYCLES, NULL, 0, m, err, sizeof err);
    if (rc >= 128) {
        fprintf(stderr, "horse regress: interrupted (%s)\n",
                interrupt_signal() == SIGINT ? "SIGINT" : "SIGTERM");
        return rc;
    }
    if (rc != 0) {
        fprintf(stderr, "horse regress: %s: %s\n", gait, err);
        return HORSE_EXIT_FAILURE;
    }
    if (m->cycles < CYCLES) {
        fprintf(stderr, "horse regress: %s: %s at t = %.3f s after %d of the %d cycles%s%s\n",
                gait, m->result.status == HORSE_FELL ? "fell" : "stopped", m->result.t_end,
                m->cycles, CYCLES, m->result.reason[0] ? ": " : "", m->result.reason);
        return HORSE_EXIT_FAILURE;
    }
    if (orbit_acc > 0) {
        /* A gait whose orbit is not found keeps its other quantities: its
         * floquet_max_abs stays NAN (an empty cell when written, a failed
         * comparison when checked). */
        rc = orbit_max_modulus(gait, c, orbit_acc, &v->floquet);
        if (rc >= 128)
            return rc;
        if (rc != 0)
            fprintf(stderr, "horse regress: %s: no limit cycle at orbit accuracy %g (horse orbit, "
                            "above): floquet_max_abs not computed\n", gait, orbit_acc);
    }
    return 0;
}

static double tolerance(double v, double e, double s)
{
    return fmax(SAFETY * fmax(e, s), FLOOR_REL * fabs(v));
}

static int write_results(int argc, char **argv, const regress_args *a)
{
    static horse_config cfg[MAX_GAITS];
    for (int g = 0; g < a->n_gaits; g++)
        if (cli_load_config("regress", a->gaits[g], NULL, 0, GAIT_METRICS_INTERVAL, &cfg[g]))
            return HORSE_EXIT_BAD_INPUT;
    if (cli_check_output("regress", NULL, 0, NULL, a->write))
        return HORSE_EXIT_BAD_INPUT;
    interrupt_install();

    char err[1024], text[1024];
    out_file o;
    if (out_file_open(&o, NULL, a->write, err, sizeof err) != 0) {
        fprintf(stderr, "horse regress: %s\n", err);
        return HORSE_EXIT_FAILURE;
    }
    snprintf(text, sizeof text,
             "numerical regression reference: horse regress RESULTS.csv checks it\n"
             "(horse regress --help and docs/regression.md define every column)\n"
             "build: %s\n"
             "each gait with its file's settings (integrator, accuracy A, fixed step h), %d\n"
             "cycles after %g s, samples every %g ms; tol_Q = max(%g max(E, S), %g |Q|) with\n"
             "E = |Q(A) - Q(A/10)| (fixed step: Q(h/2)) and S = max |Q_k - Q| over %d runs\n"
             "with start.vz moved by k x %g m/s; energy_residual = max |energy_balance| / net\n"
             "actuator work",
             gait_metrics_build_info(), CYCLES, TRANSIENT, 1e3 * GAIT_METRICS_INTERVAL, SAFETY,
             FLOOR_REL, PERTURBATIONS, PERTURB_VZ);
    out_provenance(o.f, argc, argv, text);
    fputs("gait,integrator,accuracy,fixed_step_s", o.f);
    for (int q = 0; q < N_Q; q++)
        fprintf(o.f, ",%s,tol_%s", quantities[q].column, quantities[q].column);
    fputc('\n', o.f);

    for (int g = 0; g < a->n_gaits; g++) {
        measured m, mt, mp;
        horse_config t;
        tighter(&cfg[g], &t);
        /* The limit cycle does not depend on the start, so the Floquet
         * modulus has no scatter term: its E is the change from the orbit's
         * accuracy to ten times that. */
        int rc = run(a->gaits[g], &cfg[g], a->no_orbit ? 0 : ORBIT_ACCURACY, &m);
        if (rc == 0)
            rc = run(a->gaits[g], &t, isfinite(m.floquet) ? 10 * ORBIT_ACCURACY : 0, &mt);
        double scatter[N_Q] = { 0 };
        for (int k = 1; rc == 0 && k <= PERTURBATIONS; k++) {
            horse_config p = cfg[g];
            p.start.vz += k * PERTURB_VZ;
            rc = run(a->gaits[g], &p, 0, &mp);
            for (int q = 0; rc == 0 && q < Q_FLOQUET; q++)
                scatter[q] = fmax(scatter[q], fabs(value(&mp, q) - value(&m, q)));
        }
        if (rc != 0) {
            out_file_abort(&o);
            return rc;
        }
        char stem[256];
        cli_gait_stem(a->gaits[g], stem, sizeof stem);
        const horse_sim_options *s = &cfg[g].sim;
        fprintf(o.f, "%s,%s,%.17g,%.17g", stem, gait_metrics_integrator_name(s->integrator),
                s->accuracy, s->fixed_step);
        printf("%s:\n", stem);
        for (int q = 0; q < N_Q; q++) {
            double v = value(&m, q), e = fabs(v - value(&mt, q));
            double tol = tolerance(v, e, scatter[q]);
            if (!isfinite(v) || !isfinite(e) || !isfinite(tol)) {
                fputs(",,", o.f);       /* not computed: the check skips it */
                printf("  %-20s not computed\n", quantities[q].column);
                continue;
            }
            fprintf(o.f, ",%.17g,%.3e", v, tol);
            printf("  %-20s %.12g  E %.2e  S %.2e  tol %.2e (%.1e relative)\n",
                   quantities[q].column, v, e, scatter[q], tol, tol / fabs(v));
        }
        fputc('\n', o.f);
        fflush(stdout);
    }
    if (out_file_commit(&o, err, sizeof err) != 0) {
        fprintf(stderr, "horse regress: %s\n", err);
        return HORSE_EXIT_FAILURE;
    }
    printf("wrote %s (%d gaits)\n", a->write, a->n_gaits);
    return HORSE_EXIT_OK;
}

static int known_column(const char *name)
{
    for (size_t k = 0; k < sizeof setting_columns / sizeof setting_columns[0]; k++)
        if (strcmp(name, setting_columns[k]) == 0)
            return 1;
    for (int q = 0; q < N_Q; q++) {
        const char *c = quantities[q].column;
        if (strcmp(name, c) == 0 || (strncmp(name, "tol_", 4) == 0 && strcmp(name + 4, c) == 0))
            return 1;
    }
    return 0;
}

/* The row's settings against the config's: 1 if they match. */
static int same_settings(const csv_table *t, int row, const horse_sim_options *s, char *why,
                         size_t n)
{
    const char *integ = csv_text(t, row, "integrator");
    double acc = csv_number(t, row, "accuracy"), step = csv_number(t, row, "fixed_step_s");
    const char *now = gait_metrics_integrator_name(s->integrator);
    int same = strcmp(integ, now) == 0 &&
               (s->integrator == INTEGRATOR_FIXED ? step == s->fixed_step : acc == s->accuracy);
    snprintf(why, n, "it was made with %s %s %.6g, this binary runs the gait with %s %s %.6g",
             integ, strcmp(integ, "fixed") == 0 ? "step" : "accuracy",
             strcmp(integ, "fixed") == 0 ? step : acc, now,
             s->integrator == INTEGRATOR_FIXED ? "step" : "accuracy",
             s->integrator == INTEGRATOR_FIXED ? s->fixed_step : s->accuracy);
    return same;
}

static int check_results(const regress_args *a)
{
    char err[1024];
    csv_table t;
    if (csv_load(a->results, &t, err, sizeof err) != 0) {
        fprintf(stderr, "horse regress: %s\n", err);
        return HORSE_EXIT_BAD_INPUT;
    }
    int rc = HORSE_EXIT_OK;
    for (size_t k = 0; k < sizeof setting_columns / sizeof setting_columns[0]; k++)
        if (csv_column(&t, setting_columns[k]) < 0) {
            fprintf(stderr, "horse regress: %s: no column '%s'\n", a->results, setting_columns[k]);
            rc = HORSE_EXIT_BAD_INPUT;
        }
    for (int q = 0; q < N_Q; q++) {
        char tol[128];
        snprintf(tol, sizeof tol, "tol_%s", quantities[q].column);
        int has = csv_column(&t, quantities[q].column) >= 0, has_tol = csv_column(&t, tol) >= 0;
        if (has && !has_tol) {
            fprintf(stderr, "horse regress: %s: column '%s' has no tolerance column '%s'\n",
                    a->results, quantities[q].column, tol);
            rc = HORSE_EXIT_BAD_INPUT;
        } else if (!has && (quantities[q].required || has_tol)) {
            fprintf(stderr, "horse regress: %s: no column '%s'\n", a->results,
                    quantities[q].column);
            rc = HORSE_EXIT_BAD_INPUT;
        }
    }
    if (t.n_rows == 0) {
        fprintf(stderr, "horse regress: %s: no gaits in it\n", a->results);
        rc = HORSE_EXIT_BAD_INPUT;
    }
    /* Every gait file loads and has the recorded settings before any run. */
    static horse_config cfg[MAX_GAITS];
    if (rc == HORSE_EXIT_OK && t.n_rows > MAX_GAITS) {
        fprintf(stderr, "horse regress: %s: more than %d gaits\n", a->results, MAX_GAITS);
        rc = HORSE_EXIT_BAD_INPUT;
    }
    for (int r = 0; rc == HORSE_EXIT_OK && r < t.n_rows; r++) {
        char path[4096], why[512];
        snprintf(path, sizeof path, "%s/%s.ini", a->gait_dir, csv_text(&t, r, "gait"));
        if (cli_load_config("regress", path, NULL, 0, GAIT_METRICS_INTERVAL, &cfg[r])) {
            rc = HORSE_EXIT_BAD_INPUT;
        } else if (!same_settings(&t, r, &cfg[r].sim, why, sizeof why)) {
            fprintf(stderr, "horse regress: %s: %s: %s; regenerate the file (make reference)\n",
                    a->results, csv_text(&t, r, "gait"), why);
            rc = HORSE_EXIT_BAD_INPUT;
        }
    }
    if (rc != HORSE_EXIT_OK) {
        csv_free(&t);
        return rc;
    }
    for (int c = 0; c < t.n_cols; c++)
        if (!known_column(t.names[c]) && strncmp(t.names[c], "tol_", 4) != 0)
            printf("note: column '%s' is not computed by this binary; not checked\n", t.names[c]);
    if (a->no_orbit && csv_column(&t, quantities[Q_FLOQUET].column) >= 0)
        printf("note: column '%s' not checked (--no-orbit)\n", quantities[Q_FLOQUET].column);

    interrupt_install();
    int failed = 0, compared = 0;
    for (int r = 0; r < t.n_rows; r++) {
        const char *stem = csv_text(&t, r, "gait");
        measured m;
        int want_orbit = !a->no_orbit && csv_column(&t, quantities[Q_FLOQUET].column) >= 0 &&
                         csv_text(&t, r, quantities[Q_FLOQUET].column)[0];
        int run_rc = run(stem, &cfg[r], want_orbit ? ORBIT_ACCURACY : 0, &m);
        if (run_rc >= 128) {
            csv_free(&t);
            return run_rc;
        }
        if (run_rc != 0) {
            printf("FAILED: %s: the run did not give its %d cycles (above)\n", stem, CYCLES);
            failed++;
            continue;
        }
        for (int q = 0; q < N_Q; q++) {
            const char *col = quantities[q].column;
            char tol_col[128];
            snprintf(tol_col, sizeof tol_col, "tol_%s", col);
            if (csv_column(&t, col) < 0 || !csv_text(&t, r, col)[0])
                continue;               /* an optional quantity this row lacks */
            if (q == Q_FLOQUET && !want_orbit)
                continue;               /* --no-orbit */
            double want = csv_number(&t, r, col), tol = csv_number(&t, r, tol_col);
            double got = value(&m, q), diff = fabs(got - want);
            int ok = isfinite(want) && isfinite(tol) && diff <= tol;
            compared++;
            if (!ok) {
                failed++;
                printf("FAILED: %s: %s moved from %.12g (%s) to %.12g: |difference| %.3e > "
                       "tolerance %.3e\n",
                       stem, col, want, a->results, got, diff, tol);
            } else if (a->verbose) {
                printf("ok      %s: %s %.12g, reference %.12g, |difference| %.3e <= %.3e\n",
                       stem, col, got, want, diff, tol);
            }
        }
        fflush(stdout);
    }
    printf("%s: %d gaits, %d comparisons, %d failed\n", a->results, t.n_rows, compared, failed);
    csv_free(&t);
    return failed ? HORSE_EXIT_FAILURE : HORSE_EXIT_OK;
}

int cmd_regress(int argc, char **argv)
{
    regress_args a;
    int rc = parse_args(argc, argv, &a);
    if (rc != HORSE_EXIT_OK)
        return rc;
    if (a.help) {
        usage_regress(stdout);
        return HORSE_EXIT_OK;
    }
    return a.write ? write_results(argc, argv, &a) : check_results(&a);
}
