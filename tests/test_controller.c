/* Unit tests of the gallop controller (control/controller.h), on hand-made
 * sensor inputs. Plain C11, no framework, only the header's API.
 *
 *   cc -std=c11 -Wall -Wextra -Icontrol tests/test_controller.c control/controller.c -lm
 *
 * Prints every failed check with file:line, then "N passed, M failed";
 * returns non-zero if any check failed.
 *
 * The parameters below are set explicitly (not taken from
 * control_default_params) so that every expected number can be computed by
 * hand; they are close to the values of the prototype study. */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "controller.h"

/* ------------------------------------------------------------------ */
/* Structural check: the controller is pitch-blind by construction.
 *
 * Section 4.6 of the paper lists what the controller senses: foot contact,
 * limb angle and rate relative to the trunk, leg length and its rate, back
 * and neck angles. No pitch, no orientation relative to vertical, no
 * ground-frame trunk velocity. The only way to keep that true is to keep such
 * fields out of horse_sensors. The assertions below pin the struct to exactly
 * its documented fields: adding e.g. "double pitch;" anywhere changes either
 * the total size or the offset of a later field, and the build of this test
 * fails. If you are here because it failed: the controller must not sense
 * orientation; put the quantity in horse_sample (model/horse.h) instead.
 * (On an ABI that pads this struct the sum would differ without any new
 * field; no mainstream ABI does, since ints come in a block of four.) */
#define SENSOR_FIELD_SIZE(f) sizeof(((horse_sensors *)0)->f)
_Static_assert(SENSOR_FIELD_SIZE(contact) == LIMB_COUNT * sizeof(int), "contact: one int per limb");
_Static_assert(SENSOR_FIELD_SIZE(limb_angle) == LIMB_COUNT * sizeof(double), "limb_angle: one double per limb");
_Static_assert(SENSOR_FIELD_SIZE(limb_rate) == LIMB_COUNT * sizeof(double), "limb_rate: one double per limb");
_Static_assert(SENSOR_FIELD_SIZE(leg_length) == LIMB_COUNT * sizeof(double), "leg_length: one double per limb");
_Static_assert(SENSOR_FIELD_SIZE(leg_rate) == LIMB_COUNT * sizeof(double), "leg_rate: one double per limb");
_Static_assert(sizeof(horse_sensors) ==
                   sizeof(double)                       /* t */
                   + LIMB_COUNT * sizeof(int)           /* contact */
                   + 4 * LIMB_COUNT * sizeof(double)    /* limb_angle, limb_rate, leg_length, leg_rate */
                   + 4 * sizeof(double),                /* back_angle, back_rate, neck_angle, neck_rate */
               "horse_sensors must hold only the documented fields (no pitch or orientation: paper 4.6)");
_Static_assert(offsetof(horse_sensors, neck_rate) + sizeof(double) == sizeof(horse_sensors),
               "neck_rate must be the last field of horse_sensors");
_Static_assert(LIMB_COUNT == 4, "four limbs");
_Static_assert(CONTROL_N_WITNESS == 5 + 2 * LIMB_COUNT, "witness layout as documented");

#define TOL 1e-9 /* on forces, torques, margins of order 1..1000 */

/* ------------------------------------------------------------------ */
/* Fixtures. */

static horse_control_params test_params(void)
{
    horse_control_params p;
    memset(&p, 0, sizeof p);
    control_default_params(&p); /* fills any field added later */
    p.delay_fore1_to_hind1 = 0.41;
    p.delay_hind1_to_fore1 = 0.037;
    p.k_leg_hind = 9100.0;
    p.k_leg_fore = 18000.0;
    p.leg_rest_length = 0.75;
    p.gv_hind = 79.4;
    p.gv_fore = 600.0;
    p.hip_torque_limit = 451.0;
    p.swing_kp = 1612.0;
    p.swing_kd = 69.6;
    p.back_target = 0.25;
    p.neck_target = 0.197;
    p.back_kp = 1700.0;
    p.back_kd = 150.0;
    p.neck_kp = 1000.0;
    p.neck_kd = 80.0;
    p.k_back = 1700.0;
    p.k_neck = 1000.0;
    p.leg_short_length = 0.48;
    p.leg_long_length = 0.75;
    p.short_kp = 5000.0;
    p.short_kd = 150.0;
    p.land_kp = 20000.0;
    p.land_kd = 300.0;
    p.liftoff_debounce = 0.005;
    p.early_touchdown_starts_clock = 1;
    p.retract_stop_angle = -0.35;
    p.hind1_extend_angle = 0.15;
    return p;
}

static horse_gait test_gait(void)
{
    horse_gait g;
    memset(&g, 0, sizeof g);
    g.speed = 5.2;
    g.aerial_angle[LIMB_HIND1] = 0.229;
    g.aerial_angle[LIMB_HIND2] = 0.520;
    g.aerial_angle[LIMB_FORE1] = 0.683;
    g.aerial_angle[LIMB_FORE2] = 0.308;
    g.v_target_hind = 5.456;
    g.v_target_fore = 4.536;
    return g;
}

/* Airborne horse at time t: no contact, every limb at its aerial target
 * (protracted, so no second-limb trigger condition holds), legs at 0.6 m,
 * nothing moving, back and neck at their targets. */
static horse_sensors air_sensors(const horse_control_params *p, const horse_gait *g, double t)
{
    horse_sensors in;
    memset(&in, 0, sizeof in);
    in.t = t;
    for (int i = 0; i < LIMB_COUNT; i++) {
        in.contact[i] = 0;
        in.limb_angle[i] = g->aerial_angle[i];
        in.limb_rate[i] = 0.0;
        in.leg_length[i] = 0.6;
        in.leg_rate[i] = 0.0;
    }
    in.back_angle = p->back_target;
    in.neck_angle = p->neck_target;
    return in;
}


static void check_phases_at(const horse_control_state *s, int h1, int h2, int f1, int f2,
                            const char *file, int line)
{
    const int want[LIMB_COUNT] = { h1, h2, f1, f2 };
    for (int i = 0; i < LIMB_COUNT; i++) {
        if (s->phase[i] == want[i]) {
            check_passed++;
        } else {
            check_failed++;
            fprintf(stderr, "%s:%d: check failed: phase[%s] = %s, expected %s\n", file, line,
                    control_limb_name(i), control_phase_name(s->phase[i]), control_phase_name(want[i]));
        }
    }
}
#define CHECK_PHASES(s, h1, h2, f1, f2) check_phases_at((s), (h1), (h2), (f1), (f2), __FILE__, __LINE__)

/* Calling control_update again with the same sensors must change nothing. */
static void check_settled_at(const horse_control_params *p, const horse_gait *g,
                             const horse_control_state *s, const horse_sensors *in,
                             const char *file, int line)
{
    horse_control_state c = *s;
    int n = control_update(p, g, &c, in);
    check_int_at(n, 0, file, line, "second control_update", "0");
    check_at(memcmp(&c, s, sizeof c) == 0, file, line,
             "second control_update leaves the state unchanged");
}
#define CHECK_SETTLED(p, g, s, in) check_settled_at((p), (g), (s), (in), __FILE__, __LINE__)

static double witness(const horse_control_params *p, const horse_gait *g,
                      const horse_control_state *s, const horse_sensors *in, int k)
{
    double w[CONTROL_N_WITNESS];
    control_witnesses(p, g, s, in, w);
    return w[k];
}

/* A state in which the listed limbs are in stance, every other in swing,
 * nothing armed: for testing the continuous laws and single rules. */
static horse_control_state hand_state(const horse_control_params *p, int h1, int h2, int f1, int f2)
{
    horse_control_state s;
    control_init(p, &s, 100.0); /* clock far away */
    s.phase[LIMB_HIND1] = h1;
    s.phase[LIMB_HIND2] = h2;
    s.phase[LIMB_FORE1] = f1;
    s.phase[LIMB_FORE2] = f2;
    s.hind1_clock_armed = 0;
    return s;
}

/* ------------------------------------------------------------------ */

