/* Leading Floquet multipliers from simulation (stride_modes.h). */
#include "stride_modes.h"

#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "interrupt.h"
#include "shooting.h"
#include "status.h"
#include "stride_map.h"

const char *stride_modes_coordinate(int i)
{
    static const char *const names[HORSE_NQ - 1] = {
        "pitch", "z", "back", "neck", "hind1_angle", "hind2_angle", "fore1_angle",
        "fore2_angle", "hind1_length", "hind2_length", "fore1_length", "fore2_length"};
    return i >= 0 && i < HORSE_NQ - 1 ? names[i] : "?";
}

const char *stride_modes_kind(double re, double im)
{
    if (fabs(im) > 1e-6 * hypot(re, im))
        return "complex";
    return re < 0 ? "real -" : "real +";
}

/* The packed touchdown states x_0..x_{k-1} (row k of x, dim entries each); *last: the
 * state at the last of them. */
static int sample(horse_sim *sim, const horse_state *from, int skip, int k, double *x,
                  int *dim, stride_modes *out, horse_state *last)
{
    horse_state s = *from, e;
    horse_result r;
    for (int j = -skip; j < k; j++) {
        if (interrupt_signal())
            return 128 + interrupt_signal();
        int st = horse_sim_advance(sim, &s, STRIDE_LIMIT, HORSE_UNTIL_HIND1_TOUCHDOWN, &e, NULL,
                                   NULL, &r);
        if (st == HORSE_FELL) {
            snprintf(out->err, sizeof out->err, "the horse fell at t = %.4f s: %s", r.t_end,
                     r.reason);
            return ANALYSIS_FELL;
        }
        if (st != HORSE_STOPPED) {
            snprintf(out->err, sizeof out->err, "no hind1 touchdown within %g s after t = %.4f s",
                     STRIDE_LIMIT, s.t);
            return ANALYSIS_FAILED;
        }
        if (j >= 0) {
            double v[SHOOT_MAX_DIM];
            int n = stride_map_pack(&e, v);
            if (j > 0 && n != *dim) {
                snprintf(out->err, sizeof out->err, "touchdown %d has another discrete state "
                                                    "than the one before", j);
                return ANALYSIS_FAILED;
            }
            *dim = n;
            memcpy(x + (size_t)j * SHOOT_MAX_DIM, v, sizeof v);
        }
        s = e;
    }
    *last = s;
    return ANALYSIS_OK;
}

/* The leading eigenvector of the fitted map A (r x r, on the span of U's first r
 * columns, p of them) back in the packed state's units: out->lead_mode. Left zero if
 * LAPACK fails (the eigenvalues are already out). */
static void lead_mode(int r, const double *A, const double *U, int p, int n,
                      const double *scale, stride_modes *out)
{
    double m[STRIDE_MODES_MAX * STRIDE_MODES_MAX], vr[STRIDE_MODES_MAX * STRIDE_MODES_MAX];
    double wr[STRIDE_MODES_MAX], wi[STRIDE_MODES_MAX], dummy[1];
    memcpy(m, A, (size_t)r * r * sizeof *m);
    if (LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'V', r, m, r, wr, wi, dummy, 1, vr, r) != 0)
        return;
    int j = 0;
    for (int k = 1; k < r; k++)
        if (hypot(wr[k], wi[k]) > hypot(wr[j], wi[j]))
            j = k;
    /* A complex pair's vector is vr[:, jr] + i vr[:, ji]. */
    int jr = j, ji = -1;
    if (wi[j] > 0)
        ji = j + 1;
    else if (wi[j] < 0) {
        jr = j - 1;
        ji = j;
    }
    double q_max = 0;
    for (int i = 0; i < n; i++) {
        double re = 0, im = 0;
        for (int a = 0; a < r; a++) {
            re += U[(size_t)i * p + a] * vr[a * r + jr];
            im += ji >= 0 ? U[(size_t)i * p + a] * vr[a * r + ji] : 0;
        }
        out->lead_mode[i] = scale[i] * hypot(re, im);
        if (i < HORSE_NQ - 1)
            q_max = fmax(q_max, out->lead_mode[i]);
    }
    for (int i = 0; i < n && q_max > 0; i++)
        out->lead_mode[i] /= q_max;
}

/* Sample and fit; with cycle, also the fit's fixed point as a touchdown state (the
 * discrete state of the last touchdown sampled). */
