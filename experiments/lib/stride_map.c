/* The gallop's stride as a shooting problem (see stride_map.h and
 * docs/orbit.md). */
#include "stride_map.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "status.h"
#include "interrupt.h"

#define MAX_EVENTS 4096
#define CUT_MARGIN 1.5e-3        /* s, least distance of a cut from any event of the reference pass */
#define SECTION_MARGIN 0.5e-3    /* s, the same for the section */

/* ------------------------------------------------- the hybrid state vector */

/* Pack the state that decides the future into v, relative to the state's own
 * time and forward position: q without x, u, then per foot in contact its
 * anchor relative to the back pin, per armed clock its time to fire, per
 * stance foot in its lift-off debounce the time since it left the ground.
 * Returns the dimension (it depends on the discrete state). */
int stride_map_pack(const horse_state *s, double *v)
{
    int n = 0;
    for (int i = 0; i < HORSE_NQ; i++)
        if (i != HQ_X)
            v[n++] = s->q[i];
    for (int i = 0; i < HORSE_NQ; i++)
        v[n++] = s->u[i];
    for (int l = 0; l < LIMB_COUNT; l++)
        if (s->contact[l])
            v[n++] = s->anchor_x[l] - s->q[HQ_X];
    if (s->ctrl.hind1_clock_armed)
        v[n++] = s->ctrl.hind1_clock_time - s->t;
    if (s->ctrl.fore1_clock_armed)
        v[n++] = s->ctrl.fore1_clock_time - s->t;
    for (int l = 0; l < LIMB_COUNT; l++)
        if (s->ctrl.phase[l] == PHASE_STANCE && s->ctrl.t_off[l] >= 0.0)
            v[n++] = s->t - s->ctrl.t_off[l];
    return n;
}

void stride_map_disturb(double *v, int n, double eps, int pattern)
{
    unsigned lcg = 12345u;
    for (int i = 0; i < n; i++) {
        lcg = lcg * 1103515245u + 12345u;
        int sign = pattern == 0 ? (i % 2 ? -1 : 1) : ((lcg >> 16) & 1 ? -1 : 1);
        v[i] += sign * eps;
    }
}

/* Shift a state to t = origin and x = 0 (every absolute time and position
 * with it). */
void stride_map_normalize(horse_state *s, double origin)
{
    double dt = origin - s->t, x = s->q[HQ_X];
    s->t = origin;
    s->q[HQ_X] = 0.0;
    for (int l = 0; l < LIMB_COUNT; l++) {
        s->anchor_x[l] -= x;
        if (s->ctrl.t_off[l] >= 0.0)
            s->ctrl.t_off[l] += dt;
        if (s->ctrl.n_retract[l] > 0)
            s->ctrl.t_retract[l] += dt;
    }
    if (s->ctrl.hind1_clock_armed)
        s->ctrl.hind1_clock_time += dt;
    if (s->ctrl.fore1_clock_armed)
        s->ctrl.fore1_clock_time += dt;
}

/* The inverse of pack on a normalized template: the discrete state is the
 * template's, the continuous values v's, at the template's time and x = 0. */
void stride_map_unpack(const horse_state *tmpl, const double *v, horse_state *s)
{
    *s = *tmpl;
    double t0 = tmpl->t;
    s->q[HQ_X] = 0.0;
    int n = 0;
    for (int i = 0; i < HORSE_NQ; i++)
        if (i != HQ_X)
            s->q[i] = v[n++];
    for (int i = 0; i < HORSE_NQ; i++)
        s->u[i] = v[n++];
    for (int l = 0; l < LIMB_COUNT; l++)
        if (s->contact[l])
            s->anchor_x[l] = v[n++];
    if (s->ctrl.hind1_clock_armed)
        s->ctrl.hind1_clock_time = t0 + v[n++];
    if (s->ctrl.fore1_clock_armed)
        s->ctrl.fore1_clock_time = t0 + v[n++];
    for (int l = 0; l < LIMB_COUNT; l++)
        if (s->ctrl.phase[l] == PHASE_STANCE && s->ctrl.t_off[l] >= 0.0)
            s->ctrl.t_off[l] = t0 - v[n++];
}