static void test_names(void)
{
    for (int i = 0; i < LIMB_COUNT; i++) CHECK_TRUE(control_limb_name(i) != NULL);
    CHECK_TRUE(control_phase_name(PHASE_SWING) != NULL);
    CHECK_TRUE(control_phase_name(PHASE_RETRACT) != NULL);
    CHECK_TRUE(control_phase_name(PHASE_HOLD) != NULL);
    CHECK_TRUE(control_phase_name(PHASE_STANCE) != NULL);
}

static void test_init(void)
{
    horse_control_params p = test_params();
    horse_gait g = test_gait();
    horse_control_state s;
    memset(&s, 0x5a, sizeof s); /* init must overwrite everything that matters */
    control_init(&p, &s, 0.03);
    CHECK_PHASES(&s, PHASE_SWING, PHASE_SWING, PHASE_SWING, PHASE_SWING);
    for (int i = 0; i < LIMB_COUNT; i++) {
        CHECK_TRUE(s.t_off[i] < 0.0);
        CHECK_TRUE(s.t_retract[i] == -1.0);
        CHECK_INT(s.n_retract[i], 0);
    }
    CHECK_INT(s.hind1_extended, 1);
    CHECK_INT(s.hind1_clock_armed, 1);
    CHECK_TRUE(s.hind1_clock_time == 0.03);
    CHECK_INT(s.fore1_clock_armed, 0);
    CHECK_INT(s.hind2_trigger_armed, 0);
    CHECK_INT(s.fore2_trigger_armed, 0);
    CHECK_INT(control_pair_in_stance(&s, 0), 0);
    CHECK_INT(control_pair_in_stance(&s, 1), 0);

    /* Only the hind1 clock is active at the start: every other margin is
     * CONTROL_INACTIVE (hind1 starts extended, so W_HIND1_EXTEND too). */
    horse_sensors in = air_sensors(&p, &g, 0.0);
    double w[CONTROL_N_WITNESS];
    control_witnesses(&p, &g, &s, &in, w);
    CHECK_CLOSE(w[W_HIND1_CLOCK], -0.03, 1e-15);
    for (int k = 0; k < CONTROL_N_WITNESS; k++)
        if (k != W_HIND1_CLOCK) CHECK_TRUE(w[k] == CONTROL_INACTIVE);
    CHECK_INT(control_update(&p, &g, &s, &in), 0);
}

/* The hind1 clock fires at exactly its time, not 1 ms before; its effects. */
static void test_hind1_clock(void)
{
    horse_control_params p = test_params();
    horse_gait g = test_gait();
    horse_control_state s;
    control_init(&p, &s, 0.03);

    horse_sensors in = air_sensors(&p, &g, 0.029);
    CHECK_TRUE(witness(&p, &g, &s, &in, W_HIND1_CLOCK) < 0.0);
    CHECK_CLOSE(witness(&p, &g, &s, &in, W_HIND1_CLOCK), -0.001, 1e-12);
    CHECK_INT(control_update(&p, &g, &s, &in), 0);
    CHECK_PHASES(&s, PHASE_SWING, PHASE_SWING, PHASE_SWING, PHASE_SWING);
    CHECK_INT(s.hind1_clock_armed, 1);

    in.t = 0.03;
    CHECK_TRUE(witness(&p, &g, &s, &in, W_HIND1_CLOCK) >= 0.0);
    CHECK_INT(control_update(&p, &g, &s, &in), 1);
    CHECK_PHASES(&s, PHASE_RETRACT, PHASE_SWING, PHASE_SWING, PHASE_SWING);
    CHECK_INT(s.hind1_clock_armed, 0);
    CHECK_TRUE(s.t_retract[LIMB_HIND1] == 0.03);
    CHECK_INT(s.n_retract[LIMB_HIND1], 1);
    CHECK_INT(s.fore1_clock_armed, 1);
    CHECK_CLOSE(s.fore1_clock_time, 0.03 + 0.037, 1e-15);
    CHECK_INT(s.hind2_trigger_armed, 1);
    CHECK_INT(s.fore2_trigger_armed, 0);
    CHECK_INT(s.n_retract[LIMB_HIND2] + s.n_retract[LIMB_FORE1] + s.n_retract[LIMB_FORE2], 0);
    CHECK_SETTLED(&p, &g, &s, &in);

    /* Now the clock witness is inactive, the fore1 clock and hind2 trigger active. */
    double w[CONTROL_N_WITNESS];
    control_witnesses(&p, &g, &s, &in, w);
    CHECK_TRUE(w[W_HIND1_CLOCK] == CONTROL_INACTIVE);
    CHECK_CLOSE(w[W_FORE1_CLOCK], -0.037, 1e-12);
    CHECK_CLOSE(w[W_HIND2_TRIGGER], -g.aerial_angle[LIMB_HIND1], 1e-15);
    CHECK_TRUE(w[W_FORE2_TRIGGER] == CONTROL_INACTIVE);
    CHECK_CLOSE(w[W_STOP_FIRST + LIMB_HIND1], p.retract_stop_angle - g.aerial_angle[LIMB_HIND1], 1e-15);
    CHECK_TRUE(w[W_STOP_FIRST + LIMB_HIND2] == CONTROL_INACTIVE);

    /* A clock handled late fires at the update's time (sensors.t), and the
     * next clock is timed from there. */
    control_init(&p, &s, 0.03);
    in = air_sensors(&p, &g, 0.05);
    CHECK_INT(control_update(&p, &g, &s, &in), 1);
    CHECK_TRUE(s.t_retract[LIMB_HIND1] == 0.05);
    CHECK_CLOSE(s.fore1_clock_time, 0.05 + 0.037, 1e-15);
}

/* The fore1 clock: 37 ms after hind1, arms the hind1 clock 0.41 s later and
 * the fore2 trigger. */
static void test_fore1_clock(void)
{
    horse_control_params p = test_params();
    horse_gait g = test_gait();
    horse_control_state s;
    control_init(&p, &s, 0.03);
    horse_sensors in = air_sensors(&p, &g, 0.03);
    control_update(&p, &g, &s, &in);

    const double t_f1 = 0.03 + p.delay_hind1_to_fore1;
    in.t = t_f1 - 0.001;
    CHECK_TRUE(witness(&p, &g, &s, &in, W_FORE1_CLOCK) < 0.0);
    CHECK_INT(control_update(&p, &g, &s, &in), 0);
    CHECK_INT(s.phase[LIMB_FORE1], PHASE_SWING);
    CHECK_INT(s.fore1_clock_armed, 1);

    in.t = t_f1;
    CHECK_TRUE(witness(&p, &g, &s, &in, W_FORE1_CLOCK) >= 0.0);
    CHECK_INT(control_update(&p, &g, &s, &in), 1);
    CHECK_PHASES(&s, PHASE_RETRACT, PHASE_SWING, PHASE_RETRACT, PHASE_SWING);
    CHECK_INT(s.fore1_clock_armed, 0);
    CHECK_TRUE(s.t_retract[LIMB_FORE1] == t_f1);
    CHECK_INT(s.n_retract[LIMB_FORE1], 1);
    CHECK_INT(s.hind1_clock_armed, 1);
    CHECK_CLOSE(s.hind1_clock_time, t_f1 + 0.41, 1e-15);
    CHECK_INT(s.fore2_trigger_armed, 1);
    CHECK_INT(s.hind2_trigger_armed, 1); /* untouched */
    CHECK_SETTLED(&p, &g, &s, &in);
    CHECK_TRUE(witness(&p, &g, &s, &in, W_FORE1_CLOCK) == CONTROL_INACTIVE);
    CHECK_CLOSE(witness(&p, &g, &s, &in, W_HIND1_CLOCK), -0.41, 1e-12);
    CHECK_CLOSE(witness(&p, &g, &s, &in, W_FORE2_TRIGGER), -g.aerial_angle[LIMB_FORE1], 1e-15);
}

