/* The horse on MuJoCo 2.2.2 (model/horse_mujoco.h, docs/mujoco.md).
 *
 * The MJCF text is generated here from the horse_config, so both engines
 * read the same numbers. MuJoCo provides the multibody dynamics and RK4;
 * everything else (ground springs, slider stops, the controller's efforts)
 * is ours: the plant both engines share (model/plant.h), written into
 * qfrc_applied by the control callback, which MuJoCo calls at every
 * Runge-Kutta stage. Discrete changes (touchdown,
 * lift-off, controller transitions, the ground change) are checked at the
 * end of every fixed step.
 *
 * Frames: MuJoCo's own x forward, z up. Every hinge turns about -y, so a
 * positive angle is nose-up / protracting / head-up as in horse.h. */
#define _POSIX_C_SOURCE 200809L

#include "horse_mujoco.h"
#include "plant.h"

#include <mujoco/mujoco.h>

#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Discrete state, reset to its initial value at the start of every run. */
typedef struct mj_discrete {
    horse_control_state ctrl;
    int contact[LIMB_COUNT];        /* foot in the ground */
    double anchor_x[LIMB_COUNT];    /* m, touchdown point of the horizontal spring */
    double k_scale;                 /* ground stiffness / nominal */
    int ground_stage;               /* 0 waiting for change_time, 1 for an aerial phase, 2 changed */
    double lost_elastic;            /* J, horizontal spring energy released at lift-off */
    long events;
} mj_discrete;

struct horse_mj {
    horse_config cfg;
    char *xml;
    mjModel *m;
    mjData *d;
    /* Body ids, qpos addresses and dof addresses of the named parts. */
    int b_body, b_rump, b_head, b_lower[LIMB_COUNT];
    int q_x, q_z, q_pitch, q_back, q_neck, q_hip[LIMB_COUNT], q_leg[LIMB_COUNT];
    int v_x, v_z, v_pitch, v_back, v_neck, v_hip[LIMB_COUNT], v_leg[LIMB_COUNT];
    double *qpos0, *qvel0;          /* initial state */
    mj_discrete disc0, disc;
    plant_hold hold;                /* DRIVE_HOLD targets, as horse_sim */
    plant_book work;                /* energy integrals (J), integrated with the RK4 weights */
    double *jac;                    /* 3 x nv scratch */
    double *jac_foot;               /* LIMB_COUNT x 3 x nv: each foot's translational Jacobian */
    /* RK4 stage bookkeeping: >= 0 inside mj_step (stage index), -1 outside. */
    int stage;
    long evaluations;
    plant_efforts last;             /* efforts of the latest evaluation */
    double prev_foot_x[LIMB_COUNT], prev_foot_z[LIMB_COUNT];
    double locate_window;           /* s, 0: changes at step boundaries (the paper's scheme) */
    double *snap;                   /* qpos, qvel of the step's start (located mode) */
    horse_event_fn on_event;
    void *user;
};

/* ------------------------------------------------------------ MJCF text */

typedef struct text {
    char *buf;
    size_t len, cap;
    int failed;
} text;

static void put(text *t, const char *fmt, ...)
{
    for (;;) {
        va_list ap;
        va_start(ap, fmt);
        size_t room = t->cap - t->len;
        int n = vsnprintf(t->buf ? t->buf + t->len : NULL, t->buf ? room : 0, fmt, ap);
        va_end(ap);
        if (n < 0) {
            t->failed = 1;
            return;
        }
        if (t->buf && (size_t)n < room) {
            t->len += (size_t)n;
            return;
        }
        size_t cap = 2 * (t->cap + (size_t)n + 256);
        char *b = realloc(t->buf, cap);
        if (!b) {
            t->failed = 1;
            return;
        }
        t->buf = b;
        t->cap = cap;
    }
}

/* %.17g: every number reaches MuJoCo exactly as it is in the config.
 * diaginertia (I, I, I) as horse_sim's Inertia(izz, izz, izz): planar motion
 * uses the pitch moment only, the others just keep the inertia physical. */
static void put_inertial(text *t, double x, double z, double mass, double inertia)
{
    put(t, "<inertial pos=\"%.17g 0 %.17g\" mass=\"%.17g\" diaginertia=\"%.17g %.17g %.17g\"/>\n",
        x, z, mass, inertia, inertia, inertia);
}

static void put_leg(text *t, const horse_body_params *b, int limb)
{
    int fore = limb >= LIMB_FORE1;
    const char *name = control_limb_name(limb);
    double px = fore ? b->shoulder_x : b->hip_x, pz = fore ? b->shoulder_z : b->hip_z;
    put(t, "<body name=\"%s_upper\" pos=\"%.17g 0 %.17g\">\n", name, px, pz);
    put(t, "<joint name=\"%s_hip\" type=\"hinge\" axis=\"0 -1 0\"/>\n", name);
    put_inertial(t, 0, -b->upper_com[fore], b->upper_mass[fore], b->upper_inertia[fore]);
    /* The lower leg's origin is the foot; the slider, along -z of the upper
     * leg, is the leg length itself (0 in MuJoCo's reference pose). */
    put(t, "<body name=\"%s_lower\" pos=\"0 0 0\">\n", name);
    put(t, "<joint name=\"%s_leg\" type=\"slide\" axis=\"0 0 -1\"/>\n", name);
    put_inertial(t, 0, b->lower_com[fore], b->lower_mass[fore], b->lower_inertia[fore]);
    put(t, "</body>\n</body>\n");
}

