/* `horse bench`: how fast one gallop runs on this machine. Timings live
 * here, never in tests. */
#define _POSIX_C_SOURCE 200809L

#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "commands.h"
#include "gait_file.h"
#include "horse.h"

void usage_bench(FILE *f)
{
    fprintf(f,
            "usage: horse bench [GAIT.ini] [--strides N] [--runs R] [--json-out FILE]\n"
            "\n"
            "Time N strides (default 20, at 0.447 s a stride) of the gait (default\n"
            "experiments/gaits/gallop-5.2.ini) R times (default 5) on one core, with\n"
            "no output and with 1 kHz samples, and print the medians: realtime factor\n"
            "(simulated s per wall s), derivative evaluations per simulated second and\n"
            "the wall time of one evaluation. --json-out also writes them as JSON\n"
            "(temporary file, then rename). A run that falls is timed up to the fall\n"
            "and reported as such.\n");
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

int cmd_bench(int argc, char **argv)
{
    const char *gait = "experiments/gaits/gallop-5.2.ini", *json = NULL;
    int strides = 20, runs = 5;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "-h") || !strcmp(argv[i], "--help")) {
            usage_bench(stdout);
            return HORSE_EXIT_OK;
        } else if (!strcmp(argv[i], "--strides") && i + 1 < argc) {
            strides = atoi(argv[++i]);
        } else if (!strcmp(argv[i], "--runs") && i + 1 < argc) {
            runs = atoi(argv[++i]);
        } else if (!strcmp(argv[i], "--json-out") && i + 1 < argc) {
            json = argv[++i];
        } else if (argv[i][0] == '-') {
            fprintf(stderr, "horse bench: unknown option '%s'\n\n", argv[i]);
            usage_bench(stderr);
            return HORSE_EXIT_BAD_INPUT;
        } else {
            gait = argv[i];
        }
    }
    if (strides < 1 || strides > 1000 || runs < 1 || runs > 64) {
        fprintf(stderr, "horse bench: --strides must be 1..1000 and --runs 1..64\n");
        return HORSE_EXIT_BAD_INPUT;
    }
    horse_config c;
    char err[512];
    if (gait_file_read(gait, &c, err, sizeof err) != GAIT_OK) {
        fprintf(stderr, "horse bench: %s\n", err);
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

    if (json) {
        char tmp[4096];
        snprintf(tmp, sizeof tmp, "%s.tmp.%ld", json, (long)getpid());
        FILE *f = fopen(tmp, "w");
        if (!f) {
            perror(tmp);
            return HORSE_EXIT_FAILURE;
        }
        fprintf(f,
                "{\"machine\": \"%s\", \"cores\": %ld, \"gait\": \"%s\", \"strides\": %d,\n"
                " \"simulated_s\": %.4f, \"status\": \"%s\", \"runs\": %d,\n"
                " \"realtime_factor\": %.3f, \"evals_per_sim_second\": %.1f, \"us_per_eval\": %.3f,\n"
                " \"sampled_1khz\": {\"realtime_factor\": %.3f, \"evals_per_sim_second\": %.1f, "
                "\"us_per_eval\": %.3f}}\n",
                cpu, cores, gait, strides, bare.t_end, horse_status_name(bare.status), runs,
                bare.realtime, bare.evals_per_sim_s, bare.us_per_eval, sampled.realtime,
                sampled.evals_per_sim_s, sampled.us_per_eval);
        if (fclose(f) != 0 || rename(tmp, json) != 0) {
            perror(json);
            remove(tmp);
            return HORSE_EXIT_FAILURE;
        }
    }
    return HORSE_EXIT_OK;
}
