/* The multiple-shooting solver (experiments/lib/shooting.h) on flows whose
 * periodic orbit and Floquet multipliers are known in closed form; no
 * simulation.
 *
 * 1. Stuart-Landau oscillator with a decaying third coordinate:
 *      r' = r (1 - r^2), theta' = omega, z' = -lambda z
 *    Cycle r = 1, z = 0, period 2 pi / omega; multipliers 1 (along the
 *    flow), exp(-2 T) (radial: d(r')/dr = -2 on r = 1) and exp(-lambda T).
 * 2. The same flow cut into segments of different dimension: segment 0 maps
 *    (x, y, z) to (x, y) only, segment 1 maps (x, y) back to (x, y, z) with
 *    z = Z_RESET. The third multiplier becomes 0: z is forgotten.
 * 3. A ball bouncing on a table that restitutes a fraction e of the impact
 *    speed and adds (1 - e) V: v+ = -e v- + (1 - e) V. Cycle: take-off speed
 *    V, period 2 V / g; multipliers 1 and e (apex map v' = e v + (1 - e) V).
 *    The flow crosses the impact inside a segment: the finite differences go
 *    through the reset, as the horse's go through touchdowns.
 * 4. A fold of cycles, followed by pseudo-arclength continuation (below).
 * Flows 1-3 are exact (closed form), so the tolerances below only carry the
 * finite differences' error. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "shooting.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ------------------------------------------------------------ Stuart-Landau */

#define OMEGA (2.0 * M_PI)       /* rad/s: period 1 s */
#define LAMBDA 0.5               /* 1/s */
#define Z_RESET 0.25

static void stuart_landau(const double *x, double t, double *y)
{
    double r0 = hypot(x[0], x[1]), th = atan2(x[1], x[0]) + OMEGA * t;
    double r = 1.0 / sqrt(1.0 + (1.0 / (r0 * r0) - 1.0) * exp(-2.0 * t));
    y[0] = r * cos(th);
    y[1] = r * sin(th);
    y[2] = x[2] * exp(-LAMBDA * t);
}

static int sl_flow(void *user, int seg, const double *x, double tau, double *y, char *msg,
                   size_t n)
{
    (void)user; (void)seg; (void)msg; (void)n;
    stuart_landau(x, tau, y);
    return 0;
}

/* Variable dimensions: even segments start in 3-D, odd ones in 2-D. */
static int sl_mixed_flow(void *user, int seg, const double *x, double tau, double *y, char *msg,
                         size_t n)
{
    (void)user; (void)msg; (void)n;
    double in[3] = {x[0], x[1], seg % 2 ? Z_RESET : x[2]}, out[3];
    stuart_landau(in, tau, out);
    y[0] = out[0];
    y[1] = out[1];
    if (seg % 2)                 /* ends in a 3-D state */
        y[2] = out[2];
    return 0;
}

/* Section y = 0 (with x > 0 from the guess). */
static double sl_phase(void *user, const double *x0)
{
    (void)user;
    return x0[1];
}

/* Stacked initial guess: flow a point off the cycle with the guessed period. */
static void guess(const shoot_problem *p, shoot_flow_fn f, const double *x0, double period,
                  double *x)
{
    int off = 0;
    memcpy(x, x0, (size_t)p->dim[0] * sizeof(double));
    for (int k = 0; k + 1 < p->segments; k++) {
        char msg[64];
        f(p->user, k, x + off, (p->cut[k + 1] - p->cut[k]) * period, x + off + p->dim[k], msg,
          sizeof msg);
        off += p->dim[k];
    }
}

/* The multiplier nearest to want among the non-trivial ones. */
static double nearest(const shoot_result *r, double want_re, double want_im)
{
    double best = INFINITY;
    for (int j = 0; j < r->n; j++)
        if (j != r->trivial)
            best = fmin(best, hypot(r->re[j] - want_re, r->im[j] - want_im));
    return best;
}