/* The tree of horse_sim.cpp's build(): ground -> body (x, z, pitch) -> rump
 * (back) -> hind legs; body -> head (neck); body -> fore legs. MuJoCo's own
 * contact is off: the ground is ours. */
static char *make_xml(const horse_config *c)
{
    const horse_body_params *b = &c->body;
    text t = {0};
    put(&t, "<mujoco model=\"horse\">\n<compiler angle=\"radian\"/>\n");
    put(&t, "<option timestep=\"%.17g\" integrator=\"RK4\" gravity=\"0 0 %.17g\">\n", c->sim.fixed_step,
        -b->gravity);
    put(&t, "<flag contact=\"disable\"/>\n</option>\n<worldbody>\n");
    put(&t, "<body name=\"body\" pos=\"0 0 0\">\n");
    /* Slides before the hinge: translation along the world axes, then pitch
     * about the back pin, as Simbody's Planar mobilizer. */
    put(&t, "<joint name=\"x\" type=\"slide\" axis=\"1 0 0\"/>\n");
    put(&t, "<joint name=\"z\" type=\"slide\" axis=\"0 0 1\"/>\n");
    put(&t, "<joint name=\"pitch\" type=\"hinge\" axis=\"0 -1 0\"/>\n");
    put_inertial(&t, b->body_com_x, b->body_com_z, b->body_mass, b->body_inertia);
    put(&t, "<body name=\"rump\" pos=\"0 0 0\">\n");
    put(&t, "<joint name=\"back\" type=\"hinge\" axis=\"0 -1 0\"/>\n");
    put_inertial(&t, b->rump_com_x, b->rump_com_z, b->rump_mass, b->rump_inertia);
    put_leg(&t, b, LIMB_HIND1);
    put_leg(&t, b, LIMB_HIND2);
    put(&t, "</body>\n");
    put(&t, "<body name=\"head\" pos=\"%.17g 0 %.17g\">\n", b->neck_x, b->neck_z);
    put(&t, "<joint name=\"neck\" type=\"hinge\" axis=\"0 -1 0\"/>\n");
    put_inertial(&t, b->head_com_x, b->head_com_z, b->head_mass, b->head_inertia);
    put(&t, "</body>\n");
    put_leg(&t, b, LIMB_FORE1);
    put_leg(&t, b, LIMB_FORE2);
    put(&t, "</body>\n</worldbody>\n</mujoco>\n");
    if (t.failed) {
        free(t.buf);
        return NULL;
    }
    return t.buf;
}

/* mj_loadXML keeps a process-wide parser state: one load at a time. */
static pthread_mutex_t load_lock = PTHREAD_MUTEX_INITIALIZER;

static mjModel *load_xml(const char *xml, char *err, size_t errlen)
{
    mjVFS *vfs = malloc(sizeof *vfs);   /* about 2 MB: not on the stack */
    if (!vfs) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    mj_defaultVFS(vfs);
    const char *name = "horse.xml";
    int len = (int)strlen(xml);
    mjModel *m = NULL;
    char msg[1000] = "";
    if (mj_makeEmptyFileVFS(vfs, name, len) == 0) {
        int k = mj_findFileVFS(vfs, name);
        memcpy(vfs->filedata[k], xml, (size_t)len);
        pthread_mutex_lock(&load_lock);
        m = mj_loadXML(name, vfs, msg, (int)sizeof msg);
        pthread_mutex_unlock(&load_lock);
    } else {
        snprintf(msg, sizeof msg, "could not make the in-memory MJCF file");
    }
    mj_deleteVFS(vfs);
    free(vfs);
    if (!m)
        snprintf(err, errlen, "MuJoCo could not compile the horse: %s", msg);
    return m;
}

/* ------------------------------------------------------------ physics */

static void sensors(const horse_mj *h, horse_sensors *in)
{
    const mjData *d = h->d;
    in->t = d->time;
    for (int i = 0; i < LIMB_COUNT; i++) {
        in->contact[i] = h->disc.contact[i];
        in->limb_angle[i] = d->qpos[h->q_hip[i]];
        in->limb_rate[i] = d->qvel[h->v_hip[i]];
        in->leg_length[i] = d->qpos[h->q_leg[i]];
        in->leg_rate[i] = d->qvel[h->v_leg[i]];
    }
    in->back_angle = d->qpos[h->q_back];
    in->back_rate = d->qvel[h->v_back];
    in->neck_angle = d->qpos[h->q_neck];
    in->neck_rate = d->qvel[h->v_neck];
}

