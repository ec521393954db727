/* `horse search`: a genetic algorithm for the per-speed gait parameters
 * (Herr & McMahon 2001, section 2.4.3). docs/search.md describes it.
 *
 * Determinism: the random stream of generation g depends only on (seed, g),
 * the new population is made serially, and the candidates are evaluated in
 * parallel, each into its own slot by index, each on its own horse_sim. The
 * result therefore does not depend on --threads. */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"
#include "interrupt.h"
#include "options.h"
#include "out_file.h"
#include "commands.h"
#include "gait_file.h"
#include "horse.h"
#include "stability.h"
#include "strides.h"

#define MAX_GENES 32
#define MAX_POPULATION 100000
#define MAX_THREADS 1024

/* Fitness. */
#define TRANSIENT 2.0            /* s, strides that start earlier are not scored */
#define MARGIN_SCALE 0.02       /* s, retraction margin worth the full bonus of 1 */
#define STEADY_SCALE 0.005      /* s, stride-duration s.d. that halves the steadiness bonus */
#define STEADY_MIN_STRIDES 4    /* strides in the second half for a steadiness value */
#define SPEED_TOLERANCE 0.02     /* relative speed error that costs nothing */
#define SPEED_PENALTY 10.0       /* w = 1 / (1 + this * (error - tolerance)) */
#define EVAL_OUTPUT_INTERVAL 0.004 /* s, sample spacing while scoring */
#define TOUCHDOWN_SCALE 1.0      /* m/s, foot speed along the ground that halves the touchdown bonus */
#define SLIP_SCALE 0.01          /* m, slip in one stance that halves it (on a ground with friction) */
#define FITNESS_INVALID (-1000.0)  /* a candidate the model refuses (config check) */

/* GA operators. */
#define ELITES 2
#define TOURNAMENT 3
#define CROSSOVER_RATE 0.9
#define BLEND_ALPHA 0.5
#define MUTATION_RATE 0.2        /* per gene */
#define MUTATION_SIGMA 0.05      /* fraction of the gene's range */

/* Final stability check of the best gait. */
#define STAB_TRANSIENT 5.0       /* s */
#define STAB_CYCLES 20
#define STAB_ALPHA 0.05
#define STRIDE_PERIOD 0.447      /* s, the 0.41 s + 37 ms clock */

#define CKPT_MAGIC "horse-search-checkpoint 1"

/* ------------------------------------------------------------ signals */

static int stopped(void)
{
    return interrupt_signal() != 0;
}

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

/* --------------------------------------------------------------- genes */

typedef struct gene {
    const gait_param *p;
    char name[96];              /* section.key */
    double min, max;
} gene;

typedef struct eval_result {
    double fitness;
    int clean;                  /* clean strides after TRANSIENT */
    double margin;              /* s, smallest retraction margin of the strides after TRANSIENT */
    double t_end;               /* s */
    double speed;               /* m/s, the v of the fitness */
    double touch;               /* the touchdown term G (not checkpointed: recomputed for the summary) */
    double touch_speed;         /* m/s, the u of G */
    double touch_slip;          /* m, the s of G */
} eval_result;

typedef struct search {
    horse_config base;          /* gait.speed = U */
    double base_speed;          /* m/s, the base file's own gait.speed */
    double speed, eval_time;
    double steady;              /* weight W of the steadiness term (0: none) */
    double touchdown;           /* weight of the touchdown term G (0: none) */
    uint64_t seed;
    int population, generations;
    gene genes[MAX_GENES];
    int n_genes;
    uint64_t fingerprint;       /* of the base config */
} search;

static double *field(const gait_param *p, horse_config *c)
{
    return (double *)((char *)c + p->offset);
}

static void apply_genes(const search *s, const double *x, horse_config *c)
{
    for (int k = 0; k < s->n_genes; k++)
        *field(s->genes[k].p, c) = x[k];
}

static double clip(double v, double lo, double hi)
{
    return v < lo ? lo : v > hi ? hi : v;
}

/* Shortest %g text that reads back to exactly v. */
static void shortest(double v, char *buf, size_t n)
{
    /* %g writes 30 as "3e+01" at one digit: no exponent within [1e-4, 1e6). */
    int plain = fabs(v) >= 1e-4 && fabs(v) < 1e6;
    for (int prec = 1; prec <= 17; prec++) {
        snprintf(buf, n, "%.*g", prec, v);
        if (strtod(buf, NULL) == v && !(plain && strchr(buf, 'e')))
            return;
    }
}

/* FNV-1a over the text of every parameter of the base. */
static uint64_t config_fingerprint(const horse_config *c)
{
    size_t n;
    const gait_param *t = gait_params(&n);
    uint64_t h = 0xcbf29ce484222325ull;
    for (size_t i = 0; i < n; i++) {
        char buf[256], v[64];
        gait_param_format(&t[i], c, v, sizeof v);
        snprintf(buf, sizeof buf, "%s.%s=%s\n", t[i].section, t[i].key, v);
        for (const char *q = buf; *q; q++) {
            h ^= (unsigned char)*q;
            h *= 0x100000001b3ull;
        }
    }
    return h;
}

/* ---------------------------------------------------------- evaluation */

typedef struct eval_ctx {
    stride_log *log;
    double t2, x2;              /* first sample at t >= TRANSIENT */
    double tl, xl;              /* last sample */
    int have2;
    /* Foot speed along the ground at the touchdowns from TRANSIENT on: the
     * sample after a touchdown carries it (horse_sample.td_vx). */
    int td_pending[LIMB_COUNT];
    double td_sum[LIMB_COUNT];  /* m/s, sum of |td_vx| */
    int td_n[LIMB_COUNT];
    double slip_max;            /* m, the largest slip of a stance from TRANSIENT on */
} eval_ctx;

static int eval_sample(const horse_sample *smp, void *user)
{
    eval_ctx *x = user;
    if (stopped())
        return 1;
    stride_log_sample(smp, x->log);
    for (int i = 0; i < LIMB_COUNT; i++)
        if (x->td_pending[i]) {
            x->td_pending[i] = 0;
            x->td_sum[i] += fabs(smp->td_vx[i]);
            x->td_n[i]++;
        }
    if (smp->t >= TRANSIENT)
        for (int i = 0; i < LIMB_COUNT; i++)
            x->slip_max = fmax(x->slip_max, smp->slip[i]);
    if (!x->have2 && smp->t >= TRANSIENT) {
        x->have2 = 1;
        x->t2 = smp->t;
        x->x2 = smp->com_x;
    }
    x->tl = smp->t;
    x->xl = smp->com_x;
    return 0;
}

static void eval_event(int kind, int limb, double t, void *user)
{
    eval_ctx *x = user;
    stride_log_event(kind, limb, t, x->log);
    if (kind == HORSE_EV_TOUCHDOWN && t >= TRANSIENT)
        x->td_pending[limb] = 1;
}

/* u of the touchdown term: the largest over the limbs of the mean foot speed
 * along the ground at touchdown (the paper's feet land at zero relative
 * velocity); infinite if a limb has no scored touchdown. */
static double touchdown_worst(const eval_ctx *x)
{
    double worst = 0.0;
    for (int i = 0; i < LIMB_COUNT; i++) {
        if (x->td_n[i] == 0)
            return INFINITY;
        worst = fmax(worst, x->td_sum[i] / x->td_n[i]);
    }
    return worst;
}

static double touchdown_bonus(const eval_ctx *x)
{
    /* s: a foot that lands slowly but slides has not met the ground at its speed. */
    return 1.0 / (1.0 + touchdown_worst(x) / TOUCHDOWN_SCALE + x->slip_max / SLIP_SCALE);
}

static double body_weight(horse_sim *sim, const horse_config *c)
{
    horse_mass_report m;
    horse_sim_mass_report(sim, &m);
    return m.total_mass * c->body.gravity;
}

