/* The gallop's period-1 orbit followed across speed: pseudo-arclength continuation
 * of the stride map (stride_map.h) of a family of gaits (family.h) in the nominal
 * speed U (docs/orbit.md, "Continuation across speed"). The library computes the
 * points; the command (experiments/cli/continuation.c) chooses the steps, prints
 * and writes them (branch_file.h). Nothing here prints. */
#ifndef HORSE_CONTINUATION_H
#define HORSE_CONTINUATION_H

#include <stdio.h>

#include "family.h"
#include "horse.h"
#include "shooting.h"
#include "stride_map.h"

#define CONT_SECTION_DIM 26      /* the packed state on the section: 12 q, 13 u, hind1's clock */
#define CONT_FD_STEP 1e-5        /* the FD step in state and time of the branch's Jacobians */

/* One point of a branch. */
typedef struct branch_point {
    double u;                        /* m/s, the parameter */
    double x0[CONT_SECTION_DIM];     /* the orbit on the section (SI units) */
    double period;                   /* s */
    double speed;                    /* m/s, mean over the period */
    double max_modulus, lead_re, lead_im; /* the largest non-trivial multiplier */
    double residual;                 /* of the shooting equations and the phase condition */
    int iterations, jacobians;       /* Newton steps and Jacobians it took */
} branch_point;

typedef struct cont_settings {
    int segments;                /* shooting segments a stride */
    double accuracy;             /* integrator accuracy of the shooting; Newton to 100 times it */
    double transient;            /* s simulated before the first reference pass */
    int max_iter;                /* Newton steps a point */
    FILE *newton_log;            /* Newton's progress lines, or NULL */
} cont_settings;

/* The settings horse continue has by default, and with which the committed branch was
 * made: 8 segments, accuracy 1e-8, a 20 s transient, 12 Newton steps, no log. A
 * branch's section and templates are those of the settings it was made with. */
cont_settings cont_default_settings(void);

/* The shooting problem's user data: the map first (its flow and phase condition
 * cast the pointer to stride_map), then what the parameter setter needs. */
typedef struct cont_ctx {
    stride_map map;
    const family *fam;
} cont_ctx;

typedef struct cont_run {
    const family *fam;
    cont_settings set;
    cont_ctx ctx;                    /* its map's templates: the discrete state along the stride */
    horse_sim *sim;                  /* at the shooting accuracy */
    shoot_jacobian *J;
    shoot_options o;
    double x[STRIDE_MAP_MAX_CUTS * SHOOT_MAX_DIM]; /* the cut states of the last solve */
    char err[1024];                  /* the message of the last failure */
} cont_run;

/* The shooting simulator and the solver's options for fam (which must outlive b). */
int cont_open(cont_run *b, const family *fam, const cont_settings *s);
void cont_close(cont_run *b);

/* Point 0: the orbit of the member whose speed is u, from its start, as horse orbit
 * finds it. With pt NULL only the reference pass (the section and the templates a
 * resumed branch needs). */
int cont_first_point(cont_run *b, double u, branch_point *pt);

/* One step of arclength ds from prev (older before it; older NULL: a step at fixed
 * U = prev->u + dir ds): predict along the secant, rebuild the map, solve. 0, or
 * non-zero with why in b->err. */
int cont_step(cont_run *b, const branch_point *older, const branch_point *prev, double ds,
              double dir, branch_point *pt);

/* The map rebuilt at u from the section state x0: one pass places the cuts and
 * gives the templates and the guess b->x; the Jacobian storage renewed when a
 * segment's dimension changed. */
int cont_remap(cont_run *b, const double *x0, double u, double period);

/* What cont_follow reports, to the caller's code: each new point (the points are
 * pts[0..n-1]; a non-zero return stops the branch with that status), and each
 * failed step before it is halved (from: the point stepped from; why: the reason). */
typedef struct cont_report {
    int (*point)(void *user, int n);
    void (*failed_step)(void *user, int from, double ds, const char *why);
    void *user;
} cont_report;

#define CONT_RETRIES 3           /* halvings of a failed step before the branch counts as ended */

/* The branch from pts[0..*n-1] (*n >= 1) on toward U = to in direction dir (+1 or
 * -1), steps of arclength ds, until max_points points or a step fails
 * CONT_RETRIES + 1 times (*ended = 1, the reason in b->err). A status code, or
 * 128 + the signal when interrupted (the points so far are kept). */
int cont_follow(cont_run *b, branch_point *pts, int *n, int max_points, double to, double dir,
                double ds, const cont_report *rep, int *ended);

/* The largest non-trivial multiplier of r (im >= 0 of a pair); 0 when none. */
void cont_lead_multiplier(const shoot_result *r, double *re, double *im);

/* What crosses |mu| = 1 at p: a complex pair, a real multiplier beyond -1 or +1. */
const char *cont_crossing_kind(const branch_point *p);

#endif
