/* `horse simulate`: one run of one gait file. */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <stddef.h>
#include <math.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli.h"
#include "interrupt.h"
#include "commands.h"
#include "gait_file.h"
#include "horse.h"
#include "options.h"
#include "out_file.h"
#include "run_csv.h"


/* ------------------------------------------------------------ options */

typedef struct sim_args {
    const char *gait;
    const char *out;
    const char *accuracy;
    const char *integrator;
    const char *sets[CLI_MAX_SETS];
    int n_sets;
    double t_end;
    double rate;               /* Hz, 0: not given (config's output_interval) */
    int json, quiet, help;
} sim_args;

#define ARG(field) offsetof(sim_args, field)

static const opt sim_opts[] = {
    { "--time", OPT_NUMBER, ARG(t_end), 0, 1e6, 1, "S", "a time", "s",
      "simulated time, s (default 10)" },
    { "--out", OPT_STRING, ARG(out), 0, 0, 0, "RUN.csv", "a file name", NULL,
      "write one row per sample (columns below); - is standard\n"
      "output (the summary then goes to standard error)" },
    { "--accuracy", OPT_STRING, ARG(accuracy), 0, 0, 0, "A", NULL, NULL,
      "relative integrator accuracy (sets sim.accuracy)" },
    { "--integrator", OPT_STRING, ARG(integrator), 0, 0, 0, "NAME", NULL, NULL,
      "merson|rk3|feldberg|cpodes|fixed (sets sim.integrator)" },
    { "--rate", OPT_NUMBER, ARG(rate), 0, 1e6, 1, "HZ", "a rate", "Hz",
      "samples per second (default 1000; sets sim.output_interval)" },
    { "--set", OPT_SET, 0, 0, 0, 0, "S.K=V", NULL, NULL,
      "override one gait-file key; repeatable, applied in order\n"
      "after the file; --accuracy, --integrator, --rate after them\n"
      "(`horse params` lists the keys)" },
    { "--json", OPT_FLAG, ARG(json), 0, 0, 0, NULL, NULL, NULL,
      "print the summary as one JSON object" },
    { "--quiet", OPT_FLAG, ARG(quiet), 0, 0, 0, NULL, NULL, NULL,
      "print no summary (errors still go to stderr)" },
    { "--help", OPT_HELP, ARG(help), 0, 0, 0, NULL, NULL, NULL, "this text" },
};

static const opt_command sim_command = {
    "simulate",
    "usage: horse simulate GAIT.ini [--time S] [--out RUN.csv] [--accuracy A]\n"
    "                      [--integrator NAME] [--rate HZ]\n"
    "                      [--set section.key=value]... [--json] [--quiet]\n"
    "\n"
    "Run the horse from the gait file's initial state for S seconds and print a\n"
    "summary: status, reason, t_end, distance, mean_speed, steps, realizations,\n"
    "events, wall time and realtime factor.\n"
    "\n",
    "\n"
    "CSV: a header row, then one row per sample, SI units (s, m, m/s, rad, rad/s,\n"
    "N, N m, J), \"%.9g\": t, com_x, com_z, com_vx, com_vz, pitch, pitch_rate,\n"
    "body_x, body_z, back_angle, neck_angle, ground_k; for L in hind1 hind2 fore1 fore2:\n"
    "L_contact, L_phase (0 swing, 1 retract, 2 hold, 3 stance), L_fx, L_fz,\n"
    "L_angle, L_angle_vertical, L_length, L_foot_x, L_foot_z, L_foot_vx, L_foot_vz, L_slip\n"
    "(the anchor's net slip since touchdown), L_slid (the distance it slid: the path),\n"
    "L_hip_torque, L_leg_force; then e_kinetic, e_gravity, e_elastic, work_actuators,\n"
    "dissipated_ground, dissipated_stops, dissipated_friction, energy_balance.\n"
    "Limbs are named by landing order in the stride: hind1 and fore1, the first of\n"
    "each pair to land, are the trailing limbs, hind2 and fore2 the leading ones.\n"
    "In a right-lead transverse gallop hind1 is the left hind, hind2 the right\n"
    "hind, fore1 the left fore and fore2 the right fore (a left lead mirrors it).\n"
    "The model is planar, so the sides are a convention, not part of the model.\n"
    "The rows go to RUN.csv.tmp.PID and are renamed to RUN.csv when the run\n"
    "completes or the horse falls (the CSV is then the record of the fall). On\n"
    "bad input, a failure or an interrupt no RUN.csv is written (an existing one\n"
    "is left as it was). RUN.csv may not be the gait file; a symlink is followed\n"
    "(its target is replaced); a device or FIFO (/dev/null, /dev/stdout) is\n"
    "written in place.\n"
    "\n"
    "exit status: 0 completed, 3 the horse fell, 2 bad input (command line, gait\n"
    "file, config check), 1 any other failure (integrator, I/O), 130 interrupted\n"
    "by SIGINT (143 SIGTERM).\n",
    NULL, NULL,
    sim_opts, sizeof sim_opts / sizeof sim_opts[0],
    ARG(gait), 1, "gait file", ARG(sets), ARG(n_sets), 0,
};