/* Second-limb triggers fire at angle 0 of the first limb, not at +0.01. */
static void test_second_limb_triggers(void)
{
    horse_control_params p = test_params();
    horse_gait g = test_gait();
    horse_control_state s;
    control_init(&p, &s, 0.03);
    horse_sensors in = air_sensors(&p, &g, 0.03);
    control_update(&p, &g, &s, &in);
    CHECK_INT(s.hind2_trigger_armed, 1);

    /* hind2: driven by hind1's angle. */
    in.t = 0.04;
    in.limb_angle[LIMB_HIND1] = 0.01;
    CHECK_CLOSE(witness(&p, &g, &s, &in, W_HIND2_TRIGGER), -0.01, 1e-15);
    CHECK_INT(control_update(&p, &g, &s, &in), 0);
    CHECK_INT(s.phase[LIMB_HIND2], PHASE_SWING);
    CHECK_INT(s.hind2_trigger_armed, 1);

    in.t = 0.045;
    in.limb_angle[LIMB_HIND1] = 0.0;
    CHECK_TRUE(witness(&p, &g, &s, &in, W_HIND2_TRIGGER) >= 0.0);
    CHECK_INT(control_update(&p, &g, &s, &in), 1);
    CHECK_PHASES(&s, PHASE_RETRACT, PHASE_RETRACT, PHASE_SWING, PHASE_SWING);
    CHECK_INT(s.hind2_trigger_armed, 0);
    CHECK_TRUE(s.t_retract[LIMB_HIND2] == 0.045);
    CHECK_INT(s.n_retract[LIMB_HIND2], 1);
    CHECK_TRUE(witness(&p, &g, &s, &in, W_HIND2_TRIGGER) == CONTROL_INACTIVE);
    CHECK_SETTLED(&p, &g, &s, &in);

    /* fore2: driven by fore1's angle, armed by the fore1 clock. */
    in.t = 0.03 + p.delay_hind1_to_fore1;
    in.limb_angle[LIMB_HIND1] = -0.1;
    control_update(&p, &g, &s, &in);
    CHECK_INT(s.phase[LIMB_FORE1], PHASE_RETRACT);
    CHECK_INT(s.fore2_trigger_armed, 1);
    in.t = 0.08;
    in.limb_angle[LIMB_FORE1] = 0.01;
    CHECK_CLOSE(witness(&p, &g, &s, &in, W_FORE2_TRIGGER), -0.01, 1e-15);
    CHECK_INT(control_update(&p, &g, &s, &in), 0);
    CHECK_INT(s.phase[LIMB_FORE2], PHASE_SWING);
    in.t = 0.085;
    in.limb_angle[LIMB_FORE1] = 0.0;
    CHECK_TRUE(witness(&p, &g, &s, &in, W_FORE2_TRIGGER) >= 0.0);
    CHECK_INT(control_update(&p, &g, &s, &in), 1);
    CHECK_INT(s.phase[LIMB_FORE2], PHASE_RETRACT);
    CHECK_INT(s.fore2_trigger_armed, 0);
    CHECK_TRUE(s.t_retract[LIMB_FORE2] == 0.085);
    CHECK_INT(s.n_retract[LIMB_FORE2], 1);
    CHECK_TRUE(witness(&p, &g, &s, &in, W_FORE2_TRIGGER) == CONTROL_INACTIVE);

    /* A trigger whose condition already holds when it is armed fires in the
     * same control_update call: hind1 already behind the perpendicular when
     * its clock fires. */
    control_init(&p, &s, 0.03);
    in = air_sensors(&p, &g, 0.03);
    in.limb_angle[LIMB_HIND1] = -0.02;
    CHECK_INT(control_update(&p, &g, &s, &in), 2);
    CHECK_PHASES(&s, PHASE_RETRACT, PHASE_RETRACT, PHASE_SWING, PHASE_SWING);
    CHECK_INT(s.hind2_trigger_armed, 0);
    CHECK_INT(s.fore1_clock_armed, 1);
    CHECK_SETTLED(&p, &g, &s, &in);

    /* An unarmed trigger never fires, whatever the angle. */
    control_init(&p, &s, 0.03);
    in = air_sensors(&p, &g, 0.0);
    in.limb_angle[LIMB_HIND1] = -0.2;
    in.limb_angle[LIMB_FORE1] = -0.2;
    CHECK_INT(control_update(&p, &g, &s, &in), 0);
    CHECK_PHASES(&s, PHASE_SWING, PHASE_SWING, PHASE_SWING, PHASE_SWING);

    /* Witness sign and update agree on a sweep through the trigger angle. */
    control_init(&p, &s, 0.03);
    in = air_sensors(&p, &g, 0.03);
    control_update(&p, &g, &s, &in);
    int agree = 1;
    for (int k = 20; k >= -20; k--) {
        horse_control_state c = s;
        in.limb_angle[LIMB_HIND1] = 0.001 * k;
        double w = witness(&p, &g, &c, &in, W_HIND2_TRIGGER);
        control_update(&p, &g, &c, &in);
        int fired = c.phase[LIMB_HIND2] == PHASE_RETRACT;
        if (fired != (w >= 0.0) || fired != (k <= 0)) agree = 0;
    }
    CHECK_TRUE(agree);
}

static void test_touchdown(void)
{
    horse_control_params p = test_params();
    horse_gait g = test_gait();
    horse_control_state s;
    control_init(&p, &s, 0.03);
    horse_sensors in = air_sensors(&p, &g, 0.03);
    control_update(&p, &g, &s, &in);

    /* A retracting limb lands. */
    in.t = 0.05;
    in.limb_angle[LIMB_HIND1] = 0.1;
    in.contact[LIMB_HIND1] = 1;
    CHECK_INT(control_update(&p, &g, &s, &in), 1);
    CHECK_PHASES(&s, PHASE_STANCE, PHASE_SWING, PHASE_SWING, PHASE_SWING);
    CHECK_TRUE(s.t_off[LIMB_HIND1] < 0.0);
    CHECK_INT(s.n_retract[LIMB_HIND1], 1); /* a touchdown in RETRACT is no new retraction */
    CHECK_INT(control_pair_in_stance(&s, 0), 1);
    CHECK_INT(control_pair_in_stance(&s, 1), 0);
    CHECK_TRUE(witness(&p, &g, &s, &in, W_LIFTOFF_FIRST + LIMB_HIND1) == CONTROL_INACTIVE);
    CHECK_TRUE(witness(&p, &g, &s, &in, W_STOP_FIRST + LIMB_HIND1) == CONTROL_INACTIVE);
    CHECK_SETTLED(&p, &g, &s, &in);

    /* A retracting limb that lands already past the stop angle goes to stance. */
    s = hand_state(&p, PHASE_SWING, PHASE_RETRACT, PHASE_SWING, PHASE_SWING);
    in = air_sensors(&p, &g, 1.0);
    in.contact[LIMB_HIND2] = 1;
    in.limb_angle[LIMB_HIND2] = -0.5;
    control_update(&p, &g, &s, &in);
    CHECK_INT(s.phase[LIMB_HIND2], PHASE_STANCE);

    /* A held limb lands. */
    s = hand_state(&p, PHASE_SWING, PHASE_SWING, PHASE_SWING, PHASE_HOLD);
    in = air_sensors(&p, &g, 1.0);
    in.limb_angle[LIMB_FORE2] = p.retract_stop_angle;
    in.contact[LIMB_FORE2] = 1;
    CHECK_INT(control_update(&p, &g, &s, &in), 1);
    CHECK_INT(s.phase[LIMB_FORE2], PHASE_STANCE);
    CHECK_INT(control_pair_in_stance(&s, 1), 1);
}

