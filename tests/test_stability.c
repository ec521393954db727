/* The stability test (experiments/lib/stability.h) and the stride log
 * (experiments/lib/strides.h) on hand-made data: no simulation. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "stability.h"
#include "strides.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Deterministic noise in [-1, 1] (a 32-bit linear congruential generator). */
static unsigned lcg_state = 12345u;
static double noise(void)
{
    lcg_state = lcg_state * 1664525u + 1013904223u;
    return 2.0 * (lcg_state >> 8) / (double)(1u << 24) - 1.0;
}

static void test_classify(void)
{
    enum { N = 20 };
    double flat[N], drift[N], exact[N], line[N];
    lcg_state = 12345u;
    for (int k = 0; k < N; k++) {
        double e = 0.01 * noise();          /* +-1 cm on a 1 m apex height */
        flat[k] = 1.0 + e;
        drift[k] = 1.0 + 0.004 * k + e;     /* 8 cm over 20 cycles */
        exact[k] = 0.7;
        line[k] = 0.7 + 0.01 * k;
    }
    trend t;
    CHECK(stability_trend(flat, N, &t) == 0, "flat: fit");
    CHECK(t.p_value >= 0.05, "flat noisy series is stable: slope %g p %g", t.slope, t.p_value);
    CHECK(stability_trend(drift, N, &t) == 0, "drift: fit");
    CHECK(t.p_value < 0.05, "drifting series is not stable: slope %g p %g", t.slope, t.p_value);
    CHECK_NEAR(t.slope, 0.004, 0.002, "drift slope");
    CHECK(stability_trend(exact, N, &t) == 0, "exact: fit");
    CHECK(t.slope == 0.0 && t.p_value == 1.0, "exactly flat: slope %g p %g", t.slope, t.p_value);
    CHECK(stability_trend(line, N, &t) == 0, "line: fit");
    CHECK_NEAR(t.slope, 0.01, 1e-12, "perfect line slope");
    CHECK(t.p_value < 1e-9, "perfect line: p %g", t.p_value);
    CHECK(stability_trend(flat, 2, &t) != 0, "n < 3 is refused");
}

/* A 5-point series by hand, x = k = 0..4, y = 1 3 2 5 4:
 *   mean x = 2, mean y = 3
 *   Sxx = 4 + 1 + 0 + 1 + 4 = 10
 *   Sxy = (-2)(-2) + (-1)(0) + (0)(-1) + (1)(2) + (2)(1) = 8
 *   slope = Sxy / Sxx = 0.8, intercept = 3 - 0.8 * 2 = 1.4
 *   fitted 1.4 2.2 3.0 3.8 4.6, residuals -0.4 0.8 -1.0 1.2 -0.6
 *   SSE = 0.16 + 0.64 + 1.00 + 1.44 + 0.36 = 3.6
 *   se = sqrt(SSE / (n - 2) / Sxx) = sqrt(1.2 / 10) = sqrt(0.12) = 0.2 sqrt(3)
 *   t = slope / se = 0.8 / (0.2 sqrt 3) = 4 / sqrt(3) = 2.3094011
 * Student's t with nu = 3 has the closed-form CDF
 *   F(t) = 1/2 + (1/pi) [ t / (sqrt3 (1 + t^2/3)) + atan(t / sqrt3) ].
 * With t / sqrt3 = 4/3 and 1 + t^2/3 = 25/9 the bracket is 12/25 + atan(4/3), so
 *   p = 2 (1 - F(t)) = 1 - (2/pi) (0.48 + atan(4/3)) = 0.104088... */
static void test_by_hand(void)
{
    const double y[5] = { 1, 3, 2, 5, 4 };
    trend t;
    CHECK(stability_trend(y, 5, &t) == 0, "5 points: fit");
    double t_hand = 4.0 / sqrt(3.0);
    double p_hand = 1.0 - 2.0 / M_PI * (12.0 / 25.0 + atan(4.0 / 3.0));
    CHECK_NEAR(t.slope, 0.8, 1e-12, "slope");
    CHECK_NEAR(t.intercept, 1.4, 1e-12, "intercept");
    CHECK_NEAR(t.t_stat, t_hand, 1e-9, "t statistic");
    CHECK_NEAR(t.p_value, p_hand, 1e-9, "two-sided p, 3 dof");
    CHECK_NEAR(p_hand, 0.1040880, 1e-6, "hand p-value itself");

    /* Reversed, the slope and t change sign, p does not. */
    const double r[5] = { 4, 5, 2, 3, 1 };
    CHECK(stability_trend(r, 5, &t) == 0, "reversed: fit");
    CHECK_NEAR(t.slope, -0.8, 1e-12, "reversed slope");
    CHECK_NEAR(t.t_stat, -t_hand, 1e-9, "reversed t");
    CHECK_NEAR(t.p_value, p_hand, 1e-9, "reversed p");
}

