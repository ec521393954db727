/* The contact metrics of `horse touchdown` (experiments/lib/contact_metrics.h) on a
 * hand-made stream of events and 1 kHz samples with known answers: no
 * simulation. Body weight 1000 N, so 1 N s = 1 ms x 1 body weight.
 *
 * hind1, stance A: retracts at 0.950 s in the air, lands at 1.000 s exactly on
 *   a sample, lifts off at 1.100 s (T = 100 ms, samples j = 0..99 at
 *   1.000 + j ms in contact). In body weights:
 *     Fz = tri(j) + (1 at j = 2), tri rising 0.04 a ms to 2 at j = 50, back to 0
 *     Fx = -0.05 j up to -1 at j = 20, back to 0 at j = 50, up to 0.5 at j = 75,
 *          down to 0 at j = 100; but 0.2 at j = 99 (Fz 0.04 there: below the
 *          10 % load threshold, so its ratio 5 must not count)
 *   impact peak (j <= 15): 1.08 at j = 2; stance peak: 2 at j = 50;
 *   friction: 0.05 j / 0.04 j = 1.25 for j = 3..20;
 *   impulse z: triangle 0.5 x 100 ms x 2 = 100, bump 1 x 1 ms = 1: 101 N s;
 *   braking: 0.5 x 50 ms x 1 = 25 N s; propulsive: 0.5 x 50 ms x 0.5 = 12.5,
 *   plus the j = 99 value: (0.18 / 2 + 0.18 / 2) ms = 0.18: 12.68 N s;
 *   td velocity (0.8, -2.5) m/s: touchdown force 4000 x 2.5 = 10 body weights;
 *   slip 0.001 j m in contact (0.099 m at the last sample); at the lift-off the
 *   model records a net slip of 0.1 m and a path of 0.13 m, which count.
 * hind1, stance B: lands at 1.4505 s between samples, without a retraction
 *   since stance A (a retraction at 1.050 s came with the foot down), lifts off
 *   at 1.5005 s; samples 1.451 .. 1.500 s (j = 0..49); Fz = 1, Fx from -0.3 to
 *   +0.2 linearly (crossing zero at 60 % of the 49 ms, inside one interval):
 *   impulse z: 0.5 (held back to 1.4505) + 49 + 0.25 (to zero at lift-off) =
 *   49.75 N s; braking 0.15 + 0.5 x 0.3 x 0.6 x 49 = 4.56; propulsive
 *   0.5 x 0.2 x 0.4 x 49 + 0.5 x 0.2 x 0.5 = 2.01; friction 0.3; td velocity
 *   (0.2, -0.5): 2 body weights; slip -0.002 m, recorded at lift-off as a net
 *   -0.002 m over a path of 0.005 m.
 * fore1 lands and lifts off before `after` (0.8 s): not counted. fore2 is
 * still in the ground when the stream ends: not counted. hind2 lifts off
 * between samples and is counted at the next one. A last stance lifting off
 * after the last sample is counted by contact_meter_finish (test_short). */
#include <math.h>
#include <string.h>

#include "check.h"
#include "contact_metrics.h"

#define BW 1000.0
#define C_Z 4000.0

typedef struct ev {
    int ms10;                   /* time in 0.1 ms, exact */
    int kind, limb;
} ev;

static const ev events[] = {
    { 5000, HORSE_EV_TOUCHDOWN, LIMB_FORE1 }, { 6000, HORSE_EV_LIFTOFF, LIMB_FORE1 },
    { 9500, HORSE_EV_RETRACT, LIMB_HIND1 },   { 10000, HORSE_EV_TOUCHDOWN, LIMB_HIND1 },
    { 10500, HORSE_EV_RETRACT, LIMB_HIND1 },  { 11000, HORSE_EV_LIFTOFF, LIMB_HIND1 },
    { 12000, HORSE_EV_TOUCHDOWN, LIMB_HIND2 }, { 12500, HORSE_EV_TOUCHDOWN, LIMB_FORE2 },
    { 13003, HORSE_EV_LIFTOFF, LIMB_HIND2 },
    { 14505, HORSE_EV_TOUCHDOWN, LIMB_HIND1 }, { 15005, HORSE_EV_LIFTOFF, LIMB_HIND1 },
};
#define N_EVENTS (sizeof events / sizeof events[0])

static double tri(int j)
{
    return j <= 50 ? 0.04 * j : 0.04 * (100 - j);
}

static double fx_a(int j)
{
    if (j == 99)
        return 0.2;
    if (j <= 20)
        return -0.05 * j;
    if (j <= 50)
        return -1.0 + (j - 20) / 30.0;
    if (j <= 75)
        return 0.02 * (j - 50);
    return 0.5 - 0.02 * (j - 75);
}

