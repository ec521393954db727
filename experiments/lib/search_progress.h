/* The progress line of `horse search`, on the stream its caller gives (stderr). */
#ifndef HORSE_SEARCH_PROGRESS_H
#define HORSE_SEARCH_PROGRESS_H

#include <stdio.h>

typedef struct progress {
    FILE *out;                  /* where the line goes: the caller's stderr */
    int show;                   /* out is a terminal and not --quiet */
    double t_start;             /* wall clock of the start of this process's work */
    long evals;                 /* evaluations this process completed */
    long evals_left;            /* evaluations still to do, this generation included */
    double last_print;
    int printed;
} progress;

double search_now(void);

void search_show_progress(progress *pr, int g, int G, double best, long extra_done, int force);

void search_end_progress(progress *pr);

#endif
