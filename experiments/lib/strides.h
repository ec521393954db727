/* Strides: a run cut into galloping cycles, each with its metrics.
 *
 * A cycle runs from one hind1 touchdown to the next. Feed a stride_log the
 * events (horse_event_fn) and the samples (horse_sample_fn) of a run; it
 * closes a stride_record at every hind1 touchdown after the first.
 * Units: SI, angles in radians. */
#ifndef HORSE_STRIDES_H
#define HORSE_STRIDES_H

#include "horse.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct stride_record {
    double t_start, t_end;              /* s, hind1 touchdown to the next */
    double duration;                    /* s; stride frequency = 1 / duration */
    double length;                      /* m, centre-of-mass travel in the cycle */
    double mean_speed;                  /* m/s, length / duration */
    double apex_height;                 /* m, highest centre of mass in the cycle */
    double pitch_at_touchdown;          /* rad, body pitch at the hind1 touchdown that opens the cycle */
    double max_pitch, min_pitch;        /* rad, over the cycle */
    int n_touchdowns[LIMB_COUNT];       /* touchdowns of each limb in the cycle */
    double touchdown_time[LIMB_COUNT];  /* s after t_start, the limb's first touchdown; -1 if none */
    double retract_time[LIMB_COUNT];    /* s after t_start (may be negative: hind1 retracts before it lands); -1e9 if none */
    int from_retraction[LIMB_COUNT];    /* 1 if the limb's first touchdown came after it started retracting (this cycle) */
    double contact_time[LIMB_COUNT];    /* s, time each foot spent in the ground */
    double aerial_time;                 /* s, no foot in the ground */
    double peak_fz[LIMB_COUNT];         /* N, largest vertical ground force */
    double peak_friction[LIMB_COUNT];   /* largest |fx| / fz while fz > 10 % of body weight */
    double max_penetration;             /* m, deepest foot in the ground */
    double work_hip[LIMB_COUNT];        /* J, hip/shoulder work in the cycle */
    int clean;                          /* 1: each limb touched down exactly once, from retraction,
                                           in the order hind1 < hind2 <= fore1 < fore2 (hind2 with or
                                           before fore1: within 1 ms counts as with) */
} stride_record;

#define STRIDE_MAX 512

typedef struct stride_log {
    stride_record strides[STRIDE_MAX];
    int count;                          /* closed strides (records beyond STRIDE_MAX are dropped) */
    double body_weight;                 /* N, for peak_friction's load threshold; set before the run */
    /* Internal: the stride being filled. */
    int open;
    stride_record cur;
    double last_t;
    double x_start;
    int contact[LIMB_COUNT];
    double t_retract_abs[LIMB_COUNT];
    double work_hip_start[LIMB_COUNT];
    double last_work_hip[LIMB_COUNT];
    /* Internal, added by strides.c: the latest sample (carried to event times),
     * contact and aerial bookkeeping, and whether each limb's latest
     * retraction is still waiting for its touchdown. */
    double last_x, last_vx, last_z, last_vz, last_pitch, last_pitch_rate;
    double t_contact_abs[LIMB_COUNT];   /* s, the foot's touchdown (or the cycle start) */
    double t_aerial_abs;                /* s, start of the current aerial phase */
    int retract_pending[LIMB_COUNT];
} stride_log;

void stride_log_init(stride_log *log, double body_weight);

/* Matches horse_event_fn with user = the stride_log. */
void stride_log_event(int kind, int limb, double t, void *log);

/* Matches horse_sample_fn with user = the stride_log; never asks to stop. */
int stride_log_sample(const horse_sample *s, void *log);

/* Retraction margin of a clean stride, s: the shortest time from a limb's
 * retraction start to its touchdown, over the four limbs. A small margin
 * means a limb nearly landed before it retracted (an unclean stride one
 * numerical error away). 0 for a stride that is not clean. */
double stride_retraction_margin(const stride_record *r);

/* The aerial phases of a clean stride (s): the gathered one, from the last
 * lift-off to the next hind1 touchdown; the rest of its aerial time (a second
 * aerial phase, all feet off in mid-stride); and the gap from both hind feet
 * off to fore1's touchdown. A positive gap is the aerial phase between the
 * hind and fore contacts of the paper's footnote 6; negative, the hind and
 * fore contacts overlap by that much. Returns 0, or -1 (outputs NAN) for a
 * stride that is not clean. */
int stride_aerial_phases(const stride_record *r, double *gathered, double *second,
                         double *hind_fore_gap);

/* Number of clean strides among the closed ones. */
int stride_log_clean_count(const stride_log *log);

/* Sample standard deviation (s) of the durations of strides first ..
 * first + n - 1; NAN for fewer than two. The spread that tells a gallop
 * settled on one stride from one that alternates. */
double stride_duration_sd(const stride_log *log, int first, int n);

#ifdef __cplusplus
}
#endif
#endif
