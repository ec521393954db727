/* Contact metrics: touchdown velocity, retraction lead, force peaks,
 * friction demand, impulses and slip per stance (experiments/lib/contact_metrics.h). */
#include "contact_metrics.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int contact_meter_init(contact_meter *m, double body_weight, double after, double ground_c_z,
                       char *err, size_t errlen)
{
    memset(m, 0, sizeof *m);
    if (!(body_weight > 0) || !isfinite(body_weight)) {
        snprintf(err, errlen, "contact metrics: body weight %g N is not positive", body_weight);
        return -1;
    }
    if (!(ground_c_z >= 0) || !isfinite(ground_c_z)) {
        snprintf(err, errlen, "contact metrics: ground damping %g N s/m is negative",
                 ground_c_z);
        return -1;
    }
    m->body_weight = body_weight;
    m->after = after;
    m->ground_c_z = ground_c_z;
    return 0;
}

void contact_meter_free(contact_meter *m)
{
    for (int i = 0; i < LIMB_COUNT; i++) {
        free(m->limb[i].t);
        free(m->limb[i].fx);
        free(m->limb[i].fz);
    }
    free(m->stances);
    memset(m, 0, sizeof *m);
}

static int grow(double **p, size_t cap)
{
    double *q = realloc(*p, cap * sizeof *q);
    if (!q)
        return -1;
    *p = q;
    return 0;
}

static int push_sample(struct contact_limb_state *L, double t, double fx, double fz)
{
    if (L->n == L->cap) {
        size_t cap = L->cap ? 2 * L->cap : 1024;
        if (grow(&L->t, cap) || grow(&L->fx, cap) || grow(&L->fz, cap))
            return -1;
        L->cap = cap;
    }
    L->t[L->n] = t;
    L->fx[L->n] = fx;
    L->fz[L->n] = fz;
    L->n++;
    return 0;
}

/* Integral of max(f, 0) (sign +1) or min(f, 0) (sign -1) over [t0, t1] of
 * the straight line from f0 to f1: exact, split where it crosses zero. */
static double part(double t0, double f0, double t1, double f1, int sign)
{
    double a = sign * f0, b = sign * f1, dt = t1 - t0;
    if (a >= 0 && b >= 0)
        return sign * 0.5 * (a + b) * dt;
    if (a <= 0 && b <= 0)
        return 0.0;
    double pos = a > 0 ? a : b, neg = a > 0 ? b : a;
    double w = pos / (pos - neg);     /* the positive share of the interval */
    return sign * 0.5 * pos * w * dt;
}

/* The stance's force measures from its samples (L->t, fx, fz). */
static void measure_forces(const contact_meter *m, const struct contact_limb_state *L,
                           contact_stance *s)
{
    double t_impact = s->t_touchdown + CONTACT_IMPACT_FRACTION * (s->t_liftoff - s->t_touchdown);
    double load = CONTACT_LOAD_FRACTION * m->body_weight;
    s->impact_fz = s->stance_fz = s->friction = NAN;
    s->impulse_x = s->impulse_z = s->braking = s->propulsive = 0.0;
    s->n_samples = (int)L->n;
    for (size_t k = 0; k < L->n; k++) {
        double *peak = L->t[k] <= t_impact ? &s->impact_fz : &s->stance_fz;
        if (!(L->fz[k] <= *peak))   /* also takes the first value over NAN */
            *peak = L->fz[k];
        if (L->fz[k] > load) {
            double mu = fabs(L->fx[k]) / L->fz[k];
            if (!(mu <= s->friction))
                s->friction = mu;
        }
    }
    if (L->n == 0) {
        s->impulse_ratio = NAN;
        return;
    }
    /* Pieces: the first force held back to touchdown, the samples' trapezoids,
     * a straight line to zero at lift-off. */
    size_t n = L->n;
    for (size_t k = 0; k <= n; k++) {
        double t0, x0, z0, t1, x1, z1;
        if (k == 0) {
            t0 = s->t_touchdown;
            x0 = L->fx[0];
            z0 = L->fz[0];
        } else {
            t0 = L->t[k - 1];
            x0 = L->fx[k - 1];
            z0 = L->fz[k - 1];
        }
        if (k == n) {
            t1 = s->t_liftoff;
            x1 = z1 = 0.0;
        } else {
            t1 = L->t[k];
            x1 = L->fx[k];
            z1 = L->fz[k];
        }
        if (t1 <= t0)
            continue;
        s->impulse_z += 0.5 * (z0 + z1) * (t1 - t0);
        s->braking += part(t0, x0, t1, x1, -1);
        s->propulsive += part(t0, x0, t1, x1, +1);
    }
    s->impulse_x = s->braking + s->propulsive;
    s->impulse_ratio = s->impulse_z > 0 ? fabs(s->impulse_x) / s->impulse_z : NAN;
}

