/* Fitness and parallel evaluation of `horse search` (search_eval.h). */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "search_eval.h"
#include "search_genes.h"
#include "stability.h"
#include "strides.h"

#define EVAL_OUTPUT_INTERVAL 0.004 /* s, sample spacing while scoring */
#define FITNESS_INVALID (-1000.0)  /* a candidate the model refuses (config check) */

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
    double slip_max;            /* m, the largest distance slid in a stance from TRANSIENT on */
} eval_ctx;

static int eval_sample(const horse_sample *smp, void *user)
{
    eval_ctx *x = user;
    if (search_stopped())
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
            x->slip_max = fmax(x->slip_max, smp->slid[i]); /* the path, not the net slip */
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

/* A limb's mean foot speed along the ground at touchdown (the paper's feet land
 * at zero relative velocity); infinite if it has no scored touchdown. */
static double touchdown_mean(const eval_ctx *x, int limb)
{
    return x->td_n[limb] ? x->td_sum[limb] / x->td_n[limb] : INFINITY;
}

static double touchdown_worst(const eval_ctx *x)
{
    double worst = 0.0;
    for (int i = 0; i < LIMB_COUNT; i++)
        worst = fmax(worst, touchdown_mean(x, i));
    return worst;
}

/* u of the touchdown term: the worst limb's speed, or with over >= 0 the sum
 * of every limb's excess over it, so that a limb that is not the worst still
 * counts (a gait passes only when all four land slowly). */
static double touchdown_u(const eval_ctx *x, double over)
{
    if (over < 0)
        return touchdown_worst(x);
    double u = 0.0;
    for (int i = 0; i < LIMB_COUNT; i++)
        u += fmax(0.0, touchdown_mean(x, i) - over);
    return u;
}

static double touchdown_bonus(const eval_ctx *x, double over)
{
    /* s: a foot that lands slowly but slides has not met the ground at its speed. */
    return 1.0 / (1.0 + touchdown_u(x, over) / TOUCHDOWN_SCALE + x->slip_max / SLIP_SCALE);
}

static double search_body_weight(horse_sim *sim, const horse_config *c)
{
    horse_mass_report m;
    horse_sim_mass_report(sim, &m);
    return m.total_mass * c->body.gravity;
}

/* The fitness sum without the steadiness term: C + T / S + M. */
double search_fitness_sum(const search *s, int clean, double t_end, double margin)
{
    return clean + search_clip(t_end / s->eval_time, 0.0, 1.0) + search_clip(margin / MARGIN_SCALE, 0.0, 1.0);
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
int search_evaluate(const search *s, const double *x, eval_result *out)
{
    horse_config c = s->base;
    search_apply_genes(s, x, &c);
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
    stride_log_init(log, search_body_weight(sim, &c));
    eval_ctx ctx;
    memset(&ctx, 0, sizeof ctx);
    ctx.log = log;
    horse_result r;
    memset(&r, 0, sizeof r);
    horse_sim_run(sim, s->eval_time, eval_sample, eval_event, &ctx, &r);
    horse_sim_destroy(sim);
    if (search_stopped()) {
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
    double touch = s->touchdown > 0 && scored ? touchdown_bonus(&ctx, s->touchdown_over) * clean / scored : 0.0;
    double f = (search_fitness_sum(s, clean, r.t_end, margin) + s->steady * steady + s->touchdown * touch) * w;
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
    while (p->next < p->n_todo && !search_stopped() && !p->failed) {
        int i = p->todo[p->next++];
        pthread_mutex_unlock(&p->mu);
        eval_result r;
        int rc = search_evaluate(p->s, p->pop + (size_t)i * p->s->n_genes, &r);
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

/* Evaluate the todo list with n_threads workers. Returns 0 when every
 * evaluation finished, 1 if interrupted, -1 on failure. */
int search_evaluate_all(const search *s, const double *pop, eval_result *res, const int *todo,
                        int n_todo, int n_threads, progress *pr, int g, double best)
{
    if (n_todo == 0)
        return search_stopped() ? 1 : 0;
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
    while (p.done < n_todo && !p.failed && !search_stopped()) {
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
        search_show_progress(pr, g, s->generations, best, d, 0);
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

/* The paper's stability test on a longer run of the best gait. Returns 1 if
 * interrupted. */
int search_assess_best(const search *s, const double *x, stab_result *out)
{
    memset(out, 0, sizeof *out);
    horse_config c = s->base;
    search_apply_genes(s, x, &c);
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
    stride_log_init(log, search_body_weight(sim, &c));
    eval_ctx ctx;
    memset(&ctx, 0, sizeof ctx);
    ctx.log = log;
    double t_end = STAB_TRANSIENT + (STAB_CYCLES + 3) * STRIDE_PERIOD;
    horse_sim_run(sim, t_end, eval_sample, eval_event, &ctx, &out->run);
    horse_sim_destroy(sim);
    if (search_stopped()) {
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
