/* The leading Floquet multipliers of a gallop from simulation alone, an estimate
 * independent of the finite-difference monodromy matrix (docs/orbit.md, "Multipliers
 * from simulation"). The stride-to-stride return map is sampled at hind1's
 * touchdowns (exact events) over many strides; near the cycle its successive
 * differences d_k = x_{k+1} - x_k obey d_{k+1} = M d_k with M the linearized return
 * map, whatever the cycle's own state. A least-squares fit of M on the subspace
 * the differences span (dynamic mode decomposition: an SVD, truncated where the
 * differences' singular values fall to the integrator's noise) gives its leading
 * eigenvalues, their modulus and their kind (real positive, real negative, a
 * complex pair). No derivative is taken, so no kink of the map is straddled. */
#ifndef HORSE_STRIDE_MODES_H
#define HORSE_STRIDE_MODES_H

#include "horse.h"
#include "shooting.h"

#define STRIDE_MODES_MAX 8

typedef struct stride_modes {
    int strides;                 /* differences fitted */
    int dim;                     /* entries of the packed touchdown state */
    int rank;                    /* modes kept */
    double sigma_ratio;          /* smallest kept singular value over the largest */
    double re[STRIDE_MODES_MAX], im[STRIDE_MODES_MAX]; /* by modulus, largest first */
    double max_modulus;          /* of the leading one */
    double fit_residual;         /* ||Y - A X|| / ||Y|| of the fitted map on the data */
    double first_diff, last_diff;/* max-norm of the first and last difference fitted */
    double lead_mode[SHOOT_MAX_DIM]; /* |entry| of the leading mode's eigenvector, packed
                                  * state order and SI units, largest of the 12
                                  * coordinates (stride_map_pack's first) 1 */
    char err[256];
} stride_modes;

/* From `from`, skip `skip` hind1 touchdowns, then sample `strides` + 2 of them and
 * fit. Singular values below rel_tol times the largest are noise (1e-6 suits
 * accuracy 1e-10 and differences of 1e-4 and more); at most rank_max
 * (<= STRIDE_MODES_MAX) modes. A status code (status.h), 3 when the horse fell;
 * the message in out->err. */
int stride_modes_estimate(horse_sim *sim, const horse_state *from, int skip, int strides,
                          double rel_tol, int rank_max, stride_modes *out);

/* The fit alone, on k touchdown states already sampled: state j is x[j * stride
 * .. j * stride + n - 1] (packed, stride_map_pack). fixed_point (n entries, or NULL):
 * the fitted affine map's fixed point, the cycle's touchdown state as the fit sees it
 * (stable or not). */
int stride_modes_fit(const double *x, int stride, int k, int n, double rel_tol, int rank_max,
                     stride_modes *out, double *fixed_point);

/* As stride_modes_estimate, and *cycle: the fixed point of the fit as a touchdown
 * state (the discrete state of the last touchdown sampled). Run again from *cycle, a
 * start off the cycle by d is brought to about d^2: a step of Newton's method with the
 * fitted Jacobian, for a stable cycle or not. */
int stride_modes_settle(horse_sim *sim, const horse_state *from, int skip, int strides,
                        double rel_tol, int rank_max, stride_modes *out, horse_state *cycle);

/* The name of packed entry i < HORSE_NQ - 1, the coordinates without x (stride_map_pack's
 * first entries, horse_coordinate order): "pitch", "z", "back", "neck", "hind1_angle", ...,
 * "fore2_length". */
const char *stride_modes_coordinate(int i);

/* "real +", "real -" or "complex": the kind of the leading multiplier of a
 * result (re, im); complex when |im| > 1e-6 |mu|. */
const char *stride_modes_kind(double re, double im);

#endif
