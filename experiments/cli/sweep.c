/* `horse sweep`: the numbers of Figs. 8-9 and of the tables, one run per
 * gait: stride frequency and length, Froude number, contact time, the
 * Kram & Taylor cost of transport, leg stiffness (eq. 3), and what the
 * paper's ground hides (penetration, peak forces, friction needed). */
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
#include "stability.h"

#define OUTPUT_INTERVAL 0.002   /* s, as horse check */
/* ms after any touchdown left out of F_max; a literal, so --help can name it. */
#define IMPACT_WINDOW_MS 5
#define IMPACT_WINDOW (IMPACT_WINDOW_MS / 1e3)   /* s, exactly 0.005 */
#define ALPHA 0.05


#define MAX_GAITS 64

typedef struct sweep_args {
    const char *gaits[MAX_GAITS];
    int n_gaits;
    const char *out;
    const char *sets[CLI_MAX_SETS];
    int n_sets;
    int cycles;
    double transient, t_end;
    int help;
} sweep_args;

#define ARG(field) offsetof(sweep_args, field)

static const opt sweep_opts[] = {
    { "--out", OPT_STRING, ARG(out), 0, 0, 0, "FILE.csv", "a file name", NULL,
      "one row per gait (written to a temporary file, renamed)" },
    { "--cycles", OPT_INTEGER, ARG(cycles), STABILITY_MIN_CYCLES, STABILITY_MAX_CYCLES, 0, "N", "a whole number", NULL,
      "cycles measured (default " CLI_STR(STABILITY_CYCLES) ")" },
    { "--transient", OPT_NUMBER, ARG(transient), 0, 1e5, 0, "S", "a time", "s",
      "skip cycles starting before S seconds (default " CLI_STR(STABILITY_TRANSIENT_S) ")" },
    { "--time", OPT_NUMBER, ARG(t_end), 1e-3, 1e5, 0, "S", "a time", "s",
      "longest run (default " STABILITY_RUN_LENGTH_TEXT ")" },
    { "--set", OPT_SET, 0, 0, 0, 0, "S.K=V", NULL, NULL,
      "override one key in every gait (repeatable)" },
    { "--help", OPT_HELP, ARG(help), 0, 0, 0, NULL, NULL, NULL, "this text" },
};

static const opt_command sweep_command = {
    "sweep",
    "usage: horse sweep GAIT.ini... --out FILE.csv [--cycles N] [--transient S]\n"
    "                   [--time S] [--set section.key=value]...\n"
    "\n"
    "One run per gait file; over the N cycles (hind1 touchdown to the next) that\n"
    "start after the transient (as `horse check` tests them) it measures:\n"
    "  stride frequency (cycles / their time), stride length s (centre-of-mass\n"
    "  travel a cycle) and s / l0 with l0 the leg's rest length, the Froude number\n"
    "  U = u / sqrt(g l0) and Alexander's s / l0 = 2.3 U^0.6 [lit] at it;\n"
    "  t_c, the mean time a foot is in the ground a cycle (over the four limbs);\n"
    "  the cost of transport C_o / (t_c u) (Kram & Taylor 1990, the paper's eq. A2)\n"
    "  with C_o from the paper's Table 1 interpolated at u (0.174, 0.183, 0.186 J/N\n"
    "  at 5.2, 6.8, 7.4 m/s; beyond them the nearest segment extended), and the\n"
    "  C_o that would make it equal the horse reference (Taylor et al. 1982's\n"
    "  0.53 M^-0.316 ml O2/(kg m) at 20.1 J/ml, over g, at the model's mass M\n"
    "  [memory, derived]);\n"
    "  k_leg = F_max / delta_l (eq. 3): F_max the peak of the total vertical ground\n"
    "  force in the cycle, impacts (the " CLI_STR(IMPACT_WINDOW_MS) " ms after any touchdown) left out,\n"
    "  delta_l the mean compression (rest length - length) of the legs in the\n"
    "  ground at that instant; also k_vert = F_max / the centre of mass's drop\n"
    "  from the cycle's first touchdown to its lowest point;\n"
    "  the deepest foot penetration, the peak vertical force of each foot in body\n"
    "  weights, and the largest |Fx| / Fz of each stance (Fz > 10 % of body\n"
    "  weight): the friction coefficient the no-slip ground supplies;\n"
    "  the hip and shoulder work of each limb a cycle (+ thrust, - brake);\n"
    "  the aerial phases: gathered, in mid-stride, and between hind and fore\n"
    "  contacts (the paper's footnote 6);\n"
    "  the paper's stability test (footnote 5) and the clean cycles among the N.\n"
    "\n",
    "\n"
    "Columns (units in the names; means over the cycles unless max_): gait, speed\n"
    "(the gait's target), mean_speed, cycles, clean_cycles, stable, p_apex, p_pitch,\n"
    "p_speed, stride_frequency_hz, stride_duration_sd_s, stride_length_m, leg_length_m,\n"
    "relative_stride_length, froude, alexander_relative_stride_length,\n"
    "contact_time_s, contact_time_L_s, aerial_time_s, co_table1_j_per_n,\n"
    "cost_of_transport, horse_cost_of_transport, co_match_horse_j_per_n,\n"
    "k_leg_n_per_m, k_leg_sd_n_per_m, stance_legs_at_fmax, f_max_bw, k_vert_n_per_m,\n"
    "penetration_cm, max_penetration_cm, peak_fz_L_bw, max_peak_fz_bw, friction_L,\n"
    "max_friction, work_hip_L_j, body_mass_kg (L: hind1 hind2 fore1 fore2);\n"
    "over the clean cycles: aerial_gathered_s (last lift-off to the next hind1\n"
    "touchdown), aerial_second_s (the rest of the aerial time: all feet off in\n"
    "mid-stride), hind_fore_gap_s and max_hind_fore_gap_s (fore1's touchdown\n"
    "minus the moment both hind feet are off: > 0 is the aerial phase between\n"
    "hind and fore contacts of the paper's footnote 6, < 0 their overlap).\n"
    "\n"
    "exit status: 0 done, 2 bad input, 3 a horse fell before N cycles, 4 fewer than\n"
    "N cycles within --time, 1 other failure, 130 interrupted.\n",
    NULL, NULL,
    sweep_opts, sizeof sweep_opts / sizeof sweep_opts[0],
    ARG(gaits), MAX_GAITS, "gait file", ARG(sets), ARG(n_sets), 0,
};

