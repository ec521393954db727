/* How a gallop's stability changes with one parameter: its leading Floquet
 * multiplier estimated twice from simulation (stride_modes.h) at each value of a
 * grid of one gait-file key. Each value starts from the cycle of the nearest verified
 * value before it, is brought onto its own cycle by three fixed-point steps of the
 * mode fit (stride_modes_settle), then disturbed in two ways; each change of verdict
 * between neighbours is bisected
 * (docs/orbit.md, "The stability map"). No orbit is solved, so no finite difference
 * is taken. Nothing here prints. */
#ifndef HORSE_PARAM_SCAN_H
#define HORSE_PARAM_SCAN_H

#include "config_params.h"
#include "horse.h"
#include "stride_modes.h"

#define PARAM_SCAN_MAX 256
#define SCAN_SETTLE_STEPS 3      /* fixed-point steps onto the cycle before the estimates */

/* What one value gives. */
enum scan_verdict {
    SCAN_STABLE,                 /* both estimates agree and lie below 1 */
    SCAN_UNSTABLE,               /* both agree and lie above 1 */
    SCAN_UNVERIFIED,             /* they disagree (in modulus or kind) */
    SCAN_FELL,                   /* the horse fell in a run */
    SCAN_FAILED                  /* no period-1 gallop: another discrete state at a touchdown,
                                  * no touchdown, or the integrator failed */
};

typedef struct scan_settings {
    const horse_param *param;    /* the key varied (a double) */
    double accuracy;             /* integrator accuracy of the estimates' runs */
    double settle_accuracy;      /* of the fixed-point steps onto the cycle */
    int skip, strides;           /* touchdowns skipped, then strides fitted (stride_modes.h) */
    double eps;                  /* disturbance of both estimates, every packed entry (SI
                                  * units), in two sign patterns */
    double tolerance;            /* the two estimates agree within this (modulus) */
    double refine;               /* a change of verdict is bisected until the bracket is at
                                  * most twice this (0: not bisected) */
} scan_settings;

/* Settled at accuracy 1e-8; then 2 touchdowns skipped and 16 strides fitted at
 * 1e-10 from disturbances of 1e-5 (at 1e-9 or with 1e-4 the two estimates can
 * disagree by 0.05: docs/orbit.md); tolerance 0.02; no bisection. */
scan_settings scan_default_settings(void);

typedef struct scan_point {
    double value;                /* of the key, its unit */
    int verdict;                 /* enum scan_verdict */
    int bisected;                /* 1: a point of a bisection, 0: of the grid */
    int from;                    /* index of the point whose cycle it started from, -1: the start */
    double settle_diff[SCAN_SETTLE_STEPS];       /* the first touchdown difference of each fixed-point step
                                  * (max-norm, SI units): how far each began from the cycle */
    stride_modes est[2];         /* a, b: from the start disturbed by eps in two patterns */
    char why[256];               /* the reason of FELL or FAILED */
} scan_point;

/* The name of a verdict: "stable", "unstable", "unverified", "fell", "failed". */
const char *scan_verdict_name(int verdict);

/* Called after each new point (pts[n - 1]); a non-zero return stops the scan. */
typedef int (*scan_report_fn)(void *user, const scan_point *pts, int n);

/* From base (its own value of the key first, started from start: the gait's
 * initial state or a state on its cycle), the grid value + k step down to lo and
 * then up to hi (lo <= value <= hi, step > 0), each value a new simulator. A status
 * code (status.h; 128 + the signal when interrupted, the points so far kept) with
 * why in err; pts[0..*n-1] in the order computed. */
int param_scan(const horse_config *base, const horse_state *start, const scan_settings *s,
               double lo, double hi, double step, scan_point *pts, int *n, scan_report_fn report,
               void *user, char *err, size_t errlen);

#endif
