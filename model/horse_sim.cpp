// The horse on Simbody: bodies and joints, controller coupling, events,
// integrators and the energy book's integrals. The forces of the ground,
// the stops and the hold servos, the fall test and the energy book's sums
// are the engine-neutral plant (model/plant.h), which the MuJoCo peer
// shares. The only C++ of the project; everything outside model/ sees
// horse.h alone.
//
// Simbody works in x-y with y up; the C interface reports x-z with z up.
// Compile with -UNDEBUG (Debian's Simbody is built without NDEBUG).
#include <Simbody.h>

#include "horse.h"
#include "plant.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

using namespace SimTK;

namespace {

// Discrete state kept in the Simbody State, so a State is a full snapshot.
struct Discrete {
    horse_control_state ctrl;
    int contact[LIMB_COUNT];       // foot in the ground
    double anchor_x[LIMB_COUNT];   // m, where the foot touched down
    double td_vx[LIMB_COUNT], td_vz[LIMB_COUNT];  // m/s, foot velocity at its latest touchdown
    // m, the path the anchor has slid this stance up to its latest stick-slip change
    // (slid_done), the net slip there (slip_mark), and the net slip and path of the
    // latest completed stance. Within one slide the anchor never turns (it would
    // have to pass through the friction cone, a SlipEvent), so the path is the sum
    // of the net slips between the events: exact, and no extra integrated state.
    double slid_done[LIMB_COUNT], slip_mark[LIMB_COUNT];
    double lo_slip[LIMB_COUNT], lo_slid[LIMB_COUNT];
    double k_scale;                // ground stiffness / nominal
    int ground_stage;              // 0 waiting for change_time, 1 waiting for an aerial phase, 2 changed
    double lost_elastic;           // J, horizontal spring energy released at lift-off
    double injected;               // J, energy the push or step down of the change added
    long events;
};

// Indices of the energy integrals kept as auxiliary continuous states z.
enum {
    Z_HIP = 0,                     // + limb: work of each hip/shoulder torque
    Z_LEG = Z_HIP + LIMB_COUNT,    // + limb: work of each leg force
    Z_BACK = Z_LEG + LIMB_COUNT,
    Z_NECK,
    Z_GROUND_LOSS,                 // energy dissipated by the ground dampers
    Z_STOP_LOSS,                   // energy dissipated by the slider stops
    Z_SLIP,                        // + limb: m, anchor displacement since touchdown (mu > 0)
    Z_FRICTION_LOSS = Z_SLIP + LIMB_COUNT,  // energy dissipated by the sliding anchors
    Z_COUNT
};

// Everything the joints and feet receive at one state (model/plant.h).
using Efforts = plant_efforts;

// The State's q, u and z as plain arrays (Simbody keeps them contiguous);
// element access through Vector goes through a non-inline helper per call.
const double *raw(const Vector &v) { return v.size() ? &v[0] : nullptr; }

} // namespace

struct horse_sim {
    horse_config cfg;
    MultibodySystem system;
    SimbodyMatterSubsystem matter{system};
    GeneralForceSubsystem forces{system};
    std::unique_ptr<MobilizedBody::Planar> body;
    std::unique_ptr<MobilizedBody::Pin> rump, head;
    std::unique_ptr<MobilizedBody::Pin> hip[LIMB_COUNT];
    std::unique_ptr<MobilizedBody::Slider> leg[LIMB_COUNT];
    mutable DiscreteVariableIndex disc_ix;
    mutable ZIndex z0;
    plant_hold hold;               // DRIVE_HOLD targets
    // Positions of each joint's coordinate in the State's q and u (fixed
    // after realizeModel); reading them directly avoids Simbody's lookups.
    int qi_hip[LIMB_COUNT], qi_leg[LIMB_COUNT], qi_back, qi_neck;
    int ui_hip[LIMB_COUNT], ui_leg[LIMB_COUNT], ui_back, ui_neck;
    int qi_body, ui_body;          // first of the Planar's (pitch, x, z)
    MobilizedBodyIndex foot_body[LIMB_COUNT];  // the lower legs: their origin is the foot
    // Every body's weight, applied by HorseForce (Simbody's Force::Gravity
    // pays a cache check per evaluation that costs more than the force).
    struct Weight {
        const MobilizedBody *mb;
        Vec3 com;                  // m, centre of mass in the body frame
        double force;              // N, m g
    };
    std::vector<Weight> weights;
    State initial;

    // Run-time hooks, valid during horse_sim_run and horse_sim_advance only.
    horse_event_fn on_event = nullptr;
    void *user = nullptr;
    horse_change_fn on_change = nullptr;   // horse_sim_set_change_hook: kept between runs
    void *change_user = nullptr;
    // horse_sim_advance only: report every controller/ground event, and
    // stop at the next hind1 touchdown (hit_hind1 records that it came).
    bool report_all = false;
    bool stop_at_hind1 = false;
    mutable bool hit_hind1 = false;

    const Discrete &disc(const State &s) const
    {
        // static_cast: the type is ours; Simbody's downcast pays a dynamic_cast per call.
        return static_cast<const Value<Discrete> &>(forces.getDiscreteVariable(s, disc_ix)).get();
    }
    Discrete &upd_disc(State &s) const
    {
        return static_cast<Value<Discrete> &>(forces.updDiscreteVariable(s, disc_ix)).upd();
    }

    Vec3 foot(const State &s, int i) const { return leg[i]->getBodyOriginLocation(s); }
    Vec3 foot_velocity(const State &s, int i) const { return leg[i]->getBodyOriginVelocity(s); }

    void sensors(const State &s, horse_sensors *in) const
    {
        const Discrete &d = disc(s);
        const double *q = raw(s.getQ()), *u = raw(s.getU());
        in->t = s.getTime();
        for (int i = 0; i < LIMB_COUNT; i++) {
            in->contact[i] = d.contact[i];
            in->limb_angle[i] = q[qi_hip[i]];
            in->limb_rate[i] = u[ui_hip[i]];
            in->leg_length[i] = q[qi_leg[i]];
            in->leg_rate[i] = u[ui_leg[i]];
        }
        in->back_angle = q[qi_back];
        in->back_rate = u[ui_back];
        in->neck_angle = q[qi_neck];
        in->neck_rate = u[ui_neck];
    }

