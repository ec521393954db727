/* MuJoCo against Simbody (model/horse_mujoco.h, docs/mujoco.md): the same
 * horse_config built by two engines must have the same mass properties,
 * the same response to a known torque, and gallop the same way.
 *
 * usage: test_mujoco GAIT.ini   (CMake passes experiments/gaits/gallop-5.2.ini) */
#include "check.h"
#include "gait_file.h"
#include "horse.h"
#include "horse_mujoco.h"
#include "strides.h"

#include <stdlib.h>
#include <string.h>

/* A run's samples, kept for comparison. */
#define TRACE_MAX 4096
typedef struct trace {
    int n;
    horse_sample s[TRACE_MAX];
} trace;

static int keep(const horse_sample *s, void *user)
{
    trace *tr = user;
    if (tr->n < TRACE_MAX)
        tr->s[tr->n++] = *s;
    return 0;
}

static int run_simbody(const horse_config *c, double t_end, trace *tr, horse_result *r)
{
    char err[512];
    horse_sim *h = horse_sim_create(c, err, sizeof err);
    CHECK(h != NULL, "Simbody: %s", err);
    if (!h)
        return -1;
    tr->n = 0;
    int st = horse_sim_run(h, t_end, keep, NULL, tr, r);
    horse_sim_destroy(h);
    return st;
}

/* locate > 0: changes located to within it (s), 0: at step boundaries. */
static int run_mujoco(const horse_config *c, double locate, double t_end, trace *tr, horse_result *r)
{
    char err[512];
    horse_mj *h = horse_mj_create(c, err, sizeof err);
    CHECK(h != NULL, "MuJoCo: %s", err);
    if (!h)
        return -1;
    horse_mj_locate_events(h, locate);
    tr->n = 0;
    int st = horse_mj_run(h, t_end, keep, NULL, tr, r);
    horse_mj_destroy(h);
    return st;
}

/* Largest difference of centre of mass x, z (m) and pitch (rad) at the
 * common sample times (both traces sampled at the same multiples of the
 * output interval, which is a multiple of the MuJoCo step). */
typedef struct deviation {
    double x, z, pitch;
    int samples;
} deviation;

static deviation compare(const trace *a, const trace *b)
{
    deviation d = {0, 0, 0, 0};
    int n = a->n < b->n ? a->n : b->n;
    for (int k = 0; k < n; k++) {
        const horse_sample *p = &a->s[k], *q = &b->s[k];
        if (fabs(p->t - q->t) > 1e-9) {
            CHECK(0, "sample %d at %.9f s against %.9f s", k, p->t, q->t);
            break;
        }
        d.x = fmax(d.x, fabs(p->com_x - q->com_x));
        d.z = fmax(d.z, fabs(p->com_z - q->com_z));
        d.pitch = fmax(d.pitch, fabs(p->pitch - q->pitch));
        d.samples++;
    }
    return d;
}

/* ---------------------------------------------------------------- mass */

static void mass_properties(const horse_config *c, const char *what)
{
    char err[512];
    horse_sim *s = horse_sim_create(c, err, sizeof err);
    horse_mj *m = horse_mj_create(c, err, sizeof err);
    CHECK(s && m, "%s: %s", what, err);
    if (s && m) {
        horse_mass_report a, b;
        horse_sim_mass_report(s, &a);
        horse_mj_mass_report(m, &b);
        printf("%s: mass %.15g / %.15g kg, com (%.15g, %.15g) / (%.15g, %.15g) m, "
               "pitch inertia %.15g / %.15g kg m^2 (Simbody / MuJoCo)\n",
               what, a.total_mass, b.total_mass, a.com_x, a.com_z, b.com_x, b.com_z, a.pitch_inertia,
               b.pitch_inertia);
        /* Round-off: both sum the same 13 segments in double precision. */
        CHECK_NEAR(b.total_mass, a.total_mass, 1e-12 * a.total_mass, "total mass (kg)");
        CHECK_NEAR(b.com_x, a.com_x, 1e-12, "centre of mass x from the back pin (m)");
        CHECK_NEAR(b.com_z, a.com_z, 1e-12, "centre of mass z from the back pin (m)");
        CHECK_NEAR(b.pitch_inertia, a.pitch_inertia, 1e-12 * a.pitch_inertia,
                   "pitch inertia about the centre of mass (kg m^2)");
    }
    horse_sim_destroy(s);
    horse_mj_destroy(m);
}