static void test_stuart_landau(void)
{
    enum { M = 4 };
    int dim[M] = {3, 3, 3, 3};
    double cut[M + 1] = {0.0, 0.2, 0.45, 0.7, 1.0};
    shoot_problem p = {M, dim, cut, sl_flow, sl_phase, NULL};
    shoot_options o;
    shoot_default_options(&o);
    o.tol = 1e-11;
    o.fd_step = 1e-5;
    o.stall_ratio = 0.0;         /* plain Newton */
    double x[3 * M], period = 1.15, start[3] = {1.3, 0.2, 0.4};
    guess(&p, sl_flow, start, period, x);
    shoot_jacobian *J = shoot_jacobian_new(&p);
    shoot_result r;
    int rc = shoot_solve(&p, &o, J, x, &period, &r);
    CHECK(rc == 0 && r.converged, "Stuart-Landau did not converge: %s", r.message);
    CHECK(r.residual < 1e-11, "residual %.3g", r.residual);
    CHECK_NEAR(period, 1.0, 1e-10, "period");
    for (int k = 0; k < M; k++)           /* every cut on the circle, z = 0 */
        CHECK(fabs(hypot(x[3 * k], x[3 * k + 1]) - 1.0) < 1e-10 && fabs(x[3 * k + 2]) < 1e-10,
              "cut %d off the cycle: (%g, %g, %g)", k, x[3 * k], x[3 * k + 1], x[3 * k + 2]);
    CHECK_NEAR(x[0], 1.0, 1e-10, "x_0 on the section y = 0, x > 0");
    CHECK(r.n == 3, "%d multipliers", r.n);
    CHECK_NEAR(r.re[r.trivial], 1.0, 1e-8, "trivial multiplier");
    CHECK_NEAR(r.im[r.trivial], 0.0, 1e-8, "trivial multiplier, imaginary part");
    CHECK(r.alignment > 1.0 - 1e-8, "trivial eigenvector alignment with the flow %.12f",
          r.alignment);
    CHECK(nearest(&r, exp(-2.0), 0.0) < 1e-8, "radial multiplier exp(-2) missing");
    CHECK(nearest(&r, exp(-LAMBDA), 0.0) < 1e-8, "z multiplier exp(-1/2) missing");
    CHECK_NEAR(r.max_modulus, exp(-LAMBDA), 1e-8, "max_modulus");
    /* Sorted by modulus. */
    for (int j = 1; j < r.n; j++)
        CHECK(hypot(r.re[j - 1], r.im[j - 1]) >= hypot(r.re[j], r.im[j]), "not sorted at %d", j);
    printf("Stuart-Landau: %d Newton steps, %d Jacobians, residual %.2e, period %.12f, "
           "multipliers %.10f %.10f %.10f\n",
           r.iterations, r.jacobians, r.residual, period, r.re[0], r.re[1], r.re[2]);
    shoot_jacobian_free(J);
}

/* stale_tol: a coarse stage stops at the first residual below it at which the
 * Jacobian would be re-evaluated; chord steps that keep converging go on to tol. */
static void test_stale_tolerance(void)
{
    enum { M = 4 };
    int dim[M] = {3, 3, 3, 3};
    double cut[M + 1] = {0.0, 0.2, 0.45, 0.7, 1.0};
    shoot_problem p = {M, dim, cut, sl_flow, sl_phase, NULL};
    double start[3] = {1.3, 0.2, 0.4};
    shoot_result full, stop, chord;
    double x[3 * M], period;
    shoot_options o;
    shoot_default_options(&o);
    o.tol = 1e-11;
    o.fd_step = 1e-5;
    o.stall_ratio = 0.0;         /* a new Jacobian before every step */
    for (int k = 0; k < 3; k++) {
        o.stale_tol = k == 0 ? 0.0 : 1e-3;
        o.stall_ratio = k == 2 ? 1.0 : 0.0;   /* k = 2: chord steps while the residual shrinks */
        o.max_iter = k == 2 ? 60 : 12;         /* chord steps converge linearly */
        period = 1.15;
        guess(&p, sl_flow, start, period, x);
        shoot_jacobian *J = shoot_jacobian_new(&p);
        shoot_result *r = k == 0 ? &full : k == 1 ? &stop : &chord;
        int rc = shoot_solve(&p, &o, J, x, &period, r);
        CHECK(rc == 0 && r->converged, "stale_tol case %d did not converge: %s", k, r->message);
        shoot_jacobian_free(J);
    }
    CHECK(full.residual < 1e-11, "without stale_tol: residual %.3g", full.residual);
    CHECK(stop.residual < 1e-3 && stop.residual >= 1e-11,
          "stale_tol 1e-3: residual %.3g, want below 1e-3 and above tol", stop.residual);
    CHECK(stop.iterations < full.iterations, "stale_tol 1e-3: %d steps, without it %d",
          stop.iterations, full.iterations);
    CHECK(chord.residual < 1e-11, "chord steps with stale_tol: residual %.3g (must reach tol)",
          chord.residual);
    printf("stale_tol: %d steps to %.2e without it, %d steps to %.2e with 1e-3, chord steps "
           "%d to %.2e\n", full.iterations, full.residual, stop.iterations, stop.residual,
           chord.iterations, chord.residual);
}