    // Efforts at a state realized to Velocity (the ground, stops and drive of
    // model/plant.h, with the Coulomb anchors of ground.mu), and the sensors
    // they were made from.
    void efforts(const State &s, Efforts *e, horse_sensors *in) const
    {
        sensors(s, in);
        const Discrete &d = disc(s);
        plant_foot feet[LIMB_COUNT] = {};
        double anchor_x[LIMB_COUNT] = {};
        for (int i = 0; i < LIMB_COUNT; i++) {
            if (!cfg.ground.enabled || !d.contact[i])
                continue;
            Vec3 p = foot(s, i), v = foot_velocity(s, i);
            feet[i] = plant_foot{p[0], p[1], v[0], v[1]};
            anchor_x[i] = anchor(s, d, i);
        }
        plant_efforts_at(&cfg, &d.ctrl, &hold, in, d.k_scale, cfg.ground.mu, anchor_x, feet, e);
    }
    void efforts(const State &s, Efforts *e) const
    {
        horse_sensors in;
        efforts(s, e, &in);
    }

    // m, the net slip of the foot's anchor since its touchdown, and the path.
    double slip(const State &s, int i) const { return raw(forces.getZ(s))[z0 + Z_SLIP + i]; }
    double slid(const State &s, const Discrete &d, int i) const
    {
        return d.slid_done[i] + std::fabs(slip(s, i) - d.slip_mark[i]);
    }

    // m, where the foot's horizontal ground spring is anchored now.
    double anchor(const State &s, const Discrete &d, int i) const
    {
        return d.anchor_x[i] + raw(forces.getZ(s))[z0 + Z_SLIP + i];
    }



    // The controller's witnesses at a state. Simbody asks each ControlEvent
    // for one value in turn; the whole set is computed once for those
    // sensors and that discrete state.
    mutable horse_sensors memo_in;
    mutable horse_control_state memo_ctrl;
    mutable double memo_w[CONTROL_N_WITNESS];
    mutable bool memo_valid = false;
    double witness(const State &s, int w) const
    {
        horse_sensors in;
        std::memset(&in, 0, sizeof in);   // padding too: the memo compares bytes
        sensors(s, &in);
        const horse_control_state &c = disc(s).ctrl;
        if (!memo_valid || std::memcmp(&in, &memo_in, sizeof in) != 0 ||
            std::memcmp(&c, &memo_ctrl, sizeof c) != 0) {
            control_witnesses(&cfg.control, &cfg.gait, &c, &in, memo_w);
            memo_in = in;
            memo_ctrl = c;
            memo_valid = true;
        }
        return memo_w[w];
    }

    void settle(State &s, double t_event) const;

    // A controller, clock, slip or ground-change event: count it, let the
    // controller apply what is due (settle), and tell horse_sim_advance's caller.
    void discrete_event(State &s, bool settle_after) const
    {
        upd_disc(s).events++;
        if (settle_after)
            settle(s, s.getTime());
        if (report_all && on_event)
            on_event(HORSE_EV_DISCRETE, -1, s.getTime(), user);
    }
    void disturb(State &s, Discrete &d, const horse_ground_change &c) const;
    void fire_callbacks(const Discrete &before, const Discrete &after, double t) const;
};

namespace {

// All forces of the horse, gravity too, plus the power integrals.
class HorseForce : public Force::Custom::Implementation {
public:
    explicit HorseForce(const horse_sim *h) : h_(h) {}

    void realizeTopology(State &s) const override
    {
        Discrete d;
        std::memset(&d, 0, sizeof d);
        h_->disc_ix = h_->forces.allocateDiscreteVariable(s, Stage::Position, new Value<Discrete>(d));
        h_->z0 = h_->forces.allocateZ(s, Vector(Z_COUNT, 0.0));
    }

    void calcForce(const State &s, Vector_<SpatialVec> &bodyForces, Vector_<Vec3> &,
                   Vector &mobilityForces) const override
    {
        const horse_sim &h = *h_;
        Efforts e;
        horse_sensors in;
        h.efforts(s, &e, &in);
        plant_book rate;
        plant_book_rates(1.0, &e, &in, &rate);
        double *zdot = &h.forces.updZDot(s)[h.z0];
        // Mobility forces by the State's u index, foot forces on the lower
        // leg's origin (the foot): the same as applyOneMobilityForce and
        // applyForceToBodyPoint, without their per-call look-ups.
        double *mf = &mobilityForces[0];
        for (int i = 0; i < LIMB_COUNT; i++) {
            mf[h.ui_hip[i]] += e.cmd.hip_torque[i];
            mf[h.ui_leg[i]] += e.cmd.leg_force[i] + e.stop_force[i];
            if (e.foot_fx[i] != 0.0 || e.foot_fz[i] != 0.0)
                bodyForces[h.foot_body[i]][1] += Vec3(e.foot_fx[i], e.foot_fz[i], 0);
            zdot[Z_HIP + i] = rate.hip[i];
            zdot[Z_LEG + i] = rate.leg[i];
            zdot[Z_SLIP + i] = e.anchor_v[i];
        }
        for (const horse_sim::Weight &w : h.weights) {
            Vec3 r = w.mb->getBodyRotation(s) * w.com, f(0, -w.force, 0);
            bodyForces[w.mb->getMobilizedBodyIndex()] += SpatialVec(r % f, f);
        }
        mf[h.ui_back] += e.cmd.back_torque;
        mf[h.ui_neck] += e.cmd.neck_torque;
        zdot[Z_BACK] = rate.back;
        zdot[Z_NECK] = rate.neck;
        zdot[Z_GROUND_LOSS] = rate.ground_loss;
        zdot[Z_STOP_LOSS] = rate.stop_loss;
        zdot[Z_FRICTION_LOSS] = rate.friction_loss;
    }

