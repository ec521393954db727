/* The leading multiplier along one parameter, from simulation (param_scan.h). */
#include "param_scan.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "interrupt.h"
#include "shooting.h"
#include "status.h"
#include "stride_map.h"

/* The mode fit's noise floor and mode cap, as horse continue --verify has them. */
#define SCAN_FIT_TOL 1e-4
#define SCAN_FIT_MODES 6
/* A direction of the grid stops after this many points in a row that fell or failed. */
#define SCAN_GIVE_UP 2
/* Strides of each fixed-point step (SCAN_SETTLE_STEPS of them). */
#define SCAN_SETTLE_STRIDES 10

scan_settings scan_default_settings(void)
{
    scan_settings s = {0};
    s.accuracy = 1e-10;
    s.settle_accuracy = 1e-8;
    s.skip = 2;
    s.strides = 16;
    s.eps = 1e-5;
    s.tolerance = 0.02;
    s.refine = 0;
    return s;
}

const char *scan_verdict_name(int verdict)
{
    static const char *const names[] = {"stable", "unstable", "unverified", "fell", "failed"};
    return verdict >= 0 && verdict <= SCAN_FAILED ? names[verdict] : "?";
}

/* start disturbed by eps in every packed entry, in sign pattern 0 or 1 (stride_map_disturb,
 * as horse continue --verify does it). Both estimates are disturbed, so that a start
 * already on the cycle (the first value) gives the fit a signal. */
static void disturb(const horse_state *start, double eps, int pattern, horse_state *out)
{
    double v[SHOOT_MAX_DIM];
    int n = stride_map_pack(start, v);
    stride_map_disturb(v, n, eps, pattern);
    stride_map_unpack(start, v, out);
}

/* Both estimates at one value; *cycle: the cycle's touchdown state as the last
 * fixed-point step found it. A status code only for an interrupt or a bad key value;
 * a horse that falls is a verdict. */
static int scan_value(const horse_config *base, const horse_state *start,
                      const scan_settings *s, double value, scan_point *p, horse_state *cycle,
                      char *err, size_t errlen)
{
    horse_config cfg = *base;
    *(double *)((char *)&cfg + s->param->offset) = value;
    if (horse_config_check(&cfg, err, errlen))
        return ANALYSIS_BAD_INPUT;
    horse_config fine = stride_map_at_accuracy(&cfg, s->accuracy);
    horse_config coarse = stride_map_at_accuracy(&cfg, s->settle_accuracy);
    horse_sim *sim = horse_sim_create(&fine, err, errlen);
    if (!sim)
        return ANALYSIS_FAILED;
    horse_sim *settle = horse_sim_create(&coarse, err, errlen);
    if (!settle) {
        horse_sim_destroy(sim);
        return ANALYSIS_FAILED;
    }
    p->value = value;
    p->verdict = -1;
    int rc = ANALYSIS_OK;
    /* Onto the cycle first: a start off it by d biases the fit by about d, and a
     * neighbour's cycle is 0.1-0.2 away (in the largest packed entry). */
    *cycle = *start;
    for (int k = 0; k < SCAN_SETTLE_STEPS && p->verdict < 0; k++) {
        stride_modes m;
        rc = stride_modes_settle(settle, cycle, 1, SCAN_SETTLE_STRIDES, SCAN_FIT_TOL,
                                 SCAN_FIT_MODES, &m, cycle);
        if (rc > 100)
            break;
        if (rc) {
            p->verdict = rc == ANALYSIS_FELL ? SCAN_FELL : SCAN_FAILED;
            snprintf(p->why, sizeof p->why, "settling, step %d: %.200s", k + 1, m.err);
            rc = ANALYSIS_OK;
        }
        p->settle_diff[k] = m.first_diff;
    }
    horse_sim_destroy(settle);
    horse_state from[2];
    disturb(cycle, s->eps, 0, &from[0]);
    disturb(cycle, s->eps, 1, &from[1]);
    for (int j = 0; j < 2 && p->verdict < 0; j++) {
        rc = stride_modes_estimate(sim, &from[j], s->skip, s->strides, SCAN_FIT_TOL,
                                   SCAN_FIT_MODES, &p->est[j]);
        if (rc > 100)
            break;
        if (rc) {
            p->verdict = rc == ANALYSIS_FELL ? SCAN_FELL : SCAN_FAILED;
            snprintf(p->why, sizeof p->why, "estimate %c: %.200s", 'a' + j, p->est[j].err);
            rc = ANALYSIS_OK;
        }
    }
    horse_sim_destroy(sim);
    if (rc)
        return rc;
    if (p->verdict < 0) {
        const stride_modes *a = &p->est[0], *b = &p->est[1];
        int agree = fabs(a->max_modulus - b->max_modulus) <= s->tolerance &&
                    strcmp(stride_modes_kind(a->re[0], a->im[0]),
                           stride_modes_kind(b->re[0], b->im[0])) == 0;
        p->verdict = !agree ? SCAN_UNVERIFIED
                     : a->max_modulus < 1 && b->max_modulus < 1 ? SCAN_STABLE
                     : a->max_modulus > 1 && b->max_modulus > 1 ? SCAN_UNSTABLE
                                                                : SCAN_UNVERIFIED;
    }
    return ANALYSIS_OK;
}

