/* Multiple shooting for periodic orbits (see shooting.h). */
#include "shooting.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>
#include <umfpack.h>

void shoot_default_options(shoot_options *o)
{
    o->tol = 1e-8;
    o->stale_tol = 0.0;
    o->max_iter = 12;
    o->fd_step = 1e-6;
    o->fd_time = 1e-6;
    o->central = 1;
    o->stall_ratio = 0.1;
    o->final_jacobian = 1;
    o->log = NULL;
}

/* The Jacobian of the shooting equations, one dense block per segment. */
struct shoot_jacobian {
    int m;
    int dim[SHOOT_MAX_SEGMENTS];
    double *a[SHOOT_MAX_SEGMENTS];   /* dPhi_k/dx_k, n_{k+1} x n_k, row-major */
    double *b[SHOOT_MAX_SEGMENTS];   /* dPhi_k/dT, n_{k+1} */
    double *c[SHOOT_MAX_SEGMENTS];   /* dPhi_k/dlambda, n_{k+1} (continuation only) */
    double grad[SHOOT_MAX_DIM];      /* dg/dx_0 */
    int valid;                       /* has been evaluated somewhere */
};

static int next(const shoot_problem *p, int k) { return (k + 1) % p->segments; }

static int problem_ok(const shoot_problem *p, char *msg, size_t n)
{
    if (p->segments < 1 || p->segments > SHOOT_MAX_SEGMENTS) {
        snprintf(msg, n, "%d segments (allowed 1..%d)", p->segments, SHOOT_MAX_SEGMENTS);
        return 0;
    }
    for (int k = 0; k < p->segments; k++) {
        if (p->dim[k] < 1 || p->dim[k] > SHOOT_MAX_DIM) {
            snprintf(msg, n, "segment %d: dimension %d (allowed 1..%d)", k, p->dim[k],
                     SHOOT_MAX_DIM);
            return 0;
        }
        if (!(p->cut[k + 1] > p->cut[k])) {
            snprintf(msg, n, "cut fractions must increase (cut %d = %g, cut %d = %g)", k,
                     p->cut[k], k + 1, p->cut[k + 1]);
            return 0;
        }
    }
    if (p->cut[0] != 0.0 || p->cut[p->segments] != 1.0) {
        snprintf(msg, n, "cut fractions must run from 0 to 1");
        return 0;
    }
    return 1;
}

shoot_jacobian *shoot_jacobian_new(const shoot_problem *p)
{
    char msg[128];
    if (!problem_ok(p, msg, sizeof msg))
        return NULL;
    shoot_jacobian *j = calloc(1, sizeof *j);
    if (!j)
        return NULL;
    j->m = p->segments;
    for (int k = 0; k < p->segments; k++) {
        j->dim[k] = p->dim[k];
        int rows = p->dim[next(p, k)];
        j->a[k] = calloc((size_t)rows * (size_t)p->dim[k], sizeof(double));
        j->b[k] = calloc((size_t)rows, sizeof(double));
        j->c[k] = calloc((size_t)rows, sizeof(double));
        if (!j->a[k] || !j->b[k] || !j->c[k]) {
            shoot_jacobian_free(j);
            return NULL;
        }
    }
    return j;
}

void shoot_jacobian_free(shoot_jacobian *j)
{
    if (!j)
        return;
    for (int k = 0; k < j->m; k++) {
        free(j->a[k]);
        free(j->b[k]);
        free(j->c[k]);
    }
    free(j);
}

static void logf_(const shoot_options *o, const char *fmt, ...)
{
    if (!o->log)
        return;
    va_list ap;
    va_start(ap, fmt);
    vfprintf(o->log, fmt, ap);
    va_end(ap);
    fflush(o->log);
}

/* Offsets of each x_k in the stacked unknowns. */
static void offsets(const shoot_problem *p, int *off, int *total)
{
    int s = 0;
    for (int k = 0; k < p->segments; k++) {
        off[k] = s;
        s += p->dim[k];
    }
    *total = s;
}

