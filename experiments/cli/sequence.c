/* `horse sequence`: the paper's Fig. 6 (the galloping sequence (a)-(i)) as
 * stick figures of one simulated stride, and the frames of an animation of
 * that stride. */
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
#include "reference.h"
#include "run_record.h"
#include "stick_figure.h"

#define DEG (180.0 / 3.14159265358979323846)
#define X_MIN (-1.0)            /* m, drawn range around the back pin */
#define X_MAX 1.6


typedef struct seq_args {
    const char *gait, *out;
    const char *sets[CLI_MAX_SETS];
    int n_sets;
    int frames;
    double transient, rate, t_end;
    int help;
} seq_args;

#define ARG(field) offsetof(seq_args, field)

static const opt sequence_opts[] = {
    { "--out", OPT_STRING, ARG(out), 0, 0, 0, "DIR", "a directory", NULL,
      "output directory (created if missing)" },
    { "--transient", OPT_NUMBER, ARG(transient), 0, 1e5, 0, "S", "a time", "s",
      "the cycle starts at or after S seconds (default 5)" },
    { "--frames", OPT_INTEGER, ARG(frames), 2, 10000, 0, "N", "a whole number", NULL,
      "animation frames over the cycle (default 45)" },
    { "--rate", OPT_NUMBER, ARG(rate), 100, 1e5, 0, "HZ", "a rate", "Hz",
      "samples per second of the run (default 1000)" },
    { "--time", OPT_NUMBER, ARG(t_end), 1e-3, 1e5, 0, "S", "a time", "s",
      "longest run (default transient + 10 s)" },
    { "--set", OPT_SET, 0, 0, 0, 0, "S.K=V", NULL, NULL,
      "override one gait-file key (repeatable)" },
    { "--help", OPT_HELP, ARG(help), 0, 0, 0, NULL, NULL, NULL, "this text" },
};

static void sequence_epilog(FILE *f)
{
    fprintf(f,
            "\n"
            "Files in DIR (CSV, '#' comment lines, then a header row; written to a\n"
            "temporary file and renamed):\n"
            "  sequence.csv: one row per phase: frame (0-8), label (a-i), t_s, t_rel_ms\n"
            "    (after hind1's touchdown), com_x_m, com_z_m, pitch_deg, back_deg, neck_deg,\n"
            "    and per limb L: L_contact, L_phase (0 swing, 1 retract, 2 hold, 3 stance),\n"
            "    L_trunk_deg, L_vertical_deg, L_length_m, L_torque_nm (+ protracting),\n"
            "    L_torque_sign (-1 retracting, 0 below %g N m, +1 protracting)\n"
            "  sequence_segments.csv: the stick figures: frame, part (0 trunk, 1 leg in\n"
            "    stance, 2 leg in the air, 3 torque arc, 4 its arrow head, 5 ground),\n"
            "    color (1-4 hind1 hind2 fore1 fore2, 5 trunk, 6 ground), x1_m, z1_m, x2_m,\n"
            "    z2_m; x relative to the frame's back pin, from %g to %g m; an arc around a\n"
            "    hip or shoulder turns counter-clockwise (horse running to the right) for a\n"
            "    protracting torque, clockwise for a retracting one\n"
            "  animation.csv, animation_segments.csv: the same for the N frames\n"
            "\n"
            "exit status: 0 done, 2 bad input, 3 the horse fell first, 4 no clean cycle\n"
            "within --time, 1 other failure, 130 interrupted.\n",
            STICK_TORQUE_MIN, X_MIN, X_MAX);
}