/* The fitness sum without the steadiness term: C + T / S + M. */
static double fitness_sum(const search *s, int clean, double t_end, double margin)
{
    return clean + clip(t_end / s->eval_time, 0.0, 1.0) + clip(margin / MARGIN_SCALE, 0.0, 1.0);
}

/* The steadiness D of the fitness: 1 / (1 + d / STEADY_SCALE), d the s.d. of
 * the durations of the strides that start at or after t_from; 0 with fewer
 * than STEADY_MIN_STRIDES of them. Never clipped, so that it still ranks
 * gallops that all alternate strongly. */
static double steadiness(const stride_log *log, double t_from)
{
    int first = 0;      /* the strides are in time order */
    while (first < log->count && log->strides[first].t_start < t_from)
        first++;
    int n = log->count - first;
    if (n < STEADY_MIN_STRIDES)
        return 0.0;
    return 1.0 / (1.0 + stride_duration_sd(log, first, n) / STEADY_SCALE);
}

/* Score one candidate. Returns 0 when done, 1 when interrupted (no result),
 * -1 when out of memory. */
static int evaluate(const search *s, const double *x, eval_result *out)
{
    horse_config c = s->base;
    apply_genes(s, x, &c);
    c.sim.output_interval = EVAL_OUTPUT_INTERVAL;

    memset(out, 0, sizeof *out);
    char err[512];
    if (horse_config_check(&c, err, sizeof err) != 0) {
        out->fitness = FITNESS_INVALID;
        return 0;
    }
    horse_sim *sim = horse_sim_create(&c, err, sizeof err);
    if (!sim) {
        out->fitness = FITNESS_INVALID;
        return 0;
    }
    stride_log *log = malloc(sizeof *log);
    if (!log) {
        horse_sim_destroy(sim);
        return -1;
    }
    stride_log_init(log, body_weight(sim, &c));
    eval_ctx ctx;
    memset(&ctx, 0, sizeof ctx);
    ctx.log = log;
    horse_result r;
    memset(&r, 0, sizeof r);
    horse_sim_run(sim, s->eval_time, eval_sample, eval_event, &ctx, &r);
    horse_sim_destroy(sim);
    if (stopped()) {
        free(log);
        return 1;
    }

    int clean = 0, scored = 0;
    double margin = INFINITY;
    for (int i = 0; i < log->count; i++) {
        if (log->strides[i].t_start < TRANSIENT)
            continue;
        scored++;
        clean += log->strides[i].clean != 0;
        margin = fmin(margin, stride_retraction_margin(&log->strides[i]));
    }
    if (!scored)
        margin = 0.0;
    double steady = s->steady > 0 ? steadiness(log, 0.5 * s->eval_time) : 0.0;
    free(log);

    double v = r.mean_speed;
    if (ctx.have2 && ctx.tl - ctx.t2 >= 0.5)
        v = (ctx.xl - ctx.x2) / (ctx.tl - ctx.t2);
    double err_rel = fabs(v - s->speed) / s->speed;
    double w = 1.0 / (1.0 + SPEED_PENALTY * fmax(0.0, err_rel - SPEED_TOLERANCE));
    /* Scaled by the clean share of the scored strides: slow feet count only in a gallop. */
    double touch = s->touchdown > 0 && scored ? touchdown_bonus(&ctx) * clean / scored : 0.0;
    double f = (fitness_sum(s, clean, r.t_end, margin) + s->steady * steady + s->touchdown * touch) * w;
    if (!isfinite(f))
        f = FITNESS_INVALID;
    out->fitness = f;
    out->touch = touch;
    out->touch_speed = touchdown_worst(&ctx);
    out->touch_slip = ctx.slip_max;
    out->clean = clean;
    out->margin = margin;
    out->t_end = r.t_end;
    out->speed = isfinite(v) ? v : 0.0;
    return 0;
}

/* ---------------------------------------------------------- the thread pool */

typedef struct pool {
    const search *s;
    const double *pop;          /* population x n_genes */
    eval_result *res;
    const int *todo;            /* indices to evaluate */
    int n_todo;
    int next;                   /* next todo slot to hand out */
    int done;                   /* completed evaluations */
    int failed;                 /* out of memory */
    pthread_mutex_t mu;
    pthread_cond_t cv;
} pool;

static void *worker(void *arg)
{
    pool *p = arg;
    pthread_mutex_lock(&p->mu);
    while (p->next < p->n_todo && !stopped() && !p->failed) {
        int i = p->todo[p->next++];
        pthread_mutex_unlock(&p->mu);
        eval_result r;
        int rc = evaluate(p->s, p->pop + (size_t)i * p->s->n_genes, &r);
        pthread_mutex_lock(&p->mu);
        if (rc == 0) {
            p->res[i] = r;
            p->done++;
        } else if (rc < 0) {
            p->failed = 1;
        }
        pthread_cond_signal(&p->cv);
    }
    pthread_mutex_unlock(&p->mu);
    return NULL;
}

/* ------------------------------------------------------------- progress */

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

typedef struct progress {
    int show;                   /* stderr is a terminal and not --quiet */
    double t_start;             /* wall clock of the start of this process's work */
    long evals;                 /* evaluations this process completed */
    long evals_left;            /* evaluations still to do, this generation included */
    double last_print;
    int printed;
} progress;

static void duration_text(double s, char *buf, size_t n)
{
    if (!isfinite(s) || s < 0) {
        snprintf(buf, n, "?");
        return;
    }
    long t = (long)(s + 0.5);
    if (t >= 3600)
        snprintf(buf, n, "%ldh%02ldm", t / 3600, (t / 60) % 60);
    else if (t >= 60)
        snprintf(buf, n, "%ldm%02lds", t / 60, t % 60);
    else
        snprintf(buf, n, "%lds", t);
}

static void show_progress(progress *pr, int g, int G, double best, long extra_done, int force)
{
    if (!pr->show)
        return;
    double t = now();
    if (!force && t - pr->last_print < 0.5)
        return;
    pr->last_print = t;
    long done = pr->evals + extra_done;
    double elapsed = t - pr->t_start;
    double rate = elapsed > 0 && done > 0 ? done / elapsed : NAN;
    char eta[32];
    duration_text(rate > 0 ? (pr->evals_left - extra_done) / rate : NAN, eta, sizeof eta);
    char bf[32];
    if (isfinite(best))
        snprintf(bf, sizeof bf, "%.3f", best);
    else
        snprintf(bf, sizeof bf, "-");
    fprintf(stderr, "\r\033[Kgeneration %d/%d  best %s  %.2f eval/s  %s left", g, G, bf,
            isfinite(rate) ? rate : 0.0, eta);
    fflush(stderr);
    pr->printed = 1;
}

static void end_progress(progress *pr)
{
    if (pr->show && pr->printed) {
        fputc('\n', stderr);
        pr->printed = 0;
    }
}

/* Evaluate the todo list with n_threads workers. Returns 0 when every
 * evaluation finished, 1 if interrupted, -1 on failure. */