static double duration(const shoot_problem *p, int k, double period)
{
    return (p->cut[k + 1] - p->cut[k]) * period;
}

/* The arclength condition's residual at (x_0, lambda). */
static double arc_residual(const shoot_problem *p, const shoot_arclength *arc, const double *x0,
                           double lambda)
{
    int n0 = p->dim[0];
    double s = arc->a[n0] * (lambda - arc->base[n0]);
    for (int i = 0; i < n0; i++)
        s += arc->a[i] * (x0[i] - arc->base[i]);
    return s - arc->ds;
}

/* Residuals at (x, period, lambda): r (total values, r_k at off[next(k)]...
 * stored in segment order: r_k at row offset of x_{k+1}), g, and with arc
 * the arclength residual *h. Also keeps every segment's end state in y (same
 * layout as r). Returns 0 or non-zero with msg. */
static int residuals(const shoot_problem *p, const shoot_arclength *arc, const double *x,
                     double period, double lambda, double *y, double *r, double *g, double *h,
                     double *norm, long *flows, char *msg, size_t n)
{
    int off[SHOOT_MAX_SEGMENTS], total;
    offsets(p, off, &total);
    double worst = 0.0;
    *h = 0.0;
    if (arc) {
        arc->set_param(p->user, lambda);
        *h = arc_residual(p, arc, x, lambda);
        worst = fabs(*h);
    }
    for (int k = 0; k < p->segments; k++) {
        int kn = next(p, k);
        double *yk = y + off[kn];
        (*flows)++;
        if (p->flow(p->user, k, x + off[k], duration(p, k, period), yk, msg, n))
            return 1;
        for (int i = 0; i < p->dim[kn]; i++) {
            r[off[kn] + i] = yk[i] - x[off[kn] + i];
            if (!isfinite(r[off[kn] + i])) {
                snprintf(msg, n, "segment %d: the flow is not finite", k);
                return 1;
            }
            worst = fmax(worst, fabs(r[off[kn] + i]));
        }
    }
    *g = p->phase(p->user, x);
    worst = fmax(worst, fabs(*g));
    *norm = worst;
    return 0;
}

/* dPhi_k/dlambda by central differences; the parameter is left at lambda. */
static int param_columns(const shoot_problem *p, const shoot_arclength *arc, shoot_jacobian *J,
                         const double *x, double period, double lambda, long *flows, char *msg,
                         size_t n)
{
    int off[SHOOT_MAX_SEGMENTS], total;
    offsets(p, off, &total);
    double yp[SHOOT_MAX_DIM], ym[SHOOT_MAX_DIM];
    int rc = 0;
    for (int k = 0; k < p->segments && !rc; k++) {
        int rows = p->dim[next(p, k)];
        double tau = duration(p, k, period);
        char why[200];
        arc->set_param(p->user, lambda + arc->fd_param);
        (*flows)++;
        if (p->flow(p->user, k, x + off[k], tau, yp, why, sizeof why) == 0) {
            arc->set_param(p->user, lambda - arc->fd_param);
            (*flows)++;
            if (p->flow(p->user, k, x + off[k], tau, ym, why, sizeof why) == 0) {
                for (int i = 0; i < rows; i++)
                    J->c[k][i] = (yp[i] - ym[i]) / (2.0 * arc->fd_param);
                continue;
            }
        }
        snprintf(msg, n, "Jacobian, segment %d, parameter perturbed: %.180s", k, why);
        rc = 1;
    }
    arc->set_param(p->user, lambda);
    return rc;
}

