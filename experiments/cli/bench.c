/* `horse bench`: how fast one gallop runs on this machine. Timings live
 * here, never in tests. */
#define _POSIX_C_SOURCE 200809L

#include <fcntl.h>
#include <math.h>
#include <spawn.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"
#include "commands.h"
#include "gait_file.h"
#include "gait_metrics.h"
#include "horse.h"
#include "options.h"
#include "out_file.h"
#include "strides.h"
#ifdef HORSE_WITH_MUJOCO
#include "horse_mujoco.h"
#endif

extern char **environ;

typedef struct bench_args {
    const char *gait, *json;
    int strides, runs;
    int numerics, search, all, figures, help;
} bench_args;

#define ARG(field) offsetof(bench_args, field)

static const opt bench_opts[] = {
    { "--strides", OPT_INTEGER, ARG(strides), 1, 1000, 0, "N", "a whole number", NULL, NULL },
    { "--runs", OPT_INTEGER, ARG(runs), 1, 64, 0, "R", "a whole number", NULL, NULL },
    { "--json-out", OPT_STRING, ARG(json), 0, 0, 0, "FILE", "a file name", NULL, NULL },
    { "--numerics", OPT_FLAG, ARG(numerics), 0, 0, 0, NULL, NULL, NULL,
      "also time the default integrator against Merson at the paper's\n"
      "fixed 0.4 ms step (R runs each, as horse check runs a gait) and\n"
      "give the gait metrics of both beside a Merson 1e-9 reference:\n"
      "adaptive_vs_fixed_speedup = wall(fixed) / wall(default)" },
    { "--search", OPT_FLAG, ARG(search), 0, 0, 0, NULL, NULL, NULL,
      "also time a one-generation horse search (8 candidates a core, 3 s\n"
      "each) on one thread and on every core (median of 3):\n"
      "search_parallel_speedup = wall(1 thread) / wall(all cores), the\n"
      "wall time the search reports for its evaluations (without its\n"
      "start and the final stability run, which are serial)" },
    { "--all", OPT_FLAG, ARG(all), 0, 0, 0, NULL, NULL, NULL, "--numerics and --search" },
    { "--figures", OPT_FLAG, ARG(figures), 0, 0, 0, NULL, NULL, NULL,
      "also time experiments/scripts/figures.sh --force (every figure redone\n"
      "into figures/out/ from this binary; run from the source tree)" },
    { "--help", OPT_HELP, ARG(help), 0, 0, 0, NULL, NULL, NULL, NULL },
};

static const opt_command bench_command = {
    "bench",
    "usage: horse bench [GAIT.ini] [--strides N] [--runs R] [--json-out FILE]\n"
    "\n"
    "Time N strides (default 20, at 0.447 s a stride) of the gait (default\n"
    "experiments/gaits/gallop-5.2.ini) R times (default 5) on one core, with\n"
    "no output and with 1 kHz samples, and print the medians: realtime factor\n"
    "(simulated s per wall s), derivative evaluations per simulated second and\n"
    "the wall time of one evaluation. --json-out also writes them as JSON\n"
    "(temporary file, then rename). A run that falls is timed up to the fall\n"
    "and reported as such. Built with MuJoCo, it also prints mujoco_speed_ratio =\n"
    "wall(MuJoCo, RK4 at a fixed 0.4 ms) / wall(Simbody, the gait's settings) for the\n"
    "same gallop and both engines' gait metrics (docs/mujoco.md).\n"
    "\n",
    "",
    NULL, NULL,
    bench_opts, sizeof bench_opts / sizeof bench_opts[0],
    ARG(gait), 1, "gait file", 0, 0, 15,
};