static void test_mixed_dimensions(void)
{
    enum { M = 4 };
    int dim[M] = {3, 2, 3, 2};
    double cut[M + 1] = {0.0, 0.25, 0.5, 0.75, 1.0};
    shoot_problem p = {M, dim, cut, sl_mixed_flow, sl_phase, NULL};
    shoot_options o;
    shoot_default_options(&o);
    o.tol = 1e-11;
    o.fd_step = 1e-5;
    double x[10], period = 0.9, start[3] = {0.8, -0.1, 0.0};
    guess(&p, sl_mixed_flow, start, period, x);
    shoot_jacobian *J = shoot_jacobian_new(&p);
    shoot_result r;
    int rc = shoot_solve(&p, &o, J, x, &period, &r);
    CHECK(rc == 0 && r.converged, "mixed dimensions did not converge: %s", r.message);
    CHECK_NEAR(period, 1.0, 1e-10, "period");
    /* z at cut 0 is Z_RESET flowed for a quarter period. */
    CHECK_NEAR(x[2], Z_RESET * exp(-LAMBDA * 0.25), 1e-10, "z at cut 0");
    CHECK(r.n == 3, "%d multipliers", r.n);
    CHECK_NEAR(r.re[r.trivial], 1.0, 1e-8, "trivial multiplier");
    CHECK(nearest(&r, exp(-2.0), 0.0) < 1e-8, "radial multiplier exp(-2) missing");
    CHECK(nearest(&r, 0.0, 0.0) < 1e-8, "the forgotten z must give a multiplier 0");
    printf("mixed dimensions: %d Newton steps, residual %.2e, multipliers %.10f %.10f %.3g\n",
           r.iterations, r.residual, r.re[0], r.re[1], r.re[2]);
    shoot_jacobian_free(J);
}

/* ------------------------------------------------------------ bouncing ball */

#define G 9.81                   /* m/s^2 */
#define V_TAKEOFF 2.0            /* m/s */
#define RESTITUTION 0.5

static int ball_flow(void *user, int seg, const double *x, double tau, double *y, char *msg,
                     size_t n)
{
    (void)user; (void)seg;
    double h = x[0], v = x[1], left = tau;
    for (int impacts = 0; impacts < 100; impacts++) {
        /* Time to the next impact, h + v t - g t^2 / 2 = 0. */
        double disc = v * v + 2.0 * G * h;
        if (disc < 0.0) {
            snprintf(msg, n, "ball below the table");
            return 1;
        }
        double t_hit = (v + sqrt(disc)) / G;
        if (t_hit > left) {
            y[0] = h + v * left - 0.5 * G * left * left;
            y[1] = v - G * left;
            return 0;
        }
        double v_in = v - G * t_hit;
        h = 0.0;
        v = -RESTITUTION * v_in + (1.0 - RESTITUTION) * V_TAKEOFF;
        left -= t_hit;
    }
    snprintf(msg, n, "too many impacts");
    return 1;
}

/* Section: the apex (v = 0). */
static double ball_phase(void *user, const double *x0)
{
    (void)user;
    return x0[1];
}