    Real calcPotentialEnergy(const State &s) const override
    {
        Efforts e;
        h_->efforts(s, &e);
        return e.elastic;
    }

private:
    const horse_sim *h_;
};

const Real INACTIVE = CONTROL_INACTIVE;

// Touchdown (foot enters the ground) or lift-off (foot leaves it).
class ContactEvent : public TriggeredEventHandler {
public:
    ContactEvent(const horse_sim *h, int limb, bool touchdown)
        : TriggeredEventHandler(Stage::Position), h_(h), limb_(limb), touchdown_(touchdown)
    {
        getTriggerInfo().setTriggerOnRisingSignTransition(true);
        getTriggerInfo().setTriggerOnFallingSignTransition(false);
        getTriggerInfo().setRequiredLocalizationTimeWindow(h->cfg.sim.event_window);
    }
    Real getValue(const State &s) const override
    {
        if (!h_->cfg.ground.enabled)
            return INACTIVE;
        bool in = h_->disc(s).contact[limb_];
        if (touchdown_ == in)
            return INACTIVE;
        double z = h_->foot(s, limb_)[1];
        return touchdown_ ? -z : z;
    }
    void handleEvent(State &s, Real, bool &terminate) const override
    {
        h_->system.realize(s, Stage::Velocity);
        Discrete before = h_->disc(s);
        Discrete &d = h_->upd_disc(s);
        d.events++;
        if (touchdown_) {
            d.contact[limb_] = 1;
            d.anchor_x[limb_] = h_->foot(s, limb_)[0];
            h_->forces.updZ(s)[h_->z0 + Z_SLIP + limb_] = 0.0;
            d.slid_done[limb_] = d.slip_mark[limb_] = 0.0;
            Vec3 v = h_->foot_velocity(s, limb_);
            d.td_vx[limb_] = v[0];
            d.td_vz[limb_] = v[1];
        } else {
            d.lost_elastic += plant_ground_liftoff_elastic(&h_->cfg.ground, d.k_scale, h_->foot(s, limb_)[0],
                                                           h_->anchor(s, d, limb_));
            d.contact[limb_] = 0;
            d.lo_slip[limb_] = h_->slip(s, limb_);
            d.lo_slid[limb_] = h_->slid(s, d, limb_);
        }
        if (h_->on_event)
            h_->on_event(touchdown_ ? HORSE_EV_TOUCHDOWN : HORSE_EV_LIFTOFF, limb_, s.getTime(), h_->user);
        (void)before;
        h_->settle(s, s.getTime());
        if (touchdown_ && limb_ == LIMB_HIND1 && h_->stop_at_hind1) {
            h_->hit_hind1 = true;
            terminate = true;
        }
    }

private:
    const horse_sim *h_;
    int limb_;
    bool touchdown_;
};

// A controller transition came due.
class ControlEvent : public TriggeredEventHandler {
public:
    ControlEvent(const horse_sim *h, int witness)
        : TriggeredEventHandler(Stage::Velocity), h_(h), w_(witness)
    {
        getTriggerInfo().setTriggerOnRisingSignTransition(true);
        getTriggerInfo().setTriggerOnFallingSignTransition(false);
        getTriggerInfo().setRequiredLocalizationTimeWindow(h->cfg.sim.event_window);
    }
    Real getValue(const State &s) const override
    {
        if (h_->cfg.sim.drive != DRIVE_GALLOP)
            return INACTIVE;
        return h_->witness(s, w_);
    }
    void handleEvent(State &s, Real, bool &) const override
    {
        h_->discrete_event(s, true);
    }

private:
    const horse_sim *h_;
    int w_;
};

// A timed controller transition (a retraction clock, a lift-off debounce):
// its time is known ahead, so the integrator ends a step on it exactly and
// nothing has to be located.
class ClockEvent : public ScheduledEventHandler {
public:
    explicit ClockEvent(const horse_sim *h) : h_(h) {}
    Real getNextEventTime(const State &s, bool includeCurrentTime) const override
    {
        if (h_->cfg.sim.drive != DRIVE_GALLOP)
            return Infinity;
        double t = control_next_timer(&h_->cfg.control, &h_->disc(s).ctrl);
        double now = s.getTime();
        if (t < now || (t == now && includeCurrentTime))
            return now;
        return t == now ? Infinity : t;
    }
    void handleEvent(State &s, Real, bool &) const override
    {
        h_->discrete_event(s, true);
    }

private:
    const horse_sim *h_;
};

// Coulomb ground (ground.mu > 0): a foot's anchor starts or stops sliding,
// where sticking would need exactly mu Fz. The force law itself is continuous
// there (efforts()); the event only keeps a step from straddling the kink.
class SlipEvent : public TriggeredEventHandler {
public:
    SlipEvent(const horse_sim *h, int limb) : TriggeredEventHandler(Stage::Velocity), h_(h), limb_(limb)
    {
        getTriggerInfo().setTriggerOnRisingSignTransition(true);
        getTriggerInfo().setTriggerOnFallingSignTransition(true);
        getTriggerInfo().setRequiredLocalizationTimeWindow(h->cfg.sim.event_window);
    }
    Real getValue(const State &s) const override
    {
        if (!h_->disc(s).contact[limb_])
            return INACTIVE;
        Efforts e;
        h_->efforts(s, &e);
        return std::fabs(e.stick_fx[limb_]) - h_->cfg.ground.mu * e.foot_fz[limb_];
    }
    void handleEvent(State &s, Real, bool &) const override
    {
        Discrete &d = h_->upd_disc(s);
        d.slid_done[limb_] = h_->slid(s, d, limb_);
        d.slip_mark[limb_] = h_->slip(s, limb_);
        h_->discrete_event(s, false);
    }

private:
    const horse_sim *h_;
    int limb_;
};

// The scheduled change of ground stiffness (Fig. 7 disturbance).
class GroundChangeEvent : public TriggeredEventHandler {
public:
    explicit GroundChangeEvent(const horse_sim *h) : TriggeredEventHandler(Stage::Time), h_(h)
    {
        getTriggerInfo().setTriggerOnRisingSignTransition(true);
        getTriggerInfo().setTriggerOnFallingSignTransition(false);
        getTriggerInfo().setRequiredLocalizationTimeWindow(h->cfg.sim.event_window);
    }
    // Only while every foot is in the air: on the ground the change waits for
    // the next lift-off, which settle() handles, so that a run with a change
    // takes exactly the steps of the run without one until the change happens.
    Real getValue(const State &s) const override
    {
        const Discrete &d = h_->disc(s);
        if (h_->cfg.ground.change_time < 0 || d.ground_stage != 0)
            return INACTIVE;
        for (int i = 0; i < LIMB_COUNT; i++)
            if (d.contact[i])
                return INACTIVE;
        return s.getTime() - h_->cfg.ground.change_time;
    }
    void handleEvent(State &s, Real, bool &) const override
    {
        h_->discrete_event(s, true);
    }

private:
    const horse_sim *h_;
};

} // namespace

