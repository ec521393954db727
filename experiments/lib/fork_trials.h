/* Trials that share their run up to the ground change (horse cut).
 *
 * Every trial of a disturbance search runs the same gait with the same
 * change_time and differs only in the change made then (the stiffness after
 * it, a push, a step down). So one template process runs the gait to that
 * moment and stops there, inside the change; for each trial it forks a child
 * that makes that trial's change, runs on and sends its result back. A trial
 * costs only its run after the change, and comes out bit for bit as the same
 * run from t = 0. POSIX fork and pipes; the caller's process runs no trial
 * itself. */
#ifndef HORSE_FORK_TRIALS_H
#define HORSE_FORK_TRIALS_H

#include <stddef.h>

#include "horse.h"
#include "run_record.h"

typedef struct fork_trial_ops {
    /* In the child, at the change: the change of the trial at value x. */
    void (*set_change)(horse_ground_change *c, double x, void *user);
    /* After a run that returned 0: the trial's result, result_size bytes, into
     * out. In the child, or in the template when its own run ended before the
     * change (then every trial is that run). */
    void (*result)(const run_record *r, double x, void *out, void *user);
    size_t result_size;         /* at most FORK_TRIALS_MAX_RESULT */
    void *user;
} fork_trial_ops;

#define FORK_TRIALS_MAX_RESULT 2048

typedef struct fork_trials fork_trials;

/* Start the template: a process that runs cfg from t = 0 (toward t_end, with
 * rec's stop callback; rec is then the caller's to free) up to the ground
 * change. NULL on failure, with a message in err. */
fork_trials *fork_trials_start(run_record *rec, const horse_config *cfg, double t_end,
                               const fork_trial_ops *ops, char *err, size_t errlen);

/* The trial at x: its run's status (as run_record_run's return, message in
 * err) and, when 0, its result in out. ANALYSIS_FAILED when a process died. */
int fork_trials_run(fork_trials *ft, double x, void *out, char *err, size_t errlen);

/* End the template and free ft (NULL: nothing). */
void fork_trials_stop(fork_trials *ft);

#endif
