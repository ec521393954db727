/* The horse and its world on Simbody, behind a C interface.
 *
 * Frames: x forward, z up (the sagittal plane); the model's own pitch is
 * positive nose-up. Units: SI throughout; angles in radians.
 *
 * Only model/ sees Simbody. A run is: fill a horse_config (horse_default_config
 * then overrides), horse_sim_create, horse_sim_run with a sample callback,
 * horse_sim_destroy. A horse_sim may be run many times (each run starts from
 * the config's initial state), which is what a search wants. */
#ifndef HORSE_MODEL_H
#define HORSE_MODEL_H

#include <stddef.h>
#include "controller.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Mass and geometry of the horse (docs/model.md derives every number).
 * Trunk positions are in the body segment's frame, origin at the back pin,
 * x forward along the trunk, z up. */
typedef struct horse_body_params {
    /* Trunk segments. */
    double rump_mass, body_mass, head_mass;          /* kg (head = neck and head) */
    double rump_inertia, body_inertia, head_inertia; /* kg m^2, pitch, about the segment's centre of mass */
    double rump_com_x, rump_com_z;                   /* m, rump centre of mass from the back pin */
    double body_com_x, body_com_z;                   /* m, from the back pin */
    double hip_x, hip_z;                             /* m, hip pin (on the rump) from the back pin */
    double shoulder_x, shoulder_z;                   /* m, shoulder pin (on the body) from the back pin */
    double neck_x, neck_z;                           /* m, neck pin (on the body) from the back pin */
    double head_com_x, head_com_z;                   /* m, neck/head centre of mass from the neck pin, at zero neck angle */
    double rump_length, body_length, trunk_depth;    /* m, outline for the fall check and drawings */
    double nose_x, nose_z;                           /* m, nose from the neck pin, at zero neck angle */
    /* Legs: index 0 hind, 1 fore. */
    double upper_mass[2], lower_mass[2];             /* kg */
    double upper_inertia[2], lower_inertia[2];       /* kg m^2 about the segment's centre of mass */
    double upper_com[2];                             /* m, below the hip/shoulder pin along the leg */
    double lower_com[2];                             /* m, above the foot along the leg */
    double leg_min_length, leg_max_length;           /* m, knee/elbow slider stops */
    double stop_stiffness, stop_damping;             /* N/m, N s/m, one-sided stop springs */
    double gravity;                                  /* m/s^2 */
} horse_body_params;

/* Compliant ground: per foot a vertical spring-damper that never pulls and a
 * horizontal one anchored where the foot touched down. With mu > 0 the anchor
 * is a Coulomb slider: where the horizontal force would exceed mu Fz the foot
 * slides and the anchor follows, keeping the force on the friction cone. */
typedef struct horse_ground_params {
    int enabled;                    /* 0: no ground at all (free fall tests) */
    double k_z, c_z;                /* N/m, N s/m vertical */
    double k_x, c_x;                /* N/m, N s/m horizontal */
    double mu;                      /* Coulomb friction coefficient of the anchor; 0: no limit
                                       (the paper's no-slip ground, the default) */
    double change_time;             /* s, the change (disturbance) happens at the first moment
                                       after this with every foot out of the ground; < 0: never */
    double k_after;                 /* N/m, k_z and k_x after the change */
    double push_vx;                 /* m/s, added to the forward velocity of every body at the
                                       change: a horizontal push of (total mass) x push_vx N s
                                       at the centre of mass; < 0 pushes backward */
    double step_down;               /* m, the ground level falls by this at the change: a step down
                                       whose edge the horse crosses in the air. Heights stay
                                       measured from the ground under the horse, so the model
                                       raises the horse by this instead. */
} horse_ground_params;

