/* Strides: a run cut into galloping cycles (experiments/lib/strides.h).
 *
 * Events and samples arrive in time order (the simulator delivers the events
 * of a step before the sample that ends it). Timing (touchdowns, contact and
 * aerial time, retractions) comes from the events, located to within
 * event_window * accuracy * 0.1 s (horse.h); magnitudes (heights, pitch,
 * forces, work) come from the samples. A quantity wanted at the instant of an
 * event (the centre of mass and the pitch at the hind1 touchdown that opens or
 * closes a cycle) is the latest sample carried forward to the event time
 * with its rate, which is exact to O(rate change * output_interval^2).
 *
 * Retraction attribution: the latest retraction start of each limb is kept
 * and is "pending" until a touchdown of that limb follows it. A touchdown
 * counts as from retraction if a retraction is pending, i.e. it started
 * before the touchdown (or at the same instant) and no touchdown came in
 * between. hind1 retracts in the air just before it lands, so the retraction
 * that its opening touchdown consumes belongs to the cycle the touchdown
 * opens (a negative retract_time). A retraction recorded while the limb's
 * foot is already in the ground (the controller counts some landings out of
 * turn as retraction starts, and a clock may fire on a stance limb) is never
 * pending: it did not precede a touchdown. */
#include <math.h>
#include <string.h>

#include "strides.h"

#define NO_RETRACT (-1e9)
#define WITH_TOLERANCE 1e-3     /* s: hind2 within this of fore1 counts as with it */

static void open_stride(stride_log *log, double t)
{
    stride_record *r = &log->cur;
    memset(r, 0, sizeof *r);
    r->t_start = t;
    for (int i = 0; i < LIMB_COUNT; i++) {
        r->touchdown_time[i] = -1.0;
        r->retract_time[i] = NO_RETRACT;
    }
    double dt = t - log->last_t;
    log->x_start = log->last_x + log->last_vx * dt;
    r->pitch_at_touchdown = log->last_pitch + log->last_pitch_rate * dt;
    r->max_pitch = r->min_pitch = r->pitch_at_touchdown;
    r->apex_height = log->last_z + log->last_vz * dt;
    for (int i = 0; i < LIMB_COUNT; i++) {
        log->work_hip_start[i] = log->last_work_hip[i];
        if (log->contact[i])
            log->t_contact_abs[i] = t;
    }
    log->t_aerial_abs = t;
    log->open = 1;
}

static int is_clean(const stride_record *r)
{
    for (int i = 0; i < LIMB_COUNT; i++)
        if (r->n_touchdowns[i] != 1 || !r->from_retraction[i])
            return 0;
    const double *td = r->touchdown_time;
    return td[LIMB_HIND1] < td[LIMB_HIND2] && td[LIMB_HIND2] <= td[LIMB_FORE1] + WITH_TOLERANCE &&
           td[LIMB_FORE1] < td[LIMB_FORE2];
}

static int any_contact(const stride_log *log)
{
    for (int i = 0; i < LIMB_COUNT; i++)
        if (log->contact[i])
            return 1;
    return 0;
}

static void close_stride(stride_log *log, double t)
{
    stride_record *r = &log->cur;
    r->t_end = t;
    r->duration = t - r->t_start;
    double x_end = log->last_x + log->last_vx * (t - log->last_t);
    r->length = x_end - log->x_start;
    r->mean_speed = r->duration > 0 ? r->length / r->duration : 0.0;
    for (int i = 0; i < LIMB_COUNT; i++) {
        if (log->contact[i])
            r->contact_time[i] += t - log->t_contact_abs[i];
        r->work_hip[i] = log->last_work_hip[i] - log->work_hip_start[i];
    }
    if (!any_contact(log))
        r->aerial_time += t - log->t_aerial_abs;
    r->clean = is_clean(r);
    if (log->count < STRIDE_MAX)
        log->strides[log->count++] = *r;
    log->open = 0;
}

void stride_log_init(stride_log *log, double body_weight)
{
    memset(log, 0, sizeof *log);
    log->body_weight = body_weight;
    log->last_t = 0.0;
    for (int i = 0; i < LIMB_COUNT; i++)
        log->t_retract_abs[i] = NO_RETRACT;
}

static void on_touchdown(stride_log *log, int limb, double t)
{
    int from = log->retract_pending[limb] && t >= log->t_retract_abs[limb];
    log->retract_pending[limb] = 0;
    if (!log->open && limb != LIMB_HIND1)
        goto contact;
    if (limb == LIMB_HIND1) {
        if (log->open)
            close_stride(log, t);
        open_stride(log, t);
    }
    stride_record *r = &log->cur;
    if (r->n_touchdowns[limb]++ == 0) {
        r->touchdown_time[limb] = t - r->t_start;
        r->from_retraction[limb] = from;
        if (from)
            r->retract_time[limb] = log->t_retract_abs[limb] - r->t_start;
    }
contact:
    if (!log->contact[limb]) {
        if (log->open && !any_contact(log))
            log->cur.aerial_time += t - log->t_aerial_abs;
        log->contact[limb] = 1;
        log->t_contact_abs[limb] = t;
    }
}