void usage_sweep(FILE *f)
{
    opt_usage(&sweep_command, f);
}

static int parse_args(int argc, char **argv, sweep_args *a)
{
    memset(a, 0, sizeof *a);
    a->cycles = STABILITY_CYCLES;
    a->transient = STABILITY_TRANSIENT_S;
    int rc = opt_parse(&sweep_command, a, argc, argv, &a->n_gaits);
    if (rc)
        return rc;
    if (a->help)
        return HORSE_EXIT_OK;
    if (a->n_gaits == 0)
        return opt_bad_usage(&sweep_command, "%s", "no gait file given");
    if (!a->out)
        return opt_bad_usage(&sweep_command, "%s", "--out FILE.csv is required");
    if (a->t_end == 0)
        a->t_end = stability_run_length(a->transient, a->cycles);
    return HORSE_EXIT_OK;
}

static const char *const limb_name[LIMB_COUNT] = { "hind1", "hind2", "fore1", "fore2" };

typedef struct stop_ctx {
    double transient;
    int cycles;
} stop_ctx;

static int enough(const run_record *r, void *user)
{
    const stop_ctx *x = user;
    int first = run_record_first_stride(r, x->transient);
    return (first >= 0 && r->log->count - first >= x->cycles) || r->log->count >= STRIDE_MAX;
}

typedef struct sweep_row {
    char gait[256];
    double speed, mean_speed;
    int cycles, clean, stable;
    double p_apex, p_pitch, p_speed;
    double frequency, duration_sd, stride_length, leg_length, relative_stride, froude, alexander;
    double contact_time, contact_limb[LIMB_COUNT], aerial_time;
    /* s, over the clean cycles (stride_aerial_phases); NAN if none */
    double aerial_gathered, aerial_second, hind_fore_gap, max_hind_fore_gap;
    double co_table1, cot, cot_horse, co_match;
    double k_leg, k_leg_sd, stance_legs, f_max_bw, k_vert;
    double penetration, max_penetration;                 /* m */
    double peak_fz[LIMB_COUNT], max_peak_fz;             /* body weights */
    double friction[LIMB_COUNT], max_friction;
    double work_hip[LIMB_COUNT];
    double mass;
} sweep_row;

static double get_com_z(const horse_sample *s, int limb)
{
    (void)limb;
    return s->com_z;
}

/* Eq. 3 for one cycle: F_max (N), the mean compression of the stance legs
 * at it (m), their number, and the centre of mass's drop (m). */