static int evaluate_all(const search *s, const double *pop, eval_result *res, const int *todo,
                        int n_todo, int n_threads, progress *pr, int g, double best)
{
    if (n_todo == 0)
        return stopped() ? 1 : 0;
    pool p;
    memset(&p, 0, sizeof p);
    p.s = s;
    p.pop = pop;
    p.res = res;
    p.todo = todo;
    p.n_todo = n_todo;
    pthread_mutex_init(&p.mu, NULL);
    pthread_cond_init(&p.cv, NULL);

    int n = n_threads < n_todo ? n_threads : n_todo;
    pthread_t th[MAX_THREADS];
    int started = 0;
    for (; started < n; started++)
        if (pthread_create(&th[started], NULL, worker, &p) != 0)
            break;
    if (started == 0) {
        /* No thread at all: do the work here. */
        worker(&p);
    }

    pthread_mutex_lock(&p.mu);
    while (p.done < n_todo && !p.failed && !stopped()) {
        struct timespec ts;
        clock_gettime(CLOCK_REALTIME, &ts);
        ts.tv_nsec += 250000000L;
        if (ts.tv_nsec >= 1000000000L) {
            ts.tv_sec++;
            ts.tv_nsec -= 1000000000L;
        }
        pthread_cond_timedwait(&p.cv, &p.mu, &ts);
        int d = p.done;
        pthread_mutex_unlock(&p.mu);
        show_progress(pr, g, s->generations, best, d, 0);
        pthread_mutex_lock(&p.mu);
    }
    pthread_mutex_unlock(&p.mu);
    for (int i = 0; i < started; i++)
        pthread_join(th[i], NULL);

    pr->evals += p.done;
    pr->evals_left -= p.done;
    int rc = p.failed ? -1 : p.done == n_todo ? 0 : 1;
    pthread_mutex_destroy(&p.mu);
    pthread_cond_destroy(&p.cv);
    return rc;
}

/* ----------------------------------------------------------------- GA */

/* Index of the best candidate: highest fitness, lowest index on a tie. */
static int best_index(const eval_result *res, int n)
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
static void first_generation(const search *s, double *pop)
{
    rng r;
    rng_for_generation(&r, s->seed, 0);
    int ng = s->n_genes;
    for (int k = 0; k < ng; k++) {
        const gene *gn = &s->genes[k];
        double v = *field(gn->p, (horse_config *)&s->base);
        if (strcmp(gn->p->section, "gait") == 0 && strncmp(gn->p->key, "v_target_", 9) == 0)
            v += s->speed - s->base_speed;
        pop[k] = clip(v, gn->min, gn->max);
    }
    for (int i = 1; i < s->population; i++)
        for (int k = 0; k < ng; k++) {
            const gene *gn = &s->genes[k];
            pop[(size_t)i * ng + k] = gn->min + (gn->max - gn->min) * rng_uniform(&r);
        }
}

/* Generation g from generation g - 1. keep[i] = 1 for a copied elite (its
 * result is copied too). */
static void next_generation(const search *s, int g, const double *old, const eval_result *old_res,
                            double *pop, eval_result *res, int *keep)
{
    rng r;
    rng_for_generation(&r, s->seed, g);
    int n = s->population, ng = s->n_genes;

    /* Elites: the best, then the best of the rest (lowest index on ties). */
    int e0 = best_index(old_res, n);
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
            child[k] = clip(v, gn->min, gn->max);
        }
        memset(&res[i], 0, sizeof res[i]);
        keep[i] = 0;
    }
}

/* ----------------------------------------------------------- checkpoint */

static void ckpt_path(const char *out, char *buf, size_t n)
{
    snprintf(buf, n, "%s.ckpt", out);
}

static int write_checkpoint(const search *s, const char *path, int done, const double *pop,
                            const eval_result *res, char *err, size_t errlen)
{
    out_file o;
    if (out_file_open(&o, NULL, path, err, errlen) != 0)
        return -1;
    FILE *f = o.f;
    int ng = s->n_genes;
    fprintf(f, "%s\n", CKPT_MAGIC);
    fprintf(f, "seed %llu\n", (unsigned long long)s->seed);
    fprintf(f, "speed %a\n", s->speed);
    fprintf(f, "population %d\n", s->population);
    fprintf(f, "eval_time %a\n", s->eval_time);
    if (s->steady > 0)
        fprintf(f, "steady %a\n", s->steady);
    if (s->touchdown > 0)
        fprintf(f, "touchdown %a\n", s->touchdown);
    fprintf(f, "base %016llx\n", (unsigned long long)s->fingerprint);
    fprintf(f, "genes %d\n", ng);
    for (int k = 0; k < ng; k++)
        fprintf(f, "gene %s %a %a\n", s->genes[k].name, s->genes[k].min, s->genes[k].max);
    fprintf(f, "generations_done %d\n", done);
    for (int i = 0; i < s->population; i++) {
        const eval_result *e = &res[i];
        fprintf(f, "candidate %d %a %d %a %a %a", i, e->fitness, e->clean, e->margin, e->t_end,
                e->speed);
        for (int k = 0; k < ng; k++)
            fprintf(f, " %a", pop[(size_t)i * ng + k]);
        fputc('\n', f);
    }
    fprintf(f, "end\n");
    return out_file_commit(&o, err, errlen);
}

static int ckpt_line(FILE *f, char *line, size_t n)
{
    if (!fgets(line, (int)n, f))
        return 0;
    line[strcspn(line, "\n")] = '\0';
    return 1;
}

static int read_double(const char *s, char **end, double *v)
{
    errno = 0;
    *v = strtod(s, end);
    return *end != s && isfinite(*v);
}

/* Reads the checkpoint and checks it against s. Returns 0 and fills pop,
 * res, *done; 1 (message printed) when it is unreadable or does not match. */