static void on_liftoff(stride_log *log, int limb, double t)
{
    if (!log->contact[limb])
        return;
    log->contact[limb] = 0;
    if (!log->open)
        return;
    log->cur.contact_time[limb] += t - log->t_contact_abs[limb];
    if (!any_contact(log))
        log->t_aerial_abs = t;
}

static void on_retract(stride_log *log, int limb, double t)
{
    log->t_retract_abs[limb] = t;
    log->retract_pending[limb] = !log->contact[limb];
    /* hind1's retraction in the cycle opens the next one; it is taken up there. */
    if (log->open && limb != LIMB_HIND1 && log->cur.retract_time[limb] == NO_RETRACT)
        log->cur.retract_time[limb] = t - log->cur.t_start;
}

void stride_log_event(int kind, int limb, double t, void *user)
{
    stride_log *log = user;
    if (limb < 0 || limb >= LIMB_COUNT)
        return;
    switch (kind) {
    case HORSE_EV_TOUCHDOWN:
        on_touchdown(log, limb, t);
        break;
    case HORSE_EV_LIFTOFF:
        on_liftoff(log, limb, t);
        break;
    case HORSE_EV_RETRACT:
        on_retract(log, limb, t);
        break;
    default:                    /* HORSE_EV_STANCE_END: the debounced phase is not a metric here */
        break;
    }
}

int stride_log_sample(const horse_sample *s, void *user)
{
    stride_log *log = user;
    log->last_t = s->t;
    log->last_x = s->com_x;
    log->last_vx = s->com_vx;
    log->last_z = s->com_z;
    log->last_vz = s->com_vz;
    log->last_pitch = s->pitch;
    log->last_pitch_rate = s->pitch_rate;
    for (int i = 0; i < LIMB_COUNT; i++)
        log->last_work_hip[i] = s->work_hip[i];
    if (!log->open)
        return 0;

    stride_record *r = &log->cur;
    if (s->com_z > r->apex_height)
        r->apex_height = s->com_z;
    if (s->pitch > r->max_pitch)
        r->max_pitch = s->pitch;
    if (s->pitch < r->min_pitch)
        r->min_pitch = s->pitch;
    double load = 0.1 * log->body_weight;
    for (int i = 0; i < LIMB_COUNT; i++) {
        if (s->fz[i] > r->peak_fz[i])
            r->peak_fz[i] = s->fz[i];
        if (s->fz[i] > load && s->fz[i] > 0) {
            double mu = fabs(s->fx[i]) / s->fz[i];
            if (mu > r->peak_friction[i])
                r->peak_friction[i] = mu;
        }
        if (s->contact[i] && -s->foot_z[i] > r->max_penetration)
            r->max_penetration = -s->foot_z[i];
    }
    return 0;
}

double stride_retraction_margin(const stride_record *r)
{
    if (!r->clean)
        return 0.0;
    double m = INFINITY;
    for (int i = 0; i < LIMB_COUNT; i++)
        m = fmin(m, r->touchdown_time[i] - r->retract_time[i]);
    return fmax(m, 0.0);
}

int stride_aerial_phases(const stride_record *r, double *gathered, double *second,
                         double *hind_fore_gap)
{
    *gathered = *second = *hind_fore_gap = NAN;
    if (!r->clean)
        return -1;
    /* One contact a limb: each lift-off is its touchdown plus its contact time. */
    double off[LIMB_COUNT], last_off = 0.0;
    for (int i = 0; i < LIMB_COUNT; i++) {
        off[i] = r->touchdown_time[i] + r->contact_time[i];
        last_off = fmax(last_off, off[i]);
    }
    *gathered = fmax(0.0, r->duration - last_off);
    *second = fmax(0.0, r->aerial_time - *gathered);
    *hind_fore_gap = r->touchdown_time[LIMB_FORE1] - fmax(off[LIMB_HIND1], off[LIMB_HIND2]);
    return 0;
}

int stride_log_clean_count(const stride_log *log)
{
    int n = 0;
    for (int k = 0; k < log->count; k++)
        n += log->strides[k].clean != 0;
    return n;
}

double stride_duration_sd(const stride_log *log, int first, int n)
{
    if (n < 2)
        return NAN;
    /* Two passes: the durations differ by 1e-4 of their size or less, where
     * sum-of-squares loses most of its digits. */
    double sum = 0.0, sum2 = 0.0;
    for (int k = first; k < first + n; k++)
        sum += log->strides[k].duration;
    double mean = sum / n;
    for (int k = first; k < first + n; k++) {
        double d = log->strides[k].duration - mean;
        sum2 += d * d;
    }
    return sqrt(sum2 / (n - 1));
}
