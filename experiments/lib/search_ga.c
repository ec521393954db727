/* The genetic algorithm of `horse search` (search_ga.h). */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdint.h>
#include <string.h>

#include "search_ga.h"
#include "search_genes.h"

/* GA operators. */
#define TOURNAMENT 3
#define CROSSOVER_RATE 0.9
#define BLEND_ALPHA 0.5
#define MUTATION_RATE 0.2        /* per gene */
#define MUTATION_SIGMA 0.05      /* fraction of the gene's range */

/* ---------------------------------------------------------------- PRNG */

/* xoshiro256** seeded by splitmix64 (Blackman & Vigna). */
typedef struct rng {
    uint64_t s[4];
} rng;

static uint64_t splitmix64(uint64_t *x)
{
    uint64_t z = (*x += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

/* The stream of generation g: a function of (seed, g) only. */
static void rng_for_generation(rng *r, uint64_t seed, int g)
{
    uint64_t x = seed;
    uint64_t h = splitmix64(&x);
    x = h ^ (0xD1B54A32D192ED03ull * ((uint64_t)g + 1));
    for (int i = 0; i < 4; i++)
        r->s[i] = splitmix64(&x);
}

static uint64_t rotl(uint64_t v, int k)
{
    return (v << k) | (v >> (64 - k));
}

static uint64_t rng_next(rng *r)
{
    uint64_t *s = r->s;
    uint64_t result = rotl(s[1] * 5, 7) * 9;
    uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return result;
}

/* Uniform in [0, 1). */
static double rng_uniform(rng *r)
{
    return (double)(rng_next(r) >> 11) * 0x1.0p-53;
}

/* Uniform integer in [0, n). */
static int rng_index(rng *r, int n)
{
    return (int)(rng_uniform(r) * n);
}

/* Standard normal, Box-Muller (one value per call, the other is dropped). */
static double rng_gauss(rng *r)
{
    double u = 1.0 - rng_uniform(r);   /* (0, 1] */
    double v = rng_uniform(r);
    return sqrt(-2.0 * log(u)) * cos(6.283185307179586 * v);
}

/* ----------------------------------------------------------------- GA */

/* Index of the best candidate: highest fitness, lowest index on a tie. */
int search_best_index(const eval_result *res, int n)
{
    int b = 0;
    for (int i = 1; i < n; i++)
        if (res[i].fitness > res[b].fitness)
            b = i;
    return b;
}

static int tournament(rng *r, const eval_result *res, int n)
{
    int b = rng_index(r, n);
    for (int k = 1; k < TOURNAMENT; k++) {
        int c = rng_index(r, n);
        if (res[c].fitness > res[b].fitness || (res[c].fitness == res[b].fitness && c < b))
            b = c;
    }
    return b;
}

/* Generation 0: the base's genes, then uniform samples. */
void search_first_generation(const search *s, double *pop)
{
    rng r;
    rng_for_generation(&r, s->seed, 0);
    int ng = s->n_genes;
    for (int k = 0; k < ng; k++) {
        const gene *gn = &s->genes[k];
        double v = *search_param_field(gn->p, (horse_config *)&s->base);
        if (strcmp(gn->p->section, "gait") == 0 && strncmp(gn->p->key, "v_target_", 9) == 0)
            v += s->speed - s->base_speed;
        pop[k] = search_clip(v, gn->min, gn->max);
    }
    for (int i = 1; i < s->population; i++)
        for (int k = 0; k < ng; k++) {
            const gene *gn = &s->genes[k];
            pop[(size_t)i * ng + k] = gn->min + (gn->max - gn->min) * rng_uniform(&r);
        }
}

/* Generation g from generation g - 1. keep[i] = 1 for a copied elite (its
 * result is copied too). */
void search_next_generation(const search *s, int g, const double *old, const eval_result *old_res,
                            double *pop, eval_result *res, int *keep)
{
    rng r;
    rng_for_generation(&r, s->seed, g);
    int n = s->population, ng = s->n_genes;

    /* Elites: the best, then the best of the rest (lowest index on ties). */
    int e0 = search_best_index(old_res, n);
    int e1 = e0 == 0 ? 1 : 0;
    for (int i = 0; i < n; i++)
        if (i != e0 && old_res[i].fitness > old_res[e1].fitness)
            e1 = i;
    int elite[ELITES] = { e0, e1 };
    for (int j = 0; j < ELITES; j++) {
        memcpy(pop + (size_t)j * ng, old + (size_t)elite[j] * ng, sizeof(double) * ng);
        res[j] = old_res[elite[j]];
        keep[j] = 1;
    }

    for (int i = ELITES; i < n; i++) {
        double *child = pop + (size_t)i * ng;
        const double *a = old + (size_t)tournament(&r, old_res, n) * ng;
        const double *b = old + (size_t)tournament(&r, old_res, n) * ng;
        int cross = rng_uniform(&r) < CROSSOVER_RATE;
        for (int k = 0; k < ng; k++) {
            const gene *gn = &s->genes[k];
            double v = a[k];
            if (cross) {
                double lo = fmin(a[k], b[k]), hi = fmax(a[k], b[k]), d = hi - lo;
                v = lo - BLEND_ALPHA * d + (1.0 + 2.0 * BLEND_ALPHA) * d * rng_uniform(&r);
            }
            if (rng_uniform(&r) < MUTATION_RATE)
                v += MUTATION_SIGMA * (gn->max - gn->min) * rng_gauss(&r);
            child[k] = search_clip(v, gn->min, gn->max);
        }
        memset(&res[i], 0, sizeof res[i]);
        keep[i] = 0;
    }
}
