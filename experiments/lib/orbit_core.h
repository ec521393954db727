/* The gallop's limit cycle by multiple shooting (experiments/lib/stride_map.h
 * on experiments/lib/shooting.h): the reference pass and the two shooting
 * stages of horse orbit, which horse regress uses too (docs/orbit.md). Returns
 * status codes (status.h) with the message of a failure in the caller's
 * buffer; prints nothing but the Newton progress, to o->log when given. */
#ifndef HORSE_ORBIT_CORE_H
#define HORSE_ORBIT_CORE_H

#include <stddef.h>
#include <stdio.h>

#include "horse.h"
#include "shooting.h"
#include "stride_map.h"

#define ORBIT_ACCURACY 1e-10
/* The other defaults of orbit_default_options, as literals that --help prints. */
#define ORBIT_SEGMENTS 8
#define ORBIT_MAX_ITER 10
#define ORBIT_TOL 1e-8
#define ORBIT_COARSE_ACCURACY 1e-8
#define ORBIT_TRANSIENT_S 20
#define ORBIT_FD_STEP 1e-5
#define ORBIT_REGRESS_TRANSIENT 40.0 /* s */
#define ORBIT_REGRESS_AVERAGE 40     /* strides */
#define ORBIT_REGRESS_SEGMENTS 16

typedef struct orbit_options {
    const char *gait;            /* named in the messages */
    int segments, max_iter, average, strides;
    double tol, accuracy, coarse_accuracy, transient, fd_step;
    FILE *log;                   /* Newton progress (horse orbit --verbose), or NULL */
    const char *name;            /* the log lines' prefix, e.g. "horse orbit" */
} orbit_options;

/* A converged orbit. */
typedef struct orbit_solution {
    stride_map c;
    double x[STRIDE_MAP_MAX_CUTS * SHOOT_MAX_DIM];
    shoot_result res;
    double delta;                /* s, section to hind1 touchdown on the reference pass */
    double speed;                /* m/s, mean over one period */
    int coarse_steps;
} orbit_solution;

/* horse orbit's defaults. */
void orbit_default_options(orbit_options *o);

/* The gait's checks before shooting (an autonomous gallop): ANALYSIS_OK, or
 * ANALYSIS_BAD_INPUT with the reason in err. */
int orbit_check_autonomous(const horse_config *cfg, char *err, size_t errlen);

/* The reference pass and the two shooting stages. ANALYSIS_OK with the
 * orbit in sol; else a status code (128 + signal when interrupted) with the
 * message in err. */
int orbit_solve(const orbit_options *o, const horse_config *cfg, orbit_solution *sol,
                char *err, size_t errlen);

/* The options of horse regress's orbit (its largest multiplier modulus):
 * horse orbit's with --transient 40 --average 40 --segments 16, the final
 * stage at ACCURACY. */
void orbit_regress_options(orbit_options *o, const char *gait, double accuracy);

#endif
