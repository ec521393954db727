/* `horse precision`: a work-precision study of the integrators on one or
 * more gaits. Each setting (integrator and accuracy, or a fixed step) runs
 * the gait as `horse check` does; its gait metrics and its trajectory are
 * compared with a tightly converged reference run, and its cost counted. */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <signal.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "gait_metrics.h"
#include "interrupt.h"
#include "options.h"
#include "out_file.h"

#define MAX_GAITS 16
#define MAX_LIST 16
#define MAX_SETTINGS 96
#define TRANSIENT 5.0           /* s, as horse check */
#define CYCLES 20
#define GOAL 1e-3               /* relative error of the gait metrics the default must stay within */

static const double probe_times[2] = { 1.0, 10.0 };    /* s, trajectory comparisons */

static void precision_synopsis(FILE *f)
{
    fprintf(f,
            "usage: horse precision GAIT.ini... [--out DIR] [--accuracies A,A,...]\n"
            "                       [--steps S,S,...] [--integrators NAME,...]\n"
            "                       [--reference A] [--wall] [--set section.key=value]...\n"
            "\n"
            "Work-precision study. Every gait runs with each error-controlled integrator\n"
            "(merson, rk3, feldberg, cpodes) at each accuracy, and with Merson at each\n"
            "fixed step, and once more as the reference: Merson at accuracy A (1e-9);\n"
            "Merson at 10 A checks that the reference has converged. Each run is cut\n"
            "into the cycles `horse check` tests (the %d that start after %g s) and\n"
            "measured:\n"
            "  gait metrics: stride frequency, mean speed, mean contact time of a foot,\n"
            "  mean apex height of the centre of mass; relative error of each against\n"
            "  the reference and the largest of the four;\n"
            "  trajectory: centre of mass x, z and body pitch at t = 1 s and 10 s, error\n"
            "  against the reference;\n"
            "  cost: derivative evaluations, integrator steps (and wall time).\n"
            "Then the cheapest setting (fewest evaluations) whose gait metrics stay\n"
            "within 0.1 %% of the reference, per gait and over all the gaits given.\n"
            "\n",
            CYCLES, TRANSIENT);
}

static void precision_epilog(FILE *f)
{
    fprintf(f,
            "\n"
            "Columns: gait, role (reference, convergence: Merson at 10 A, study),\n"
            "integrator, accuracy, fixed_step_s, status, cycles, clean_cycles, evals,\n"
            "steps, wall_s, stride_frequency_hz, mean_speed_m_per_s, contact_time_s,\n"
            "apex_height_m, energy_residual, then the relative errors rel_err_frequency,\n"
            "rel_err_speed, rel_err_contact, rel_err_apex, max_rel_err (nan when a run did\n"
            "not give %d cycles), and err_x_1s_m, err_z_1s_m, err_pitch_1s_rad,\n"
            "err_x_10s_m, err_z_10s_m, err_pitch_10s_rad (absolute values).\n"
            "\n"
            "exit status: 0 done, 2 bad input, 1 the reference failed or fell or an I/O\n"
            "error, 130 interrupted. A study setting that fails or falls is a row\n"
            "(status), not an error.\n",
            CYCLES);
}

typedef struct setting {
    const char *role;           /* reference, convergence, study */
    int integrator;
    double accuracy;            /* error-controlled only */
    double step;                /* s, fixed only */
} setting;

typedef struct prec_args {
    const char *gaits[MAX_GAITS];
    int n_gaits;
    const char *out;
    const char *sets[CLI_MAX_SETS];
    int n_sets;
    const char *acc_text, *steps_text, *int_text;   /* the lists as given; NULL: default */
    double acc[MAX_LIST], steps[MAX_LIST];
    int n_acc, n_steps;
    int integrators[MAX_LIST], n_int;
    double reference;
    int wall, help;
} prec_args;

#define ARG(field) offsetof(prec_args, field)