static int read_checkpoint(const search *s, const char *path, int *done, double *pop,
                           eval_result *res)
{
    FILE *f = fopen(path, "r");
    if (!f) {
        fprintf(stderr, "horse search: --resume: cannot read the checkpoint %s: %s\n", path,
                strerror(errno));
        return 1;
    }
    static const char *const who = "horse search: --resume:";
    char line[8192];
    int ng = s->n_genes;
    unsigned long long seed;
    double speed, eval_time;
    int population, genes;
    unsigned long long fp;
    char mismatch[512] = "";

    if (!ckpt_line(f, line, sizeof line) || strcmp(line, CKPT_MAGIC) != 0)
        goto bad;
    if (!ckpt_line(f, line, sizeof line) || sscanf(line, "seed %llu", &seed) != 1)
        goto bad;
    if (!ckpt_line(f, line, sizeof line) || strncmp(line, "speed ", 6) != 0)
        goto bad;
    {
        char *end;
        if (!read_double(line + 6, &end, &speed) || *end)
            goto bad;
    }
    if (!ckpt_line(f, line, sizeof line) || sscanf(line, "population %d", &population) != 1)
        goto bad;
    if (!ckpt_line(f, line, sizeof line) || strncmp(line, "eval_time ", 10) != 0)
        goto bad;
    {
        char *end;
        if (!read_double(line + 10, &end, &eval_time) || *end)
            goto bad;
    }
    double steady = 0.0;         /* no steady line: made without --steady */
    if (!ckpt_line(f, line, sizeof line))
        goto bad;
    if (strncmp(line, "steady ", 7) == 0) {
        char *end;
        if (!read_double(line + 7, &end, &steady) || *end || !(steady > 0))
            goto bad;
        if (!ckpt_line(f, line, sizeof line))
            goto bad;
    }
    double touchdown = 0.0;      /* no touchdown line: made without --touchdown */
    if (strncmp(line, "touchdown ", 10) == 0) {
        char *end;
        if (!read_double(line + 10, &end, &touchdown) || *end || !(touchdown > 0))
            goto bad;
        if (!ckpt_line(f, line, sizeof line))
            goto bad;
    }
    if (sscanf(line, "base %llx", &fp) != 1)
        goto bad;
    if (!ckpt_line(f, line, sizeof line) || sscanf(line, "genes %d", &genes) != 1)
        goto bad;

    if (seed != s->seed)
        snprintf(mismatch, sizeof mismatch, "it was made with --seed %llu, not %llu", seed,
                 (unsigned long long)s->seed);
    else if (speed != s->speed)
        snprintf(mismatch, sizeof mismatch, "it was made with --speed %.17g, not %.17g", speed,
                 s->speed);
    else if (population != s->population)
        snprintf(mismatch, sizeof mismatch, "it was made with --population %d, not %d",
                 population, s->population);
    else if (eval_time != s->eval_time)
        snprintf(mismatch, sizeof mismatch, "it was made with --eval-time %.17g, not %.17g",
                 eval_time, s->eval_time);
    else if (steady != s->steady)
        snprintf(mismatch, sizeof mismatch, "it was made with --steady %.17g, not %.17g",
                 steady, s->steady);
    else if (touchdown != s->touchdown)
        snprintf(mismatch, sizeof mismatch, "it was made with --touchdown %.17g, not %.17g",
                 touchdown, s->touchdown);
    else if (fp != s->fingerprint)
        snprintf(mismatch, sizeof mismatch,
                 "it was made with other base parameters (--base file or its contents)");
    else if (genes != ng)
        snprintf(mismatch, sizeof mismatch, "it has %d genes, this command %d", genes, ng);
    if (mismatch[0])
        goto mismatched;

    for (int k = 0; k < ng; k++) {
        char name[128];
        if (!ckpt_line(f, line, sizeof line) || strncmp(line, "gene ", 5) != 0)
            goto bad;
        const char *q = line + 5;
        size_t len = strcspn(q, " ");
        if (len == 0 || len >= sizeof name)
            goto bad;
        memcpy(name, q, len);
        name[len] = '\0';
        char *end;
        double lo, hi;
        if (!read_double(q + len, &end, &lo) || !read_double(end, &end, &hi) || *end)
            goto bad;
        const gene *gn = &s->genes[k];
        if (strcmp(name, gn->name) != 0 || lo != gn->min || hi != gn->max) {
            snprintf(mismatch, sizeof mismatch,
                     "gene %d is %s=%.17g:%.17g there, %s=%.17g:%.17g here", k + 1, name, lo, hi,
                     gn->name, gn->min, gn->max);
            goto mismatched;
        }
    }
    if (!ckpt_line(f, line, sizeof line) || sscanf(line, "generations_done %d", done) != 1 ||
        *done < 1)
        goto bad;
    for (int i = 0; i < s->population; i++) {
        if (!ckpt_line(f, line, sizeof line))
            goto bad;
        int idx, n_used = 0;
        if (sscanf(line, "candidate %d %n", &idx, &n_used) != 1 || idx != i || n_used == 0)
            goto bad;
        char *q = line + n_used, *end;
        eval_result *e = &res[i];
        if (!read_double(q, &end, &e->fitness))
            goto bad;
        errno = 0;
        long c = strtol(end, &q, 10);
        if (q == end || c < 0 || c > STRIDE_MAX)
            goto bad;
        e->clean = (int)c;
        if (!read_double(q, &end, &e->margin) || !read_double(end, &end, &e->t_end) ||
            !read_double(end, &end, &e->speed))
            goto bad;
        for (int k = 0; k < ng; k++)
            if (!read_double(end, &end, &pop[(size_t)i * ng + k]))
                goto bad;
        if (*end)
            goto bad;
    }
    if (!ckpt_line(f, line, sizeof line) || strcmp(line, "end") != 0)
        goto bad;
    fclose(f);
    return 0;

mismatched:
    fclose(f);
    fprintf(stderr,
            "%s the checkpoint %s does not belong to this search: %s.\n"
            "Run the command that made it, or remove the checkpoint to start afresh.\n",
            who, path, mismatch);
    return 1;
bad:
    fclose(f);
    fprintf(stderr, "%s %s is not a complete search checkpoint\n", who, path);
    return 1;
}

/* ------------------------------------------------------------- options */

typedef struct search_args {
    const char *out, *base;
    double speed;
    const char *seed_text;      /* NULL: seed 1 */
    uint64_t seed;
    int threads, population, generations;
    double eval_time, steady, touchdown;
    opt_list genes;
    const char *sets[CLI_MAX_SETS];
    int n_sets;
    int resume, quiet, help;
} search_args;

#define ARG(field) offsetof(search_args, field)

static const opt search_opts[] = {
    { "--speed", OPT_NUMBER, ARG(speed), 0, 20, 1, "U", "a speed", "m/s",
      "target speed, m/s, (0, 20] (required)" },
    { "--out", OPT_STRING, ARG(out), 0, 0, 0, "GAIT.ini", "a file name", NULL,
      "the best gait goes here (required); the checkpoint is\n"
      "GAIT.ini.ckpt, rewritten after every generation" },
    { "--base", OPT_STRING, ARG(base), 0, 0, 0, "BASE.ini", "a file name", NULL,
      "gait file for every other parameter; its gene values\n"
      "also seed one candidate of the first generation" },
    /* A uint64_t: read in parse_args. */
    { "--seed", OPT_STRING, ARG(seed_text), 0, 0, 0, "N", NULL, NULL,
      "random seed, 0..2^64-1 (default 1)" },
    { "--threads", OPT_INTEGER, ARG(threads), 1, MAX_THREADS, 0, "N", "a count", NULL,
      "evaluations run in parallel (default: all cores); the\n"
      "result does not depend on N" },
    { "--population", OPT_INTEGER, ARG(population), 4, MAX_POPULATION, 0, "P", "a count", NULL,
      "candidates per generation, 4..100000 (default 32)" },
    { "--generations", OPT_INTEGER, ARG(generations), 1, 1000000, 0, "G", "a count", NULL,
      "generations, the first (random) one included\n"
      "(default 30)" },
    { "--eval-time", OPT_NUMBER, ARG(eval_time), 0, 1e4, 1, "S", "a time", "s",
      "simulated seconds per candidate, (0, 10000] (default 10)" },
    { "--steady", OPT_NUMBER, ARG(steady), 0, 1e4, 0, "W", "a weight", NULL,
      "add W D to the fitness sum (default 0: no such term),\n"
      "D below" },
    { "--touchdown", OPT_NUMBER, ARG(touchdown), 0, 1e4, 0, "W", "a weight", NULL,
      "add W G to the fitness sum (default 0: no such term),\n"
      "G below" },
    { "--gene", OPT_LIST, ARG(genes), 0, MAX_GENES, 0, "S.K=MIN:MAX", "section.key=min:max", NULL,
      "search this gait-file key (a real number) within\n"
      "[MIN, MAX]; repeatable; replaces the range of a default\n"
      "gene of the same key (`horse params` lists the keys)" },
    { "--set", OPT_SET, 0, 0, 0, 0, "S.K=V", NULL, NULL,
      "override one key of the base (a fixed parameter, not a\n"
      "gene); repeatable, applied in order after BASE.ini" },
    { "--resume", OPT_FLAG, ARG(resume), 0, 0, 0, NULL, NULL, NULL,
      "continue from GAIT.ini.ckpt up to G generations; refused\n"
      "if it was made with another seed, speed, population,\n"
      "eval time, steadiness or touchdown weight, gene set or base\n"
      "(the base with its --set overrides)" },
    { "--quiet", OPT_FLAG, ARG(quiet), 0, 0, 0, NULL, NULL, NULL,
      "no progress and no summary line" },
    { "--help", OPT_HELP, ARG(help), 0, 0, 0, NULL, NULL, NULL, "this text" },
};

_Static_assert(MAX_GENES <= OPT_LIST_MAX, "--gene values fit an opt_list");

