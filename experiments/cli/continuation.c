/* `horse continue`: the gallop's period-1 limit cycle followed across speed
 * as one continuous branch, by pseudo-arclength continuation
 * (docs/orbit.md, "Continuation across speed").
 *
 * The family: the gait files given, ordered by their [gait] speed, share every
 * key outside [gait] and [start]; between two of them the six per-speed
 * unknowns are interpolated linearly in the nominal speed U, beyond the ends
 * extrapolated along the end interval. U is the continuation parameter. */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "branch_file.h"
#include "cli.h"
#include "commands.h"
#include "continuation.h"
#include "horse.h"
#include "interrupt.h"
#include "options.h"



/* ------------------------------------------------------------ options */

#define ARG(field) offsetof(cont_args, field)

static const opt continue_opts[] = {
    { "--out", OPT_STRING, ARG(out), 0, 0, 0, "FILE", "a file name", NULL,
      "the branch CSV (required; with --verify the verified CSV)" },
    { "--from", OPT_NUMBER, ARG(from), 0.5, 20, 0, "U", "a speed", "m/s",
      "nominal speed of the first point, m/s: one of the gaits'\n"
      "speeds (default the first gait's)" },
    { "--to", OPT_NUMBER, ARG(to), 0.5, 20, 0, "U", "a speed", "m/s",
      "stop once the branch passes this speed, m/s (default the\n"
      "last gait's)" },
    { "--step", OPT_NUMBER, ARG(step), 1e-4, 1, 0, "DS", "a number", NULL,
      "arclength of a step (default 0.1): the parameter in m/s\n"
      "and the section state's root-mean-square change" },
    { "--points", OPT_INTEGER, ARG(points), 2, BRANCH_FILE_MAX_POINTS, 0, "N", "a whole number", NULL,
      "at most N points, 2..400 (default 60)" },
    { "--segments", OPT_INTEGER, ARG(segments), 1, STRIDE_MAP_MAX_CUTS, 0, "N", "a whole number",
      NULL, "shooting segments per stride, 1..32 (default 8)" },
    { "--accuracy", OPT_NUMBER, ARG(accuracy), 1e-12, 1e-4, 0, "A", "a number", NULL,
      "integrator accuracy of the shooting (default 1e-8;\n"
      "Newton to 100 A in the state's units)" },
    { "--transient", OPT_NUMBER, ARG(transient), 0, 1e4, 0, "S", "a time", "s",
      "simulated time before the first reference pass, s\n"
      "(default 20)" },
    { "--max-iter", OPT_INTEGER, ARG(max_iter), 1, 100, 0, "N", "a whole number", NULL,
      "Newton steps a point, 1..100 (default 12; near a kink of\n"
      "the family the chord steps converge only linearly)" },
    { "--resume", OPT_FLAG, ARG(resume), 0, 0, 0, NULL, NULL, NULL,
      "continue the branch in --out from its last two points\n"
      "(with --verify: skip the points --out already has)" },
    { "--verify", OPT_STRING, ARG(verify), 0, 0, 0, "BRANCH", "a file name", NULL,
      "re-evaluate the multipliers of BRANCH's points (no\n"
      "Newton) at four settings into --out (see below)" },
    { "--verify-points", OPT_STRING, ARG(verify_points), 0, 0, 0, "I,J,...", "a list of points",
      NULL, "with --verify: only these points (default all)" },
    { "--tolerance", OPT_NUMBER, ARG(tolerance), 0, 1, 1, "D", "a number", NULL,
      "with --verify: the largest spread of max |multiplier|\n"
      "that agrees (default 0.02)" },
    { "--verbose", OPT_FLAG, ARG(verbose), 0, 0, 0, NULL, NULL, NULL,
      "Newton progress on stderr" },
    { "--help", OPT_HELP, ARG(help), 0, 0, 0, NULL, NULL, NULL, "this text" },
};

