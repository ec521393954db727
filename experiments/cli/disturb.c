/* `horse disturb`: the paper's Fig. 7. The ground is softened once, during
 * an aerial phase, and kept soft; the centre-of-mass height against time,
 * and the cycle at which the stability test, applied to a window of cycles
 * sliding from the cut on, first finds a new stable limit cycle. */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "interrupt.h"
#include "commands.h"
#include "options.h"
#include "out_file.h"
#include "recovery.h"
#include "reference.h"
#include "run_record.h"

#define DEG (180.0 / 3.14159265358979323846)
#define OUTPUT_INTERVAL 0.002   /* s, as horse check */

typedef struct disturb_args {
    const char *gait, *out;
    const char *sets[CLI_MAX_SETS];
    int n_sets;
    double cut_time, k_after, t_end;
    int window, max_cycles;
    int help;
} disturb_args;

#define ARG(field) offsetof(disturb_args, field)

static const opt disturb_opts[] = {
    { "--out", OPT_STRING, ARG(out), 0, 0, 0, "DIR", "a directory", NULL,
      "output directory (created if missing)" },
    /* The defaults are REF_DISTURB_TIME and REF_GROUND_SOFT (reference.h). */
    { "--cut-time", OPT_NUMBER, ARG(cut_time), 0, 1e4, 0, "S", "a time", "s",
      "requested time of the cut (default 3 s)" },
    { "--k-after", OPT_NUMBER, ARG(k_after), 1e3, 1e9, 0, "K", "a stiffness", "N/m",
      "ground stiffness after the cut (default 698000 N/m)" },
    { "--window", OPT_INTEGER, ARG(window), 3, 200, 0, "N", "a whole number", NULL,
      "cycles in the stability test (default 20)" },
    { "--max-cycles", OPT_INTEGER, ARG(max_cycles), 0, 200, 0, "M", "a whole number", NULL,
      "last recovery cycle looked for (default 30)" },
    { "--time", OPT_NUMBER, ARG(t_end), 1e-3, 1e5, 0, "S", "a time", "s",
      "length of each run (default cut time + (N + M + 2) 0.447 s)" },
    { "--set", OPT_SET, 0, 0, 0, 0, "S.K=V", NULL, NULL,
      "override one gait-file key (repeatable)" },
    { "--help", OPT_HELP, ARG(help), 0, 0, 0, NULL, NULL, NULL, "this text" },
};

static const opt_command disturb_command = {
    "disturb",
    "usage: horse disturb GAIT.ini --out DIR [--cut-time S] [--k-after N/m]\n"
    "                     [--window N] [--max-cycles M] [--time S]\n"
    "                     [--set section.key=value]...\n"
    "\n"
    "The data of the paper's Fig. 7 (there: 6.8 m/s, 964 -> 698 kN/m at t = 3 s,\n"
    "a new stable limit cycle at t = 8 s, about 10 cycles later). Runs the gait\n"
    "with [ground] change_time = S and k_after = K: the vertical and horizontal\n"
    "ground stiffness drop to K at the first moment at or after S with every foot\n"
    "out of the ground, and stay there. Runs it once more without the cut, for\n"
    "comparison. The paper's stability test (20 cycles without a significant\n"
    "trend in apex height, pitch and speed, p < 0.05) is applied to a window of N\n"
    "cycles starting at each cycle after the cut in turn; the first window that\n"
    "passes is the new limit cycle, and its first cycle is the recovery cycle\n"
    "(counted from 0, the first cycle that starts after the cut). Two criteria:\n"
    "strict, as `horse check` (also every cycle of the window clean), and the\n"
    "paper's (the trend test alone).\n"
    "\n",
    "\n"
    "Files in DIR (CSV with '#' comments and a header row; temporary file, then\n"
    "rename):\n"
    "  disturb_com.csv: t_s, com_z_m (with the cut), com_z_uncut_m, ground_k_n_per_m,\n"
    "    every 2 ms\n"
    "  disturb_cycles.csv: per cycle: stride, cycle_after_cut, t_start_s, duration_s,\n"
    "    frequency_hz, apex_m, pitch_td_deg, speed_m_s, clean, and for the window of N\n"
    "    cycles that starts there: window_p_apex, window_p_pitch, window_p_speed,\n"
    "    window_clean, window_trends_pass (the paper's test), window_stable (strict;\n"
    "    nan / -1 where the run holds no full window)\n"
    "  disturb_summary.csv: one row: the cut, the recovery cycle and time, stride\n"
    "    frequency before and after, and the paper's numbers\n"
    "\n"
    "exit status: 0 done (whether or not the horse recovered or fell: the summary\n"
    "says), 2 bad input, 1 failure, 130 interrupted.\n",
    NULL, NULL,
    disturb_opts, sizeof disturb_opts / sizeof disturb_opts[0],
    ARG(gait), 1, "gait file", ARG(sets), ARG(n_sets), 0,
};