/* The sample at k ms (the stream runs to 1.6 s). */
static void make_sample(int k, horse_sample *s)
{
    memset(s, 0, sizeof *s);
    s->t = k * 1e-3;
    if (k >= 1000 && k < 1100) {
        int j = k - 1000;
        s->contact[LIMB_HIND1] = 1;
        s->fz[LIMB_HIND1] = BW * (tri(j) + (j == 2 ? 1.0 : 0.0));
        s->fx[LIMB_HIND1] = BW * fx_a(j);
        s->slip[LIMB_HIND1] = 0.001 * j;
    }
    if (k >= 1000) {
        s->td_vx[LIMB_HIND1] = 0.8;
        s->td_vz[LIMB_HIND1] = -2.5;
    }
    if (k >= 1451 && k <= 1500) {
        int j = k - 1451;
        s->contact[LIMB_HIND1] = 1;
        s->fz[LIMB_HIND1] = BW;
        s->fx[LIMB_HIND1] = BW * (-0.3 + 0.5 * j / 49.0);
        s->slip[LIMB_HIND1] = -0.002;
    }
    if (k >= 1451) {
        s->td_vx[LIMB_HIND1] = 0.2;
        s->td_vz[LIMB_HIND1] = -0.5;
    }
    /* The model's record of the latest completed stance, from its lift-off on. */
    if (k >= 1100 && k <= 1500) {
        s->lo_slip[LIMB_HIND1] = 0.1;
        s->lo_slid[LIMB_HIND1] = 0.13;
    }
    if (k > 1500) {
        s->lo_slip[LIMB_HIND1] = -0.002;
        s->lo_slid[LIMB_HIND1] = 0.005;
    }
    if (k >= 1200 && k <= 1300) {
        s->contact[LIMB_HIND2] = 1;
        s->fz[LIMB_HIND2] = 0.5 * BW;
    }
    if (k >= 500 && k < 600) {
        s->contact[LIMB_FORE1] = 1;
        s->fz[LIMB_FORE1] = 3 * BW;
    }
    if (k >= 1250) {
        s->contact[LIMB_FORE2] = 1;
        s->fz[LIMB_FORE2] = BW;
    }
}