/* ---------------------------------------------------------- known torque */

/* Hanging still in the air, no ground, gravity on, the hind1 clock firing
 * at t = 0: the only effort is hind1's eq. 2 hip torque, clipped to
 * -hip_torque_limit (every other joint starts at its servo target at rest).
 * Both engines integrate the same ODE over 2 ms, each far more accurately
 * than the models could differ (Simbody at relative accuracy 1e-12, MuJoCo
 * RK4 at 10 us: local error ~ (10 us / 1 ms)^5), so the trajectories and
 * the accelerations estimated from them must agree to ~1e-9: any
 * difference in masses, geometry, joint axes, signs or force application
 * would show at O(1). */
static void known_torque(const horse_config *base)
{
    horse_config c = *base;
    c.ground.enabled = 0;
    c.start.vx = 0.0;
    c.start.vz = 0.0;
    c.start.first_retract_time = 0.0;
    c.sim.output_interval = 1e-4;
    c.sim.accuracy = 1e-12;
    c.sim.fixed_step = 1e-5;
    static trace a, b;
    horse_result ra, rb;
    double T = 2e-3;
    CHECK(run_simbody(&c, T, &a, &ra) == HORSE_COMPLETED, "Simbody: %s", ra.reason);
    CHECK(run_mujoco(&c, 0.0, T, &b, &rb) == HORSE_COMPLETED, "MuJoCo: %s", rb.reason);
    CHECK(a.n == b.n && a.n == 21, "%d and %d samples", a.n, b.n);
    if (a.n != b.n || a.n < 2)
        return;
    double limit = c.control.hip_torque_limit;
    CHECK_NEAR(a.s[0].hip_torque[LIMB_HIND1], -limit, 1e-9, "Simbody hind1 torque at t = 0 (N m)");
    CHECK_NEAR(b.s[0].hip_torque[LIMB_HIND1], -limit, 1e-9, "MuJoCo hind1 torque at t = 0 (N m)");

    /* Accelerations from the first sample: angle(t1) = angle(0) + a t1^2 / 2
     * + O(t1^3) from rest; the same estimate for both engines, so only the
     * round-off of the positions (~1e-16), amplified by 2 / t1^2 = 2e8,
     * separates them: 1e-8 relative (absolute below 1). */
    const horse_sample *a0 = &a.s[0], *a1 = &a.s[1], *b0 = &b.s[0], *b1 = &b.s[1];
    double t1 = a1->t, w = 2.0 / (t1 * t1);
    struct {
        const char *name;
        double sa, sb;
    } acc[] = {
        {"pitch (rad/s^2)", w * (a1->pitch - a0->pitch), w * (b1->pitch - b0->pitch)},
        {"back (rad/s^2)", w * (a1->back_angle - a0->back_angle), w * (b1->back_angle - b0->back_angle)},
        {"neck (rad/s^2)", w * (a1->neck_angle - a0->neck_angle), w * (b1->neck_angle - b0->neck_angle)},
        {"hind1 angle (rad/s^2)", w * (a1->angle[0] - a0->angle[0]), w * (b1->angle[0] - b0->angle[0])},
        {"hind2 angle (rad/s^2)", w * (a1->angle[1] - a0->angle[1]), w * (b1->angle[1] - b0->angle[1])},
        {"fore1 angle (rad/s^2)", w * (a1->angle[2] - a0->angle[2]), w * (b1->angle[2] - b0->angle[2])},
        {"hind1 length (m/s^2)", w * (a1->length[0] - a0->length[0]), w * (b1->length[0] - b0->length[0])},
        {"com z (m/s^2)", (a1->com_vz - a0->com_vz) / t1, (b1->com_vz - b0->com_vz) / t1},
        {"com x (m/s^2)", (a1->com_vx - a0->com_vx) / t1, (b1->com_vx - b0->com_vx) / t1},
    };
    double worst = 0.0;
    for (size_t k = 0; k < sizeof acc / sizeof acc[0]; k++) {
        double scale = fmax(1.0, fabs(acc[k].sa));
        double rel = fabs(acc[k].sa - acc[k].sb) / scale;
        worst = fmax(worst, rel);
        printf("  initial acceleration %-22s Simbody %+.12e  MuJoCo %+.12e  (rel. diff %.1e)\n", acc[k].name,
               acc[k].sa, acc[k].sb, rel);
        CHECK(rel < 1e-8, "initial acceleration of %s: %.12g vs %.12g", acc[k].name, acc[k].sa, acc[k].sb);
    }
    CHECK_NEAR(acc[7].sa, -c.body.gravity, 1e-9, "centre of mass falls at g (Simbody)");
    CHECK_NEAR(acc[7].sb, -c.body.gravity, 1e-9, "centre of mass falls at g (MuJoCo)");
    /* The whole 2 ms: pitch has turned by ~1e-3 rad, compared to 1e-12. */
    deviation d = compare(&a, &b);
    const horse_sample *ae = &a.s[a.n - 1], *be = &b.s[b.n - 1];
    printf("known torque: over 2 ms pitch %.6e rad, max differences com x %.1e m, z %.1e m, "
           "pitch %.1e rad; hind1 angle %.12f / %.12f rad; worst acceleration rel. diff %.1e\n",
           ae->pitch, d.x, d.z, d.pitch, ae->angle[0], be->angle[0], worst);
    CHECK(d.x < 1e-12 && d.z < 1e-12 && d.pitch < 1e-12, "trajectories differ: %.3g m, %.3g m, %.3g rad", d.x,
          d.z, d.pitch);
    CHECK(fabs(ae->angle[0] - be->angle[0]) < 1e-12, "hind1 angle after 2 ms differs by %.3g rad",
          fabs(ae->angle[0] - be->angle[0]));
}