void usage_simulate(FILE *f)
{
    opt_usage(&sim_command, f);
}

static int parse_args(int argc, char **argv, sim_args *a)
{
    memset(a, 0, sizeof *a);
    a->t_end = 10.0;
    int n_gaits;
    int rc = opt_parse(&sim_command, a, argc, argv, &n_gaits);
    if (rc)
        return rc;
    if (!a->help && !a->gait)
        return opt_bad_usage(&sim_command, "%s", "no gait file given");
    return HORSE_EXIT_OK;
}

/* An option that stands for one key: same checks and messages as the file. */
static int apply_option(horse_config *c, const char *option, const char *section,
                        const char *key, const char *value)
{
    const gait_param *p = gait_param_find(section, key);
    char why[300];
    if (!p || gait_param_parse(p, c, value, why, sizeof why) != GAIT_OK) {
        fprintf(stderr, "horse simulate: %s: [%s] %s: %s\n", option, section, key,
                p ? why : "unknown key");
        return HORSE_EXIT_BAD_INPUT;
    }
    return HORSE_EXIT_OK;
}

/* ------------------------------------------------------------- output */

typedef struct sample_ctx {
    run_csv *csv;
    int write_errno;           /* non-zero: a CSV write failed, the run was stopped */
} sample_ctx;

static int on_sample(const horse_sample *s, void *user)
{
    sample_ctx *x = user;
    if (interrupt_signal())
        return 1;
    if (x->csv && run_csv_write(x->csv, s) != 0) {
        x->write_errno = errno ? errno : EIO;
        return 1;
    }
    return 0;
}

typedef struct summary {
    const horse_result *r;
    const char *status;
    const char *reason;
    double wall;               /* s */
    const char *csv;           /* NULL: none written */
    long rows;
    int exit_status;
} summary;