static const opt_command sequence_command = {
    "sequence",
    "usage: horse sequence GAIT.ini --out DIR [--transient S] [--frames N]\n"
    "                      [--rate HZ] [--time S] [--set section.key=value]...\n"
    "\n"
    "The data of the paper's Fig. 6: the first clean cycle (hind1 touchdown to the\n"
    "next, each limb landing once from retraction in gallop order) that starts\n"
    "after the transient, drawn at the nine phases the caption names:\n"
    "  a  aerial phase, limbs protracted: halfway from the last foot off to the\n"
    "     start of hind1's retraction\n"
    "  b  hind1 starts retracting (its clock fires)\n"
    "  c  hind1 lands\n"
    "  d  hind1 is perpendicular to the rump: hind2 starts retracting\n"
    "  e  fore1 starts retracting (37 ms after hind1)\n"
    "  f  fore1 lands\n"
    "  g  fore1 is perpendicular to the body: fore2 starts retracting\n"
    "  h  fore2 lands\n"
    "  i  fore1 lifts off (the limbs shorten and protract)\n"
    "Each phase is the first sample at or after its event. The order of the\n"
    "events is the model's own; times are given so that a reader can see where it\n"
    "differs from the caption's. Also writes N frames evenly spaced over the same\n"
    "cycle, for an animation.\n"
    "\n",
    NULL,
    NULL, sequence_epilog,
    sequence_opts, sizeof sequence_opts / sizeof sequence_opts[0],
    ARG(gait), 1, "gait file", ARG(sets), ARG(n_sets), 0,
};

void usage_sequence(FILE *f)
{
    opt_usage(&sequence_command, f);
}

static int parse_args(int argc, char **argv, seq_args *a)
{
    memset(a, 0, sizeof *a);
    a->frames = 45;
    a->transient = 5.0;
    a->rate = 1000.0;
    int n_gaits;
    int rc = opt_parse(&sequence_command, a, argc, argv, &n_gaits);
    if (rc)
        return rc;
    if (a->help)
        return HORSE_EXIT_OK;
    if (!a->gait)
        return opt_bad_usage(&sequence_command, "%s", "no gait file given");
    if (!a->out)
        return opt_bad_usage(&sequence_command, "%s", "--out DIR is required");
    if (a->t_end == 0)
        a->t_end = a->transient + 10.0;
    return HORSE_EXIT_OK;
}

static const char *const limb_name[LIMB_COUNT] = { "hind1", "hind2", "fore1", "fore2" };

/* Stop once a clean stride after the transient has closed (and the next one
 * has begun, so that its events are all in). */
static int clean_found(const run_record *r, void *user)
{
    const double *transient = user;
    for (int k = r->log->count - 1; k >= 0 && r->log->strides[k].t_start >= *transient; k--)
        if (r->log->strides[k].clean)
            return 1;
    return 0;
}

typedef struct phase_def {
    const char *label, *what;
} phase_def;

static const phase_def phase_defs[9] = {
    { "a", "aerial phase" },
    { "b", "hind1 starts retracting" },
    { "c", "hind1 lands" },
    { "d", "hind1 perpendicular: hind2 retracts" },
    { "e", "fore1 starts retracting" },
    { "f", "fore1 lands" },
    { "g", "fore1 perpendicular: fore2 retracts" },
    { "h", "fore2 lands" },
    { "i", "fore1 lifts off" },
};

static int torque_sign(double tau)
{
    return fabs(tau) < STICK_TORQUE_MIN ? 0 : tau > 0 ? 1 : -1;
}

static void state_header(FILE *f, int with_label)
{
    fprintf(f, "frame,%st_s,t_rel_ms,com_x_m,com_z_m,pitch_deg,back_deg,neck_deg",
            with_label ? "label," : "");
    for (int i = 0; i < LIMB_COUNT; i++) {
        const char *L = limb_name[i];
        fprintf(f, ",%s_contact,%s_phase,%s_trunk_deg,%s_vertical_deg,%s_length_m,%s_torque_nm,"
                   "%s_torque_sign",
                L, L, L, L, L, L, L);
    }
    fputc('\n', f);
}

static void state_row(FILE *f, int frame, const char *label, const horse_sample *s, double t0)
{
    fprintf(f, "%d,", frame);
    if (label)
        fprintf(f, "%s,", label);
    fprintf(f, "%.6f,%.3f,%.5f,%.5f,%.4f,%.4f,%.4f", s->t, 1e3 * (s->t - t0), s->com_x, s->com_z,
            DEG * s->pitch, DEG * s->back_angle, DEG * s->neck_angle);
    for (int i = 0; i < LIMB_COUNT; i++)
        fprintf(f, ",%d,%d,%.4f,%.4f,%.5f,%.3f,%d", s->contact[i], s->phase[i],
                DEG * s->angle[i], DEG * s->angle_vertical[i], s->length[i], s->hip_torque[i],
                torque_sign(s->hip_torque[i]));
    fputc('\n', f);
}