static const opt precision_opts[] = {
    { "--out", OPT_STRING, ARG(out), 0, 0, 0, "DIR", "a directory", NULL,
      "one CSV a gait, DIR/STEM.csv (default\n"
      "figures/out/data/precision); temporary file, renamed" },
    { "--accuracies", OPT_STRING, ARG(acc_text), 0, 0, 0, "LIST", "a list", NULL,
      "of the error-controlled runs (default\n"
      "1e-2,1e-3,1e-4,1e-5,1e-6)" },
    { "--steps", OPT_STRING, ARG(steps_text), 0, 0, 0, "LIST", "a list", NULL,
      "fixed steps, s (default 1e-3,7e-4,4e-4,2e-4,1e-4; the\n"
      "paper used 4e-4); 'none' for no fixed-step runs" },
    { "--integrators", OPT_STRING, ARG(int_text), 0, 0, 0, "LIST", "a list", NULL,
      "error-controlled integrators (default\n"
      "merson,rk3,feldberg,cpodes); 'none' for none" },
    { "--reference", OPT_NUMBER, ARG(reference), 1e-12, 1e-4, 0, "A", "an accuracy", NULL,
      "accuracy of the Merson reference (default 1e-9)" },
    { "--wall", OPT_FLAG, ARG(wall), 0, 0, 0, NULL, NULL, NULL,
      "also write the wall time of each run (column wall_s;\n"
      "without it the column is nan and the CSV is\n"
      "deterministic; the printed table always shows it)" },
    { "--set", OPT_SET, 0, 0, 0, 0, "S.K=V", NULL, NULL,
      "override one gait-file key (repeatable)" },
    { "--help", OPT_HELP, ARG(help), 0, 0, 0, NULL, NULL, NULL, "this text" },
};

static const opt_command precision_command = {
    "precision",
    NULL, NULL,
    precision_synopsis, precision_epilog,
    precision_opts, sizeof precision_opts / sizeof precision_opts[0],
    ARG(gaits), MAX_GAITS, "gait file", ARG(sets), ARG(n_sets), 0,
};

void usage_precision(FILE *f)
{
    opt_usage(&precision_command, f);
}

/* "1e-3,1e-4" into v (each in [min, max]); "none" is the empty list. */
static int number_list(const char *s, double min, double max, double *v, int *n)
{
    char buf[512];
    if (strlen(s) >= sizeof buf)
        return 0;
    strcpy(buf, s);
    *n = 0;
    if (strcmp(buf, "none") == 0)
        return 1;
    for (char *save = NULL, *tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
        if (*n == MAX_LIST || !cli_number(tok, min, max, &v[*n]) || v[*n] <= 0)
            return 0;
        (*n)++;
    }
    return *n > 0;
}

static int integrator_list(const char *s, int *v, int *n)
{
    static const struct { const char *name; int id; } known[] = {
        { "merson", INTEGRATOR_RK_MERSON }, { "rk3", INTEGRATOR_RK3 },
        { "feldberg", INTEGRATOR_RK_FELDBERG }, { "cpodes", INTEGRATOR_CPODES },
    };
    char buf[256];
    if (strlen(s) >= sizeof buf)
        return 0;
    strcpy(buf, s);
    *n = 0;
    if (strcmp(buf, "none") == 0)
        return 1;
    for (char *save = NULL, *tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
        int found = -1;
        for (size_t k = 0; k < sizeof known / sizeof known[0]; k++)
            if (strcmp(tok, known[k].name) == 0)
                found = known[k].id;
        if (found < 0 || *n == MAX_LIST)
            return 0;
        v[(*n)++] = found;
    }
    return *n > 0;
}

