/* The horse's plant without an engine: everything both engines apply to
 * their multibody model that is not multibody dynamics. Simbody
 * (model/horse_sim.cpp) and MuJoCo (model/horse_mujoco.c) map their
 * kinematics onto these functions and apply the forces they return.
 *
 *   plant_ground.c  the compliant ground at the point feet (vertical and
 *                   horizontal spring-dampers, the Coulomb limit of
 *                   ground.mu), its lift-off energy and the ground change
 *   plant.c         the one-sided spring-damper, the slider stops, the
 *                   DRIVE_HOLD servos, the efforts of one state, the fall
 *                   test and the energy book
 *
 * Plain C11, no engine, no I/O. SI units throughout; frames as in horse.h
 * (x forward, z up, the ground at z = 0). */
#ifndef HORSE_PLANT_H
#define HORSE_PLANT_H

#include <stddef.h>
#include "horse.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------ primitives */

/* A spring-damper that only pushes, at penetration d >= 0 and rate d_rate. */
typedef struct plant_one_sided {
    double force;                   /* N, >= 0: the push */
    double elastic;                 /* J, 0.5 k d^2 */
    double loss_rate;               /* W, elastic energy released minus work delivered to the body */
} plant_one_sided;

/* k N/m, c N s/m, d m, d_rate m/s; all zero where d <= 0. */
plant_one_sided plant_one_sided_force(double k, double c, double d, double d_rate);

/* ------------------------------------------------------------ ground */

/* A foot (the lower leg's origin) in the ground frame. */
typedef struct plant_foot {
    double x, z;                    /* m */
    double vx, vz;                  /* m/s */
} plant_foot;

/* The ground's force on one foot in contact. */
typedef struct plant_ground_force {
    double fx, fz;                  /* N, on the foot */
    double stick_fx;                /* N, the horizontal force were the anchor to stick */
    double anchor_v;                /* m/s, velocity of a sliding anchor (0 when it sticks) */
    double elastic;                 /* J, vertical and horizontal springs */
    double loss_rate;               /* W, by the ground dampers */
    double friction_loss_rate;      /* W, by the sliding anchor */
} plant_ground_force;

/* The force law of a foot in contact: a vertical spring-damper that never
 * pulls and a horizontal one anchored at anchor_x (m), both stiffnesses
 * scaled by k_scale (the ground change). mu > 0: the anchor is a Coulomb
 * slider that carries at most mu Fz (mu = 0: no limit; the engine keeps the
 * anchor, integrating anchor_v). */
void plant_ground_foot(const horse_ground_params *g, double k_scale, double mu, const plant_foot *f,
                       double anchor_x, plant_ground_force *out);

/* J, the horizontal spring's energy a foot at foot_x (m) takes with it when
 * it lifts off from its anchor at anchor_x (m): booked as dissipated. */
double plant_ground_liftoff_elastic(const horse_ground_params *g, double k_scale, double foot_x,
                                    double anchor_x);

/* The ground change (change_time, k_after, push and step down), on a stage
 * 0 change pending, 1 waiting for an aerial phase, 2 changed. */
enum plant_ground_change {
    PLANT_CHANGE_DUE = 1,           /* stage went 0 -> 1: change_time has come */
    PLANT_CHANGE_MADE = 2           /* stage went 1 -> 2 with every foot out of the ground: the
                                       stiffness is changed now (the engine adds its push and step) */
};
/* At time t (s) with the contact flags: advance *stage, set *k_scale when
 * the change is made. Returns a mask of enum plant_ground_change. */
int plant_ground_change(const horse_ground_params *g, double t, const int contact[LIMB_COUNT], int *stage,
                        double *k_scale);

/* Ground stiffness / nominal at a ground stage. */
double plant_ground_k_scale(const horse_ground_params *g, int stage);

/* ------------------------------------------------------------ efforts */

