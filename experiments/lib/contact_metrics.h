/* Contact metrics: how each foot meets the ground and what the ground has to
 * supply, per stance and summed up per limb (`horse touchdown`,
 * docs/figures.md).
 *
 * The paper (sections 2.2.2 and 4.4) has every limb retract before its foot
 * lands, so that the foot arrives at zero velocity relative to the ground and
 * strikes it smoothly. These measures test that: the foot's velocity at first
 * contact, how long before it the limb began to retract, the force peaks, the
 * friction the stance needs and how far the foot slid.
 *
 * A contact_meter is fed the events (horse_event_fn) and the samples
 * (horse_sample_fn) of one run in time order, as stride_log is. A stance runs
 * from a foot's touchdown event to its lift-off event; only stances whose
 * touchdown is at or after `after` and that lift off before the run ends are
 * counted. Per stance, with T its duration and BW the body weight:
 *   td_vx, td_vz       the foot's velocity along and normal to the ground at
 *                      the touchdown (the sample's td_vx, td_vz, recorded by
 *                      the model at the event), m/s; + forward, + up
 *   retract_lead       touchdown time minus the start of the limb's retraction
 *                      (HORSE_EV_RETRACT) that preceded it in the air, s; NAN
 *                      when the foot landed without retracting first
 *   touchdown_fz       c_z max(0, -td_vz), the vertical force at the instant of
 *                      first contact on a spring-damper ground (the spring is
 *                      still at zero there; c_z given to the meter, NAN if 0)
 *   impact_fz          largest sampled Fz from touchdown to touchdown + 15 % T
 *   stance_fz          largest sampled Fz in the rest of the stance
 *   friction           largest |Fx| / Fz over the samples with Fz > 10 % BW:
 *                      the friction coefficient the stance demands
 *   impulse_x, _z      integrals of Fx and Fz over the stance, N s; braking and
 *                      propulsive: the integrals of min(Fx, 0) and max(Fx, 0)
 *   impulse_ratio      |impulse_x| / impulse_z
 *   slip               |net displacement| of the foot's anchor over the stance
 *                      (0 on the no-slip ground), m
 *   slid               the distance it slid, the path (a foot that slides forward
 *                      and back has slid both ways; Coulomb work is mu Fz times
 *                      it), m; both integrated by the model and recorded at the
 *                      lift-off, so neither depends on the output rate
 * The integrals are the trapezoid rule over the samples in contact, exact
 * for forces linear between samples (braking and propulsive are split where
 * Fx changes sign), with the first sample's force held back to the touchdown
 * and a straight line from the last sample to zero at the lift-off. */
#ifndef HORSE_CONTACT_METRICS_H
#define HORSE_CONTACT_METRICS_H

#include <stddef.h>
#include "horse.h"

#define CONTACT_IMPACT_FRACTION 0.15    /* of the stance: the impact window */
#define CONTACT_LOAD_FRACTION 0.10      /* of body weight: friction counted above it */

typedef struct contact_stance {
    int limb;
    double t_touchdown, t_liftoff;      /* s */
    double td_vx, td_vz;                /* m/s */
    double retract_lead;                /* s, NAN: no retraction before the touchdown */
    double touchdown_fz, impact_fz, stance_fz; /* N (NAN where no sample or no c_z) */
    double friction;                    /* NAN if Fz never exceeded the load threshold */
    double impulse_x, impulse_z, braking, propulsive; /* N s */
    double impulse_ratio;
    double slip, slid;                  /* m */
    int n_samples;                      /* samples in contact */
} contact_stance;

/* Mean, smallest and largest over the stances where the value is finite. */
typedef struct contact_stat {
    double mean, min, max;              /* NAN when n = 0 */
    int n;
} contact_stat;

/* One limb's stances summed up; forces in body weights, impulses in body
 * weight seconds, so that horses and models of any size compare. */
typedef struct contact_limb_summary {
    int stances;                        /* counted stances */
    int from_retraction;                /* of them, landed after retracting */
    contact_stat td_vx, td_vz, retract_lead;
    contact_stat touchdown_fz_bw, impact_fz_bw, stance_fz_bw;
    contact_stat friction, impulse_ratio, braking_bw_s, propulsive_bw_s;
    contact_stat slip, slid;
} contact_limb_summary;

typedef struct contact_meter {
    /* Settings (contact_meter_init). */
    double body_weight;                 /* N */
    double after;                       /* s */
    double ground_c_z;                  /* N s/m, for touchdown_fz; 0: unknown */
    /* The stances counted so far (heap). */
    contact_stance *stances;
    size_t n_stances, cap_stances;
    int out_of_memory;
    /* Internal: per limb, the stance being filled and its samples. */
    struct contact_limb_state {
        int open;                       /* a stance is being filled */
        int lifted;                     /* it has lifted off; closed at the next sample */
        int need_velocity;              /* td_vx, td_vz not read yet */
        contact_stance cur;
        double t_retract;               /* latest retraction start */
        int retract_pending;            /* it began in the air, no touchdown since */
        double *t, *fx, *fz;            /* the stance's samples in contact */
        double last_slip, last_slid;
        int have_lo;                    /* last_*: the model's at the lift-off */
        size_t n, cap;
    } limb[LIMB_COUNT];
} contact_meter;

/* 0, or -1 with a message in err (body weight not positive, c_z negative). */
int contact_meter_init(contact_meter *m, double body_weight, double after, double ground_c_z,
                       char *err, size_t errlen);
void contact_meter_free(contact_meter *m);

/* Match horse_event_fn and horse_sample_fn with user = the contact_meter;
 * the sample callback asks to stop (returns 1) only when memory ran out. */
void contact_meter_event(int kind, int limb, double t, void *meter);
int contact_meter_sample(const horse_sample *s, void *meter);

/* Close the run (a stance that has lifted off but seen no sample since is
 * counted; one still in the ground is not) and sum up each limb into
 * out[LIMB_COUNT]. 0, or -1 with a message in err (memory ran out). */
int contact_meter_finish(contact_meter *m, contact_limb_summary out[LIMB_COUNT], char *err,
                         size_t errlen);

#endif
