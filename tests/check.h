/* Minimal test checks shared by the C tests: each failed check prints its
 * place; check_summary() prints "N passed, M failed" and gives the exit code.
 *   CHECK(cond, fmt, ...)        cond holds; on failure the message
 *   CHECK_NEAR(a, b, tol, what)  |a - b| <= tol
 *   CHECK_TRUE(cond)             cond holds (the condition is the message)
 *   CHECK_INT(a, b)              two whole numbers are equal
 *   CHECK_CLOSE(a, b, tol)       |a - b| <= tol, the expressions are the message
 * The last three evaluate each argument once; check_at, check_int_at and
 * check_close_at let a helper report its caller's place. */
#ifndef HORSE_CHECK_H
#define HORSE_CHECK_H

#include <math.h>
#include <stdio.h>

static int check_passed, check_failed;

#define CHECK(cond, ...)                                            \
    do {                                                            \
        if (cond) {                                                 \
            check_passed++;                                         \
        } else {                                                    \
            check_failed++;                                         \
            fprintf(stderr, "%s:%d: check failed: %s: ", __FILE__,  \
                    __LINE__, #cond);                               \
            fprintf(stderr, __VA_ARGS__);                           \
            fputc('\n', stderr);                                    \
        }                                                           \
    } while (0)

/* |a - b| <= tol, printing both values on failure. */
#define CHECK_NEAR(a, b, tol, what)                                           \
    CHECK(fabs((double)(a) - (double)(b)) <= (tol), "%s: %.9g vs %.9g (tol %.3g)", \
          what, (double)(a), (double)(b), (double)(tol))

static inline void check_at(int ok, const char *file, int line, const char *what)
{
    if (ok) {
        check_passed++;
    } else {
        check_failed++;
        fprintf(stderr, "%s:%d: check failed: %s\n", file, line, what);
    }
}

static inline void check_int_at(long a, long b, const char *file, int line, const char *sa,
                                const char *sb)
{
    if (a == b) {
        check_passed++;
    } else {
        check_failed++;
        fprintf(stderr, "%s:%d: check failed: %s = %ld, expected %s = %ld\n", file, line, sa, a,
                sb, b);
    }
}

static inline void check_close_at(double a, double b, double tol, const char *file, int line,
                                  const char *sa, const char *sb)
{
    if (fabs(a - b) <= tol) {
        check_passed++;
    } else {
        check_failed++;
        fprintf(stderr, "%s:%d: check failed: %s = %.17g, expected %s = %.17g (tol %g)\n", file,
                line, sa, a, sb, b, tol);
    }
}

#define CHECK_TRUE(c) check_at(!!(c), __FILE__, __LINE__, #c)
#define CHECK_INT(a, b) check_int_at((long)(a), (long)(b), __FILE__, __LINE__, #a, #b)
#define CHECK_CLOSE(a, b, tol) check_close_at((a), (b), (tol), __FILE__, __LINE__, #a, #b)

static inline int check_summary(void)
{
    printf("%d passed, %d failed\n", check_passed, check_failed);
    return check_failed ? 1 : 0;
}

#endif