void usage_disturb(FILE *f)
{
    opt_usage(&disturb_command, f);
}

static int parse_args(int argc, char **argv, disturb_args *a)
{
    memset(a, 0, sizeof *a);
    a->cut_time = REF_DISTURB_TIME;
    a->k_after = REF_GROUND_SOFT;
    a->window = 20;
    a->max_cycles = 30;
    int n_gaits;
    int rc = opt_parse(&disturb_command, a, argc, argv, &n_gaits);
    if (rc)
        return rc;
    if (a->help)
        return HORSE_EXIT_OK;
    if (!a->gait)
        return opt_bad_usage(&disturb_command, "%s", "no gait file given");
    if (!a->out)
        return opt_bad_usage(&disturb_command, "%s", "--out DIR is required");
    if (a->t_end == 0)
        a->t_end = a->cut_time + (a->window + a->max_cycles + 2) * REF_CYCLE_TIME;
    return HORSE_EXIT_OK;
}

static void print_number(FILE *f, double v)
{
    if (isfinite(v))
        fprintf(f, "%.6g", v);
    else
        fputs("nan", f);
}

/* Stride frequency over strides [first, first + n): n / their total time. */
static double frequency(const stride_log *log, int first, int n)
{
    if (first < 0 || n <= 0 || first + n > log->count)
        return NAN;
    double t = log->strides[first + n - 1].t_end - log->strides[first].t_start;
    return t > 0 ? n / t : NAN;
}

