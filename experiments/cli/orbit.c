/* `horse orbit`: the gallop's exact limit cycle by multiple shooting, its
 * Floquet multipliers, and a start file on the cycle. docs/orbit.md explains
 * the state, the section, the cuts and the two accuracy stages. */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "gait_file.h"
#include "options.h"
#include "horse.h"
#include "interrupt.h"
#include "orbit_core.h"
#include "shooting.h"
#include "stride_map.h"
#include "stride_modes.h"

#define MAX_CUTS STRIDE_MAP_MAX_CUTS


/* ------------------------------------------------------------ options */

typedef struct orbit_args {
    const char *gait;
    const char *write_start;
    const char *sets[CLI_MAX_SETS];
    int n_sets;
    int segments, max_iter, follow, fit_from, average, strides;
    double tol, accuracy, coarse_accuracy, transient, fd_step;
    int json, verbose, help;
    orbit_options o;             /* the library's defaults (default_args) */
} orbit_args;

#define ARG(field) offsetof(orbit_args, field)

static const opt orbit_opts[] = {
    { "--segments", OPT_INTEGER, ARG(segments), 1, MAX_CUTS, 0, "N", "a whole number", NULL,
      "shooting segments per stride, 1..32 (default " CLI_STR(ORBIT_SEGMENTS) ")" },
    { "--tol", OPT_NUMBER, ARG(tol), 1e-14, 1e-2, 0, "X", "a number", NULL,
      "residual tolerance, state units (m, rad, m/s, rad/s, s;\n"
      "default " CLI_STR(ORBIT_TOL) ")" },
    { "--accuracy", OPT_NUMBER, ARG(accuracy), 1e-13, 1e-3, 0, "A", "a number", NULL,
      "integrator accuracy of the final stage (default " CLI_STR(ORBIT_ACCURACY) ";\n"
      "events located to A^2 / 1000 s, or to Simbody's floor,\n"
      "2e-14 max(1, t) s, when that is larger)" },
    { "--coarse-accuracy", OPT_NUMBER, ARG(coarse_accuracy), 1e-13, 1e-3, 0, "A", "a number", NULL,
      "accuracy of the first stage (default " CLI_STR(ORBIT_COARSE_ACCURACY) ")" },
    { "--transient", OPT_NUMBER, ARG(transient), 0, 1e4, 0, "S", "a time", "s",
      "simulated time before the reference pass, s (default " CLI_STR(ORBIT_TRANSIENT_S) ")" },
    { "--average", OPT_INTEGER, ARG(average), 1, 1000, 0, "N", "a whole number", NULL,
      "start Newton from the mean of N consecutive strides'\n"
      "section states (default 1: one stride). For a gallop\n"
      "whose strides alternate around an unstable cycle, the\n"
      "mean is near that cycle where one stride is not" },
    { "--strides", OPT_INTEGER, ARG(strides), 1, 2, 0, "K", "a whole number", NULL,
      "strides a period: 1 (default), or 2 for the period-2\n"
      "cycle a gallop runs on after a period doubling (a\n"
      "multiplier of its period-1 cycle past -1); the period\n"
      "and the multipliers are then those of two strides.\n"
      "Near the bifurcation Newton may return the period-1\n"
      "cycle traced twice (docs/orbit.md). Takes no --average" },
    { "--max-iter", OPT_INTEGER, ARG(max_iter), 1, 100, 0, "N", "a whole number", NULL,
      "Newton steps per stage (default " CLI_STR(ORBIT_MAX_ITER) ")" },
    { "--fd-step", OPT_NUMBER, ARG(fd_step), 1e-9, 1e-3, 0, "H", "a number", NULL,
      "finite-difference step of the final stage, state units\n"
      "and s (default " CLI_STR(ORBIT_FD_STEP) ", as the first stage)" },
    { "--write-start", OPT_STRING, ARG(write_start), 0, 0, 0, "OUT", "a file name", NULL,
      "write the gait with a [state] section: the orbit at the\n"
      "section, t = 0 (a run from OUT starts on the cycle)" },
    { "--follow", OPT_INTEGER, ARG(follow), 1, 1000, 0, "N", "a whole number", NULL,
      "no shooting: run the gait from its initial state ([state]\n"
      "if it has one) through N + 1 hind1 touchdowns at --accuracy\n"
      "and print how far each touchdown state is from the\n"
      "previous one (the drift) and its mean decay per cycle\n"
      "(exp of the least-squares slope of ln drift)" },
    { "--fit-from", OPT_INTEGER, ARG(fit_from), 1, 1000, 0, "K", "a whole number", NULL,
      "with --follow: fit the decay to cycles K..N only (default\n"
      "1), once the faster modes have died out" },
    { "--set", OPT_SET, 0, 0, 0, 0, "S.K=V", NULL, NULL,
      "override one gait-file key (`horse params`; state.KEY for a\n"
      "gait with a [state] section)" },
    { "--json", OPT_FLAG, ARG(json), 0, 0, 0, NULL, NULL, NULL,
      "print the result as one JSON object: residual, period,\n"
      "multipliers ([re, im], largest modulus first),\n"
      "max_modulus, trivial_index, ... (--follow: cycles, drift)" },
    { "--verbose", OPT_FLAG, ARG(verbose), 0, 0, 0, NULL, NULL, NULL,
      "Newton progress on stderr" },
    { "--help", OPT_HELP, ARG(help), 0, 0, 0, NULL, NULL, NULL,
      "this text" },
};

