/* Pseudo-arclength continuation of the stride map (continuation.h). */
#define _POSIX_C_SOURCE 200809L
#include "continuation.h"

#include <math.h>
#include <string.h>

#include "interrupt.h"
#include "status.h"

static void set_speed(void *user, double u)
{
    cont_ctx *c = user;
    horse_gait g = family_at(c->fam, u);
    horse_sim_set_gait(c->map.sim, &g);
}

/* Weights of the arclength norm: the parameter in m/s, the state by its
 * root-mean-square change (units mixed, SI). */
static double weight(int i) { return i == CONT_SECTION_DIM ? 1.0 : 1.0 / CONT_SECTION_DIM; }

static void as_z(const branch_point *p, double *z)
{
    memcpy(z, p->x0, sizeof p->x0);
    z[CONT_SECTION_DIM] = p->u;
}

void cont_lead_multiplier(const shoot_result *r, double *re, double *im)
{
    *re = *im = 0.0;
    for (int j = 0; j < r->n; j++)
        if (j != r->trivial) {
            *re = r->re[j];
            *im = fabs(r->im[j]);
            return;
        }
}

static void fill_point(branch_point *pt, double u, const double *x, double period,
                       const shoot_result *r, horse_sim *sim, const stride_map *m)
{
    pt->u = u;
    memcpy(pt->x0, x, sizeof pt->x0);
    pt->period = period;
    pt->residual = fmax(r->residual, r->phase_residual);
    pt->iterations = r->iterations;
    pt->jacobians = r->jacobians;
    pt->max_modulus = r->max_modulus;
    cont_lead_multiplier(r, &pt->lead_re, &pt->lead_im);
    pt->speed = stride_map_mean_speed(m, sim, x, period);
}

const char *cont_crossing_kind(const branch_point *p)
{
    if (p->lead_im > 1e-9)
        return "a complex pair (the signature of a Neimark-Sacker bifurcation)";
    return p->lead_re < 0 ? "a real multiplier beyond -1 (the signature of a period doubling)"
                          : "a real multiplier beyond +1 (the signature of a fold)";
}

/* The Jacobian storage for the current map: made when there is none, made anew
 * when renew (a segment's dimension changed). */
static int jacobian_for_map(cont_run *b, int renew)
{
    if (b->J && !renew)
        return ANALYSIS_OK;
    shoot_jacobian_free(b->J);
    shoot_problem p = stride_map_problem(&b->ctx.map);
    b->J = shoot_jacobian_new(&p);
    if (!b->J) {
        snprintf(b->err, sizeof b->err, "out of memory");
        return ANALYSIS_FAILED;
    }
    return ANALYSIS_OK;
}

int cont_remap(cont_run *b, const double *x0, double u, double period)
{
    stride_map *m = &b->ctx.map;
    horse_state sec;
    stride_map_unpack(&m->tmpl[0], x0, &sec);
    set_speed(&b->ctx, u);
    int old_dim[STRIDE_MAP_MAX_CUTS];
    memcpy(old_dim, m->dim, sizeof old_dim);
    int rc = stride_map_from_section(m, &sec, period, b->x);
    if (rc != ANALYSIS_OK) {
        snprintf(b->err, sizeof b->err, "%s", m->err);
        return rc;
    }
    return jacobian_for_map(b, memcmp(old_dim, m->dim, sizeof old_dim) != 0);
}

int cont_first_point(cont_run *b, double u, branch_point *pt)
{
    int member = family_member(b->fam, u);
    if (member < 0) {
        snprintf(b->err, sizeof b->err, "%g m/s is not the speed of any member of the family", u);
        return ANALYSIS_BAD_INPUT;
    }
    char err[512];
    horse_sim *fast = horse_sim_create(&b->fam->cfg[member], err, sizeof err);
    if (!fast) {
        snprintf(b->err, sizeof b->err, "%s: %s", b->fam->path[member], err);
        return ANALYSIS_BAD_INPUT;
    }
    stride_map *m = &b->ctx.map;
    double period, delta;
    set_speed(&b->ctx, u);
    int rc = stride_map_reference(m, fast, b->set.transient, 1, b->x, &period, &delta);
    horse_sim_destroy(fast);
    if (rc != ANALYSIS_OK)
        snprintf(b->err, sizeof b->err, "%s", m->err);
    if (rc != ANALYSIS_OK || !pt)
        return rc;
    rc = jacobian_for_map(b, 1);
    if (rc != ANALYSIS_OK)
        return rc;
    shoot_problem p = stride_map_problem(m);
    shoot_result r;
    if (shoot_solve(&p, &b->o, b->J, b->x, &period, &r)) {
        snprintf(b->err, sizeof b->err, "%s: no periodic orbit to start from: %s",
                 b->fam->path[member], r.message);
        return interrupt_signal() ? 128 + interrupt_signal() : ANALYSIS_FAILED;
    }
    if (p.dim[0] != CONT_SECTION_DIM) {
        snprintf(b->err, sizeof b->err, "the section state has %d entries, not %d", p.dim[0],
                 CONT_SECTION_DIM);
        return ANALYSIS_FAILED;
    }
    fill_point(pt, u, b->x, period, &r, b->sim, m);
    return ANALYSIS_OK;
}