static int parse_args(int argc, char **argv, prec_args *a)
{
    memset(a, 0, sizeof *a);
    a->out = "figures/out/data/precision";
    a->reference = 1e-9;
    number_list("1e-2,1e-3,1e-4,1e-5,1e-6", 0, 1, a->acc, &a->n_acc);
    number_list("1e-3,7e-4,4e-4,2e-4,1e-4", 0, 1, a->steps, &a->n_steps);
    integrator_list("merson,rk3,feldberg,cpodes", a->integrators, &a->n_int);
    int rc = opt_parse(&precision_command, a, argc, argv, &a->n_gaits);
    if (rc)
        return rc;
    const opt_command *c = &precision_command;
    if (a->acc_text && !number_list(a->acc_text, 1e-12, 0.5, a->acc, &a->n_acc))
        return opt_bad_usage(c, "--accuracies: '%s' is not 'none' or a comma-separated list "
                             "of at most 16 numbers in [1e-12, 0.5]", a->acc_text);
    if (a->steps_text && !number_list(a->steps_text, 1e-6, 5e-3, a->steps, &a->n_steps))
        return opt_bad_usage(c, "--steps: '%s' is not 'none' or a comma-separated list of at "
                             "most 16 steps in [1e-6, 5e-3] s", a->steps_text);
    if (a->int_text && !integrator_list(a->int_text, a->integrators, &a->n_int))
        return opt_bad_usage(c, "--integrators: '%s' is not 'none' or a comma-separated list "
                             "of merson, rk3, feldberg, cpodes", a->int_text);
    if (a->help)
        return HORSE_EXIT_OK;
    if (a->n_gaits == 0)
        return opt_bad_usage(c, "%s", "no gait file given");
    if (a->n_int * a->n_acc + a->n_steps == 0)
        return opt_bad_usage(c, "%s", "nothing to study: no integrator-accuracy pair and no fixed step");
    return HORSE_EXIT_OK;
}

static int make_settings(const prec_args *a, setting *s)
{
    int n = 0;
    s[n++] = (setting){ "reference", INTEGRATOR_RK_MERSON, a->reference, 0 };
    s[n++] = (setting){ "convergence", INTEGRATOR_RK_MERSON, 10 * a->reference, 0 };
    for (int i = 0; i < a->n_int; i++)
        for (int k = 0; k < a->n_acc; k++)
            s[n++] = (setting){ "study", a->integrators[i], a->acc[k], 0 };
    for (int k = 0; k < a->n_steps; k++)
        s[n++] = (setting){ "study", INTEGRATOR_FIXED, 0, a->steps[k] };
    return n;
}

static const char *setting_label(const setting *s, char *buf, size_t n)
{
    if (s->integrator == INTEGRATOR_FIXED)
        snprintf(buf, n, "fixed %.2g ms", 1e3 * s->step);
    else
        snprintf(buf, n, "%s %.0e", gait_metrics_integrator_name(s->integrator), s->accuracy);
    return buf;
}

static const char *status_text(const gait_metrics *m)
{
    if (m->result.status == HORSE_FAILED)
        return "failed";
    if (m->result.status == HORSE_FELL)
        return "fell";
    if (m->cycles < CYCLES)
        return "short";
    if (m->clean < m->cycles)
        return "unclean";
    return "ok";
}

/* One error: |a - b|, or |a - b| / |b| when relative. */
static double err(double a, double b, int relative)
{
    return relative ? fabs(a - b) / fabs(b) : fabs(a - b);
}

static void write_header(FILE *f, int argc, char **argv, const prec_args *a, const char *gait,
                         const gait_metrics *ref, const gait_metrics *conv)
{
    char text[2048];
    snprintf(text, sizeof text,
             "work-precision study of %s (horse precision --help defines every column)\n"
             "build: %s\n"
             "metrics over the %d cycles starting after %g s; samples every %g ms\n"
             "reference: merson at accuracy %g; merson at %g differs from it by %.2e\n"
             "(largest relative gait-metric difference) and %.2e m in centre-of-mass x at 10 s\n"
             "wall_s: %s",
             gait, gait_metrics_build_info(), CYCLES, TRANSIENT, 1e3 * GAIT_METRICS_INTERVAL,
             a->reference, 10 * a->reference, gait_metrics_max_rel_error(conv, ref),
             fabs(conv->probe_x[1] - ref->probe_x[1]),
             a->wall ? "measured on this machine (not deterministic)" : "not measured (--wall)");
    out_provenance(f, argc, argv, text);
    fprintf(f, "gait,role,integrator,accuracy,fixed_step_s,status,cycles,clean_cycles,evals,"
               "steps,wall_s,stride_frequency_hz,mean_speed_m_per_s,contact_time_s,"
               "apex_height_m,energy_residual,rel_err_frequency,rel_err_speed,"
               "rel_err_contact,rel_err_apex,max_rel_err,err_x_1s_m,err_z_1s_m,"
               "err_pitch_1s_rad,err_x_10s_m,err_z_10s_m,err_pitch_10s_rad\n");
}