// The push and the step down of the change, with every foot in the air: the
// Planar root's x velocity and height carry every body with them, so no joint
// and no foot force changes; the energy they add goes to the book.
void horse_sim::disturb(State &s, Discrete &d, const horse_ground_change &c) const
{
    const double dv = c.push_vx, dz = c.step_down;
    if (dv == 0.0 && dz == 0.0)
        return;
    const double m = matter.calcSystemMass(s);
    const double vx = matter.calcSystemMassCenterVelocityInGround(s)[0];
    d.injected += m * (vx * dv + 0.5 * dv * dv) + m * cfg.body.gravity * dz;
    s.updU()[ui_body + 1] += dv;
    s.updQ()[qi_body + 2] += dz;
    system.realize(s, Stage::Velocity);
}

// After any event: let the controller apply its due transitions, and make a
// pending ground change (and its push or step) once every foot is out of the
// ground.
void horse_sim::settle(State &s, double t) const
{
    system.realize(s, Stage::Velocity);
    Discrete before = disc(s);
    Discrete &d = upd_disc(s);
    if (plant_ground_change(&cfg.ground, t, d.contact, &d.ground_stage, &d.k_scale) & PLANT_CHANGE_MADE) {
        horse_ground_change c = { cfg.ground.k_after, cfg.ground.push_vx, cfg.ground.step_down };
        if (on_change) {
            on_change(&c, change_user);
            horse_ground_params g = cfg.ground;
            g.k_after = c.k_after;
            d.k_scale = plant_ground_k_scale(&g, 2);
        }
        disturb(s, d, c);
    }
    if (cfg.sim.drive == DRIVE_GALLOP) {
        horse_sensors in;
        sensors(s, &in);
        control_update(&cfg.control, &cfg.gait, &d.ctrl, &in);
    }
    fire_callbacks(before, d, t);
}

void horse_sim::fire_callbacks(const Discrete &before, const Discrete &after, double t) const
{
    if (!on_event)
        return;
    for (int i = 0; i < LIMB_COUNT; i++) {
        if (after.ctrl.n_retract[i] != before.ctrl.n_retract[i])
            on_event(HORSE_EV_RETRACT, i, t, user);
        if (before.ctrl.phase[i] == PHASE_STANCE && after.ctrl.phase[i] != PHASE_STANCE)
            on_event(HORSE_EV_STANCE_END, i, t, user);
    }
}

namespace {

Body::Rigid rigid(double m, Vec3 com, double izz)
{
    // Planar motion uses Izz only; the other moments just keep the
    // inertia physical.
    Inertia central(izz, izz, izz);
    return Body::Rigid(MassProperties(m, com, central.shiftFromMassCenter(com, m)));
}

Vec3 xz(double x, double z) { return Vec3(x, z, 0); }

} // namespace

static void build(horse_sim *h)
{
    const horse_body_params &b = h->cfg.body;

    Body::Rigid body = rigid(b.body_mass, xz(b.body_com_x, b.body_com_z), b.body_inertia);
    Body::Rigid rump = rigid(b.rump_mass, xz(b.rump_com_x, b.rump_com_z), b.rump_inertia);
    Body::Rigid head = rigid(b.head_mass, xz(b.head_com_x, b.head_com_z), b.head_inertia);

    h->body.reset(new MobilizedBody::Planar(h->matter.Ground(), Transform(), body, Transform()));
    h->rump.reset(new MobilizedBody::Pin(*h->body, Transform(), rump, Transform()));
    h->head.reset(new MobilizedBody::Pin(*h->body, Transform(xz(b.neck_x, b.neck_z)), head, Transform()));
    // The slider moves along the leg: F and M frames turned so x points down the leg.
    Transform down(Rotation(-Pi / 2, ZAxis), Vec3(0));
    for (int i = 0; i < LIMB_COUNT; i++) {
        int fore = i >= LIMB_FORE1;
        Body::Rigid upper = rigid(b.upper_mass[fore], xz(0, -b.upper_com[fore]), b.upper_inertia[fore]);
        Body::Rigid lower = rigid(b.lower_mass[fore], xz(0, b.lower_com[fore]), b.lower_inertia[fore]);
        MobilizedBody &parent = fore ? (MobilizedBody &)*h->body : (MobilizedBody &)*h->rump;
        Vec3 pin = fore ? xz(b.shoulder_x, b.shoulder_z) : xz(b.hip_x, b.hip_z);
        h->hip[i].reset(new MobilizedBody::Pin(parent, Transform(pin), upper, Transform()));
        h->leg[i].reset(new MobilizedBody::Slider(*h->hip[i], down, lower, down));
    }

    const MobilizedBody *all[] = {h->body.get(), h->rump.get(), h->head.get(),
                                  h->hip[0].get(), h->hip[1].get(), h->hip[2].get(), h->hip[3].get(),
                                  h->leg[0].get(), h->leg[1].get(), h->leg[2].get(), h->leg[3].get()};
    for (const MobilizedBody *mb : all) {
        const MassProperties &mp = mb->getDefaultMassProperties();
        h->weights.push_back({mb, mp.getMassCenter(), mp.getMass() * b.gravity});
    }
    Force::Custom(h->forces, new HorseForce(h));
    for (int i = 0; i < LIMB_COUNT; i++) {
        h->system.addEventHandler(new ContactEvent(h, i, true));
        h->system.addEventHandler(new ContactEvent(h, i, false));
    }
    for (int w = 0; w < CONTROL_N_WITNESS; w++)
        if (!control_is_timer(w))
            h->system.addEventHandler(new ControlEvent(h, w));
    h->system.addEventHandler(new ClockEvent(h));
    if (h->cfg.ground.mu > 0.0)
        for (int i = 0; i < LIMB_COUNT; i++)
            h->system.addEventHandler(new SlipEvent(h, i));
    h->system.addEventHandler(new GroundChangeEvent(h));
}

static void apply_state(const horse_sim *h, const horse_state &hs, State &s, bool update);

