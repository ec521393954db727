/* `horse check`: is a gait a stable limit cycle? The paper's footnote 5
 * test (experiments/lib/stability.h) on the strides of one run. */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "interrupt.h"
#include "commands.h"
#include "gait_file.h"
#include "horse.h"
#include "options.h"
#include "stability.h"
#include "strides.h"

#define CHECK_OUTPUT_INTERVAL 0.002     /* s, sample spacing of the run */
#define CHECK_ALPHA 0.05

typedef struct check_args {
    const char *gait;
    const char *sets[CLI_MAX_SETS];
    int n_sets;
    int cycles;
    double transient;
    double also_transient;     /* s; < 0: no second window */
    int also_cycles;           /* 0: as --cycles */
    double t_end;              /* 0: default */
    int json, help;
} check_args;

#define ARG(field) offsetof(check_args, field)

static const opt check_opts[] = {
    { "--cycles", OPT_INTEGER, ARG(cycles), STABILITY_MIN_CYCLES, STABILITY_MAX_CYCLES, 0, "N", "a whole number", NULL,
      "cycles to test (default " CLI_STR(STABILITY_CYCLES) ", at least "
      CLI_STR(STABILITY_MIN_CYCLES) ")" },
    { "--transient", OPT_NUMBER, ARG(transient), 0, 1e5, 0, "S", "a time", "s",
      "skip cycles starting before S seconds (default " CLI_STR(STABILITY_TRANSIENT_S) ")" },
    { "--also-transient", OPT_NUMBER, ARG(also_transient), 0, 1e5, 0, "S", "a time", "s",
      "also test, in the same run, the cycles after S seconds\n"
      "(a second report; the first is the same as without it)" },
    { "--also-cycles", OPT_INTEGER, ARG(also_cycles), STABILITY_MIN_CYCLES, STABILITY_MAX_CYCLES, 0, "N", "a whole number", NULL,
      "cycles of that second window (default: --cycles)" },
    { "--time", OPT_NUMBER, ARG(t_end), 0, 1e6, 1, "S", "a time", "s",
      "longest run (default " STABILITY_RUN_LENGTH_TEXT ",\n"
      "or that of the second window when it is later)" },
    { "--set", OPT_SET, 0, 0, 0, 0, "S.K=V", NULL, NULL,
      "override one gait-file key; repeatable, applied in order\n"
      "after the file (`horse params` lists the keys)" },
    { "--json", OPT_FLAG, ARG(json), 0, 0, 0, NULL, NULL, NULL,
      "print the result as one JSON object" },
    { "--help", OPT_HELP, ARG(help), 0, 0, 0, NULL, NULL, NULL, "this text" },
};

