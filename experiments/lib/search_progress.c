/* The progress line of `horse search` (search_progress.h). */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <time.h>

#include "search_progress.h"

double search_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void duration_text(double s, char *buf, size_t n)
{
    if (!isfinite(s) || s < 0) {
        snprintf(buf, n, "?");
        return;
    }
    long t = (long)(s + 0.5);
    if (t >= 3600)
        snprintf(buf, n, "%ldh%02ldm", t / 3600, (t / 60) % 60);
    else if (t >= 60)
        snprintf(buf, n, "%ldm%02lds", t / 60, t % 60);
    else
        snprintf(buf, n, "%lds", t);
}

void search_show_progress(progress *pr, int g, int G, double best, long extra_done, int force)
{
    if (!pr->show)
        return;
    double t = search_now();
    if (!force && t - pr->last_print < 0.5)
        return;
    pr->last_print = t;
    long done = pr->evals + extra_done;
    double elapsed = t - pr->t_start;
    double rate = elapsed > 0 && done > 0 ? done / elapsed : NAN;
    char eta[32];
    duration_text(rate > 0 ? (pr->evals_left - extra_done) / rate : NAN, eta, sizeof eta);
    char bf[32];
    if (isfinite(best))
        snprintf(bf, sizeof bf, "%.3f", best);
    else
        snprintf(bf, sizeof bf, "-");
    fprintf(pr->out, "\r\033[Kgeneration %d/%d  best %s  %.2f eval/s  %s left", g, G, bf,
            isfinite(rate) ? rate : 0.0, eta);
    fflush(pr->out);
    pr->printed = 1;
}

void search_end_progress(progress *pr)
{
    if (pr->show && pr->printed) {
        fputc('\n', pr->out);
        pr->printed = 0;
    }
}