/* Initial state: airborne, joints at their targets, moving forward. */
typedef struct horse_start_params {
    double foot_clearance;          /* m, height of the lowest foot */
    double vx, vz;                  /* m/s, trunk velocity; vx < 0 means "use gait speed" */
    double pitch;                   /* rad, body pitch */
    double pitch_rate;              /* rad/s, whole horse spinning as one (tumble tests) */
    double first_retract_time;      /* s, hind1 starts retracting */
} horse_start_params;

enum horse_integrator {
    INTEGRATOR_RK_MERSON,           /* Simbody RungeKuttaMerson, error-controlled (default) */
    INTEGRATOR_RK3,
    INTEGRATOR_RK_FELDBERG,
    INTEGRATOR_CPODES,
    INTEGRATOR_FIXED                /* RungeKuttaMerson at a fixed step, no error control (paper: 0.4 ms) */
};

/* How the joints are driven. */
enum horse_drive {
    DRIVE_GALLOP,                   /* the paper's controller */
    DRIVE_PASSIVE,                  /* no actuation at all */
    DRIVE_HOLD                      /* stiff PD holds every joint at its initial value (standing tests) */
};

typedef struct horse_sim_options {
    int integrator;                 /* enum horse_integrator */
    double accuracy;                /* relative accuracy of the error-controlled integrators */
    double fixed_step;              /* s, for INTEGRATOR_FIXED */
    double event_window;            /* Simbody's localization window, relative: an event is
                                       located to within event_window * accuracy * 0.1 s (the
                                       system's time scale), 1e-9 s at the defaults */
    double max_step;                /* s, longest step of the error-controlled integrators, so that
                                       no brief foot contact can hide inside one step */
    double output_interval;         /* s, sample spacing (1 ms) */
    int drive;                      /* enum horse_drive */
} horse_sim_options;

/* A full snapshot of the simulated state: everything a run needs to go on
 * from it (the energy book is not part of it: it restarts at zero).
 * Coordinates in this project's own order (enum horse_coordinate), not
 * Simbody's; u[i] is the time derivative of q[i]. Absolute times in ctrl
 * (clock firing times, t_off, t_retract) are on the same clock as t. */
enum horse_coordinate {
    HQ_PITCH,                       /* rad, body segment pitch, + nose up */
    HQ_X, HQ_Z,                     /* m, back pin in the ground frame (x is cyclic) */
    HQ_BACK, HQ_NECK,               /* rad, back and neck angles */
    HQ_ANGLE,                       /* + limb: rad, limb angle relative to its trunk segment */
    HQ_LENGTH = HQ_ANGLE + LIMB_COUNT, /* + limb: m, leg length */
    HORSE_NQ = HQ_LENGTH + LIMB_COUNT  /* 13 */
};

typedef struct horse_state {
    double t;                       /* s */
    double q[HORSE_NQ];             /* m, rad (enum horse_coordinate) */
    double u[HORSE_NQ];             /* m/s, rad/s */
    horse_control_state ctrl;       /* the controller's discrete state */
    int contact[LIMB_COUNT];        /* raw foot contact (1: the foot is in the ground) */
    double anchor_x[LIMB_COUNT];    /* m, touchdown point of a foot in contact */
    int ground_stage;               /* 0 change pending, 1 waiting for an aerial phase, 2 changed */
} horse_state;

typedef struct horse_config {
    horse_gait gait;
    horse_control_params control;
    horse_body_params body;
    horse_ground_params ground;
    horse_start_params start;
    horse_sim_options sim;
    /* Optional full initial state (the gait file's [state] section, e.g.
     * written by `horse orbit --write-start`). state_given = 0, the default:
     * the run starts airborne from [start] as always. 1: the run starts from
     * state (its t is taken as 0) and [start] is ignored. */
    int state_given;
    horse_state state;
} horse_config;