static const opt_command check_command = {
    "check",
    "usage: horse check GAIT.ini [--cycles N] [--transient S] [--time S]\n"
    "                   [--also-transient S [--also-cycles N]]\n"
    "                   [--set section.key=value]... [--json]\n"
    "\n"
    "Run the gait and apply the paper's stability test (footnote 5): the horse\n"
    "is in a stable limit cycle if it gallops N running cycles without a\n"
    "significant linear trend (least squares over the cycle index, two-sided\n"
    "t test, p < 0.05) in maximum aerial height (apex of the centre of mass),\n"
    "pitch (body pitch at the hind1 touchdown) and forward velocity (mean speed\n"
    "of the cycle). A cycle runs from one hind1 touchdown to the next. Cycles\n"
    "that start before the transient time are skipped; the next N are tested,\n"
    "and the run stops once they are complete.\n"
    "\n",
    "\n"
    "The run samples every 2 ms (sim.output_interval = 0.002, before the --set\n"
    "options, which may change it); touchdowns and retractions are timed by the\n"
    "simulator's events.\n"
    "\n"
    "Output: one row per tested cycle: index, t_start (s), duration (s),\n"
    "apex_height (m), pitch_at_touchdown (rad), mean_speed (m/s), clean (each\n"
    "limb touched down once, after retracting, in the order hind1 < hind2 <= fore1\n"
    "< fore2) and the first touchdown of each limb (s after t_start); then the\n"
    "slope (per cycle) and p-value of each of the three quantities, mean speed\n"
    "and its error against the gait's speed (gait.speed) in %, stride frequency,\n"
    "spread of the cycle durations, mean stride length, clean cycles and the\n"
    "verdict, whose first word is stable, unstable or fell, as the exit status\n"
    "(0, 4, 3), with the reason after it. --json prints the same as one object\n"
    "(keys cycles, slopes, p_values, t_stats, verdict, ...).\n"
    "\n"
    "--also-transient tests a second window of the same run (the paper's 20\n"
    "cycles after 5 s and a long run's 45 after 40 s, in one simulation): the\n"
    "run goes on until both are complete, and a second report follows the first\n"
    "(--json: the object's key \"also\", an object of the same keys). Samples\n"
    "and a later end never change the steps, so the first report is the one a run\n"
    "without the option prints, but for the run's end time. The exit status is\n"
    "the first window's when it is not 0, else the second's.\n"
    "\n"
    "Reading the table: clean 'yes' means a proper gallop stride: each foot\n"
    "landed exactly once, after its limb had started retracting, in the order\n"
    "hind1 < hind2 <= fore1 < fore2. margin is the shortest time, over the four\n"
    "limbs, from a limb's retraction start to its touchdown (ms; 0 for an unclean\n"
    "cycle): near 0 a foot lands just as its limb starts to swing back, and a\n"
    "small change can make it land before, an unclean stride. A touchdown time\n"
    "marked xK means that foot landed K times in the cycle (it bounced); one\n"
    "marked * landed while its limb was still swinging forward, without\n"
    "retracting first. Either makes the cycle unclean. Limbs are named by\n"
    "landing order; hind1 and fore1 are the trailing limbs, hind2 and fore2 the\n"
    "leading ones (in a right-lead transverse gallop: left hind, right hind, left\n"
    "fore, right fore; the model is planar, so the sides are a convention).\n"
    "\n"
    "Near a fall or the edge of stability, two runs that differ only by numerics\n"
    "(--set sim.accuracy or sim.integrator; the sample rate is not one: samples\n"
    "never change the steps) can fall at other times or in other ways: the gait is no\n"
    "longer attracted to a cycle, so small differences grow from stride to stride.\n"
    "Judge such a gait by its verdict, not by the moment it falls.\n"
    "\n"
    "Stable means the paper's test passes AND every tested cycle is clean: the\n"
    "trend test alone passes an irregular gait with no trend. A hind1 touchdown\n"
    "always starts a cycle, so a bouncing hind1 foot makes a short, unclean\n"
    "cycle. A gallop whose strides alternate long and short (docs/orbit.md)\n"
    "has no trend and passes.\n"
    "\n"
    "exit status: 0 stable, 3 the horse fell, 4 it ran but is not stable (a\n"
    "significant trend, or fewer than N cycles after the transient within\n"
    "--time), 2 bad input (command line, gait file, config check), 1 any other\n"
    "failure (integrator), 130 interrupted by SIGINT (143 SIGTERM).\n",
    NULL, NULL,
    check_opts, sizeof check_opts / sizeof check_opts[0],
    ARG(gait), 1, "gait file", ARG(sets), ARG(n_sets), 0,
};

void usage_check(FILE *f)
{
    opt_usage(&check_command, f);
}


static int parse_args(int argc, char **argv, check_args *a)
{
    memset(a, 0, sizeof *a);
    a->cycles = STABILITY_CYCLES;
    a->transient = STABILITY_TRANSIENT_S;
    a->also_transient = -1;
    int n_gaits;
    int rc = opt_parse(&check_command, a, argc, argv, &n_gaits);
    if (rc)
        return rc;
    if (!a->help && !a->gait)
        return opt_bad_usage(&check_command, "%s", "no gait file given");
    if (a->also_cycles && a->also_transient < 0)
        return opt_bad_usage(&check_command, "%s", "--also-cycles needs --also-transient");
    if (!a->also_cycles)
        a->also_cycles = a->cycles;
    if (a->t_end == 0) {
        a->t_end = stability_run_length(a->transient, a->cycles);
        if (a->also_transient >= 0)
            a->t_end = fmax(a->t_end, stability_run_length(a->also_transient, a->also_cycles));
    }
    return HORSE_EXIT_OK;
}

/* ---------------------------------------------------------------- run */

/* The cycles tested: those starting at or after the transient, the first N of them. */
typedef struct check_window {
    double transient;          /* s */
    int cycles;
    int first;                 /* index of the first stride starting at or after the transient; -1: none yet */
} check_window;

