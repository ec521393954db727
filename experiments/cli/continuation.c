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

#include "cli.h"
#include "commands.h"
#include "csv_read.h"
#include "gait_file.h"
#include "horse.h"
#include "interrupt.h"
#include "options.h"
#include "out_file.h"
#include "shooting.h"
#include "stride_map.h"

#define MAX_GAITS 32
#define MAX_POINTS 400
#define SECTION_DIM 26           /* the packed state on the section: 12 q, 13 u, hind1's clock */
#define RETRIES 3                /* halvings of the step before the branch counts as ended */
#define ENDED_MARK "# the branch ended"
#define BRANCH_FD_STEP 1e-5      /* the FD step in state and time of the branch's Jacobians */


/* ------------------------------------------------------------ options */

typedef struct cont_args {
    const char *gaits[MAX_GAITS];
    int n_gaits;
    const char *out, *verify, *verify_points;
    double from, to, step, accuracy, transient, tolerance;
    int from_set, to_set, points, segments, max_iter, resume, verbose, help;
} cont_args;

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
    { "--points", OPT_INTEGER, ARG(points), 2, MAX_POINTS, 0, "N", "a whole number", NULL,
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
    ARG(gaits), MAX_GAITS, "gait file", 0, 0, 19,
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
    a->segments = 8;
    a->max_iter = 12;
    a->accuracy = 1e-8;
    a->transient = 20.0;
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

typedef struct family {
    int n;
    horse_config cfg[MAX_GAITS];     /* ordered by gait.speed */
    const char *path[MAX_GAITS];
} family;

static int by_speed(const void *a, const void *b)
{
    const horse_config *x = a, *y = b;
    return (x->gait.speed > y->gait.speed) - (x->gait.speed < y->gait.speed);
}

static int load_family(const cont_args *a, family *f)
{
    static horse_config loaded[MAX_GAITS];
    f->n = a->n_gaits;
    for (int i = 0; i < f->n; i++) {
        int rc = cli_load_config("continue", a->gaits[i], NULL, 0, 0, &loaded[i]);
        if (rc)
            return rc;
        if (loaded[i].sim.drive != DRIVE_GALLOP || loaded[i].ground.change_time >= 0 ||
            loaded[i].state_given) {
            fprintf(stderr, "horse continue: %s: a family member must gallop autonomously from "
                            "its [start] (sim.drive gallop, no ground.change_time, no [state])\n",
                    a->gaits[i]);
            return HORSE_EXIT_BAD_INPUT;
        }
    }
    /* Sort the paths with the configs: sort indices. */
    int order[MAX_GAITS];
    for (int i = 0; i < f->n; i++)
        order[i] = i;
    for (int i = 1; i < f->n; i++)
        for (int j = i; j > 0 && by_speed(&loaded[order[j - 1]], &loaded[order[j]]) > 0; j--) {
            int t = order[j];
            order[j] = order[j - 1];
            order[j - 1] = t;
        }
    for (int i = 0; i < f->n; i++) {
        f->cfg[i] = loaded[order[i]];
        f->path[i] = a->gaits[order[i]];
        if (i > 0 && !(f->cfg[i].gait.speed > f->cfg[i - 1].gait.speed)) {
            fprintf(stderr, "horse continue: %s and %s have the same gait.speed (%g m/s)\n",
                    f->path[i - 1], f->path[i], f->cfg[i].gait.speed);
            return HORSE_EXIT_BAD_INPUT;
        }
    }
    /* One family: the fixed parameters agree. */
    size_t count;
    const gait_param *params = gait_params(&count);
    for (int i = 1; i < f->n; i++)
        for (size_t k = 0; k < count; k++) {
            const gait_param *p = &params[k];
            if (strcmp(p->section, "gait") == 0 || strcmp(p->section, "start") == 0)
                continue;
            char v0[64], v1[64];
            gait_param_format(p, &f->cfg[0], v0, sizeof v0);
            gait_param_format(p, &f->cfg[i], v1, sizeof v1);
            if (strcmp(v0, v1) != 0) {
                fprintf(stderr, "horse continue: %s.%s differs: %s in %s, %s in %s (a family "
                                "shares every key outside [gait] and [start])\n",
                        p->section, p->key, v0, f->path[0], v1, f->path[i]);
                return HORSE_EXIT_BAD_INPUT;
            }
        }
    return HORSE_EXIT_OK;
}

/* The six unknowns at nominal speed u: linear between the neighbouring
 * members, along the end interval beyond the ends. */
static horse_gait family_at(const family *f, double u)
{
    int i = 0;
    while (i + 2 < f->n && u > f->cfg[i + 1].gait.speed)
        i++;
    const horse_gait *g0 = &f->cfg[i].gait, *g1 = &f->cfg[i + 1].gait;
    double w = (u - g0->speed) / (g1->speed - g0->speed);
    horse_gait g;
    g.speed = u;
    for (int l = 0; l < LIMB_COUNT; l++)
        g.aerial_angle[l] = g0->aerial_angle[l] + w * (g1->aerial_angle[l] - g0->aerial_angle[l]);
    g.v_target_hind = g0->v_target_hind + w * (g1->v_target_hind - g0->v_target_hind);
    g.v_target_fore = g0->v_target_fore + w * (g1->v_target_fore - g0->v_target_fore);
    return g;
}

/* ------------------------------------------------------------ the branch */

/* The shooting problem's user data: the map first (its flow and phase cast
 * the pointer to stride_map), then what set_param needs. */
typedef struct branch_ctx {
    stride_map map;
    const family *fam;
} branch_ctx;

static void set_speed(void *user, double u)
{
    branch_ctx *b = user;
    horse_gait g = family_at(b->fam, u);
    horse_sim_set_gait(b->map.sim, &g);
}

typedef struct branch_point {
    double u;                        /* m/s, the parameter */
    double x0[SECTION_DIM];          /* the orbit on the section */
    double period;                   /* s */
    double speed;                    /* m/s, mean over the period */
    double max_modulus, lead_re, lead_im;
    double residual;
    int iterations, jacobians;
} branch_point;

/* Weights of the arclength norm: the parameter in m/s, the state by its
 * root-mean-square change (units mixed, SI). */
static double weight(int i) { return i == SECTION_DIM ? 1.0 : 1.0 / SECTION_DIM; }

static void as_z(const branch_point *p, double *z)
{
    memcpy(z, p->x0, sizeof p->x0);
    z[SECTION_DIM] = p->u;
}

/* The largest non-trivial multiplier (im >= 0 of a pair); 0 when none. */
static void lead_multiplier(const shoot_result *r, double *re, double *im)
{
    *re = *im = 0.0;
    for (int j = 0; j < r->n; j++)
        if (j != r->trivial) {
            *re = r->re[j];
            *im = fabs(r->im[j]);
            return;
        }
}

/* A point's result from the shooting solution. */
static void fill_point(branch_point *pt, double u, const double *x, double period,
                       const shoot_result *r, horse_sim *sim, const stride_map *m)
{
    pt->u = u;
    memcpy(pt->x0, x, sizeof pt->x0);
    pt->period = period;
    pt->residual = fmax(r->residual, r->phase_residual);
    pt->iterations = r->iterations;
    pt->jacobians = r->jacobians;
    pt->max_modulus = r->max_modulus;
    lead_multiplier(r, &pt->lead_re, &pt->lead_im);
    pt->speed = stride_map_mean_speed(m, sim, x, period);
}

static const char *crossing_kind(const branch_point *p)
{
    if (p->lead_im > 1e-9)
        return "a complex pair (the signature of a Neimark-Sacker bifurcation)";
    return p->lead_re < 0 ? "a real multiplier beyond -1 (the signature of a period doubling)"
                          : "a real multiplier beyond +1 (the signature of a fold)";
}

/* ------------------------------------------------------------ output */

/* The CSV; ended (may be NULL) is why the branch ended, kept as a last
 * comment line so that --resume does not try again. */
static int write_branch(const cont_args *a, const branch_point *pts, int n, const char *ended,
                        int argc, char **argv)
{
    out_file o;
    char err[512];
    if (out_file_open(&o, NULL, a->out, err, sizeof err)) {
        fprintf(stderr, "horse continue: %s\n", err);
        return HORSE_EXIT_FAILURE;
    }
    out_provenance(o.f, argc, argv,
                   "period-1 gallop branch by pseudo-arclength continuation "
                   "(docs/orbit.md); SI units");
    fprintf(o.f, "point,u_m_per_s,mean_speed_m_per_s,period_s,stride_length_m,max_modulus,"
                 "lead_re,lead_im,residual,newton_steps,jacobians");
    for (int i = 0; i < SECTION_DIM; i++)
        fprintf(o.f, ",x0_%d", i + 1);
    fprintf(o.f, "\n");
    for (int k = 0; k < n; k++) {
        const branch_point *p = &pts[k];
        fprintf(o.f, "%d,%.10g,%.10g,%.12g,%.10g,%.8g,%.8g,%.8g,%.3e,%d,%d", k, p->u, p->speed,
                p->period, p->speed * p->period, p->max_modulus, p->lead_re, p->lead_im,
                p->residual, p->iterations, p->jacobians);
        for (int i = 0; i < SECTION_DIM; i++)
            fprintf(o.f, ",%.17g", p->x0[i]);
        fprintf(o.f, "\n");
    }
    if (ended)
        fprintf(o.f, "%s after point %d: %s\n", ENDED_MARK, n - 1, ended);
    if (out_file_commit(&o, err, sizeof err)) {
        fprintf(stderr, "horse continue: %s\n", err);
        return HORSE_EXIT_FAILURE;
    }
    return HORSE_EXIT_OK;
}

/* The ENDED_MARK line of a branch file into why (empty if none). */
static void read_ended(const char *path, char *why, size_t n)
{
    why[0] = '\0';
    FILE *f = fopen(path, "r");
    if (!f)
        return;
    char line[1024];
    while (fgets(line, sizeof line, f))
        if (strncmp(line, ENDED_MARK, strlen(ENDED_MARK)) == 0) {
            line[strcspn(line, "\n")] = '\0';
            snprintf(why, n, "%s", line + 2);
        }
    fclose(f);
}

/* The points of the branch file path into pts (*n of them, at least least);
 * messages begin with opt ("--resume"). */
static int read_branch(const char *path, const char *opt, int least, branch_point *pts, int *n)
{
    csv_table t;
    char err[512];
    if (csv_load(path, &t, err, sizeof err)) {
        fprintf(stderr, "horse continue: %s: %s\n", opt, err);
        return HORSE_EXIT_BAD_INPUT;
    }
    int rc = HORSE_EXIT_OK;
    if (t.n_rows < least || t.n_rows > MAX_POINTS) {
        fprintf(stderr, "horse continue: %s: %s has %d points (%d..%d needed)\n", opt, path,
                t.n_rows, least, MAX_POINTS);
        rc = HORSE_EXIT_BAD_INPUT;
    }
    for (int k = 0; k < t.n_rows && rc == HORSE_EXIT_OK; k++) {
        branch_point *p = &pts[k];
        p->u = csv_number(&t, k, "u_m_per_s");
        p->speed = csv_number(&t, k, "mean_speed_m_per_s");
        p->period = csv_number(&t, k, "period_s");
        p->max_modulus = csv_number(&t, k, "max_modulus");
        p->lead_re = csv_number(&t, k, "lead_re");
        p->lead_im = csv_number(&t, k, "lead_im");
        p->residual = csv_number(&t, k, "residual");
        p->iterations = (int)csv_number(&t, k, "newton_steps");
        p->jacobians = (int)csv_number(&t, k, "jacobians");
        int ok = isfinite(p->u) && p->period > 0;
        for (int i = 0; i < SECTION_DIM; i++) {
            char name[16];
            snprintf(name, sizeof name, "x0_%d", i + 1);
            p->x0[i] = csv_number(&t, k, name);
            ok = ok && isfinite(p->x0[i]);
        }
        if (!ok) {
            fprintf(stderr, "horse continue: %s: %s, point %d: a missing or non-numeric "
                            "field (u_m_per_s, period_s or x0_1..x0_%d)\n", opt, path, k,
                    SECTION_DIM);
            rc = HORSE_EXIT_BAD_INPUT;
        }
    }
    *n = t.n_rows;
    csv_free(&t);
    return rc;
}

/* ------------------------------------------------------------ main */

typedef struct branch_run {
    const cont_args *a;
    family fam;
    branch_ctx ctx;                  /* its map's templates: the discrete state along the stride */
    horse_sim *sim;                  /* shooting accuracy */
    shoot_jacobian *J;
    shoot_options o;
    double x[STRIDE_MAP_MAX_CUTS * SHOOT_MAX_DIM];
} branch_run;

/* The Jacobian storage for the current map: made when there is none, made
 * anew when renew (a segment's dimension changed). */
static int jacobian_for_map(branch_run *b, int renew)
{
    if (b->J && !renew)
        return HORSE_EXIT_OK;
    shoot_jacobian_free(b->J);
    shoot_problem p = stride_map_problem(&b->ctx.map);
    b->J = shoot_jacobian_new(&p);
    if (!b->J) {
        fprintf(stderr, "horse continue: out of memory\n");
        return HORSE_EXIT_FAILURE;
    }
    return HORSE_EXIT_OK;
}

/* A new map through the cuts from a section state x0 at parameter u: the
 * templates and guess x from one pass; the Jacobian storage renewed when a
 * segment's dimension changed. */
static int remap(branch_run *b, const double *x0, double u, double period)
{
    stride_map *m = &b->ctx.map;
    horse_state sec;
    stride_map_unpack(&m->tmpl[0], x0, &sec);
    set_speed(&b->ctx, u);
    int old_dim[STRIDE_MAP_MAX_CUTS];
    memcpy(old_dim, m->dim, sizeof old_dim);
    int rc = stride_map_from_section(m, &sec, period, b->x);
    if (rc != HORSE_EXIT_OK) {
        fprintf(stderr, "horse continue: %s\n", m->err);
        return rc;
    }
    return jacobian_for_map(b, memcmp(old_dim, m->dim, sizeof old_dim) != 0);
}

/* The first point: the member's own orbit at u, from its start. With
 * pt NULL only the reference pass (the templates, for --resume). */
static int first_point(branch_run *b, double u, branch_point *pt)
{
    int member = -1;
    for (int i = 0; i < b->fam.n; i++)
        if (fabs(b->fam.cfg[i].gait.speed - u) < 1e-9)
            member = i;
    if (member < 0) {
        fprintf(stderr, "horse continue: --from %g m/s is not the speed of any gait given\n", u);
        return HORSE_EXIT_BAD_INPUT;
    }
    char err[512];
    horse_sim *fast = horse_sim_create(&b->fam.cfg[member], err, sizeof err);
    if (!fast) {
        fprintf(stderr, "horse continue: %s: %s\n", b->fam.path[member], err);
        return HORSE_EXIT_BAD_INPUT;
    }
    stride_map *m = &b->ctx.map;
    double period, delta;
    set_speed(&b->ctx, u);
    int rc = stride_map_reference(m, fast, b->a->transient, 1, b->x, &period, &delta);
    horse_sim_destroy(fast);
    if (rc != HORSE_EXIT_OK)
        fprintf(stderr, "horse continue: %s\n", m->err);
    if (rc != HORSE_EXIT_OK || !pt)
        return rc;
    rc = jacobian_for_map(b, 1);
    if (rc != HORSE_EXIT_OK)
        return rc;
    shoot_problem p = stride_map_problem(m);
    shoot_result r;
    if (shoot_solve(&p, &b->o, b->J, b->x, &period, &r)) {
        fprintf(stderr, "horse continue: %s: no periodic orbit to start from: %s\n",
                b->fam.path[member], r.message);
        return interrupt_signal() ? 128 + interrupt_signal() : HORSE_EXIT_FAILURE;
    }
    if (p.dim[0] != SECTION_DIM) {
        fprintf(stderr, "horse continue: the section state has %d entries, not %d\n", p.dim[0],
                SECTION_DIM);
        return HORSE_EXIT_FAILURE;
    }
    fill_point(pt, u, b->x, period, &r, b->sim, m);
    return HORSE_EXIT_OK;
}

/* One step from prev (and before it, older; NULL: a step at fixed u = prev->u
 * + ds): predict, remap, solve. 0, or non-zero with why. */
static int step(branch_run *b, const branch_point *older, const branch_point *prev, double ds,
                double dir, branch_point *pt, char *why, size_t n)
{
    stride_map *m = &b->ctx.map;
    double z0[SECTION_DIM + 1], z1[SECTION_DIM + 1], t[SECTION_DIM + 1], a[SECTION_DIM + 1];
    double pred[SECTION_DIM + 1];
    as_z(prev, z1);
    if (older) {
        as_z(older, z0);
        double norm = 0.0;
        for (int i = 0; i <= SECTION_DIM; i++) {
            t[i] = z1[i] - z0[i];
            norm += weight(i) * t[i] * t[i];
        }
        norm = sqrt(norm);
        for (int i = 0; i <= SECTION_DIM; i++) {
            t[i] /= norm;
            a[i] = weight(i) * t[i];
            pred[i] = z1[i] + ds * t[i];
        }
    } else {
        memcpy(pred, z1, sizeof pred);
        pred[SECTION_DIM] += dir * ds;
    }
    double u = pred[SECTION_DIM], period = prev->period;
    if (remap(b, pred, u, period) != HORSE_EXIT_OK) {
        snprintf(why, n, "the predicted start does not make a stride of the same discrete "
                         "states (see the message above)");
        return 1;
    }
    shoot_problem p = stride_map_problem(m);
    shoot_result r;
    int rc;
    if (older) {
        shoot_arclength arc = {set_speed, a, z1, ds, 1e-4};
        rc = shoot_solve_arclength(&p, &b->o, &arc, b->J, b->x, &period, &u, &r);
    } else {
        rc = shoot_solve(&p, &b->o, b->J, b->x, &period, &r);
    }
    if (rc) {
        snprintf(why, n, "%s", r.message);
        return 1;
    }
    fill_point(pt, u, b->x, period, &r, b->sim, m);
    return 0;
}

/* The shooting simulator at --accuracy and the solver's options. */
static int make_shooting(branch_run *b)
{
    const cont_args *a = b->a;
    horse_config cfg = stride_map_at_accuracy(&b->fam.cfg[0], a->accuracy);
    char err[512];
    b->sim = horse_sim_create(&cfg, err, sizeof err);
    if (!b->sim) {
        fprintf(stderr, "horse continue: %s: %s\n", b->fam.path[0], err);
        return HORSE_EXIT_BAD_INPUT;
    }
    b->ctx.fam = &b->fam;
    b->ctx.map.sim = b->sim;
    b->ctx.map.m = a->segments;
    shoot_default_options(&b->o);
    b->o.log = a->verbose ? stderr : NULL;
    b->o.tol = 100 * a->accuracy;
    b->o.max_iter = a->max_iter;
    b->o.fd_step = b->o.fd_time = BRANCH_FD_STEP;
    b->o.stall_ratio = 0.5;
    b->o.final_jacobian = 1;
    return HORSE_EXIT_OK;
}

static void progress(const branch_point *p, int k)
{
    fprintf(stderr, "horse continue: point %d: U %.4f m/s, speed %.4f m/s, stride %.4f m, "
                    "max |multiplier| %.4f (%+.4f %+.4fi), residual %.1e, %d Newton steps\n",
            k, p->u, p->speed, p->speed * p->period, p->max_modulus, p->lead_re, p->lead_im,
            p->residual, p->iterations);
}

/* ------------------------------------------------------------ --verify */

/* The four settings of a point's multipliers: the branch's own first. */
#define VERIFY_SETTINGS 4
static const struct verify_setting {
    const char *name;            /* column suffix */
    double fd;                   /* FD step in state and time */
    double accuracy_factor;      /* times --accuracy */
} verify_settings[VERIFY_SETTINGS] = {
    {"base", BRANCH_FD_STEP, 1.0},
    {"fd_large", 10 * BRANCH_FD_STEP, 1.0},
    {"fd_small", 0.1 * BRANCH_FD_STEP, 1.0},
    {"accurate", BRANCH_FD_STEP, 1e-2},
};

typedef struct verify_row {
    int point;
    double u, speed, stored;     /* the branch file's U, mean speed, max_modulus */
    double mod[VERIFY_SETTINGS], re[VERIFY_SETTINGS], im[VERIFY_SETTINGS];
    double residual[VERIFY_SETTINGS]; /* of the rebuilt map's pass, at that accuracy */
    long evaluations;            /* derivative evaluations of the segment flows, all four */
    double cpu_s;                /* process CPU seconds, all four */
    double spread;               /* largest minus smallest of the four moduli */
    double diff;                 /* base minus stored */
    int agree;
} verify_row;

static double cpu_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* "I,J-K,..." into sel[0..n-1] (1: verify). 0, or -1 with a message. */
static int parse_point_list(const char *list, int n, const char *branch, int *sel)
{
    const char *p = list;
    for (;;) {
        char *end;
        errno = 0;
        long i = strtol(p, &end, 10), j = i;
        int ok = end != p && errno == 0;
        if (ok && *end == '-') {
            const char *q = end + 1;
            j = strtol(q, &end, 10);
            ok = end != q && errno == 0 && j >= i;
        }
        ok = ok && (*end == ',' || *end == '\0');
        if (!ok) {
            fprintf(stderr, "horse continue: --verify-points: '%s' is not a list of point "
                            "numbers (I,J-K,...)\n", list);
            return -1;
        }
        if (i < 0 || j >= n) {
            fprintf(stderr, "horse continue: --verify-points: %s has points 0..%d, not %ld\n",
                    branch, n - 1, i < 0 ? i : j);
            return -1;
        }
        for (long k = i; k <= j; k++)
            sel[k] = 1;
        if (*end == '\0')
            return 0;
        p = end + 1;
    }
}

/* The line that must be the same in a file --resume goes on with. */
static void verify_settings_line(const cont_args *a, char *buf, size_t n)
{
    snprintf(buf, n, "# settings: accuracy %g, segments %d, transient %g s, tolerance %g; "
                     "FD step in state and time / accuracy: base %g / %g, fd_large %g / %g, "
                     "fd_small %g / %g, accurate %g / %g",
             a->accuracy, a->segments, a->transient, a->tolerance,
             verify_settings[0].fd, a->accuracy * verify_settings[0].accuracy_factor,
             verify_settings[1].fd, a->accuracy * verify_settings[1].accuracy_factor,
             verify_settings[2].fd, a->accuracy * verify_settings[2].accuracy_factor,
             verify_settings[3].fd, a->accuracy * verify_settings[3].accuracy_factor);
}

static int write_verified(const cont_args *a, const verify_row *rows, const int *done, int n,
                          int argc, char **argv)
{
    out_file o;
    char err[512], line[512];
    if (out_file_open(&o, NULL, a->out, err, sizeof err)) {
        fprintf(stderr, "horse continue: %s\n", err);
        return HORSE_EXIT_FAILURE;
    }
    out_provenance(o.f, argc, argv,
                   "Floquet multipliers of branch points re-evaluated at four settings, no "
                   "Newton (docs/orbit.md, \"Are the branch's multipliers numerical?\"); "
                   "agree = 1 when the four max |multiplier| and base minus the branch's own "
                   "are within the tolerance");
    fprintf(o.f, "# branch: %s\n", a->verify);
    verify_settings_line(a, line, sizeof line);
    fprintf(o.f, "%s\n# points:", line);
    for (int k = 0, first = 1; k < n; k++)
        if (done[k]) {
            fprintf(o.f, "%s%d", first ? " " : ",", k);
            first = 0;
        }
    fprintf(o.f, "\npoint,u_m_per_s,mean_speed_m_per_s,stored_max_modulus");
    for (int s = 0; s < VERIFY_SETTINGS; s++)
        fprintf(o.f, ",max_modulus_%s,lead_re_%s,lead_im_%s,residual_%s",
                verify_settings[s].name, verify_settings[s].name, verify_settings[s].name,
                verify_settings[s].name);
    fprintf(o.f, ",spread,base_minus_stored,agree,evaluations,cpu_s\n");
    for (int k = 0; k < n; k++) {
        if (!done[k])
            continue;
        const verify_row *r = &rows[k];
        fprintf(o.f, "%d,%.10g,%.10g,%.8g", r->point, r->u, r->speed, r->stored);
        for (int s = 0; s < VERIFY_SETTINGS; s++)
            fprintf(o.f, ",%.8g,%.8g,%.8g,%.3e", r->mod[s], r->re[s], r->im[s], r->residual[s]);
        fprintf(o.f, ",%.3e,%.3e,%d,%ld,%.1f\n", r->spread, r->diff, r->agree, r->evaluations,
                r->cpu_s);
    }
    if (out_file_commit(&o, err, sizeof err)) {
        fprintf(stderr, "horse continue: %s\n", err);
        return HORSE_EXIT_FAILURE;
    }
    return HORSE_EXIT_OK;
}

/* The rows --out already has (--resume), into rows and done. */
static int read_verified(const cont_args *a, int n, verify_row *rows, int *done)
{
    char err[512], want[512], line[1024];
    verify_settings_line(a, want, sizeof want);
    FILE *f = fopen(a->out, "r");
    if (!f)
        return HORSE_EXIT_OK;    /* nothing yet */
    int same = 0;
    while (fgets(line, sizeof line, f))
        if (strncmp(line, "# settings:", 11) == 0) {
            line[strcspn(line, "\n")] = '\0';
            same = strcmp(line, want) == 0;
        }
    fclose(f);
    if (!same) {
        fprintf(stderr, "horse continue: --resume: %s was made with other settings than\n"
                        "  %s\n  (or is no --verify output)\n", a->out, want);
        return HORSE_EXIT_BAD_INPUT;
    }
    csv_table t;
    if (csv_load(a->out, &t, err, sizeof err)) {
        fprintf(stderr, "horse continue: --resume: %s\n", err);
        return HORSE_EXIT_BAD_INPUT;
    }
    int rc = HORSE_EXIT_OK;
    for (int i = 0; i < t.n_rows && rc == HORSE_EXIT_OK; i++) {
        double k = csv_number(&t, i, "point");
        if (!(k >= 0 && k < n && k == floor(k))) {
            fprintf(stderr, "horse continue: --resume: %s, row %d: point is not one of the "
                            "branch's 0..%d\n", a->out, i + 1, n - 1);
            rc = HORSE_EXIT_BAD_INPUT;
            break;
        }
        verify_row *r = &rows[(int)k];
        r->point = (int)k;
        r->u = csv_number(&t, i, "u_m_per_s");
        r->speed = csv_number(&t, i, "mean_speed_m_per_s");
        r->stored = csv_number(&t, i, "stored_max_modulus");
        for (int s = 0; s < VERIFY_SETTINGS; s++) {
            char name[64];
            const char *sn = verify_settings[s].name;
            snprintf(name, sizeof name, "max_modulus_%s", sn);
            r->mod[s] = csv_number(&t, i, name);
            snprintf(name, sizeof name, "lead_re_%s", sn);
            r->re[s] = csv_number(&t, i, name);
            snprintf(name, sizeof name, "lead_im_%s", sn);
            r->im[s] = csv_number(&t, i, name);
            snprintf(name, sizeof name, "residual_%s", sn);
            r->residual[s] = csv_number(&t, i, name);
        }
        r->spread = csv_number(&t, i, "spread");
        r->diff = csv_number(&t, i, "base_minus_stored");
        r->agree = csv_number(&t, i, "agree") == 1;
        r->evaluations = (long)csv_number(&t, i, "evaluations");
        r->cpu_s = csv_number(&t, i, "cpu_s");
        done[(int)k] = 1;
    }
    csv_free(&t);
    return rc;
}

/* One setting at point p: the map rebuilt at p's U from x0 on sim, the
 * Jacobian at the rebuilt pass (tolerance infinite: no Newton step), the
 * multipliers. 0, or non-zero with a message. */
static int verify_one(branch_run *b, horse_sim *sim, double fd, const branch_point *p,
                      verify_row *row, int s, long *flows)
{
    b->ctx.map.sim = sim;
    b->o.fd_step = b->o.fd_time = fd;
    b->o.tol = INFINITY;
    double period = p->period;
    if (remap(b, p->x0, p->u, period) != HORSE_EXIT_OK)
        return 1;
    shoot_problem pr = stride_map_problem(&b->ctx.map);
    shoot_result r;
    if (shoot_solve(&pr, &b->o, b->J, b->x, &period, &r)) {
        fprintf(stderr, "horse continue: --verify: point %d: %s\n", row->point, r.message);
        return 1;
    }
    row->mod[s] = r.max_modulus;
    lead_multiplier(&r, &row->re[s], &row->im[s]);
    row->residual[s] = fmax(r.residual, r.phase_residual);
    *flows = r.flows;
    fprintf(stderr, "horse continue: --verify: point %d: the rebuilt pass closes to %.2e, "
                    "misses the section by %.2e m\n", row->point, r.residual, r.phase_residual);
    return 0;
}

static void verify_point(branch_run *b, horse_sim *const *sims, const branch_point *p, int k,
                         verify_row *row)
{
    const cont_args *a = b->a;
    row->point = k;
    row->u = p->u;
    row->speed = p->speed;
    row->stored = p->max_modulus;
    row->evaluations = 0;
    row->cpu_s = 0.0;
    double lo = INFINITY, hi = -INFINITY;
    int ok = 1;
    for (int s = 0; s < VERIFY_SETTINGS && !interrupt_signal(); s++) {
        const struct verify_setting *vs = &verify_settings[s];
        row->mod[s] = row->re[s] = row->im[s] = row->residual[s] = NAN;
        b->ctx.map.evaluations = 0;
        double t0 = cpu_seconds();
        long flows = 0;
        if (verify_one(b, sims[s], vs->fd, p, row, s, &flows))
            ok = 0;
        double dt = cpu_seconds() - t0;
        row->evaluations += b->ctx.map.evaluations;
        row->cpu_s += dt;
        if (interrupt_signal())
            break;
        fprintf(stderr, "horse continue: --verify: point %d (U %.4f m/s), FD %g, accuracy %g: "
                        "max |multiplier| %.4f (%+.4f %+.4fi); %ld segment flows, %ld "
                        "evaluations, %.1f s CPU\n",
                k, p->u, vs->fd, a->accuracy * vs->accuracy_factor, row->mod[s], row->re[s],
                row->im[s], flows, b->ctx.map.evaluations, dt);
        lo = fmin(lo, row->mod[s]);
        hi = fmax(hi, row->mod[s]);
    }
    row->spread = ok ? hi - lo : NAN;
    row->diff = row->mod[0] - row->stored;
    row->agree = ok && row->spread <= a->tolerance && fabs(row->diff) <= a->tolerance;
}

static int verify_branch(const cont_args *a, int argc, char **argv)
{
    static branch_run b;
    static branch_point pts[MAX_POINTS];
    static verify_row rows[MAX_POINTS];
    int sel[MAX_POINTS] = {0}, done[MAX_POINTS] = {0};
    const char *inputs[MAX_GAITS + 1];
    for (int i = 0; i < a->n_gaits; i++)
        inputs[i] = a->gaits[i];
    inputs[a->n_gaits] = a->verify;
    if (cli_check_output("continue", inputs, a->n_gaits + 1, NULL, a->out))
        return HORSE_EXIT_BAD_INPUT;
    memset(&b, 0, sizeof b);
    b.a = a;
    int n = 0;
    int rc = load_family(a, &b.fam);
    if (rc == HORSE_EXIT_OK)
        rc = read_branch(a->verify, "--verify", 1, pts, &n);
    if (rc)
        return rc;
    if (a->verify_points) {
        if (parse_point_list(a->verify_points, n, a->verify, sel))
            return HORSE_EXIT_BAD_INPUT;
    } else {
        for (int k = 0; k < n; k++)
            sel[k] = 1;
    }
    if (a->from_set && fabs(a->from - pts[0].u) > 1e-9) {
        fprintf(stderr, "horse continue: --verify: %s starts at U = %g m/s, not at --from %g\n",
                a->verify, pts[0].u, a->from);
        return HORSE_EXIT_BAD_INPUT;
    }
    if (a->resume && (rc = read_verified(a, n, rows, done)) != HORSE_EXIT_OK)
        return rc;
    rc = make_shooting(&b);
    if (rc)
        return rc;
    horse_sim *sims[VERIFY_SETTINGS];
    horse_sim *fine = NULL;
    for (int s = 0; s < VERIFY_SETTINGS; s++) {
        if (verify_settings[s].accuracy_factor == 1.0) {
            sims[s] = b.sim;
            continue;
        }
        if (!fine) {
            horse_config cfg = stride_map_at_accuracy(
                &b.fam.cfg[0], a->accuracy * verify_settings[s].accuracy_factor);
            char err[512];
            fine = horse_sim_create(&cfg, err, sizeof err);
            if (!fine) {
                fprintf(stderr, "horse continue: %s: %s\n", b.fam.path[0], err);
                horse_sim_destroy(b.sim);
                return HORSE_EXIT_BAD_INPUT;
            }
        }
        sims[s] = fine;
    }
    interrupt_install();
    /* The section's height and templates as the branch had them: point 0's
     * member's reference pass (as --resume does), when there is work. */
    int todo = 0;
    for (int k = 0; k < n; k++)
        todo += sel[k] && !done[k];
    if (todo)
        rc = first_point(&b, pts[0].u, NULL);
    int failed = 0;
    for (int k = 0; k < n && rc == HORSE_EXIT_OK; k++) {
        if (!sel[k] || done[k])
            continue;
        verify_point(&b, sims, &pts[k], k, &rows[k]);
        if (interrupt_signal()) {
            int kept = 0;
            for (int j = 0; j < n; j++)
                kept += done[j];
            fprintf(stderr, "horse continue: interrupted at point %d; %s keeps the %d points "
                            "done (--resume goes on)\n", k, a->out, kept);
            rc = 128 + interrupt_signal();
            break;
        }
        failed += isnan(rows[k].spread);
        done[k] = 1;
        rc = write_verified(a, rows, done, n, argc, argv);
    }
    if (rc == HORSE_EXIT_OK) {
        int agree = 0, total = 0;
        for (int k = 0; k < n; k++)
            if (sel[k] && done[k]) {
                const verify_row *r = &rows[k];
                total++;
                agree += r->agree;
                printf("point %d, U %.4f m/s: stored %.4f; base %.4f, FD 10x %.4f, FD 0.1x "
                       "%.4f, accuracy / 100 %.4f: spread %.4f, base - stored %+.4f: %s\n",
                       k, r->u, r->stored, r->mod[0], r->mod[1], r->mod[2], r->mod[3],
                       r->spread, r->diff, r->agree ? "agree" : "DISAGREE");
            }
        printf("%s: %d of %d points agree within %g\n", a->out, agree, total, a->tolerance);
        if (failed)
            rc = HORSE_EXIT_FAILURE;
    }
    shoot_jacobian_free(b.J);
    horse_sim_destroy(fine);
    horse_sim_destroy(b.sim);
    return rc;
}

int cmd_continue(int argc, char **argv)
{
    static branch_run b;
    static branch_point pts[MAX_POINTS];
    cont_args a;
    int rc = parse_args(argc, argv, &a);
    if (rc != HORSE_EXIT_OK)
        return rc;
    if (a.help) {
        usage_continue(stdout);
        return HORSE_EXIT_OK;
    }
    if (a.verify)
        return verify_branch(&a, argc, argv);
    /* The branch file is an input too when resumed, and meant to grow. */
    if (cli_check_output("continue", a.gaits, a.n_gaits, NULL, a.out))
        return HORSE_EXIT_BAD_INPUT;
    memset(&b, 0, sizeof b);
    b.a = &a;
    rc = load_family(&a, &b.fam);
    if (rc)
        return rc;
    double from = a.from_set ? a.from : b.fam.cfg[0].gait.speed;
    double to = a.to_set ? a.to : b.fam.cfg[b.fam.n - 1].gait.speed;
    if (from == to) {
        fprintf(stderr, "horse continue: --from and --to are both %g m/s\n", from);
        return HORSE_EXIT_BAD_INPUT;
    }
    double dir = to > from ? 1.0 : -1.0;
    int n = 0;
    if (a.resume) {
        rc = read_branch(a.out, "--resume", 2, pts, &n);
        if (rc)
            return rc;
        if (fabs(pts[0].u - from) > 1e-9) {
            fprintf(stderr, "horse continue: --resume: %s starts at U = %g m/s, not at --from "
                            "%g\n", a.out, pts[0].u, from);
            return HORSE_EXIT_BAD_INPUT;
        }
        char why[1024];
        read_ended(a.out, why, sizeof why);
        if (why[0]) {
            printf("%s: %d points, nothing to resume: %s\n", a.out, n, why);
            return HORSE_EXIT_OK;
        }
    }
    rc = make_shooting(&b);
    if (rc)
        return rc;
    interrupt_install();

    rc = first_point(&b, from, a.resume ? NULL : &pts[0]);
    if (rc == HORSE_EXIT_OK && !a.resume) {
        n = 1;
        progress(&pts[0], 0);
        rc = write_branch(&a, pts, n, NULL, argc, argv);
    }
    if (rc == HORSE_EXIT_OK && a.resume)
        fprintf(stderr, "horse continue: resuming %s after point %d (U %.4f m/s)\n", a.out,
                n - 1, pts[n - 1].u);
    char why[512] = "";
    int ended = 0;
    double ds = a.step;
    while (rc == HORSE_EXIT_OK && n < a.points && dir * (pts[n - 1].u - to) < 0) {
        int ok = 0;
        double h = ds;
        for (int tries = 0; tries <= RETRIES && !ok; tries++, h *= 0.5) {
            if (interrupt_signal())
                break;
            ok = step(&b, n >= 2 ? &pts[n - 2] : NULL, &pts[n - 1], h, dir, &pts[n], why,
                      sizeof why) == 0;
            if (!ok)
                fprintf(stderr, "horse continue: step from point %d with arclength %.4g failed: "
                                "%s\n", n - 1, h, why);
        }
        if (interrupt_signal()) {
            fprintf(stderr, "horse continue: interrupted; %s holds %d points (--resume goes on)\n",
                    a.out, n);
            rc = 128 + interrupt_signal();
            break;
        }
        if (!ok) {
            ended = 1;
            break;
        }
        progress(&pts[n], n);
        n++;
        rc = write_branch(&a, pts, n, NULL, argc, argv);
    }
    if (ended)
        rc = write_branch(&a, pts, n, why, argc, argv);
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
                       crossing_kind(pts[k].max_modulus >= 1.0 ? &pts[k] : &pts[k - 1]));
            }
        if (ended)
            printf("  the branch ends after U = %.4f m/s: %s\n", pts[n - 1].u, why);
    }
    shoot_jacobian_free(b.J);
    horse_sim_destroy(b.sim);
    return rc;
}