/* Same discrete state: the modes that select the vector field and the layout. */
int stride_map_same_mode(const horse_state *a, const horse_state *b, char *why, size_t n)
{
    for (int l = 0; l < LIMB_COUNT; l++) {
        const char *name = control_limb_name(l);
        if (a->ctrl.phase[l] != b->ctrl.phase[l]) {
            snprintf(why, n, "%s is in %s, not %s", name, control_phase_name(b->ctrl.phase[l]),
                     control_phase_name(a->ctrl.phase[l]));
            return 0;
        }
        if (a->contact[l] != b->contact[l]) {
            snprintf(why, n, "the %s foot is %s the ground", name,
                     b->contact[l] ? "in" : "out of");
            return 0;
        }
        if ((a->ctrl.t_off[l] >= 0.0) != (b->ctrl.t_off[l] >= 0.0)) {
            snprintf(why, n, "the %s lift-off debounce is %s", name,
                     b->ctrl.t_off[l] >= 0.0 ? "running" : "not running");
            return 0;
        }
    }
    if (a->ctrl.hind1_extended != b->ctrl.hind1_extended ||
        a->ctrl.hind1_clock_armed != b->ctrl.hind1_clock_armed ||
        a->ctrl.fore1_clock_armed != b->ctrl.fore1_clock_armed ||
        a->ctrl.hind2_trigger_armed != b->ctrl.hind2_trigger_armed ||
        a->ctrl.fore2_trigger_armed != b->ctrl.fore2_trigger_armed ||
        a->ground_stage != b->ground_stage) {
        snprintf(why, n, "a controller clock, trigger or flag differs");
        return 0;
    }
    return 1;
}

/* ------------------------------------------------------------ the problem */

static int flow(void *user, int seg, const double *x, double tau, double *y, char *msg,
                size_t n)
{
    stride_map *c = user;
    if (interrupt_signal()) {
        snprintf(msg, n, "interrupted");
        return 1;
    }
    horse_state s, e;
    horse_result r;
    stride_map_unpack(&c->tmpl[seg], x, &s);
    int st = horse_sim_advance(c->sim, &s, tau, HORSE_UNTIL_TIME, &e, NULL, NULL, &r);
    c->evaluations += r.realizations;
    if (st != HORSE_COMPLETED) {
        snprintf(msg, n, "segment %d: %s: %s", seg, horse_status_name(st), r.reason);
        return 1;
    }
    int next = (seg + 1) % c->m;
    char why[160];
    if (!stride_map_same_mode(&c->tmpl[next], &e, why, sizeof why)) {
        snprintf(msg, n, "segment %d ends in another discrete state than the reference pass (%s)",
                 seg, why);
        return 1;
    }
    stride_map_pack(&e, y);
    return 0;
}

static double phase(void *user, const double *x0)
{
    stride_map *c = user;
    horse_state s;
    horse_sample smp;
    stride_map_unpack(&c->tmpl[0], x0, &s);
    horse_sim_describe(c->sim, &s, &smp);
    return smp.foot_z[LIMB_HIND1] - c->section_height;
}

/* ------------------------------------------------------- reference pass */

typedef struct event_log {
    double t[MAX_EVENTS];
    int kind[MAX_EVENTS], limb[MAX_EVENTS];
    int n;
} event_log;

static void log_event(int kind, int limb, double t, void *user)
{
    event_log *e = user;
    if (e->n < MAX_EVENTS) {
        e->t[e->n] = t;
        e->kind[e->n] = kind;
        e->limb[e->n] = limb;
        e->n++;
    }
}

static double nearest_event(const event_log *e, double t)
{
    double d = INFINITY;
    for (int i = 0; i < e->n; i++)
        d = fmin(d, fabs(e->t[i] - t));
    return d;
}