/* End the limb's stance: count it if it lifted off and began after `after`. */
static void close_stance(contact_meter *m, int limb)
{
    struct contact_limb_state *L = &m->limb[limb];
    if (!L->open)
        return;
    contact_stance *s = &L->cur;
    if (L->lifted && s->t_touchdown >= m->after) {
        if (L->need_velocity)
            s->td_vx = s->td_vz = NAN;   /* the stance ended before any sample */
        s->touchdown_fz = m->ground_c_z > 0 && isfinite(s->td_vz)
                              ? m->ground_c_z * fmax(0.0, -s->td_vz)
                              : NAN;
        /* The model's values at the lift-off when a sample after it was seen (they do
         * not depend on the output rate), else the last sample's in contact. */
        s->slip = L->n > 0 || L->have_lo ? fabs(L->last_slip) : NAN;
        s->slid = L->n > 0 || L->have_lo ? L->last_slid : NAN;
        measure_forces(m, L, s);
        if (m->n_stances == m->cap_stances) {
            size_t cap = m->cap_stances ? 2 * m->cap_stances : 256;
            contact_stance *q = realloc(m->stances, cap * sizeof *q);
            if (!q) {
                m->out_of_memory = 1;
                L->open = 0;
                return;
            }
            m->stances = q;
            m->cap_stances = cap;
        }
        m->stances[m->n_stances++] = *s;
    }
    L->open = L->lifted = L->need_velocity = 0;
    L->n = 0;
}

void contact_meter_event(int kind, int limb, double t, void *user)
{
    contact_meter *m = user;
    if (limb < 0 || limb >= LIMB_COUNT)
        return;
    struct contact_limb_state *L = &m->limb[limb];
    int in_ground = L->open && !L->lifted;
    switch (kind) {
    case HORSE_EV_TOUCHDOWN:
        close_stance(m, limb);  /* a stance too short for a sample, or one never lifted off */
        memset(&L->cur, 0, sizeof L->cur);
        L->cur.limb = limb;
        L->cur.t_touchdown = t;
        L->cur.t_liftoff = NAN;
        L->cur.retract_lead = L->retract_pending ? t - L->t_retract : NAN;
        L->retract_pending = 0;
        L->open = 1;
        L->need_velocity = 1;
        L->n = 0;
        L->last_slip = L->last_slid = 0.0;
        L->have_lo = 0;
        break;
    case HORSE_EV_LIFTOFF:
        if (in_ground) {
            L->lifted = 1;
            L->cur.t_liftoff = t;
        }
        break;
    case HORSE_EV_RETRACT:
        /* Only a retraction that starts in the air leads a touchdown (the
         * controller may also report one for a foot already down). */
        L->t_retract = t;
        L->retract_pending = !in_ground;
        break;
    default:
        break;
    }
}