/* A first limb landing before its clock fired, with the rule on and off. */
static void test_early_touchdown(void)
{
    horse_control_params p = test_params();
    horse_gait g = test_gait();
    horse_control_state s;

    /* Rule on, hind1. */
    p.early_touchdown_starts_clock = 1;
    control_init(&p, &s, 0.5);
    horse_sensors in = air_sensors(&p, &g, 0.2);
    in.contact[LIMB_HIND1] = 1;
    CHECK_TRUE(control_update(&p, &g, &s, &in) >= 1);
    CHECK_PHASES(&s, PHASE_STANCE, PHASE_SWING, PHASE_SWING, PHASE_SWING);
    CHECK_INT(s.hind1_clock_armed, 0);
    CHECK_TRUE(s.t_retract[LIMB_HIND1] == 0.2);
    CHECK_INT(s.n_retract[LIMB_HIND1], 1);
    CHECK_INT(s.fore1_clock_armed, 1);
    CHECK_CLOSE(s.fore1_clock_time, 0.2 + 0.037, 1e-15);
    CHECK_INT(s.hind2_trigger_armed, 1);
    CHECK_SETTLED(&p, &g, &s, &in);
    /* The old clock time passes: nothing happens. */
    in.t = 0.5;
    in.limb_angle[LIMB_FORE1] = 0.5; /* keep fore2 trigger out of the way */
    s.fore1_clock_armed = 0;         /* and the fore1 clock */
    CHECK_INT(control_update(&p, &g, &s, &in), 0);
    CHECK_INT(s.n_retract[LIMB_HIND1], 1);

    /* Rule on, fore1 lands before its clock. */
    control_init(&p, &s, 0.03);
    in = air_sensors(&p, &g, 0.03);
    control_update(&p, &g, &s, &in); /* hind1 retracts, fore1 clock at 0.067 */
    in.t = 0.05;
    in.contact[LIMB_FORE1] = 1;
    CHECK_TRUE(control_update(&p, &g, &s, &in) >= 1);
    CHECK_INT(s.phase[LIMB_FORE1], PHASE_STANCE);
    CHECK_INT(s.fore1_clock_armed, 0);
    CHECK_TRUE(s.t_retract[LIMB_FORE1] == 0.05);
    CHECK_INT(s.n_retract[LIMB_FORE1], 1);
    CHECK_INT(s.hind1_clock_armed, 1);
    CHECK_CLOSE(s.hind1_clock_time, 0.05 + 0.41, 1e-15);
    CHECK_INT(s.fore2_trigger_armed, 1);
    in.t = 0.067; /* the disarmed clock's time passes: nothing */
    CHECK_INT(control_update(&p, &g, &s, &in), 0);
    CHECK_INT(s.n_retract[LIMB_FORE1], 1);

    /* Rule off, hind1: lands into stance, but the clock keeps its time. */
    p.early_touchdown_starts_clock = 0;
    control_init(&p, &s, 0.5);
    in = air_sensors(&p, &g, 0.2);
    in.contact[LIMB_HIND1] = 1;
    CHECK_INT(control_update(&p, &g, &s, &in), 1);
    CHECK_INT(s.phase[LIMB_HIND1], PHASE_STANCE);
    CHECK_INT(s.hind1_clock_armed, 1);
    CHECK_TRUE(s.hind1_clock_time == 0.5);
    CHECK_INT(s.n_retract[LIMB_HIND1], 0);
    CHECK_TRUE(s.t_retract[LIMB_HIND1] == -1.0);
    CHECK_INT(s.fore1_clock_armed, 0);
    CHECK_INT(s.hind2_trigger_armed, 0);
    /* Its clock then fires on a stance limb: the limb stays in stance, the
     * retraction is recorded and the chain goes on. */
    in.t = 0.5;
    CHECK_INT(control_update(&p, &g, &s, &in), 1);
    CHECK_INT(s.phase[LIMB_HIND1], PHASE_STANCE);
    CHECK_INT(s.hind1_clock_armed, 0);
    CHECK_TRUE(s.t_retract[LIMB_HIND1] == 0.5);
    CHECK_INT(s.n_retract[LIMB_HIND1], 1);
    CHECK_INT(s.fore1_clock_armed, 1);
    CHECK_CLOSE(s.fore1_clock_time, 0.5 + 0.037, 1e-15);
    CHECK_INT(s.hind2_trigger_armed, 1);

    /* Rule off, fore1. */
    control_init(&p, &s, 0.03);
    in = air_sensors(&p, &g, 0.03);
    control_update(&p, &g, &s, &in);
    in.t = 0.05;
    in.contact[LIMB_FORE1] = 1;
    control_update(&p, &g, &s, &in);
    CHECK_INT(s.phase[LIMB_FORE1], PHASE_STANCE);
    CHECK_INT(s.fore1_clock_armed, 1);
    CHECK_INT(s.n_retract[LIMB_FORE1], 0);
    CHECK_INT(s.fore2_trigger_armed, 0);

    /* A second limb landing in swing goes to stance and its trigger is
     * disarmed, so it does not "retract" from stance later. */
    p.early_touchdown_starts_clock = 1;
    control_init(&p, &s, 0.03);
    in = air_sensors(&p, &g, 0.03);
    control_update(&p, &g, &s, &in); /* hind2 trigger armed */
    in.t = 0.04;
    in.contact[LIMB_HIND2] = 1;
    control_update(&p, &g, &s, &in);
    CHECK_INT(s.phase[LIMB_HIND2], PHASE_STANCE);
    CHECK_INT(s.hind2_trigger_armed, 0);
    CHECK_TRUE(witness(&p, &g, &s, &in, W_HIND2_TRIGGER) == CONTROL_INACTIVE);
    in.t = 0.045;
    in.limb_angle[LIMB_HIND1] = -0.01;
    control_update(&p, &g, &s, &in);
    CHECK_INT(s.phase[LIMB_HIND2], PHASE_STANCE);
}

static void test_liftoff_debounce(void)
{
    horse_control_params p = test_params();
    horse_gait g = test_gait();
    horse_control_state s = hand_state(&p, PHASE_STANCE, PHASE_SWING, PHASE_SWING, PHASE_SWING);
    s.hind1_extended = 1;
    horse_sensors in = air_sensors(&p, &g, 0.9);
    in.contact[LIMB_HIND1] = 1;
    in.limb_angle[LIMB_HIND1] = -0.2;
    CHECK_INT(control_update(&p, &g, &s, &in), 0);
    CHECK_TRUE(witness(&p, &g, &s, &in, W_LIFTOFF_FIRST + LIMB_HIND1) == CONTROL_INACTIVE);

    /* Foot leaves the ground at 1.0: recorded, still in stance. */
    in.t = 1.0;
    in.contact[LIMB_HIND1] = 0;
    control_update(&p, &g, &s, &in);
    CHECK_INT(s.phase[LIMB_HIND1], PHASE_STANCE);
    CHECK_TRUE(s.t_off[LIMB_HIND1] == 1.0);
    CHECK_CLOSE(witness(&p, &g, &s, &in, W_LIFTOFF_FIRST + LIMB_HIND1), -p.liftoff_debounce, 1e-12);
    CHECK_SETTLED(&p, &g, &s, &in);

    /* 1 ms before the debounce ends: still stance, t_off kept. */
    in.t = 1.0 + p.liftoff_debounce - 0.001;
    CHECK_TRUE(witness(&p, &g, &s, &in, W_LIFTOFF_FIRST + LIMB_HIND1) < 0.0);
    CHECK_INT(control_update(&p, &g, &s, &in), 0);
    CHECK_INT(s.phase[LIMB_HIND1], PHASE_STANCE);
    CHECK_TRUE(s.t_off[LIMB_HIND1] == 1.0);

    /* At the end of the debounce: swing, hind1 no longer extended. */
    in.t = 1.0 + p.liftoff_debounce;
    CHECK_TRUE(witness(&p, &g, &s, &in, W_LIFTOFF_FIRST + LIMB_HIND1) >= 0.0);
    CHECK_INT(control_update(&p, &g, &s, &in), 1);
    CHECK_INT(s.phase[LIMB_HIND1], PHASE_SWING);
    CHECK_INT(s.hind1_extended, 0);
    CHECK_TRUE(witness(&p, &g, &s, &in, W_LIFTOFF_FIRST + LIMB_HIND1) == CONTROL_INACTIVE);
    CHECK_SETTLED(&p, &g, &s, &in);

    /* Chatter: contact back within the debounce cancels the lift-off; the
     * next loss starts a fresh debounce. */
    s = hand_state(&p, PHASE_SWING, PHASE_SWING, PHASE_STANCE, PHASE_SWING);
    in = air_sensors(&p, &g, 1.0);
    in.limb_angle[LIMB_FORE1] = -0.2;
    control_update(&p, &g, &s, &in);
    CHECK_TRUE(s.t_off[LIMB_FORE1] == 1.0);
    in.t = 1.003;
    in.contact[LIMB_FORE1] = 1;
    control_update(&p, &g, &s, &in);
    CHECK_INT(s.phase[LIMB_FORE1], PHASE_STANCE);
    CHECK_TRUE(s.t_off[LIMB_FORE1] < 0.0);
    CHECK_TRUE(witness(&p, &g, &s, &in, W_LIFTOFF_FIRST + LIMB_FORE1) == CONTROL_INACTIVE);
    CHECK_SETTLED(&p, &g, &s, &in);
    in.t = 1.010;
    in.contact[LIMB_FORE1] = 0;
    control_update(&p, &g, &s, &in);
    CHECK_TRUE(s.t_off[LIMB_FORE1] == 1.010);
    in.t = 1.012; /* past the first loss + debounce, not past the second */
    CHECK_INT(control_update(&p, &g, &s, &in), 0);
    CHECK_INT(s.phase[LIMB_FORE1], PHASE_STANCE);
    in.t = 1.010 + p.liftoff_debounce;
    CHECK_INT(control_update(&p, &g, &s, &in), 1);
    CHECK_INT(s.phase[LIMB_FORE1], PHASE_SWING);

    /* Lift-off of a limb other than hind1 leaves hind1_extended alone. */
    s = hand_state(&p, PHASE_SWING, PHASE_STANCE, PHASE_SWING, PHASE_SWING);
    s.hind1_extended = 1;
    s.t_off[LIMB_HIND2] = 1.0;
    in = air_sensors(&p, &g, 1.0 + p.liftoff_debounce);
    control_update(&p, &g, &s, &in);
    CHECK_INT(s.phase[LIMB_HIND2], PHASE_SWING);
    CHECK_INT(s.hind1_extended, 1);

    /* Zero debounce: loss and lift-off in the same call. */
    p.liftoff_debounce = 0.0;
    s = hand_state(&p, PHASE_SWING, PHASE_STANCE, PHASE_SWING, PHASE_SWING);
    in = air_sensors(&p, &g, 2.0);
    control_update(&p, &g, &s, &in);
    CHECK_INT(s.phase[LIMB_HIND2], PHASE_SWING);
}