int cmd_disturb(int argc, char **argv)
{
    disturb_args a;
    int rc = parse_args(argc, argv, &a);
    if (rc != HORSE_EXIT_OK || a.help) {
        if (a.help)
            usage_disturb(stdout);
        return rc;
    }
    horse_config cut, plain;
    rc = cli_load_config("disturb", a.gait, a.sets, a.n_sets, OUTPUT_INTERVAL, &cut);
    if (rc)
        return rc;
    plain = cut;
    cut.ground.change_time = a.cut_time;
    cut.ground.k_after = a.k_after;
    plain.ground.change_time = -1;
    char err[1024];
    if (horse_config_check(&cut, err, sizeof err) != 0) {
        fprintf(stderr, "horse disturb: %s: %s\n", a.gait, err);
        return HORSE_EXIT_BAD_INPUT;
    }
    if (out_mkdir(a.out, err, sizeof err) != 0) {
        fprintf(stderr, "horse disturb: %s\n", err);
        return HORSE_EXIT_FAILURE;
    }

    interrupt_install();
    run_record rc_cut, rc_plain;
    if (run_record_init(&rc_cut, 1) != 0 || run_record_init(&rc_plain, 1) != 0) {
        fprintf(stderr, "horse disturb: out of memory\n");
        return HORSE_EXIT_FAILURE;
    }
    rc = run_record_run(&rc_cut, &cut, a.t_end, err, sizeof err);
    if (rc == 0)
        rc = run_record_run(&rc_plain, &plain, a.t_end, err, sizeof err);
    if (rc) {
        if (rc == HORSE_EXIT_FAILURE)
            fprintf(stderr, "horse disturb: %s: %s\n", a.gait, err);
        else
            fprintf(stderr, "horse disturb: interrupted\n");
        run_record_free(&rc_cut);
        run_record_free(&rc_plain);
        return rc;
    }

    const stride_log *log = rc_cut.log;
    double t_change = recovery_change_time(&rc_cut, a.cut_time);
    int from = isfinite(t_change) ? run_record_first_stride(&rc_cut, t_change) : -1;
    stability_report rep;
    memset(&rep, 0, sizeof rep);
    int k_rec = from >= 0 ? recovery_first_stable(log, from, a.max_cycles, a.window, 1, &rep) : -1;
    stability_report rep_paper;
    memset(&rep_paper, 0, sizeof rep_paper);
    int k_paper = from >= 0 ? recovery_first_stable(log, from, a.max_cycles, a.window, 0, &rep_paper)
                            : -1;
    int fell = rc_cut.result.status == HORSE_FELL;
    int before_first = 0, before_n = 0;
    if (from > 0) {
        before_n = from < 5 ? from : 5;
        before_first = from - before_n;
    }
    double f_before = frequency(log, before_first, before_n);
    double f_after = k_rec >= 0 ? rep.stride_frequency : NAN;

    char head[1024];
    snprintf(head, sizeof head,
             "gait: %s (speed %g m/s); ground %g N/m, cut to %g N/m (%.1f %%) requested at\n"
             "t = %g s, done at t = %.4f s (the first moment with every foot out of the ground);\n"
             "stability test: %d-cycle windows, footnote 5 of Herr & McMahon 2001 (p < %.2g) and\n"
             "every cycle clean; samples every %g ms",
             a.gait, cut.gait.speed, cut.ground.k_z, a.k_after,
             100.0 * (1.0 - a.k_after / cut.ground.k_z), a.cut_time, t_change, a.window,
             RECOVERY_ALPHA, 1e3 * OUTPUT_INTERVAL);

    out_file o;
    rc = out_file_open(&o, a.out, "disturb_com.csv", err, sizeof err);
    if (rc == 0) {
        out_provenance(o.f, argc, argv, head);
        fputs("# com_z: centre-of-mass height above the undeflected ground with the cut;\n"
              "# com_z_uncut: the same gait without it; ground_k: vertical ground stiffness now\n",
              o.f);
        fputs("t_s,com_z_m,com_z_uncut_m,ground_k_n_per_m\n", o.f);
        for (size_t j = 0; j < rc_cut.n_samples; j++) {
            const horse_sample *s = &rc_cut.samples[j];
            fprintf(o.f, "%.4f,%.6f,", s->t, s->com_z);
            print_number(o.f, j < rc_plain.n_samples ? rc_plain.samples[j].com_z : NAN);
            fprintf(o.f, ",%.6g\n", s->ground_k);
        }
        rc = out_file_commit(&o, err, sizeof err);
    }
    if (rc == 0 && (rc = out_file_open(&o, a.out, "disturb_cycles.csv", err, sizeof err)) == 0) {
        out_provenance(o.f, argc, argv, head);
        fputs("# one row per cycle (hind1 touchdown to the next); cycle_after_cut counts from 0 at\n"
              "# the first cycle starting after the cut (negative before it); window_*: the\n"
              "# stability test of the window of cycles starting at this one: p-values of the\n"
              "# trends in apex height, pitch at touchdown and speed, its clean cycles,\n"
              "# window_trends_pass 1 if no trend is significant (the paper's test) and\n"
              "# window_stable 1 if also every cycle is clean (strict)\n",
              o.f);
        fputs("stride,cycle_after_cut,t_start_s,duration_s,frequency_hz,apex_m,pitch_td_deg,"
              "speed_m_s,clean,window_p_apex,window_p_pitch,window_p_speed,window_clean,"
              "window_trends_pass,window_stable\n",
              o.f);
        for (int k = 0; k < log->count; k++) {
            const stride_record *r = &log->strides[k];
            stability_report w;
            int st = (from >= 0 && k >= from) ? recovery_window(log, k, a.window, 1, &w) : -1;
            fprintf(o.f, "%d,%d,%.5f,%.5f,%.5f,%.5f,%.4f,%.5f,%d,", k,
                    from >= 0 ? k - from : k - log->count, r->t_start, r->duration,
                    r->duration > 0 ? 1.0 / r->duration : NAN, r->apex_height,
                    DEG * r->pitch_at_touchdown, r->mean_speed, r->clean);
            if (st >= 0)
                fprintf(o.f, "%.4g,%.4g,%.4g,%d,%d,%d\n", w.apex.p_value, w.pitch.p_value,
                        w.speed.p_value, w.clean_cycles, w.stable, st);
            else
                fputs("nan,nan,nan,-1,-1,-1\n", o.f);
        }
        rc = out_file_commit(&o, err, sizeof err);
    }
    if (rc == 0 && (rc = out_file_open(&o, a.out, "disturb_summary.csv", err, sizeof err)) == 0) {
        out_provenance(o.f, argc, argv, head);
        fprintf(o.f,
                "# recovery_cycle: the first cycle (0 = first after the cut) of the first stable\n"
                "# window (strict: no trend, every cycle clean); recovery_time_s its start;\n"
                "# *_paper: the same by the paper's test alone (no trend); -1 / nan: none within\n"
                "# %d cycles.\n"
                "# frequency_before_hz: the (up to) 5 cycles before the cut; frequency_after_hz:\n"
                "# the stable window. paper_*: Fig. 7 (cut at 3 s, new limit cycle at 8 s, about\n"
                "# 10 cycles later) [paper].\n",
                a.max_cycles);
        fputs("speed_m_s,k_before_n_per_m,k_after_n_per_m,cut_fraction,cut_requested_s,"
              "cut_time_s,first_cycle_after_cut_s,recovered,recovery_cycle,recovery_time_s,"
              "recovered_paper,recovery_cycle_paper,recovery_time_paper_s,"
              "frequency_before_hz,frequency_after_hz,fell,fell_time_s,paper_cut_time_s,"
              "paper_recovery_time_s,paper_recovery_cycles\n",
              o.f);
        fprintf(o.f, "%g,%g,%g,%.4f,%g,", cut.gait.speed, cut.ground.k_z, a.k_after,
                1.0 - a.k_after / cut.ground.k_z, a.cut_time);
        print_number(o.f, t_change);
        fputc(',', o.f);
        print_number(o.f, from >= 0 ? log->strides[from].t_start : NAN);
        fprintf(o.f, ",%d,%d,", k_rec >= 0, k_rec >= 0 ? k_rec - from : -1);
        print_number(o.f, k_rec >= 0 ? log->strides[k_rec].t_start : NAN);
        fprintf(o.f, ",%d,%d,", k_paper >= 0, k_paper >= 0 ? k_paper - from : -1);
        print_number(o.f, k_paper >= 0 ? log->strides[k_paper].t_start : NAN);
        fputc(',', o.f);
        print_number(o.f, f_before);
        fputc(',', o.f);
        print_number(o.f, f_after);
        fprintf(o.f, ",%d,", fell);
        print_number(o.f, fell ? rc_cut.result.t_end : NAN);
        fprintf(o.f, ",%g,%g,%d\n", REF_DISTURB_TIME, REF_RECOVERY_TIME, REF_RECOVERY_CYCLES);
        rc = out_file_commit(&o, err, sizeof err);
    }
    if (rc != 0) {
        fprintf(stderr, "horse disturb: %s\n", err);
        run_record_free(&rc_cut);
        run_record_free(&rc_plain);
        return HORSE_EXIT_FAILURE;
    }
    if (k_rec >= 0)
        printf("disturb: %s: cut at t = %.3f s; new stable limit cycle from cycle %d after the cut "
               "(t = %.2f s; paper: about 10, t = 8 s); stride frequency %.3f -> %.3f Hz\n",
               a.gait, t_change, k_rec - from, log->strides[k_rec].t_start, f_before, f_after);
    else
        fprintf(stderr, "horse disturb: %s: warning: cut at t = %.3f s; %s\n", a.gait, t_change,
                fell ? "the horse fell" : "no strict stable window within --max-cycles");
    if (k_rec < 0 && k_paper >= 0)
        fprintf(stderr, "horse disturb: %s: the paper's test alone: new limit cycle from cycle %d "
                        "(t = %.2f s)\n",
                a.gait, k_paper - from, log->strides[k_paper].t_start);
    run_record_free(&rc_cut);
    run_record_free(&rc_plain);
    return HORSE_EXIT_OK;
}