static void search_epilog(FILE *f)
{
    fprintf(f,
            "\n"
            "Default genes (the paper's six per-speed unknowns):\n"
            "  gait.hind1_angle, hind2_angle, fore1_angle, fore2_angle   [-0.3, 0.9] rad\n"
            "  gait.v_target_hind   [U - 0.5, U + 2.5] m/s\n"
            "  gait.v_target_fore   [U - 2.0, U + 0.5] m/s   (both clipped to [0, 20])\n"
            "\n"
            "Fitness of a candidate, run for S seconds (stopped at a fall), sampled every\n"
            "4 ms:\n"
            "  fitness = (C + T / S + M + W D + W G) / (1 + 10 * max(0, |v - U| / U - 0.02))\n"
            "  C  clean strides (each limb one touchdown, from retraction, in gallop\n"
            "     order) that start at t >= 2 s\n"
            "  T  time survived (S if it did not fall)\n"
            "  M  min(1, m / 20 ms), m the smallest retraction margin (retraction\n"
            "     start to touchdown, over limbs and the strides after 2 s; 0 if one\n"
            "     of them is not clean)\n"
            "  D  1 / (1 + d / 5 ms), d the standard deviation of the durations of\n"
            "     the strides that start in the second half of the run (0 if it has\n"
            "     fewer than 4): a gallop whose strides alternate long and short, as\n"
            "     around an unstable cycle (docs/orbit.md), scores less than a steady one\n"
            "  G  c / (1 + u / 1 m/s + s / 1 cm), u the largest over the limbs of the\n"
            "     mean foot speed along the ground at the touchdowns after 2 s (0 if a\n"
            "     limb has none), s the largest slip of a stance after 2 s (0 on the\n"
            "     no-slip ground), c the clean share of the strides after 2 s: the\n"
            "     paper's feet meet the ground at its speed, in a clean gallop\n"
            "  v  mean forward speed of the centre of mass from 2 s to the end (over the\n"
            "     whole run if it ended before 2.5 s)\n"
            "A clean stride is worth 1, a run without a fall 1 and a 20 ms margin 1 (it\n"
            "ranks the gaits that are all clean, away from touchdown-before-retraction\n"
            "races that numerical error decides); a speed error beyond\n"
            "2 %% scales the sum down (12 %%: by half). It is a factor, not a subtracted\n"
            "penalty, so that a candidate gains nothing by falling before its speed has\n"
            "drifted. With S <= 2 only survival and speed count.\n"
            "\n"
            "GA: generation 1 is uniform in the ranges (candidate 1 is the base's genes,\n"
            "clipped, its target velocities shifted by U - base speed); then the 2 best are\n"
            "kept unchanged (not re-run), the others are bred by tournament selection (3),\n"
            "blend crossover BLX-0.5 (rate 0.9) and Gaussian mutation (rate 0.2 a gene,\n"
            "sigma 5 %% of its range), clipped to the ranges. The random stream of each\n"
            "generation is derived from (seed, generation) only.\n"
            "\n"
            "Output: GAIT.ini holds the best candidate of the last generation, with\n"
            "comments: the command line, a command that reproduces it, seed, fitness and\n"
            "its terms, and the paper's stability test (stability_assess, alpha 0.05) over\n"
            "20 strides after a 5 s transient of a longer run at the base's sampling.\n"
            "Progress (generation, best fitness, evaluations/s, time left) goes to stderr\n"
            "when it is a terminal; one summary line goes to stdout at the end.\n"
            "\n"
            "exit status: 0 done, 2 bad input (options, gene, base file, checkpoint that\n"
            "does not match), 1 failure (I/O), 130 interrupted by SIGINT (143 SIGTERM):\n"
            "the last checkpoint is kept; rerun the same command with --resume.\n");
}

static const opt_command search_command = {
    "search",
    "usage: horse search --speed U --out GAIT.ini [--base BASE.ini] [--seed N]\n"
    "                    [--threads N] [--population P] [--generations G]\n"
    "                    [--eval-time S] [--steady W] [--touchdown W]\n"
    "                    [--gene section.key=min:max]...\n"
    "                    [--set section.key=value]...\n"
    "                    [--resume] [--quiet]\n"
    "\n"
    "Search the gait parameters for a clean gallop at U m/s with a genetic\n"
    "algorithm, as the paper does at each speed (section 2.4.3), and write the\n"
    "best candidate as a gait file. Every parameter that is not a gene comes from\n"
    "BASE.ini (default: the model's defaults); gait.speed is set to U.\n"
    "\n",
    NULL,
    NULL, search_epilog,
    search_opts, sizeof search_opts / sizeof search_opts[0],
    0, 0, NULL, ARG(sets), ARG(n_sets), 0,
};

void usage_search(FILE *f)
{
    opt_usage(&search_command, f);
}

static int parse_args(int argc, char **argv, search_args *a)
{
    memset(a, 0, sizeof *a);
    a->seed = 1;
    a->population = 32;
    a->generations = 30;
    a->eval_time = 10.0;
    int n_positional;
    int rc = opt_parse(&search_command, a, argc, argv, &n_positional);
    if (rc)
        return rc;
    if (a->seed_text) {
        const char *v = a->seed_text;
        char *end;
        errno = 0;
        unsigned long long s = strtoull(v, &end, 10);
        if (end == v || *end != '\0' || errno == ERANGE || v[0] == '-' || v[0] == '+' ||
            v[0] == ' ')
            return opt_bad_usage(&search_command,
                                 "--seed: '%s' is not a whole number in [0, 2^64-1]", v);
        a->seed = s;
    }
    if (a->help)
        return HORSE_EXIT_OK;
    if (a->speed == 0)
        return opt_bad_usage(&search_command, "%s", "--speed is required");
    if (!a->out)
        return opt_bad_usage(&search_command, "%s", "--out is required");
    return HORSE_EXIT_OK;
}

/* Adds or replaces a gene. Returns 0, or 1 with a message in err. */
static int add_gene(search *s, const char *section, const char *key, double lo, double hi,
                    char *err, size_t errlen)
{
    const gait_param *p = gait_param_find(section, key);
    if (!p) {
        snprintf(err, errlen, "unknown key '%s.%s' (`horse params` lists them)", section, key);
        return 1;
    }
    if (p->type != GP_DOUBLE) {
        snprintf(err, errlen, "%s.%s is not a real number; only real numbers can be genes",
                 section, key);
        return 1;
    }
    if (strcmp(section, "gait") == 0 && strcmp(key, "speed") == 0) {
        snprintf(err, errlen, "gait.speed is --speed, not a gene");
        return 1;
    }
    char range[160];
    gait_param_range(p, range, sizeof range);
    if (!(lo < hi)) {
        snprintf(err, errlen, "%s.%s: the range needs min < max (got %.17g:%.17g)", section, key,
                 lo, hi);
        return 1;
    }
    if (lo < p->min || hi > p->max || (p->min_open && lo == p->min)) {
        snprintf(err, errlen, "%s.%s: %.17g:%.17g leaves the allowed range %s", section, key, lo,
                 hi, range);
        return 1;
    }
    gene *g = NULL;
    for (int k = 0; k < s->n_genes; k++)
        if (s->genes[k].p == p)
            g = &s->genes[k];
    if (!g) {
        if (s->n_genes == MAX_GENES) {
            snprintf(err, errlen, "more than %d genes", MAX_GENES);
            return 1;
        }
        g = &s->genes[s->n_genes++];
    }
    g->p = p;
    snprintf(g->name, sizeof g->name, "%s.%s", section, key);
    g->min = lo;
    g->max = hi;
    return 0;
}