/* Foot position and velocity (the lower leg's frame origin); leaves the
 * translational Jacobian of the foot in jac (3 x nv, row-major). */
static void foot_state(horse_mj *h, int i, double *jac, plant_foot *f)
{
    const mjModel *m = h->m;
    const mjData *d = h->d;
    int b = h->b_lower[i];
    double v[3];
    mj_jacBody(m, d, jac, NULL, b);
    for (int r = 0; r < 3; r++) {
        v[r] = 0.0;
        for (int k = 0; k < m->nv; k++)
            v[r] += jac[r * m->nv + k] * d->qvel[k];
    }
    f->x = d->xpos[3 * b + 0];
    f->z = d->xpos[3 * b + 2];
    f->vx = v[0];
    f->vz = v[2];
}

/* Efforts at the present kinematics (after mj_fwdPosition/mj_fwdVelocity),
 * made by the shared plant from the sensors left in *in; with qfrc != NULL
 * also writes the generalized forces of them all. MuJoCo keeps no sliding
 * anchor, so it passes the plant mu = 0: the anchor always sticks, whatever
 * ground.mu says (docs/mujoco.md). */
static void efforts(horse_mj *h, plant_efforts *e, horse_sensors *in, double *qfrc)
{
    const horse_ground_params *g = &h->cfg.ground;
    const mj_discrete *ds = &h->disc;
    int nv = h->m->nv;
    plant_foot feet[LIMB_COUNT] = {{0}};
    sensors(h, in);
    for (int i = 0; i < LIMB_COUNT; i++)
        if (g->enabled && ds->contact[i])
            foot_state(h, i, h->jac_foot + (size_t)i * 3 * nv, &feet[i]);
    plant_efforts_at(&h->cfg, &ds->ctrl, &h->hold, in, ds->k_scale, 0.0, ds->anchor_x, feet, e);
    if (!qfrc)
        return;
    memset(qfrc, 0, (size_t)nv * sizeof *qfrc);
    for (int i = 0; i < LIMB_COUNT; i++) {
        qfrc[h->v_hip[i]] += e->cmd.hip_torque[i];
        qfrc[h->v_leg[i]] += e->cmd.leg_force[i] + e->stop_force[i];
        if (!g->enabled || !ds->contact[i])
            continue;
        /* A force f at the foot is J^T f in generalized coordinates. */
        const double *jac = h->jac_foot + (size_t)i * 3 * nv;
        for (int k = 0; k < nv; k++)
            qfrc[k] += jac[0 * nv + k] * e->foot_fx[i] + jac[2 * nv + k] * e->foot_fz[i];
    }
    qfrc[h->v_back] += e->cmd.back_torque;
    qfrc[h->v_neck] += e->cmd.neck_torque;
}

/* MuJoCo's callbacks are process-wide; the horse being stepped in this
 * thread is found here, so horses in different threads do not mix. */
static _Thread_local horse_mj *active;

static const double RK4_WEIGHT[4] = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0};

/* Called by mj_forward and by every RK4 stage, after the position and
 * velocity stages: our forces for this state into qfrc_applied. Inside a
 * step (stage >= 0) the powers are also integrated with the RK4 weights, so
 * the energy book is integrated as accurately as the motion. */
static void control_callback(const mjModel *m, mjData *d)
{
    horse_mj *h = active;
    if (!h || h->d != d || h->m != m)
        return;
    plant_efforts *e = &h->last;
    horse_sensors in;
    efforts(h, e, &in, d->qfrc_applied);
    h->evaluations++;
    if (h->stage < 0 || h->stage > 3)
        return;
    double w = RK4_WEIGHT[h->stage++] * m->opt.timestep;
    plant_book add;
    plant_book_rates(w, e, &in, &add);
    /* friction_loss stays exactly 0: with mu = 0 its rate is +0. */
    plant_book_add(&h->work, &add);
}

/* ------------------------------------------------------------ model */

static int find(const mjModel *m, int type, const char *name, char *err, size_t errlen)
{
    int id = mj_name2id(m, type, name);
    if (id < 0)
        snprintf(err, errlen, "MuJoCo model: no %s named '%s'", type == mjOBJ_BODY ? "body" : "joint", name);
    return id;
}