/* One output sample. */
typedef struct horse_sample {
    double t;                                   /* s */
    double com_x, com_z, com_vx, com_vz;        /* m, m/s: whole-body centre of mass */
    double pitch, pitch_rate;                   /* rad, rad/s: body segment, + nose up (never sensed) */
    double body_x, body_z;                      /* m, back pin */
    double back_angle, neck_angle;              /* rad */
    double ground_k;                            /* N/m, vertical ground stiffness now */
    int contact[LIMB_COUNT];                    /* raw foot contact */
    int phase[LIMB_COUNT];                      /* enum horse_limb_phase */
    double fx[LIMB_COUNT], fz[LIMB_COUNT];      /* N, ground force on the foot */
    double angle[LIMB_COUNT];                   /* rad, limb angle relative to the trunk perpendicular, + protracted */
    double angle_vertical[LIMB_COUNT];          /* rad, limb angle relative to vertical, + foot forward */
    double length[LIMB_COUNT];                  /* m */
    double foot_x[LIMB_COUNT], foot_z[LIMB_COUNT]; /* m */
    double foot_vx[LIMB_COUNT], foot_vz[LIMB_COUNT]; /* m/s, foot velocity (the ground does not move) */
    double td_vx[LIMB_COUNT], td_vz[LIMB_COUNT];   /* m/s, foot velocity at this foot's latest
                                                      touchdown (along, normal to the ground; 0 before
                                                      the first, and after a restart from a state) */
    double slip[LIMB_COUNT];                    /* m, how far the foot's anchor has slid since its latest
                                                   touchdown (ground.mu > 0; + forward) */
    double slid[LIMB_COUNT];                    /* m, the distance it has slid since then: the path,
                                                   integrated by the model (a foot that slides forward
                                                   and back has slid both ways) */
    double lo_slip[LIMB_COUNT], lo_slid[LIMB_COUNT]; /* m, slip and slid of the foot's latest
                                                   completed stance, recorded at its lift-off (0
                                                   before the first, and after a restart from a
                                                   state) */
    double hip_torque[LIMB_COUNT];              /* N m, as applied (+ protracting) */
    double leg_force[LIMB_COUNT];               /* N, as applied */
    /* Energy book (J). mechanical = kinetic + gravity + elastic (ground and stop springs).
     * balance = mechanical - mechanical(0) - (work - dissipated): zero for exact physics. */
    double e_kinetic, e_gravity, e_elastic;
    double work_actuators;                      /* total work done by every actuator since t = 0 */
    double work_hip[LIMB_COUNT], work_leg[LIMB_COUNT], work_back, work_neck;
    double dissipated_ground, dissipated_stops;
    double dissipated_friction;                 /* J, by the sliding anchors (ground.mu > 0) */
    double energy_balance;
} horse_sample;

enum horse_status {
    HORSE_RUNNING,       /* still going (only inside callbacks) */
    HORSE_COMPLETED,     /* reached the end time */
    HORSE_FELL,          /* a trunk segment touched the ground or the state left sane bounds */
    HORSE_STOPPED,       /* the sample callback asked to stop */
    HORSE_FAILED         /* the integrator failed */
};

typedef struct horse_result {
    int status;                     /* enum horse_status */
    double t_end;                   /* s, time reached */
    char reason[160];               /* why it ended (fall reason, failure message) */
    long steps;                     /* integrator steps taken */
    long realizations;              /* derivative evaluations */
    long events;                    /* events handled */
    double distance;                /* m, forward travel of the centre of mass */
    double mean_speed;              /* m/s */
} horse_result;

/* Return non-zero to stop the run. */
typedef int (*horse_sample_fn)(const horse_sample *s, void *user);

/* Optional: called at every touchdown and every controller retraction start. */
enum horse_event_kind { HORSE_EV_TOUCHDOWN, HORSE_EV_LIFTOFF, HORSE_EV_RETRACT, HORSE_EV_STANCE_END };
typedef void (*horse_event_fn)(int kind, int limb, double t, void *user);

typedef struct horse_sim horse_sim;

void horse_default_config(horse_config *c);

/* Checks the config for values out of physical range; on failure writes a
 * message naming the field into err and returns non-zero. */
int horse_config_check(const horse_config *c, char *err, size_t errlen);