/* ----------------------------------------------------- hand-made strides */

enum { MAX_EV = 256 };
typedef struct ev { double t; int kind, limb, order; } ev;
static ev evs[MAX_EV];
static int n_ev;

static void add(double t, int kind, int limb)
{
    if (n_ev < MAX_EV) {
        evs[n_ev] = (ev){ t, kind, limb, n_ev };
        n_ev++;
    }
}

static int cmp_ev(const void *a, const void *b)
{
    const ev *x = a, *y = b;
    if (x->t != y->t)
        return x->t < y->t ? -1 : 1;
    return x->order - y->order;         /* same instant: in the order given */
}

#define T_STRIDE 0.45
#define T_FIRST 0.1
#define SPEED 5.0
#define WEIGHT 1324.35                  /* N, 135 kg */

/* Stride variants. */
enum { NORMAL, DOUBLE_FORE1, NO_RETRACT_FORE2, LATE_HIND2, HIND2_WITH_FORE1,
       LANDING_RETRACT_FORE2 };

/* One stride from ts in footfall order hind1, hind2, fore1, fore2; each limb
 * 0.1 s in the ground (fore2 0.08), aerial from ts + 0.22. */
static void stride(double ts, int variant)
{
    add(ts - 0.02, HORSE_EV_RETRACT, LIMB_HIND1);
    add(ts, HORSE_EV_TOUCHDOWN, LIMB_HIND1);
    add(ts + 0.010, HORSE_EV_RETRACT, LIMB_HIND2);
    add(ts + 0.017, HORSE_EV_RETRACT, LIMB_FORE1);
    double td_h2 = variant == LATE_HIND2 ? 0.09 : variant == HIND2_WITH_FORE1 ? 0.0805 : 0.04;
    add(ts + td_h2, HORSE_EV_TOUCHDOWN, LIMB_HIND2);
    add(ts + 0.08, HORSE_EV_TOUCHDOWN, LIMB_FORE1);
    if (variant == DOUBLE_FORE1) {
        add(ts + 0.085, HORSE_EV_LIFTOFF, LIMB_FORE1);
        add(ts + 0.090, HORSE_EV_TOUCHDOWN, LIMB_FORE1);
    }
    if (variant != NO_RETRACT_FORE2 && variant != LANDING_RETRACT_FORE2)
        add(ts + 0.10, HORSE_EV_RETRACT, LIMB_FORE2);
    add(ts + 0.10, HORSE_EV_LIFTOFF, LIMB_HIND1);
    add(ts + 0.14, HORSE_EV_TOUCHDOWN, LIMB_FORE2);
    if (variant == LANDING_RETRACT_FORE2)    /* recorded at the landing, as the controller does */
        add(ts + 0.14, HORSE_EV_RETRACT, LIMB_FORE2);
    add(ts + td_h2 + 0.10, HORSE_EV_LIFTOFF, LIMB_HIND2);
    add(ts + 0.18, HORSE_EV_LIFTOFF, LIMB_FORE1);
    add(ts + 0.22, HORSE_EV_LIFTOFF, LIMB_FORE2);
}

/* The motion: steady speed, apex 1.05 m at ts + 0.3, pitch 0.02 at each touchdown. */
static void fill(horse_sample *s, double t, const int contact[LIMB_COUNT], const double t_td[LIMB_COUNT])
{
    memset(s, 0, sizeof *s);
    double w = 2 * M_PI / T_STRIDE, ph = t - T_FIRST;
    s->t = t;
    s->com_x = SPEED * t;
    s->com_vx = SPEED;
    s->com_z = 1.0 + 0.05 * cos(w * (ph - 0.3));
    s->com_vz = -0.05 * w * sin(w * (ph - 0.3));
    s->pitch = 0.02 + 0.1 * sin(w * ph);
    s->pitch_rate = 0.1 * w * cos(w * ph);
    for (int i = 0; i < LIMB_COUNT; i++) {
        s->contact[i] = contact[i];
        s->work_hip[i] = 10.0 * t;
        s->foot_z[i] = contact[i] ? -0.002 : 0.05;
        if (contact[i]) {
            int light = t - t_td[i] < 0.005;     /* below 10 % of body weight: no friction */
            s->fz[i] = light ? 50.0 : 2000.0;
            s->fx[i] = light ? 40.0 : 300.0;
        }
    }
}

