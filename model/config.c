/* Default parameters of the horse and its world, and their range checks.
 * docs/model.md derives every number; this file is plain C, no Simbody. */
#include "horse.h"
#include "config_params.h"

#include <math.h>
#include <stdio.h>

/* Segment masses: Buchner et al. 1997 (538 kg warmblood) scaled by 135/525.5
 * (the sum of the listed segments), see docs/model.md. */
static const double MASS_SCALE = 135.0 / 525.54;

void horse_default_config(horse_config *c)
{
    horse_body_params *b = &c->body;
    double trunk = 352.0 * MASS_SCALE;            /* 90.4 kg */
    double rump_fraction = 0.30;                  /* rump = rear 0.30 m of a 1.0 m trunk */
    b->rump_mass = rump_fraction * trunk;
    b->body_mass = (1.0 - rump_fraction) * trunk;
    b->head_mass = (23.1 + 26.8) * MASS_SCALE;   /* head + neck */
    b->trunk_depth = 0.45;
    b->rump_length = 0.30;
    b->body_length = 0.70;
    /* Uniform boxes: I = m (L^2 + h^2) / 12. */
    b->rump_inertia = b->rump_mass * (0.30 * 0.30 + 0.45 * 0.45) / 12.0;
    b->body_inertia = b->body_mass * (0.70 * 0.70 + 0.45 * 0.45) / 12.0;
    b->rump_com_x = -0.15;  b->rump_com_z = 0.0;
    b->body_com_x = 0.35;   b->body_com_z = 0.0;
    /* Hip to shoulder 0.74 m (GaitSym horse scaled to 135 kg). */
    b->hip_x = -0.17;       b->hip_z = 0.0;
    b->shoulder_x = 0.57;   b->shoulder_z = 0.0;
    b->neck_x = 0.65;       b->neck_z = 0.15;
    /* Neck (0.57 m rod, 45 deg up) and head (0.38 m rod, 50 deg down from the
     * neck's end) combined, docs/model.md. */
    b->head_com_x = 0.351;  b->head_com_z = 0.227;
    b->head_inertia = 0.60;
    b->nose_x = 0.647;      b->nose_z = 0.112;
    /* Legs: upper = scapula+humerus+antebrachium (fore), thigh+crus (hind);
     * lower = the distal segments. Rods of 0.45 and 0.40 m. */
    b->upper_mass[0] = (18.6 + 8.3) * MASS_SCALE;
    b->lower_mass[0] = (2.84 + 0.89 + 0.99) * MASS_SCALE;
    b->upper_mass[1] = (20.1 + 6.7) * MASS_SCALE;
    b->lower_mass[1] = (1.59 + 0.73 + 1.08) * MASS_SCALE;
    for (int i = 0; i < 2; i++) {
        b->upper_inertia[i] = b->upper_mass[i] * 0.45 * 0.45 / 12.0;
        b->lower_inertia[i] = b->lower_mass[i] * 0.40 * 0.40 / 12.0;
        b->upper_com[i] = 0.20;
        b->lower_com[i] = 0.20;
    }
    b->leg_min_length = 0.45;
    b->leg_max_length = 0.75;
    b->stop_stiffness = 2.0e5;
    b->stop_damping = 1000.0;
    b->gravity = 9.81;

    horse_ground_params *g = &c->ground;
    g->enabled = 1;
    g->k_z = 964.0e3;   /* paper */
    g->k_x = 964.0e3;
    /* Critical damping of the heavier (hind) lower leg on the ground spring,
     * 2 sqrt(k m): no oscillation of either foot (the fore foot is lighter,
     * so over-damped). */
    g->c_z = 2.0 * sqrt(g->k_z * b->lower_mass[0]);
    g->c_x = g->c_z;
    g->mu = 0.0;        /* no-slip, as the paper */
    g->change_time = -1.0;
    g->k_after = 698.0e3;  /* paper, Fig. 7 */
    g->push_vx = 0.0;
    g->step_down = 0.0;

    c->start.foot_clearance = 0.047;
    c->start.vx = -1.0;
    c->start.vz = -0.158;
    c->start.pitch = 0.0;
    c->start.pitch_rate = 0.0;
    c->start.first_retract_time = 0.03;

    c->sim.integrator = INTEGRATOR_RK_MERSON;
    c->sim.accuracy = 1e-3;
    c->sim.fixed_step = 0.4e-3;   /* paper, section 2.4.1 */
    c->sim.event_window = 1e-5;
    c->sim.max_step = 5e-3;
    c->sim.output_interval = 1e-3;
    c->sim.drive = DRIVE_GALLOP;

    control_default_params(&c->control);

    /* No full initial state: runs start airborne from c->start. Set field by
     * field (no memset): the gait-file tests tell set bytes from padding. */
    c->state_given = 0;
    c->state.t = 0.0;
    for (int i = 0; i < HORSE_NQ; i++) {
        c->state.q[i] = 0.0;
        c->state.u[i] = 0.0;
    }
    control_init(&c->control, &c->state.ctrl, 0.0);
    for (int i = 0; i < LIMB_COUNT; i++) {
        c->state.contact[i] = 0;
        c->state.anchor_x[i] = 0.0;
    }
    c->state.ground_stage = 0;
    /* A hand-set gait at 5.2 m/s (prototype study); searches replace it. */
    c->gait.speed = 5.2;
    c->gait.aerial_angle[LIMB_HIND1] = 0.229;
    c->gait.aerial_angle[LIMB_HIND2] = 0.520;
    c->gait.aerial_angle[LIMB_FORE1] = 0.683;
    c->gait.aerial_angle[LIMB_FORE2] = 0.308;
    c->gait.v_target_hind = 5.456;
    c->gait.v_target_fore = 4.536;
}