typedef struct check_ctx {
    stride_log *log;
    check_window window[2];
    int n_windows;
} check_ctx;

/* Index of the window's first stride starting at or after the transient, or -1. */
static void find_first(const stride_log *log, check_window *w)
{
    if (w->first >= 0)
        return;
    for (int k = 0; k < log->count; k++) {
        if (log->strides[k].t_start >= w->transient) {
            w->first = k;
            return;
        }
    }
}

static int tested(const stride_log *log, const check_window *w)
{
    return w->first < 0 ? 0 : log->count - w->first;
}

static void on_event(int kind, int limb, double t, void *user)
{
    check_ctx *x = user;
    stride_log_event(kind, limb, t, x->log);
}

/* The run stops once every window has its cycles. */
static int on_sample(const horse_sample *s, void *user)
{
    check_ctx *x = user;
    stride_log_sample(s, x->log);
    if (interrupt_signal())
        return 1;
    int done = 1;
    for (int i = 0; i < x->n_windows; i++) {
        find_first(x->log, &x->window[i]);
        done &= tested(x->log, &x->window[i]) >= x->window[i].cycles;
    }
    return done || x->log->count >= STRIDE_MAX;
}

/* --------------------------------------------------------------- output */

typedef struct outcome {
    const char *gait;
    const horse_result *res;
    const stride_log *log;
    int first, n;              /* tested strides: first .. first + n - 1 */
    int wanted;
    double transient, t_limit, target_speed;
    int have_trends;           /* n >= 3: trends and means in rep */
    stability_report rep;
    double mean_speed, stride_frequency, mean_length;
    double min_duration, max_duration, sd_duration;    /* s, spread of the cycle durations */
    int clean;
    int stable;
    char verdict[400];
    int exit_status;
} outcome;

static const char *const quantity_name[3] = { "apex_height", "pitch", "speed" };

static const trend *quantity(const stability_report *r, int q)
{
    return q == 0 ? &r->apex : q == 1 ? &r->pitch : &r->speed;
}

static void print_text(FILE *f, const outcome *o)
{
    static const char *const limb_name[LIMB_COUNT] = { "hind1", "hind2", "fore1", "fore2" };
    fprintf(f, "gait:        %s\n", o->gait);
    fprintf(f, "run:         %s at t = %.3f s%s%s\n", horse_status_name(o->res->status),
            o->res->t_end, o->res->reason[0] ? ": " : "", o->res->reason);
    fprintf(f, "strides:     %d in all, %d starting at or after the transient (%.3g s); "
               "testing %d of %d wanted\n",
            o->log->count, o->first < 0 ? 0 : o->log->count - o->first, o->transient, o->n,
            o->wanted);
    if (o->n > 0) {
        fprintf(f, "\n%5s %9s %8s %7s %8s %7s %5s %6s", "cycle", "t_start", "duration", "apex",
                "pitch_td", "speed", "clean", "margin");
        for (int i = 0; i < LIMB_COUNT; i++)
            fprintf(f, " %8s", limb_name[i]);
        fprintf(f, "\n%5s %9s %8s %7s %8s %7s %5s %6s", "", "s", "s", "m", "rad", "m/s", "", "ms");
        for (int i = 0; i < LIMB_COUNT; i++)
            fprintf(f, " %8s", "td s");
        fputc('\n', f);
        for (int k = 0; k < o->n; k++) {
            const stride_record *r = &o->log->strides[o->first + k];
            fprintf(f, "%5d %9.4f %8.4f %7.4f %8.4f %7.3f %5s %6.1f", k, r->t_start, r->duration,
                    r->apex_height, r->pitch_at_touchdown, r->mean_speed,
                    r->clean ? "yes" : "no", 1e3 * stride_retraction_margin(r));
            for (int i = 0; i < LIMB_COUNT; i++) {
                if (r->touchdown_time[i] < 0)
                    fprintf(f, " %8s", "-");
                else
                    fprintf(f, " %8.4f", r->touchdown_time[i]);
                if (r->n_touchdowns[i] > 1)
                    fprintf(f, "x%d", r->n_touchdowns[i]);
                else if (r->touchdown_time[i] >= 0 && !r->from_retraction[i])
                    fputc('*', f);
            }
            fputc('\n', f);
        }
        fprintf(f, "(xK: K touchdowns in the cycle; *: touchdown without retraction;\n"
                   " margin: shortest retraction start to touchdown over the limbs)\n\n");
    }
    if (o->have_trends) {
        fprintf(f, "trend over %d cycles (least squares, two-sided t test, %d dof):\n", o->n,
                o->n - 2);
        static const char *const unit[3] = { "m", "rad", "m/s" };
        for (int q = 0; q < 3; q++) {
            const trend *t = quantity(&o->rep, q);
            fprintf(f, "  %-12s slope %+.4e %s/cycle  t %+8.3f  p %.4f%s\n", quantity_name[q],
                    t->slope, unit[q], t->t_stat, t->p_value,
                    !(t->p_value >= CHECK_ALPHA) ? "  significant" : "");
        }
    } else {
        fprintf(f, "trend: fewer than 3 cycles, none computed\n");
    }
    if (o->n > 0) {
        double err = 100.0 * (o->mean_speed - o->target_speed) / o->target_speed;
        fprintf(f, "mean_speed:       %.4f m/s (target %.4g m/s, error %+.2f %%)\n",
                o->mean_speed, o->target_speed, err);
        fprintf(f, "stride_frequency: %.4f Hz\n", o->stride_frequency);
        fprintf(f, "duration:         %.4f-%.4f s (sd %.4f s)\n", o->min_duration,
                o->max_duration, o->sd_duration);
        fprintf(f, "stride_length:    %.4f m (mean)\n", o->mean_length);
        fprintf(f, "clean_cycles:     %d of %d\n", o->clean, o->n);
    }
    fprintf(f, "verdict:          %s\n", o->verdict);
}