static void test_retract_stop(void)
{
    horse_control_params p = test_params();
    horse_gait g = test_gait();
    horse_control_state s;
    control_init(&p, &s, 0.03);
    horse_sensors in = air_sensors(&p, &g, 0.03);
    control_update(&p, &g, &s, &in);
    CHECK_INT(s.phase[LIMB_HIND1], PHASE_RETRACT);

    in.t = 0.1;
    in.limb_angle[LIMB_HIND1] = p.retract_stop_angle + 0.01;
    in.limb_angle[LIMB_FORE1] = 0.5; /* fore1 retracts at 0.067, keep it protracted */
    CHECK_CLOSE(witness(&p, &g, &s, &in, W_STOP_FIRST + LIMB_HIND1), -0.01, 1e-12);
    control_update(&p, &g, &s, &in); /* fires fore1 clock (and hind2 trigger: angle < 0) */
    CHECK_INT(s.phase[LIMB_HIND1], PHASE_RETRACT);
    CHECK_SETTLED(&p, &g, &s, &in);

    in.t = 0.11;
    in.limb_angle[LIMB_HIND1] = p.retract_stop_angle;
    CHECK_TRUE(witness(&p, &g, &s, &in, W_STOP_FIRST + LIMB_HIND1) >= 0.0);
    CHECK_INT(control_update(&p, &g, &s, &in), 1);
    CHECK_INT(s.phase[LIMB_HIND1], PHASE_HOLD);
    CHECK_TRUE(witness(&p, &g, &s, &in, W_STOP_FIRST + LIMB_HIND1) == CONTROL_INACTIVE);
    CHECK_SETTLED(&p, &g, &s, &in);

    /* Moving back beyond the stop (or forward again) changes nothing in HOLD. */
    in.limb_angle[LIMB_HIND1] = p.retract_stop_angle - 0.2;
    CHECK_INT(control_update(&p, &g, &s, &in), 0);
    in.limb_angle[LIMB_HIND1] = 0.3;
    CHECK_INT(control_update(&p, &g, &s, &in), 0);
    CHECK_INT(s.phase[LIMB_HIND1], PHASE_HOLD);

    /* Other limbs the same way (fore2 via its trigger). */
    s = hand_state(&p, PHASE_SWING, PHASE_SWING, PHASE_SWING, PHASE_RETRACT);
    in = air_sensors(&p, &g, 1.0);
    in.limb_angle[LIMB_FORE2] = p.retract_stop_angle + 0.001;
    CHECK_INT(control_update(&p, &g, &s, &in), 0);
    in.limb_angle[LIMB_FORE2] = p.retract_stop_angle - 0.001;
    CHECK_INT(control_update(&p, &g, &s, &in), 1);
    CHECK_INT(s.phase[LIMB_FORE2], PHASE_HOLD);
}

static void test_hind1_extend(void)
{
    horse_control_params p = test_params();
    horse_gait g = test_gait();
    /* hind1 has just lifted off while fore limbs are still in stance. */
    horse_control_state s = hand_state(&p, PHASE_SWING, PHASE_SWING, PHASE_STANCE, PHASE_STANCE);
    s.hind1_extended = 0;
    horse_sensors in = air_sensors(&p, &g, 1.0);
    in.contact[LIMB_FORE1] = in.contact[LIMB_FORE2] = 1;
    in.limb_angle[LIMB_HIND1] = p.hind1_extend_angle + 0.1; /* protracted enough, but not airborne */
    CHECK_TRUE(witness(&p, &g, &s, &in, W_HIND1_EXTEND) == CONTROL_INACTIVE);
    CHECK_INT(control_update(&p, &g, &s, &in), 0);
    CHECK_INT(s.hind1_extended, 0);

    /* One stance limb is enough to forbid it. */
    s.phase[LIMB_FORE1] = PHASE_SWING;
    in.contact[LIMB_FORE1] = 0;
    CHECK_TRUE(witness(&p, &g, &s, &in, W_HIND1_EXTEND) == CONTROL_INACTIVE);
    CHECK_INT(control_update(&p, &g, &s, &in), 0);
    CHECK_INT(s.hind1_extended, 0);

    /* Airborne, but hind1 not yet protracted past the angle. */
    s.phase[LIMB_FORE2] = PHASE_SWING;
    in.contact[LIMB_FORE2] = 0;
    in.limb_angle[LIMB_HIND1] = p.hind1_extend_angle - 0.01;
    CHECK_CLOSE(witness(&p, &g, &s, &in, W_HIND1_EXTEND), -0.01, 1e-12);
    CHECK_INT(control_update(&p, &g, &s, &in), 0);
    CHECK_INT(s.hind1_extended, 0);

    /* Airborne and at the angle: extends. */
    in.limb_angle[LIMB_HIND1] = p.hind1_extend_angle;
    CHECK_TRUE(witness(&p, &g, &s, &in, W_HIND1_EXTEND) >= 0.0);
    CHECK_INT(control_update(&p, &g, &s, &in), 1);
    CHECK_INT(s.hind1_extended, 1);
    CHECK_TRUE(witness(&p, &g, &s, &in, W_HIND1_EXTEND) == CONTROL_INACTIVE);
    CHECK_SETTLED(&p, &g, &s, &in);

    /* Commands follow: not extended -> shortened, extended -> lengthened. */
    horse_commands c;
    control_commands(&p, &g, &s, &in, &c);
    CHECK_TRUE(c.leg_force[LIMB_HIND1] > 0.0); /* 0.6 m < long length: pushed longer */
    s.hind1_extended = 0;
    control_commands(&p, &g, &s, &in, &c);
    CHECK_TRUE(c.leg_force[LIMB_HIND1] < 0.0); /* 0.6 m > short length: pulled shorter */
}