static const opt_command orbit_command = {
    "orbit",
    "usage: horse orbit GAIT.ini [--segments N] [--tol X] [--accuracy A]\n"
    "                   [--coarse-accuracy A] [--transient S] [--average N] [--max-iter N]\n"
    "                   [--fd-step H] [--strides 1|2]\n"
    "                   [--write-start OUT.ini] [--set section.key=value]...\n"
    "                   [--json] [--verbose]\n"
    "       horse orbit GAIT.ini --follow N [--fit-from K] [--accuracy A] [--set ...]\n"
    "                   [--json]\n"
    "\n"
    "Find the gait's period-1 limit cycle (or with --strides 2 its period-2\n"
    "cycle) by multiple shooting and print its residual, period and Floquet\n"
    "multipliers (docs/orbit.md).\n"
    "\n"
    "The state is everything that decides the future except the forward\n"
    "position (cyclic): 12 coordinates, 13 speeds, the ground anchor of each\n"
    "foot in contact (relative to the back pin), the time left on each armed\n"
    "controller clock and the debounce time elapsed for each lifting stance\n"
    "foot. The discrete state (phases, flags) along the stride is the reference\n"
    "pass's. The section: the hind1 foot at the height it has 3 ms before hind1\n"
    "starts retracting on the reference pass (the aerial phase). The stride is cut\n"
    "into N segments (default " CLI_STR(ORBIT_SEGMENTS) ") at fixed fractions of the period, each at least\n"
    "1.5 ms from any event of the reference pass; the period is an unknown.\n"
    "Newton's method with finite-difference Jacobians (through the events) and\n"
    "UMFPACK: first at the coarse accuracy to 1e-6 (or 1e-5, where a new Jacobian\n"
    "would be needed), then at --accuracy to --tol.\n"
    "The multipliers are the eigenvalues of the monodromy matrix, evaluated at\n"
    "the converged orbit at --accuracy. One of them is 1, with the flow\n"
    "direction as eigenvector (the time shift along the cycle): it is the\n"
    "trivial one, marked and left out of max_modulus.\n"
    "\n",
    "\n"
    "exit status: 0 converged and stable (max_modulus < 1), 4 converged but not\n"
    "stable, 1 no convergence or another failure, 3 the horse fell, 2 bad input,\n"
    "130 interrupted (143 SIGTERM). --follow: 0, or 3 / 1 if the run fell / failed.\n",
    NULL, NULL,
    orbit_opts, sizeof orbit_opts / sizeof orbit_opts[0],
    ARG(gait), 1, "gait file", ARG(sets), ARG(n_sets), 0,
};

void usage_orbit(FILE *f)
{
    opt_usage(&orbit_command, f);
}