int contact_meter_sample(const horse_sample *s, void *user)
{
    contact_meter *m = user;
    for (int i = 0; i < LIMB_COUNT; i++) {
        struct contact_limb_state *L = &m->limb[i];
        if (!L->open)
            continue;
        if (L->need_velocity) {
            /* The sample carries the velocity of the latest touchdown, this one. */
            L->cur.td_vx = s->td_vx[i];
            L->cur.td_vz = s->td_vz[i];
            L->need_velocity = 0;
        }
        if (L->lifted) {
            L->last_slip = s->lo_slip[i];
            L->last_slid = s->lo_slid[i];
            L->have_lo = 1;
            close_stance(m, i);
            continue;
        }
        if (s->contact[i] && s->t >= L->cur.t_touchdown) {
            if (push_sample(L, s->t, s->fx[i], s->fz[i]) != 0) {
                m->out_of_memory = 1;
                return 1;
            }
            L->last_slip = s->slip[i];
            L->last_slid = s->slid[i];
        }
    }
    return m->out_of_memory;
}

static void stat_add(contact_stat *st, double v)
{
    if (!isfinite(v))
        return;
    if (st->n == 0) {
        st->mean = 0.0;
        st->min = st->max = v;
    }
    st->mean += v;
    st->min = fmin(st->min, v);
    st->max = fmax(st->max, v);
    st->n++;
}

static void stat_init(contact_stat *st)
{
    st->mean = st->min = st->max = NAN;
    st->n = 0;
}

static void stat_end(contact_stat *st)
{
    if (st->n > 0)
        st->mean /= st->n;
}

/* Every statistic of a summary, for the loops that treat them alike. */
#define N_STATS 12
static void stats_of(contact_limb_summary *o, contact_stat *all[N_STATS])
{
    contact_stat *list[N_STATS] = { &o->td_vx, &o->td_vz, &o->retract_lead,
                                    &o->touchdown_fz_bw, &o->impact_fz_bw, &o->stance_fz_bw,
                                    &o->friction, &o->impulse_ratio, &o->braking_bw_s,
                                    &o->propulsive_bw_s, &o->slip, &o->slid };
    memcpy(all, list, sizeof list);
}

int contact_meter_finish(contact_meter *m, contact_limb_summary out[LIMB_COUNT], char *err,
                         size_t errlen)
{
    for (int i = 0; i < LIMB_COUNT; i++)
        if (m->limb[i].lifted)
            close_stance(m, i);
    if (m->out_of_memory) {
        snprintf(err, errlen, "contact metrics: out of memory");
        return -1;
    }
    for (int i = 0; i < LIMB_COUNT; i++) {
        contact_limb_summary *o = &out[i];
        memset(o, 0, sizeof *o);
        contact_stat *all[N_STATS];
        stats_of(o, all);
        for (int j = 0; j < N_STATS; j++)
            stat_init(all[j]);
    }
    double bw = m->body_weight;
    for (size_t k = 0; k < m->n_stances; k++) {
        const contact_stance *s = &m->stances[k];
        contact_limb_summary *o = &out[s->limb];
        o->stances++;
        o->from_retraction += isfinite(s->retract_lead);
        stat_add(&o->td_vx, s->td_vx);
        stat_add(&o->td_vz, s->td_vz);
        stat_add(&o->retract_lead, s->retract_lead);
        stat_add(&o->touchdown_fz_bw, s->touchdown_fz / bw);
        stat_add(&o->impact_fz_bw, s->impact_fz / bw);
        stat_add(&o->stance_fz_bw, s->stance_fz / bw);
        stat_add(&o->friction, s->friction);
        stat_add(&o->impulse_ratio, s->impulse_ratio);
        stat_add(&o->braking_bw_s, s->braking / bw);
        stat_add(&o->propulsive_bw_s, s->propulsive / bw);
        stat_add(&o->slip, s->slip);
        stat_add(&o->slid, s->slid);
    }
    for (int i = 0; i < LIMB_COUNT; i++) {
        contact_limb_summary *o = &out[i];
        contact_stat *all[N_STATS];
        stats_of(o, all);
        for (int j = 0; j < N_STATS; j++)
            stat_end(all[j]);
    }
    return 0;
}