static void leg_stiffness(const run_record *rec, const stride_record *r, double l0, double *f_max,
                          double *dl, int *n_stance, double *dy)
{
    *f_max = 0;
    *dl = NAN;
    *n_stance = 0;
    double z0 = run_record_interp(rec, r->t_start, get_com_z, 0), z_min = z0;
    size_t e = 0;
    double last_td = -1e9;
    for (size_t j = run_record_sample_at(rec, r->t_start);
         j < rec->n_samples && rec->samples[j].t < r->t_end; j++) {
        const horse_sample *s = &rec->samples[j];
        for (; e < rec->n_events && rec->events[e].t <= s->t; e++)
            if (rec->events[e].kind == HORSE_EV_TOUCHDOWN)
                last_td = rec->events[e].t;
        int any = 0;
        double fz = 0;
        for (int i = 0; i < LIMB_COUNT; i++) {
            fz += s->fz[i];
            any |= s->contact[i];
        }
        if (any && s->com_z < z_min)
            z_min = s->com_z;
        if (s->t - last_td < IMPACT_WINDOW || fz <= *f_max)
            continue;
        double sum = 0;
        int n = 0;
        for (int i = 0; i < LIMB_COUNT; i++)
            if (s->contact[i]) {
                sum += l0 - s->length[i];
                n++;
            }
        if (n == 0)
            continue;
        *f_max = fz;
        *dl = sum / n;
        *n_stance = n;
    }
    *dy = z0 - z_min;
}

static int measure(const sweep_args *a, const char *gait, sweep_row *row, char *err,
                   size_t errlen)
{
    horse_config cfg;
    int rc = cli_load_config("sweep", gait, a->sets, a->n_sets, OUTPUT_INTERVAL, &cfg);
    if (rc)
        return rc;
    run_record rec;
    if (run_record_init(&rec, 1) != 0) {
        snprintf(err, errlen, "out of memory");
        return HORSE_EXIT_FAILURE;
    }
    stop_ctx sc = { a->transient, a->cycles };
    rec.stop = enough;
    rec.stop_user = &sc;
    rc = run_record_run(&rec, &cfg, a->t_end, err, errlen);
    if (rc) {
        run_record_free(&rec);
        return rc;
    }
    int first = run_record_first_stride(&rec, a->transient);
    int n = first < 0 ? 0 : rec.log->count - first;
    if (n < a->cycles) {
        int fell = rec.result.status == HORSE_FELL;
        snprintf(err, errlen, "%s: only %d cycles after %g s%s%s", gait, n, a->transient,
                 fell ? "; the horse fell: " : " within --time", fell ? rec.result.reason : "");
        run_record_free(&rec);
        return fell ? HORSE_EXIT_FELL : HORSE_EXIT_UNSTABLE;
    }
    n = a->cycles;

    memset(row, 0, sizeof *row);
    cli_gait_stem(gait, row->gait, sizeof row->gait);
    row->speed = cfg.gait.speed;
    row->cycles = n;
    row->mass = rec.mass;
    double g = cfg.body.gravity, bw = rec.body_weight, l0 = cfg.control.leg_rest_length;
    stability_report rep;
    if (stability_assess(rec.log, first, n, ALPHA, &rep) == 0) {
        row->p_apex = rep.apex.p_value;
        row->p_pitch = rep.pitch.p_value;
        row->p_speed = rep.speed.p_value;
        row->clean = rep.clean_cycles;
        row->stable = rep.stable && rep.clean_cycles == n;
    }
    double time = 0, length = 0, k_sum = 0, k_sq = 0, legs = 0, fsum = 0, kv = 0;
    int k_n = 0, kv_n = 0, n_clean = 0;
    row->max_peak_fz = row->max_friction = 0;
    for (int k = first; k < first + n; k++) {
        const stride_record *r = &rec.log->strides[k];
        time += r->duration;
        length += r->length;
        double tc = 0;
        for (int i = 0; i < LIMB_COUNT; i++) {
            tc += r->contact_time[i] / LIMB_COUNT;
            row->contact_limb[i] += r->contact_time[i] / n;
            row->peak_fz[i] += r->peak_fz[i] / bw / n;
            row->max_peak_fz = fmax(row->max_peak_fz, r->peak_fz[i] / bw);
            row->friction[i] += r->peak_friction[i] / n;
            row->max_friction = fmax(row->max_friction, r->peak_friction[i]);
            row->work_hip[i] += r->work_hip[i] / n;
        }
        row->contact_time += tc / n;
        row->aerial_time += r->aerial_time / n;
        double ag, as, gap;
        if (stride_aerial_phases(r, &ag, &as, &gap) == 0) {
            row->aerial_gathered += ag;
            row->aerial_second += as;
            row->hind_fore_gap += gap;
            row->max_hind_fore_gap = n_clean ? fmax(row->max_hind_fore_gap, gap) : gap;
            n_clean++;
        }
        row->penetration += r->max_penetration / n;
        row->max_penetration = fmax(row->max_penetration, r->max_penetration);
        double f, dl, dy;
        int ns;
        leg_stiffness(&rec, r, l0, &f, &dl, &ns, &dy);
        if (ns > 0 && dl > 0) {
            double kk = f / dl;
            k_sum += kk;
            k_sq += kk * kk;
            k_n++;
            legs += ns;
            fsum += f / bw;
            if (dy > 0) {
                kv += f / dy;
                kv_n++;
            }
        }
    }
    if (n_clean > 0) {
        row->aerial_gathered /= n_clean;
        row->aerial_second /= n_clean;
        row->hind_fore_gap /= n_clean;
    } else {
        row->aerial_gathered = row->aerial_second = row->hind_fore_gap = NAN;
        row->max_hind_fore_gap = NAN;
    }
    row->mean_speed = length / time;
    row->frequency = n / time;
    row->duration_sd = stride_duration_sd(rec.log, first, n);
    row->stride_length = length / n;
    row->leg_length = l0;
    row->relative_stride = row->stride_length / l0;
    row->froude = row->mean_speed / sqrt(g * l0);
    row->alexander = ref_alexander_relative_stride(row->froude);
    row->co_table1 = ref_table1_co_at(row->mean_speed);
    row->cot = row->co_table1 / (row->contact_time * row->mean_speed);
    row->cot_horse = ref_horse_cost_of_transport(rec.mass, g);
    row->co_match = row->cot_horse * row->contact_time * row->mean_speed;
    if (k_n > 0) {
        row->k_leg = k_sum / k_n;
        row->k_leg_sd = k_n > 1 ? sqrt(fmax(0, (k_sq - k_n * row->k_leg * row->k_leg) / (k_n - 1)))
                                : NAN;
        row->stance_legs = legs / k_n;
        row->f_max_bw = fsum / k_n;
        row->k_vert = kv_n > 0 ? kv / kv_n : NAN;
    } else {
        row->k_leg = row->k_leg_sd = row->stance_legs = row->f_max_bw = row->k_vert = NAN;
    }
    run_record_free(&rec);
    return 0;
}