static void default_args(orbit_args *a)
{
    memset(a, 0, sizeof *a);
    orbit_default_options(&a->o);
    a->segments = a->o.segments;
    a->max_iter = a->o.max_iter;
    a->fit_from = 1;
    a->average = a->o.average;
    a->strides = a->o.strides;
    a->tol = a->o.tol;
    a->accuracy = a->o.accuracy;
    a->coarse_accuracy = a->o.coarse_accuracy;
    a->transient = a->o.transient;
    a->fd_step = a->o.fd_step;
}

/* The shooting's options from the command line's. */
static orbit_options options_of(const orbit_args *a)
{
    orbit_options o = a->o;
    o.gait = a->gait;
    o.segments = a->segments;
    o.max_iter = a->max_iter;
    o.average = a->average;
    o.strides = a->strides;
    o.tol = a->tol;
    o.accuracy = a->accuracy;
    o.coarse_accuracy = a->coarse_accuracy;
    o.transient = a->transient;
    o.fd_step = a->fd_step;
    o.log = a->verbose ? stderr : NULL;
    o.name = "horse orbit";
    return o;
}

static int parse_args(int argc, char **argv, orbit_args *a)
{
    default_args(a);
    int n_gaits;
    int rc = opt_parse(&orbit_command, a, argc, argv, &n_gaits);
    if (rc)
        return rc;
    if (!a->help && !a->gait)
        return opt_bad_usage(&orbit_command, "%s", "no gait file given");
    if (a->follow && a->write_start)
        return opt_bad_usage(&orbit_command, "%s", "--follow runs no shooting: it cannot --write-start");
    if (a->strides == 2 && a->average > 1)
        return opt_bad_usage(&orbit_command, "%s", "--strides 2 takes no --average (a mean over strides "
                                        "mixes the two strides of the period)");
    if (a->fit_from > 1 && a->fit_from + 1 > a->follow)
        return opt_bad_usage(&orbit_command, "%s", "--fit-from K needs --follow N with N >= K + 1 (two "
                                        "cycles to fit)");
    return HORSE_EXIT_OK;
}

/* ------------------------------------------------------------ --follow */

/* The mode fit of --follow: singular values below this times the largest are the
 * integrator's noise; at most this many modes. */
#define FOLLOW_MODES_TOL 1e-4
#define FOLLOW_MODES_MAX 6

static int follow_failure(int status, const horse_result *r)
{
    fprintf(stderr, "horse orbit: --follow: %s (%s at t = %.4f s)\n", r->reason,
            horse_status_name(status), r->t_end);
    return status == HORSE_FELL ? HORSE_EXIT_FELL : HORSE_EXIT_FAILURE;
}