/* The message of a failure, in c->err for the caller to print. */
static void say(stride_map *c, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(c->err, sizeof c->err, fmt, ap);
    va_end(ap);
}

/* Map a simulation status to a status code, with a message. */
static int sim_failure(stride_map *c, const char *what, int status, const horse_result *r)
{
    say(c, "%s: %s (%s at t = %.4f s)", what, r->reason, horse_status_name(status), r->t_end);
    return status == HORSE_FELL ? ANALYSIS_FELL : ANALYSIS_FAILED;
}

/* One stride on c->sim from a hind1 touchdown state: the next hind1
 * touchdown (*next), the stride's events (*ev) and the start of hind1's last
 * retraction before that touchdown (*t_ret). Returns a horse exit status. */
static int one_stride(stride_map *c, const horse_state *td, horse_state *next,
                      event_log *ev, double *t_ret)
{
    horse_result r;
    ev->n = 0;
    int st = horse_sim_advance(c->sim, td, STRIDE_LIMIT, HORSE_UNTIL_HIND1_TOUCHDOWN, next,
                               log_event, ev, &r);
    if (st == HORSE_COMPLETED) {
        say(c, "no hind1 touchdown within %g s of the one at t = %.4f s: not a gallop",
            STRIDE_LIMIT, td->t);
        return ANALYSIS_FAILED;
    }
    if (st != HORSE_STOPPED)
        return sim_failure(c, "the reference pass", st, &r);
    *t_ret = -1;
    for (int k = 0; k < ev->n; k++)
        if (ev->kind[k] == HORSE_EV_RETRACT && ev->limb[k] == LIMB_HIND1)
            *t_ret = ev->t[k];
    if (*t_ret < 0) {
        say(c, "hind1 did not retract before its touchdown at t = %.4f s: "
               "not a clean gallop stride", next->t);
        return ANALYSIS_FAILED;
    }
    return ANALYSIS_OK;
}

/* From the gait's start: the transient (at the gait's own accuracy), then
 * hind1 touchdowns at the coarse accuracy; the section a few ms before hind1
 * starts retracting for the second (so a run from the section sees the
 * whole stride, retraction included). With average > 1 the section state is
 * the mean of that stride's and the next average - 1 strides' states the
 * same time before hind1 retracts (clocks alike, so the mean is a state of
 * the same mode). Then the cuts, templates and guess from it. */
