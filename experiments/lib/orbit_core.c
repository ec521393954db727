/* The gallop's limit cycle by multiple shooting (orbit_core.h, docs/orbit.md). */
#define _POSIX_C_SOURCE 200809L

#include "orbit_core.h"

#include <math.h>
#include <string.h>

#include "interrupt.h"
#include "status.h"

void orbit_default_options(orbit_options *o)
{
    memset(o, 0, sizeof *o);
    o->segments = ORBIT_SEGMENTS;
    o->max_iter = ORBIT_MAX_ITER;
    o->average = 1;
    o->strides = 1;
    o->tol = ORBIT_TOL;
    o->accuracy = ORBIT_ACCURACY;
    o->coarse_accuracy = ORBIT_COARSE_ACCURACY;
    o->transient = ORBIT_TRANSIENT_S;
    /* 1e-5, not smaller: the return map has kinks (see docs/orbit.md); at
     * 1e-6 the dominant multiplier came out 0.01 below what simulated
     * disturbances show, at 1e-5 it matched them. */
    o->fd_step = ORBIT_FD_STEP;
}

int orbit_check_autonomous(const horse_config *cfg, char *err, size_t errlen)
{
    if (cfg->sim.drive != DRIVE_GALLOP) {
        snprintf(err, errlen, "sim.drive must be gallop");
        return ANALYSIS_BAD_INPUT;
    }
    if (cfg->ground.change_time >= 0) {
        snprintf(err, errlen, "ground.change_time is set, so the run is not "
                              "autonomous and has no periodic orbit");
        return ANALYSIS_BAD_INPUT;
    }
    return ANALYSIS_OK;
}

/* The reference pass and the two shooting stages. */
int orbit_solve(const orbit_options *a, const horse_config *cfg, orbit_solution *sol,
                char *msg, size_t msglen)
{
    /* Three simulators: the gait's own accuracy for the transient, and the
     * two shooting stages. */
    horse_config fine = stride_map_at_accuracy(cfg, a->accuracy);
    horse_config coarse = stride_map_at_accuracy(cfg, a->coarse_accuracy);
    char err[512];
    int rc;
    horse_sim *sim_fine = horse_sim_create(&fine, err, sizeof err);
    horse_sim *sim_coarse = sim_fine ? horse_sim_create(&coarse, err, sizeof err) : NULL;
    horse_sim *sim_fast = sim_coarse ? horse_sim_create(cfg, err, sizeof err) : NULL;
    stride_map *c = &sol->c;
    double *x = sol->x;
    shoot_result *res = &sol->res;
    shoot_jacobian *J = NULL;
    double period = 0;
    if (!sim_fast) {
        snprintf(msg, msglen, "%s: %s", a->gait, err);
        rc = ANALYSIS_BAD_INPUT;
        goto done;
    }
    memset(c, 0, sizeof *c);
    c->m = a->segments;
    c->strides = a->strides;
    c->sim = sim_coarse;
    rc = stride_map_reference(c, sim_fast, a->transient, a->average, x, &period, &sol->delta);
    if (rc != ANALYSIS_OK) {
        snprintf(msg, msglen, "%s", c->err);
        goto done;
    }

    shoot_problem p = stride_map_problem(c);
    J = shoot_jacobian_new(&p);
    if (!J) {
        snprintf(msg, msglen, "out of memory");
        rc = ANALYSIS_FAILED;
        goto done;
    }
    /* Stage 1, coarse: cheap Jacobians, central differences above the
     * integrator's noise. It runs to 1e-6, but stops below 1e-5 rather than
     * take a new Jacobian: the coarse flow's own error puts 2e-6 to 5e-6 into
     * the residual (docs/orbit.md), and stage 2's chord steps go on from there. */
    shoot_options o;
    shoot_default_options(&o);
    o.log = a->log;
    o.tol = fmax(a->tol, 1e-6);
    o.stale_tol = fmax(a->tol, 1e-5);
    o.max_iter = a->max_iter;
    o.fd_step = o.fd_time = 1e-5;
    o.final_jacobian = 0;
    if (a->log)
        fprintf(a->log, "%s: stage 1, accuracy %g\n", a->name, a->coarse_accuracy);
    if (shoot_solve(&p, &o, J, x, &period, res)) {
        rc = interrupt_signal() ? 128 + interrupt_signal() : ANALYSIS_FAILED;
        snprintf(msg, msglen, "%s: no periodic orbit at accuracy %g: %s", a->gait,
                 a->coarse_accuracy, res->message);
        goto done;
    }
    sol->coarse_steps = res->iterations;
    if (a->log)
        fprintf(a->log, "%s: stage 1 multipliers (Jacobian at accuracy %g, step 1e-5, "
                        "not at the final orbit): max_modulus %.6f, leading %+.6f %+.6fi\n",
                a->name, a->coarse_accuracy, res->max_modulus, res->re[res->trivial == 0 ? 1 : 0],
                res->im[res->trivial == 0 ? 1 : 0]);
    /* Stage 2, fine: chord steps on the coarse Jacobian, then the
     * multipliers from a Jacobian at the converged orbit. */
    c->sim = sim_fine;
    o.tol = a->tol;
    o.stale_tol = 0.0;
    o.fd_step = o.fd_time = a->fd_step;
    o.central = 1;
    o.stall_ratio = 0.5;
    o.final_jacobian = 1;
    if (a->log)
        fprintf(a->log, "%s: stage 2, accuracy %g\n", a->name, a->accuracy);
    if (shoot_solve(&p, &o, J, x, &period, res)) {
        rc = interrupt_signal() ? 128 + interrupt_signal() : ANALYSIS_FAILED;
        snprintf(msg, msglen, "%s: no periodic orbit to %g at accuracy %g: %s", a->gait, a->tol,
                 a->accuracy, res->message);
        goto done;
    }
    sol->speed = stride_map_mean_speed(c, sim_fine, x, period);
    rc = ANALYSIS_OK;
done:
    c->sim = NULL;
    shoot_jacobian_free(J);
    horse_sim_destroy(sim_fast);
    horse_sim_destroy(sim_coarse);
    horse_sim_destroy(sim_fine);
    return rc;
}

void orbit_regress_options(orbit_options *a, const char *gait, double accuracy)
{
    orbit_default_options(a);
    a->gait = gait;
    a->accuracy = accuracy;
    /* From 6.4 m/s the gaits circle an unstable cycle (docs/orbit.md): one
     * stride is too far from it for Newton, the mean of 40 is near enough,
     * and at 6.4 m/s only with 16 segments. */
    a->transient = ORBIT_REGRESS_TRANSIENT;
    a->average = ORBIT_REGRESS_AVERAGE;
    a->segments = ORBIT_REGRESS_SEGMENTS;
    a->coarse_accuracy = fmax(accuracy, 1e-8);
    /* The residual reaches about 20 times the accuracy (docs/orbit.md): at
     * 1e-9 the default 1e-8 is out of reach. */
    a->tol = fmax(a->tol, 100 * accuracy);
}