static const opt_command continue_command = {
    "continue",
    "usage: horse continue GAIT.ini GAIT.ini... --out BRANCH.csv [--from U] [--to U]\n"
    "                      [--step DS] [--points N] [--segments N] [--accuracy A]\n"
    "                      [--transient S] [--max-iter N] [--resume] [--verbose]\n"
    "       horse continue GAIT.ini GAIT.ini... --verify BRANCH.csv --out VERIFIED.csv\n"
    "                      [--verify-points I,J,...] [--tolerance D] [--accuracy A]\n"
    "                      [--segments N] [--transient S] [--resume]\n"
    "\n"
    "Follow the gallop's period-1 limit cycle across speed by pseudo-arclength\n"
    "continuation (docs/orbit.md). The family is the gait files given: they must\n"
    "agree on every key outside [gait] and [start]; the six per-speed unknowns\n"
    "are interpolated linearly in the nominal speed U between neighbouring\n"
    "files (ordered by gait.speed) and extrapolated beyond the ends. U is the\n"
    "parameter. The branch starts on the orbit of the gait whose speed is\n"
    "--from, found by multiple shooting as in horse orbit, and goes toward --to.\n"
    "Each step predicts along the secant of the last two points (the first step\n"
    "at fixed U), then Newton solves the shooting equations plus the arclength\n"
    "condition with U as an unknown, so the branch may turn back in U. A step\n"
    "that fails is halved up to 3 times; then the branch ends, and the reason\n"
    "is printed (a limb's touchdown or lift-off changed order, the horse fell,\n"
    "no convergence). Every point's Floquet multipliers come from a Jacobian\n"
    "at the converged point.\n"
    "\n"
    "BRANCH.csv: one row a point: U, mean speed, period, stride length, the\n"
    "largest non-trivial multiplier (modulus, re, im), the residual, and the\n"
    "section state x0_1..x0_26 (what --resume restarts from). Rewritten after\n"
    "every point (temporary file, then rename).\n"
    "\n"
    "--verify BRANCH.csv: for each point of BRANCH.csv (the same family, --from\n"
    "its first point's U), the stride map is rebuilt at its U from its section\n"
    "state x0 as a continuation step rebuilds it, and the monodromy matrix is\n"
    "evaluated there, without Newton, at four settings: FD step 1e-5 at accuracy\n"
    "A (the branch's own setting: it should give the stored value again), 1e-4\n"
    "and 1e-6 at A, and 1e-5 at A / 100. VERIFIED.csv has one row a point: the\n"
    "stored and the four max |multiplier|, their spread (largest minus smallest\n"
    "of the four), the first one minus the stored one, and agree (1 when both\n"
    "are within D), with the cost (evaluations, CPU seconds). Rewritten after\n"
    "every point.\n"
    "\n",
    "\n"
    "A progress line per point goes to stderr. An ended branch keeps its reason\n"
    "as the file's last comment line; --resume on it prints it and stops.\n"
    "exit status: 0 the branch reached --to or --points or ended (the reason is\n"
    "printed), or --verify evaluated every point (agreeing or not), 1 no orbit to\n"
    "start from, a --verify setting that could not be evaluated, or another\n"
    "failure, 2 bad input, 130 interrupted (143 SIGTERM).\n",
    NULL, NULL,
    continue_opts, sizeof continue_opts / sizeof continue_opts[0],
    ARG(gaits), FAMILY_MAX, "gait file", 0, 0, 19,
};

void usage_continue(FILE *f)
{
    opt_usage(&continue_command, f);
}

static int parse_args(int argc, char **argv, cont_args *a)
{
    memset(a, 0, sizeof *a);
    a->from = a->to = NAN;      /* not given */
    a->step = 0.1;
    a->points = 60;
    cont_settings d = cont_default_settings();
    a->segments = d.segments;
    a->max_iter = d.max_iter;
    a->accuracy = d.accuracy;
    a->transient = d.transient;
    a->tolerance = 0.02;
    int rc = opt_parse(&continue_command, a, argc, argv, &a->n_gaits);
    if (rc)
        return rc;
    a->from_set = !isnan(a->from);
    a->to_set = !isnan(a->to);
    if (a->help)
        return HORSE_EXIT_OK;
    if (a->n_gaits < 2)
        return opt_bad_usage(&continue_command, "%s", "at least two gait files make a family");
    if (!a->out)
        return opt_bad_usage(&continue_command, "%s", "--out BRANCH.csv is required");
    if (!a->verify && a->verify_points)
        return opt_bad_usage(&continue_command, "%s", "--verify-points needs --verify");
    return HORSE_EXIT_OK;
}

/* ------------------------------------------------------------ the family */

int continue_load_family(const cont_args *a, family *f)
{
    return cli_load_family("continue", a->gaits, a->n_gaits, f);
}

cont_settings continue_settings(const cont_args *a)
{
    cont_settings s = {a->segments, a->accuracy, a->transient, a->max_iter,
                       a->verbose ? stderr : NULL};
    return s;
}

/* ------------------------------------------------------------ the branch */

/* What the callbacks of cont_follow need to write the file. */
typedef struct branch_out {
    const cont_args *a;
    const branch_point *pts;
    int argc;
    char **argv;
} branch_out;

static int write_branch(const cont_args *a, const branch_point *pts, int n, const char *ended,
                        int argc, char **argv);
static void progress(const branch_point *p, int k);

/* A new point: printed, and the file rewritten with it. */
static int on_point(void *user, int n)
{
    branch_out *o = user;
    progress(&o->pts[n - 1], n - 1);
    return write_branch(o->a, o->pts, n, NULL, o->argc, o->argv);
}

static void on_failed_step(void *user, int from, double ds, const char *why)
{
    (void)user;
    fprintf(stderr, "horse continue: step from point %d with arclength %.4g failed: %s\n", from,
            ds, why);
}

static void progress(const branch_point *p, int k)
{
    fprintf(stderr, "horse continue: point %d: U %.4f m/s, speed %.4f m/s, stride %.4f m, "
                    "max |multiplier| %.4f (%+.4f %+.4fi), residual %.1e, %d Newton steps\n",
            k, p->u, p->speed, p->speed * p->period, p->max_modulus, p->lead_re, p->lead_im,
            p->residual, p->iterations);
}