static int sample_and_fit(horse_sim *sim, const horse_state *from, int skip, int strides,
                          double rel_tol, int rank_max, stride_modes *out, horse_state *cycle)
{
    memset(out, 0, sizeof *out);
    out->max_modulus = NAN;
    if (strides < 2) {
        snprintf(out->err, sizeof out->err, "needs at least 2 strides");
        return ANALYSIS_BAD_INPUT;
    }
    int k = strides + 2, n = 0;
    double *x = malloc((size_t)k * SHOOT_MAX_DIM * sizeof *x);
    if (!x) {
        snprintf(out->err, sizeof out->err, "out of memory");
        return ANALYSIS_FAILED;
    }
    horse_state last;
    double fixed[SHOOT_MAX_DIM];
    int rc = sample(sim, from, skip, k, x, &n, out, &last);
    if (rc == ANALYSIS_OK)
        rc = stride_modes_fit(x, SHOOT_MAX_DIM, k, n, rel_tol, rank_max, out,
                              cycle ? fixed : NULL);
    if (rc == ANALYSIS_OK && cycle)
        stride_map_unpack(&last, fixed, cycle);
    free(x);
    return rc;
}

int stride_modes_estimate(horse_sim *sim, const horse_state *from, int skip, int strides,
                          double rel_tol, int rank_max, stride_modes *out)
{
    return sample_and_fit(sim, from, skip, strides, rel_tol, rank_max, out, NULL);
}

int stride_modes_settle(horse_sim *sim, const horse_state *from, int skip, int strides,
                        double rel_tol, int rank_max, stride_modes *out, horse_state *cycle)
{
    return sample_and_fit(sim, from, skip, strides, rel_tol, rank_max, out, cycle);
}

