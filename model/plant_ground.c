/* The compliant ground at the point feet (model/plant.h, docs/model.md,
 * "Ground"), for both engines. Every expression keeps the order it had in
 * horse_sim.cpp, so the results are the same to the bit. */
#include "plant.h"

void plant_ground_foot(const horse_ground_params *g, double k_scale, double mu, const plant_foot *f,
                       double anchor_x, plant_ground_force *out)
{
    double kz = g->k_z * k_scale, kx = g->k_x * k_scale;
    plant_one_sided z = plant_one_sided_force(kz, g->c_z, -f->z, -f->vz);
    double dx = f->x - anchor_x;
    out->fz = z.force;
    out->stick_fx = -kx * dx - g->c_x * f->vx;
    /* Coulomb ground: the spring-damper sits in series with a slider that
     * carries at most mu Fz. Where sticking would need more, the force stays
     * on the cone and the anchor moves at the velocity that makes the damper
     * carry it; at the cone's edge that velocity is 0, so stick and slip join
     * continuously. The clamp is std::max(-mu Fz, std::min(mu Fz, fx)), as
     * Simbody's side had it. MuJoCo keeps no sliding anchor and passes
     * mu = 0: the anchor sticks and anchor_v is 0. */
    double fx = out->stick_fx;
    if (mu > 0.0) {
        double hi = mu * z.force, lo = -mu * z.force;
        double m = fx < hi ? fx : hi;
        fx = lo < m ? m : lo;
    }
    double va = mu > 0.0 ? (fx - out->stick_fx) / g->c_x : 0.0;
    double rel = f->vx - va;
    out->anchor_v = va;
    out->fx = fx;
    out->elastic = z.elastic + 0.5 * kx * dx * dx;
    out->loss_rate = z.loss_rate + g->c_x * rel * rel;
    out->friction_loss_rate = -out->fx * va;
}

double plant_ground_liftoff_elastic(const horse_ground_params *g, double k_scale, double foot_x,
                                    double anchor_x)
{
    double dx = foot_x - anchor_x;
    return 0.5 * g->k_x * k_scale * dx * dx;
}

int plant_ground_change(const horse_ground_params *g, double t, const int contact[LIMB_COUNT], int *stage,
                        double *k_scale)
{
    int r = 0;
    if (*stage == 0 && g->change_time >= 0 && t >= g->change_time) {
        *stage = 1;
        r |= PLANT_CHANGE_DUE;
    }
    if (*stage == 1) {
        int airborne = 1;
        for (int i = 0; i < LIMB_COUNT; i++)
            airborne = airborne && !contact[i];
        if (airborne) {
            *k_scale = plant_ground_k_scale(g, 2);
            *stage = 2;
            r |= PLANT_CHANGE_MADE;
        }
    }
    return r;
}

double plant_ground_k_scale(const horse_ground_params *g, int stage)
{
    return stage == 2 ? g->k_after / g->k_z : 1.0;
}