static void num(FILE *f, double v)
{
    if (isfinite(v))
        fprintf(f, ",%.6g", v);
    else
        fputs(",nan", f);
}

static void write_header(FILE *f)
{
    fputs("gait,speed_m_s,mean_speed_m_s,cycles,clean_cycles,stable,p_apex,p_pitch,p_speed,"
          "stride_frequency_hz,stride_duration_sd_s,stride_length_m,leg_length_m,"
          "relative_stride_length,froude,alexander_relative_stride_length,contact_time_s",
          f);
    for (int i = 0; i < LIMB_COUNT; i++)
        fprintf(f, ",contact_time_%s_s", limb_name[i]);
    fputs(",aerial_time_s,co_table1_j_per_n,cost_of_transport,horse_cost_of_transport,"
          "co_match_horse_j_per_n,k_leg_n_per_m,k_leg_sd_n_per_m,stance_legs_at_fmax,f_max_bw,"
          "k_vert_n_per_m,penetration_cm,max_penetration_cm",
          f);
    for (int i = 0; i < LIMB_COUNT; i++)
        fprintf(f, ",peak_fz_%s_bw", limb_name[i]);
    fputs(",max_peak_fz_bw", f);
    for (int i = 0; i < LIMB_COUNT; i++)
        fprintf(f, ",friction_%s", limb_name[i]);
    fputs(",max_friction", f);
    for (int i = 0; i < LIMB_COUNT; i++)
        fprintf(f, ",work_hip_%s_j", limb_name[i]);
    fputs(",body_mass_kg,aerial_gathered_s,aerial_second_s,hind_fore_gap_s,"
          "max_hind_fore_gap_s\n", f);
}