/* Finite-difference Jacobian at (x, period, lambda); y holds the flows at x. */
static int jacobian(const shoot_problem *p, const shoot_options *o, const shoot_arclength *arc,
                    shoot_jacobian *J, const double *x, double period, double lambda,
                    const double *y, long *flows, char *msg, size_t n)
{
    int off[SHOOT_MAX_SEGMENTS], total;
    offsets(p, off, &total);
    double xp[SHOOT_MAX_DIM], yp[SHOOT_MAX_DIM], ym[SHOOT_MAX_DIM];
    if (arc)
        arc->set_param(p->user, lambda);
    for (int k = 0; k < p->segments; k++) {
        int nk = p->dim[k], kn = next(p, k), rows = p->dim[kn];
        const double *xk = x + off[k], *y0 = y + off[kn];
        double tau = duration(p, k, period);
        char why[200];
        for (int j = 0; j < nk; j++) {
            memcpy(xp, xk, (size_t)nk * sizeof(double));
            xp[j] = xk[j] + o->fd_step;
            (*flows)++;
            if (p->flow(p->user, k, xp, tau, yp, why, sizeof why)) {
                snprintf(msg, n, "Jacobian, segment %d, coordinate %d perturbed: %.180s", k, j,
                         why);
                return 1;
            }
            if (o->central) {
                xp[j] = xk[j] - o->fd_step;
                (*flows)++;
                if (p->flow(p->user, k, xp, tau, ym, why, sizeof why)) {
                    snprintf(msg, n, "Jacobian, segment %d, coordinate %d perturbed: %.180s", k, j,
                             why);
                    return 1;
                }
                for (int i = 0; i < rows; i++)
                    J->a[k][i * nk + j] = (yp[i] - ym[i]) / (2.0 * o->fd_step);
            } else {
                for (int i = 0; i < rows; i++)
                    J->a[k][i * nk + j] = (yp[i] - y0[i]) / o->fd_step;
            }
        }
        /* dPhi_k/dT = (cut_{k+1} - cut_k) dPhi_k/dtau. */
        double dc = p->cut[k + 1] - p->cut[k];
        (*flows)++;
        if (p->flow(p->user, k, xk, tau + o->fd_time, yp, why, sizeof why)) {
            snprintf(msg, n, "Jacobian, segment %d, duration perturbed: %.180s", k, why);
            return 1;
        }
        if (o->central) {
            (*flows)++;
            if (p->flow(p->user, k, xk, tau - o->fd_time, ym, why, sizeof why)) {
                snprintf(msg, n, "Jacobian, segment %d, duration perturbed: %.180s", k, why);
                return 1;
            }
            for (int i = 0; i < rows; i++)
                J->b[k][i] = dc * (yp[i] - ym[i]) / (2.0 * o->fd_time);
        } else {
            for (int i = 0; i < rows; i++)
                J->b[k][i] = dc * (yp[i] - y0[i]) / o->fd_time;
        }
    }
    /* The phase condition needs no integration. */
    memcpy(xp, x, (size_t)p->dim[0] * sizeof(double));
    for (int j = 0; j < p->dim[0]; j++) {
        double keep = xp[j];
        xp[j] = keep + o->fd_step;
        double gp = p->phase(p->user, xp);
        xp[j] = keep - o->fd_step;
        double gm = p->phase(p->user, xp);
        xp[j] = keep;
        J->grad[j] = (gp - gm) / (2.0 * o->fd_step);
    }
    if (arc && param_columns(p, arc, J, x, period, lambda, flows, msg, n))
        return 1;
    J->valid = 1;
    return 0;
}

/* Solve J d = -[r; g; h] with UMFPACK. d has total + 1 entries (the last is
 * dT), with arc total + 2 (then dlambda). */