/* -------------------------------------------------------------- gallop */

/* Integration error of MuJoCo's RK4 alone on smooth dynamics: the horse
 * spinning in the air with every joint held by the stiff DRIVE_HOLD servos
 * (no ground, no events, legs off their stops), against Simbody at 1e-10. */
static double smooth_error(const horse_config *base, double step)
{
    horse_config c = *base;
    c.ground.enabled = 0;
    c.sim.drive = DRIVE_HOLD;
    c.control.leg_long_length = c.control.leg_short_length = 0.6;
    c.start.pitch_rate = 3.0;
    c.start.vz = 2.0;
    c.sim.output_interval = 2e-3;
    c.sim.accuracy = 1e-10;
    c.sim.fixed_step = step;
    static trace a, b;
    horse_result r;
    run_simbody(&c, 1.0, &a, &r);
    run_mujoco(&c, 0.0, 1.0, &b, &r);
    deviation d = compare(&a, &b);
    return fmax(fmax(d.x, d.z), d.pitch);
}

/* The first strides of the gallop: MuJoCo at the given step, changes at
 * step boundaries (locate 0) or located, against the Simbody reference. */
static deviation gallop(const horse_config *c, double step, double locate, const trace *ref, double T)
{
    horse_config m = *c;
    m.sim.fixed_step = step;
    static trace b;
    horse_result r;
    int st = run_mujoco(&m, locate, T, &b, &r);
    CHECK(st == HORSE_COMPLETED, "MuJoCo gallop at %.2g ms ended %s at %.3f s: %s", 1e3 * step,
          horse_status_name(st), r.t_end, r.reason);
    return compare(ref, &b);
}

static double worst(deviation d) { return fmax(fmax(d.x, d.z), d.pitch); }