static int lookup(horse_mj *h, char *err, size_t errlen)
{
    const mjModel *m = h->m;
    const char *jn[5] = {"x", "z", "pitch", "back", "neck"};
    int *qa[5] = {&h->q_x, &h->q_z, &h->q_pitch, &h->q_back, &h->q_neck};
    int *va[5] = {&h->v_x, &h->v_z, &h->v_pitch, &h->v_back, &h->v_neck};
    for (int k = 0; k < 5; k++) {
        int j = find(m, mjOBJ_JOINT, jn[k], err, errlen);
        if (j < 0)
            return 1;
        *qa[k] = m->jnt_qposadr[j];
        *va[k] = m->jnt_dofadr[j];
    }
    char name[64];
    for (int i = 0; i < LIMB_COUNT; i++) {
        snprintf(name, sizeof name, "%s_hip", control_limb_name(i));
        int j = find(m, mjOBJ_JOINT, name, err, errlen);
        if (j < 0)
            return 1;
        h->q_hip[i] = m->jnt_qposadr[j];
        h->v_hip[i] = m->jnt_dofadr[j];
        snprintf(name, sizeof name, "%s_leg", control_limb_name(i));
        if ((j = find(m, mjOBJ_JOINT, name, err, errlen)) < 0)
            return 1;
        h->q_leg[i] = m->jnt_qposadr[j];
        h->v_leg[i] = m->jnt_dofadr[j];
        snprintf(name, sizeof name, "%s_lower", control_limb_name(i));
        if ((h->b_lower[i] = find(m, mjOBJ_BODY, name, err, errlen)) < 0)
            return 1;
    }
    if ((h->b_body = find(m, mjOBJ_BODY, "body", err, errlen)) < 0 ||
        (h->b_rump = find(m, mjOBJ_BODY, "rump", err, errlen)) < 0 ||
        (h->b_head = find(m, mjOBJ_BODY, "head", err, errlen)) < 0)
        return 1;
    if (m->nq != 13 || m->nv != 13) {
        snprintf(err, errlen, "MuJoCo model has %d coordinates, expected 13", m->nq);
        return 1;
    }
    return 0;
}

static double foot_z(const horse_mj *h, int i) { return h->d->xpos[3 * h->b_lower[i] + 2]; }
static double foot_x(const horse_mj *h, int i) { return h->d->xpos[3 * h->b_lower[i] + 0]; }

/* DRIVE_HOLD's targets: the joints as they are now. */
static void hold_here(horse_mj *h)
{
    horse_sensors pose;
    sensors(h, &pose);
    plant_hold_capture(&pose, &h->hold);
}

/* A full initial state from the config ([state], its t taken as 0) in
 * place of the airborne start, as horse_sim's apply_state(). */
static void given_state(horse_mj *h)
{
    const horse_state *g = &h->cfg.state;
    mjData *d = h->d;
    const int q[5] = {h->q_pitch, h->q_x, h->q_z, h->q_back, h->q_neck};
    const int v[5] = {h->v_pitch, h->v_x, h->v_z, h->v_back, h->v_neck};
    const int k[5] = {HQ_PITCH, HQ_X, HQ_Z, HQ_BACK, HQ_NECK};
    for (int j = 0; j < 5; j++) {
        d->qpos[q[j]] = g->q[k[j]];
        d->qvel[v[j]] = g->u[k[j]];
    }
    for (int i = 0; i < LIMB_COUNT; i++) {
        d->qpos[h->q_hip[i]] = g->q[HQ_ANGLE + i];
        d->qvel[h->v_hip[i]] = g->u[HQ_ANGLE + i];
        d->qpos[h->q_leg[i]] = g->q[HQ_LENGTH + i];
        d->qvel[h->v_leg[i]] = g->u[HQ_LENGTH + i];
    }
    hold_here(h);
    mj_discrete *ds = &h->disc;
    ds->ctrl = g->ctrl;
    for (int i = 0; i < LIMB_COUNT; i++) {
        ds->contact[i] = g->contact[i];
        ds->anchor_x[i] = g->anchor_x[i];
    }
    ds->ground_stage = g->ground_stage;
    ds->k_scale = plant_ground_k_scale(&h->cfg.ground, g->ground_stage);
    mj_kinematics(h->m, d);
}

/* Airborne start, as horse_sim's initial_state(): joints at their targets,
 * lowest foot at the clearance (or the config's full state, if given). */
static void initial_state(horse_mj *h)
{
    const horse_config *c = &h->cfg;
    mjData *d = h->d;
    mj_resetData(h->m, d);
    d->qpos[h->q_pitch] = c->start.pitch;
    for (int i = 0; i < LIMB_COUNT; i++) {
        d->qpos[h->q_hip[i]] = c->gait.aerial_angle[i];
        d->qpos[h->q_leg[i]] = i == LIMB_HIND1 ? c->control.leg_long_length : c->control.leg_short_length;
    }
    d->qpos[h->q_back] = c->control.back_target;
    d->qpos[h->q_neck] = c->control.neck_target;
    mj_kinematics(h->m, d);
    double lowest = INFINITY;
    for (int i = 0; i < LIMB_COUNT; i++)
        lowest = fmin(lowest, foot_z(h, i));
    d->qpos[h->q_z] = c->start.foot_clearance - lowest;
    d->qvel[h->v_x] = c->start.vx < 0 ? c->gait.speed : c->start.vx;
    d->qvel[h->v_z] = c->start.vz;
    d->qvel[h->v_pitch] = c->start.pitch_rate;
    mj_kinematics(h->m, d);
    hold_here(h);

    mj_discrete *ds = &h->disc;
    memset(ds, 0, sizeof *ds);
    ds->k_scale = 1.0;
    for (int i = 0; i < LIMB_COUNT; i++) {
        ds->contact[i] = c->ground.enabled && foot_z(h, i) < 0.0;
        ds->anchor_x[i] = foot_x(h, i);
    }
    control_init(&c->control, &ds->ctrl, c->start.first_retract_time);
    if (c->state_given)
        given_state(h);
    if (c->sim.drive == DRIVE_GALLOP) {
        horse_sensors in;
        sensors(h, &in);
        control_update(&c->control, &c->gait, &ds->ctrl, &in);
    }
    memcpy(h->qpos0, d->qpos, (size_t)h->m->nq * sizeof *d->qpos);
    memcpy(h->qvel0, d->qvel, (size_t)h->m->nv * sizeof *d->qvel);
    h->disc0 = *ds;
}