static void test_foot_velocity_law(void)
{
    const double l = 0.7, lim = 451.0;
    /* Foot planted, trunk moving forward at 5.2 m/s: the foot moves back
     * relative to the hip at 5.2 m/s, limb angle decreasing. */
    const double rate = -5.2 / l;

    /* Hind: target above the forward speed -> retracting torque (thrust). */
    double th = control_foot_velocity_torque(79.4, 5.456, l, rate, lim);
    CHECK_TRUE(th < 0.0);
    CHECK_CLOSE(th, 79.4 * (5.2 - 5.456), TOL);

    /* Fore: target below the forward speed -> protracting torque (brake). */
    double tf = control_foot_velocity_torque(600.0, 4.536, l, rate, lim);
    CHECK_TRUE(tf > 0.0);
    CHECK_CLOSE(tf, 600.0 * (5.2 - 4.536), TOL);

    /* Exactly on target: no torque. */
    CHECK_CLOSE(control_foot_velocity_torque(600.0, 5.2, l, rate, lim), 0.0, TOL);

    /* At rest, the law retracts hard, clipped. */
    CHECK_CLOSE(control_foot_velocity_torque(79.4, 5.456, l, 0.0, lim), -79.4 * 5.456, TOL);
    CHECK_CLOSE(control_foot_velocity_torque(600.0, 4.536, l, 0.0, lim), -lim, TOL);
    /* Retracting far too fast: braking, clipped. */
    CHECK_CLOSE(control_foot_velocity_torque(600.0, 4.536, l, -20.0, lim), +lim, TOL);
    /* Just inside the clip is not clipped. */
    CHECK_CLOSE(control_foot_velocity_torque(100.0, 0.0, 1.0, -4.0, lim), 400.0, TOL);
    /* Linear in the error, scaled by the leg length. */
    CHECK_CLOSE(control_foot_velocity_torque(10.0, 0.0, 0.5, -2.0, lim), 10.0, TOL);
    CHECK_CLOSE(control_foot_velocity_torque(10.0, 0.0, 1.0, -2.0, lim), 20.0, TOL);
}

static void test_commands_swing_retract_hold(void)
{
    horse_control_params p = test_params();
    horse_gait g = test_gait();
    horse_control_state s = hand_state(&p, PHASE_SWING, PHASE_SWING, PHASE_RETRACT, PHASE_HOLD);
    s.hind1_extended = 0;
    horse_sensors in = air_sensors(&p, &g, 1.0);
    in.limb_angle[LIMB_HIND1] = 0.4;  in.limb_rate[LIMB_HIND1] = 1.0;  /* swing, 0.171 rad ahead */
    in.limb_angle[LIMB_HIND2] = -0.5; in.limb_rate[LIMB_HIND2] = 0.0;  /* swing, far behind: clipped */
    in.limb_angle[LIMB_FORE1] = 0.2;  in.limb_rate[LIMB_FORE1] = -7.0; /* retracting */
    in.limb_angle[LIMB_FORE2] = -0.3; in.limb_rate[LIMB_FORE2] = 0.5;  /* held at -0.35 */
    in.leg_length[LIMB_HIND1] = 0.6;  in.leg_rate[LIMB_HIND1] = 0.2;
    in.leg_length[LIMB_HIND2] = 0.5;  in.leg_rate[LIMB_HIND2] = -0.1;
    in.leg_length[LIMB_FORE1] = 0.7;  in.leg_rate[LIMB_FORE1] = 0.3;
    in.leg_length[LIMB_FORE2] = 0.74; in.leg_rate[LIMB_FORE2] = -0.2;
    horse_commands c;
    control_commands(&p, &g, &s, &in, &c);

    /* Swing PD to the aerial angle. */
    CHECK_CLOSE(c.hip_torque[LIMB_HIND1], -1612.0 * (0.4 - 0.229) - 69.6 * 1.0, TOL);
    CHECK_TRUE(c.hip_torque[LIMB_HIND1] < 0.0); /* ahead of target: pulled back */
    CHECK_CLOSE(c.hip_torque[LIMB_HIND2], +451.0, TOL); /* 1.02 rad behind: clipped */
    /* Swing leg: clearance servo to the short length. */
    CHECK_CLOSE(c.leg_force[LIMB_HIND1], 5000.0 * (0.48 - 0.6) - 150.0 * 0.2, TOL);
    CHECK_CLOSE(c.leg_force[LIMB_HIND2], 5000.0 * (0.48 - 0.5) - 150.0 * -0.1, TOL);

    /* Retract: eq. 2 with the fore gains; leg stiffened and long. */
    CHECK_CLOSE(c.hip_torque[LIMB_FORE1],
               control_foot_velocity_torque(600.0, 4.536, 0.7, -7.0, 451.0), TOL);
    CHECK_CLOSE(c.hip_torque[LIMB_FORE1], 600.0 * (0.7 * 7.0 - 4.536), TOL); /* inside the clip */
    CHECK_CLOSE(c.leg_force[LIMB_FORE1], 20000.0 * (0.75 - 0.7) - 300.0 * 0.3, TOL);

    /* Hold: swing PD toward the stop angle; leg land servo. */
    CHECK_CLOSE(c.hip_torque[LIMB_FORE2], -1612.0 * (-0.3 - -0.35) - 69.6 * 0.5, TOL);
    CHECK_CLOSE(c.leg_force[LIMB_FORE2], 20000.0 * (0.75 - 0.74) - 300.0 * -0.2, TOL);

    /* Retract on a hind limb uses the hind gains. */
    s = hand_state(&p, PHASE_RETRACT, PHASE_SWING, PHASE_SWING, PHASE_SWING);
    in.limb_rate[LIMB_HIND1] = -8.0; /* V_tang 4.8 m/s: inside the clip with either gain set */
    control_commands(&p, &g, &s, &in, &c);
    CHECK_CLOSE(c.hip_torque[LIMB_HIND1], 79.4 * (0.6 * 8.0 - 5.456), TOL);
    CHECK_CLOSE(c.leg_force[LIMB_HIND1], 20000.0 * (0.75 - 0.6) - 300.0 * 0.2, TOL);
}

/* A limb's retraction offset (a departure; 0 in the paper) raises its own eq. 2
 * target while it retracts in the air, and no other limb's, and is gone in stance. */
static void test_retract_offsets(void)
{
    horse_control_params p = test_params();
    horse_gait g = test_gait();
    p.retract_v_offset[LIMB_HIND1] = 0.3;
    p.retract_v_offset[LIMB_HIND2] = 0.0;
    p.retract_v_offset[LIMB_FORE1] = 1.2;
    p.retract_v_offset[LIMB_FORE2] = 0.4;
    horse_control_state s = hand_state(&p, PHASE_RETRACT, PHASE_RETRACT, PHASE_RETRACT, PHASE_RETRACT);
    horse_sensors in = air_sensors(&p, &g, 1.0);
    for (int i = 0; i < LIMB_COUNT; i++) {
        in.leg_length[i] = 0.7;
        in.limb_rate[i] = -8.0; /* V_tang 5.6 m/s: inside the clip for every target */
    }
    horse_commands c;
    control_commands(&p, &g, &s, &in, &c);
    CHECK_CLOSE(c.hip_torque[LIMB_HIND1], 79.4 * (5.6 - (5.456 + 0.3)), TOL);
    CHECK_CLOSE(c.hip_torque[LIMB_HIND2], 79.4 * (5.6 - 5.456), TOL);
    CHECK_CLOSE(c.hip_torque[LIMB_FORE1], 600.0 * (5.6 - (4.536 + 1.2)), TOL);
    CHECK_CLOSE(c.hip_torque[LIMB_FORE2], 600.0 * (5.6 - (4.536 + 0.4)), TOL);

    s = hand_state(&p, PHASE_STANCE, PHASE_STANCE, PHASE_STANCE, PHASE_STANCE);
    for (int i = 0; i < LIMB_COUNT; i++) {
        in.contact[i] = 1;
        in.limb_rate[i] = -7.0; /* V_tang 4.9 m/s */
    }
    control_commands(&p, &g, &s, &in, &c);
    CHECK_CLOSE(c.hip_torque[LIMB_HIND1], 79.4 * (4.9 - 5.456), TOL);
    CHECK_CLOSE(c.hip_torque[LIMB_FORE1], 600.0 * (4.9 - 4.536), TOL);
}

/* hind1_long_length (a departure; 0: leg_long_length) is hind1's landing length
 * alone: its retract, hold and extended-swing leg servos aim at it, every other
 * limb's at leg_long_length. */
