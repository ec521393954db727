/* The engine-neutral plant (model/plant.h) on hand-made states with known
 * answers: no engine, no simulation.
 * - a foot at rest 2 mm below the surface, on its anchor: Fz = k_z depth,
 *   Fx = 0, elastic energy k_z depth^2 / 2, nothing dissipated;
 * - a foot pulled 5 cm past its anchor on ground with mu = 0.5: it slides,
 *   |Fx| = mu Fz, backward, and the friction work rate is positive;
 *   the same foot with mu = 0 sticks: Fx = -k_x dx;
 * - the ground never pulls: a foot leaving fast has no force;
 * - the stop beyond leg_max_length pushes back with k (len - max);
 * - the lift-off energy, the ground change's stages, the fall test and the
 *   energy book's balance. */
#include <string.h>

#include "check.h"
#include "plant.h"

static horse_config config(void)
{
    horse_config c;
    horse_default_config(&c);
    c.ground.k_z = c.ground.k_x = 1e6;
    c.ground.c_z = c.ground.c_x = 2000;
    return c;
}

static void test_ground(void)
{
    horse_config c = config();
    const horse_ground_params *g = &c.ground;
    plant_ground_force f;

    plant_foot rest = {0.3, -0.002, 0.0, 0.0};
    plant_ground_foot(g, 1.0, 0.0, &rest, 0.3, &f);
    CHECK_NEAR(f.fz, 1e6 * 0.002, 1e-9, "Fz at rest = k_z depth");
    CHECK_NEAR(f.fx, 0.0, 1e-12, "Fx at rest on the anchor");
    CHECK_NEAR(f.elastic, 0.5 * 1e6 * 0.002 * 0.002, 1e-12, "elastic energy");
    CHECK_NEAR(f.loss_rate, 0.0, 1e-12, "no dissipation at rest");
    CHECK_NEAR(f.anchor_v, 0.0, 0.0, "mu = 0: the anchor sticks");

    /* Half the stiffness after a ground change. */
    plant_ground_foot(g, 0.5, 0.0, &rest, 0.3, &f);
    CHECK_NEAR(f.fz, 0.5e6 * 0.002, 1e-9, "Fz at half the stiffness");

    plant_foot pulled = {0.35, -0.002, 0.0, 0.0};
    plant_ground_foot(g, 1.0, 0.0, &pulled, 0.3, &f);
    CHECK_NEAR(f.fx, -1e6 * 0.05, 1e-6, "mu = 0: Fx = -k_x dx");
    plant_ground_foot(g, 1.0, 0.5, &pulled, 0.3, &f);
    CHECK_NEAR(f.fx, -0.5 * f.fz, 1e-9, "sliding: Fx = -mu Fz");
    CHECK_NEAR(f.stick_fx, -1e6 * 0.05, 1e-6, "the force were it to stick");
    CHECK(f.anchor_v > 0.0, "the anchor slides toward the foot: %g m/s", f.anchor_v);
    CHECK(f.friction_loss_rate > 0.0, "sliding dissipates: %g W", f.friction_loss_rate);
    CHECK_NEAR(f.friction_loss_rate, -f.fx * f.anchor_v, 1e-9, "friction power = -Fx da/dt");

    /* Inside the cone the Coulomb anchor sticks. */
    plant_foot near = {0.3001, -0.002, 0.0, 0.0};
    plant_ground_foot(g, 1.0, 0.5, &near, 0.3, &f);
    CHECK_NEAR(f.fx, -1e6 * 1e-4, 1e-6, "inside the cone: sticks");
    CHECK_NEAR(f.anchor_v, 0.0, 0.0, "inside the cone: the anchor stays");

    plant_foot leaving = {0.3, -0.001, 0.0, 10.0};
    plant_ground_foot(g, 1.0, 0.0, &leaving, 0.3, &f);
    CHECK_NEAR(f.fz, 0.0, 0.0, "the ground never pulls");

    CHECK_NEAR(plant_ground_liftoff_elastic(g, 1.0, 0.31, 0.3), 0.5 * 1e6 * 0.01 * 0.01, 1e-9,
               "lift-off takes the horizontal spring's energy");
}

static void test_change(void)
{
    horse_config c = config();
    c.ground.change_time = 1.0;
    c.ground.k_after = 0.25e6;
    int in[LIMB_COUNT] = {1, 0, 0, 0}, air[LIMB_COUNT] = {0, 0, 0, 0};
    int stage = 0;
    double k = 1.0;
    CHECK(plant_ground_change(&c.ground, 0.5, air, &stage, &k) == 0 && stage == 0, "not yet due");
    CHECK(plant_ground_change(&c.ground, 1.0, in, &stage, &k) == PLANT_CHANGE_DUE && stage == 1 && k == 1.0,
          "due, but a foot is down: stage %d", stage);
    CHECK(plant_ground_change(&c.ground, 1.1, air, &stage, &k) == PLANT_CHANGE_MADE && stage == 2,
          "made in the air: stage %d", stage);
    CHECK_NEAR(k, 0.25, 1e-15, "k_after / k_z");
    CHECK_NEAR(plant_ground_k_scale(&c.ground, 2), 0.25, 1e-15, "k_scale of stage 2");
    CHECK_NEAR(plant_ground_k_scale(&c.ground, 1), 1.0, 0.0, "k_scale before the change");
}