// Airborne start: joints at their targets, lowest foot at the clearance.
static void initial_state(horse_sim *h)
{
    const horse_config &c = h->cfg;
    State s = h->system.realizeTopology();
    h->system.realizeModel(s);
    for (int i = 0; i < LIMB_COUNT; i++) {
        h->qi_hip[i] = h->hip[i]->getFirstQIndex(s);
        h->ui_hip[i] = h->hip[i]->getFirstUIndex(s);
        h->qi_leg[i] = h->leg[i]->getFirstQIndex(s);
        h->ui_leg[i] = h->leg[i]->getFirstUIndex(s);
        h->foot_body[i] = h->leg[i]->getMobilizedBodyIndex();
    }
    h->qi_body = h->body->getFirstQIndex(s);
    h->ui_body = h->body->getFirstUIndex(s);
    h->qi_back = h->rump->getFirstQIndex(s);
    h->ui_back = h->rump->getFirstUIndex(s);
    h->qi_neck = h->head->getFirstQIndex(s);
    h->ui_neck = h->head->getFirstUIndex(s);
    h->body->setOneQ(s, 0, c.start.pitch);
    for (int i = 0; i < LIMB_COUNT; i++) {
        h->hip[i]->setOneQ(s, 0, c.gait.aerial_angle[i]);
        double len = i == LIMB_HIND1 ? c.control.leg_long_length : c.control.leg_short_length;
        h->leg[i]->setOneQ(s, 0, len);
    }
    h->rump->setOneQ(s, 0, c.control.back_target);
    h->head->setOneQ(s, 0, c.control.neck_target);
    h->system.realize(s, Stage::Position);
    double lowest = Infinity;
    for (int i = 0; i < LIMB_COUNT; i++)
        lowest = std::min(lowest, h->foot(s, i)[1]);
    h->body->setOneQ(s, 2, c.start.foot_clearance - lowest);
    double vx = c.start.vx < 0 ? c.gait.speed : c.start.vx;
    h->body->setOneU(s, 1, vx);
    h->body->setOneU(s, 2, c.start.vz);
    h->body->setOneU(s, 0, c.start.pitch_rate);
    h->system.realize(s, Stage::Velocity);

    horse_sensors pose;
    h->sensors(s, &pose);
    plant_hold_capture(&pose, &h->hold);

    Discrete &d = h->upd_disc(s);
    d.k_scale = 1.0;
    for (int i = 0; i < LIMB_COUNT; i++) {
        Vec3 p = h->foot(s, i);
        d.contact[i] = c.ground.enabled && p[1] < 0.0;
        d.anchor_x[i] = p[0];
    }
    control_init(&c.control, &d.ctrl, c.start.first_retract_time);
    if (c.sim.drive == DRIVE_GALLOP) {
        horse_sensors in;
        h->sensors(s, &in);
        control_update(&c.control, &c.gait, &d.ctrl, &in);
    }
    if (c.state_given) {
        // A full initial state from the gait file replaces the airborne start.
        horse_state given = c.state;
        given.t = 0.0;
        apply_state(h, given, s, true);
        h->sensors(s, &pose);
        plant_hold_capture(&pose, &h->hold);
    }
    h->initial = s;
}

// A given state's contact flags must agree with its feet: a foot in the
// ground without contact would never touch down, and the reverse would pull
// a foot in the air along its anchor.
static int check_given_state(const horse_sim *h, char *err, size_t errlen)
{
    const double tol = 1e-4;   // m, a foot at an event instant is within this of z = 0
    const State &s = h->initial;
    h->system.realize(s, Stage::Position);
    for (int i = 0; i < LIMB_COUNT; i++) {
        double z = h->foot(s, i)[1];
        int c = h->cfg.state.contact[i];
        if (h->cfg.ground.enabled && ((c && z > tol) || (!c && z < -tol))) {
            std::snprintf(err, errlen,
                          "[state] contact_%s = %d but that foot is %.4g m %s the ground",
                          control_limb_name(i), c, std::fabs(z), z > 0 ? "above" : "in");
            return 1;
        }
    }
    return 0;
}

extern "C" horse_sim *horse_sim_create(const horse_config *c, char *err, size_t errlen)
{
    if (horse_config_check(c, err, errlen))
        return nullptr;
    try {
        horse_sim *h = new horse_sim;
        h->cfg = *c;
        build(h);
        initial_state(h);
        if (c->state_given && check_given_state(h, err, errlen)) {
            delete h;
            return nullptr;
        }
        return h;
    } catch (const std::exception &e) {
        std::snprintf(err, errlen, "building the model failed: %s", e.what());
        return nullptr;
    }
}

extern "C" void horse_sim_destroy(horse_sim *sim) { delete sim; }

// Mechanical energy terms at a state realized to Velocity.
struct Energy {
    double kinetic, gravity, elastic;
};
static Energy energy(const horse_sim *h, const State &s, const Efforts &e)
{
    double m = h->matter.calcSystemMass(s);
    Vec3 com = h->matter.calcSystemMassCenterLocationInGround(s);
    return Energy{h->matter.calcKineticEnergy(s), m * h->cfg.body.gravity * com[1], e.elastic};
}

static Energy energy(const horse_sim *h, const State &s)
{
    Efforts e;
    h->efforts(s, &e);
    return energy(h, s, e);
}