static int follow(const orbit_args *a, horse_sim *sim)
{
    horse_state s, e;
    horse_result r;
    horse_sim_initial_state(sim, &s);
    double prev[SHOOT_MAX_DIM], cur[SHOOT_MAX_DIM];
    double drift[1001], t_td[1002];
    static double states[1001][SHOOT_MAX_DIM];   /* the touchdown states, for the mode fit */
    int n_prev = 0;
    for (int k = 0; k <= a->follow; k++) {
        if (interrupt_signal()) {
            fprintf(stderr, "horse orbit: interrupted\n");
            return 128 + interrupt_signal();
        }
        int st = horse_sim_advance(sim, &s, STRIDE_LIMIT, HORSE_UNTIL_HIND1_TOUCHDOWN, &e, NULL,
                                   NULL, &r);
        if (st == HORSE_COMPLETED) {
            fprintf(stderr, "horse orbit: no hind1 touchdown within %g s after t = %.4f s\n",
                    STRIDE_LIMIT, s.t);
            return HORSE_EXIT_FAILURE;
        }
        if (st != HORSE_STOPPED)
            return follow_failure(st, &r);
        int n = stride_map_pack(&e, cur);
        memcpy(states[k], cur, sizeof cur);
        t_td[k] = e.t;
        if (k > 0) {
            if (n != n_prev) {
                fprintf(stderr, "horse orbit: touchdown %d has another discrete state than the "
                                "one before\n", k);
                return HORSE_EXIT_FAILURE;
            }
            double d = 0;
            for (int i = 0; i < n; i++)
                d = fmax(d, fabs(cur[i] - prev[i]));
            drift[k - 1] = d;
        }
        memcpy(prev, cur, sizeof cur);
        n_prev = n;
        s = e;
    }
    int n = a->follow;
    double max_drift = 0;
    for (int k = 0; k < n; k++)
        max_drift = fmax(max_drift, drift[k]);
    /* Mean decay per cycle: exp of the least-squares slope of ln(drift) over
     * the cycle index, cycles fit_from..n (a complex dominant pair makes
     * single ratios wobble). */
    double decay = NAN;
    if (n >= 2) {
        double sk = 0, sl = 0, skk = 0, skl = 0;
        int m = 0;
        for (int k = a->fit_from - 1; k < n; k++) {
            if (!(drift[k] > 0))
                continue;
            double l = log(drift[k]);
            sk += k;
            sl += l;
            skk += (double)k * k;
            skl += k * l;
            m++;
        }
        double den = m * skk - sk * sk;
        if (m >= 2 && den > 0)
            decay = exp((m * skl - sk * sl) / den);
    }
    /* The leading multipliers from the same touchdowns (stride_modes.h): states
     * fit_from - 1 .. n. */
    stride_modes sm;
    int k0 = a->fit_from - 1;
    int fit = stride_modes_fit(&states[k0][0], SHOOT_MAX_DIM, n + 1 - k0, n_prev,
                               FOLLOW_MODES_TOL, FOLLOW_MODES_MAX, &sm, NULL);
    if (a->json) {
        printf("{\"gait\": ");
        cli_json_string(stdout, a->gait);
        printf(", \"accuracy\": ");
        cli_json_number(stdout, a->accuracy);
        printf(", \"modes\": {\"fitted\": %s", fit == 0 ? "true" : "false");
        if (fit == 0) {
            printf(", \"rank\": %d, \"fit_residual\": ", sm.rank);
            cli_json_number(stdout, sm.fit_residual);
            printf(", \"max_modulus\": ");
            cli_json_number(stdout, sm.max_modulus);
            printf(", \"kind\": \"%s\", \"multipliers\": [",
                   stride_modes_kind(sm.re[0], sm.im[0]));
            for (int j = 0; j < sm.rank; j++)
                printf("%s[%.9g, %.9g]", j ? ", " : "", sm.re[j], sm.im[j]);
            printf("], \"lead_mode\": {");
            for (int i = 0; i < HORSE_NQ - 1; i++)
                printf("%s\"%s\": %.6g", i ? ", " : "", stride_modes_coordinate(i), sm.lead_mode[i]);
            printf("}");
        }
        printf("}");
        printf(", \"cycles\": [");
        for (int k = 0; k < n; k++) {
            printf("%s{\"cycle\": %d, \"t_touchdown\": %.12g, \"duration\": %.12g, \"drift\": ",
                   k ? ", " : "", k + 1, t_td[k + 1], t_td[k + 1] - t_td[k]);
            cli_json_number(stdout, drift[k]);
            printf("}");
        }
        printf("], \"max_drift\": ");
        cli_json_number(stdout, max_drift);
        printf(", \"fit_from\": %d, \"decay_per_cycle\": ", a->fit_from);
        cli_json_number(stdout, decay);
        printf("}\n");
    } else {
        printf("%s: %d cycles from hind1 touchdown at t = %.6f s, accuracy %g\n", a->gait, n,
               t_td[0], a->accuracy);
        printf("cycle  t_touchdown_s   duration_s     drift\n");
        for (int k = 0; k < n; k++)
            printf("%5d  %13.9f  %11.9f  %.3e\n", k + 1, t_td[k + 1], t_td[k + 1] - t_td[k],
                   drift[k]);
        printf("max drift %.3e; mean decay per cycle %.6f (least-squares slope of ln drift, "
               "cycles %d-%d)\n", max_drift, decay, a->fit_from, n);
        if (fit == 0) {
            printf("leading multipliers fitted to the touchdowns %d-%d (%d modes, fit residual "
                   "%.2e): max |multiplier| %.6f, %s;", a->fit_from - 1, n, sm.rank,
                   sm.fit_residual, sm.max_modulus, stride_modes_kind(sm.re[0], sm.im[0]));
            for (int j = 0; j < sm.rank; j++)
                printf(" %.6f%+.6fi", sm.re[j], sm.im[j]);
            printf("\n");
            /* Which coordinates the leading mode moves: its eigenvector's entries (rad,
             * m) over the largest, in horse_coordinate order without x. */
            printf("leading mode, |entry| over the largest coordinate's:");
            for (int i = 0; i < HORSE_NQ - 1; i++)
                printf(" %s %.2f", stride_modes_coordinate(i), sm.lead_mode[i]);
            printf("\n");
        } else {
            printf("no multipliers fitted: %s\n", sm.err);
        }
    }
    return HORSE_EXIT_OK;
}