/* DRIVE_HOLD: each joint's stiff PD servo holds it at these targets. */
typedef struct plant_hold {
    double angle[LIMB_COUNT];       /* rad, limb angles */
    double length[LIMB_COUNT];      /* m, leg lengths */
    double back, neck;              /* rad */
} plant_hold;

/* The targets: the joints as the sensors read them now (the initial pose). */
void plant_hold_capture(const horse_sensors *in, plant_hold *hold);

/* Everything the joints and feet receive at one state. */
typedef struct plant_efforts {
    horse_commands cmd;             /* actuator efforts as applied (N m, N) */
    double stop_force[LIMB_COUNT];  /* N on the slider, + lengthening */
    double foot_fx[LIMB_COUNT], foot_fz[LIMB_COUNT];  /* N, ground force on the foot */
    double stick_fx[LIMB_COUNT];    /* N, the horizontal force were the anchor to stick */
    double anchor_v[LIMB_COUNT];    /* m/s, velocity of a sliding anchor (0 when it sticks) */
    double elastic;                 /* J, ground and stop springs */
    double ground_loss_rate, stop_loss_rate, friction_loss_rate;  /* W */
} plant_efforts;

/* The efforts at one state: the drive (c->sim.drive: the controller at
 * ctrl, the hold servos at hold, or none), the slider stops and the ground.
 * in: the sensors (in->contact: the feet in the ground). foot[i] and
 * anchor_x[i] (m, where the horizontal spring is anchored) are read only
 * for the feet in contact, and only when c->ground.enabled. mu: the
 * Coulomb limit of the anchors (c->ground.mu; 0 for an engine that keeps no
 * sliding anchor). */
void plant_efforts_at(const horse_config *c, const horse_control_state *ctrl, const plant_hold *hold,
                      const horse_sensors *in, double k_scale, double mu, const double anchor_x[LIMB_COUNT],
                      const plant_foot foot[LIMB_COUNT], plant_efforts *e);

/* ------------------------------------------------------------ fall test */

enum plant_segment { PLANT_RUMP, PLANT_BODY, PLANT_HEAD };

/* m, height above the ground of the point (x, z) of a segment's frame
 * (enum plant_segment; the rump's and body's origin is the back pin, the
 * head's the neck pin). */
typedef double (*plant_height_fn)(const void *engine, int segment, double x, double z);

/* A trunk segment in the ground, or a state no gallop can reach: returns 1
 * with the reason in why. finite: every state variable is finite. pitch
 * (rad): the body segment's; limb_angle (rad): each limb's. Without ground
 * or controller (physics tests) only the finite test applies. */
int plant_fell(const horse_config *c, int finite, plant_height_fn height, const void *engine, double pitch,
               const double limb_angle[LIMB_COUNT], char *why, size_t n);

/* ------------------------------------------------------------ energy book */

/* The integrals of the energy book (J), or their rates (W), or a rate times
 * a weight (J). */
typedef struct plant_book {
    double hip[LIMB_COUNT], leg[LIMB_COUNT], back, neck;  /* work of each actuator */
    double ground_loss;             /* dissipated by the ground dampers */
    double stop_loss;               /* dissipated by the slider stops */
    double friction_loss;           /* dissipated by the sliding anchors */
} plant_book;

/* w times the book's rates at one state (w = 1: the rates, W). */
void plant_book_rates(double w, const plant_efforts *e, const horse_sensors *in, plant_book *out);

/* book += add, field by field. */
void plant_book_add(plant_book *book, const plant_book *add);

/* The energy book's fields of a sample: work and dissipation from book,
 * plus lost_elastic (J, ground spring energy taken away at lift-offs) to
 * the ground's, and the energies kinetic, gravity, elastic (J). balance =
 * mechanical - e0 - (work - dissipated) - injected, where e0 (J) is the
 * mechanical energy at the start and injected (J) what the ground change
 * added. */
void plant_book_sample(const plant_book *book, double lost_elastic, double injected, double kinetic,
                       double gravity, double elastic, double e0, horse_sample *o);

#ifdef __cplusplus
}
#endif
#endif