void usage_bench(FILE *f)
{
    opt_usage(&bench_command, f);
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int ignore_sample(const horse_sample *s, void *user)
{
    (void)s;
    (void)user;
    return 0;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

typedef struct {
    double realtime, evals_per_sim_s, us_per_eval, t_end;
    int status;
} bench_row;

/* Median over runs of one setting. */
static int bench_setting(horse_sim *h, double t_end, int runs, int sampled, bench_row *row)
{
    double rt[64], eps[64], us[64];
    horse_result r;
    for (int k = 0; k < runs; k++) {
        double t0 = now();
        horse_sim_run(h, t_end, sampled ? ignore_sample : NULL, NULL, NULL, &r);
        double wall = now() - t0;
        if (r.status == HORSE_FAILED) {
            fprintf(stderr, "horse bench: %s\n", r.reason);
            return 1;
        }
        rt[k] = r.t_end / wall;
        eps[k] = r.realizations / r.t_end;
        us[k] = 1e6 * wall / r.realizations;
    }
    row->realtime = median(rt, runs);
    row->evals_per_sim_s = median(eps, runs);
    row->us_per_eval = median(us, runs);
    row->t_end = r.t_end;
    row->status = r.status;
    return 0;
}

static void machine(char *buf, size_t n)
{
    snprintf(buf, n, "unknown cpu");
    FILE *f = fopen("/proc/cpuinfo", "r");
    if (!f)
        return;
    char line[512];
    while (fgets(line, sizeof line, f))
        if (strncmp(line, "model name", 10) == 0) {
            char *p = strchr(line, ':');
            if (p) {
                p += 2;
                p[strcspn(p, "\n")] = 0;
                snprintf(buf, n, "%s", p);
            }
            break;
        }
    fclose(f);
}

/* ------------------------------------------------ numerics, search, figures
 * The optional measurements of horse bench (--numerics, --search, --figures):
 * the adaptive integrator against the paper's fixed step, the parallel
 * speed-up of the gait search, and the wall time of the figure pipeline. */

typedef struct bench_extra {
    int numerics, search, figures;      /* what to measure (options) */
    /* --numerics: default settings against Merson at a fixed 0.4 ms step,
     * both sampled as horse check samples, and a converged reference. */
    double wall_default, wall_fixed, speedup;
    gait_metrics m_default, m_fixed, m_reference;
    char default_name[64];
    /* --search: a one-generation search on one core and on all of them. */
    int search_threads, search_evals;
    double search_wall_1, search_wall_n, search_speedup;
    /* --figures: experiments/scripts/figures.sh --force from the built binary. */
    double figures_wall;
} bench_extra;

#define BENCH_FIXED_STEP 0.4e-3     /* s, the paper's step */
#define BENCH_REFERENCE 1e-9        /* Merson accuracy of the converged reference */
#define BENCH_SEARCH_POP_PER_CORE 8 /* candidates a thread in the search timing */
#define BENCH_SEARCH_EVAL_TIME "3"  /* s simulated per candidate */

static void bench_extra_init(bench_extra *x)
{
    memset(x, 0, sizeof *x);
    x->speedup = x->search_speedup = x->figures_wall = NAN;
}

/* Median wall time of runs of cfg; the metrics of the last. */
static int bench_metrics_runs(const horse_config *cfg, int runs, gait_metrics *m, double *wall)
{
    double w[64];
    char err[512];
    for (int k = 0; k < runs; k++) {
        if (gait_metrics_run(cfg, 5.0, 20, NULL, 0, m, err, sizeof err) != 0) {
            fprintf(stderr, "horse bench: %s\n", err);
            return 1;
        }
        w[k] = m->wall_s;
    }
    *wall = median(w, runs);
    return 0;
}

/* Runs argv (argv[0] a path), its standard output to OUT (NULL: /dev/null),
 * its errors to /dev/null; its wall time in *wall. 0 if it exited with
 * status 0. */
static int bench_spawn(char *const argv[], const char *out, double *wall)
{
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, out ? out : "/dev/null", O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
    pid_t pid;
    double t0 = now();
    int rc = posix_spawn(&pid, argv[0], &fa, NULL, argv, environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0)
        return -1;
    int status;
    if (waitpid(pid, &status, 0) < 0)
        return -1;
    *wall = now() - t0;
    return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? 0 : -1;
}

/* Median wall time of the genetic algorithm of a small search with n threads:
 * the time horse search reports for its evaluations, without its start-up
 * and the stability run of its best candidate, which are serial. */
static int bench_search(const char *self, const char *gait, double speed, int population,
                        int threads, int runs, const char *dir, double *wall)
{
    char out[4200], sp[32], pop[16], thr[16];
    snprintf(out, sizeof out, "%s/search.ini", dir);
    snprintf(sp, sizeof sp, "%.6g", speed);
    snprintf(pop, sizeof pop, "%d", population);
    snprintf(thr, sizeof thr, "%d", threads);
    char *argv[] = { (char *)self, "search", "--speed", sp, "--base", (char *)gait,
                     "--out", out, "--population", pop, "--generations", "1",
                     "--eval-time", BENCH_SEARCH_EVAL_TIME, "--threads", thr, NULL };
    double w[64];
    for (int k = 0; k < runs; k++) {
        char ckpt[4300], log[4300], line[8192];
        snprintf(ckpt, sizeof ckpt, "%s.ckpt", out);
        snprintf(log, sizeof log, "%s.out", out);
        remove(out);
        remove(ckpt);
        double process;
        int rc = bench_spawn(argv, log, &process);
        /* The summary line: "... N evaluations in W s (R eval/s, threads T) -> ..." */
        const char *at = NULL;
        FILE *f = rc == 0 ? fopen(log, "r") : NULL;
        while (f && fgets(line, sizeof line, f))
            if ((at = strstr(line, " evaluations in ")) != NULL)
                break;
        if (!at || sscanf(at, " evaluations in %lf s", &w[k]) != 1)
            rc = -1;
        if (f)
            fclose(f);
        remove(out);
        remove(ckpt);
        remove(log);
        if (rc != 0) {
            fprintf(stderr, "horse bench: the timed search (%s search ... --threads %d) failed\n",
                    self, threads);
            return 1;
        }
    }
    *wall = median(w, runs);
    return 0;
}

static int bench_extra_measure(const char *gait, const horse_config *c, int runs, bench_extra *x)
{
    if (x->numerics) {
        horse_config fixed = *c, ref = *c;
        fixed.sim.integrator = INTEGRATOR_FIXED;
        fixed.sim.fixed_step = BENCH_FIXED_STEP;
        ref.sim.integrator = INTEGRATOR_RK_MERSON;
        ref.sim.accuracy = BENCH_REFERENCE;
        snprintf(x->default_name, sizeof x->default_name, "%s %g",
                 gait_metrics_integrator_name(c->sim.integrator),
                 c->sim.integrator == INTEGRATOR_FIXED ? c->sim.fixed_step : c->sim.accuracy);
        double w;
        if (bench_metrics_runs(c, runs, &x->m_default, &x->wall_default) ||
            bench_metrics_runs(&fixed, runs, &x->m_fixed, &x->wall_fixed) ||
            bench_metrics_runs(&ref, 1, &x->m_reference, &w))
            return 1;
        x->speedup = x->wall_fixed / x->wall_default;
    }
    if (x->search || x->figures) {
        char self[4096];
        ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
        if (n <= 0) {
            fprintf(stderr, "horse bench: cannot find its own binary (/proc/self/exe)\n");
            return 1;
        }
        self[n] = '\0';
        if (x->search) {
            long cores = sysconf(_SC_NPROCESSORS_ONLN);
            x->search_threads = cores > 1 ? (int)cores : 1;
            int pop = BENCH_SEARCH_POP_PER_CORE * x->search_threads;
            x->search_evals = pop < 4 ? 4 : pop;
            char dir[] = "/tmp/horse-bench-XXXXXX";
            if (!mkdtemp(dir)) {
                perror("horse bench: mkdtemp");
                return 1;
            }
            int r = runs < 3 ? runs : 3;
            int fail = bench_search(self, gait, c->gait.speed, x->search_evals, 1, r, dir,
                                    &x->search_wall_1) ||
                       bench_search(self, gait, c->gait.speed, x->search_evals,
                                    x->search_threads, r, dir, &x->search_wall_n);
            rmdir(dir);
            if (fail)
                return 1;
            x->search_speedup = x->search_wall_1 / x->search_wall_n;
        }
        if (x->figures) {
            /* The whole pipeline, every job redone, from this binary. */
            char *argv[] = { "/bin/bash", "experiments/scripts/figures.sh", "--force", NULL };
            if (setenv("HORSE", self, 1) != 0 || bench_spawn(argv, NULL, &x->figures_wall) != 0) {
                fprintf(stderr, "horse bench: HORSE=%s bash experiments/scripts/figures.sh --force "
                                "failed (run it to see why)\n", self);
                return 1;
            }
        }
    }
    return 0;
}

static void bench_metrics_line(FILE *f, const char *name, double wall, const gait_metrics *m,
                               const gait_metrics *ref)
{
    fprintf(f, "  %-16s %8.2f %10ld %10.6f %10.6f %10.6f %10.6f %10.2e\n", name, wall,
            m->result.realizations, m->stride_frequency, m->mean_speed, m->contact_time,
            m->apex_height, gait_metrics_max_rel_error(m, ref));
}

static void bench_extra_print(FILE *f, const bench_extra *x)
{
    fprintf(f, "build: %s\n", gait_metrics_build_info());
    if (x->numerics) {
        char fixed_name[64];
        snprintf(fixed_name, sizeof fixed_name, "fixed %g ms", 1e3 * BENCH_FIXED_STEP);
        fprintf(f, "\nadaptive against fixed step (20 cycles after 5 s, 2 ms samples; wall: median):\n");
        fprintf(f, "  %-16s %8s %10s %10s %10s %10s %10s %10s\n", "setting", "wall s", "evals",
                "freq Hz", "speed m/s", "contact s", "apex m", "max rel");
        bench_metrics_line(f, x->default_name, x->wall_default, &x->m_default, &x->m_reference);
        bench_metrics_line(f, fixed_name, x->wall_fixed, &x->m_fixed, &x->m_reference);
        bench_metrics_line(f, "merson 1e-9 (ref)", x->m_reference.wall_s, &x->m_reference,
                           &x->m_reference);
        fprintf(f, "%-26s %14.2f\n", "adaptive_vs_fixed_speedup", x->speedup);
    }
    if (x->search)
        fprintf(f, "%-26s %14.2f   (%d candidates x %s s: %.2f s of evaluations on 1 core, %.2f s on %d)\n",
                "search_parallel_speedup", x->search_speedup, x->search_evals,
                BENCH_SEARCH_EVAL_TIME, x->search_wall_1, x->search_wall_n, x->search_threads);
    if (x->figures)
        fprintf(f, "%-26s %14.1f\n", "figures_wall_s", x->figures_wall);
}

/* The four gait numbers both engines' results end with, then the closing brace. */
static void gait_numbers_json(FILE *f, double frequency, double speed, double contact, double apex)
{
    cli_json_number(f, frequency);
    fputs(", \"mean_speed_m_per_s\": ", f);
    cli_json_number(f, speed);
    fputs(", \"contact_time_s\": ", f);
    cli_json_number(f, contact);
    fputs(", \"apex_height_m\": ", f);
    cli_json_number(f, apex);
    fputc('}', f);
}

static void bench_metrics_json(FILE *f, const char *key, double wall, const gait_metrics *m)
{
    fprintf(f, ",\n   \"%s\": {\"wall_s\": ", key);
    cli_json_number(f, wall);
    fprintf(f, ", \"evals\": %ld, \"stride_frequency_hz\": ", m->result.realizations);
    gait_numbers_json(f, m->stride_frequency, m->mean_speed, m->contact_time, m->apex_height);
}

/* The fields of these measurements, each after a comma (null if not run). */
static void bench_extra_json(FILE *f, const bench_extra *x)
{
    fputs(",\n \"build\": ", f);
    cli_json_string(f, gait_metrics_build_info());
    fputs(",\n \"adaptive_vs_fixed_speedup\": ", f);
    cli_json_number(f, x->speedup);
    if (x->numerics) {
        fputs(",\n \"adaptive_vs_fixed\": {\"default\": ", f);
        cli_json_string(f, x->default_name);
        fprintf(f, ", \"fixed_step_s\": %g, \"reference_accuracy\": %g", BENCH_FIXED_STEP,
                BENCH_REFERENCE);
        bench_metrics_json(f, "default_run", x->wall_default, &x->m_default);
        bench_metrics_json(f, "fixed_run", x->wall_fixed, &x->m_fixed);
        bench_metrics_json(f, "reference_run", x->m_reference.wall_s, &x->m_reference);
        fputs(",\n   \"default_max_rel_error\": ", f);
        cli_json_number(f, gait_metrics_max_rel_error(&x->m_default, &x->m_reference));
        fputs(", \"fixed_max_rel_error\": ", f);
        cli_json_number(f, gait_metrics_max_rel_error(&x->m_fixed, &x->m_reference));
        fputc('}', f);
    }
    fputs(",\n \"search_parallel_speedup\": ", f);
    cli_json_number(f, x->search_speedup);
    if (x->search)
        fprintf(f, ", \"search_threads\": %d, \"search_candidates\": %d", x->search_threads,
                x->search_evals);
    fputs(",\n \"figures_wall_s\": ", f);
    cli_json_number(f, x->figures_wall);
}

/* ------------------------------------------------ MuJoCo against Simbody
 * mujoco_speed_ratio = wall(MuJoCo, fixed 0.4 ms RK4) / wall(Simbody, the
 * gait's own settings), the same gallop and simulated time, no output; and
 * the gait metrics of both engines beside each other (model/horse_mujoco.h,
 * docs/mujoco.md). NAN when the build has no MuJoCo. */

#define BENCH_MJ_TRANSIENT 2.0      /* s, strides starting before this are not measured */
#define BENCH_MJ_INTERVAL 0.002     /* s, samples for the metrics (a multiple of 0.4 ms) */

typedef struct bench_mj_metrics {
    int strides;                    /* measured strides (starting after the transient) */
    int clean;                      /* clean gallop strides among them */
    double stride_frequency, mean_speed, contact_time, apex_height; /* Hz, m/s, s, m */
    int status;
} bench_mj_metrics;

typedef struct bench_mj {
    int available;                  /* 1: built with MuJoCo */
    double wall_simbody, wall_mujoco, ratio, wall_located;
    double window;                  /* s, the located run's event window */
    long evals_mujoco;
    /* MuJoCo also with every change located (horse_mj_locate_events), to
     * tell the step-boundary scheme's effect from the engine's. */
    bench_mj_metrics simbody, mujoco, located;
} bench_mj;

/* The metrics of horse check's strides (experiments/lib/strides.h), averaged
 * over the strides that start after the transient. */
static void bench_mj_summarise(const stride_log *log, int status, bench_mj_metrics *m)
{
    double time = 0, length = 0, contact = 0, apex = 0;
    int n = 0;
    memset(m, 0, sizeof *m);
    for (int k = 0; k < log->count; k++) {
        const stride_record *r = &log->strides[k];
        if (r->t_start < BENCH_MJ_TRANSIENT)
            continue;
        n++;
        m->clean += r->clean != 0;
        time += r->duration;
        length += r->length;
        apex += r->apex_height;
        for (int i = 0; i < LIMB_COUNT; i++)
            contact += r->contact_time[i] / LIMB_COUNT;
    }
    m->strides = n;
    m->status = status;
    m->stride_frequency = n ? n / time : NAN;
    m->mean_speed = n ? length / time : NAN;
    m->contact_time = n ? contact / n : NAN;
    m->apex_height = n ? apex / n : NAN;
}

#ifdef HORSE_WITH_MUJOCO
static int bench_mj_measure(const horse_config *c, double t_end, int runs, double wall_simbody, bench_mj *x)
{
    char err[512];
    horse_config cs = *c, cm = *c;
    cs.sim.output_interval = cm.sim.output_interval = BENCH_MJ_INTERVAL;
    cm.sim.fixed_step = 0.4e-3;    /* the paper's step, whatever the gait file says */
    horse_sim *s = horse_sim_create(&cs, err, sizeof err);
    horse_mj *m = s ? horse_mj_create(&cm, err, sizeof err) : NULL;
    stride_log *log = malloc(sizeof *log);
    if (!s || !m || !log) {
        fprintf(stderr, "horse bench: MuJoCo comparison: %s\n", log ? err : "out of memory");
        horse_sim_destroy(s);
        horse_mj_destroy(m);
        free(log);
        return 1;
    }
    /* Timing: no output, median over the runs. */
    double w[64];
    horse_result r;
    for (int k = 0; k < runs; k++) {
        double t0 = now();
        horse_mj_run(m, t_end, NULL, NULL, NULL, &r);
        w[k] = now() - t0;
    }
    x->wall_mujoco = median(w, runs);
    x->evals_mujoco = r.realizations;
    x->wall_simbody = wall_simbody;
    x->ratio = x->wall_mujoco / x->wall_simbody;
    /* Metrics: one sampled run of each engine. */
    horse_mass_report mass;
    horse_sim_mass_report(s, &mass);
    stride_log_init(log, mass.total_mass * c->body.gravity);
    horse_sim_run(s, t_end, stride_log_sample, stride_log_event, log, &r);
    bench_mj_summarise(log, r.status, &x->simbody);
    stride_log_init(log, mass.total_mass * c->body.gravity);
    horse_mj_run(m, t_end, stride_log_sample, stride_log_event, log, &r);
    bench_mj_summarise(log, r.status, &x->mujoco);
    stride_log_init(log, mass.total_mass * c->body.gravity);
    /* To the window Simbody locates its own events to: the same work. */
    x->window = horse_event_window_s(c);
    horse_mj_locate_events(m, x->window);
    double t0 = now();
    horse_mj_run(m, t_end, NULL, NULL, NULL, &r);
    x->wall_located = now() - t0;
    horse_mj_run(m, t_end, stride_log_sample, stride_log_event, log, &r);
    bench_mj_summarise(log, r.status, &x->located);
    horse_sim_destroy(s);
    horse_mj_destroy(m);
    free(log);
    x->available = 1;
    return 0;
}
#else
static int bench_mj_measure(const horse_config *c, double t_end, int runs, double wall_simbody, bench_mj *x)
{
    (void)c, (void)t_end, (void)runs, (void)wall_simbody;
    memset(x, 0, sizeof *x);
    x->wall_simbody = x->wall_mujoco = x->ratio = NAN;
    return 0;
}
#endif

static void bench_mj_line(FILE *f, const char *name, double wall, const bench_mj_metrics *m)
{
    fprintf(f, "  %-24s %8.3f %4d/%-4d %10.6f %10.6f %10.6f %10.6f %s\n", name, wall, m->clean, m->strides,
            m->stride_frequency, m->mean_speed, m->contact_time, m->apex_height, horse_status_name(m->status));
}

static void bench_mj_print(FILE *f, const bench_mj *x)
{
    if (!x->available) {
        fprintf(f, "%-26s %14s   (built without MuJoCo: -DHORSE_WITH_MUJOCO=ON)\n", "mujoco_speed_ratio", "n/a");
        return;
    }
    fprintf(f, "\nMuJoCo (RK4, fixed 0.4 ms, changes at step boundaries; 'located': every change\n"
               "located to %.0e s, Simbody's own event window) against Simbody (the gait's settings),\n"
               "the same gallop and time; wall: no output (median), metrics: strides (hind1\n"
               "touchdown to the next) starting after %.0f s:\n",
            x->window, BENCH_MJ_TRANSIENT);
    fprintf(f, "  %-24s %8s %9s %10s %10s %10s %10s\n", "engine", "wall s", "clean/all", "freq Hz",
            "speed m/s", "contact s", "apex m");
    bench_mj_line(f, "simbody", x->wall_simbody, &x->simbody);
    bench_mj_line(f, "mujoco rk4 0.4 ms", x->wall_mujoco, &x->mujoco);
    bench_mj_line(f, "mujoco 0.4 ms, located", x->wall_located, &x->located);
    fprintf(f, "%-26s %14.2f   (wall MuJoCo 0.4 ms / wall Simbody; MuJoCo %ld evaluations)\n",
            "mujoco_speed_ratio", x->ratio, x->evals_mujoco);
}

static void bench_mj_json_metrics(FILE *f, const char *key, double wall, const bench_mj_metrics *m)
{
    fprintf(f, ", \"%s\": {\"wall_s\": ", key);
    cli_json_number(f, wall);
    fprintf(f, ", \"strides\": %d, \"clean\": %d, \"status\": \"%s\", \"stride_frequency_hz\": ",
            m->strides, m->clean, horse_status_name(m->status));
    gait_numbers_json(f, m->stride_frequency, m->mean_speed, m->contact_time, m->apex_height);
}

/* The fields of this comparison, after a comma (the ratio null without MuJoCo). */
static void bench_mj_json(FILE *f, const bench_mj *x)
{
    fputs(",\n \"mujoco_speed_ratio\": ", f);
    cli_json_number(f, x->ratio);
    if (!x->available)
        return;
    fputs(",\n \"mujoco\": {\"fixed_step_s\": 0.0004, \"located_window_s\": ", f);
    cli_json_number(f, x->window);
    bench_mj_json_metrics(f, "simbody_run", x->wall_simbody, &x->simbody);
    bench_mj_json_metrics(f, "mujoco_run", x->wall_mujoco, &x->mujoco);
    bench_mj_json_metrics(f, "mujoco_located_run", x->wall_located, &x->located);
    fputc('}', f);
}

int cmd_bench(int argc, char **argv)
{
    bench_args a = { .gait = "experiments/gaits/gallop-5.2.ini", .strides = 20, .runs = 5 };
    int n_gaits;
    int rc = opt_parse(&bench_command, &a, argc, argv, &n_gaits);
    if (rc || a.help) {
        if (a.help && !rc)
            usage_bench(stdout);
        return rc;
    }
    const char *gait = a.gait, *json = a.json;
    int strides = a.strides, runs = a.runs;
    bench_extra extra;
    bench_extra_init(&extra);
    extra.numerics = a.numerics || a.all;
    extra.search = a.search || a.all;
    extra.figures = a.figures;
    horse_config c;
    char err[512];
    if (gait_file_read(gait, &c, err, sizeof err) != GAIT_OK) {
        fprintf(stderr, "horse bench: %s\n", err);
        return HORSE_EXIT_BAD_INPUT;
    }
    if (json && out_file_check(NULL, json, err, sizeof err) != 0) {
        fprintf(stderr, "horse bench: --json-out %s\n", err);
        return HORSE_EXIT_BAD_INPUT;
    }
    horse_sim *h = horse_sim_create(&c, err, sizeof err);
    if (!h) {
        fprintf(stderr, "horse bench: %s\n", err);
        return HORSE_EXIT_BAD_INPUT;
    }
    double t_end = strides * (c.control.delay_fore1_to_hind1 + c.control.delay_hind1_to_fore1);
    bench_row bare, sampled;
    int fail = bench_setting(h, t_end, runs, 0, &bare) || bench_setting(h, t_end, runs, 1, &sampled);
    horse_sim_destroy(h);
    if (fail)
        return HORSE_EXIT_FAILURE;

    char cpu[256];
    machine(cpu, sizeof cpu);
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    printf("machine: %s, %ld cores; one core used\n", cpu, cores);
    printf("gait: %s, %d strides = %.2f s simulated, %d runs, medians\n", gait, strides, t_end, runs);
    printf("integrator: %d (0 = Runge-Kutta-Merson), accuracy %g\n", c.sim.integrator, c.sim.accuracy);
    if (bare.status != HORSE_COMPLETED)
        printf("note: the run %s at %.2f s; figures are for the time reached\n",
               horse_status_name(bare.status), bare.t_end);
    printf("%-26s %14s %14s\n", "", "no output", "1 kHz samples");
    printf("%-26s %14.2f %14.2f\n", "realtime_factor", bare.realtime, sampled.realtime);
    printf("%-26s %14.0f %14.0f\n", "evals_per_sim_second", bare.evals_per_sim_s, sampled.evals_per_sim_s);
    printf("%-26s %14.2f %14.2f\n", "us_per_eval", bare.us_per_eval, sampled.us_per_eval);
    fflush(stdout);
    if (bench_extra_measure(gait, &c, runs, &extra) != 0)
        return HORSE_EXIT_FAILURE;
    bench_extra_print(stdout, &extra);
    bench_mj mj;
    if (bench_mj_measure(&c, t_end, runs, bare.t_end / bare.realtime, &mj) != 0)
        return HORSE_EXIT_FAILURE;
    bench_mj_print(stdout, &mj);

    if (json) {
        out_file o;
        if (out_file_open(&o, NULL, json, err, sizeof err) != 0) {
            fprintf(stderr, "horse bench: %s\n", err);
            return HORSE_EXIT_FAILURE;
        }
        FILE *f = o.f;
        fprintf(f,
                "{\"machine\": \"%s\", \"cores\": %ld, \"gait\": \"%s\", \"strides\": %d,\n"
                " \"simulated_s\": %.4f, \"status\": \"%s\", \"runs\": %d,\n"
                " \"realtime_factor\": %.3f, \"evals_per_sim_second\": %.1f, \"us_per_eval\": %.3f,\n"
                " \"evals_per_sim_second_sampled\": %.1f,\n"
                " \"sampled_1khz\": {\"realtime_factor\": %.3f, \"evals_per_sim_second\": %.1f, "
                "\"us_per_eval\": %.3f}",
                cpu, cores, gait, strides, bare.t_end, horse_status_name(bare.status), runs,
                bare.realtime, bare.evals_per_sim_s, bare.us_per_eval, sampled.evals_per_sim_s,
                sampled.realtime, sampled.evals_per_sim_s, sampled.us_per_eval);
        bench_extra_json(f, &extra);
        bench_mj_json(f, &mj);
        fputs("}\n", f);
        if (out_file_commit(&o, err, sizeof err) != 0) {
            fprintf(stderr, "horse bench: %s\n", err);
            return HORSE_EXIT_FAILURE;
        }
    }
    return HORSE_EXIT_OK;
}