/* ------------------------------------------------------------ output */

static void print_result(const orbit_args *a, const stride_map *c, const shoot_result *r,
                         double delta, int coarse_steps, double speed)
{
    if (a->json) {
        printf("{\"gait\": ");
        cli_json_string(stdout, a->gait);
        printf(", \"converged\": true, \"residual\": ");
        cli_json_number(stdout, r->residual);
        printf(", \"phase_residual\": ");
        cli_json_number(stdout, r->phase_residual);
        printf(", \"tolerance\": ");
        cli_json_number(stdout, a->tol);
        printf(", \"strides\": %d, \"period\": %.12g, \"mean_speed\": ", c->strides,
               r->period);
        cli_json_number(stdout, speed);
        printf(", \"dimension\": %d, \"segments\": %d, \"cuts\": [", r->n, c->m);
        for (int k = 0; k <= c->m; k++)
            printf("%s%.6g", k ? ", " : "", c->cut[k]);
        printf("], \"segment_dimensions\": [");
        for (int k = 0; k < c->m; k++)
            printf("%s%d", k ? ", " : "", c->dim[k]);
        printf("], \"section_height\": ");
        cli_json_number(stdout, c->section_height);
        printf(", \"section_before_touchdown\": %.6g", delta);
        printf(", \"accuracy\": %.3g, \"coarse_accuracy\": %.3g", a->accuracy, a->coarse_accuracy);
        printf(", \"newton_steps_coarse\": %d, \"newton_steps_fine\": %d, \"fd_step\": %.3g",
               coarse_steps, r->iterations, a->fd_step);
        printf(", \"multipliers\": [");
        for (int j = 0; j < r->n; j++)
            printf("%s[%.9g, %.9g]", j ? ", " : "", r->re[j], r->im[j]);
        printf("], \"moduli\": [");
        for (int j = 0; j < r->n; j++)
            printf("%s%.9g", j ? ", " : "", hypot(r->re[j], r->im[j]));
        printf("], \"trivial_index\": %d, \"trivial_multiplier\": [%.9g, %.9g]", r->trivial,
               r->re[r->trivial], r->im[r->trivial]);
        printf(", \"trivial_alignment\": %.9g, \"max_modulus\": %.9g, \"stable\": %s}\n",
               r->alignment, r->max_modulus, r->max_modulus < 1.0 ? "true" : "false");
        return;
    }
    printf("%s: periodic orbit by multiple shooting\n", a->gait);
    printf("  residual %.3e (tolerance %.1e; state units m, rad, m/s, rad/s, s), phase %.1e\n",
           r->residual, a->tol, r->phase_residual);
    printf("  period %.9f s (%d stride%s), mean speed %.6f m/s\n", r->period, c->strides,
           c->strides == 2 ? "s" : "", speed);
    printf("  %d segments, state dimension %d at the section (hind1 foot %.3f mm above the\n"
           "  ground, %.1f ms before touchdown on the reference pass)\n",
           c->m, r->n, 1e3 * c->section_height, 1e3 * delta);
    printf("  Newton steps: %d at accuracy %.0e, %d at %.0e\n", coarse_steps, a->coarse_accuracy,
           r->iterations, a->accuracy);
    printf("  Floquet multipliers, largest modulus first (* trivial: flow direction, "
           "alignment %.6f):\n", r->alignment);
    for (int j = 0; j < r->n; j++) {
        double mod = hypot(r->re[j], r->im[j]);
        /* Fixed point for the ones that matter, exponents for the tiny rest. */
        if (mod >= 1e-3)
            printf("   %c %2d  %+.6f %+.6fi  |%.6f|\n", j == r->trivial ? '*' : ' ', j + 1,
                   r->re[j], r->im[j], mod);
        else
            printf("   %c %2d  %+.2e %+.2ei  |%.2e|\n", j == r->trivial ? '*' : ' ', j + 1,
                   r->re[j], r->im[j], mod);
    }
    printf("  max_modulus %.6f: %s\n", r->max_modulus,
           r->max_modulus < 1.0 ? "stable" : "NOT stable");
}