static int newton_direction(const shoot_problem *p, const shoot_arclength *arc,
                            const shoot_jacobian *J, const double *r, double g, double h,
                            double *d, char *msg, size_t n)
{
    int off[SHOOT_MAX_SEGMENTS], total;
    offsets(p, off, &total);
    int N = total + 1 + (arc != NULL);
    size_t nz = 0;
    for (int k = 0; k < p->segments; k++) {
        int rows = p->dim[next(p, k)];
        nz += (size_t)rows * (size_t)p->dim[k] + 3u * (size_t)rows;
    }
    nz += 2u * (size_t)p->dim[0] + 1u;
    int *ti = malloc(nz * sizeof *ti), *tj = malloc(nz * sizeof *tj);
    double *tx = malloc(nz * sizeof *tx);
    int *ap = malloc((size_t)(N + 1) * sizeof *ap), *ai = malloc(nz * sizeof *ai);
    double *ax = malloc(nz * sizeof *ax), *rhs = malloc((size_t)N * sizeof *rhs);
    int rc = 1;
    void *sym = NULL, *num = NULL;
    if (!ti || !tj || !tx || !ap || !ai || !ax || !rhs) {
        snprintf(msg, n, "out of memory");
        goto done;
    }
    size_t e = 0;
    for (int k = 0; k < p->segments; k++) {
        int kn = next(p, k), nk = p->dim[k], rows = p->dim[kn];
        int row0 = off[kn];          /* r_k lives where x_{k+1} does */
        for (int i = 0; i < rows; i++) {
            for (int j = 0; j < nk; j++) {
                ti[e] = row0 + i; tj[e] = off[k] + j; tx[e] = J->a[k][i * nk + j]; e++;
            }
            ti[e] = row0 + i; tj[e] = off[kn] + i; tx[e] = -1.0; e++;
            ti[e] = row0 + i; tj[e] = total; tx[e] = J->b[k][i]; e++;
            if (arc) {
                ti[e] = row0 + i; tj[e] = total + 1; tx[e] = J->c[k][i]; e++;
            }
        }
    }
    for (int j = 0; j < p->dim[0]; j++) {
        ti[e] = total; tj[e] = off[0] + j; tx[e] = J->grad[j]; e++;
    }
    if (arc) {
        for (int j = 0; j < p->dim[0]; j++) {
            ti[e] = total + 1; tj[e] = off[0] + j; tx[e] = arc->a[j]; e++;
        }
        ti[e] = total + 1; tj[e] = total + 1; tx[e] = arc->a[p->dim[0]]; e++;
        rhs[total + 1] = -h;
    }
    for (int i = 0; i < total; i++)
        rhs[i] = -r[i];
    rhs[total] = -g;
    /* Duplicates (M = 1: A_0 and -I share a block) are summed by UMFPACK. */
    int st = umfpack_di_triplet_to_col(N, N, (int)e, ti, tj, tx, ap, ai, ax, NULL);
    if (st != UMFPACK_OK) {
        snprintf(msg, n, "UMFPACK triplet_to_col failed (status %d)", st);
        goto done;
    }
    st = umfpack_di_symbolic(N, N, ap, ai, ax, &sym, NULL, NULL);
    if (st != UMFPACK_OK) {
        snprintf(msg, n, "UMFPACK symbolic analysis failed (status %d)", st);
        goto done;
    }
    st = umfpack_di_numeric(ap, ai, ax, sym, &num, NULL, NULL);
    if (st != UMFPACK_OK) {
        snprintf(msg, n, st == UMFPACK_WARNING_singular_matrix
                             ? "the Newton matrix is singular (a multiplier 1 besides the flow's, "
                               "or a phase condition transverse to nothing)"
                             : "UMFPACK factorization failed (status %d)", st);
        goto done;
    }
    st = umfpack_di_solve(UMFPACK_A, ap, ai, ax, d, rhs, num, NULL, NULL);
    if (st != UMFPACK_OK) {
        snprintf(msg, n, "UMFPACK solve failed (status %d)", st);
        goto done;
    }
    rc = 0;
done:
    if (num)
        umfpack_di_free_numeric(&num);
    if (sym)
        umfpack_di_free_symbolic(&sym);
    free(ti); free(tj); free(tx); free(ap); free(ai); free(ax); free(rhs);
    return rc;
}

/* ------------------------------------------------------------ multipliers */

typedef struct eig_entry {
    double re, im, mod;
    int index;                   /* dgeev's index */
} eig_entry;