#define REQUIRE(cond, ...)                          \
    do {                                            \
        if (!(cond)) {                              \
            snprintf(err, errlen, __VA_ARGS__);     \
            return 1;                               \
        }                                           \
    } while (0)

/* Every field in its range (the descriptor table, model/config_params.c),
 * then the consistency checks across fields. */
int horse_config_check(const horse_config *c, char *err, size_t errlen)
{
    if (horse_params_check(c, err, errlen) != 0)
        return 1;
    const horse_body_params *b = &c->body;
    const horse_control_params *p = &c->control;
    REQUIRE(b->leg_min_length > 0 && b->leg_min_length < b->leg_max_length,
            "model.leg_min_length (%g m) must be positive and below model.leg_max_length (%g m)",
            b->leg_min_length, b->leg_max_length);
    REQUIRE(p->leg_short_length >= b->leg_min_length && p->leg_short_length <= b->leg_max_length,
            "controller.leg_short_length (%g m) must lie within the slider stops [%g, %g] m",
            p->leg_short_length, b->leg_min_length, b->leg_max_length);
    REQUIRE(p->leg_long_length >= b->leg_min_length && p->leg_long_length <= b->leg_max_length,
            "controller.leg_long_length (%g m) must lie within the slider stops [%g, %g] m",
            p->leg_long_length, b->leg_min_length, b->leg_max_length);
    REQUIRE(p->hind1_long_length == 0 ||
                (p->hind1_long_length >= b->leg_min_length && p->hind1_long_length <= b->leg_max_length),
            "controller.hind1_long_length (%g m) must be 0 or lie within the slider stops [%g, %g] m",
            p->hind1_long_length, b->leg_min_length, b->leg_max_length);
    REQUIRE(b->rump_mass > 0 && b->body_mass > 0 && b->head_mass > 0,
            "model: every trunk segment needs a positive mass");
    for (int i = 0; i < 2; i++)
        REQUIRE(b->upper_mass[i] > 0 && b->lower_mass[i] > 0 && b->upper_inertia[i] > 0 &&
                    b->lower_inertia[i] > 0,
                "model: every leg segment needs a positive mass and inertia");
    REQUIRE(c->sim.output_interval > 0, "sim.output_interval must be positive");
    REQUIRE(c->sim.integrator != INTEGRATOR_FIXED || c->sim.fixed_step > 0,
            "sim.fixed_step must be positive for the fixed-step integrator");
    REQUIRE(c->sim.accuracy > 0 && c->sim.accuracy < 1, "sim.accuracy (%g) must lie in (0, 1)",
            c->sim.accuracy);
    REQUIRE(c->start.foot_clearance >= 0, "start.foot_clearance must not be negative");
    REQUIRE(c->gait.speed > 0, "gait.speed must be positive");
    /* A sliding anchor's velocity is set by the horizontal damper. */
    REQUIRE(c->ground.mu <= 0 || c->ground.c_x > 0,
            "ground.mu (%g) needs a positive ground.c_x (the sliding anchor moves through it)",
            c->ground.mu);
    return 0;
}

const char *horse_status_name(int status)
{
    switch (status) {
    case HORSE_RUNNING: return "running";
    case HORSE_COMPLETED: return "completed";
    case HORSE_FELL: return "fell";
    case HORSE_STOPPED: return "stopped";
    case HORSE_FAILED: return "failed";
    default: return "unknown";
    }
}
