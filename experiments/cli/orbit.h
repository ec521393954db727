/* The gallop's limit cycle, for commands other than horse orbit. */
#ifndef HORSE_ORBIT_H
#define HORSE_ORBIT_H

#include "horse.h"

/* The largest non-trivial Floquet multiplier modulus of the gait's period-1
 * limit cycle: horse orbit's max_modulus with --transient 40 --average 40
 * --segments 16 and otherwise its defaults, the final shooting stage at
 * integrator accuracy ACCURACY (horse orbit's default: 1e-10). Returns a
 * horse exit status (0: converged, stable or not); messages go to stderr
 * naming GAIT. */
int orbit_max_modulus(const char *gait, const horse_config *cfg, double accuracy,
                      double *max_modulus);

#define ORBIT_ACCURACY 1e-10
#define ORBIT_REGRESS_TRANSIENT 40.0 /* s */
#define ORBIT_REGRESS_AVERAGE 40     /* strides */
#define ORBIT_REGRESS_SEGMENTS 16

#endif
