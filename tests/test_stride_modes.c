/* The mode fit of experiments/lib/stride_modes.h on hand-made stride sequences whose
 * linearized map is known: the leading multiplier, its kind, and bad input. */
#include <math.h>
#include <string.h>

#include "check.h"
#include "status.h"
#include "stride_modes.h"

#define N 5
#define K 41

/* The sequences' fixed point. */
static const double c[N] = {0.7, -0.1, 6.8, 0.02, 1.0};

/* x_{k+1} - c = M (x_k - c), M = B D B^-1 with D block-diagonal: a complex pair
 * (a +- bi), a real r, a fast real f and 0. The states are rows of x. */
static void sequence(double a, double b, double r, double f, double x[K][N])
{
    /* B: a fixed, well-conditioned basis (entries of different sizes, as metres and
     * radians are); its inverse is not needed: z evolves by D, x = c + B z. */
    static const double B[N][N] = {
        {1.0, 0.2, 0.0, 0.1, 0.0},
        {0.0, 3.0, 0.5, 0.0, 0.2},
        {0.3, 0.0, 0.01, 0.0, 0.0},
        {0.0, 0.1, 0.0, 2.0, 0.0},
        {0.1, 0.0, 0.2, 0.0, 1.0},
    };
    double z[N] = {1e-3, -2e-3, 1.5e-3, 1e-3, 5e-4};
    for (int k = 0; k < K; k++) {
        for (int i = 0; i < N; i++) {
            x[k][i] = c[i];
            for (int j = 0; j < N; j++)
                x[k][i] += B[i][j] * z[j];
        }
        double z0 = a * z[0] - b * z[1], z1 = b * z[0] + a * z[1];
        z[0] = z0;
        z[1] = z1;
        z[2] *= r;
        z[3] *= f;
        z[4] = 0.0;
    }
}

int main(void)
{
    static double x[K][N];
    stride_modes m;

    /* A complex pair leads: -0.8 +- 0.3i (|mu| 0.8544), then 0.5, 0.05, 0. */
    sequence(-0.8, 0.3, 0.5, 0.05, x);
    int rc = stride_modes_fit(&x[0][0], N, K, N, 1e-10, 6, &m, NULL);
    CHECK(rc == ANALYSIS_OK, "fit: %s", m.err);
    CHECK_NEAR(m.max_modulus, hypot(0.8, 0.3), 1e-6, "leading modulus of the pair");
    CHECK_NEAR(m.re[0], -0.8, 1e-6, "its real part");
    CHECK_NEAR(fabs(m.im[0]), 0.3, 1e-6, "its imaginary part");
    CHECK(strcmp(stride_modes_kind(m.re[0], m.im[0]), "complex") == 0, "kind %s",
          stride_modes_kind(m.re[0], m.im[0]));
    CHECK(m.fit_residual < 1e-8, "an exactly linear sequence is fitted exactly: %g",
          m.fit_residual);
    /* Its fixed point from the first 8 states alone, long before it has settled. */
    double fixed8[N];
    rc = stride_modes_fit(&x[0][0], N, 8, N, 1e-10, 5, &m, fixed8);
    CHECK(rc == ANALYSIS_OK, "fit on 8 states: %s", m.err);
    for (int i = 0; i < N; i++)
        CHECK(fabs(fixed8[i] - c[i]) < 1e-9, "the cycle's entry %d from 8 states: %.12g, not %g", i,
              fixed8[i], c[i]);

    /* A real negative multiplier leads: -0.93 over a pair of modulus 0.5. */
    sequence(0.3, 0.4, -0.93, 0.1, x);
    rc = stride_modes_fit(&x[0][0], N, K, N, 1e-10, 6, &m, NULL);
    CHECK(rc == ANALYSIS_OK, "fit: %s", m.err);
    CHECK_NEAR(m.max_modulus, 0.93, 1e-6, "leading modulus, real");
    CHECK(strcmp(stride_modes_kind(m.re[0], m.im[0]), "real -") == 0, "kind %s",
          stride_modes_kind(m.re[0], m.im[0]));

    /* A growing mode (an unstable cycle) is measured as well: 1.05. */
    sequence(-0.5, 0.2, 1.05, 0.2, x);
    double fixed[N];
    rc = stride_modes_fit(&x[0][0], N, K, N, 1e-10, 6, &m, fixed);
    CHECK(rc == ANALYSIS_OK, "fit: %s", m.err);
    CHECK_NEAR(m.max_modulus, 1.05, 1e-6, "a growing mode");
    CHECK(strcmp(stride_modes_kind(m.re[0], m.im[0]), "real +") == 0, "kind %s",
          stride_modes_kind(m.re[0], m.im[0]));
    /* The fixed point the sequence runs away from is found all the same. */
    for (int i = 0; i < N; i++)
        CHECK(fabs(fixed[i] - c[i]) < 1e-9, "the unstable cycle's entry %d: %.12g, not %g", i,
              fixed[i], c[i]);

    /* At most 2 modes, once the faster ones have died out (after 20 strides 0.5 has
     * fallen by 1e-6 against the pair's 4e-2): the pair alone. */
    sequence(-0.8, 0.3, 0.5, 0.05, x);
    rc = stride_modes_fit(&x[20][0], N, K - 20, N, 1e-4, 2, &m, NULL);
    CHECK(rc == ANALYSIS_OK && m.rank == 2, "rank %d", m.rank);
    CHECK_NEAR(m.max_modulus, hypot(0.8, 0.3), 1e-4, "the pair from two modes");

    /* Bad input. */
    rc = stride_modes_fit(&x[0][0], N, 3, N, 1e-10, 6, &m, NULL);
    CHECK(rc == ANALYSIS_BAD_INPUT && m.err[0], "three states are too few");
    rc = stride_modes_fit(&x[0][0], N, K, N, 1e-10, STRIDE_MODES_MAX + 1, &m, NULL);
    CHECK(rc == ANALYSIS_BAD_INPUT, "too many modes");
    return check_summary();
}
