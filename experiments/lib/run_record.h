/* One run of the horse kept in memory for the figure subcommands: every
 * sample (optional), every event, and the strides (experiments/lib/strides.h).
 * Also SIGINT/SIGTERM handling shared by those subcommands: an interrupted
 * run stops at its next sample. Units: SI. */
#ifndef HORSE_RUN_RECORD_H
#define HORSE_RUN_RECORD_H

#include <stddef.h>
#include "horse.h"
#include "strides.h"

typedef struct run_event {
    int kind;                   /* enum horse_event_kind */
    int limb;
    double t;                   /* s */
} run_event;

typedef struct run_record run_record;
struct run_record {
    /* Set before the run (run_record_init sets the defaults). */
    int keep_samples;           /* 1: keep every sample in samples[] */
    int (*stop)(const run_record *r, void *user); /* after each sample; non-zero stops the run */
    void *stop_user;
    horse_change_fn change_hook;  /* optional: horse_sim_set_change_hook for the run */
    void *change_user;
    /* Filled by the run. */
    horse_sample *samples;
    size_t n_samples, cap_samples;
    run_event *events;
    size_t n_events, cap_events;
    stride_log *log;            /* heap: a stride_log is large */
    horse_result result;
    double mass, body_weight;   /* kg, N (of the assembled model) */
    int out_of_memory;
};

/* 0 on success, -1 out of memory. */
int run_record_init(run_record *r, int keep_samples);
void run_record_free(run_record *r);

/* Run cfg from its initial state to t_end. Returns 0 when the run completed,
 * fell or was stopped by r->stop (see r->result.status), ANALYSIS_FAILED (status.h)
 * (message in err) when the model could not be built, the integrator failed
 * or memory ran out, and 128 + signal when interrupted. */
int run_record_run(run_record *r, const horse_config *cfg, double t_end, char *err,
                   size_t errlen);

/* Index of the first kept sample with t >= time (n_samples if none). */
size_t run_record_sample_at(const run_record *r, double t);

/* A sample field, linearly interpolated in time between kept samples
 * (clamped at the ends). get(s, limb) reads the field. */
double run_record_interp(const run_record *r, double t,
                         double (*get)(const horse_sample *s, int limb), int limb);

/* Index of the first stride with t_start >= t, or -1. */
int run_record_first_stride(const run_record *r, double t);

/* Start of the aerial phase that the touchdown at time t ends: the latest
 * moment before t at which the last foot left the ground, with no foot
 * touching down between it and t. NAN if a foot was in the ground just
 * before t (no aerial phase). */
double run_record_aerial_start(const run_record *r, double t);

/* Time of the last event of this kind and limb in [t0, t1), or NAN. */
double run_record_last_event(const run_record *r, int kind, int limb, double t0, double t1);

/* Time of the first event of this kind and limb in [t0, t1), or NAN. */
double run_record_first_event(const run_record *r, int kind, int limb, double t0, double t1);

#endif
