/* The plant of both engines but the ground (model/plant.h): the one-sided
 * spring-damper, the slider stops, the DRIVE_HOLD servos, the efforts of
 * one state, the fall test and the energy book. Every expression keeps the
 * order it had in horse_sim.cpp, so the results are the same to the bit. */
#include "plant.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

plant_one_sided plant_one_sided_force(double k, double c, double d, double d_rate)
{
    plant_one_sided r = {0.0, 0.0, 0.0};
    if (d <= 0.0)
        return r;
    /* max(0, k d + c d'), as std::max(0.0, .) returns it */
    double f = k * d + c * d_rate;
    r.force = 0.0 < f ? f : 0.0;
    r.elastic = 0.5 * k * d * d;
    /* Elastic energy released minus work delivered to the body. */
    r.loss_rate = d_rate * (r.force - k * d);
    return r;
}

void plant_hold_capture(const horse_sensors *in, plant_hold *hold)
{
    for (int i = 0; i < LIMB_COUNT; i++) {
        hold->angle[i] = in->limb_angle[i];
        hold->length[i] = in->leg_length[i];
    }
    hold->back = in->back_angle;
    hold->neck = in->neck_angle;
}

/* The actuators' efforts for c->sim.drive. */
static void drive(const horse_config *c, const horse_control_state *ctrl, const plant_hold *hold,
                  const horse_sensors *in, horse_commands *cmd)
{
    memset(cmd, 0, sizeof *cmd);
    if (c->sim.drive == DRIVE_GALLOP) {
        control_commands(&c->control, &c->gait, ctrl, in, cmd);
    } else if (c->sim.drive == DRIVE_HOLD) {
        /* Stiff joint holds for standing tests: near-rigid, well damped. */
        const double kr = 2e4, cr = 500, kl = 2e5, cl = 2000;
        for (int i = 0; i < LIMB_COUNT; i++) {
            cmd->hip_torque[i] = -kr * (in->limb_angle[i] - hold->angle[i]) - cr * in->limb_rate[i];
            cmd->leg_force[i] = -kl * (in->leg_length[i] - hold->length[i]) - cl * in->leg_rate[i];
        }
        cmd->back_torque = -kr * (in->back_angle - hold->back) - cr * in->back_rate;
        cmd->neck_torque = -kr * (in->neck_angle - hold->neck) - cr * in->neck_rate;
    }
}

void plant_efforts_at(const horse_config *c, const horse_control_state *ctrl, const plant_hold *hold,
                      const horse_sensors *in, double k_scale, double mu, const double anchor_x[LIMB_COUNT],
                      const plant_foot foot[LIMB_COUNT], plant_efforts *e)
{
    const horse_body_params *b = &c->body;
    const horse_ground_params *g = &c->ground;
    drive(c, ctrl, hold, in, &e->cmd);
    e->elastic = e->ground_loss_rate = e->stop_loss_rate = e->friction_loss_rate = 0.0;
    for (int i = 0; i < LIMB_COUNT; i++) {
        /* Slider stops: push back into [min, max] only. */
        plant_one_sided lo = plant_one_sided_force(b->stop_stiffness, b->stop_damping,
                                                   b->leg_min_length - in->leg_length[i], -in->leg_rate[i]);
        plant_one_sided hi = plant_one_sided_force(b->stop_stiffness, b->stop_damping,
                                                   in->leg_length[i] - b->leg_max_length, in->leg_rate[i]);
        e->stop_force[i] = lo.force - hi.force;
        e->elastic += lo.elastic + hi.elastic;
        e->stop_loss_rate += lo.loss_rate + hi.loss_rate;

        e->foot_fx[i] = e->foot_fz[i] = e->stick_fx[i] = e->anchor_v[i] = 0.0;
        if (!g->enabled || !in->contact[i])
            continue;
        plant_ground_force f;
        plant_ground_foot(g, k_scale, mu, &foot[i], anchor_x[i], &f);
        e->foot_fz[i] = f.fz;
        e->stick_fx[i] = f.stick_fx;
        e->anchor_v[i] = f.anchor_v;
        e->foot_fx[i] = f.fx;
        e->elastic += f.elastic;
        e->ground_loss_rate += f.loss_rate;
        e->friction_loss_rate += f.friction_loss_rate;
    }
}