/* The keys of one window's JSON object, without its braces. */
static void print_json_keys(FILE *f, const outcome *o)
{
    fputs("\"gait\": ", f);
    cli_json_string(f, o->gait);
    fputs(", \"status\": ", f);
    cli_json_string(f, horse_status_name(o->res->status));
    fputs(", \"reason\": ", f);
    cli_json_string(f, o->res->reason);
    fputs(", \"t_end\": ", f);
    cli_json_number(f, o->res->t_end);
    fputs(", \"time_limit\": ", f);
    cli_json_number(f, o->t_limit);
    fputs(", \"transient\": ", f);
    cli_json_number(f, o->transient);
    fprintf(f, ", \"cycles_wanted\": %d, \"strides_total\": %d, \"first_stride\": %d", o->wanted,
            o->log->count, o->first);
    fputs(", \"cycles\": [", f);
    for (int k = 0; k < o->n; k++) {
        const stride_record *r = &o->log->strides[o->first + k];
        fprintf(f, "%s{\"cycle\": %d, \"t_start\": ", k ? ", " : "", k);
        cli_json_number(f, r->t_start);
        fputs(", \"duration\": ", f);
        cli_json_number(f, r->duration);
        fputs(", \"length\": ", f);
        cli_json_number(f, r->length);
        fputs(", \"apex_height\": ", f);
        cli_json_number(f, r->apex_height);
        fputs(", \"pitch_at_touchdown\": ", f);
        cli_json_number(f, r->pitch_at_touchdown);
        fputs(", \"mean_speed\": ", f);
        cli_json_number(f, r->mean_speed);
        fprintf(f, ", \"clean\": %s, \"retraction_margin\": ", r->clean ? "true" : "false");
        cli_json_number(f, stride_retraction_margin(r));
        fputs(", \"touchdown_time\": [", f);
        for (int i = 0; i < LIMB_COUNT; i++) {
            if (i)
                fputs(", ", f);
            if (r->touchdown_time[i] < 0)
                fputs("null", f);
            else
                cli_json_number(f, r->touchdown_time[i]);
        }
        fputs("], \"n_touchdowns\": [", f);
        for (int i = 0; i < LIMB_COUNT; i++)
            fprintf(f, "%s%d", i ? ", " : "", r->n_touchdowns[i]);
        fputs("], \"from_retraction\": [", f);
        for (int i = 0; i < LIMB_COUNT; i++)
            fprintf(f, "%s%s", i ? ", " : "", r->from_retraction[i] ? "true" : "false");
        fputs("]}", f);
    }
    fputc(']', f);
    static const char *const key[3] = { "slopes", "p_values", "t_stats" };
    for (int j = 0; j < 3; j++) {
        fprintf(f, ", \"%s\": ", key[j]);
        if (!o->have_trends) {
            fputs("null", f);
            continue;
        }
        fputc('{', f);
        for (int q = 0; q < 3; q++) {
            const trend *t = quantity(&o->rep, q);
            fprintf(f, "%s\"%s\": ", q ? ", " : "", quantity_name[q]);
            cli_json_number(f, j == 0 ? t->slope : j == 1 ? t->p_value : t->t_stat);
        }
        fputc('}', f);
    }
    fputs(", \"alpha\": ", f);
    cli_json_number(f, CHECK_ALPHA);
    double nan = NAN;
    fputs(", \"mean_speed\": ", f);
    cli_json_number(f, o->n > 0 ? o->mean_speed : nan);
    fputs(", \"target_speed\": ", f);
    cli_json_number(f, o->target_speed);
    fputs(", \"speed_error_percent\": ", f);
    cli_json_number(f, o->n > 0 ? 100.0 * (o->mean_speed - o->target_speed) / o->target_speed : nan);
    fputs(", \"stride_frequency\": ", f);
    cli_json_number(f, o->n > 0 ? o->stride_frequency : nan);
    fputs(", \"duration_min\": ", f);
    cli_json_number(f, o->min_duration);
    fputs(", \"duration_max\": ", f);
    cli_json_number(f, o->max_duration);
    fputs(", \"duration_sd\": ", f);
    cli_json_number(f, o->sd_duration);
    fputs(", \"mean_stride_length\": ", f);
    cli_json_number(f, o->n > 0 ? o->mean_length : nan);
    fprintf(f, ", \"n_cycles\": %d, \"clean_cycles\": %d, \"stable\": %s, \"verdict\": ", o->n,
            o->clean, o->stable ? "true" : "false");
    cli_json_string(f, o->verdict);
    fprintf(f, ", \"exit_status\": %d", o->exit_status);
}