static void test_bouncing_ball(void)
{
    enum { M = 3 };
    int dim[M] = {2, 2, 2};
    double cut[M + 1] = {0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0};
    shoot_problem p = {M, dim, cut, ball_flow, ball_phase, NULL};
    shoot_options o;
    shoot_default_options(&o);
    o.tol = 1e-11;
    o.fd_step = 1e-6;
    double period = 0.45, start[2] = {0.25, 0.1}, x[2 * M];
    guess(&p, ball_flow, start, period, x);
    shoot_jacobian *J = shoot_jacobian_new(&p);
    shoot_result r;
    int rc = shoot_solve(&p, &o, J, x, &period, &r);
    CHECK(rc == 0 && r.converged, "bouncing ball did not converge: %s", r.message);
    CHECK_NEAR(period, 2.0 * V_TAKEOFF / G, 1e-10, "period 2 V / g");
    CHECK_NEAR(x[0], V_TAKEOFF * V_TAKEOFF / (2.0 * G), 1e-10, "apex height V^2 / 2 g");
    CHECK_NEAR(r.re[r.trivial], 1.0, 1e-6, "trivial multiplier");
    CHECK(r.alignment > 1.0 - 1e-6, "trivial eigenvector alignment %.9f", r.alignment);
    CHECK(nearest(&r, RESTITUTION, 0.0) < 1e-6, "multiplier e = %g missing (got %.9f, %.9f)",
          RESTITUTION, r.re[0], r.re[1]);
    CHECK_NEAR(r.max_modulus, RESTITUTION, 1e-6, "max_modulus");
    printf("bouncing ball: %d Newton steps, residual %.2e, period %.12f, multipliers %.9f %.9f\n",
           r.iterations, r.residual, period, r.re[0], r.re[1]);
    shoot_jacobian_free(J);
}

/* ------------------------------------------------------------ a fold of cycles */

/* r' = r (mu + 2 r^2 - r^4), theta' = OMEGA: cycles at r^2 = 1 +- sqrt(1 + mu),
 * an outer stable branch (mu > -1) and an inner unstable one (-1 < mu < 0)
 * that meet in a fold at mu = -1, r = 1. Radial multiplier exp(T f'(r)),
 * f'(r) = 4 r^2 (1 - r^2) on a cycle, T = 2 pi / OMEGA = 1 s. Fixed-step RK4
 * (no closed form); its error, about 1e-11, is below the checks. */
typedef struct fold_user {
    double mu;
} fold_user;

static void fold_field(double mu, const double *x, double *f)
{
    double r2 = x[0] * x[0] + x[1] * x[1], g = mu + 2.0 * r2 - r2 * r2;
    f[0] = g * x[0] - OMEGA * x[1];
    f[1] = g * x[1] + OMEGA * x[0];
}