static void fill_sample(const horse_sim *h, const State &s, double e0, horse_sample *o)
{
    const Discrete &d = h->disc(s);
    Efforts e;
    h->efforts(s, &e);
    Vec3 com = h->matter.calcSystemMassCenterLocationInGround(s);
    Vec3 vcom = h->matter.calcSystemMassCenterVelocityInGround(s);
    o->t = s.getTime();
    o->com_x = com[0];
    o->com_z = com[1];
    o->com_vx = vcom[0];
    o->com_vz = vcom[1];
    o->pitch = h->body->getOneQ(s, 0);
    o->pitch_rate = h->body->getOneU(s, 0);
    o->body_x = h->body->getOneQ(s, 1);
    o->body_z = h->body->getOneQ(s, 2);
    o->back_angle = h->rump->getOneQ(s, 0);
    o->neck_angle = h->head->getOneQ(s, 0);
    o->ground_k = h->cfg.ground.k_z * d.k_scale;
    const Vector &z = s.getZ();
    plant_book book;
    for (int i = 0; i < LIMB_COUNT; i++) {
        Vec3 p = h->foot(s, i), v = h->foot_velocity(s, i);
        double trunk_pitch = i >= LIMB_FORE1 ? o->pitch : o->pitch + o->back_angle;
        o->contact[i] = d.contact[i];
        o->phase[i] = d.ctrl.phase[i];
        o->fx[i] = e.foot_fx[i];
        o->fz[i] = e.foot_fz[i];
        o->angle[i] = h->hip[i]->getOneQ(s, 0);
        o->angle_vertical[i] = o->angle[i] + trunk_pitch;
        o->length[i] = h->leg[i]->getOneQ(s, 0);
        o->foot_x[i] = p[0];
        o->foot_z[i] = p[1];
        o->foot_vx[i] = v[0];
        o->foot_vz[i] = v[1];
        o->td_vx[i] = d.td_vx[i];
        o->td_vz[i] = d.td_vz[i];
        o->slip[i] = z[h->z0 + Z_SLIP + i];
        o->slid[i] = h->slid(s, d, i);
        o->lo_slip[i] = d.lo_slip[i];
        o->lo_slid[i] = d.lo_slid[i];
        o->hip_torque[i] = e.cmd.hip_torque[i];
        o->leg_force[i] = e.cmd.leg_force[i];
        book.hip[i] = z[h->z0 + Z_HIP + i];
        book.leg[i] = z[h->z0 + Z_LEG + i];
    }
    book.back = z[h->z0 + Z_BACK];
    book.neck = z[h->z0 + Z_NECK];
    book.ground_loss = z[h->z0 + Z_GROUND_LOSS];
    book.stop_loss = z[h->z0 + Z_STOP_LOSS];
    book.friction_loss = z[h->z0 + Z_FRICTION_LOSS];
    Energy en = energy(h, s, e);
    plant_book_sample(&book, d.lost_elastic, d.injected, en.kinetic, en.gravity, en.elastic, e0, o);
}

// The fall test's heights (plant_height_fn): a point of a trunk segment.
struct FallProbe {
    const horse_sim *h;
    const State *s;
};
static double segment_height(const void *engine, int segment, double x, double z)
{
    const FallProbe &p = *static_cast<const FallProbe *>(engine);
    const MobilizedBody *mb = p.h->body.get();
    if (segment == PLANT_RUMP)
        mb = p.h->rump.get();
    else if (segment == PLANT_HEAD)
        mb = p.h->head.get();
    return mb->findStationLocationInGround(*p.s, xz(x, z))[1];
}

// A trunk segment in the ground, or a state no gallop can reach: the run ends
// (plant_fell).
static bool fell(const horse_sim *h, const State &s, char *why, size_t n)
{
    const Vector &y = s.getY();
    bool finite = true;
    for (int i = 0; i < y.size() && finite; i++)
        finite = std::isfinite(y[i]);
    double angle[LIMB_COUNT];
    for (int i = 0; i < LIMB_COUNT; i++)
        angle[i] = h->hip[i]->getOneQ(s, 0);
    FallProbe probe{h, &s};
    return plant_fell(&h->cfg, finite, segment_height, &probe, h->body->getOneQ(s, 0), angle, why, n) != 0;
}

static Integrator *make_integrator(const horse_sim *h)
{
    const horse_sim_options &o = h->cfg.sim;
    Integrator *in = nullptr;
    switch (o.integrator) {
    case INTEGRATOR_RK3: in = new RungeKutta3Integrator(h->system); break;
    case INTEGRATOR_RK_FELDBERG: in = new RungeKuttaFeldbergIntegrator(h->system); break;
    case INTEGRATOR_CPODES: in = new CPodesIntegrator(h->system, CPodes::BDF, CPodes::Newton); break;
    default: in = new RungeKuttaMersonIntegrator(h->system); break;
    }
    if (o.integrator == INTEGRATOR_FIXED) {
        in->setFixedStepSize(o.fixed_step);
    } else {
        in->setAccuracy(o.accuracy);
        in->setMaximumStepSize(o.max_step);
    }
    return in;
}

// Dense output between the integrator's own steps: samples never shorten a
// step or move an event, so the trajectory is the same at every output rate.
// A segment is the cubic Hermite interpolant between two states of one
// continuous interval (Simbody interpolates its steps the same way).
struct Dense {  // one interval of dense output
    double ta = 0, tb = 0;
    Vector ya, yb, ydota, ydotb;
};

// Start a new segment at the state s (realized to Acceleration).
static void dense_restart(Dense &g, const State &s)
{
    g.ta = g.tb = s.getTime();
    g.ya = g.yb = s.getY();
    g.ydota = g.ydotb = s.getYDot();
}

static void dense_extend(Dense &g, const State &s)
{
    g.ta = g.tb;
    g.ya = g.yb;
    g.ydota = g.ydotb;
    g.tb = s.getTime();
    g.yb = s.getY();
    g.ydotb = s.getYDot();
}

// y at t (also a little past tb: an event localized to [tLow, tHigh] ends a
// segment at tLow, and a sample in that window extrapolates by at most the
// event window).
static void dense_eval(const Dense &g, double t, Vector &y)
{
    const int n = g.ya.size();
    y.resize(n);
    double h = g.tb - g.ta;
    if (h <= 0) {
        y = g.yb;
        return;
    }
    double th = (t - g.ta) / h, th2 = th * th, th3 = th2 * th;
    double h00 = 2 * th3 - 3 * th2 + 1, h10 = th3 - 2 * th2 + th;
    double h01 = -2 * th3 + 3 * th2, h11 = th3 - th2;
    const double *ya = raw(g.ya), *yb = raw(g.yb), *da = raw(g.ydota), *db = raw(g.ydotb);
    double *out = &y[0];
    for (int i = 0; i < n; i++)
        out[i] = h00 * ya[i] + h * h10 * da[i] + h01 * yb[i] + h * h11 * db[i];
}