/* Means over the tested cycles (also for fewer than 3). */
static void means(outcome *o)
{
    double time = 0, length = 0;
    o->clean = 0;
    o->min_duration = o->n > 0 ? INFINITY : NAN;
    o->max_duration = o->n > 0 ? -INFINITY : NAN;
    for (int k = 0; k < o->n; k++) {
        const stride_record *r = &o->log->strides[o->first + k];
        time += r->duration;
        length += r->length;
        o->clean += r->clean != 0;
        o->min_duration = fmin(o->min_duration, r->duration);
        o->max_duration = fmax(o->max_duration, r->duration);
    }
    o->sd_duration = stride_duration_sd(o->log, o->first, o->n);
    o->mean_speed = time > 0 ? length / time : NAN;
    o->stride_frequency = time > 0 ? o->n / time : NAN;
    o->mean_length = o->n > 0 ? length / o->n : NAN;
}

static void judge(outcome *o)
{
    const horse_result *r = o->res;
    size_t len = sizeof o->verdict;
    if (r->status == HORSE_FELL) {
        snprintf(o->verdict, len, "fell: at t = %.3f s: %s (after %d of %d cycles)",
                 r->t_end, r->reason, o->n, o->wanted);
        o->exit_status = HORSE_EXIT_FELL;
        return;
    }
    if (o->n < o->wanted) {
        snprintf(o->verdict, len,
                 "unstable: only %d cycles after the transient (%.3g s) in %.3g s, %d wanted",
                 o->n, o->transient, r->t_end, o->wanted);
        o->exit_status = HORSE_EXIT_UNSTABLE;
        return;
    }
    /* Footnote 5 tests trends only, and an irregular gait without a trend
     * passes it; a running cycle of a gallop must also be a gallop stride. */
    if (o->rep.stable && o->clean < o->n) {
        snprintf(o->verdict, len,
                 "unstable: no significant trend, but only %d of %d cycles are clean gallop "
                 "strides (durations %.3f-%.3f s)",
                 o->clean, o->n, o->min_duration, o->max_duration);
        o->exit_status = HORSE_EXIT_UNSTABLE;
        return;
    }
    if (o->rep.stable) {
        snprintf(o->verdict, len,
                 "stable: %d clean cycles with no significant trend in apex height, pitch or "
                 "speed (every p >= %.2g)",
                 o->n, CHECK_ALPHA);
        o->stable = 1;
        o->exit_status = HORSE_EXIT_OK;
        return;
    }
    int n = snprintf(o->verdict, len, "unstable: significant trend in");
    const char *sep = " ";
    for (int q = 0; q < 3; q++) {
        const trend *t = quantity(&o->rep, q);
        if (t->p_value >= CHECK_ALPHA || n >= (int)len)
            continue;
        n += snprintf(o->verdict + n, len - (size_t)n, "%s%s (slope %+.3g per cycle, p = %.3g)",
                      sep, quantity_name[q], t->slope, t->p_value);
        sep = ", ";
    }
    o->exit_status = HORSE_EXIT_UNSTABLE;
}