static void test_strides(void)
{
    static const int variants[] = { NORMAL, NORMAL, DOUBLE_FORE1, NO_RETRACT_FORE2, LATE_HIND2,
                                    HIND2_WITH_FORE1, LANDING_RETRACT_FORE2, NO_RETRACT_FORE2 };
    enum { NS = sizeof variants / sizeof variants[0] };
    n_ev = 0;
    for (int k = 0; k < NS; k++)
        stride(T_FIRST + k * T_STRIDE, variants[k]);
    add(T_FIRST + NS * T_STRIDE, HORSE_EV_TOUCHDOWN, LIMB_HIND1);   /* closes the last */
    qsort(evs, (size_t)n_ev, sizeof evs[0], cmp_ev);

    stride_log *log = malloc(sizeof *log);
    stride_log_init(log, WEIGHT);
    int contact[LIMB_COUNT] = { 0 };
    double t_td[LIMB_COUNT] = { 0 };
    int e = 0, stops = 0;
    horse_sample s;
    double dt = 0.001, t_end = T_FIRST + NS * T_STRIDE + 0.05;
    for (long k = 0; k * dt <= t_end; k++) {
        double t = k * dt;
        /* As the simulator does: the events of a step before the sample that ends it. */
        while (e < n_ev && evs[e].t <= t) {
            if (evs[e].kind == HORSE_EV_TOUCHDOWN) {
                contact[evs[e].limb] = 1;
                t_td[evs[e].limb] = evs[e].t;
            } else if (evs[e].kind == HORSE_EV_LIFTOFF) {
                contact[evs[e].limb] = 0;
            }
            stride_log_event(evs[e].kind, evs[e].limb, evs[e].t, log);
            e++;
        }
        fill(&s, t, contact, t_td);
        stops += stride_log_sample(&s, log) != 0;
    }
    CHECK(stops == 0, "the sampler asked to stop %d times", stops);

    CHECK(log->count == NS, "strides closed: %d, want %d", log->count, NS);
    static const int want_clean[NS] = { 1, 1, 0, 0, 0, 1, 0, 0 };
    for (int k = 0; k < log->count && k < NS; k++) {
        const stride_record *r = &log->strides[k];
        CHECK(r->clean == want_clean[k], "stride %d: clean %d, want %d", k, r->clean, want_clean[k]);
        CHECK_NEAR(r->t_start, T_FIRST + k * T_STRIDE, 1e-12, "t_start");
        CHECK_NEAR(r->duration, T_STRIDE, 1e-12, "duration");
        CHECK_NEAR(r->length, SPEED * T_STRIDE, 1e-9, "length");
        CHECK_NEAR(r->mean_speed, SPEED, 1e-9, "mean speed");
        CHECK_NEAR(r->apex_height, 1.05, 1e-4, "apex height");
        CHECK_NEAR(r->pitch_at_touchdown, 0.02, 1e-4, "pitch at touchdown (carried to the event)");
        CHECK_NEAR(r->max_pitch, 0.12, 1e-4, "max pitch");
        CHECK_NEAR(r->min_pitch, -0.08, 1e-4, "min pitch");
        CHECK_NEAR(r->retract_time[LIMB_HIND1], -0.02, 1e-12, "hind1 retracts before it lands");
        CHECK(r->from_retraction[LIMB_HIND1] && r->from_retraction[LIMB_HIND2] &&
                  r->from_retraction[LIMB_FORE1],
              "stride %d: first three from retraction", k);
        CHECK_NEAR(r->touchdown_time[LIMB_HIND1], 0.0, 1e-12, "hind1 touchdown opens it");
        CHECK_NEAR(r->touchdown_time[LIMB_FORE1], 0.08, 1e-12, "fore1 touchdown");
        CHECK_NEAR(r->touchdown_time[LIMB_FORE2], 0.14, 1e-12, "fore2 touchdown");
        CHECK_NEAR(r->contact_time[LIMB_HIND1], 0.10, 1e-12, "hind1 contact time");
        CHECK_NEAR(r->contact_time[LIMB_HIND2], 0.10, 1e-12, "hind2 contact time");
        CHECK_NEAR(r->contact_time[LIMB_FORE1], k == 2 ? 0.095 : 0.10, 1e-12, "fore1 contact time");
        CHECK_NEAR(r->contact_time[LIMB_FORE2], 0.08, 1e-12, "fore2 contact time");
        CHECK_NEAR(r->aerial_time, T_STRIDE - 0.22, 1e-12, "aerial time");
        CHECK_NEAR(r->peak_fz[LIMB_HIND1], 2000.0, 1e-9, "peak fz");
        CHECK_NEAR(r->peak_friction[LIMB_HIND1], 0.15, 1e-12, "friction only under load");
        CHECK_NEAR(r->max_penetration, 0.002, 1e-12, "penetration");
        CHECK_NEAR(r->work_hip[LIMB_FORE1], 10.0 * T_STRIDE, 0.011, "hip work in the cycle");
    }
    /* The aerial phases of the logged clean strides: hind2 off at td_h2 + 0.1 s,
     * after fore1's touchdown at 0.08 s; all the aerial time is the gathered phase. */
    for (int k = 0; k < log->count && k < NS; k++) {
        double ag, as, gap;
        int rc = stride_aerial_phases(&log->strides[k], &ag, &as, &gap);
        CHECK(rc == (want_clean[k] ? 0 : -1), "stride %d: stride_aerial_phases returns %d", k, rc);
        if (rc != 0) {
            CHECK(isnan(ag) && isnan(as) && isnan(gap), "stride %d: NAN when not clean", k);
            continue;
        }
        double td_h2 = variants[k] == HIND2_WITH_FORE1 ? 0.0805 : 0.04;
        CHECK_NEAR(ag, T_STRIDE - 0.22, 1e-12, "gathered aerial phase");
        CHECK_NEAR(as, 0.0, 1e-12, "no aerial phase in mid-stride");
        CHECK_NEAR(gap, 0.08 - (td_h2 + 0.10), 1e-12, "hind-fore gap (an overlap)");
    }
    if (log->count == NS) {
        const stride_record *r = log->strides;
        CHECK(r[0].n_touchdowns[LIMB_FORE1] == 1, "one fore1 touchdown");
        CHECK(r[2].n_touchdowns[LIMB_FORE1] == 2, "double touchdown counted");
        CHECK(r[3].from_retraction[LIMB_FORE2] == 0, "fore2 without retraction");
        CHECK(r[3].retract_time[LIMB_FORE2] == -1e9, "no fore2 retraction in stride 3");
        CHECK_NEAR(r[0].retract_time[LIMB_FORE2], 0.10, 1e-12, "fore2 retraction time");
        CHECK_NEAR(r[4].touchdown_time[LIMB_HIND2], 0.09, 1e-12, "late hind2");
        CHECK(r[6].from_retraction[LIMB_FORE2] == 0, "a retraction recorded at the landing does not count");
        CHECK(r[7].from_retraction[LIMB_FORE2] == 0,
              "... nor for the next touchdown (it was not pending)");
    }
    CHECK(stride_log_clean_count(log) == 3, "clean strides: %d", stride_log_clean_count(log));

    stability_report rep;
    CHECK(stability_assess(log, 0, NS, 0.05, &rep) == 0, "assess the log");
    CHECK(rep.clean_cycles == 3, "clean cycles in the report: %d", rep.clean_cycles);
    CHECK_NEAR(rep.mean_speed, SPEED, 1e-9, "report mean speed");
    CHECK_NEAR(rep.stride_frequency, 1.0 / T_STRIDE, 1e-9, "report stride frequency");
    CHECK_NEAR(rep.mean_length, SPEED * T_STRIDE, 1e-9, "report stride length");
    CHECK(stability_assess(log, 2, NS, 0.05, &rep) != 0, "too few strides is refused");
    free(log);
}