extern "C" int horse_sim_run(horse_sim *h, double t_end, horse_sample_fn on_sample,
                             horse_event_fn on_event, void *user, horse_result *out)
{
    std::memset(out, 0, sizeof *out);
    out->status = HORSE_COMPLETED;
    h->on_event = on_event;
    h->user = user;
    std::unique_ptr<Integrator> integ(make_integrator(h));
    try {
        // The integrator returns after each of its own steps and at each event;
        // it never sees a sample time, so none of them limits a step or takes
        // part in locating an event.
        integ->setReturnEveryInternalStep(true);
        integ->setFinalTime(t_end);
        integ->initialize(h->initial);
        const State &s0 = integ->getState();
        h->system.realize(s0, Stage::Velocity);
        Energy en0 = energy(h, s0);
        double e0 = en0.kinetic + en0.gravity + en0.elastic;
        double x0 = h->matter.calcSystemMassCenterLocationInGround(s0)[0];
        HandleEventsOptions opts(integ->getConstraintToleranceInUse());
        Dense seg;
        State probe = h->initial;  // where samples are evaluated
        Vector y;
        const double dt = h->cfg.sim.output_interval;
        long k = 0;                // next sample: t = k dt
        horse_sample smp;
        // Samples due up to t_upto (inclusive) from the current segment, whose
        // discrete state is that of `at`.
        auto emit = [&](double t_upto, const State &at) -> bool {
            if (!on_sample)
                return false;
            for (;; k++) {
                double t = k * dt;
                if (t > t_upto + 1e-12 || t > t_end + 1e-12)
                    return false;
                if (seg.tb == t) {
                    y = seg.yb;
                } else {
                    dense_eval(seg, t, y);
                }
                probe.setTime(t);
                probe.updY() = y;
                h->upd_disc(probe) = h->disc(at);
                h->system.realize(probe, Stage::Velocity);
                fill_sample(h, probe, e0, &smp);
                if (on_sample(&smp, user)) {
                    out->status = HORSE_STOPPED;
                    std::snprintf(out->reason, sizeof out->reason, "stopped by the caller");
                    k++;
                    return true;
                }
            }
        };
        bool done = false;
        double last_scheduled = -Infinity;
        Array_<EventId> scheduled;
        while (!done) {
            double t_next = Infinity;
            h->system.calcTimeOfNextScheduledEvent(integ->getState(), t_next, scheduled,
                                                   integ->getTime() != last_scheduled);
            Integrator::SuccessfulStepStatus st = integ->stepTo(t_end, std::min(t_next, t_end));
            const State &s = integ->getState();
            h->system.realize(s, Stage::Acceleration);
            switch (st) {
            case Integrator::StartOfContinuousInterval:
                dense_restart(seg, s);
                if (emit(s.getTime(), s))
                    done = true;
                break;
            case Integrator::ReachedEventTrigger: {
                // s: the last state before the event (at the window's low end).
                dense_extend(seg, s);
                double t_high = integ->getAdvancedTime();
                // Samples before the event's own time come from this side.
                if (emit(std::nextafter(t_high, -Infinity), s)) {
                    done = true;
                    break;
                }
                HandleEventsResults results;
                h->system.handleEvents(integ->updAdvancedState(), Event::Cause::Triggered,
                                       integ->getTriggeredEvents(), opts, results);
                bool stop = results.getExitStatus() == HandleEventsResults::ShouldTerminate;
                integ->reinitialize(results.getLowestModifiedStage(), stop);
                break;
            }
            case Integrator::ReachedScheduledEvent: {
                // s: the advanced state at the event's time; it ends a segment.
                dense_extend(seg, s);
                if (emit(std::nextafter(s.getTime(), -Infinity), s)) {
                    done = true;
                    break;
                }
                HandleEventsResults results;
                h->system.handleEvents(integ->updAdvancedState(), Event::Cause::Scheduled,
                                       scheduled, opts, results);
                last_scheduled = integ->getTime();
                bool stop = results.getExitStatus() == HandleEventsResults::ShouldTerminate;
                integ->reinitialize(results.getLowestModifiedStage(), stop);
                break;
            }
            case Integrator::EndOfSimulation:
                done = true;
                break;
            default:
                // A step (TimeHasAdvanced, or ReachedReportTime at t_end).
                dense_extend(seg, s);
                if (emit(s.getTime(), s))
                    done = true;
                if (s.getTime() >= t_end)
                    done = true;
                break;
            }
            const State &now = integ->getState();
            h->system.realize(now, Stage::Velocity);
            out->t_end = now.getTime();
            out->distance = h->matter.calcSystemMassCenterLocationInGround(now)[0] - x0;
            if (out->status == HORSE_COMPLETED && fell(h, now, out->reason, sizeof out->reason)) {
                out->status = HORSE_FELL;
                done = true;
            }
        }
        out->events = h->disc(integ->getState()).events;
    } catch (const std::exception &e) {
        out->status = HORSE_FAILED;
        std::snprintf(out->reason, sizeof out->reason, "integration failed: %s", e.what());
    }
    out->steps = integ->getNumStepsTaken();
    out->realizations = integ->getNumRealizations();
    out->mean_speed = out->t_end > 0 ? out->distance / out->t_end : 0.0;
    h->on_event = nullptr;
    h->user = nullptr;
    return out->status;
}

extern "C" void horse_sim_set_change_hook(horse_sim *h, horse_change_fn fn, void *user)
{
    h->on_change = fn;
    h->change_user = user;
}

extern "C" double horse_event_window_s(const horse_config *c)
{
    // IntegratorRep::findEventCandidates scales each trigger's window by the
    // accuracy in use and the system's time scale, 0.1 s unless set (System.h).
    // The fixed integrator keeps Simbody's default accuracy (make_integrator).
    double accuracy = c->sim.integrator == INTEGRATOR_FIXED ? 1e-3 : c->sim.accuracy;
    return c->sim.event_window * accuracy * 0.1;
}

extern "C" void horse_sim_mass_report(horse_sim *h, horse_mass_report *out)
{
    State s = h->initial;
    h->system.realize(s, Stage::Position);
    out->total_mass = h->matter.calcSystemMass(s);
    Vec3 com = h->matter.calcSystemMassCenterLocationInGround(s);
    Vec3 local = h->body->findStationAtGroundPoint(s, com);
    out->com_x = local[0];
    out->com_z = local[1];
    out->pitch_inertia = h->matter.calcSystemCentralInertiaInGround(s).getMoments()[2];
}

// ------------------------------------------------------------ full states