/* A contact flag of a given state that disagrees with its foot (as
 * horse_sim_create checks it); 0 if they agree. */
static int check_given_state(horse_mj *h, char *err, size_t errlen)
{
    const double tol = 1e-4;        /* m, a foot at an event instant is within this of z = 0 */
    memcpy(h->d->qpos, h->qpos0, (size_t)h->m->nq * sizeof *h->d->qpos);
    mj_kinematics(h->m, h->d);
    for (int i = 0; i < LIMB_COUNT && h->cfg.ground.enabled; i++) {
        double z = foot_z(h, i);
        int c = h->cfg.state.contact[i];
        if ((c && z > tol) || (!c && z < -tol)) {
            snprintf(err, errlen, "[state] contact_%s = %d but that foot is %.4g m %s the ground",
                     control_limb_name(i), c, fabs(z), z > 0 ? "above" : "in");
            return 1;
        }
    }
    return 0;
}

horse_mj *horse_mj_create(const horse_config *c, char *err, size_t errlen)
{
    if (horse_config_check(c, err, errlen))
        return NULL;
    if (!(c->sim.fixed_step > 0)) {
        snprintf(err, errlen, "sim.fixed_step must be positive for MuJoCo");
        return NULL;
    }
    horse_mj *h = calloc(1, sizeof *h);
    if (!h) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    h->cfg = *c;
    h->stage = -1;
    h->xml = make_xml(c);
    if (!h->xml) {
        snprintf(err, errlen, "could not write the MJCF text");
        horse_mj_destroy(h);
        return NULL;
    }
    h->m = load_xml(h->xml, err, errlen);
    if (!h->m) {
        horse_mj_destroy(h);
        return NULL;
    }
    h->d = mj_makeData(h->m);
    h->jac = calloc(3 * (size_t)h->m->nv, sizeof *h->jac);
    h->jac_foot = calloc(LIMB_COUNT * 3 * (size_t)h->m->nv, sizeof *h->jac_foot);
    h->qpos0 = calloc((size_t)h->m->nq, sizeof *h->qpos0);
    h->qvel0 = calloc((size_t)h->m->nv, sizeof *h->qvel0);
    h->snap = calloc((size_t)(h->m->nq + h->m->nv), sizeof *h->snap);
    if (!h->d || !h->jac || !h->jac_foot || !h->qpos0 || !h->qvel0 || !h->snap) {
        snprintf(err, errlen, "out of memory");
        horse_mj_destroy(h);
        return NULL;
    }
    if (lookup(h, err, errlen)) {
        horse_mj_destroy(h);
        return NULL;
    }
    initial_state(h);
    if (c->state_given && check_given_state(h, err, errlen)) {
        horse_mj_destroy(h);
        return NULL;
    }
    return h;
}

void horse_mj_destroy(horse_mj *h)
{
    if (!h)
        return;
    if (h->d)
        mj_deleteData(h->d);
    if (h->m)
        mj_deleteModel(h->m);
    free(h->jac);
    free(h->jac_foot);
    free(h->qpos0);
    free(h->qvel0);
    free(h->snap);
    free(h->xml);
    free(h);
}

const char *horse_mj_xml(const horse_mj *h) { return h->xml; }

void horse_mj_locate_events(horse_mj *h, double window) { h->locate_window = window > 0 ? window : 0.0; }

/* ------------------------------------------------------------ whole body */

typedef struct whole {
    double mass, com[3], vcom[3];
} whole;

/* Mass, centre of mass and (with velocities) its velocity, from every
 * body's mass and MuJoCo's kinematics. */
static void whole_body(horse_mj *h, int with_velocity, whole *w)
{
    const mjModel *m = h->m;
    const mjData *d = h->d;
    memset(w, 0, sizeof *w);
    for (int b = 1; b < m->nbody; b++) {
        double mb = m->body_mass[b];
        w->mass += mb;
        for (int r = 0; r < 3; r++)
            w->com[r] += mb * d->xipos[3 * b + r];
        if (!with_velocity)
            continue;
        mj_jacBodyCom(m, d, h->jac, NULL, b);
        for (int r = 0; r < 3; r++) {
            double v = 0.0;
            for (int k = 0; k < m->nv; k++)
                v += h->jac[r * m->nv + k] * d->qvel[k];
            w->vcom[r] += mb * v;
        }
    }
    for (int r = 0; r < 3; r++) {
        w->com[r] /= w->mass;
        w->vcom[r] /= w->mass;
    }
}