static void write_row(FILE *f, const char *stem, const setting *s, const gait_metrics *m,
                      const gait_metrics *ref, int wall)
{
    fprintf(f, "%s,%s,%s,", stem, s->role, gait_metrics_integrator_name(s->integrator));
    if (s->integrator == INTEGRATOR_FIXED)
        fprintf(f, "nan,%.6g,", s->step);
    else
        fprintf(f, "%.6g,nan,", s->accuracy);
    fprintf(f, "%s,%d,%d,%ld,%ld,%.4f,%.10g,%.10g,%.10g,%.10g,%.4e", status_text(m), m->cycles,
            m->clean, m->result.realizations, m->result.steps, wall ? m->wall_s : NAN,
            m->stride_frequency, m->mean_speed, m->contact_time, m->apex_height,
            m->energy_residual);
    fprintf(f, ",%.4e,%.4e,%.4e,%.4e,%.4e", err(m->stride_frequency, ref->stride_frequency, 1),
            err(m->mean_speed, ref->mean_speed, 1), err(m->contact_time, ref->contact_time, 1),
            err(m->apex_height, ref->apex_height, 1), gait_metrics_max_rel_error(m, ref));
    for (int p = 0; p < 2; p++)
        fprintf(f, ",%.4e,%.4e,%.4e", err(m->probe_x[p], ref->probe_x[p], 0),
                err(m->probe_z[p], ref->probe_z[p], 0),
                err(m->probe_pitch[p], ref->probe_pitch[p], 0));
    fputc('\n', f);
}

static void print_row(const setting *s, const gait_metrics *m, const gait_metrics *ref)
{
    char label[64];
    printf("  %-16s %-8s %10ld %8.2f %10.2e %10.2e %10.2e %10.2e %10.2e\n",
           setting_label(s, label, sizeof label), status_text(m), m->result.realizations,
           m->wall_s, gait_metrics_max_rel_error(m, ref),
           err(m->probe_x[0], ref->probe_x[0], 0), err(m->probe_z[0], ref->probe_z[0], 0),
           err(m->probe_x[1], ref->probe_x[1], 0), err(m->probe_pitch[1], ref->probe_pitch[1], 0));
    fflush(stdout);
}

/* Within the goal on this gait: every cycle measured and clean, and the
 * four metrics within GOAL of the reference. */
static int within_goal(const gait_metrics *m, const gait_metrics *ref)
{
    double e = gait_metrics_max_rel_error(m, ref);
    return gait_metrics_complete(m, CYCLES) && e <= GOAL;
}

