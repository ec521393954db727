/* The genetic search's generations (search_run.h). */
#include "search_run.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "interrupt.h"
#include "search_checkpoint.h"
#include "search_ga.h"
#include "status.h"

/* The status of an interrupted run. */
static int stop(void)
{
    return 128 + (interrupt_signal() ? interrupt_signal() : 2);
}

/* Evaluates the members todo[0..n_todo-1] of pop for generation g, then writes the
 * checkpoint of `done` generations. */
static int generation(search *s, double *pop, eval_result *res, const int *todo, int n_todo,
                      int threads, progress *pr, int g, double best, const char *ckpt,
                      int done, search_run_result *r)
{
    search_show_progress(pr, g, s->generations, best, 0, 1);
    int e = search_evaluate_all(s, pop, res, todo, n_todo, threads, pr, g, best);
    if (e < 0) {
        snprintf(r->err, sizeof r->err, "out of memory");
        return ANALYSIS_FAILED;
    }
    if (e > 0)
        return stop();
    if (search_write_checkpoint(s, ckpt, done, pop, res, r->err, sizeof r->err) != 0)
        return interrupt_signal() ? stop() : ANALYSIS_FAILED;   /* the old checkpoint stands */
    return ANALYSIS_OK;
}

int search_run(search *s, const char *ckpt, int resume, int threads, progress *pr,
               search_run_result *r)
{
    memset(r, 0, sizeof *r);
    size_t n = (size_t)s->population, ng = (size_t)s->n_genes;
    double *next = malloc(n * ng * sizeof *next);
    eval_result *next_res = calloc(n, sizeof *next_res);
    int *keep = calloc(n, sizeof *keep);
    int *todo = calloc(n, sizeof *todo);
    r->pop = malloc(n * ng * sizeof *r->pop);
    r->res = calloc(n, sizeof *r->res);
    int rc = ANALYSIS_OK;
    if (!r->pop || !next || !r->res || !next_res || !keep || !todo) {
        snprintf(r->err, sizeof r->err, "out of memory");
        rc = ANALYSIS_FAILED;
        goto done;
    }
    if (resume &&
        search_read_checkpoint(s, ckpt, &r->done, r->pop, r->res, r->err, sizeof r->err) != 0) {
        rc = ANALYSIS_BAD_INPUT;
        goto done;
    }
    pr->t_start = search_now();
    pr->evals_left = r->done == 0 ? (long)n : 0;
    int first = r->done > 0 ? r->done : 1;
    if (s->generations > first)
        pr->evals_left += (long)(s->generations - first) * (long)(n - ELITES);

    double best = NAN;
    if (r->done == 0) {
        search_first_generation(s, r->pop);
        for (size_t i = 0; i < n; i++)
            todo[i] = (int)i;
        rc = generation(s, r->pop, r->res, todo, (int)n, threads, pr, 1, best, ckpt, 1, r);
        if (rc)
            goto done;
        r->done = 1;
    }
    best = r->res[search_best_index(r->res, (int)n)].fitness;
    for (int g = r->done; g < s->generations; g++) {
        if (search_stopped()) {
            rc = stop();
            goto done;
        }
        search_next_generation(s, g, r->pop, r->res, next, next_res, keep);
        int n_todo = 0;
        for (size_t i = 0; i < n; i++)
            if (!keep[i])
                todo[n_todo++] = (int)i;
        rc = generation(s, next, next_res, todo, n_todo, threads, pr, g + 1, best, ckpt, g + 1,
                        r);
        if (rc)
            goto done;
        double *tp = r->pop;
        r->pop = next;
        next = tp;
        eval_result *tr = r->res;
        r->res = next_res;
        next_res = tr;
        r->done = g + 1;
        best = r->res[search_best_index(r->res, (int)n)].fitness;
        search_show_progress(pr, g + 1, s->generations, best, 0, 1);
    }
    r->best = search_best_index(r->res, (int)n);
done:
    search_end_progress(pr);
    r->wall_s = search_now() - pr->t_start;
    free(next);
    free(next_res);
    free(keep);
    free(todo);
    return rc;
}

void search_run_free(search_run_result *r)
{
    free(r->pop);
    free(r->res);
    r->pop = NULL;
    r->res = NULL;
}