void horse_mj_mass_report(horse_mj *h, horse_mass_report *out)
{
    const mjModel *m = h->m;
    mjData *d = h->d;
    memcpy(d->qpos, h->qpos0, (size_t)m->nq * sizeof *d->qpos);
    memcpy(d->qvel, h->qvel0, (size_t)m->nv * sizeof *d->qvel);
    mj_kinematics(m, d);
    whole w;
    whole_body(h, 0, &w);
    out->total_mass = w.mass;
    /* Centre of mass in the body segment's frame: R^T (com - back pin). */
    const double *R = d->xmat + 9 * h->b_body, *o = d->xpos + 3 * h->b_body;
    double rel[3] = {w.com[0] - o[0], w.com[1] - o[1], w.com[2] - o[2]};
    out->com_x = R[0] * rel[0] + R[3] * rel[1] + R[6] * rel[2];
    out->com_z = R[2] * rel[0] + R[5] * rel[1] + R[8] * rel[2];
    /* Pitch (y) moment about the centre of mass: each body's central
     * inertia turned into the world, plus its parallel-axis term. */
    double iyy = 0.0;
    for (int b = 1; b < m->nbody; b++) {
        const double *Ri = d->ximat + 9 * b, *I = m->body_inertia + 3 * b, *p = d->xipos + 3 * b;
        for (int k = 0; k < 3; k++)
            iyy += Ri[3 + k] * Ri[3 + k] * I[k];
        double dx = p[0] - w.com[0], dz = p[2] - w.com[2];
        iyy += m->body_mass[b] * (dx * dx + dz * dz);
    }
    out->pitch_inertia = iyy;
}

/* ------------------------------------------------------------ a run */

/* Full evaluation at the present state without touching the energy book:
 * kinematics, velocities and our efforts in h->last. */
static void evaluate(horse_mj *h)
{
    int stage = h->stage;
    h->stage = -1;
    mj_forward(h->m, h->d);
    h->stage = stage;
}

static double mechanical_energy(horse_mj *h, const whole *w)
{
    const mjModel *m = h->m;
    mjData *d = h->d;
    /* Kinetic: u^T M u / 2 with MuJoCo's mass matrix (h->jac as scratch, nv <= 3 nv). */
    mj_mulM(m, d, h->jac, d->qvel);
    double ke = 0.0;
    for (int k = 0; k < m->nv; k++)
        ke += 0.5 * d->qvel[k] * h->jac[k];
    return ke + w->mass * h->cfg.body.gravity * w->com[2] + h->last.elastic;
}

static void fill_sample(horse_mj *h, double e0, horse_sample *o)
{
    const mjModel *m = h->m;
    const mjData *d = h->d;
    const mj_discrete *ds = &h->disc;
    const plant_efforts *e = &h->last;
    whole w;
    whole_body(h, 1, &w);
    memset(o, 0, sizeof *o);
    o->t = d->time;
    o->com_x = w.com[0];
    o->com_z = w.com[2];
    o->com_vx = w.vcom[0];
    o->com_vz = w.vcom[2];
    o->pitch = d->qpos[h->q_pitch];
    o->pitch_rate = d->qvel[h->v_pitch];
    o->body_x = d->qpos[h->q_x];
    o->body_z = d->qpos[h->q_z];
    o->back_angle = d->qpos[h->q_back];
    o->neck_angle = d->qpos[h->q_neck];
    o->ground_k = h->cfg.ground.k_z * ds->k_scale;
    for (int i = 0; i < LIMB_COUNT; i++) {
        double trunk_pitch = i >= LIMB_FORE1 ? o->pitch : o->pitch + o->back_angle;
        o->contact[i] = ds->contact[i];
        o->phase[i] = ds->ctrl.phase[i];
        o->fx[i] = e->foot_fx[i];
        o->fz[i] = e->foot_fz[i];
        o->angle[i] = d->qpos[h->q_hip[i]];
        o->angle_vertical[i] = o->angle[i] + trunk_pitch;
        o->length[i] = d->qpos[h->q_leg[i]];
        o->foot_x[i] = foot_x(h, i);
        o->foot_z[i] = foot_z(h, i);
        o->hip_torque[i] = e->cmd.hip_torque[i];
        o->leg_force[i] = e->cmd.leg_force[i];
    }
    double ke = 0.0;
    mj_mulM(m, d, h->jac, d->qvel);
    for (int k = 0; k < m->nv; k++)
        ke += 0.5 * d->qvel[k] * h->jac[k];
    /* Nothing injected: MuJoCo makes no push or step down at the ground change. */
    plant_book_sample(&h->work, ds->lost_elastic, 0.0, ke, w.mass * h->cfg.body.gravity * w.com[2], e->elastic,
                      e0, o);
}

/* The fall test's heights (plant_height_fn): a point of a trunk segment,
 * from MuJoCo's frame of its body. */