int stride_modes_fit(const double *x, int stride, int k, int n, double rel_tol, int rank_max,
                     stride_modes *out, double *fixed_point)
{
    memset(out, 0, sizeof *out);
    out->max_modulus = NAN;
    int m = k - 2;
    if (m < 2 || n < 1 || rank_max < 1 || rank_max > STRIDE_MODES_MAX) {
        snprintf(out->err, sizeof out->err, "needs at least 4 touchdown states and 1..%d modes",
                 STRIDE_MODES_MAX);
        return ANALYSIS_BAD_INPUT;
    }
    double *X = malloc((size_t)n * m * sizeof *X);  /* n x m, column j = d_j */
    double *Y = malloc((size_t)n * m * sizeof *Y);  /* column j = d_{j+1} */
    double *scale = malloc((size_t)n * sizeof *scale);
    int rc = ANALYSIS_OK;
    if (!X || !Y || !scale) {
        snprintf(out->err, sizeof out->err, "out of memory");
        rc = ANALYSIS_FAILED;
        goto done;
    }
    out->dim = n;
    out->strides = m;
    /* Each entry scaled by its largest difference, so that metres, radians and
     * seconds weigh alike in the SVD (the eigenvalues of a full-rank fit do not
     * depend on it; the truncation does). */
    for (int i = 0; i < n; i++) {
        scale[i] = 0.0;
        for (int j = 0; j + 1 < k; j++)
            scale[i] = fmax(scale[i], fabs(x[(size_t)(j + 1) * stride + i] -
                                           x[(size_t)j * stride + i]));
        if (!(scale[i] > 0))
            scale[i] = 1.0;
    }
    out->first_diff = out->last_diff = 0.0;
    for (int j = 0; j < m; j++)
        for (int i = 0; i < n; i++) {
            double d0 = x[(size_t)(j + 1) * stride + i] - x[(size_t)j * stride + i];
            double d1 = x[(size_t)(j + 2) * stride + i] -
                        x[(size_t)(j + 1) * stride + i];
            X[(size_t)i * m + j] = d0 / scale[i];
            Y[(size_t)i * m + j] = d1 / scale[i];
            if (j == 0)
                out->first_diff = fmax(out->first_diff, fabs(d0));
            if (j == m - 1)
                out->last_diff = fmax(out->last_diff, fabs(d1));
        }
    /* X = U S V^T (thin; X is overwritten by the SVD). */
    int p = n < m ? n : m;
    double *Xc = malloc((size_t)n * m * sizeof *Xc);
    double *U = malloc((size_t)n * p * sizeof *U), *S = malloc((size_t)p * sizeof *S);
    double *VT = malloc((size_t)p * m * sizeof *VT), *work = malloc((size_t)p * sizeof *work);
    if (!Xc || !U || !S || !VT || !work) {
        snprintf(out->err, sizeof out->err, "out of memory");
        rc = ANALYSIS_FAILED;
        goto svd_done;
    }
    memcpy(Xc, X, (size_t)n * m * sizeof *Xc);
    if (LAPACKE_dgesvd(LAPACK_ROW_MAJOR, 'S', 'S', n, m, Xc, m, S, U, p, VT, m, work) != 0 ||
        !(S[0] > 0)) {
        snprintf(out->err, sizeof out->err, "the SVD of the stride differences failed");
        rc = ANALYSIS_FAILED;
        goto svd_done;
    }
    int r = 0;
    while (r < p && r < rank_max && r < m - 1 && S[r] > rel_tol * S[0])
        r++;
    out->rank = r;
    out->sigma_ratio = S[r - 1] / S[0];
    /* A~ = U_r^T Y V_r S_r^-1 (r x r), the fitted map on the modes' span. */
    double A[STRIDE_MODES_MAX * STRIDE_MODES_MAX];
    for (int a = 0; a < r; a++)
        for (int b = 0; b < r; b++) {
            double sum = 0.0;
            for (int i = 0; i < n; i++) {
                double yv = 0.0;
                for (int j = 0; j < m; j++)
                    yv += Y[(size_t)i * m + j] * VT[(size_t)b * m + j];
                sum += U[(size_t)i * p + a] * yv;
            }
            A[a * r + b] = sum / S[b];
        }
    /* The fit's residual on the data: Y against U_r A~ U_r^T X. */
    double num = 0.0, den = 0.0;
    for (int j = 0; j < m; j++) {
        double c[STRIDE_MODES_MAX], ac[STRIDE_MODES_MAX];
        for (int a = 0; a < r; a++) {
            c[a] = 0.0;
            for (int i = 0; i < n; i++)
                c[a] += U[(size_t)i * p + a] * X[(size_t)i * m + j];
        }
        for (int a = 0; a < r; a++) {
            ac[a] = 0.0;
            for (int b = 0; b < r; b++)
                ac[a] += A[a * r + b] * c[b];
        }
        for (int i = 0; i < n; i++) {
            double f = 0.0;
            for (int a = 0; a < r; a++)
                f += U[(size_t)i * p + a] * ac[a];
            double y = Y[(size_t)i * m + j];
            num += (y - f) * (y - f);
            den += y * y;
        }
    }
    out->fit_residual = den > 0 ? sqrt(num / den) : NAN;
    int trivial;
    double alignment;
    if (shoot_eigenvalues(r, A, NULL, out->re, out->im, &trivial, &alignment) != 0) {
        snprintf(out->err, sizeof out->err, "LAPACK found no eigenvalues of the fitted map");
        rc = ANALYSIS_FAILED;
        goto svd_done;
    }
    out->max_modulus = hypot(out->re[0], out->im[0]);
    lead_mode(r, A, U, p, n, scale, out);
    if (fixed_point) {
        /* The fitted affine map's fixed point from the last state but one, x_{k-2}: x* =
         * x_{k-2} + (I - A)^-1 d_{k-2}, with d_{k-2} (the last column of Y) and A on the
         * modes' span. Defined whatever the multipliers' moduli, unless one is 1. */
        double IA[STRIDE_MODES_MAX * STRIDE_MODES_MAX], w[STRIDE_MODES_MAX];
        lapack_int piv[STRIDE_MODES_MAX];
        for (int a = 0; a < r; a++) {
            w[a] = 0.0;
            for (int i = 0; i < n; i++)
                w[a] += U[(size_t)i * p + a] * Y[(size_t)i * m + m - 1];
            for (int b = 0; b < r; b++)
                IA[a * r + b] = (a == b) - A[a * r + b];
        }
        if (LAPACKE_dgesv(LAPACK_ROW_MAJOR, r, 1, IA, r, piv, w, 1) != 0) {
            snprintf(out->err, sizeof out->err, "the fitted map has a multiplier 1: no fixed point");
            rc = ANALYSIS_FAILED;
            goto svd_done;
        }
        for (int i = 0; i < n; i++) {
            double dx = 0.0;
            for (int a = 0; a < r; a++)
                dx += U[(size_t)i * p + a] * w[a];
            fixed_point[i] = x[(size_t)(k - 2) * stride + i] + scale[i] * dx;
        }
    }
svd_done:
    free(Xc);
    free(U);
    free(S);
    free(VT);
    free(work);
done:
    free(X);
    free(Y);
    free(scale);
    return rc;
}