static void write_row(FILE *f, const sweep_row *r)
{
    fprintf(f, "%s,%g", r->gait, r->speed);
    num(f, r->mean_speed);
    fprintf(f, ",%d,%d,%d", r->cycles, r->clean, r->stable);
    double v1[] = { r->p_apex, r->p_pitch, r->p_speed, r->frequency, r->duration_sd,
                    r->stride_length, r->leg_length, r->relative_stride, r->froude, r->alexander,
                    r->contact_time };
    for (size_t j = 0; j < sizeof v1 / sizeof v1[0]; j++)
        num(f, v1[j]);
    for (int i = 0; i < LIMB_COUNT; i++)
        num(f, r->contact_limb[i]);
    double v2[] = { r->aerial_time, r->co_table1, r->cot, r->cot_horse, r->co_match, r->k_leg,
                    r->k_leg_sd, r->stance_legs, r->f_max_bw, r->k_vert, 100.0 * r->penetration,
                    100.0 * r->max_penetration };
    for (size_t j = 0; j < sizeof v2 / sizeof v2[0]; j++)
        num(f, v2[j]);
    for (int i = 0; i < LIMB_COUNT; i++)
        num(f, r->peak_fz[i]);
    num(f, r->max_peak_fz);
    for (int i = 0; i < LIMB_COUNT; i++)
        num(f, r->friction[i]);
    num(f, r->max_friction);
    for (int i = 0; i < LIMB_COUNT; i++)
        num(f, r->work_hip[i]);
    num(f, r->mass);
    num(f, r->aerial_gathered);
    num(f, r->aerial_second);
    num(f, r->hind_fore_gap);
    num(f, r->max_hind_fore_gap);
    fputc('\n', f);
}

int cmd_sweep(int argc, char **argv)
{
    sweep_args a;
    int rc = parse_args(argc, argv, &a);
    if (rc != HORSE_EXIT_OK || a.help) {
        if (a.help)
            usage_sweep(stdout);
        return rc;
    }
    if (cli_check_output("sweep", a.gaits, a.n_gaits, NULL, a.out))
        return HORSE_EXIT_BAD_INPUT;
    interrupt_install();
    sweep_row *rows = calloc((size_t)a.n_gaits, sizeof *rows);
    if (!rows) {
        fprintf(stderr, "horse sweep: out of memory\n");
        return HORSE_EXIT_FAILURE;
    }
    char err[1024];
    for (int g = 0; g < a.n_gaits; g++) {
        rc = measure(&a, a.gaits[g], &rows[g], err, sizeof err);
        if (rc) {
            if (rc == HORSE_EXIT_BAD_INPUT)
                ;               /* cli_load_config has said why */
            else if (rc > 128)
                fprintf(stderr, "horse sweep: interrupted\n");
            else
                fprintf(stderr, "horse sweep: %s\n", err);
            free(rows);
            return rc;
        }
    }
    out_file o;
    if (out_file_open(&o, NULL, a.out, err, sizeof err) != 0) {
        fprintf(stderr, "horse sweep: %s\n", err);
        free(rows);
        return HORSE_EXIT_FAILURE;
    }
    char head[512];
    snprintf(head, sizeof head,
             "%d cycles after %g s of each gait; samples every %g ms; body weight = model mass x g",
             a.cycles, a.transient, 1e3 * OUTPUT_INTERVAL);
    out_provenance(o.f, argc, argv, head);
    fputs("# co_table1: Table 1 of Herr & McMahon 2001 [paper] interpolated at the mean speed;\n"
          "# horse_cost_of_transport: 0.53 M^-0.316 ml O2/(kg m) x 20.1 J/ml / g, Taylor et al.\n"
          "# 1982 [memory, derived] (paper/sources.md), the incremental cost;\n"
          "# alexander: s/l0 = 2.3 U^0.6, Alexander 1976 [lit]; cost of transport in J/(N m)\n",
          o.f);
    write_header(o.f);
    for (int g = 0; g < a.n_gaits; g++)
        write_row(o.f, &rows[g]);
    if (out_file_commit(&o, err, sizeof err) != 0) {
        fprintf(stderr, "horse sweep: %s\n", err);
        free(rows);
        return HORSE_EXIT_FAILURE;
    }
    for (int g = 0; g < a.n_gaits; g++) {
        const sweep_row *r = &rows[g];
        printf("sweep: %s: %.3f m/s, %.3f Hz, s/l0 %.2f (Alexander %.2f), t_c %.3f s, CoT %.3f "
               "(horse %.3f), C_o match %.3f J/N, k_leg %.1f kN/m, penetration %.2f cm, "
               "%d/%d clean%s\n",
               r->gait, r->mean_speed, r->frequency, r->relative_stride, r->alexander,
               r->contact_time, r->cot, r->cot_horse, r->co_match, 1e-3 * r->k_leg,
               100.0 * r->max_penetration, r->clean, r->cycles, r->stable ? ", stable" : "");
    }
    free(rows);
    return HORSE_EXIT_OK;
}
