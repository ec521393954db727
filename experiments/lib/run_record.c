/* One run kept in memory (experiments/lib/run_record.h). */
#define _POSIX_C_SOURCE 200809L

#include "run_record.h"

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "interrupt.h"
#include "status.h"

int run_record_init(run_record *r, int keep_samples)
{
    memset(r, 0, sizeof *r);
    r->keep_samples = keep_samples;
    r->log = malloc(sizeof *r->log);
    if (!r->log)
        return -1;
    stride_log_init(r->log, 0.0);
    return 0;
}

void run_record_free(run_record *r)
{
    free(r->samples);
    free(r->events);
    free(r->log);
    memset(r, 0, sizeof *r);
}

static int grow(void **p, size_t *cap, size_t need, size_t size)
{
    if (need <= *cap)
        return 0;
    size_t n = *cap ? *cap * 2 : 4096;
    while (n < need)
        n *= 2;
    void *q = realloc(*p, n * size);
    if (!q)
        return -1;
    *p = q;
    *cap = n;
    return 0;
}

static void on_event(int kind, int limb, double t, void *user)
{
    run_record *r = user;
    stride_log_event(kind, limb, t, r->log);
    if (grow((void **)&r->events, &r->cap_events, r->n_events + 1, sizeof *r->events) != 0) {
        r->out_of_memory = 1;
        return;
    }
    r->events[r->n_events++] = (run_event){ kind, limb, t };
}

static int on_sample(const horse_sample *s, void *user)
{
    run_record *r = user;
    stride_log_sample(s, r->log);
    if (r->keep_samples) {
        if (grow((void **)&r->samples, &r->cap_samples, r->n_samples + 1, sizeof *r->samples)) {
            r->out_of_memory = 1;
            return 1;
        }
        r->samples[r->n_samples++] = *s;
    }
    if (interrupt_signal() || r->out_of_memory)
        return 1;
    return r->stop ? r->stop(r, r->stop_user) : 0;
}

int run_record_run(run_record *r, const horse_config *cfg, double t_end, char *err,
                   size_t errlen)
{
    horse_sim *sim = horse_sim_create(cfg, err, errlen);
    if (!sim)
        return ANALYSIS_FAILED;
    horse_sim_set_change_hook(sim, r->change_hook, r->change_user);
    horse_mass_report m;
    horse_sim_mass_report(sim, &m);
    r->mass = m.total_mass;
    r->body_weight = m.total_mass * cfg->body.gravity;
    stride_log_init(r->log, r->body_weight);
    r->n_samples = r->n_events = 0;
    memset(&r->result, 0, sizeof r->result);
    if (!interrupt_signal())
        horse_sim_run(sim, t_end, on_sample, on_event, r, &r->result);
    horse_sim_destroy(sim);
    if (interrupt_signal())
        return 128 + interrupt_signal();
    if (r->out_of_memory) {
        snprintf(err, errlen, "out of memory");
        return ANALYSIS_FAILED;
    }
    if (r->result.status == HORSE_FAILED) {
        snprintf(err, errlen, "%s", r->result.reason[0] ? r->result.reason : "the run failed");
        return ANALYSIS_FAILED;
    }
    return 0;
}

size_t run_record_sample_at(const run_record *r, double t)
{
    size_t lo = 0, hi = r->n_samples;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (r->samples[mid].t < t)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

double run_record_interp(const run_record *r, double t,
                         double (*get)(const horse_sample *s, int limb), int limb)
{
    if (r->n_samples == 0)
        return NAN;
    size_t k = run_record_sample_at(r, t);
    if (k == 0)
        return get(&r->samples[0], limb);
    if (k >= r->n_samples)
        return get(&r->samples[r->n_samples - 1], limb);
    const horse_sample *a = &r->samples[k - 1], *b = &r->samples[k];
    double w = b->t > a->t ? (t - a->t) / (b->t - a->t) : 1.0;
    return (1.0 - w) * get(a, limb) + w * get(b, limb);
}

int run_record_first_stride(const run_record *r, double t)
{
    for (int k = 0; k < r->log->count; k++)
        if (r->log->strides[k].t_start >= t)
            return k;
    return -1;
}

double run_record_aerial_start(const run_record *r, double t)
{
    int contact[LIMB_COUNT] = { 0 };
    int n = 0;
    double t_off = 0.0;         /* the run starts airborne */
    for (size_t k = 0; k < r->n_events && r->events[k].t < t; k++) {
        const run_event *e = &r->events[k];
        if (e->kind == HORSE_EV_TOUCHDOWN && !contact[e->limb]) {
            contact[e->limb] = 1;
            n++;
        } else if (e->kind == HORSE_EV_LIFTOFF && contact[e->limb]) {
            contact[e->limb] = 0;
            if (--n == 0)
                t_off = e->t;
        }
    }
    return n == 0 ? t_off : NAN;
}

double run_record_last_event(const run_record *r, int kind, int limb, double t0, double t1)
{
    double found = NAN;
    for (size_t k = 0; k < r->n_events && r->events[k].t < t1; k++) {
        const run_event *e = &r->events[k];
        if (e->kind == kind && e->limb == limb && e->t >= t0)
            found = e->t;
    }
    return found;
}

double run_record_first_event(const run_record *r, int kind, int limb, double t0, double t1)
{
    for (size_t k = 0; k < r->n_events && r->events[k].t < t1; k++) {
        const run_event *e = &r->events[k];
        if (e->kind == kind && e->limb == limb && e->t >= t0)
            return e->t;
    }
    return NAN;
}
