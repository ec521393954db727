/* The genetic search's generations (docs/search.md): the first generation or the
 * checkpoint's, then selection, variation and evaluation on `threads` threads,
 * the checkpoint rewritten after every generation. The command
 * (experiments/cli/search.c) sets up the search, then assesses and writes the
 * best. Progress goes to the caller's progress line (search_progress.h); nothing
 * else is printed. */
#ifndef HORSE_SEARCH_RUN_H
#define HORSE_SEARCH_RUN_H

#include "search_eval.h"
#include "search_progress.h"
#include "search_state.h"

typedef struct search_run_result {
    int done;                    /* generations the checkpoint holds */
    double *pop;                 /* the last generation's genes, population x n_genes */
    eval_result *res;            /* and their results */
    int best;                    /* index of the best of them */
    double wall_s;               /* wall time of this process's generations */
    char err[2048];              /* the message of a failure */
} search_run_result;

/* Runs s to s->generations (from the checkpoint ckpt when resume). A status code
 * (status.h): ANALYSIS_BAD_INPUT for a checkpoint --resume cannot use, or 128 +
 * the signal when interrupted (r->done generations are kept in ckpt). pr's
 * fields out and show must be set. Free r with search_run_free, whatever the
 * status. */
int search_run(search *s, const char *ckpt, int resume, int threads, progress *pr,
               search_run_result *r);

void search_run_free(search_run_result *r);

#endif