static void gallop_agreement(const horse_config *base)
{
    horse_config c = *base;
    c.sim.output_interval = 2e-3;   /* a multiple of every MuJoCo step used here */
    const double T = 3.0;           /* 6.7 strides of 0.447 s */
    static trace ref, fast;
    horse_result r;
    /* Reference: Simbody converged (accuracy 1e-8, events located to 10 us). */
    c.sim.accuracy = 1e-8;
    int st = run_simbody(&c, T, &ref, &r);
    CHECK(st == HORSE_COMPLETED, "Simbody reference ended %s: %s", horse_status_name(st), r.reason);
    /* The default Simbody run (accuracy 1e-3), for scale. */
    c.sim.accuracy = base->sim.accuracy;
    run_simbody(&c, T, &fast, &r);
    deviation dd = compare(&ref, &fast);
    printf("gallop over %.1f s: Simbody at accuracy %g vs 1e-8: com x %.2e m, z %.2e m, pitch %.2e rad\n", T,
           base->sim.accuracy, dd.x, dd.z, dd.pitch);

    double steps[3] = {0.4e-3, 0.2e-3, 0.1e-3};
    deviation bnd[3], loc[3];
    double smooth[3];
    for (int k = 0; k < 3; k++) {
        bnd[k] = gallop(&c, steps[k], 0.0, &ref, T);
        loc[k] = gallop(&c, steps[k], c.sim.event_window, &ref, T);
        smooth[k] = smooth_error(base, steps[k]);
        printf("gallop over %.1f s: MuJoCo RK4 at %.1f ms vs Simbody 1e-8 (%d samples):\n"
               "  changes at step boundaries: com x %.2e m, z %.2e m, pitch %.2e rad\n"
               "  changes located to %.0e s:  com x %.2e m, z %.2e m, pitch %.2e rad\n"
               "  smooth flight, no events:   %.2e\n",
               T, 1e3 * steps[k], bnd[k].samples, bnd[k].x, bnd[k].z, bnd[k].pitch, c.sim.event_window,
               loc[k].x, loc[k].z, loc[k].pitch, smooth[k]);
    }
    /* Tolerance, from the two error sources measured above (gallop-5.0 ...
     * 6.0 of the gait table, 3 s = 6.7 strides):
     * - Integration error of RK4 at 0.4 ms. On smooth flight (no events)
     *   it is ~6e-11 and falls ~30x for a halved step: classic fourth
     *   order. In the gallop, with every change located, MuJoCo stays
     *   within 1e-4 to 1e-3 of the reference (m and rad), about the
     *   deviation of Simbody's own default run (accuracy 1e-3): what the
     *   non-smooth forces (one-sided ground and stops, the torque clip)
     *   leave inside a step.
     * - Event-timing quantisation. At step boundaries a touchdown,
     *   lift-off or controller switch takes effect at the end of the step
     *   in which it happens, up to 0.4 ms late (0.2 ms on average), ~12
     *   changes a stride; a late touchdown lets the foot sink up to
     *   v h = 0.6 mm (1.5 m/s) before its spring acts. This term is first
     *   order in the step and dominates: 10-50x the located deviation,
     *   measured 6e-3 to 1.7e-2 (m or rad) at 0.4 ms over the four gaits,
     *   2e-3 to 4.5e-3 at 0.1 ms.
     * So at 0.4 ms the tolerance is 3e-2 m (and rad): the largest
     * quantisation deviation measured, 1.7e-2, with a margin for other
     * gaits; the located run must be well inside the step-boundary one
     * (the quantisation is the cause), and the deviation must shrink at
     * 0.1 ms (first order; not exactly 4x, because a late touchdown can
     * make the hoof bounce, docs/mujoco.md). */
    CHECK(bnd[0].x < 3e-2 && bnd[0].z < 3e-2 && bnd[0].pitch < 3e-2,
          "MuJoCo 0.4 ms vs Simbody: com x %.3g m, z %.3g m, pitch %.3g rad", bnd[0].x, bnd[0].z, bnd[0].pitch);
    CHECK(worst(loc[0]) < 3e-3, "located changes at 0.4 ms: %.3g from the reference", worst(loc[0]));
    CHECK(worst(loc[0]) < 0.3 * worst(bnd[0]), "located changes (%.3g) not well below step boundaries (%.3g)",
          worst(loc[0]), worst(bnd[0]));
    CHECK(worst(bnd[2]) < 0.75 * worst(bnd[0]), "the deviation does not fall with the step: %.3g -> %.3g",
          worst(bnd[0]), worst(bnd[2]));
    CHECK(smooth[0] < 1e-4, "RK4 at 0.4 ms on smooth flight: %.3g", smooth[0]);
}