/* "section.key=min:max" */
static int parse_gene(search *s, const char *text, int *seen_user, char *err, size_t errlen)
{
    char buf[256], sec[64], key[96];
    if (strlen(text) >= sizeof buf) {
        snprintf(err, errlen, "--gene '%s': too long", text);
        return 1;
    }
    strcpy(buf, text);
    char *eq = strchr(buf, '=');
    char *dot = strchr(buf, '.');
    char *colon = eq ? strchr(eq + 1, ':') : NULL;
    if (!eq || !dot || dot > eq || !colon || dot == buf || dot + 1 == eq ||
        (size_t)(dot - buf) >= sizeof sec || (size_t)(eq - dot - 1) >= sizeof key) {
        snprintf(err, errlen, "--gene '%s': expected section.key=min:max", text);
        return 1;
    }
    memcpy(sec, buf, (size_t)(dot - buf));
    sec[dot - buf] = '\0';
    memcpy(key, dot + 1, (size_t)(eq - dot - 1));
    key[eq - dot - 1] = '\0';
    *colon = '\0';
    char *end;
    double lo, hi;
    errno = 0;
    lo = strtod(eq + 1, &end);
    if (end == eq + 1 || *end || !isfinite(lo)) {
        snprintf(err, errlen, "--gene '%s': '%s' is not a number", text, eq + 1);
        return 1;
    }
    hi = strtod(colon + 1, &end);
    if (end == colon + 1 || *end || !isfinite(hi)) {
        snprintf(err, errlen, "--gene '%s': '%s' is not a number", text, colon + 1);
        return 1;
    }
    const gait_param *p = gait_param_find(sec, key);
    for (int k = 0; p && k < s->n_genes; k++)
        if (s->genes[k].p == p && seen_user[k]) {
            snprintf(err, errlen, "--gene '%s': %s.%s is given twice", text, sec, key);
            return 1;
        }
    char why[400];
    if (add_gene(s, sec, key, lo, hi, why, sizeof why) != 0) {
        snprintf(err, errlen, "--gene '%s': %s", text, why);
        return 1;
    }
    for (int k = 0; k < s->n_genes; k++)
        if (s->genes[k].p == p)
            seen_user[k] = 1;
    return 0;
}

static int default_genes(search *s)
{
    static const char *const angles[] = { "hind1_angle", "hind2_angle", "fore1_angle",
                                          "fore2_angle" };
    char err[256];
    double U = s->speed;
    for (int k = 0; k < 4; k++)
        if (add_gene(s, "gait", angles[k], -0.3, 0.9, err, sizeof err))
            return 1;
    if (add_gene(s, "gait", "v_target_hind", fmax(0.0, U - 0.5), fmin(20.0, U + 2.5), err,
                 sizeof err))
        return 1;
    if (add_gene(s, "gait", "v_target_fore", fmax(0.0, U - 2.0), fmin(20.0, U + 0.5), err,
                 sizeof err))
        return 1;
    return 0;
}

/* ------------------------------------------------------------ reporting */

/* Appends to a growing string; the buffer stays NUL-terminated. */
typedef struct text {
    char *buf;
    size_t len, cap;
} text;