/* A fast stride drawn by hand: hind2 lifts off (0.12 s) before fore1 lands
 * (0.15 s), the aerial phase of the paper's footnote 6, and all feet are off
 * again from fore1's lift-off (0.25 s) to fore2's touchdown (0.30 s). */
static void test_aerial_phases(void)
{
    stride_record r;
    memset(&r, 0, sizeof r);
    r.duration = 0.45;
    r.clean = 1;
    const double td[LIMB_COUNT] = { 0.0, 0.02, 0.15, 0.30 };
    const double tc[LIMB_COUNT] = { 0.10, 0.10, 0.10, 0.08 };
    for (int i = 0; i < LIMB_COUNT; i++) {
        r.touchdown_time[i] = td[i];
        r.contact_time[i] = tc[i];
    }
    r.aerial_time = (0.15 - 0.12) + (0.30 - 0.25) + (0.45 - 0.38);
    double ag, as, gap;
    CHECK(stride_aerial_phases(&r, &ag, &as, &gap) == 0, "a clean stride is measured");
    CHECK_NEAR(ag, 0.07, 1e-12, "gathered: fore2 off at 0.38 s to the end");
    CHECK_NEAR(as, 0.08, 1e-12, "the rest of the aerial time is in mid-stride");
    CHECK_NEAR(gap, 0.03, 1e-12, "hind2 off at 0.12 s, fore1 on at 0.15 s");
}

int main(void)
{
    test_aerial_phases();
    test_classify();
    test_by_hand();
    test_strides();
    return check_summary();
}
