/* The gait metrics of one run (experiments/lib/gait_metrics.h). */
#define _POSIX_C_SOURCE 200809L

#include "stability.h"
#include "gait_metrics.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "status.h"
#include "interrupt.h"
#include "strides.h"

#ifndef HORSE_SIMBODY_NAME
#define HORSE_SIMBODY_NAME "Simbody (unknown build)"
#endif
#ifndef HORSE_BUILD_TYPE
#define HORSE_BUILD_TYPE "unknown build type"
#endif

typedef struct metrics_ctx {
    stride_log *log;
    double transient;
    int cycles;
    int first;                  /* first stride starting at or after the transient; -1: none yet */
    gait_metrics *out;
    double max_balance;         /* J, max |energy_balance| so far */
    double work;                /* J, net actuator work at the latest sample */
} metrics_ctx;

static void find_first(metrics_ctx *x)
{
    if (x->first >= 0)
        return;
    for (int k = 0; k < x->log->count; k++)
        if (x->log->strides[k].t_start >= x->transient) {
            x->first = k;
            return;
        }
}

static void on_event(int kind, int limb, double t, void *user)
{
    metrics_ctx *x = user;
    stride_log_event(kind, limb, t, x->log);
}

static int on_sample(const horse_sample *s, void *user)
{
    metrics_ctx *x = user;
    stride_log_sample(s, x->log);
    if (fabs(s->energy_balance) > x->max_balance)
        x->max_balance = fabs(s->energy_balance);
    x->work = s->work_actuators;
    gait_metrics *m = x->out;
    for (int p = 0; p < m->n_probes; p++)
        if (fabs(s->t - m->probe_t[p]) < 0.5 * GAIT_METRICS_INTERVAL) {
            m->probe_x[p] = s->com_x;
            m->probe_z[p] = s->com_z;
            m->probe_pitch[p] = s->pitch;
        }
    if (interrupt_signal())
        return 1;
    find_first(x);
    /* Stop once the N cycles are complete and every probe is taken. */
    int probes_done = 1;
    for (int p = 0; p < m->n_probes; p++)
        probes_done = probes_done && s->t >= m->probe_t[p];
    int done = x->first >= 0 && x->log->count - x->first >= x->cycles;
    return (done && probes_done) || x->log->count >= STRIDE_MAX;
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int gait_metrics_run(const horse_config *cfg_in, double transient, int cycles,
                     const double *probes, int n_probes, gait_metrics *m, char *err,
                     size_t errlen)
{
    memset(m, 0, sizeof *m);
    m->stride_frequency = m->mean_speed = m->contact_time = m->apex_height = NAN;
    m->energy_residual = NAN;
    if (n_probes < 0 || n_probes > GAIT_METRICS_MAX_PROBES || cycles < 1 ||
        cycles >= STRIDE_MAX) {
        snprintf(err, errlen, "gait_metrics_run: bad probe or cycle count");
        return ANALYSIS_FAILED;
    }
    m->n_probes = n_probes;
    for (int p = 0; p < n_probes; p++) {
        m->probe_t[p] = probes[p];
        m->probe_x[p] = m->probe_z[p] = m->probe_pitch[p] = NAN;
    }

    horse_config cfg = *cfg_in;
    cfg.sim.output_interval = GAIT_METRICS_INTERVAL;
    horse_sim *sim = horse_sim_create(&cfg, err, errlen);
    if (!sim)
        return ANALYSIS_FAILED;
    stride_log *log = malloc(sizeof *log);
    if (!log) {
        horse_sim_destroy(sim);
        snprintf(err, errlen, "out of memory");
        return ANALYSIS_FAILED;
    }
    horse_mass_report mass;
    horse_sim_mass_report(sim, &mass);
    stride_log_init(log, mass.total_mass * cfg.body.gravity);

    metrics_ctx x = { log, transient, cycles, -1, m, 0.0, 0.0 };
    double t_end = stability_run_length(transient, cycles);
    for (int p = 0; p < n_probes; p++)
        t_end = fmax(t_end, probes[p]);
    double t0 = now();
    horse_sim_run(sim, t_end, on_sample, on_event, &x, &m->result);
    m->wall_s = now() - t0;
    horse_sim_destroy(sim);

    if (interrupt_signal()) {
        free(log);
        snprintf(err, errlen, "interrupted");
        return 128 + interrupt_signal();
    }
    if (m->result.status == HORSE_FAILED) {
        snprintf(err, errlen, "%s", m->result.reason[0] ? m->result.reason : "the run failed");
        free(log);
        return ANALYSIS_FAILED;
    }

    find_first(&x);
    int avail = x.first < 0 ? 0 : log->count - x.first;
    m->cycles = avail < cycles ? avail : cycles;
    double time = 0, length = 0, contact = 0, apex = 0;
    for (int k = 0; k < m->cycles; k++) {
        const stride_record *r = &log->strides[x.first + k];
        time += r->duration;
        length += r->length;
        apex += r->apex_height;
        for (int i = 0; i < LIMB_COUNT; i++)
            contact += r->contact_time[i] / LIMB_COUNT;
        m->clean += r->clean != 0;
    }
    if (m->cycles == cycles && time > 0) {
        m->stride_frequency = m->cycles / time;
        m->mean_speed = length / time;
        m->contact_time = contact / m->cycles;
        m->apex_height = apex / m->cycles;
    }
    if (x.work != 0)
        m->energy_residual = x.max_balance / fabs(x.work);
    free(log);
    return 0;
}

int gait_metrics_complete(const gait_metrics *m, int cycles)
{
    return m->cycles == cycles && m->clean == cycles && isfinite(m->stride_frequency);
}

static double rel(double a, double b)
{
    return fabs(a - b) / fabs(b);
}

double gait_metrics_max_rel_error(const gait_metrics *m, const gait_metrics *ref)
{
    if (!isfinite(m->stride_frequency) || !isfinite(ref->stride_frequency))
        return NAN;
    double e = rel(m->stride_frequency, ref->stride_frequency);
    e = fmax(e, rel(m->mean_speed, ref->mean_speed));
    e = fmax(e, rel(m->contact_time, ref->contact_time));
    e = fmax(e, rel(m->apex_height, ref->apex_height));
    return e;
}

const char *gait_metrics_integrator_name(int integrator)
{
    switch (integrator) {
    case INTEGRATOR_RK_MERSON: return "merson";
    case INTEGRATOR_RK3: return "rk3";
    case INTEGRATOR_RK_FELDBERG: return "feldberg";
    case INTEGRATOR_CPODES: return "cpodes";
    case INTEGRATOR_FIXED: return "fixed";
    default: return "unknown";
    }
}

const char *gait_metrics_build_info(void)
{
    static char buf[256];
#if defined(__clang__)
    const char *cc = "clang " __clang_version__;
#elif defined(__GNUC__)
    const char *cc = "gcc " __VERSION__;
#else
    const char *cc = "unknown compiler";
#endif
    snprintf(buf, sizeof buf, "%s, %s, %s", cc, HORSE_SIMBODY_NAME, HORSE_BUILD_TYPE);
    return buf;
}
