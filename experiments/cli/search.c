/* `horse search`: a genetic algorithm for the per-speed gait parameters
 * (Herr & McMahon 2001, section 2.4.3). docs/search.md describes it.
 *
 * Determinism: the random stream of generation g depends only on (seed, g),
 * the new population is made serially, and the candidates are evaluated in
 * parallel, each into its own slot by index, each on its own horse_sim. The
 * result therefore does not depend on --threads.
 *
 * This file is the command: its options, the gait file it writes and the
 * run; search_ga.c, search_eval.c, search_genes.c, search_checkpoint.c and
 * search_progress.c hold the rest. */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "commands.h"
#include "gait_file.h"
#include "horse.h"
#include "interrupt.h"
#include "options.h"
#include "out_file.h"
#include "search_checkpoint.h"
#include "search_eval.h"
#include "search_ga.h"
#include "search_genes.h"
#include "search_progress.h"
#include "search_run.h"
#include "search_state.h"
#include "stability.h"
#include "strides.h"

#define MAX_POPULATION 100000

/* ------------------------------------------------------------- options */

typedef struct search_args {
    const char *out, *base;
    double speed;
    const char *seed_text;      /* NULL: seed 1 */
    uint64_t seed;
    int threads, population, generations;
    double eval_time, steady, touchdown, touchdown_over;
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
    { "--touchdown-over", OPT_NUMBER, ARG(touchdown_over), 0, 20, 0, "V", "a speed", "m/s",
      "with --touchdown: G's u sums every limb's mean touchdown\n"
      "speed above V m/s, [0, 20] (default: u is the worst limb's)" },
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
      "eval time, steadiness or touchdown weight or --touchdown-over,\n"
      "gene set or base\n"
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
            "     limb has none), s the largest distance slid in a stance after 2 s\n"
            "     (the path, both ways; 0 on the no-slip ground), c the clean share\n"
            "     of the strides after 2 s: the paper's feet meet the ground at its\n"
            "     speed, in a clean gallop; with\n"
            "     --touchdown-over V, u is instead the sum over the limbs of each one's\n"
            "     mean foot speed above V (a limb that is not the worst still counts)\n"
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
    "                    [--touchdown-over V]\n"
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
    a->touchdown_over = -1.0;   /* not given */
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
    if (a->touchdown_over >= 0 && !(a->touchdown > 0))
        return opt_bad_usage(&search_command, "%s",
                             "--touchdown-over needs --touchdown W with W > 0");
    return HORSE_EXIT_OK;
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
    if (s->touchdown_over >= 0) {
        shortest(s->touchdown_over, v, sizeof v);
        text_add(t, " --touchdown-over %s", v);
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

static void add_trend(text *t, const char *name, const trend *tr)
{
    text_add(t, "  %-6s slope %+.4g per cycle, t = %.3f, p = %.3f\n", name, tr->slope, tr->t_stat,
             tr->p_value);
}

static void fitness_terms(const search *s, const eval_result *e, double *survival,
                          double *err_rel, double *weight)
{
    *survival = search_clip(e->t_end / s->eval_time, 0.0, 1.0);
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
             e->fitness, e->clean, TRANSIENT, surv, search_clip(e->margin / MARGIN_SCALE, 0.0, 1.0), w,
             e->speed, 100.0 * err_rel, 1e3 * e->margin);
    double touch = 0.0;
    if (s->touchdown > 0) {
        /* G from a run of these genes again (deterministic): the checkpoint keeps no G. */
        eval_result again;
        int rc = search_evaluate(s, x, &again);
        touch = rc == 0 ? again.touch : 0.0;
        text_add(t, "  the sum includes touchdown %g x G, G = %.4f (worst limb's mean foot\n"
                    "  speed along the ground at touchdown %.3f m/s, largest distance\n"
                    "  slid in a stance %.1f mm, after %g s)\n",
                 s->touchdown, touch, rc == 0 ? again.touch_speed : NAN,
                 rc == 0 ? 1e3 * again.touch_slip : NAN, TRANSIENT);
        if (s->touchdown_over >= 0)
            text_add(t, "  G's u: the sum over the limbs of each one's mean speed above %g m/s\n",
                     s->touchdown_over);
    }
    if (s->steady > 0) {
        /* D from the fitness itself: the checkpoint keeps no D. */
        double d = (e->fitness / w - search_fitness_sum(s, e->clean, e->t_end, e->margin) -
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
    s.touchdown_over = a.touchdown_over;
    s.seed = a.seed;
    s.population = a.population;
    s.generations = a.generations;
    if (search_default_genes(&s) != 0) {
        fprintf(stderr, "horse search: internal error: default genes\n");
        return HORSE_EXIT_FAILURE;
    }
    int seen_user[MAX_GENES] = { 0 };
    for (int i = 0; i < a.genes.n; i++)
        if (search_parse_gene(&s, a.genes.item[i], seen_user, err, sizeof err) != 0) {
            fprintf(stderr, "horse search: %s\n", err);
            return HORSE_EXIT_BAD_INPUT;
        }
    if (horse_config_check(&s.base, err, sizeof err) != 0) {
        fprintf(stderr, "horse search: %s: %s\n", a.base ? a.base : "defaults", err);
        return HORSE_EXIT_BAD_INPUT;
    }
    s.fingerprint = search_config_fingerprint(&s.base);
    int threads = a.threads > 0 ? a.threads : (int)count_cores();

    char ckpt[4200];
    search_ckpt_path(a.out, ckpt, sizeof ckpt);
    if (out_file_check(NULL, a.out, err, sizeof err) != 0
        || out_file_check(NULL, ckpt, err, sizeof err) != 0) {
        fprintf(stderr, "horse search: %s\n", err);
        return HORSE_EXIT_BAD_INPUT;
    }
    if (!writable_dir(a.out, err, sizeof err)) {
        fprintf(stderr, "horse search: %s\n", err);
        return HORSE_EXIT_FAILURE;
    }

    interrupt_install();
    progress pr;
    memset(&pr, 0, sizeof pr);
    pr.out = stderr;
    pr.show = !a.quiet && isatty(STDERR_FILENO);
    static search_run_result run;
    rc = search_run(&s, ckpt, a.resume, threads, &pr, &run);
    if (rc == HORSE_EXIT_BAD_INPUT) {
        fprintf(stderr, "horse search: --resume: %s\n", run.err);
        goto done;
    } else if (rc > 128) {
        rc = interrupted(&a, ckpt, run.done, argc, argv);
        goto done;
    } else if (rc) {
        fprintf(stderr, "horse search: %s\n", run.err);
        goto done;
    }
    if (run.done > s.generations) {
        if (!a.quiet)
            fprintf(stderr,
                    "horse search: the checkpoint already holds %d generations (more than "
                    "--generations %d); its best is written\n",
                    run.done, s.generations);
        s.generations = run.done;   /* a checkpoint that went further: report what it holds */
    }
    double ga_wall = run.wall_s;
    size_t ng = (size_t)s.n_genes;
    eval_result *res = run.res;

    /* The best of the last generation (the elites make it the best ever). */
    int b = run.best;
    const double *x = run.pop + (size_t)b * ng;
    if (pr.show) {
        fprintf(stderr, "checking the stability of the best (%g s run) ...",
                STAB_TRANSIENT + (STAB_CYCLES + 3) * STRIDE_PERIOD);
        fflush(stderr);
    }
    static stab_result st;
    int intr = search_assess_best(&s, x, &st);
    if (pr.show)
        fputs("\r\033[K", stderr);
    if (intr) {
        rc = interrupted(&a, ckpt, run.done, argc, argv);
        goto done;
    }

    horse_config out = s.base;
    search_apply_genes(&s, x, &out);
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
    search_run_free(&run);
    return rc;
}