static int write_branch(const cont_args *a, const branch_point *pts, int n, const char *ended,
                        int argc, char **argv)
{
    char err[1024];
    int rc = branch_file_write(a->out, pts, n, ended, argc, argv, err, sizeof err);
    if (rc)
        fprintf(stderr, "horse continue: %s\n", err);
    return rc;
}

int cmd_continue(int argc, char **argv)
{
    static family fam;
    static cont_run b;
    static branch_point pts[BRANCH_FILE_MAX_POINTS];
    cont_args a;
    int rc = parse_args(argc, argv, &a);
    if (rc != HORSE_EXIT_OK)
        return rc;
    if (a.help) {
        usage_continue(stdout);
        return HORSE_EXIT_OK;
    }
    if (a.verify)
        return continue_verify(&a, argc, argv);
    /* The branch file is an input too when resumed, and meant to grow. */
    if (cli_check_output("continue", a.gaits, a.n_gaits, NULL, a.out))
        return HORSE_EXIT_BAD_INPUT;
    rc = continue_load_family(&a, &fam);
    if (rc)
        return rc;
    double from = a.from_set ? a.from : fam.cfg[0].gait.speed;
    double to = a.to_set ? a.to : fam.cfg[fam.n - 1].gait.speed;
    if (family_member(&fam, from) < 0) {
        fprintf(stderr, "horse continue: --from %g m/s is not the speed of any gait given\n", from);
        return HORSE_EXIT_BAD_INPUT;
    }
    if (from == to) {
        fprintf(stderr, "horse continue: --from and --to are both %g m/s\n", from);
        return HORSE_EXIT_BAD_INPUT;
    }
    double dir = to > from ? 1.0 : -1.0;
    int n = 0;
    if (a.resume) {
        char err[1024];
        rc = branch_file_read(a.out, 2, pts, &n, err, sizeof err);
        if (rc) {
            fprintf(stderr, "horse continue: --resume: %s\n", err);
            return rc;
        }
        if (fabs(pts[0].u - from) > 1e-9) {
            fprintf(stderr, "horse continue: --resume: %s starts at U = %g m/s, not at --from "
                            "%g\n", a.out, pts[0].u, from);
            return HORSE_EXIT_BAD_INPUT;
        }
        char why[1024];
        branch_file_ended(a.out, why, sizeof why);
        if (why[0]) {
            printf("%s: %d points, nothing to resume: %s\n", a.out, n, why);
            return HORSE_EXIT_OK;
        }
    }
    cont_settings set = continue_settings(&a);
    rc = cont_open(&b, &fam, &set);
    if (rc) {
        fprintf(stderr, "horse continue: %s\n", b.err);
        return rc;
    }
    interrupt_install();

    rc = cont_first_point(&b, from, a.resume ? NULL : &pts[0]);
    if (rc != HORSE_EXIT_OK)
        fprintf(stderr, "horse continue: %s\n", b.err);
    if (rc == HORSE_EXIT_OK && !a.resume) {
        n = 1;
        progress(&pts[0], 0);
        rc = write_branch(&a, pts, n, NULL, argc, argv);
    }
    if (rc == HORSE_EXIT_OK && a.resume)
        fprintf(stderr, "horse continue: resuming %s after point %d (U %.4f m/s)\n", a.out,
                n - 1, pts[n - 1].u);
    char why[1024] = "";
    int ended = 0;
    if (rc == HORSE_EXIT_OK) {
        cont_report rep = {on_point, on_failed_step, &(branch_out){&a, pts, argc, argv}};
        rc = cont_follow(&b, pts, &n, a.points, to, dir, a.step, &rep, &ended);
        if (rc == HORSE_EXIT_OK && ended) {
            snprintf(why, sizeof why, "%s", b.err);
            rc = write_branch(&a, pts, n, why, argc, argv);
        } else if (rc > 128) {
            fprintf(stderr, "horse continue: interrupted; %s holds %d points (--resume goes on)\n",
                    a.out, n);
        }
    }
    if (rc == HORSE_EXIT_OK) {
        printf("%s: %d points from U = %.4f to %.4f m/s (mean speed %.4f to %.4f m/s)\n", a.out,
               n, pts[0].u, pts[n - 1].u, pts[0].speed, pts[n - 1].speed);
        for (int k = 1; k < n; k++)
            if ((pts[k - 1].max_modulus < 1.0) != (pts[k].max_modulus < 1.0)) {
                double w = (1.0 - pts[k - 1].max_modulus) /
                           (pts[k].max_modulus - pts[k - 1].max_modulus);
                printf("  %s stability between U = %.4f and %.4f m/s (|multiplier| 1 at about "
                       "%.4f): %s\n", pts[k].max_modulus >= 1.0 ? "loses" : "regains",
                       pts[k - 1].u, pts[k].u, pts[k - 1].u + w * (pts[k].u - pts[k - 1].u),
                       cont_crossing_kind(pts[k].max_modulus >= 1.0 ? &pts[k] : &pts[k - 1]));
            }
        if (ended)
            printf("  the branch ends after U = %.4f m/s: %s\n", pts[n - 1].u, why);
    }
    cont_close(&b);
    return rc;
}