static void test_hind1_landing_length(void)
{
    horse_control_params p = test_params();
    horse_gait g = test_gait();
    p.hind1_long_length = 0.73;
    horse_control_state s = hand_state(&p, PHASE_RETRACT, PHASE_RETRACT, PHASE_HOLD, PHASE_RETRACT);
    horse_sensors in = air_sensors(&p, &g, 1.0);
    for (int i = 0; i < LIMB_COUNT; i++)
        in.leg_length[i] = 0.7;
    horse_commands c;
    control_commands(&p, &g, &s, &in, &c);
    CHECK_CLOSE(c.leg_force[LIMB_HIND1], 20000.0 * (0.73 - 0.7), TOL);
    CHECK_CLOSE(c.leg_force[LIMB_HIND2], 20000.0 * (0.75 - 0.7), TOL);
    CHECK_CLOSE(c.leg_force[LIMB_FORE1], 20000.0 * (0.75 - 0.7), TOL);
    CHECK_CLOSE(c.leg_force[LIMB_FORE2], 20000.0 * (0.75 - 0.7), TOL);
    s = hand_state(&p, PHASE_HOLD, PHASE_SWING, PHASE_SWING, PHASE_SWING);
    control_commands(&p, &g, &s, &in, &c);
    CHECK_CLOSE(c.leg_force[LIMB_HIND1], 20000.0 * (0.73 - 0.7), TOL);
    s = hand_state(&p, PHASE_SWING, PHASE_SWING, PHASE_SWING, PHASE_SWING);
    s.hind1_extended = 1;
    control_commands(&p, &g, &s, &in, &c);
    CHECK_CLOSE(c.leg_force[LIMB_HIND1], 5000.0 * (0.73 - 0.7), TOL);
    p.hind1_long_length = 0.0;     /* off: leg_long_length */
    control_commands(&p, &g, &s, &in, &c);
    CHECK_CLOSE(c.leg_force[LIMB_HIND1], 5000.0 * (0.75 - 0.7), TOL);
}

static void test_commands_stance(void)
{
    horse_control_params p = test_params();
    horse_gait g = test_gait();
    horse_control_state s = hand_state(&p, PHASE_STANCE, PHASE_SWING, PHASE_STANCE, PHASE_SWING);
    horse_sensors in = air_sensors(&p, &g, 1.0);
    in.contact[LIMB_HIND1] = in.contact[LIMB_FORE1] = 1;
    in.leg_length[LIMB_HIND1] = 0.70; in.leg_rate[LIMB_HIND1] = -0.4;
    in.leg_length[LIMB_FORE1] = 0.72; in.leg_rate[LIMB_FORE1] = 0.3;
    in.limb_angle[LIMB_HIND1] = 0.0;  in.limb_rate[LIMB_HIND1] = -5.2 / 0.70;
    in.limb_angle[LIMB_FORE1] = 0.0;  in.limb_rate[LIMB_FORE1] = -5.2 / 0.72;
    horse_commands c;
    control_commands(&p, &g, &s, &in, &c);

    /* Eq. 2: hips thrust (hind target 5.456 > 5.2 m/s), shoulders brake
     * (fore target 4.536 < 5.2 m/s). */
    CHECK_TRUE(c.hip_torque[LIMB_HIND1] < 0.0);
    CHECK_CLOSE(c.hip_torque[LIMB_HIND1], 79.4 * (5.2 - 5.456), 1e-6);
    CHECK_TRUE(c.hip_torque[LIMB_FORE1] > 0.0);
    CHECK_CLOSE(c.hip_torque[LIMB_FORE1], 600.0 * (5.2 - 4.536), 1e-6);
    /* The clip holds in stance too. */
    in.limb_rate[LIMB_FORE1] = 0.0;
    control_commands(&p, &g, &s, &in, &c);
    CHECK_CLOSE(c.hip_torque[LIMB_FORE1], -451.0, TOL);
    in.limb_rate[LIMB_FORE1] = -5.2 / 0.72;

    /* Ideal linear spring along the leg, no damping: compressed -> pushes. */
    control_commands(&p, &g, &s, &in, &c);
    CHECK_CLOSE(c.leg_force[LIMB_HIND1], 9100.0 * (0.75 - 0.70), TOL);
    CHECK_CLOSE(c.leg_force[LIMB_FORE1], 18000.0 * (0.75 - 0.72), TOL);
    CHECK_TRUE(c.leg_force[LIMB_HIND1] > 0.0);
    CHECK_TRUE(c.leg_force[LIMB_FORE1] > 0.0);
    in.leg_length[LIMB_FORE1] = 0.76; /* stretched past rest: pulls */
    control_commands(&p, &g, &s, &in, &c);
    CHECK_CLOSE(c.leg_force[LIMB_FORE1], 18000.0 * (0.75 - 0.76), TOL);
    CHECK_TRUE(c.leg_force[LIMB_FORE1] < 0.0);

    /* The spring acts for the debounce too (t_off set, still STANCE). */
    s.t_off[LIMB_HIND1] = 0.999;
    in.contact[LIMB_HIND1] = 0;
    control_commands(&p, &g, &s, &in, &c);
    CHECK_CLOSE(c.leg_force[LIMB_HIND1], 9100.0 * (0.75 - 0.70), TOL);
}

static void test_back_neck(void)
{
    horse_control_params p = test_params();
    horse_gait g = test_gait();
    horse_sensors in = air_sensors(&p, &g, 1.0);
    in.back_angle = p.back_target + 0.1;  in.back_rate = 2.0;
    in.neck_angle = p.neck_target - 0.05; in.neck_rate = -1.0;
    horse_commands c;
    const double back_pd = -1700.0 * 0.1 - 150.0 * 2.0;
    const double back_spring = -1700.0 * 0.1;
    const double neck_pd = -1000.0 * -0.05 - 80.0 * -1.0;
    const double neck_spring = -1000.0 * -0.05;

    /* Airborne: both PD. */
    horse_control_state s = hand_state(&p, PHASE_SWING, PHASE_RETRACT, PHASE_HOLD, PHASE_SWING);
    control_commands(&p, &g, &s, &in, &c);
    CHECK_CLOSE(c.back_torque, back_pd, TOL);
    CHECK_CLOSE(c.neck_torque, neck_pd, TOL);
    CHECK_TRUE(c.back_torque < 0.0); /* back above target: pushed down */
    CHECK_TRUE(c.neck_torque > 0.0); /* head below target: lifted */

    /* A hind limb in stance: back spring (rate ignored), neck still PD. */
    s = hand_state(&p, PHASE_SWING, PHASE_STANCE, PHASE_SWING, PHASE_SWING);
    control_commands(&p, &g, &s, &in, &c);
    CHECK_CLOSE(c.back_torque, back_spring, TOL);
    CHECK_CLOSE(c.neck_torque, neck_pd, TOL);
    CHECK_INT(control_pair_in_stance(&s, 0), 1);
    CHECK_INT(control_pair_in_stance(&s, 1), 0);

    /* A fore limb in stance: neck spring, back PD. */
    s = hand_state(&p, PHASE_SWING, PHASE_SWING, PHASE_SWING, PHASE_STANCE);
    control_commands(&p, &g, &s, &in, &c);
    CHECK_CLOSE(c.back_torque, back_pd, TOL);
    CHECK_CLOSE(c.neck_torque, neck_spring, TOL);
    CHECK_INT(control_pair_in_stance(&s, 0), 0);
    CHECK_INT(control_pair_in_stance(&s, 1), 1);

    /* Both. */
    s = hand_state(&p, PHASE_STANCE, PHASE_STANCE, PHASE_STANCE, PHASE_SWING);
    control_commands(&p, &g, &s, &in, &c);
    CHECK_CLOSE(c.back_torque, back_spring, TOL);
    CHECK_CLOSE(c.neck_torque, neck_spring, TOL);

    /* Raw contact alone does not switch: the phase does. */
    s = hand_state(&p, PHASE_RETRACT, PHASE_SWING, PHASE_RETRACT, PHASE_SWING);
    in.contact[LIMB_HIND1] = in.contact[LIMB_FORE1] = 1;
    control_commands(&p, &g, &s, &in, &c);
    CHECK_CLOSE(c.back_torque, back_pd, TOL);
    CHECK_CLOSE(c.neck_torque, neck_pd, TOL);
}

/* One stride driven by hand through every transition, in the gallop's order:
 * hind1 retracts on its clock, lands; hind1 perpendicular -> hind2 retracts;
 * fore1 retracts 37 ms after hind1; hind2 and fore1 land; hind1 lifts off;
 * fore1 perpendicular -> fore2 retracts and lands; the rest lift off; in the
 * air hind1 protracts and extends; 0.41 s after fore1, hind1 retracts again. */
