/* The gallop controller of Herr & McMahon (2001), section 2.3, in plain C11.
 *
 * The controller is a hybrid automaton. Its continuous laws (PD servos, leg
 * springs, the eq. 2 foot-velocity law, back and neck springs) are a pure
 * function of (parameters, discrete state, sensors): control_commands().
 * Its discrete changes (a limb starts retracting, lands, lifts off, ...) are
 * transitions guarded by conditions; each condition has a continuous
 * "margin" (control_witnesses()) that rises through zero when the condition
 * becomes true, so the simulator can locate the instant as an event.
 * control_update() applies every transition whose margin is >= 0, repeatedly,
 * until none is left: call it at the start of a run and after every event.
 *
 * The controller never senses pitch or any orientation relative to vertical:
 * horse_sensors has no such field (section 4.6 of the paper).
 *
 * Units: SI throughout; angles in radians. */
#ifndef HORSE_CONTROLLER_H
#define HORSE_CONTROLLER_H

#ifdef __cplusplus
extern "C" {
#endif

/* Limbs are named by footfall order within a stride (transverse gallop). */
enum horse_limb { LIMB_HIND1, LIMB_HIND2, LIMB_FORE1, LIMB_FORE2, LIMB_COUNT };

/* What the controller may sense. Limb angles are measured from the
 * perpendicular to the limb's own trunk segment (rump for hind limbs, body
 * for fore limbs), positive when the foot is forward (protracted). */
typedef struct horse_sensors {
    double t;                          /* s, time since the start of the run */
    int contact[LIMB_COUNT];           /* 1 while the foot is in the ground (raw, no debounce) */
    double limb_angle[LIMB_COUNT];     /* rad, + protracted */
    double limb_rate[LIMB_COUNT];      /* rad/s */
    double leg_length[LIMB_COUNT];     /* m, hip or shoulder pin to foot */
    double leg_rate[LIMB_COUNT];       /* m/s, + lengthening */
    double back_angle, back_rate;      /* rad, rad/s: rump relative to body, + rump rotated nose-up (counter-clockwise seen from the left) */
    double neck_angle, neck_rate;      /* rad, rad/s: neck/head relative to body, + head up */
} horse_sensors;

/* What the controller commands: efforts on the joints. */
typedef struct horse_commands {
    double hip_torque[LIMB_COUNT];     /* N m on the hip/shoulder pin, + protracting */
    double leg_force[LIMB_COUNT];      /* N on the knee/elbow slider, + lengthening */
    double back_torque;                /* N m on the back pin, same sign as back_angle */
    double neck_torque;                /* N m on the neck pin, same sign as neck_angle */
} horse_commands;

/* The six per-speed unknowns of the paper (section 2.4.3) and the speed they
 * are meant for. */
typedef struct horse_gait {
    double speed;                      /* m/s, target mean forward speed */
    double aerial_angle[LIMB_COUNT];   /* rad, aerial target limb angle (hind1, hind2, fore1, fore2) */
    double v_target_hind;              /* m/s, eq. 2 target tangential foot velocity, hind limbs */
    double v_target_fore;              /* m/s, eq. 2 target, fore limbs */
} horse_gait;

/* Everything the controller needs besides the gait. Constant across speeds
 * in the paper (section 2.4.3). */
typedef struct horse_control_params {
    /* Phase-locked retraction of the first limbs (section 3.1). */
    double delay_fore1_to_hind1;   /* s, fore1 retraction start -> next hind1 retraction start (0.41) */
    double delay_hind1_to_fore1;   /* s, hind1 retraction start -> fore1 retraction start (0.037) */

    /* Stance: legs are linear springs along their length. */
    double k_leg_hind, k_leg_fore; /* N/m */
    double leg_rest_length;        /* m, spring rest length */

    /* Eq. 2: torque = -G_v (V_tang - V_target), with V_tang = l * retraction rate. */
    double gv_hind, gv_fore;       /* N s */
    /* m/s added to the eq. 2 target while a limb retracts in the air, before its
     * foot lands, per limb; 0 in the paper (one target from retraction to
     * lift-off). A departure: a fore foot driven at V_target < U lands moving
     * forward, and each limb lands at its own angle (index: enum horse_limb). */
    double retract_v_offset[LIMB_COUNT];
    double hip_torque_limit;       /* N m, every hip/shoulder torque is clipped to +-this */

    /* Aerial PD servos on hips and shoulders (relative to the trunk). */
    double swing_kp;               /* N m/rad */
    double swing_kd;               /* N m s/rad */

    /* Back and neck: aerial PD to the target, stance spring about the target. */
    double back_target, neck_target;  /* rad */
    double back_kp, back_kd;       /* N m/rad, N m s/rad (aerial) */
    double neck_kp, neck_kd;       /* N m/rad, N m s/rad (aerial) */
    double k_back, k_neck;         /* N m/rad, stance springs (1.7 and 1.0 kN m/rad) */

    /* Leg length servos. */
    double leg_short_length;       /* m, swing legs shortened to this for clearance */
    double leg_long_length;        /* m, landing length */
    double hind1_long_length;      /* m, hind1's landing length instead; 0: leg_long_length */
    double short_kp, short_kd;     /* N/m, N s/m: clearance servo */
    double land_kp, land_kd;       /* N/m, N s/m: "stiffened and lengthened for landing" */

    /* Rules the paper leaves open (see docs/controller.md). */
    double liftoff_debounce;       /* s: a stance limb counts as lifted off only after
                                      its foot has been out of the ground this long */
    int early_touchdown_starts_clock; /* 1: a first limb that lands before its clock fired
                                         counts its touchdown as its retraction start */
    double retract_stop_angle;     /* rad: an airborne retracting limb that reaches this
                                      angle is held there by the swing PD */
    double hind1_extend_angle;     /* rad: in swing, hind1 extends for landing only when no
                                      limb is in stance and hind1 is protracted past this */
} horse_control_params;

/* Phase of one limb. */
enum horse_limb_phase {
    PHASE_SWING,     /* aerial: PD to the aerial target angle, leg short (hind1: long once extended) */
    PHASE_RETRACT,   /* airborne retraction: eq. 2 velocity law, leg stiffened and long */
    PHASE_HOLD,      /* airborne retraction reached retract_stop_angle: PD hold there, leg long */
    PHASE_STANCE     /* on the ground (debounced): leg spring and eq. 2 */
};

/* The discrete state of the controller. Plain data: copy it to snapshot. */
typedef struct horse_control_state {
    int phase[LIMB_COUNT];          /* enum horse_limb_phase */
    double t_off[LIMB_COUNT];       /* s, time the foot of a stance limb left the ground; < 0 while it is in */
    int hind1_extended;             /* 1 once hind1 has been lengthened for landing this swing */
    /* Clocks of the phase-locked first limbs. A clock is armed with its firing time. */
    int hind1_clock_armed;  double hind1_clock_time;   /* s */
    int fore1_clock_armed;  double fore1_clock_time;   /* s */
    /* Feedback triggers of the second limbs, armed when the first limb of the pair starts retracting. */
    int hind2_trigger_armed, fore2_trigger_armed;
    /* Bookkeeping for metrics: time each limb last started retracting (-1: never). */
    double t_retract[LIMB_COUNT];   /* s */
    int n_retract[LIMB_COUNT];      /* retractions started so far */
} horse_control_state;

/* Witness indices: each margin rises through zero when its transition becomes due. */
enum horse_control_witness {
    W_HIND1_CLOCK,                  /* t - hind1_clock_time */
    W_FORE1_CLOCK,                  /* t - fore1_clock_time */
    W_HIND2_TRIGGER,                /* -angle(hind1): hind1 perpendicular to the rump */
    W_FORE2_TRIGGER,                /* -angle(fore1): fore1 perpendicular to the body */
    W_HIND1_EXTEND,                 /* angle(hind1) - hind1_extend_angle, while airborne */
    W_STOP_FIRST,                   /* + limb: retract_stop_angle - angle, in RETRACT */
    W_LIFTOFF_FIRST = W_STOP_FIRST + LIMB_COUNT, /* + limb: t - (t_off + debounce), in STANCE */
    CONTROL_N_WITNESS = W_LIFTOFF_FIRST + LIMB_COUNT
};

/* Margin of a transition that is not armed: stays negative. */
#define CONTROL_INACTIVE (-1.0)

/* Paper and feasibility-study defaults (docs/controller.md gives each source). */
void control_default_params(horse_control_params *p);

/* Start of a run: every limb in swing, hind1 extended, the hind1 clock armed
 * to fire at t_first_retract (s). */
void control_init(const horse_control_params *p, horse_control_state *s, double t_first_retract);

/* Continuous margins of every transition, see enum horse_control_witness. */
void control_witnesses(const horse_control_params *p, const horse_gait *g,
                       const horse_control_state *s, const horse_sensors *in,
                       double w[CONTROL_N_WITNESS]);

/* The timed transitions (the two retraction clocks, the lift-off debounce):
 * their margins are t minus a fixed time, so a simulator can schedule them
 * exactly instead of locating a zero crossing. control_is_timer(w) says which
 * witnesses those are; control_next_timer gives the earliest pending time
 * (s, on the run's clock; INFINITY when none is pending). */
int control_is_timer(int witness);
double control_next_timer(const horse_control_params *p, const horse_control_state *s);

/* Apply every due transition (margin >= 0, touchdowns, lost contacts) until
 * none is left. Returns the number of transitions applied. */
int control_update(const horse_control_params *p, const horse_gait *g,
                   horse_control_state *s, const horse_sensors *in);

/* The continuous laws: efforts for the present phase and sensors. */
void control_commands(const horse_control_params *p, const horse_gait *g,
                      const horse_control_state *s, const horse_sensors *in,
                      horse_commands *out);

/* Eq. 2 with the clip, for one limb (exposed for tests): hip torque, + protracting. */
double control_foot_velocity_torque(double gv, double v_target, double leg_length,
                                    double limb_rate, double torque_limit);

/* 1 if any limb of the pair (hind: 0, fore: 1) is in stance. */
int control_pair_in_stance(const horse_control_state *s, int fore);

const char *control_phase_name(int phase);
const char *control_limb_name(int limb);

#ifdef __cplusplus
}
#endif
#endif