int plant_fell(const horse_config *c, int finite, plant_height_fn height, const void *engine, double pitch,
               const double limb_angle[LIMB_COUNT], char *why, size_t n)
{
    const horse_body_params *b = &c->body;
    if (!finite) {
        snprintf(why, n, "the state is not finite");
        return 1;
    }
    /* Without ground or controller (physics tests) a tumble is no fall. */
    if (!c->ground.enabled || c->sim.drive != DRIVE_GALLOP)
        return 0;
    /* The trunk's outline (its corners and the nose). */
    const struct {
        int segment;
        double x, z;
        const char *name;
    } pts[] = {
        {PLANT_RUMP, -b->rump_length, -b->trunk_depth / 2, "the rump"},
        {PLANT_RUMP, -b->rump_length, b->trunk_depth / 2, "the rump"},
        {PLANT_BODY, 0, -b->trunk_depth / 2, "the belly"},
        {PLANT_BODY, b->body_length, -b->trunk_depth / 2, "the chest"},
        {PLANT_BODY, b->body_length, b->trunk_depth / 2, "the withers"},
        {PLANT_HEAD, b->nose_x, b->nose_z, "the head"},
    };
    for (size_t k = 0; k < sizeof pts / sizeof pts[0]; k++)
        if (height(engine, pts[k].segment, pts[k].x, pts[k].z) < 0) {
            snprintf(why, n, "%s touched the ground", pts[k].name);
            return 1;
        }
    if (fabs(pitch) > 1.2) {
        snprintf(why, n, "body pitch %.2f rad is beyond +-1.2 rad", pitch);
        return 1;
    }
    for (int i = 0; i < LIMB_COUNT; i++)
        if (fabs(limb_angle[i]) > 2.0) {
            snprintf(why, n, "%s limb angle %.2f rad is beyond +-2 rad (the leg spun)", control_limb_name(i),
                     limb_angle[i]);
            return 1;
        }
    return 0;
}

void plant_book_rates(double w, const plant_efforts *e, const horse_sensors *in, plant_book *out)
{
    for (int i = 0; i < LIMB_COUNT; i++) {
        out->hip[i] = w * e->cmd.hip_torque[i] * in->limb_rate[i];
        out->leg[i] = w * e->cmd.leg_force[i] * in->leg_rate[i];
    }
    out->back = w * e->cmd.back_torque * in->back_rate;
    out->neck = w * e->cmd.neck_torque * in->neck_rate;
    out->ground_loss = w * e->ground_loss_rate;
    out->stop_loss = w * e->stop_loss_rate;
    out->friction_loss = w * e->friction_loss_rate;
}

void plant_book_add(plant_book *book, const plant_book *add)
{
    for (int i = 0; i < LIMB_COUNT; i++) {
        book->hip[i] += add->hip[i];
        book->leg[i] += add->leg[i];
    }
    book->back += add->back;
    book->neck += add->neck;
    book->ground_loss += add->ground_loss;
    book->stop_loss += add->stop_loss;
    book->friction_loss += add->friction_loss;
}

void plant_book_sample(const plant_book *book, double lost_elastic, double injected, double kinetic,
                       double gravity, double elastic, double e0, horse_sample *o)
{
    o->work_actuators = 0;
    for (int i = 0; i < LIMB_COUNT; i++) {
        o->work_hip[i] = book->hip[i];
        o->work_leg[i] = book->leg[i];
        o->work_actuators += o->work_hip[i] + o->work_leg[i];
    }
    o->work_back = book->back;
    o->work_neck = book->neck;
    o->work_actuators += o->work_back + o->work_neck;
    o->dissipated_ground = book->ground_loss + lost_elastic;
    o->dissipated_stops = book->stop_loss;
    o->dissipated_friction = book->friction_loss;
    o->e_kinetic = kinetic;
    o->e_gravity = gravity;
    o->e_elastic = elastic;
    o->energy_balance = (o->e_kinetic + o->e_gravity + o->e_elastic - e0) -
                        (o->work_actuators - o->dissipated_ground - o->dissipated_stops -
                         o->dissipated_friction) -
                        injected;
}