int cmd_precision(int argc, char **argv)
{
    prec_args a;
    int rc = parse_args(argc, argv, &a);
    if (rc != HORSE_EXIT_OK)
        return rc;
    if (a.help) {
        usage_precision(stdout);
        return HORSE_EXIT_OK;
    }
    /* Every gait loads before any run, so a bad file fails at once. */
    static horse_config cfg[MAX_GAITS];
    for (int g = 0; g < a.n_gaits; g++)
        if (cli_load_config("precision", a.gaits[g], a.sets, a.n_sets, GAIT_METRICS_INTERVAL,
                            &cfg[g]))
            return HORSE_EXIT_BAD_INPUT;
    interrupt_install();

    static setting set[MAX_SETTINGS];
    int n_set = make_settings(&a, set);
    static gait_metrics m[MAX_GAITS][MAX_SETTINGS];
    int ok_all[MAX_SETTINGS];
    long evals_all[MAX_SETTINGS];
    for (int k = 0; k < n_set; k++) {
        ok_all[k] = 1;
        evals_all[k] = 0;
    }

    char err_msg[1024];
    for (int g = 0; g < a.n_gaits; g++) {
        char stem[256], name[300];
        cli_gait_stem(a.gaits[g], stem, sizeof stem);
        printf("%s:\n  %-16s %-8s %10s %8s %10s %10s %10s %10s %10s\n", a.gaits[g], "setting",
               "status", "evals", "wall s", "max rel", "x(1 s) m", "z(1 s) m", "x(10 s) m",
               "pitch(10s)");
        for (int k = 0; k < n_set; k++) {
            horse_config c = cfg[g];
            c.sim.integrator = set[k].integrator;
            if (set[k].integrator == INTEGRATOR_FIXED)
                c.sim.fixed_step = set[k].step;
            else
                c.sim.accuracy = set[k].accuracy;
            rc = gait_metrics_run(&c, TRANSIENT, CYCLES, probe_times, 2, &m[g][k], err_msg,
                                  sizeof err_msg);
            if (rc >= 128) {
                fprintf(stderr, "horse precision: interrupted (%s)\n",
                        interrupt_signal() == SIGINT ? "SIGINT" : "SIGTERM");
                return rc;
            }
            int failed = rc != 0 && m[g][k].result.status != HORSE_FAILED;
            if (failed || (k == 0 && !gait_metrics_complete(&m[g][0], CYCLES))) {
                fprintf(stderr, "horse precision: %s: the %s run %s: %s\n", a.gaits[g],
                        set[k].role, rc ? "failed" : status_text(&m[g][0]),
                        rc ? err_msg : "the reference needs every cycle, clean");
                return HORSE_EXIT_FAILURE;
            }
            print_row(&set[k], &m[g][k], &m[g][0]);
            if (k >= 2) {
                ok_all[k] = ok_all[k] && within_goal(&m[g][k], &m[g][0]);
                evals_all[k] += m[g][k].result.realizations;
            }
        }

        /* The cheapest study setting within the goal on this gait. */
        int best = -1;
        for (int k = 2; k < n_set; k++)
            if (within_goal(&m[g][k], &m[g][0]) &&
                (best < 0 || m[g][k].result.realizations < m[g][best].result.realizations))
                best = k;
        char label[64];
        if (best >= 0)
            printf("  cheapest within %.1f %% of the reference: %s (%ld evaluations)\n",
                   100 * GOAL, setting_label(&set[best], label, sizeof label),
                   m[g][best].result.realizations);
        else
            printf("  no setting stays within %.1f %% of the reference\n", 100 * GOAL);

        out_file o;
        snprintf(name, sizeof name, "%s.csv", stem);
        if (out_file_open(&o, a.out, name, err_msg, sizeof err_msg) != 0) {
            fprintf(stderr, "horse precision: %s\n", err_msg);
            return HORSE_EXIT_FAILURE;
        }
        write_header(o.f, argc, argv, &a, a.gaits[g], &m[g][0], &m[g][1]);
        for (int k = 0; k < n_set; k++)
            write_row(o.f, stem, &set[k], &m[g][k], &m[g][0], a.wall);
        if (out_file_commit(&o, err_msg, sizeof err_msg) != 0) {
            fprintf(stderr, "horse precision: %s\n", err_msg);
            return HORSE_EXIT_FAILURE;
        }
        printf("  wrote %s\n", o.path);
    }

    if (a.n_gaits > 1) {
        int best = -1;
        for (int k = 2; k < n_set; k++)
            if (ok_all[k] && (best < 0 || evals_all[k] < evals_all[best]))
                best = k;
        char label[64];
        if (best >= 0)
            printf("over all %d gaits, cheapest within %.1f %%: %s (%ld evaluations in all)\n",
                   a.n_gaits, 100 * GOAL, setting_label(&set[best], label, sizeof label),
                   evals_all[best]);
        else
            printf("over all %d gaits, no setting stays within %.1f %%\n", a.n_gaits,
                   100 * GOAL);
    }
    return HORSE_EXIT_OK;
}