static int write_start(const orbit_args *a, const horse_config *cfg, const stride_map *c,
                       const double *x0, const shoot_result *r, int argc, char **argv)
{
    horse_config out = *cfg;
    horse_state s;
    int l = stride_map_start_state(c, x0, &s);
    if (l >= 0) {
        fprintf(stderr, "horse orbit: %s: cannot write a start: the %s foot is in its "
                        "lift-off debounce on the section\n", a->write_start,
                control_limb_name(l));
        return HORSE_EXIT_FAILURE;
    }
    out.state_given = 1;
    out.state = s;
    char comment[2048];
    int w = snprintf(comment, sizeof comment,
                     "A start on the limit cycle of %s, written by horse orbit:\n"
                     "command line: horse",
                     a->gait);
    for (int i = 0; i < argc && w > 0 && (size_t)w < sizeof comment; i++)
        w += snprintf(comment + w, sizeof comment - (size_t)w, " %s", argv[i]);
    if (w > 0 && (size_t)w < sizeof comment)
        snprintf(comment + w, sizeof comment - (size_t)w,
                 "\nperiod %.9f s, residual %.2e at integrator accuracy %g, max |multiplier| "
                 "%.6f.\n[state] is the orbit on its section (hind1 foot %.3f mm above the "
                 "ground, before\nhind1 retracts) at t = 0; a run at the default accuracy "
                 "leaves it by the\nintegration error.",
                 r->period, r->residual, a->accuracy, r->max_modulus, 1e3 * c->section_height);
    char err[1200];
    if (gait_file_write(a->write_start, &out, comment, err, sizeof err) != GAIT_OK) {
        fprintf(stderr, "horse orbit: %s\n", err);
        return HORSE_EXIT_FAILURE;
    }
    return HORSE_EXIT_OK;
}

/* ------------------------------------------------------------ main */

int cmd_orbit(int argc, char **argv)
{
    orbit_args a;
    int rc = parse_args(argc, argv, &a);
    if (rc != HORSE_EXIT_OK)
        return rc;
    if (a.help) {
        usage_orbit(stdout);
        return HORSE_EXIT_OK;
    }
    horse_config cfg;
    rc = cli_load_config("orbit", a.gait, a.sets, a.n_sets, 0, &cfg);
    if (rc)
        return rc;
    if (cli_check_output("orbit", NULL, 0, NULL, a.write_start))
        return HORSE_EXIT_BAD_INPUT;
    char msg[1024];
    rc = orbit_check_autonomous(&cfg, msg, sizeof msg);
    if (rc) {
        fprintf(stderr, "horse orbit: %s: %s\n", a.gait, msg);
        return rc;
    }
    interrupt_install();

    if (a.follow) {
        horse_config fine = stride_map_at_accuracy(&cfg, a.accuracy);
        char err[512];
        horse_sim *sim = horse_sim_create(&fine, err, sizeof err);
        if (!sim) {
            fprintf(stderr, "horse orbit: %s: %s\n", a.gait, err);
            return HORSE_EXIT_BAD_INPUT;
        }
        rc = follow(&a, sim);
        horse_sim_destroy(sim);
        return rc;
    }
    static orbit_solution sol;
    orbit_options o = options_of(&a);
    rc = orbit_solve(&o, &cfg, &sol, msg, sizeof msg);
    if (rc != HORSE_EXIT_OK) {
        fprintf(stderr, "horse orbit: %s\n", msg);
        return rc;
    }
    if (a.write_start) {
        rc = write_start(&a, &cfg, &sol.c, sol.x, &sol.res, argc, argv);
        if (rc != HORSE_EXIT_OK)
            return rc;
    }
    print_result(&a, &sol.c, &sol.res, sol.delta, sol.coarse_steps, sol.speed);
    return sol.res.max_modulus < 1.0 ? HORSE_EXIT_OK : HORSE_EXIT_UNSTABLE;
}