typedef struct scan {
    const horse_config *base;
    const horse_state *start;
    const scan_settings *s;
    scan_point *pts;
    horse_state *ends;           /* each point's cycle, as its fixed-point steps found it */
    int *n;
    scan_report_fn report;
    void *user;
    char *err;
    size_t errlen;
} scan;

/* One more point at value, started from point `from`'s cycle (-1: the start). */
static int add_point(scan *c, double value, int from, int bisected)
{
    if (*c->n >= PARAM_SCAN_MAX) {
        snprintf(c->err, c->errlen, "more than %d points", PARAM_SCAN_MAX);
        return ANALYSIS_BAD_INPUT;
    }
    scan_point *p = &c->pts[*c->n];
    memset(p, 0, sizeof *p);
    p->from = from;
    p->bisected = bisected;
    int rc = scan_value(c->base, from < 0 ? c->start : &c->ends[from], c->s, value, p,
                        &c->ends[*c->n], c->err, c->errlen);
    if (rc)
        return rc;
    (*c->n)++;
    if (c->report && c->report(c->user, c->pts, *c->n))
        return ANALYSIS_FAILED;
    return ANALYSIS_OK;
}

/* Between point i (stable) and point j (not), or the other way round: bisect until
 * the bracket is at most twice s->refine; each point from the stable end's cycle.
 * Returns the status; *stable_end: the stable bracket end at the finish. */
static int bisect(scan *c, int i, int j, int *stable_end)
{
    int st = c->pts[i].verdict == SCAN_STABLE ? i : j, un = st == i ? j : i;
    while (c->s->refine > 0 && fabs(c->pts[st].value - c->pts[un].value) > 2 * c->s->refine) {
        int rc = add_point(c, 0.5 * (c->pts[st].value + c->pts[un].value), st, 1);
        if (rc)
            return rc;
        int m = *c->n - 1;
        if (c->pts[m].verdict == SCAN_STABLE)
            st = m;
        else
            un = m;
    }
    *stable_end = st;
    return ANALYSIS_OK;
}

/* The grid from point 0 toward `to` in steps of `step` (signed). */
static int direction(scan *c, double to, double step)
{
    int prev = 0;                         /* the last grid point of this direction */
    /* The nearest verified point (stable or unstable): its cycle is the next start. */
    int near = c->pts[0].verdict <= SCAN_UNSTABLE ? 0 : -1;
    int lost = 0;
    for (int k = 1;; k++) {
        double v = c->pts[0].value + k * step;
        if ((step > 0 && v > to + 1e-9 * fabs(step)) || (step < 0 && v < to - 1e-9 * fabs(step)))
            return ANALYSIS_OK;
        if (interrupt_signal())
            return 128 + interrupt_signal();
        int rc = add_point(c, v, near, 0);
        if (rc)
            return rc;
        int cur = *c->n - 1;
        int changed = (c->pts[cur].verdict == SCAN_STABLE) != (c->pts[prev].verdict == SCAN_STABLE);
        if (changed) {
            int st;
            if ((rc = bisect(c, prev, cur, &st)))
                return rc;
            if (c->pts[cur].verdict > SCAN_UNSTABLE)
                near = st;
        }
        if (c->pts[cur].verdict <= SCAN_UNSTABLE)
            near = cur;
        lost = c->pts[cur].verdict >= SCAN_FELL ? lost + 1 : 0;
        if (lost >= SCAN_GIVE_UP)
            return ANALYSIS_OK;
        prev = cur;
    }
}

int param_scan(const horse_config *base, const horse_state *start, const scan_settings *s,
               double lo, double hi, double step, scan_point *pts, int *n, scan_report_fn report,
               void *user, char *err, size_t errlen)
{
    *n = 0;
    if (!s->param || s->param->type != HORSE_PARAM_DOUBLE || !(step > 0) || !(lo <= hi)) {
        snprintf(err, errlen, "a scan needs a number key, lo <= hi and a step > 0");
        return ANALYSIS_BAD_INPUT;
    }
    double v0 = horse_param_double(s->param, base);
    if (!(lo <= v0 && v0 <= hi)) {
        snprintf(err, errlen, "the gait's own %s.%s = %g lies outside %g..%g", s->param->section,
                 s->param->key, v0, lo, hi);
        return ANALYSIS_BAD_INPUT;
    }
    horse_state *ends = malloc(PARAM_SCAN_MAX * sizeof *ends);
    if (!ends) {
        snprintf(err, errlen, "out of memory");
        return ANALYSIS_FAILED;
    }
    scan c = {base, start, s, pts, ends, n, report, user, err, errlen};
    int rc = add_point(&c, v0, -1, 0);
    if (rc == ANALYSIS_OK)
        rc = direction(&c, lo, -step);
    if (rc == ANALYSIS_OK)
        rc = direction(&c, hi, step);
    free(ends);
    return rc;
}
