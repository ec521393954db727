/* Periodic orbits of a flow by multiple shooting, and their Floquet
 * multipliers. Generic: the flow is a function pointer, so the solver knows
 * nothing of the horse (experiments/cli/orbit.c) and is tested on systems with a
 * known cycle (tests/test_shooting.c).
 *
 * The orbit of period T is cut at fixed fractions 0 = c_0 < c_1 < ... < c_M = 1
 * of the period. The unknowns are the states x_k at the cuts and T; the
 * equations are
 *     r_k = Phi_k(x_k, (c_{k+1} - c_k) T) - x_{k+1}  (k = 0..M-1, x_M = x_0)
 *     g(x_0) = 0                                      (the phase condition)
 * where Phi_k is segment k's flow. State k may have its own dimension n_k
 * (a hybrid system whose mode changes along the cycle): Phi_k maps
 * dimension n_k to n_{k+1}. Newton's method solves them; each step's
 * bordered, block-bidiagonal linear system is solved with UMFPACK. The
 * segment Jacobians are finite differences of the flow (through whatever
 * events it handles). The monodromy matrix, the product of the segment
 * Jacobians at fixed T, has the Floquet multipliers as eigenvalues (LAPACK
 * dgeev); one of them is 1 with the flow direction as eigenvector.
 *
 * Units are the caller's; the tolerance and the finite-difference steps are
 * in those units. */
#ifndef HORSE_SHOOTING_H
#define HORSE_SHOOTING_H

#include <stdio.h>

#define SHOOT_MAX_DIM 64         /* largest state dimension n_k */
#define SHOOT_MAX_SEGMENTS 64

/* Segment seg's flow: y = Phi_seg(x, tau), x of dimension dim[seg], y of
 * dim[(seg + 1) % M], tau in time units. Returns 0, or non-zero when the
 * flow cannot be evaluated there (e.g. the mode sequence changed); then msg
 * (msglen bytes) says why. */
typedef int (*shoot_flow_fn)(void *user, int seg, const double *x, double tau, double *y,
                             char *msg, size_t msglen);

/* The phase condition g(x_0): a scalar that is zero on the wanted section. */
typedef double (*shoot_phase_fn)(void *user, const double *x0);

typedef struct shoot_problem {
    int segments;                /* M, 1..SHOOT_MAX_SEGMENTS */
    const int *dim;              /* [M] dimension of x_k, 1..SHOOT_MAX_DIM */
    const double *cut;           /* [M + 1] cut fractions, 0 = cut[0] < ... < cut[M] = 1 */
    shoot_flow_fn flow;
    shoot_phase_fn phase;
    void *user;
} shoot_problem;

typedef struct shoot_options {
    double tol;                  /* converged when every |r_k| entry and |g| are below this */
    double stale_tol;            /* also converged below this once the Jacobian would have to be
                                    re-evaluated (0: off): a coarse stage stops at its noise */
    int max_iter;                /* Newton steps */
    double fd_step;              /* state perturbation of the finite differences */
    double fd_time;              /* perturbation of a segment's duration (time units) */
    int central;                 /* 1: central differences (2 flows a column), 0: forward */
    double stall_ratio;          /* keep the Jacobian while each step shrinks the residual by at
                                    least this factor (chord steps); 0: a new one every step */
    int final_jacobian;          /* 1: re-evaluate the Jacobian at the converged orbit when the
                                    last one was taken elsewhere, so the multipliers are the orbit's */
    FILE *log;                   /* progress lines, or NULL */
} shoot_options;

void shoot_default_options(shoot_options *o);

typedef struct shoot_result {
    int converged;
    int iterations;              /* Newton steps taken */
    int jacobians;               /* Jacobian evaluations */
    long flows;                  /* flow evaluations in all */
    double residual;             /* max |r_k| entry at the returned point */
    double phase_residual;       /* |g(x_0)| */
    double period;
    char message[256];           /* why it failed */
    /* Floquet multipliers, sorted by modulus, largest first (n = dim[0]). */
    int n;
    double re[SHOOT_MAX_DIM], im[SHOOT_MAX_DIM];
    int trivial;                 /* index of the multiplier whose eigenvector is the flow direction */
    double alignment;            /* |cos| of the angle between that eigenvector and the flow */
    double max_modulus;          /* largest modulus except the trivial one (0 if n == 1) */
    double monodromy[SHOOT_MAX_DIM * SHOOT_MAX_DIM]; /* row-major n x n */
    double flow_direction[SHOOT_MAX_DIM];            /* dx_0/dt on the orbit */
} shoot_result;

/* Solve for the orbit from the guess x (the x_k one after another, sum of
 * dim[k] values) and *period; both are updated to the last iterate. Returns
 * 0 when converged (multipliers filled), else non-zero with r->message.
 * The Jacobian is kept in *jac between calls (a coarse solve's Jacobian can
 * start a fine one as chord); pass a shoot_jacobian from shoot_jacobian_new. */
typedef struct shoot_jacobian shoot_jacobian;
shoot_jacobian *shoot_jacobian_new(const shoot_problem *p);
void shoot_jacobian_free(shoot_jacobian *j);

int shoot_solve(const shoot_problem *p, const shoot_options *o, shoot_jacobian *jac, double *x,
                double *period, shoot_result *r);

/* Pseudo-arclength continuation: the flow also depends on a parameter
 * lambda, which becomes an unknown, and the equations gain one row,
 *     sum_i a_i (z_i - base_i) = ds,   z = (x_0, lambda)  (dim[0] + 1 entries)
 * With a the (weighted) unit tangent of the branch at base, the solution is
 * the point at arclength ds along the branch from base, measured along a:
 * the branch can turn back in lambda (a fold) and the system stays regular.
 * set_param(user, lambda) is called before every flow the solver makes; the
 * segment Jacobians gain a column dPhi_k/dlambda (central differences with
 * step fd_param). The multipliers are those at the converged lambda. */
typedef void (*shoot_param_fn)(void *user, double lambda);

typedef struct shoot_arclength {
    shoot_param_fn set_param;
    const double *a;             /* [dim[0] + 1] row of the condition, lambda last */
    const double *base;          /* [dim[0] + 1] the previous point (x_0, lambda) */
    double ds;                   /* arclength of the step, in the units a measures */
    double fd_param;             /* finite-difference step in lambda */
} shoot_arclength;

/* As shoot_solve, with *lambda (in: guess, out: solution) as one more unknown. */
int shoot_solve_arclength(const shoot_problem *p, const shoot_options *o,
                          const shoot_arclength *arc, shoot_jacobian *jac, double *x,
                          double *period, double *lambda, shoot_result *r);

/* Eigenvalues of the row-major n x n matrix a (not changed): 0, or non-zero
 * if LAPACK failed. With flow (may be NULL), *trivial is the index of the
 * eigenvalue whose eigenvector is most nearly parallel to flow and
 * *alignment that |cos|. Sorted by modulus, largest first. */
int shoot_eigenvalues(int n, const double *a, const double *flow, double *re, double *im,
                      int *trivial, double *alignment);

#endif