static int fold_flow(void *user, int seg, const double *x, double tau, double *y, char *msg,
                     size_t n)
{
    (void)seg; (void)msg; (void)n;
    double mu = ((fold_user *)user)->mu, z[2] = {x[0], x[1]};
    int steps = (int)ceil(fabs(tau) * 2000.0);
    double h = tau / steps;
    for (int s = 0; s < steps; s++) {
        double k1[2], k2[2], k3[2], k4[2], t[2];
        fold_field(mu, z, k1);
        t[0] = z[0] + 0.5 * h * k1[0]; t[1] = z[1] + 0.5 * h * k1[1];
        fold_field(mu, t, k2);
        t[0] = z[0] + 0.5 * h * k2[0]; t[1] = z[1] + 0.5 * h * k2[1];
        fold_field(mu, t, k3);
        t[0] = z[0] + h * k3[0]; t[1] = z[1] + h * k3[1];
        fold_field(mu, t, k4);
        for (int i = 0; i < 2; i++)
            z[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    y[0] = z[0];
    y[1] = z[1];
    return 0;
}

static void fold_set(void *user, double mu) { ((fold_user *)user)->mu = mu; }

/* Around the fold by pseudo-arclength steps with a secant predictor: from
 * the outer branch at mu = -0.5, down to mu = -1 and back up the inner one.
 * Every point must lie on the analytic branch with its analytic multiplier. */
static void test_fold(void)
{
    enum { M = 2 };
    int dim[M] = {2, 2};
    double cut[M + 1] = {0.0, 0.5, 1.0};
    fold_user u = {-0.5};
    shoot_problem p = {M, dim, cut, fold_flow, sl_phase, &u};
    shoot_options o;
    shoot_default_options(&o);
    o.tol = 1e-10;
    o.fd_step = 1e-6;
    shoot_jacobian *J = shoot_jacobian_new(&p);
    shoot_result r;
    /* Two points at fixed mu start the secant. */
    double z[2][3], x[2 * M], period = 1.0;
    for (int k = 0; k < 2; k++) {
        u.mu = k ? -0.55 : -0.5;
        double start[2] = {sqrt(1.0 + sqrt(1.0 + u.mu)) + 0.01, 0.0};
        guess(&p, fold_flow, start, period, x);
        CHECK(shoot_solve(&p, &o, J, x, &period, &r) == 0, "fold, mu = %g: %s", u.mu, r.message);
        z[k][0] = x[0]; z[k][1] = x[1]; z[k][2] = u.mu;
    }
    double ds = 0.06, min_mu = 0.0, worst_branch = 0.0, worst_mult = 0.0;
    int inner = 0, steps = 0;
    for (; steps < 40 && !inner; steps++) {
        double t[3], norm = 0.0;
        for (int i = 0; i < 3; i++) {
            t[i] = z[1][i] - z[0][i];
            norm += t[i] * t[i];
        }
        norm = sqrt(norm);
        for (int i = 0; i < 3; i++)
            t[i] /= norm;
        shoot_arclength arc = {fold_set, t, z[1], ds, 1e-6};
        double mu = z[1][2] + ds * t[2], start[2] = {z[1][0] + ds * t[0], z[1][1] + ds * t[1]};
        u.mu = mu;
        guess(&p, fold_flow, start, period, x);
        int rc = shoot_solve_arclength(&p, &o, &arc, J, x, &period, &mu, &r);
        CHECK(rc == 0, "fold, arclength step %d from mu = %g: %s", steps, z[1][2], r.message);
        if (rc)
            break;
        CHECK(u.mu == mu, "the flow's parameter is left at the solution");
        double r2 = x[0] * x[0] + x[1] * x[1];
        worst_branch = fmax(worst_branch, fabs(mu - (r2 * r2 - 2.0 * r2)));
        worst_mult = fmax(worst_mult, fabs(r.max_modulus - exp(4.0 * r2 * (1.0 - r2))));
        CHECK(fabs(period - 1.0) < 1e-9, "fold: period %.12f at mu = %g", period, mu);
        min_mu = fmin(min_mu, mu);
        inner = r2 < 1.0 && mu > -0.9;
        memcpy(z[0], z[1], sizeof z[1]);
        z[1][0] = x[0]; z[1][1] = x[1]; z[1][2] = mu;
    }
    CHECK(worst_branch < 1e-8, "fold: a point is %.2e off mu = r^4 - 2 r^2", worst_branch);
    CHECK(worst_mult < 1e-6, "fold: a multiplier is %.2e off exp(4 r^2 (1 - r^2))", worst_mult);
    CHECK(min_mu < -0.995 && min_mu > -1.0 - 1e-9, "fold: the branch turned at mu = %.6f, "
          "not at -1", min_mu);
    CHECK(inner, "fold: after %d steps not back up the inner branch (r^2 < 1, mu > -0.9)", steps);
    printf("fold: %d arclength steps, turned at mu = %.6f, worst branch error %.2e, worst "
           "multiplier error %.2e\n", steps, min_mu, worst_branch, worst_mult);
    shoot_jacobian_free(J);
}

/* ------------------------------------------------------------ bad input */

static void test_failures(void)
{
    /* An unreachable tolerance within one step reports non-convergence. */
    enum { M = 2 };
    int dim[M] = {3, 3};
    double cut[M + 1] = {0.0, 0.5, 1.0};
    shoot_problem p = {M, dim, cut, sl_flow, sl_phase, NULL};
    shoot_options o;
    shoot_default_options(&o);
    o.max_iter = 1;
    o.tol = 1e-14;
    double x[6], period = 1.3, start[3] = {2.0, 0.5, 0.4};
    guess(&p, sl_flow, start, period, x);
    shoot_jacobian *J = shoot_jacobian_new(&p);
    shoot_result r;
    CHECK(shoot_solve(&p, &o, J, x, &period, &r) != 0 && !r.converged,
          "one step cannot converge from far away");
    CHECK(strstr(r.message, "no convergence") != NULL, "message: %s", r.message);
    shoot_jacobian_free(J);

    /* Cut fractions out of order are refused. */
    double bad[M + 1] = {0.0, 1.2, 1.0};
    shoot_problem q = {M, dim, bad, sl_flow, sl_phase, NULL};
    CHECK(shoot_jacobian_new(&q) == NULL, "bad cuts accepted");
}

int main(void)
{
    test_stuart_landau();
    test_stale_tolerance();
    test_mixed_dimensions();
    test_bouncing_ball();
    test_fold();
    test_failures();
    return check_summary();
}