static double segment_height(const void *engine, int segment, double x, double z)
{
    const horse_mj *h = engine;
    int body = segment == PLANT_RUMP ? h->b_rump : segment == PLANT_HEAD ? h->b_head : h->b_body;
    const double *R = h->d->xmat + 9 * body, *o = h->d->xpos + 3 * body;
    return o[2] + R[6] * x + R[8] * z;
}

/* The fall test (plant_fell), on MuJoCo's kinematics. */
static int fell(const horse_mj *h, char *why, size_t n)
{
    const mjModel *m = h->m;
    const mjData *d = h->d;
    int finite = 1;
    for (int k = 0; k < m->nq && finite; k++)
        finite = isfinite(d->qpos[k]) && isfinite(d->qvel[k]);
    double angle[LIMB_COUNT];
    for (int i = 0; i < LIMB_COUNT; i++)
        angle[i] = d->qpos[h->q_hip[i]];
    return plant_fell(&h->cfg, finite, segment_height, h, d->qpos[h->q_pitch], angle, why, n);
}

static void fire_callbacks(const horse_mj *h, const horse_control_state *before, double t)
{
    if (!h->on_event)
        return;
    const horse_control_state *after = &h->disc.ctrl;
    for (int i = 0; i < LIMB_COUNT; i++) {
        if (after->n_retract[i] != before->n_retract[i])
            h->on_event(HORSE_EV_RETRACT, i, t, h->user);
        if (before->phase[i] == PHASE_STANCE && after->phase[i] != PHASE_STANCE)
            h->on_event(HORSE_EV_STANCE_END, i, t, h->user);
    }
}

/* End of a step (kinematics up to date): contact changes, the ground
 * change and due controller transitions, each taking effect now. This is
 * the fixed-step scheme of the paper: a change is seen up to one step late. */
static void step_boundary(horse_mj *h)
{
    const horse_config *c = &h->cfg;
    mj_discrete *ds = &h->disc;
    double t = h->d->time;
    horse_control_state before = ds->ctrl;
    int changed = 0;
    for (int i = 0; i < LIMB_COUNT && c->ground.enabled; i++) {
        double x = foot_x(h, i), z = foot_z(h, i);
        if (!ds->contact[i] && z < 0.0) {
            /* Anchor where the foot crossed z = 0, linear within the step,
             * as an exact event would have placed it. */
            double z0 = h->prev_foot_z[i], x0 = h->prev_foot_x[i];
            double s = z0 > 0.0 ? z0 / (z0 - z) : 0.0;
            ds->contact[i] = 1;
            ds->anchor_x[i] = x0 + s * (x - x0);
            ds->events++;
            changed = 1;
            if (h->on_event)
                h->on_event(HORSE_EV_TOUCHDOWN, i, t, h->user);
        } else if (ds->contact[i] && z > 0.0) {
            ds->lost_elastic += plant_ground_liftoff_elastic(&c->ground, ds->k_scale, x, ds->anchor_x[i]);
            ds->contact[i] = 0;
            ds->events++;
            changed = 1;
            if (h->on_event)
                h->on_event(HORSE_EV_LIFTOFF, i, t, h->user);
        }
        h->prev_foot_x[i] = x;
        h->prev_foot_z[i] = z;
    }
    /* The stiffness change only: MuJoCo makes no push or step down. */
    if (plant_ground_change(&c->ground, t, ds->contact, &ds->ground_stage, &ds->k_scale) & PLANT_CHANGE_DUE)
        ds->events++;
    if (c->sim.drive != DRIVE_GALLOP)
        return;
    horse_sensors in;
    sensors(h, &in);
    double w[CONTROL_N_WITNESS];
    control_witnesses(&c->control, &c->gait, &ds->ctrl, &in, w);
    for (int k = 0; k < CONTROL_N_WITNESS; k++)
        if (w[k] >= 0.0) {
            ds->events++;
            changed = 1;
        }
    if (!changed)
        return;
    control_update(&c->control, &c->gait, &ds->ctrl, &in);
    fire_callbacks(h, &before, t);
}

/* One RK4 step of length dt (MuJoCo's timestep is the model's option),
 * followed by the kinematics the boundary checks read. */
static void rk4_step(horse_mj *h, double dt)
{
    h->m->opt.timestep = dt;
    h->stage = 0;
    mj_step(h->m, h->d);
    h->stage = -1;
    mj_kinematics(h->m, h->d);
}

/* Located mode: does a discrete change fall inside the step just taken?
 * w0 holds the witnesses at the step's start; only a margin that was
 * negative there counts, so a change already applied is never found again. */
static int change_pending(const horse_mj *h, const double *w0)
{
    const horse_config *c = &h->cfg;
    const mj_discrete *ds = &h->disc;
    for (int i = 0; i < LIMB_COUNT && c->ground.enabled; i++) {
        double z = foot_z(h, i);
        if ((!ds->contact[i] && z < 0.0) || (ds->contact[i] && z > 0.0))
            return 1;
    }
    if (c->ground.change_time >= 0 && ds->ground_stage == 0 && h->d->time >= c->ground.change_time)
        return 1;
    if (c->sim.drive != DRIVE_GALLOP)
        return 0;
    horse_sensors in;
    sensors(h, &in);
    double w[CONTROL_N_WITNESS];
    control_witnesses(&c->control, &c->gait, &ds->ctrl, &in, w);
    for (int k = 0; k < CONTROL_N_WITNESS; k++)
        if (w0[k] < 0.0 && w[k] >= 0.0)
            return 1;
    return 0;
}