/* A full given state ([state], horse_config.state_given) mid-gallop, feet
 * in the ground: both engines start from it; the first sample (positions,
 * ground forces, efforts) agrees to round-off. */
static void given_state(const horse_config *base)
{
    horse_config c = *base;
    char err[512];
    horse_sim *h = horse_sim_create(&c, err, sizeof err);
    CHECK(h != NULL, "%s", err);
    if (!h)
        return;
    horse_state s0, s1;
    horse_result r;
    horse_sim_initial_state(h, &s0);
    horse_sim_advance(h, &s0, 1.0, HORSE_UNTIL_TIME, &s1, NULL, NULL, &r);
    horse_sim_destroy(h);
    int in = 0;
    for (int i = 0; i < LIMB_COUNT; i++)
        in += s1.contact[i];
    c.state_given = 1;
    c.state = s1;
    c.sim.output_interval = 2e-3;
    static trace a, b;
    run_simbody(&c, 0.02, &a, &r);
    run_mujoco(&c, 0.0, 0.02, &b, &r);
    CHECK(a.n > 0 && b.n > 0, "no samples");
    if (a.n == 0 || b.n == 0)
        return;
    const horse_sample *p = &a.s[0], *q = &b.s[0];
    double df = 0, dt = 0;
    for (int i = 0; i < LIMB_COUNT; i++) {
        df = fmax(df, fmax(fabs(p->fx[i] - q->fx[i]), fabs(p->fz[i] - q->fz[i])));
        dt = fmax(dt, fmax(fabs(p->hip_torque[i] - q->hip_torque[i]), fabs(p->leg_force[i] - q->leg_force[i])));
    }
    printf("given state (t = 1 s of the gallop, %d feet in the ground): first sample com (%.12f, %.12f) / "
           "(%.12f, %.12f) m, ground forces within %.1e N, efforts within %.1e\n",
           in, p->com_x, p->com_z, q->com_x, q->com_z, df, dt);
    CHECK(in > 0, "the state at 1 s has no foot in the ground");
    CHECK_NEAR(q->com_x, p->com_x, 1e-12, "given state: centre of mass x (m)");
    CHECK_NEAR(q->com_z, p->com_z, 1e-12, "given state: centre of mass z (m)");
    CHECK_NEAR(q->com_vx, p->com_vx, 1e-12, "given state: centre of mass vx (m/s)");
    CHECK(df < 1e-6 && dt < 1e-6, "given state: ground forces differ by %.3g N, efforts by %.3g", df, dt);
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: test_mujoco GAIT.ini\n");
        return 2;
    }
    horse_config c;
    char err[1024];
    if (gait_file_read(argv[1], &c, err, sizeof err) != GAIT_OK) {
        fprintf(stderr, "test_mujoco: %s\n", err);
        return 2;
    }
    mass_properties(&c, "gallop start pose");
    horse_config straight;
    horse_default_config(&straight);
    for (int i = 0; i < LIMB_COUNT; i++)
        straight.gait.aerial_angle[i] = 0.0;
    straight.control.back_target = straight.control.neck_target = 0.0;
    straight.control.leg_short_length = straight.control.leg_long_length = 0.70;
    mass_properties(&straight, "legs straight");
    known_torque(&c);
    given_state(&c);
    gallop_agreement(&c);
    return check_summary();
}
