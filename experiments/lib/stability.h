/* The paper's stability test (footnote 5): over 20 running cycles, no
 * significant linear trend (least squares, p < .05) in maximum aerial height,
 * pitch and forward velocity. Statistics by GSL. */
#ifndef HORSE_STABILITY_H
#define HORSE_STABILITY_H

#include "strides.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Least-squares line y = intercept + slope * k over k = 0..n-1, and the
 * two-sided p-value of the slope (t test, n - 2 degrees of freedom). */
typedef struct trend {
    double slope, intercept;
    double t_stat, p_value;     /* p = 1 for an exactly flat series */
} trend;

/* 0 on success; non-zero if n < 3. */
int stability_trend(const double *y, int n, trend *out);

typedef struct stability_report {
    int first, n_cycles;        /* strides used: first .. first + n_cycles - 1 */
    trend apex, pitch, speed;   /* per-cycle apex height (m), pitch at hind1 touchdown (rad), mean speed (m/s) */
    double alpha;               /* significance level (0.05) */
    int clean_cycles;           /* clean strides among those used */
    double mean_speed;          /* m/s over the cycles */
    double stride_frequency;    /* Hz, cycles / time */
    double mean_length;         /* m */
    int stable;                 /* 1: enough cycles, every p >= alpha */
} stability_report;

/* Test strides first .. first + n - 1 of the log. Returns non-zero if the
 * log holds fewer strides. */
int stability_assess(const stride_log *log, int first, int n, double alpha, stability_report *out);

/* The test's defaults, as literals so that --help can print them: the paper's 20
 * running cycles, after a transient of 5 s. */
#define STABILITY_CYCLES 20
#define STABILITY_TRANSIENT_S 5
/* The range of --cycles: a trend needs 3 points; the stride log holds STRIDE_MAX
 * strides, one of them before the window and one unfinished after it. */
#define STABILITY_MIN_CYCLES 3
#define STABILITY_MAX_CYCLES (STRIDE_MAX - 2)

/* The run a test of `cycles` strides after `transient` s needs by default (s): three
 * times the cycles at the paper's 0.447 s stride, and 5 s more, so that a slow or
 * unclean start still leaves the cycles. horse check, phases, sweep and the gait
 * metrics all use it; STABILITY_RUN_LENGTH_TEXT says it in --help. */
double stability_run_length(double transient, int cycles);
#define STABILITY_RUN_LENGTH_TEXT "transient + 3 N 0.447 + 5 s"

#ifdef __cplusplus
}
#endif
#endif