// Write a horse_state into a Simbody State of this system (energy book
// zeroed). update: let the controller apply transitions already due.
static void apply_state(const horse_sim *h, const horse_state &hs, State &s, bool update)
{
    s.setTime(hs.t);
    Vector &q = s.updQ();
    Vector &u = s.updU();
    const int qb[3] = {HQ_PITCH, HQ_X, HQ_Z};    // Planar order: rotation, x, y (= z up)
    for (int k = 0; k < 3; k++) {
        q[h->qi_body + k] = hs.q[qb[k]];
        u[h->ui_body + k] = hs.u[qb[k]];
    }
    q[h->qi_back] = hs.q[HQ_BACK];
    u[h->ui_back] = hs.u[HQ_BACK];
    q[h->qi_neck] = hs.q[HQ_NECK];
    u[h->ui_neck] = hs.u[HQ_NECK];
    for (int i = 0; i < LIMB_COUNT; i++) {
        q[h->qi_hip[i]] = hs.q[HQ_ANGLE + i];
        u[h->ui_hip[i]] = hs.u[HQ_ANGLE + i];
        q[h->qi_leg[i]] = hs.q[HQ_LENGTH + i];
        u[h->ui_leg[i]] = hs.u[HQ_LENGTH + i];
    }
    s.updZ() = 0.0;
    Discrete &d = h->upd_disc(s);
    d.ctrl = hs.ctrl;
    for (int i = 0; i < LIMB_COUNT; i++) {
        d.contact[i] = hs.contact[i];
        d.anchor_x[i] = hs.anchor_x[i];
        d.lo_slip[i] = d.lo_slid[i] = d.slid_done[i] = d.slip_mark[i] = 0.0;
    }
    d.ground_stage = hs.ground_stage;
    d.k_scale = plant_ground_k_scale(&h->cfg.ground, hs.ground_stage);
    d.lost_elastic = 0.0;
    d.injected = 0.0;
    d.events = 0;
    h->system.realize(s, Stage::Velocity);
    if (update && h->cfg.sim.drive == DRIVE_GALLOP) {
        horse_sensors in;
        h->sensors(s, &in);
        control_update(&h->cfg.control, &h->cfg.gait, &h->upd_disc(s).ctrl, &in);
        h->system.realize(s, Stage::Velocity);
    }
}

static void read_state(const horse_sim *h, const State &s, horse_state *out)
{
    std::memset(out, 0, sizeof *out);
    out->t = s.getTime();
    const Vector &q = s.getQ(), &u = s.getU();
    const int qb[3] = {HQ_PITCH, HQ_X, HQ_Z};
    for (int k = 0; k < 3; k++) {
        out->q[qb[k]] = q[h->qi_body + k];
        out->u[qb[k]] = u[h->ui_body + k];
    }
    out->q[HQ_BACK] = q[h->qi_back];
    out->u[HQ_BACK] = u[h->ui_back];
    out->q[HQ_NECK] = q[h->qi_neck];
    out->u[HQ_NECK] = u[h->ui_neck];
    for (int i = 0; i < LIMB_COUNT; i++) {
        out->q[HQ_ANGLE + i] = q[h->qi_hip[i]];
        out->u[HQ_ANGLE + i] = u[h->ui_hip[i]];
        out->q[HQ_LENGTH + i] = q[h->qi_leg[i]];
        out->u[HQ_LENGTH + i] = u[h->ui_leg[i]];
    }
    const Discrete &d = h->disc(s);
    out->ctrl = d.ctrl;
    for (int i = 0; i < LIMB_COUNT; i++) {
        out->contact[i] = d.contact[i];
        out->anchor_x[i] = h->anchor(s, d, i);
    }
    out->ground_stage = d.ground_stage;
}

extern "C" void horse_sim_initial_state(horse_sim *h, horse_state *out)
{
    read_state(h, h->initial, out);
}

extern "C" int horse_sim_advance(horse_sim *h, const horse_state *from, double duration,
                                 int until, horse_state *to, horse_event_fn on_event, void *user,
                                 horse_result *out)
{
    std::memset(out, 0, sizeof *out);
    out->status = HORSE_COMPLETED;
    h->on_event = on_event;
    h->user = user;
    h->report_all = true;
    h->stop_at_hind1 = until == HORSE_UNTIL_HIND1_TOUCHDOWN;
    h->hit_hind1 = false;
    std::unique_ptr<Integrator> integ(make_integrator(h));
    // Land on the end time itself: an interpolated end state would carry
    // the interpolant's error, not the integrator's.
    integ->setAllowInterpolation(false);
    try {
        State s = h->initial;
        apply_state(h, *from, s, true);
        double x0 = h->matter.calcSystemMassCenterLocationInGround(s)[0];
        TimeStepper ts(h->system, *integ);
        ts.initialize(s);
        if (duration > 0)
            ts.stepTo(from->t + duration);
        const State &e = ts.getState();
        h->system.realize(e, Stage::Velocity);
        out->t_end = e.getTime();
        out->distance = h->matter.calcSystemMassCenterLocationInGround(e)[0] - x0;
        out->events = h->disc(e).events;
        if (h->hit_hind1) {
            out->status = HORSE_STOPPED;
            std::snprintf(out->reason, sizeof out->reason, "hind1 touched down");
        }
        if (fell(h, e, out->reason, sizeof out->reason))
            out->status = HORSE_FELL;
        if (to)
            read_state(h, e, to);
    } catch (const std::exception &ex) {
        out->status = HORSE_FAILED;
        std::snprintf(out->reason, sizeof out->reason, "integration failed: %s", ex.what());
    }
    out->steps = integ->getNumStepsTaken();
    out->realizations = integ->getNumRealizations();
    double dt = out->t_end - from->t;
    out->mean_speed = dt > 0 ? out->distance / dt : 0.0;
    h->on_event = nullptr;
    h->user = nullptr;
    h->report_all = false;
    h->stop_at_hind1 = false;
    return out->status;
}

extern "C" void horse_sim_describe(horse_sim *h, const horse_state *hs, horse_sample *out)
{
    State s = h->initial;
    apply_state(h, *hs, s, false);
    fill_sample(h, s, 0.0, out);
    out->energy_balance = 0.0;
}

extern "C" void horse_sim_set_gait(horse_sim *h, const horse_gait *g)
{
    // The controller reads cfg.gait at every evaluation; nothing else of the
    // built system depends on it after the initial state.
    h->cfg.gait = *g;
    h->memo_valid = false;
}
