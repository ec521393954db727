/* The fitness of a `horse search` candidate and the threads that evaluate
 * a generation. */
#ifndef HORSE_SEARCH_EVAL_H
#define HORSE_SEARCH_EVAL_H

#include "horse.h"
#include "stability.h"
#include "search_progress.h"
#include "search_state.h"

#define MAX_THREADS 1024        /* --threads at most */

/* The fitness (the --help text of horse search gives the formula). */
#define TRANSIENT 2.0            /* s, strides that start earlier are not scored */
#define MARGIN_SCALE 0.02       /* s, retraction margin worth the full bonus of 1 */
#define STEADY_SCALE 0.005      /* s, stride-duration s.d. that halves the steadiness bonus */
#define STEADY_MIN_STRIDES 4    /* strides in the second half for a steadiness value */
#define SPEED_TOLERANCE 0.02     /* relative speed error that costs nothing */
#define SPEED_PENALTY 10.0       /* w = 1 / (1 + this * (error - tolerance)) */
#define TOUCHDOWN_SCALE 1.0      /* m/s, foot speed along the ground that halves the touchdown bonus */
#define SLIP_SCALE 0.01          /* m, distance slid in one stance that halves it (with friction) */

/* The fitness sum without the steadiness term: C + T / S + M. */
double search_fitness_sum(const search *s, int clean, double t_end, double margin);

/* Score one candidate. Returns 0 when done, 1 when interrupted (no result),
 * -1 when out of memory. */
int search_evaluate(const search *s, const double *x, eval_result *out);

/* Evaluate the todo list with n_threads workers. Returns 0 when every
 * evaluation finished, 1 if interrupted, -1 on failure. */
int search_evaluate_all(const search *s, const double *pop, eval_result *res, const int *todo,
                        int n_todo, int n_threads, progress *pr, int g, double best);

/* The run of the stability test: STAB_CYCLES strides after STAB_TRANSIENT. */
#define STAB_TRANSIENT 5.0       /* s */
#define STAB_CYCLES 20
#define STAB_ALPHA 0.05
#define STRIDE_PERIOD 0.447      /* s, the 0.41 s + 37 ms clock */

typedef struct stab_result {
    int assessed;               /* 1: stability_assess ran */
    stability_report rep;
    horse_result run;
    int strides, first;
    char why[800];              /* when not assessed */
} stab_result;

/* The paper's stability test on a longer run of the best gait. Returns 1 if
 * interrupted. */
int search_assess_best(const search *s, const double *x, stab_result *out);

#endif