static int by_modulus(const void *a, const void *b)
{
    const eig_entry *x = a, *y = b;
    if (x->mod != y->mod)
        return x->mod > y->mod ? -1 : 1;
    if (x->re != y->re)
        return x->re > y->re ? -1 : 1;
    if (x->im != y->im)
        return x->im > y->im ? -1 : 1;
    return x->index - y->index;
}

int shoot_eigenvalues(int n, const double *a, const double *flow, double *re, double *im,
                      int *trivial, double *alignment)
{
    double *m = malloc((size_t)n * (size_t)n * sizeof *m);
    double *vr = malloc((size_t)n * (size_t)n * sizeof *vr);
    double wr[SHOOT_MAX_DIM], wi[SHOOT_MAX_DIM], dummy[1];
    if (!m || !vr || n > SHOOT_MAX_DIM) {
        free(m);
        free(vr);
        return 1;
    }
    memcpy(m, a, (size_t)n * (size_t)n * sizeof *m);
    lapack_int info = LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', flow ? 'V' : 'N', n, m, n, wr, wi,
                                    dummy, 1, vr, n);
    if (info != 0) {
        free(m);
        free(vr);
        return 1;
    }
    /* Alignment of each eigenvector with the flow direction: for a complex
     * pair the vector is vr[:, j] +- i vr[:, j + 1]. */
    double align[SHOOT_MAX_DIM];
    for (int j = 0; j < n; j++)
        align[j] = 0.0;
    if (flow) {
        double ff = 0.0;
        for (int i = 0; i < n; i++)
            ff += flow[i] * flow[i];
        for (int j = 0; j < n; j++) {
            int jr = j, ji = -1;
            if (wi[j] > 0.0)
                ji = j + 1;
            else if (wi[j] < 0.0) {
                jr = j - 1;
                ji = j;
            }
            double pr = 0.0, pi = 0.0, vv = 0.0;
            for (int i = 0; i < n; i++) {
                double a_ = vr[i * n + jr], b_ = ji >= 0 ? vr[i * n + ji] : 0.0;
                pr += a_ * flow[i];
                pi += b_ * flow[i];
                vv += a_ * a_ + b_ * b_;
            }
            align[j] = vv > 0 && ff > 0 ? sqrt(pr * pr + pi * pi) / sqrt(vv * ff) : 0.0;
        }
    }
    eig_entry e[SHOOT_MAX_DIM];
    for (int j = 0; j < n; j++) {
        e[j].re = wr[j];
        e[j].im = wi[j];
        e[j].mod = hypot(wr[j], wi[j]);
        e[j].index = j;
    }
    qsort(e, (size_t)n, sizeof e[0], by_modulus);
    int best = 0;
    for (int j = 0; j < n; j++) {
        re[j] = e[j].re;
        im[j] = e[j].im;
        if (align[e[j].index] > align[e[best].index])
            best = j;
    }
    if (trivial)
        *trivial = flow ? best : -1;
    if (alignment)
        *alignment = flow ? align[e[best].index] : 0.0;
    free(m);
    free(vr);
    return 0;
}

/* Monodromy A_{M-1} ... A_0 and the flow direction at x_0. */
static void monodromy(const shoot_problem *p, const shoot_jacobian *J, shoot_result *r)
{
    int n0 = p->dim[0];
    double cur[SHOOT_MAX_DIM * SHOOT_MAX_DIM], tmp[SHOOT_MAX_DIM * SHOOT_MAX_DIM];
    int rows = n0;
    /* cur = identity (n0 x n0), then cur = A_k cur. */
    for (int i = 0; i < n0; i++)
        for (int j = 0; j < n0; j++)
            cur[i * n0 + j] = i == j;
    for (int k = 0; k < p->segments; k++) {
        int nk = p->dim[k], out = p->dim[next(p, k)];
        for (int i = 0; i < out; i++)
            for (int j = 0; j < n0; j++) {
                double s = 0.0;
                for (int l = 0; l < nk; l++)
                    s += J->a[k][i * nk + l] * cur[l * n0 + j];
                tmp[i * n0 + j] = s;
            }
        rows = out;
        memcpy(cur, tmp, (size_t)rows * (size_t)n0 * sizeof(double));
    }
    memcpy(r->monodromy, cur, (size_t)n0 * (size_t)n0 * sizeof(double));
    int last = p->segments - 1;
    double dc = p->cut[last + 1] - p->cut[last];
    for (int i = 0; i < n0; i++)
        r->flow_direction[i] = J->b[last][i] / dc;
}

