/* The progress line of `horse search` on stderr. */
#ifndef HORSE_SEARCH_PROGRESS_H
#define HORSE_SEARCH_PROGRESS_H

typedef struct progress {
    int show;                   /* stderr is a terminal and not --quiet */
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