int stride_map_reference(stride_map *c, horse_sim *fast, double transient, int average,
                         double *x, double *period, double *delta_out)
{
    horse_state s, e, td1;
    horse_result r;
    int st, rc;
    horse_sim_initial_state(fast, &s);
    if (transient > 0) {
        st = horse_sim_advance(fast, &s, transient, HORSE_UNTIL_TIME, &e, NULL, NULL, &r);
        if (st != HORSE_COMPLETED)
            return sim_failure(c, "the transient", st, &r);
        s = e;
    }
    st = horse_sim_advance(c->sim, &s, STRIDE_LIMIT, HORSE_UNTIL_HIND1_TOUCHDOWN, &td1, NULL,
                           NULL, &r);
    if (st == HORSE_COMPLETED) {
        say(c, "no hind1 touchdown within %g s after the transient: "
                        "not a gallop", STRIDE_LIMIT);
        return ANALYSIS_FAILED;
    }
    if (st != HORSE_STOPPED)
        return sim_failure(c, "the reference pass", st, &r);
    static event_log ev;
    double t_ret;                /* hind1's last retraction start before the touchdown e */
    rc = one_stride(c, &td1, &e, &ev, &t_ret);
    if (rc != ANALYSIS_OK)
        return rc;
    double t_td2 = e.t, stride = e.t - td1.t;
    if (c->strides == 2) {
        /* Past a period doubling the cycle closes after the next stride too. */
        horse_state e2;
        double t_ret2;
        if (average > 1) {
            say(c, "a two-stride period takes no average");
            return ANALYSIS_FAILED;
        }
        static event_log ev2;
        rc = one_stride(c, &e, &e2, &ev2, &t_ret2);
        if (rc != ANALYSIS_OK)
            return rc;
        stride += e2.t - e.t;
    }

    /* The section: a few ms before that retraction, clear of events. */
    const double leads[] = {3e-3, 2e-3, 4e-3, 5e-3, 6e-3, 8e-3, 1.5e-3, 10e-3, 12e-3, 15e-3};
    double delta = -1, lead = 0;
    for (size_t i = 0; i < sizeof leads / sizeof leads[0]; i++) {
        double ts = t_ret - leads[i];
        int clear = 1;
        for (int k = 0; k < ev.n; k++)
            if (fabs(ev.t[k] - ts) < SECTION_MARGIN)
                clear = 0;
        if (clear) {
            delta = t_td2 - ts;
            lead = leads[i];
            break;
        }
    }
    if (delta < 0) {
        say(c, "no event-free section within 15 ms before hind1 "
                        "retracts at t = %.4f s", t_ret);
        return ANALYSIS_FAILED;
    }
    horse_state sec;
    st = horse_sim_advance(c->sim, &td1, stride - delta, HORSE_UNTIL_TIME, &sec, NULL, NULL, &r);
    if (st != HORSE_COMPLETED)
        return sim_failure(c, "the reference pass", st, &r);

    if (average > 1) {
        static double sum[SHOOT_MAX_DIM], v[SHOOT_MAX_DIM];
        horse_state tmpl = sec, td = e, next, sk;
        stride_map_normalize(&tmpl, STRIDE_MAP_T0);
        int n = stride_map_pack(&sec, sum);
        double sum_delta = delta, sum_stride = stride;
        for (int k = 1; k < average; k++) {
            rc = one_stride(c, &td, &next, &ev, &t_ret);
            if (rc != ANALYSIS_OK)
                return rc;
            st = horse_sim_advance(c->sim, &td, t_ret - lead - td.t, HORSE_UNTIL_TIME, &sk,
                                   NULL, NULL, &r);
            if (st != HORSE_COMPLETED)
                return sim_failure(c, "the reference pass", st, &r);
            char why[160];
            if (!stride_map_same_mode(&tmpl, &sk, why, sizeof why)) {
                say(c, "stride %d of the average: the section's discrete state differs "
                       "(%s)", k + 1, why);
                return ANALYSIS_FAILED;
            }
            stride_map_pack(&sk, v);
            for (int i = 0; i < n; i++)
                sum[i] += v[i];
            sum_delta += next.t - sk.t;
            sum_stride += next.t - td.t;
            td = next;
        }
        for (int i = 0; i < n; i++)
            sum[i] /= average;
        stride_map_unpack(&tmpl, sum, &sec);
        delta = sum_delta / average;
        stride = sum_stride / average;
    }
    horse_sample smp;
    horse_sim_describe(c->sim, &sec, &smp);
    c->section_height = smp.foot_z[LIMB_HIND1];
    if (!(c->section_height > 0)) {
        say(c, "the hind1 foot is not above the ground %g s before its "
                        "touchdown", delta);
        return ANALYSIS_FAILED;
    }

    rc = stride_map_from_section(c, &sec, stride, x);
    if (rc != ANALYSIS_OK)
        return rc;
    *period = stride;
    *delta_out = delta;
    return ANALYSIS_OK;
}