static void test_efforts(void)
{
    horse_config c = config();
    c.sim.drive = DRIVE_HOLD;
    horse_sensors in;
    memset(&in, 0, sizeof in);
    for (int i = 0; i < LIMB_COUNT; i++)
        in.leg_length[i] = 0.5 * (c.body.leg_min_length + c.body.leg_max_length);
    plant_hold hold;
    plant_hold_capture(&in, &hold);
    in.leg_length[LIMB_FORE2] = c.body.leg_max_length + 0.001;
    in.limb_angle[LIMB_HIND1] = hold.angle[LIMB_HIND1] + 0.01;
    in.contact[LIMB_HIND2] = 1;
    plant_foot feet[LIMB_COUNT] = {{0}};
    feet[LIMB_HIND2] = (plant_foot){1.0, -0.002, 0.0, 0.0};
    double anchor[LIMB_COUNT] = {0, 1.0, 0, 0};
    horse_control_state ctrl;
    memset(&ctrl, 0, sizeof ctrl);
    plant_efforts e;
    plant_efforts_at(&c, &ctrl, &hold, &in, 1.0, 0.0, anchor, feet, &e);
    CHECK_NEAR(e.stop_force[LIMB_FORE2], -c.body.stop_stiffness * 0.001, 1e-6, "the stop pushes back");
    CHECK_NEAR(e.stop_force[LIMB_FORE1], 0.0, 0.0, "no stop inside the range");
    CHECK_NEAR(e.cmd.hip_torque[LIMB_HIND1], -2e4 * 0.01, 1e-9, "the hold servo");
    CHECK_NEAR(e.foot_fz[LIMB_HIND2], 1e6 * 0.002, 1e-9, "the foot in contact");
    CHECK_NEAR(e.foot_fz[LIMB_HIND1], 0.0, 0.0, "no force on a foot in the air");
    CHECK_NEAR(e.elastic, 0.5 * c.body.stop_stiffness * 1e-6 + 0.5 * 1e6 * 4e-6, 1e-9, "elastic energy");
}

static double flat_height(const void *engine, int segment, double x, double z)
{
    (void)segment;
    (void)x;
    return *(const double *)engine + z;
}

static void test_fell(void)
{
    horse_config c = config();
    double angle[LIMB_COUNT] = {0.1, -0.1, 0.2, 0.3};
    char why[160] = "";
    double high = 1.0, low = 0.1;
    CHECK(!plant_fell(&c, 1, flat_height, &high, 0.1, angle, why, sizeof why), "standing: %s", why);
    CHECK(plant_fell(&c, 1, flat_height, &low, 0.1, angle, why, sizeof why) && strstr(why, "touched"),
          "trunk in the ground: %s", why);
    CHECK(plant_fell(&c, 1, flat_height, &high, 1.3, angle, why, sizeof why) && strstr(why, "pitch"),
          "pitched over: %s", why);
    angle[LIMB_FORE2] = 2.5;
    CHECK(plant_fell(&c, 1, flat_height, &high, 0.1, angle, why, sizeof why) && strstr(why, "spun"),
          "spun leg: %s", why);
    CHECK(plant_fell(&c, 0, flat_height, &high, 0.1, angle, why, sizeof why) && strstr(why, "finite"),
          "not finite: %s", why);
    c.ground.enabled = 0;
    CHECK(!plant_fell(&c, 1, flat_height, &low, 0.1, angle, why, sizeof why), "no ground: no fall");
}

static void test_book(void)
{
    plant_efforts e;
    memset(&e, 0, sizeof e);
    horse_sensors in;
    memset(&in, 0, sizeof in);
    e.cmd.hip_torque[LIMB_HIND1] = 100;
    in.limb_rate[LIMB_HIND1] = 2;
    e.cmd.back_torque = -50;
    in.back_rate = 1;
    e.ground_loss_rate = 30;
    plant_book rate, book;
    memset(&book, 0, sizeof book);
    plant_book_rates(0.5, &e, &in, &rate);
    plant_book_add(&book, &rate);
    plant_book_add(&book, &rate);
    CHECK_NEAR(book.hip[LIMB_HIND1], 200, 1e-12, "hip work = torque rate t");
    CHECK_NEAR(book.back, -50, 1e-12, "back work");
    CHECK_NEAR(book.ground_loss, 30, 1e-12, "ground loss");
    horse_sample o;
    memset(&o, 0, sizeof o);
    /* 150 J of work, 30 + 5 J dissipated, 10 J injected: mechanical energy
     * up by 125 J closes the balance. */
    plant_book_sample(&book, 5.0, 10.0, 600.0, 400.0, 25.0, 900.0, &o);
    CHECK_NEAR(o.work_actuators, 150, 1e-12, "work of every actuator");
    CHECK_NEAR(o.dissipated_ground, 35, 1e-12, "ground loss plus lift-off energy");
    CHECK_NEAR(o.energy_balance, 0.0, 1e-12, "balance");
}

int main(void)
{
    test_ground();
    test_change();
    test_efforts();
    test_fell();
    test_book();
    return check_summary();
}