static void test_stride_sequence(void)
{
    const int SW = PHASE_SWING, RE = PHASE_RETRACT, ST = PHASE_STANCE;
    horse_control_params p = test_params();
    horse_gait g = test_gait();
    horse_control_state s;
    control_init(&p, &s, 0.03);
    horse_sensors in = air_sensors(&p, &g, 0.0);
    const double db = p.liftoff_debounce;

    CHECK_INT(control_update(&p, &g, &s, &in), 0);
    CHECK_PHASES(&s, SW, SW, SW, SW);

    in.t = 0.03; /* hind1 clock */
    CHECK_INT(control_update(&p, &g, &s, &in), 1);
    CHECK_PHASES(&s, RE, SW, SW, SW);
    CHECK_SETTLED(&p, &g, &s, &in);

    in.t = 0.05; /* hind1 lands */
    in.contact[LIMB_HIND1] = 1;
    in.limb_angle[LIMB_HIND1] = 0.12;
    CHECK_INT(control_update(&p, &g, &s, &in), 1);
    CHECK_PHASES(&s, ST, SW, SW, SW);
    CHECK_INT(s.hind1_extended, 1);

    in.t = 0.06; /* hind1 perpendicular to the rump */
    in.limb_angle[LIMB_HIND1] = 0.0;
    CHECK_INT(control_update(&p, &g, &s, &in), 1);
    CHECK_PHASES(&s, ST, RE, SW, SW);
    CHECK_SETTLED(&p, &g, &s, &in);

    in.t = 0.03 + p.delay_hind1_to_fore1; /* fore1 clock */
    in.limb_angle[LIMB_HIND1] = -0.03;
    in.limb_angle[LIMB_HIND2] = 0.3;
    CHECK_INT(control_update(&p, &g, &s, &in), 1);
    CHECK_PHASES(&s, ST, RE, RE, SW);
    const double t_fore1 = in.t;

    in.t = 0.08; /* hind2 lands */
    in.contact[LIMB_HIND2] = 1;
    in.limb_angle[LIMB_HIND2] = 0.25;
    CHECK_INT(control_update(&p, &g, &s, &in), 1);
    CHECK_PHASES(&s, ST, ST, RE, SW);

    in.t = 0.10; /* fore1 lands */
    in.contact[LIMB_FORE1] = 1;
    in.limb_angle[LIMB_FORE1] = 0.3;
    CHECK_INT(control_update(&p, &g, &s, &in), 1);
    CHECK_PHASES(&s, ST, ST, ST, SW);
    CHECK_SETTLED(&p, &g, &s, &in);

    in.t = 0.12; /* hind1 foot leaves the ground */
    in.contact[LIMB_HIND1] = 0;
    in.limb_angle[LIMB_HIND1] = -0.4;
    control_update(&p, &g, &s, &in);
    CHECK_PHASES(&s, ST, ST, ST, SW);
    in.t = 0.12 + db;
    CHECK_INT(control_update(&p, &g, &s, &in), 1);
    CHECK_PHASES(&s, SW, ST, ST, SW);
    CHECK_INT(s.hind1_extended, 0);

    in.t = 0.14; /* hind1 swings forward, but hind2 is still on the ground */
    in.limb_angle[LIMB_HIND1] = 0.2;
    CHECK_INT(control_update(&p, &g, &s, &in), 0);
    CHECK_INT(s.hind1_extended, 0);

    in.t = 0.15; /* fore1 perpendicular to the body */
    in.limb_angle[LIMB_FORE1] = 0.0;
    CHECK_INT(control_update(&p, &g, &s, &in), 1);
    CHECK_PHASES(&s, SW, ST, ST, RE);

    in.t = 0.17; /* fore2 lands */
    in.contact[LIMB_FORE2] = 1;
    in.limb_angle[LIMB_FORE2] = 0.2;
    CHECK_INT(control_update(&p, &g, &s, &in), 1);
    CHECK_PHASES(&s, SW, ST, ST, ST);

    in.t = 0.20; /* hind2 lifts off */
    in.contact[LIMB_HIND2] = 0;
    control_update(&p, &g, &s, &in);
    in.t = 0.20 + db;
    CHECK_INT(control_update(&p, &g, &s, &in), 1);
    CHECK_PHASES(&s, SW, SW, ST, ST);

    in.t = 0.25; /* fore1 lifts off */
    in.contact[LIMB_FORE1] = 0;
    control_update(&p, &g, &s, &in);
    in.t = 0.25 + db;
    CHECK_INT(control_update(&p, &g, &s, &in), 1);
    CHECK_PHASES(&s, SW, SW, SW, ST);
    CHECK_INT(s.hind1_extended, 0);

    in.t = 0.30; /* fore2 lifts off: aerial phase, hind1 at 0.2 > 0.15 */
    in.contact[LIMB_FORE2] = 0;
    control_update(&p, &g, &s, &in);
    CHECK_INT(s.hind1_extended, 0); /* fore2 still debouncing: not airborne yet */
    in.t = 0.30 + db;
    CHECK_INT(control_update(&p, &g, &s, &in), 2); /* lift-off, then extension */
    CHECK_PHASES(&s, SW, SW, SW, SW);
    CHECK_INT(s.hind1_extended, 1);
    CHECK_SETTLED(&p, &g, &s, &in);

    /* Bookkeeping of the stride: retraction order and times. */
    CHECK_TRUE(s.t_retract[LIMB_HIND1] == 0.03);
    CHECK_TRUE(s.t_retract[LIMB_HIND2] == 0.06);
    CHECK_TRUE(s.t_retract[LIMB_FORE1] == t_fore1);
    CHECK_TRUE(s.t_retract[LIMB_FORE2] == 0.15);
    for (int i = 0; i < LIMB_COUNT; i++) CHECK_INT(s.n_retract[i], 1);
    CHECK_INT(s.hind1_clock_armed, 1);
    CHECK_CLOSE(s.hind1_clock_time, t_fore1 + 0.41, 1e-15);
    CHECK_TRUE(!s.fore1_clock_armed && !s.hind2_trigger_armed && !s.fore2_trigger_armed);

    /* Next stride: hind1 retracts 0.447 s after the first. */
    in.t = t_fore1 + p.delay_fore1_to_hind1 - 0.001;
    CHECK_INT(control_update(&p, &g, &s, &in), 0);
    in.t = t_fore1 + p.delay_fore1_to_hind1;
    CHECK_INT(control_update(&p, &g, &s, &in), 1);
    CHECK_PHASES(&s, RE, SW, SW, SW);
    CHECK_INT(s.n_retract[LIMB_HIND1], 2);
    CHECK_CLOSE(s.t_retract[LIMB_HIND1] - 0.03, 0.447, 1e-12);
}

/* The state is plain data: a copy evolves exactly like the original. */
static void test_snapshot(void)
{
    horse_control_params p = test_params();
    horse_gait g = test_gait();
    horse_control_state a, b;
    control_init(&p, &a, 0.03);
    horse_sensors in = air_sensors(&p, &g, 0.03);
    control_update(&p, &g, &a, &in);
    b = a;
    in.t = 0.05;
    in.contact[LIMB_HIND1] = 1;
    in.limb_angle[LIMB_HIND1] = -0.01;
    int na = control_update(&p, &g, &a, &in);
    int nb = control_update(&p, &g, &b, &in);
    CHECK_INT(na, nb);
    CHECK_TRUE(memcmp(&a, &b, sizeof a) == 0);
    horse_commands ca, cb;
    control_commands(&p, &g, &a, &in, &ca);
    control_commands(&p, &g, &b, &in, &cb);
    CHECK_TRUE(memcmp(&ca, &cb, sizeof ca) == 0);
}

int main(void)
{
    test_names();
    test_init();
    test_hind1_clock();
    test_fore1_clock();
    test_second_limb_triggers();
    test_touchdown();
    test_early_touchdown();
    test_liftoff_debounce();
    test_retract_stop();
    test_hind1_extend();
    test_foot_velocity_law();
    test_commands_swing_retract_hold();
    test_retract_offsets();
    test_hind1_landing_length();
    test_commands_stance();
    test_back_neck();
    test_stride_sequence();
    test_snapshot();
    return check_summary();
}