/* A step of at most dt. In located mode, a step in which a change happens
 * is bisected until it ends within locate_window after the change, so the
 * change takes effect (nearly) when it happens, as with Simbody's events.
 * Returns the step length taken. */
static double advance(horse_mj *h, double dt)
{
    mjData *d = h->d;
    int nq = h->m->nq, nv = h->m->nv;
    if (h->locate_window <= 0.0) {
        rk4_step(h, dt);
        return dt;
    }
    double w0[CONTROL_N_WITNESS];
    horse_sensors in;
    sensors(h, &in);
    control_witnesses(&h->cfg.control, &h->cfg.gait, &h->disc.ctrl, &in, w0);
    double t0 = d->time;
    plant_book work0 = h->work;
    memcpy(h->snap, d->qpos, (size_t)nq * sizeof *d->qpos);
    memcpy(h->snap + nq, d->qvel, (size_t)nv * sizeof *d->qvel);
    rk4_step(h, dt);
    if (!change_pending(h, w0))
        return dt;
    double lo = 0.0, hi = dt;
    for (;;) {
        double len = hi - lo > h->locate_window ? 0.5 * (lo + hi) : hi;
        d->time = t0;
        h->work = work0;
        memcpy(d->qpos, h->snap, (size_t)nq * sizeof *d->qpos);
        memcpy(d->qvel, h->snap + nq, (size_t)nv * sizeof *d->qvel);
        rk4_step(h, len);
        if (len == hi)
            return hi;
        if (change_pending(h, w0))
            hi = len;
        else
            lo = len;
    }
}

int horse_mj_run(horse_mj *h, double t_end, horse_sample_fn on_sample, horse_event_fn on_event, void *user,
                 horse_result *out)
{
    const mjModel *m = h->m;
    mjData *d = h->d;
    memset(out, 0, sizeof *out);
    out->status = HORSE_COMPLETED;
    h->on_event = on_event;
    h->user = user;
    horse_mj *outer = active;
    active = h;
    mjcb_control = control_callback;

    mj_resetData(m, d);
    memcpy(d->qpos, h->qpos0, (size_t)m->nq * sizeof *d->qpos);
    memcpy(d->qvel, h->qvel0, (size_t)m->nv * sizeof *d->qvel);
    d->time = 0.0;
    h->disc = h->disc0;
    memset(&h->work, 0, sizeof h->work);
    h->stage = -1;
    h->evaluations = 0;
    evaluate(h);
    for (int i = 0; i < LIMB_COUNT; i++) {
        h->prev_foot_x[i] = foot_x(h, i);
        h->prev_foot_z[i] = foot_z(h, i);
    }
    whole w;
    whole_body(h, 0, &w);
    double e0 = mechanical_energy(h, &w);
    double x0 = w.com[0];

    const double step = h->cfg.sim.fixed_step;
    /* As horse_sim: without a sampler, stop for the fall check every 10 ms. */
    const double dt = on_sample ? h->cfg.sim.output_interval : 0.01;
    long k = 0, steps = 0;
    horse_sample smp;
    for (;;) {
        double t = d->time;
        /* A check point is the step boundary nearest each multiple of dt
         * (located mode: steps land on them). */
        double slack = h->locate_window > 0.0 ? 1e-9 : 0.5 * step;
        int due = t >= k * dt - slack;
        int last = t >= t_end - slack;
        if (due || last) {
            if (on_sample)
                evaluate(h);
            whole_body(h, 0, &w);
            out->t_end = t;
            out->distance = w.com[0] - x0;
            if (fell(h, out->reason, sizeof out->reason)) {
                out->status = HORSE_FELL;
                break;
            }
            if (on_sample && due) {
                fill_sample(h, e0, &smp);
                if (on_sample(&smp, user)) {
                    out->status = HORSE_STOPPED;
                    snprintf(out->reason, sizeof out->reason, "stopped by the caller");
                    break;
                }
            }
            while (k * dt < t + slack)
                k++;
        }
        if (last)
            break;
        double dt_step = step;
        if (h->locate_window > 0.0) {
            /* Located mode steps land on every check point and on t_end. */
            double next = fmin(k * dt, t_end);
            if (next - t < step + 0.5 * h->locate_window)
                dt_step = next - t;
        }
        advance(h, dt_step);
        steps++;
        step_boundary(h);
    }
    h->m->opt.timestep = step;
    out->events = h->disc.events;
    out->steps = steps;
    out->realizations = h->evaluations;
    out->mean_speed = out->t_end > 0 ? out->distance / out->t_end : 0.0;
    active = outer;
    h->on_event = NULL;
    h->user = NULL;
    return out->status;
}