int stride_map_from_section(stride_map *c, const horse_state *section, double stride, double *x)
{
    static event_log ev;
    horse_state e;
    horse_result r;
    /* One period from the section with its events, for the cuts. */
    ev.n = 0;
    int st = horse_sim_advance(c->sim, section, stride, HORSE_UNTIL_TIME, &e, log_event, &ev, &r);
    if (st != HORSE_COMPLETED)
        return sim_failure(c, "the reference pass", st, &r);
    c->cut[0] = 0.0;
    c->cut[c->m] = 1.0;
    double half = 0.5 * stride / c->m;
    for (int k = 1; k < c->m; k++) {
        double nominal = section->t + stride * k / c->m, best = nominal, best_d = -1;
        /* Outward from the nominal cut in 0.1 ms steps: the first clear time,
         * else the clearest. */
        for (int j = 0; j * 1e-4 < half; j++) {
            for (int sgn = -1; sgn <= 1; sgn += 2) {
                double t = nominal + sgn * j * 1e-4, d = nearest_event(&ev, t);
                if (d > best_d) {
                    best_d = d;
                    best = t;
                }
            }
            if (best_d >= CUT_MARGIN)
                break;
        }
        c->cut[k] = (best - section->t) / stride;
    }
    /* The templates and the guess: the reference pass through the cuts. */
    horse_state cur = *section;
    int off = 0;
    for (int k = 0; k < c->m; k++) {
        c->tmpl[k] = cur;
        stride_map_normalize(&c->tmpl[k], STRIDE_MAP_T0);
        c->dim[k] = stride_map_pack(&cur, x + off);
        if (c->dim[k] > SHOOT_MAX_DIM) {
            say(c, "state dimension %d exceeds %d", c->dim[k],
                    SHOOT_MAX_DIM);
            return ANALYSIS_FAILED;
        }
        off += c->dim[k];
        st = horse_sim_advance(c->sim, &cur, (c->cut[k + 1] - c->cut[k]) * stride,
                               HORSE_UNTIL_TIME, &e, NULL, NULL, &r);
        if (st != HORSE_COMPLETED)
            return sim_failure(c, "the reference pass", st, &r);
        cur = e;
    }
    char why[160];
    if (!stride_map_same_mode(&c->tmpl[0], &cur, why, sizeof why)) {
        int n = c->strides == 2 ? 2 : 1;
        say(c, "%d stride%s after the section the discrete state differs "
               "(%s): not a period-%d gallop here", n, n == 2 ? "s" : "", why, n);
        return ANALYSIS_FAILED;
    }
    return ANALYSIS_OK;
}

double stride_map_mean_speed(const stride_map *m, horse_sim *sim, const double *x,
                             double period)
{
    horse_state s0, e;
    horse_result r;
    stride_map_unpack(&m->tmpl[0], x, &s0);
    if (horse_sim_advance(sim, &s0, period, HORSE_UNTIL_TIME, &e, NULL, NULL, &r) !=
        HORSE_COMPLETED)
        return NAN;
    return e.q[HQ_X] / period;
}

shoot_problem stride_map_problem(stride_map *m)
{
    shoot_problem p = {m->m, m->dim, m->cut, flow, phase, m};
    return p;
}

/* The gait at a shooting accuracy: error-controlled Merson, events located
 * to 1 % of the accuracy in time, so their timing error stays below the
 * tolerance. */
horse_config stride_map_at_accuracy(const horse_config *cfg, double accuracy)
{
    horse_config c = *cfg;
    c.sim.integrator = INTEGRATOR_RK_MERSON;
    c.sim.accuracy = accuracy;
    /* Simbody locates to event_window * accuracy * 0.1 s = accuracy^2 / 1000 s,
     * but never below its floor of 2e-14 * max(1, t) s, which this reaches below
     * accuracy 4.5e-6 (the orbit's stages, 1e-8 and 1e-10). */
    c.sim.event_window = accuracy * 1e-2;
    return c;
}

int stride_map_start_state(const stride_map *m, const double *x0, horse_state *s)
{
    stride_map_unpack(&m->tmpl[0], x0, s);
    stride_map_normalize(s, 0.0);
    for (int l = 0; l < LIMB_COUNT; l++)
        if (s->ctrl.phase[l] == PHASE_STANCE && m->tmpl[0].ctrl.t_off[l] >= 0.0)
            return l;
    return -1;
}