/* NULL on failure, with a message in err. */
horse_sim *horse_sim_create(const horse_config *c, char *err, size_t errlen);
void horse_sim_destroy(horse_sim *sim);

/* Run from the initial state to t_end (s). Samples every output_interval,
 * the first at t = 0; on_sample and on_event may be NULL. */
int horse_sim_run(horse_sim *sim, double t_end, horse_sample_fn on_sample,
                  horse_event_fn on_event, void *user, horse_result *out);

/* The disturbance made at the ground change: the stiffness after it (k_z and
 * k_x), the push and the step down, from the config's [ground] unless a change
 * hook sets them. */
typedef struct horse_ground_change {
    double k_after;                 /* N/m */
    double push_vx;                 /* m/s */
    double step_down;               /* m */
} horse_ground_change;
/* Called by horse_sim_run at the ground change, before it is made; it may
 * rewrite the change. horse cut forks there (experiments/lib/fork_trials.h). */
typedef void (*horse_change_fn)(horse_ground_change *change, void *user);
/* Set (or with NULL clear) the change hook of every later horse_sim_run. */
void horse_sim_set_change_hook(horse_sim *sim, horse_change_fn fn, void *user);

/* Mass properties of the assembled model in its initial pose. */
typedef struct horse_mass_report {
    double total_mass;              /* kg */
    double com_x, com_z;            /* m, relative to the back pin, initial pose */
    double pitch_inertia;           /* kg m^2, whole horse about its centre of mass */
} horse_mass_report;
void horse_sim_mass_report(horse_sim *sim, horse_mass_report *out);

const char *horse_status_name(int status);

/* s: the window Simbody locates a witness event to at c's settings,
 * event_window * accuracy * 0.1 s (1e-9 s at the defaults). */
double horse_event_window_s(const horse_config *c);

/* ---------------------------------------------------------------------
 * Stepping from a given state (periodic orbits, experiments on one cycle).
 * horse_sim_run is unaffected by these. */

/* The state a run starts from, at t = 0. */
void horse_sim_initial_state(horse_sim *sim, horse_state *out);

enum horse_until {
    HORSE_UNTIL_TIME,               /* run for the whole duration */
    HORSE_UNTIL_HIND1_TOUCHDOWN     /* stop at the next hind1 touchdown (or at the duration) */
};

/* Integrate from `from` (at from->t) for `duration` s, or until the next
 * hind1 touchdown has been handled. The integrator (cfg.sim) lands exactly on
 * the end time, without interpolation. The end state goes to *to (may be
 * NULL). The controller applies any transition already due in `from` first
 * (none, for a snapshot taken by this function). on_event (may be NULL) gets
 * the usual events plus HORSE_EV_DISCRETE for every other discrete change.
 * Falls are checked at the end only. Returns and stores in out->status
 * HORSE_COMPLETED (duration reached), HORSE_STOPPED (hind1 touched down),
 * HORSE_FELL or HORSE_FAILED, with a reason. */
int horse_sim_advance(horse_sim *sim, const horse_state *from, double duration, int until,
                      horse_state *to, horse_event_fn on_event, void *user, horse_result *out);

/* Event kind reported by horse_sim_advance only, with limb -1: a controller
 * or ground-change event was handled (besides whatever of the other kinds it
 * also reports), so a caller sees the time of every discrete change. */
#define HORSE_EV_DISCRETE 4

/* The sample of a state: positions, velocities, contacts, phases, ground
 * forces and efforts (the energy book fields are zero except the energies). */
void horse_sim_describe(horse_sim *sim, const horse_state *s, horse_sample *out);

/* Replace the six per-speed unknowns (and the gait's speed) for every later
 * horse_sim_advance; the initial state (built from the old gait) is kept.
 * For continuation in the gait (horse continue). */
void horse_sim_set_gait(horse_sim *sim, const horse_gait *g);

#ifdef __cplusplus
}
#endif
#endif