int cont_step(cont_run *b, const branch_point *older, const branch_point *prev, double ds,
              double dir, branch_point *pt)
{
    stride_map *m = &b->ctx.map;
    double z0[CONT_SECTION_DIM + 1], z1[CONT_SECTION_DIM + 1], t[CONT_SECTION_DIM + 1];
    double a[CONT_SECTION_DIM + 1], pred[CONT_SECTION_DIM + 1];
    as_z(prev, z1);
    if (older) {
        as_z(older, z0);
        double norm = 0.0;
        for (int i = 0; i <= CONT_SECTION_DIM; i++) {
            t[i] = z1[i] - z0[i];
            norm += weight(i) * t[i] * t[i];
        }
        norm = sqrt(norm);
        for (int i = 0; i <= CONT_SECTION_DIM; i++) {
            t[i] /= norm;
            a[i] = weight(i) * t[i];
            pred[i] = z1[i] + ds * t[i];
        }
    } else {
        memcpy(pred, z1, sizeof pred);
        pred[CONT_SECTION_DIM] += dir * ds;
    }
    double u = pred[CONT_SECTION_DIM], period = prev->period;
    if (cont_remap(b, pred, u, period) != ANALYSIS_OK) {
        static const char what[] = "the predicted start does not make a stride of the "
                                   "same discrete states: ";
        size_t w = sizeof what - 1, len = strnlen(b->err, sizeof b->err - 1 - w);
        memmove(b->err + w, b->err, len);    /* the map's message after what */
        memcpy(b->err, what, w);
        b->err[w + len] = '\0';
        return 1;
    }
    shoot_problem p = stride_map_problem(m);
    shoot_result r;
    int rc;
    if (older) {
        shoot_arclength arc = {set_speed, a, z1, ds, 1e-4};
        rc = shoot_solve_arclength(&p, &b->o, &arc, b->J, b->x, &period, &u, &r);
    } else {
        rc = shoot_solve(&p, &b->o, b->J, b->x, &period, &r);
    }
    if (rc) {
        snprintf(b->err, sizeof b->err, "%s", r.message);
        return 1;
    }
    fill_point(pt, u, b->x, period, &r, b->sim, m);
    return 0;
}

int cont_follow(cont_run *b, branch_point *pts, int *n, int max_points, double to, double dir,
                double ds, const cont_report *rep, int *ended)
{
    *ended = 0;
    while (*n < max_points && dir * (pts[*n - 1].u - to) < 0) {
        int ok = 0;
        double h = ds;
        for (int tries = 0; tries <= CONT_RETRIES && !ok; tries++, h *= 0.5) {
            if (interrupt_signal())
                break;
            ok = cont_step(b, *n >= 2 ? &pts[*n - 2] : NULL, &pts[*n - 1], h, dir, &pts[*n]) == 0;
            if (!ok && rep->failed_step)
                rep->failed_step(rep->user, *n - 1, h, b->err);
        }
        if (interrupt_signal())
            return 128 + interrupt_signal();
        if (!ok) {
            *ended = 1;
            return ANALYSIS_OK;
        }
        (*n)++;
        int rc = rep->point ? rep->point(rep->user, *n) : ANALYSIS_OK;
        if (rc)
            return rc;
    }
    return ANALYSIS_OK;
}

cont_settings cont_default_settings(void)
{
    cont_settings s = {8, 1e-8, 20.0, 12, NULL};
    return s;
}

int cont_open(cont_run *b, const family *fam, const cont_settings *s)
{
    memset(b, 0, sizeof *b);
    b->fam = fam;
    b->set = *s;
    horse_config cfg = stride_map_at_accuracy(&fam->cfg[0], s->accuracy);
    char err[512];
    b->sim = horse_sim_create(&cfg, err, sizeof err);
    if (!b->sim) {
        snprintf(b->err, sizeof b->err, "%s: %s", fam->path[0], err);
        return ANALYSIS_BAD_INPUT;
    }
    b->ctx.fam = fam;
    b->ctx.map.sim = b->sim;
    b->ctx.map.m = s->segments;
    shoot_default_options(&b->o);
    b->o.log = s->newton_log;
    b->o.tol = 100 * s->accuracy;
    b->o.max_iter = s->max_iter;
    b->o.fd_step = b->o.fd_time = CONT_FD_STEP;
    b->o.stall_ratio = 0.5;
    b->o.final_jacobian = 1;
    return ANALYSIS_OK;
}

void cont_close(cont_run *b)
{
    shoot_jacobian_free(b->J);
    horse_sim_destroy(b->sim);
    b->J = NULL;
    b->sim = NULL;
}