int cmd_sequence(int argc, char **argv)
{
    seq_args a;
    int rc = parse_args(argc, argv, &a);
    if (rc != HORSE_EXIT_OK || a.help) {
        if (a.help)
            usage_sequence(stdout);
        return rc;
    }
    horse_config cfg;
    rc = cli_load_config("sequence", a.gait, a.sets, a.n_sets, 1.0 / a.rate, &cfg);
    if (rc)
        return rc;
    char err[1024];
    if (out_mkdir(a.out, err, sizeof err) != 0) {
        fprintf(stderr, "horse sequence: %s\n", err);
        return HORSE_EXIT_FAILURE;
    }

    interrupt_install();
    run_record rec;
    if (run_record_init(&rec, 1) != 0) {
        fprintf(stderr, "horse sequence: out of memory\n");
        return HORSE_EXIT_FAILURE;
    }
    rec.stop = clean_found;
    rec.stop_user = &a.transient;
    rc = run_record_run(&rec, &cfg, a.t_end, err, sizeof err);
    if (rc) {
        if (rc == HORSE_EXIT_FAILURE)
            fprintf(stderr, "horse sequence: %s: %s\n", a.gait, err);
        else
            fprintf(stderr, "horse sequence: interrupted\n");
        run_record_free(&rec);
        return rc;
    }
    int k = -1;
    for (int j = run_record_first_stride(&rec, a.transient); j >= 0 && j < rec.log->count; j++)
        if (rec.log->strides[j].clean) {
            k = j;
            break;
        }
    if (k < 0) {
        int fell = rec.result.status == HORSE_FELL;
        fprintf(stderr, "horse sequence: %s: no clean cycle after %g s%s%s\n", a.gait,
                a.transient, fell ? "; the horse fell: " : " within --time",
                fell ? rec.result.reason : "");
        run_record_free(&rec);
        return fell ? HORSE_EXIT_FELL : HORSE_EXIT_UNSTABLE;
    }
    const stride_record *r = &rec.log->strides[k];
    double T0 = r->t_start, td[LIMB_COUNT], ret[LIMB_COUNT];
    for (int i = 0; i < LIMB_COUNT; i++) {
        td[i] = T0 + r->touchdown_time[i];
        ret[i] = T0 + r->retract_time[i];
    }
    double aerial = run_record_aerial_start(&rec, T0);
    double t_a;
    if (isfinite(aerial) && ret[LIMB_HIND1] > aerial)
        t_a = aerial + 0.5 * (ret[LIMB_HIND1] - aerial);
    else if (isfinite(aerial))
        t_a = aerial + 0.5 * (T0 - aerial);
    else
        t_a = ret[LIMB_HIND1] - 0.02;
    double t_i = run_record_last_event(&rec, HORSE_EV_LIFTOFF, LIMB_FORE1, td[LIMB_FORE1],
                                       r->t_end);
    if (!isfinite(t_i))         /* fore1 still down at the cycle's end: its debounced lift-off */
        t_i = run_record_first_event(&rec, HORSE_EV_STANCE_END, LIMB_FORE1, td[LIMB_FORE1],
                                     r->t_end + 1.0);
    double times[9] = { t_a, ret[LIMB_HIND1], T0, ret[LIMB_HIND2], ret[LIMB_FORE1],
                        td[LIMB_FORE1], ret[LIMB_FORE2], td[LIMB_FORE2], t_i };
    const horse_sample *at[9];
    double worst = 0;
    for (int p = 0; p < 9; p++) {
        size_t j = isfinite(times[p]) ? run_record_sample_at(&rec, times[p]) : rec.n_samples;
        if (j >= rec.n_samples) {
            fprintf(stderr, "horse sequence: %s: phase (%s) %s has no sample\n", a.gait,
                    phase_defs[p].label, phase_defs[p].what);
            run_record_free(&rec);
            return HORSE_EXIT_FAILURE;
        }
        at[p] = &rec.samples[j];
        worst = fmax(worst, stick_leg_error(&cfg.body, at[p]));
    }
    if (worst > 1e-3)
        fprintf(stderr, "horse sequence: warning: the drawn legs differ from the leg lengths "
                        "by up to %.3g m\n",
                worst);

    char head[1024];
    snprintf(head, sizeof head,
             "gait: %s (speed %g m/s); stride %d of the run, t = %.4f-%.4f s, the first clean\n"
             "cycle after %g s; samples every %.3g ms; t_rel is time after hind1's touchdown (c)",
             a.gait, cfg.gait.speed, k, r->t_start, r->t_end, a.transient,
             1e3 * cfg.sim.output_interval);

    out_file o;
    rc = out_file_open(&o, a.out, "sequence.csv", err, sizeof err);
    if (rc == 0) {
        out_provenance(o.f, argc, argv, head);
        fputs("# Fig. 6 phases (a)-(i) (Herr & McMahon 2001, Fig. 6 caption):\n", o.f);
        for (int p = 0; p < 9; p++)
            fprintf(o.f, "#   (%s) %s: event at t = %.4f s\n", phase_defs[p].label,
                    phase_defs[p].what, times[p]);
        fputs("# angles in degrees, + foot forward / nose up; torques + protracting\n", o.f);
        state_header(o.f, 1);
        for (int p = 0; p < 9; p++)
            state_row(o.f, p, phase_defs[p].label, at[p], T0);
        rc = out_file_commit(&o, err, sizeof err);
    }
    if (rc == 0 && (rc = out_file_open(&o, a.out, "sequence_segments.csv", err, sizeof err)) == 0) {
        out_provenance(o.f, argc, argv, head);
        fputs("# stick figures of the phases (a)-(i) = frames 0-8; x relative to each frame's back pin\n",
              o.f);
        stick_header(o.f);
        for (int p = 0; p < 9; p++)
            stick_write(o.f, p, &cfg.body, at[p], X_MIN, X_MAX);
        rc = out_file_commit(&o, err, sizeof err);
    }
    double dt = r->duration / a.frames;
    if (rc == 0 && (rc = out_file_open(&o, a.out, "animation.csv", err, sizeof err)) == 0) {
        out_provenance(o.f, argc, argv, head);
        fprintf(o.f, "# %d animation frames, one every %.4f s over the cycle\n", a.frames, dt);
        state_header(o.f, 0);
        for (int j = 0; j < a.frames; j++) {
            size_t q = run_record_sample_at(&rec, T0 + j * dt);
            if (q >= rec.n_samples)
                q = rec.n_samples - 1;
            state_row(o.f, j, NULL, &rec.samples[q], T0);
        }
        rc = out_file_commit(&o, err, sizeof err);
    }
    if (rc == 0 && (rc = out_file_open(&o, a.out, "animation_segments.csv", err, sizeof err)) == 0) {
        out_provenance(o.f, argc, argv, head);
        fprintf(o.f, "# stick figures of the %d animation frames; x relative to each frame's back pin\n",
                a.frames);
        stick_header(o.f);
        for (int j = 0; j < a.frames; j++) {
            size_t q = run_record_sample_at(&rec, T0 + j * dt);
            if (q >= rec.n_samples)
                q = rec.n_samples - 1;
            stick_write(o.f, j, &cfg.body, &rec.samples[q], X_MIN, X_MAX);
        }
        rc = out_file_commit(&o, err, sizeof err);
    }
    if (rc != 0) {
        fprintf(stderr, "horse sequence: %s\n", err);
        run_record_free(&rec);
        return HORSE_EXIT_FAILURE;
    }
    printf("sequence: %s: stride %d (t = %.3f s), phases at t_rel (ms):", a.gait, k, T0);
    for (int p = 0; p < 9; p++)
        printf(" %s %+.0f", phase_defs[p].label, 1e3 * (at[p]->t - T0));
    printf("\n");
    run_record_free(&rec);
    return HORSE_EXIT_OK;
}