/* ------------------------------------------------------------------ Newton */

static int solve(const shoot_problem *p, const shoot_options *o, const shoot_arclength *arc,
                 shoot_jacobian *J, double *x, double *period, double *lambda, shoot_result *r)
{
    memset(r, 0, sizeof *r);
    if (!problem_ok(p, r->message, sizeof r->message))
        return 1;
    if (!J || J->m != p->segments) {
        snprintf(r->message, sizeof r->message, "Jacobian storage does not fit the problem");
        return 1;
    }
    for (int k = 0; k < p->segments; k++)
        if (J->dim[k] != p->dim[k]) {
            snprintf(r->message, sizeof r->message, "Jacobian storage does not fit the problem");
            return 1;
        }
    int off[SHOOT_MAX_SEGMENTS], total;
    offsets(p, off, &total);
    size_t sz = (size_t)total + 2;
    double *y = malloc(sz * sizeof *y), *res = malloc(sz * sizeof *res);
    double *d = malloc(sz * sizeof *d), *xt = malloc(sz * sizeof *xt);
    double *yt = malloc(sz * sizeof *yt), *rt = malloc(sz * sizeof *rt);
    int rc = 1;
    if (!y || !res || !d || !xt || !yt || !rt) {
        snprintf(r->message, sizeof r->message, "out of memory");
        goto done;
    }
    double g, h, norm;
    if (residuals(p, arc, x, *period, *lambda, y, res, &g, &h, &norm, &r->flows, r->message,
                  sizeof r->message)) {
        char why[256];
        snprintf(why, sizeof why, "%s", r->message);
        snprintf(r->message, sizeof r->message, "at the initial guess: %.200s", why);
        goto done;
    }
    logf_(o, "shooting: start, residual %.3e, period %.9f\n", norm, *period);
    int fresh = 0;               /* the Jacobian was evaluated at the current x */
    int stale = !J->valid;       /* the Jacobian must be re-evaluated before the next step */
    while (norm >= o->tol && !(stale && norm < o->stale_tol)) {
        if (r->iterations >= o->max_iter) {
            snprintf(r->message, sizeof r->message,
                     "no convergence in %d Newton steps (residual %.3e, tolerance %.3e)",
                     o->max_iter, norm, o->tol);
            goto done;
        }
        if (stale && !fresh) {
            if (jacobian(p, o, arc, J, x, *period, *lambda, y, &r->flows, r->message,
                         sizeof r->message))
                goto done;
            r->jacobians++;
            fresh = 1;
            stale = 0;
        }
        if (newton_direction(p, arc, J, res, g, h, d, r->message, sizeof r->message))
            goto done;
        /* Damped step: halve until the residual shrinks and the flow is defined. */
        double alpha = 1.0, tnorm = 0.0, tg = 0.0, th = 0.0, tperiod = 0.0;
        double tlambda = *lambda;
        int ok = 0;
        char why[256] = "";
        for (int half = 0; half < 6; half++, alpha *= 0.5) {
            for (int i = 0; i < total; i++)
                xt[i] = x[i] + alpha * d[i];
            tperiod = *period + alpha * d[total];
            if (arc)
                tlambda = *lambda + alpha * d[total + 1];
            if (!(tperiod > 0)) {
                snprintf(why, sizeof why, "the period would not be positive");
                continue;
            }
            if (residuals(p, arc, xt, tperiod, tlambda, yt, rt, &tg, &th, &tnorm, &r->flows, why,
                          sizeof why))
                continue;
            if (tnorm < norm) {
                ok = 1;
                break;
            }
            snprintf(why, sizeof why, "the residual grew to %.3e", tnorm);
        }
        if (!ok) {
            if (!fresh) {
                /* A chord step failed: try again with a new Jacobian. */
                stale = 1;
                logf_(o, "shooting: chord step failed (%s), new Jacobian\n", why);
                continue;
            }
            snprintf(r->message, sizeof r->message,
                     "Newton step %d failed: %.180s (residual %.3e)", r->iterations + 1, why, norm);
            goto done;
        }
        double step = 0.0;
        for (int i = 0; i <= total + (arc != NULL); i++)
            step = fmax(step, fabs(alpha * d[i]));
        memcpy(x, xt, (size_t)total * sizeof(double));
        memcpy(y, yt, (size_t)total * sizeof(double));
        memcpy(res, rt, (size_t)total * sizeof(double));
        *period = tperiod;
        *lambda = tlambda;
        g = tg;
        h = th;
        r->iterations++;
        logf_(o, "shooting: step %d, damping %g, size %.3e, residual %.3e -> %.3e, period %.9f",
              r->iterations, alpha, step, norm, tnorm, *period);
        if (arc)
            logf_(o, ", parameter %.9g", *lambda);
        logf_(o, "\n");
        if (tnorm > o->stall_ratio * norm)
            stale = 1;
        norm = tnorm;
        fresh = 0;
    }
    r->converged = 1;
    r->residual = 0.0;
    for (int i = 0; i < total; i++)
        r->residual = fmax(r->residual, fabs(res[i]));
    r->phase_residual = fabs(g);
    r->period = *period;
    /* The multipliers are the orbit's: a Jacobian taken a step away from it
     * is re-evaluated (unless the caller allows the last one). */
    if (!J->valid || (o->final_jacobian && !fresh)) {
        if (jacobian(p, o, arc, J, x, *period, *lambda, y, &r->flows, r->message,
                     sizeof r->message)) {
            r->converged = 0;
            goto done;
        }
        r->jacobians++;
    }
    monodromy(p, J, r);
    r->n = p->dim[0];
    if (shoot_eigenvalues(r->n, r->monodromy, r->flow_direction, r->re, r->im, &r->trivial,
                          &r->alignment)) {
        snprintf(r->message, sizeof r->message, "LAPACK dgeev failed on the monodromy matrix");
        r->converged = 0;
        goto done;
    }
    r->max_modulus = 0.0;
    for (int j = 0; j < r->n; j++)
        if (j != r->trivial)
            r->max_modulus = fmax(r->max_modulus, hypot(r->re[j], r->im[j]));
    rc = 0;
done:
    if (!r->converged)
        r->period = *period;
    if (arc)
        arc->set_param(p->user, *lambda);  /* the caller's flow at the returned point */
    free(y); free(res); free(d); free(xt); free(yt); free(rt);
    return rc;
}

int shoot_solve(const shoot_problem *p, const shoot_options *o, shoot_jacobian *J, double *x,
                double *period, shoot_result *r)
{
    double unused = 0.0;
    return solve(p, o, NULL, J, x, period, &unused, r);
}

int shoot_solve_arclength(const shoot_problem *p, const shoot_options *o,
                          const shoot_arclength *arc, shoot_jacobian *J, double *x,
                          double *period, double *lambda, shoot_result *r)
{
    if (!arc || !arc->set_param || !arc->a || !arc->base || !(arc->fd_param > 0)) {
        memset(r, 0, sizeof *r);
        snprintf(r->message, sizeof r->message,
                 "continuation needs set_param, a, base and a positive fd_param");
        return 1;
    }
    return solve(p, o, arc, J, x, period, lambda, r);
}