static void text_add(text *t, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

static void text_add(text *t, const char *fmt, ...)
{
    va_list ap;
    for (;;) {
        size_t room = t->cap - t->len;
        va_start(ap, fmt);
        int n = t->buf ? vsnprintf(t->buf + t->len, room, fmt, ap) : -1;
        va_end(ap);
        if (t->buf && n >= 0 && (size_t)n < room) {
            t->len += (size_t)n;
            return;
        }
        size_t cap = t->cap ? 2 * t->cap : 1024;
        while (n >= 0 && cap < t->len + (size_t)n + 1)
            cap *= 2;
        char *b = realloc(t->buf, cap);
        if (!b)
            return;
        t->buf = b;
        t->cap = cap;
        if (t->len == 0)
            t->buf[0] = '\0';
    }
}

/* Shell quoting for the recorded command line. */
static void add_quoted(text *t, const char *a)
{
    int plain = a[0] != '\0';
    for (const char *q = a; *q; q++)
        if (!strchr("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_./=:,+@%",
                    *q))
            plain = 0;
    if (plain) {
        text_add(t, "%s", a);
        return;
    }
    text_add(t, "'");
    for (const char *q = a; *q; q++) {
        if (*q == '\'')
            text_add(t, "'\\''");
        else if (*q == '\n')
            text_add(t, " ");
        else
            text_add(t, "%c", *q);
    }
    text_add(t, "'");
}

/* The options that decide the result, each given explicitly. */
static void reproduce_command(text *t, const search *s, const search_args *a)
{
    char v[64];
    text_add(t, "horse search --speed ");
    shortest(s->speed, v, sizeof v);
    text_add(t, "%s --out ", v);
    add_quoted(t, a->out);
    if (a->base) {
        text_add(t, " --base ");
        add_quoted(t, a->base);
    }
    for (int i = 0; i < a->n_sets; i++) {
        text_add(t, " --set ");
        add_quoted(t, a->sets[i]);
    }
    text_add(t, " --seed %llu --population %d --generations %d --eval-time ",
             (unsigned long long)s->seed, s->population, s->generations);
    shortest(s->eval_time, v, sizeof v);
    text_add(t, "%s", v);
    if (s->steady > 0) {
        shortest(s->steady, v, sizeof v);
        text_add(t, " --steady %s", v);
    }
    if (s->touchdown > 0) {
        shortest(s->touchdown, v, sizeof v);
        text_add(t, " --touchdown %s", v);
    }
    for (int k = 0; k < s->n_genes; k++) {
        char lo[64], hi[64];
        shortest(s->genes[k].min, lo, sizeof lo);
        shortest(s->genes[k].max, hi, sizeof hi);
        text_add(t, " --gene %s=%s:%s", s->genes[k].name, lo, hi);
    }
}

static void add_command_line(text *t, int argc, char **argv)
{
    text_add(t, "horse");
    for (int i = 0; i < argc; i++) {
        text_add(t, " ");
        add_quoted(t, argv[i]);
    }
}

typedef struct stab_result {
    int assessed;               /* 1: stability_assess ran */
    stability_report rep;
    horse_result run;
    int strides, first;
    char why[800];              /* when not assessed */
} stab_result;

/* The paper's stability test on a longer run of the best gait. Returns 1 if
 * interrupted. */
static int assess_best(const search *s, const double *x, stab_result *out)
{
    memset(out, 0, sizeof *out);
    horse_config c = s->base;
    apply_genes(s, x, &c);
    char err[512];
    if (horse_config_check(&c, err, sizeof err) != 0) {
        snprintf(out->why, sizeof out->why, "the model refuses it: %s", err);
        return 0;
    }
    horse_sim *sim = horse_sim_create(&c, err, sizeof err);
    if (!sim) {
        snprintf(out->why, sizeof out->why, "the model could not be built: %s", err);
        return 0;
    }
    stride_log *log = malloc(sizeof *log);
    if (!log) {
        horse_sim_destroy(sim);
        snprintf(out->why, sizeof out->why, "out of memory");
        return 0;
    }
    stride_log_init(log, body_weight(sim, &c));
    eval_ctx ctx;
    memset(&ctx, 0, sizeof ctx);
    ctx.log = log;
    double t_end = STAB_TRANSIENT + (STAB_CYCLES + 3) * STRIDE_PERIOD;
    horse_sim_run(sim, t_end, eval_sample, eval_event, &ctx, &out->run);
    horse_sim_destroy(sim);
    if (stopped()) {
        free(log);
        return 1;
    }
    out->strides = log->count;
    int first = 0;
    while (first < log->count && log->strides[first].t_start < STAB_TRANSIENT)
        first++;
    out->first = first;
    if (first + STAB_CYCLES > log->count) {
        snprintf(out->why, sizeof out->why,
                 "only %d strides after %g s (run %s at t = %.3f s%s%s)", log->count - first,
                 STAB_TRANSIENT, horse_status_name(out->run.status), out->run.t_end,
                 out->run.reason[0] ? ": " : "", out->run.reason);
    } else if (stability_assess(log, first, STAB_CYCLES, STAB_ALPHA, &out->rep) != 0) {
        snprintf(out->why, sizeof out->why, "stability_assess refused strides %d..%d", first,
                 first + STAB_CYCLES - 1);
    } else {
        out->assessed = 1;
    }
    free(log);
    return 0;
}

static void add_trend(text *t, const char *name, const trend *tr)
{
    text_add(t, "  %-6s slope %+.4g per cycle, t = %.3f, p = %.3f\n", name, tr->slope, tr->t_stat,
             tr->p_value);
}

static void fitness_terms(const search *s, const eval_result *e, double *survival,
                          double *err_rel, double *weight)
{
    *survival = clip(e->t_end / s->eval_time, 0.0, 1.0);
    *err_rel = fabs(e->speed - s->speed) / s->speed;
    *weight = 1.0 / (1.0 + SPEED_PENALTY * fmax(0.0, *err_rel - SPEED_TOLERANCE));
}

static void build_comment(text *t, const search *s, const search_args *a, int argc, char **argv,
                          const double *x, const eval_result *e, const stab_result *st)
{
    char v[64];
    shortest(s->speed, v, sizeof v);
    text_add(t, "Found by horse search at %s m/s: the best after %d generations of %d,\n",
             v, s->generations, s->population);
    text_add(t, "seed %llu, %g s per evaluation.\n", (unsigned long long)s->seed, s->eval_time);
    text_add(t, "command line: ");
    add_command_line(t, argc, argv);
    text_add(t, "\nreproduce: ");
    reproduce_command(t, s, a);
    text_add(t, "\nbase: %s", a->base ? a->base : "the model's defaults");
    for (int i = 0; i < a->n_sets; i++)
        text_add(t, "%s%s", i ? ", " : ", then --set ", a->sets[i]);
    text_add(t, "\n");
    double surv, err_rel, w;
    fitness_terms(s, e, &surv, &err_rel, &w);
    text_add(t,
             "fitness %.6g = (%d clean strides after %g s + survival %.4f + margin %.4f)\n"
             "  x speed weight %.4f (mean speed %.4f m/s, error %.2f %%;\n"
             "  smallest retraction margin %.1f ms)\n",
             e->fitness, e->clean, TRANSIENT, surv, clip(e->margin / MARGIN_SCALE, 0.0, 1.0), w,
             e->speed, 100.0 * err_rel, 1e3 * e->margin);
    double touch = 0.0;
    if (s->touchdown > 0) {
        /* G from a run of these genes again (deterministic): the checkpoint keeps no G. */
        eval_result again;
        int rc = evaluate(s, x, &again);
        touch = rc == 0 ? again.touch : 0.0;
        text_add(t, "  the sum includes touchdown %g x G, G = %.4f (worst limb's mean foot\n"
                    "  speed along the ground at touchdown %.3f m/s, largest slip of a\n"
                    "  stance %.1f mm, after %g s)\n",
                 s->touchdown, touch, rc == 0 ? again.touch_speed : NAN,
                 rc == 0 ? 1e3 * again.touch_slip : NAN, TRANSIENT);
    }
    if (s->steady > 0) {
        /* D from the fitness itself: the checkpoint keeps no D. */
        double d = (e->fitness / w - fitness_sum(s, e->clean, e->t_end, e->margin) -
                    s->touchdown * touch) / s->steady;
        char sd[64];
        if (d > 0)
            snprintf(sd, sizeof sd, "%.2f ms", 1e3 * STEADY_SCALE * (1.0 / d - 1.0));
        else
            snprintf(sd, sizeof sd, "not measured: too few strides");
        text_add(t, "  the sum includes steadiness %g x D, D = %.4f (stride-duration\n"
                    "  s.d. %s over the strides after %g s)\n",
                 s->steady, d, sd, 0.5 * s->eval_time);
    }
    text_add(t, "genes:\n");
    for (int k = 0; k < s->n_genes; k++) {
        char lo[64], hi[64];
        shortest(x[k], v, sizeof v);
        shortest(s->genes[k].min, lo, sizeof lo);
        shortest(s->genes[k].max, hi, sizeof hi);
        text_add(t, "  %s = %s  in [%s, %s]\n", s->genes[k].name, v, lo, hi);
    }
    text_add(t, "stability (paper footnote 5; stability_assess over %d strides after %g s,\n"
                "alpha %g, a run of %g s): ",
             STAB_CYCLES, STAB_TRANSIENT, STAB_ALPHA,
             STAB_TRANSIENT + (STAB_CYCLES + 3) * STRIDE_PERIOD);
    if (!st->assessed) {
        text_add(t, "not assessed: %s\n", st->why);
        return;
    }
    const stability_report *r = &st->rep;
    text_add(t, "%s%s\n", r->stable ? "STABLE" : "NOT STABLE",
             r->clean_cycles == r->n_cycles ? ", every stride clean"
                                            : " by the trends; NOT every stride is clean");
    text_add(t, "  strides %d..%d, %d of %d clean, mean speed %.4f m/s, %.4f Hz, %.4f m a stride\n",
             r->first, r->first + r->n_cycles - 1, r->clean_cycles, r->n_cycles, r->mean_speed,
             r->stride_frequency, r->mean_length);
    add_trend(t, "apex", &r->apex);
    add_trend(t, "pitch", &r->pitch);
    add_trend(t, "speed", &r->speed);
}

/* ----------------------------------------------------------------- run */

static long count_cores(void)
{
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n < 1 ? 1 : n > MAX_THREADS ? MAX_THREADS : n;
}

/* Checks that files can be created next to out. */
static int writable_dir(const char *out, char *err, size_t errlen)
{
    char tmp[4200];
    snprintf(tmp, sizeof tmp, "%s.probe.%ld", out, (long)getpid());
    FILE *f = fopen(tmp, "w");
    if (!f) {
        snprintf(err, errlen, "cannot create files next to %s: %s", out, strerror(errno));
        return 0;
    }
    fclose(f);
    unlink(tmp);
    return 1;
}

static int interrupted(const search_args *a, const char *ckpt, int done, int argc, char **argv)
{
    int sig = interrupt_signal();
    fprintf(stderr, "horse search: interrupted by %s; ", sig == SIGTERM ? "SIGTERM" : "SIGINT");
    if (done > 0)
        fprintf(stderr, "the checkpoint %s holds %d of %d generations.\n", ckpt, done,
                a->generations);
    else
        fprintf(stderr, "no generation was finished, so there is no checkpoint.\n");
    if (done > 0) {
        text t = { 0 };
        add_command_line(&t, argc, argv);
        if (!a->resume)
            text_add(&t, " --resume");
        fprintf(stderr, "Continue with: %s\n", t.buf ? t.buf : "(the same command) --resume");
        free(t.buf);
    }
    return sig == SIGTERM ? 143 : HORSE_EXIT_INTERRUPTED;
}

int cmd_search(int argc, char **argv)
{
    search_args a;
    int rc = parse_args(argc, argv, &a);
    if (rc != HORSE_EXIT_OK)
        return rc;
    if (a.help) {
        usage_search(stdout);
        return HORSE_EXIT_OK;
    }

    static search s;            /* large (genes), keep off the stack */
    memset(&s, 0, sizeof s);
    char err[1024];
    if (a.base) {
        if (gait_file_read(a.base, &s.base, err, sizeof err) != GAIT_OK) {
            fprintf(stderr, "horse search: --base: %s\n", err);
            return HORSE_EXIT_BAD_INPUT;
        }
    } else {
        horse_default_config(&s.base);
    }
    for (int i = 0; i < a.n_sets; i++)
        if (gait_file_set(&s.base, a.sets[i], err, sizeof err) != GAIT_OK) {
            fprintf(stderr, "horse search: %s\n", err);
            return HORSE_EXIT_BAD_INPUT;
        }
    s.base_speed = s.base.gait.speed;
    s.base.gait.speed = a.speed;
    s.speed = a.speed;
    s.eval_time = a.eval_time;
    s.steady = a.steady;
    s.touchdown = a.touchdown;
    s.seed = a.seed;
    s.population = a.population;
    s.generations = a.generations;
    if (default_genes(&s) != 0) {
        fprintf(stderr, "horse search: internal error: default genes\n");
        return HORSE_EXIT_FAILURE;
    }
    int seen_user[MAX_GENES] = { 0 };
    for (int i = 0; i < a.genes.n; i++)
        if (parse_gene(&s, a.genes.item[i], seen_user, err, sizeof err) != 0) {
            fprintf(stderr, "horse search: %s\n", err);
            return HORSE_EXIT_BAD_INPUT;
        }
    if (horse_config_check(&s.base, err, sizeof err) != 0) {
        fprintf(stderr, "horse search: %s: %s\n", a.base ? a.base : "defaults", err);
        return HORSE_EXIT_BAD_INPUT;
    }
    s.fingerprint = config_fingerprint(&s.base);
    int threads = a.threads > 0 ? a.threads : (int)count_cores();

    char ckpt[4200];
    ckpt_path(a.out, ckpt, sizeof ckpt);
    if (out_file_check(NULL, a.out, err, sizeof err) != 0
        || out_file_check(NULL, ckpt, err, sizeof err) != 0) {
        fprintf(stderr, "horse search: %s\n", err);
        return HORSE_EXIT_BAD_INPUT;
    }
    if (!writable_dir(a.out, err, sizeof err)) {
        fprintf(stderr, "horse search: %s\n", err);
        return HORSE_EXIT_FAILURE;
    }

    size_t n = (size_t)s.population, ng = (size_t)s.n_genes;
    double *pop = malloc(n * ng * sizeof *pop);
    double *next = malloc(n * ng * sizeof *next);
    eval_result *res = calloc(n, sizeof *res);
    eval_result *next_res = calloc(n, sizeof *next_res);
    int *keep = calloc(n, sizeof *keep);
    int *todo = calloc(n, sizeof *todo);
    if (!pop || !next || !res || !next_res || !keep || !todo) {
        fprintf(stderr, "horse search: out of memory\n");
        rc = HORSE_EXIT_FAILURE;
        goto done;
    }

    int done_gens = 0;
    if (a.resume) {
        if (read_checkpoint(&s, ckpt, &done_gens, pop, res) != 0) {
            rc = HORSE_EXIT_BAD_INPUT;
            goto done;
        }
        if (done_gens > s.generations && !a.quiet)
            fprintf(stderr,
                    "horse search: the checkpoint already holds %d generations (more than "
                    "--generations %d); its best is written\n",
                    done_gens, s.generations);
    }

    interrupt_install();
    progress pr;
    memset(&pr, 0, sizeof pr);
    pr.show = !a.quiet && isatty(STDERR_FILENO);
    pr.t_start = now();
    pr.evals_left = 0;
    if (done_gens == 0)
        pr.evals_left = (long)n;
    if (s.generations > (done_gens > 0 ? done_gens : 1))
        pr.evals_left += (long)(s.generations - (done_gens > 0 ? done_gens : 1)) *
                         (long)(n - ELITES);

    double best = NAN;
    if (done_gens == 0) {
        first_generation(&s, pop);
        for (size_t i = 0; i < n; i++)
            todo[i] = (int)i;
        show_progress(&pr, 1, s.generations, best, 0, 1);
        int e = evaluate_all(&s, pop, res, todo, (int)n, threads, &pr, 1, best);
        if (e < 0) {
            end_progress(&pr);
            fprintf(stderr, "horse search: out of memory\n");
            rc = HORSE_EXIT_FAILURE;
            goto done;
        }
        if (e > 0) {
            end_progress(&pr);
            rc = interrupted(&a, ckpt, 0, argc, argv);
            goto done;
        }
        done_gens = 1;
        if (write_checkpoint(&s, ckpt, done_gens, pop, res, err, sizeof err) != 0) {
            end_progress(&pr);
            if (interrupt_signal()) {   /* the interrupt came while it was written */
                rc = interrupted(&a, ckpt, 0, argc, argv);
                goto done;
            }
            fprintf(stderr, "horse search: %s\n", err);
            rc = HORSE_EXIT_FAILURE;
            goto done;
        }
    }
    best = res[best_index(res, (int)n)].fitness;

    for (int g = done_gens; g < s.generations; g++) {
        if (stopped()) {
            end_progress(&pr);
            rc = interrupted(&a, ckpt, done_gens, argc, argv);
            goto done;
        }
        next_generation(&s, g, pop, res, next, next_res, keep);
        int n_todo = 0;
        for (size_t i = 0; i < n; i++)
            if (!keep[i])
                todo[n_todo++] = (int)i;
        show_progress(&pr, g + 1, s.generations, best, 0, 1);
        int e = evaluate_all(&s, next, next_res, todo, n_todo, threads, &pr, g + 1, best);
        if (e < 0) {
            end_progress(&pr);
            fprintf(stderr, "horse search: out of memory\n");
            rc = HORSE_EXIT_FAILURE;
            goto done;
        }
        if (e > 0) {
            end_progress(&pr);
            rc = interrupted(&a, ckpt, done_gens, argc, argv);
            goto done;
        }
        double *tp = pop;
        pop = next;
        next = tp;
        eval_result *tr = res;
        res = next_res;
        next_res = tr;
        done_gens = g + 1;
        if (write_checkpoint(&s, ckpt, done_gens, pop, res, err, sizeof err) != 0) {
            end_progress(&pr);
            if (interrupt_signal()) {   /* the old checkpoint stands */
                rc = interrupted(&a, ckpt, g, argc, argv);
                goto done;
            }
            fprintf(stderr, "horse search: %s\n", err);
            rc = HORSE_EXIT_FAILURE;
            goto done;
        }
        best = res[best_index(res, (int)n)].fitness;
        show_progress(&pr, g + 1, s.generations, best, 0, 1);
    }
    end_progress(&pr);
    double ga_wall = now() - pr.t_start;
    if (done_gens > s.generations)
        s.generations = done_gens;   /* a checkpoint that went further: report what it holds */

    /* The best of the last generation (the elites make it the best ever). */
    int b = best_index(res, (int)n);
    const double *x = pop + (size_t)b * ng;
    if (pr.show) {
        fprintf(stderr, "checking the stability of the best (%g s run) ...",
                STAB_TRANSIENT + (STAB_CYCLES + 3) * STRIDE_PERIOD);
        fflush(stderr);
    }
    static stab_result st;
    int intr = assess_best(&s, x, &st);
    if (pr.show)
        fputs("\r\033[K", stderr);
    if (intr) {
        rc = interrupted(&a, ckpt, done_gens, argc, argv);
        goto done;
    }

    horse_config out = s.base;
    apply_genes(&s, x, &out);
    text comment = { 0 };
    build_comment(&comment, &s, &a, argc, argv, x, &res[b], &st);
    if (!comment.buf) {
        fprintf(stderr, "horse search: out of memory\n");
        rc = HORSE_EXIT_FAILURE;
        goto done;
    }
    if (gait_file_write(a.out, &out, comment.buf, err, sizeof err) != GAIT_OK) {
        fprintf(stderr, "horse search: %s\n", err);
        free(comment.buf);
        rc = HORSE_EXIT_FAILURE;
        goto done;
    }
    free(comment.buf);

    if (!a.quiet) {
        char v[64], stab[64];
        shortest(s.speed, v, sizeof v);
        if (st.assessed)
            snprintf(stab, sizeof stab, "%s (%d/%d strides clean)",
                     st.rep.stable && st.rep.clean_cycles == st.rep.n_cycles ? "stable"
                                                                             : "not stable",
                     st.rep.clean_cycles, st.rep.n_cycles);
        else
            snprintf(stab, sizeof stab, "not assessed");
        printf("search %s m/s: %d generations x %d, best fitness %.4f (%d clean strides, "
               "%.4f m/s), stability %s; %ld evaluations in %.1f s (%.3f eval/s, threads %d)"
               " -> %s\n",
               v, s.generations, s.population, res[b].fitness, res[b].clean, res[b].speed,
               stab,
               pr.evals, ga_wall, ga_wall > 0 ? pr.evals / ga_wall : 0.0, threads, a.out);
        fflush(stdout);
    }
    rc = HORSE_EXIT_OK;

done:
    free(pop);
    free(next);
    free(res);
    free(next_res);
    free(keep);
    free(todo);
    return rc;
}
