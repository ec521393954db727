/* The gait metrics of one run, for the numerical studies (`horse precision`,
 * `horse regress`, `horse bench`): the cycles `horse check` tests (the N
 * cycles, hind1 touchdown to the next, that start after the transient;
 * experiments/lib/strides.h) and what they average to, the centre of mass and
 * pitch at a few probe times, the energy book's residual and the cost.
 * Units: SI, angles in radians. */
#ifndef HORSE_GAIT_METRICS_H
#define HORSE_GAIT_METRICS_H

#include <stddef.h>
#include "horse.h"

#define GAIT_METRICS_INTERVAL 0.002     /* s, sample spacing (as horse check) */
#define GAIT_METRICS_MAX_PROBES 4

typedef struct gait_metrics {
    horse_result result;                /* status, t_end, steps, realizations (evaluations) */
    double wall_s;                      /* s, wall time of the run (never printed by tests) */
    int cycles;                         /* cycles measured: N, or fewer if the run ended first */
    int clean;                          /* clean gallop strides among them */
    /* Over the measured cycles; NAN unless all N were measured. */
    double stride_frequency;            /* Hz, cycles / their total time */
    double mean_speed;                  /* m/s, centre-of-mass travel / time */
    double contact_time;                /* s, time a foot spends in the ground a cycle, mean over
                                           the four limbs and the cycles (as horse sweep) */
    double apex_height;                 /* m, highest centre of mass of a cycle, mean */
    /* Energy book: max over the run of |energy_balance| over the net actuator
     * work at the end of the run (dimensionless; 0 for exact physics). */
    double energy_residual;
    /* At the probe times (NAN if the run ended before). */
    int n_probes;
    double probe_t[GAIT_METRICS_MAX_PROBES];
    double probe_x[GAIT_METRICS_MAX_PROBES];     /* m, centre of mass */
    double probe_z[GAIT_METRICS_MAX_PROBES];     /* m, centre of mass */
    double probe_pitch[GAIT_METRICS_MAX_PROBES]; /* rad, body pitch */
} gait_metrics;

/* Run cfg (its sim.output_interval is replaced by GAIT_METRICS_INTERVAL)
 * until N cycles after the transient are complete, or the horse falls, or
 * transient + 3 N 0.447 s + 5 s; probes (n_probes <= GAIT_METRICS_MAX_PROBES)
 * must be multiples of GAIT_METRICS_INTERVAL. Returns 0 when the run was
 * made (a fall or too few cycles is not an error: see result.status and
 * cycles), ANALYSIS_FAILED (status.h) with a message in err when the model could not
 * be built, the integrator failed or memory ran out, and 128 + signal when
 * interrupted (interrupt.h). */
int gait_metrics_run(const horse_config *cfg, double transient, int cycles,
                     const double *probes, int n_probes, gait_metrics *out,
                     char *err, size_t errlen);

/* 1 if every metric was measured (N cycles, all clean, no fall before them). */
int gait_metrics_complete(const gait_metrics *m, int cycles);

/* Largest relative difference of the four gait metrics (stride frequency,
 * mean speed, contact time, apex height) from a reference; NAN if either
 * is incomplete. */
double gait_metrics_max_rel_error(const gait_metrics *m, const gait_metrics *ref);

/* Name of an integrator as the command line spells it (merson, rk3,
 * feldberg, cpodes, fixed). */
const char *gait_metrics_integrator_name(int integrator);

/* "gcc 12.2.0, Simbody 3.7, RelWithDebInfo": the compiler of this file, the
 * Simbody version and the build type CMake passed in. */
const char *gait_metrics_build_info(void);

#endif