static void print_summary(FILE *f, const summary *s, int json)
{
    const horse_result *r = s->r;
    double factor = s->wall > 0 ? r->t_end / s->wall : NAN;
    if (json) {
        fputs("{\"status\": ", f);
        cli_json_string(f, s->status);
        fputs(", \"reason\": ", f);
        cli_json_string(f, s->reason);
        fputs(", \"t_end\": ", f);
        cli_json_number(f, r->t_end);
        fputs(", \"distance\": ", f);
        cli_json_number(f, r->distance);
        fputs(", \"mean_speed\": ", f);
        cli_json_number(f, r->mean_speed);
        fprintf(f, ", \"steps\": %ld, \"realizations\": %ld, \"events\": %ld", r->steps,
                r->realizations, r->events);
        fputs(", \"wall_time\": ", f);
        cli_json_number(f, s->wall);
        fputs(", \"realtime_factor\": ", f);
        cli_json_number(f, factor);
        fputs(", \"csv\": ", f);
        if (s->csv)
            cli_json_string(f, s->csv);
        else
            fputs("null", f);
        fprintf(f, ", \"rows\": %ld, \"exit_status\": %d}\n", s->rows, s->exit_status);
        return;
    }
    fprintf(f, "status:          %s\n", s->status);
    fprintf(f, "reason:          %s\n", s->reason[0] ? s->reason : "-");
    fprintf(f, "t_end:           %.6g s\n", r->t_end);
    fprintf(f, "distance:        %.6g m\n", r->distance);
    fprintf(f, "mean_speed:      %.6g m/s\n", r->mean_speed);
    fprintf(f, "steps:           %ld\n", r->steps);
    fprintf(f, "realizations:    %ld\n", r->realizations);
    fprintf(f, "events:          %ld\n", r->events);
    fprintf(f, "wall_time:       %.3f s\n", s->wall);
    fprintf(f, "realtime_factor: %.3g\n", factor);
    if (s->csv)
        fprintf(f, "csv:             %s (%ld rows)\n", s->csv, s->rows);
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ---------------------------------------------------------------- run */

int cmd_simulate(int argc, char **argv)
{
    sim_args a;
    int rc = parse_args(argc, argv, &a);
    if (rc != HORSE_EXIT_OK)
        return rc;
    if (a.help) {
        usage_simulate(stdout);
        return HORSE_EXIT_OK;
    }

    char err[1024];
    horse_config cfg;
    if (gait_file_read(a.gait, &cfg, err, sizeof err) != GAIT_OK) {
        fprintf(stderr, "horse simulate: %s\n", err);
        return HORSE_EXIT_BAD_INPUT;
    }
    for (int i = 0; i < a.n_sets; i++) {
        if (gait_file_set(&cfg, a.sets[i], err, sizeof err) != GAIT_OK) {
            fprintf(stderr, "horse simulate: %s\n", err);
            return HORSE_EXIT_BAD_INPUT;
        }
    }
    if (a.integrator && apply_option(&cfg, "--integrator", "sim", "integrator", a.integrator))
        return HORSE_EXIT_BAD_INPUT;
    if (a.accuracy && apply_option(&cfg, "--accuracy", "sim", "accuracy", a.accuracy))
        return HORSE_EXIT_BAD_INPUT;
    if (a.rate > 0)
        cfg.sim.output_interval = 1.0 / a.rate;
    if (horse_config_check(&cfg, err, sizeof err) != 0) {
        fprintf(stderr, "horse simulate: %s: %s\n", a.gait, err);
        return HORSE_EXIT_BAD_INPUT;
    }
    if (cli_check_output("simulate", NULL, 0, NULL, a.out))
        return HORSE_EXIT_BAD_INPUT;

    interrupt_install();

    sample_ctx ctx = { NULL, 0 };
    if (a.out) {
        ctx.csv = run_csv_open(a.out, err, sizeof err);
        if (!ctx.csv) {
            fprintf(stderr, "horse simulate: %s\n", err);
            return HORSE_EXIT_FAILURE;
        }
    }

    horse_sim *sim = horse_sim_create(&cfg, err, sizeof err);
    if (!sim) {
        fprintf(stderr, "horse simulate: cannot build the model: %s\n", err);
        run_csv_abort(ctx.csv);
        return HORSE_EXIT_FAILURE;
    }

    horse_result res;
    memset(&res, 0, sizeof res);
    double t0 = now();
    int run_rc = interrupt_signal() ? 0 : horse_sim_run(sim, a.t_end, on_sample, NULL, &ctx, &res);
    double wall = now() - t0;
    horse_sim_destroy(sim);

    summary s = { &res, horse_status_name(res.status), res.reason, wall, NULL, 0, 0 };
    if (interrupt_signal()) {
        s.status = "interrupted";
        s.reason = interrupt_signal() == SIGINT ? "SIGINT" : "SIGTERM";
        s.exit_status = 128 + interrupt_signal();
    } else if (ctx.write_errno) {
        snprintf(err, sizeof err, "%s: write failed: %s", a.out, strerror(ctx.write_errno));
        s.status = "failed";
        s.reason = err;
        s.exit_status = HORSE_EXIT_FAILURE;
    } else if (res.status == HORSE_COMPLETED) {
        s.exit_status = HORSE_EXIT_OK;
    } else if (res.status == HORSE_FELL) {
        s.exit_status = HORSE_EXIT_FELL;
    } else {
        if (!res.reason[0]) {
            snprintf(res.reason, sizeof res.reason, "horse_sim_run returned %d", run_rc);
        }
        s.exit_status = HORSE_EXIT_FAILURE;
    }

    /* The CSV is kept for a completed run and for a fall, and only then. */
    if (ctx.csv) {
        long rows = run_csv_rows(ctx.csv);
        if (s.exit_status == HORSE_EXIT_OK || s.exit_status == HORSE_EXIT_FELL) {
            int bad = run_csv_commit(ctx.csv, err, sizeof err) != 0;
            if (bad && interrupt_signal()) {   /* it came after the run ended */
                s.status = "interrupted";
                s.reason = interrupt_signal() == SIGINT ? "SIGINT" : "SIGTERM";
                s.exit_status = 128 + interrupt_signal();
            } else if (bad) {
                fprintf(stderr, "horse simulate: %s\n", err);
                s.status = "failed";
                s.reason = "the CSV could not be written";
                s.exit_status = HORSE_EXIT_FAILURE;
            } else {
                s.csv = a.out;
                s.rows = rows;
            }
        } else {
            run_csv_abort(ctx.csv);
        }
        ctx.csv = NULL;
    }

    if (s.exit_status == HORSE_EXIT_FAILURE)
        fprintf(stderr, "horse simulate: %s\n", s.reason[0] ? s.reason : "failed");
    /* With the CSV on standard output the summary goes to standard error. */
    FILE *summary_to = a.out && out_file_is_stdout(a.out) ? stderr : stdout;
    if (!a.quiet)
        print_summary(summary_to, &s, a.json);
    if (fflush(stdout) != 0 && s.exit_status == HORSE_EXIT_OK) {
        fprintf(stderr, "horse simulate: standard output: write failed: %s\n", strerror(errno));
        s.exit_status = HORSE_EXIT_FAILURE;
    }
    return s.exit_status;
}
