/* The paper's stability test (footnote 5), experiments/lib/stability.h.
 *
 * Per quantity: the least-squares line over the cycle index k = 0..n-1
 * (gsl_fit_linear), t = slope / se(slope) with se from the fit's covariance,
 * and the two-sided p-value 2 Q(|t|; n - 2) of Student's t distribution
 * (gsl_cdf_tdist_Q). Degenerate cases: a series the line fits exactly has
 * se = 0; then p = 1 if the slope is 0 too (a flat series: no trend at all)
 * and p = 0 otherwise (a perfect non-zero trend). A non-finite value in the
 * series gives a NaN p-value, which no test passes. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_fit.h>

#include "stability.h"

#include "reference.h"

int stability_trend(const double *y, int n, trend *out)
{
    memset(out, 0, sizeof *out);
    if (n < 3)
        return 1;
    double *x = malloc((size_t)n * sizeof *x);
    if (!x)
        return 1;
    for (int k = 0; k < n; k++)
        x[k] = k;
    double c0, c1, cov00, cov01, cov11, sumsq;
    gsl_fit_linear(x, 1, y, 1, (size_t)n, &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
    free(x);
    (void)cov00;
    (void)cov01;
    out->intercept = c0;
    out->slope = c1;
    double se = sqrt(cov11);        /* cov11 = sumsq / (n - 2) / Sxx */
    if (!isfinite(c1) || !isfinite(se)) {
        out->t_stat = out->p_value = NAN;
    } else if (se == 0.0) {
        out->t_stat = c1 == 0.0 ? 0.0 : copysign(INFINITY, c1);
        out->p_value = c1 == 0.0 ? 1.0 : 0.0;
    } else {
        out->t_stat = c1 / se;
        out->p_value = 2.0 * gsl_cdf_tdist_Q(fabs(out->t_stat), (double)(n - 2));
        if (out->p_value > 1.0)
            out->p_value = 1.0;
    }
    return 0;
}

int stability_assess(const stride_log *log, int first, int n, double alpha, stability_report *out)
{
    memset(out, 0, sizeof *out);
    out->first = first;
    out->n_cycles = n;
    out->alpha = alpha;
    if (first < 0 || n < 3 || first + n > log->count)
        return 1;
    double *y = malloc(3 * (size_t)n * sizeof *y);
    if (!y)
        return 1;
    double *apex = y, *pitch = y + n, *speed = y + 2 * n;
    double time = 0.0, length = 0.0;
    for (int k = 0; k < n; k++) {
        const stride_record *r = &log->strides[first + k];
        apex[k] = r->apex_height;
        pitch[k] = r->pitch_at_touchdown;
        speed[k] = r->mean_speed;
        time += r->duration;
        length += r->length;
        out->clean_cycles += r->clean != 0;
    }
    int rc = stability_trend(apex, n, &out->apex) | stability_trend(pitch, n, &out->pitch) |
             stability_trend(speed, n, &out->speed);
    free(y);
    if (rc)
        return 1;
    out->mean_speed = time > 0 ? length / time : 0.0;
    out->stride_frequency = time > 0 ? n / time : 0.0;
    out->mean_length = length / n;
    /* p >= alpha is false for a NaN p-value, so NaN never passes. */
    out->stable = out->apex.p_value >= alpha && out->pitch.p_value >= alpha &&
                  out->speed.p_value >= alpha;
    return 0;
}

double stability_run_length(double transient, int cycles)
{
    return transient + 3.0 * cycles * REF_CYCLE_TIME + 5.0;
}