static void test_stream(void)
{
    contact_meter m;
    char err[256];
    CHECK(contact_meter_init(&m, BW, 0.8, C_Z, err, sizeof err) == 0, "init: %s", err);
    size_t e = 0;
    horse_sample s;
    for (int k = 0; k <= 1600; k++) {
        for (; e < N_EVENTS && events[e].ms10 <= 10 * k; e++)
            contact_meter_event(events[e].kind, events[e].limb, events[e].ms10 * 1e-4, &m);
        make_sample(k, &s);
        CHECK(contact_meter_sample(&s, &m) == 0, "sample %d", k);
    }
    contact_limb_summary sum[LIMB_COUNT];
    CHECK(contact_meter_finish(&m, sum, err, sizeof err) == 0, "finish: %s", err);

    /* The stances in the order they closed: hind1 A, hind2, hind1 B. */
    CHECK(m.n_stances == 3, "3 stances counted, got %zu", m.n_stances);
    const contact_stance *a = NULL, *b = NULL;
    for (size_t k = 0; k < m.n_stances; k++)
        if (m.stances[k].limb == LIMB_HIND1) {
            if (!a)
                a = &m.stances[k];
            else
                b = &m.stances[k];
        }
    CHECK(a && b, "two hind1 stances");
    if (a && b) {
        CHECK_NEAR(a->t_liftoff - a->t_touchdown, 0.1, 1e-12, "A duration");
        CHECK(a->n_samples == 100, "A samples %d", a->n_samples);
        CHECK_NEAR(a->td_vx, 0.8, 0, "A td_vx");
        CHECK_NEAR(a->td_vz, -2.5, 0, "A td_vz");
        CHECK_NEAR(a->retract_lead, 0.05, 1e-12, "A retraction lead");
        CHECK_NEAR(a->touchdown_fz, 10 * BW, 1e-9, "A touchdown force");
        CHECK_NEAR(a->impact_fz, 1.08 * BW, 1e-9, "A impact peak");
        CHECK_NEAR(a->stance_fz, 2 * BW, 1e-9, "A stance peak");
        CHECK_NEAR(a->friction, 1.25, 1e-12, "A friction demand");
        CHECK_NEAR(a->impulse_z, 101.0, 1e-9, "A impulse z");
        CHECK_NEAR(a->braking, -25.0, 1e-9, "A braking");
        CHECK_NEAR(a->propulsive, 12.68, 1e-9, "A propulsive");
        CHECK_NEAR(a->impulse_x, -12.32, 1e-9, "A impulse x");
        CHECK_NEAR(a->impulse_ratio, 12.32 / 101.0, 1e-12, "A impulse ratio");
        CHECK_NEAR(a->slip, 0.1, 1e-12, "A slip, the net at lift-off");
        CHECK_NEAR(a->slid, 0.13, 1e-12, "A slid, the path");

        CHECK(b->n_samples == 50, "B samples %d", b->n_samples);
        CHECK(isnan(b->retract_lead), "B landed without retracting: %g", b->retract_lead);
        CHECK_NEAR(b->td_vx, 0.2, 0, "B td_vx");
        CHECK_NEAR(b->touchdown_fz, 2 * BW, 1e-9, "B touchdown force");
        CHECK_NEAR(b->impact_fz, BW, 1e-9, "B impact peak");
        CHECK_NEAR(b->stance_fz, BW, 1e-9, "B stance peak");
        CHECK_NEAR(b->friction, 0.3, 1e-12, "B friction demand");
        CHECK_NEAR(b->impulse_z, 49.75, 1e-9, "B impulse z");
        CHECK_NEAR(b->braking, -4.56, 1e-9, "B braking");
        CHECK_NEAR(b->propulsive, 2.01, 1e-9, "B propulsive");
        CHECK_NEAR(b->slip, 0.002, 1e-12, "B slip");
        CHECK_NEAR(b->slid, 0.005, 1e-12, "B slid");
    }

    const contact_limb_summary *h = &sum[LIMB_HIND1];
    CHECK(h->stances == 2 && h->from_retraction == 1, "hind1: %d stances, %d from retraction",
          h->stances, h->from_retraction);
    CHECK_NEAR(h->td_vx.mean, 0.5, 1e-12, "hind1 mean td_vx");
    CHECK_NEAR(h->td_vx.min, 0.2, 0, "hind1 min td_vx");
    CHECK_NEAR(h->td_vx.max, 0.8, 0, "hind1 max td_vx");
    CHECK_NEAR(h->td_vz.mean, -1.5, 1e-12, "hind1 mean td_vz");
    CHECK(h->retract_lead.n == 1, "one retraction lead");
    CHECK_NEAR(h->retract_lead.mean, 0.05, 1e-12, "hind1 mean retraction lead");
    CHECK_NEAR(h->touchdown_fz_bw.mean, 6.0, 1e-12, "hind1 mean touchdown force");
    CHECK_NEAR(h->impact_fz_bw.mean, 1.04, 1e-12, "hind1 mean impact peak");
    CHECK_NEAR(h->impact_fz_bw.max, 1.08, 1e-12, "hind1 largest impact peak");
    CHECK_NEAR(h->stance_fz_bw.mean, 1.5, 1e-12, "hind1 mean stance peak");
    CHECK_NEAR(h->friction.max, 1.25, 1e-12, "hind1 largest friction demand");
    CHECK_NEAR(h->friction.mean, 0.775, 1e-12, "hind1 mean friction demand");
    CHECK_NEAR(h->braking_bw_s.mean, -(25.0 + 4.56) / 2 / BW, 1e-12, "hind1 braking");
    CHECK_NEAR(h->slip.max, 0.1, 1e-12, "hind1 largest slip");
    CHECK_NEAR(h->slid.max, 0.13, 1e-12, "hind1 largest slid");

    CHECK(sum[LIMB_HIND2].stances == 1, "hind2 lifted off after the last sample: counted");
    CHECK_NEAR(sum[LIMB_HIND2].stance_fz_bw.mean, 0.5, 1e-12, "hind2 stance peak");
    CHECK(sum[LIMB_FORE1].stances == 0, "fore1's stance came before 'after'");
    CHECK(isnan(sum[LIMB_FORE1].td_vx.mean) && sum[LIMB_FORE1].td_vx.n == 0,
          "no stance: NAN statistics");
    CHECK(sum[LIMB_FORE2].stances == 0, "fore2 never lifted off: not counted");
    contact_meter_free(&m);
}

static void test_short(void)
{
    contact_meter m;
    char err[256] = "";
    CHECK(contact_meter_init(&m, 0.0, 5.0, C_Z, err, sizeof err) != 0, "zero body weight");
    CHECK(strstr(err, "body weight") != NULL, "message names it: '%s'", err);
    CHECK(contact_meter_init(&m, BW, 5.0, -1.0, err, sizeof err) != 0, "negative c_z");
    CHECK(contact_meter_init(&m, BW, 5.0, 0.0, err, sizeof err) == 0, "c_z 0 is allowed");
    /* Without c_z the touchdown force is unknown; the lift-off after the
     * last sample is counted at finish. */
    contact_meter_event(HORSE_EV_TOUCHDOWN, LIMB_HIND1, 5.5, &m);
    horse_sample s;
    memset(&s, 0, sizeof s);
    s.t = 5.501;
    s.contact[LIMB_HIND1] = 1;
    s.fz[LIMB_HIND1] = BW;
    s.td_vz[LIMB_HIND1] = -1.0;
    contact_meter_sample(&s, &m);
    contact_meter_event(HORSE_EV_LIFTOFF, LIMB_HIND1, 5.502, &m);
    contact_limb_summary sum[LIMB_COUNT];
    CHECK(contact_meter_finish(&m, sum, err, sizeof err) == 0, "finish");
    CHECK(sum[LIMB_HIND1].stances == 1, "the last stance is counted at finish");
    CHECK(sum[LIMB_HIND1].touchdown_fz_bw.n == 0, "no touchdown force without c_z");
    contact_meter_free(&m);
}

int main(void)
{
    test_stream();
    test_short();
    return check_summary();
}