/* One window's outcome: its cycles, trends, means and verdict. */
static void assess(check_window *w, const char *gait, const horse_result *res,
                   const stride_log *log, double t_limit, double target_speed, outcome *o)
{
    find_first(log, w);
    memset(o, 0, sizeof *o);
    o->gait = gait;
    o->res = res;
    o->log = log;
    o->first = w->first;
    o->n = tested(log, w) < w->cycles ? tested(log, w) : w->cycles;
    o->wanted = w->cycles;
    o->transient = w->transient;
    o->t_limit = t_limit;
    o->target_speed = target_speed;
    means(o);
    o->have_trends = o->n >= 3 && stability_assess(log, o->first, o->n, CHECK_ALPHA, &o->rep) == 0;
    judge(o);
}

int cmd_check(int argc, char **argv)
{
    check_args a;
    int rc = parse_args(argc, argv, &a);
    if (rc != HORSE_EXIT_OK)
        return rc;
    if (a.help) {
        usage_check(stdout);
        return HORSE_EXIT_OK;
    }

    char err[1024];
    horse_config cfg;
    if (cli_load_config("check", a.gait, a.sets, a.n_sets, CHECK_OUTPUT_INTERVAL, &cfg))
        return HORSE_EXIT_BAD_INPUT;

    interrupt_install();

    horse_sim *sim = horse_sim_create(&cfg, err, sizeof err);
    if (!sim) {
        fprintf(stderr, "horse check: cannot build the model: %s\n", err);
        return HORSE_EXIT_FAILURE;
    }
    stride_log *log = malloc(sizeof *log);
    if (!log) {
        horse_sim_destroy(sim);
        fprintf(stderr, "horse check: out of memory\n");
        return HORSE_EXIT_FAILURE;
    }
    horse_mass_report mass;
    horse_sim_mass_report(sim, &mass);
    stride_log_init(log, mass.total_mass * cfg.body.gravity);

    check_ctx ctx = { log, { { a.transient, a.cycles, -1 }, { a.also_transient, a.also_cycles, -1 } },
                      a.also_transient >= 0 ? 2 : 1 };
    horse_result res;
    memset(&res, 0, sizeof res);
    if (!interrupt_signal())
        horse_sim_run(sim, a.t_end, on_sample, on_event, &ctx, &res);
    horse_sim_destroy(sim);

    if (interrupt_signal()) {
        fprintf(stderr, "horse check: interrupted (%s)\n", interrupt_signal() == SIGINT ? "SIGINT" : "SIGTERM");
        free(log);
        return 128 + interrupt_signal();
    }
    if (res.status == HORSE_FAILED) {
        fprintf(stderr, "horse check: %s\n", res.reason[0] ? res.reason : "the run failed");
        free(log);
        return HORSE_EXIT_FAILURE;
    }

    outcome o[2];
    for (int w = 0; w < ctx.n_windows; w++)
        assess(&ctx.window[w], a.gait, &res, log, a.t_end, cfg.gait.speed, &o[w]);
    int status = o[0].exit_status;
    if (status == HORSE_EXIT_OK && ctx.n_windows == 2)
        status = o[1].exit_status;

    if (a.json) {
        fputc('{', stdout);
        print_json_keys(stdout, &o[0]);
        if (ctx.n_windows == 2) {
            fputs(", \"also\": {", stdout);
            print_json_keys(stdout, &o[1]);
            fputc('}', stdout);
        }
        fputs("}\n", stdout);
    } else {
        print_text(stdout, &o[0]);
        if (ctx.n_windows == 2) {
            fprintf(stdout, "\nalso, the same run: %d cycles after %.3g s\n", o[1].wanted,
                    o[1].transient);
            print_text(stdout, &o[1]);
        }
    }
    fflush(stdout);
    free(log);
    return status;
}
