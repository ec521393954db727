/* horse continue --verify (experiments/cli/continuation.h): the multipliers of a
 * branch file's points re-evaluated at four finite-difference settings, without
 * Newton, and estimated once more from simulation alone (stride_modes.h); a point is
 * verified when the accurate FD estimate and the simulated one agree (docs/orbit.md,
 * "Are the branch's multipliers numerical?"). */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "branch_file.h"
#include "cli.h"
#include "commands.h"
#include "continuation.h"
#include "csv_read.h"
#include "interrupt.h"
#include "out_file.h"
#include "stride_modes.h"

/* The four settings of a point's multipliers: the branch's own first. */
#define VERIFY_SETTINGS 4
static const struct verify_setting {
    const char *name;            /* column suffix */
    double fd;                   /* FD step in state and time */
    double accuracy_factor;      /* times --accuracy */
} verify_settings[VERIFY_SETTINGS] = {
    {"base", CONT_FD_STEP, 1.0},
    {"fd_large", 10 * CONT_FD_STEP, 1.0},
    {"fd_small", 0.1 * CONT_FD_STEP, 1.0},
    {"accurate", CONT_FD_STEP, 1e-2},
};

/* The two simulated estimates, a and b: the point's section state disturbed in every
 * packed entry by VERIFY_SIM_EPS (a: alternating signs) and 10 times that (b: signs of
 * a fixed pseudo-random sequence), each run at the accurate setting's accuracy; the
 * touchdowns after VERIFY_SIM_SKIP fitted over VERIFY_SIM_STRIDES strides. Two
 * disturbances of other directions and sizes: a multiplier of the linearized map
 * comes out the same from both. */
#define VERIFY_SIM_EPS 1e-5
#define VERIFY_SIMS 2
#define VERIFY_SIM_SKIP 2
#define VERIFY_SIM_STRIDES 40
#define VERIFY_SIM_TOL 1e-4
#define VERIFY_SIM_MODES 6
#define VERIFY_ACCURATE 3        /* the FD setting the simulation is compared with */

typedef struct verify_row {
    int point;
    double u, speed, stored;     /* the branch file's U, mean speed, max_modulus */
    double mod[VERIFY_SETTINGS], re[VERIFY_SETTINGS], im[VERIFY_SETTINGS];
    double residual[VERIFY_SETTINGS]; /* of the rebuilt map's pass, at that accuracy */
    double mod_sim[VERIFY_SIMS], re_sim[VERIFY_SIMS], im_sim[VERIFY_SIMS]; /* leading */
    double fit_sim[VERIFY_SIMS]; /* their fit residuals */
    int rank_sim[VERIFY_SIMS];   /* modes they kept */
    long evaluations;            /* derivative evaluations of the segment flows, all four */
    double cpu_s;                /* process CPU seconds, all five estimates */
    double spread;               /* largest minus smallest of the four FD moduli */
    double diff;                 /* base minus stored */
    double sim_diff;             /* simulated b minus a */
    double fd_diff;              /* accurate FD minus simulated a */
    int agree;                   /* the two simulated estimates agree in modulus and kind */
} verify_row;

static double cpu_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* "I,J-K,..." into sel[0..n-1] (1: verify). 0, or -1 with a message. */
static int parse_point_list(const char *list, int n, const char *branch, int *sel)
{
    const char *p = list;
    for (;;) {
        char *end;
        errno = 0;
        long i = strtol(p, &end, 10), j = i;
        int ok = end != p && errno == 0;
        if (ok && *end == '-') {
            const char *q = end + 1;
            j = strtol(q, &end, 10);
            ok = end != q && errno == 0 && j >= i;
        }
        ok = ok && (*end == ',' || *end == '\0');
        if (!ok) {
            fprintf(stderr, "horse continue: --verify-points: '%s' is not a list of point "
                            "numbers (I,J-K,...)\n", list);
            return -1;
        }
        if (i < 0 || j >= n) {
            fprintf(stderr, "horse continue: --verify-points: %s has points 0..%d, not %ld\n",
                    branch, n - 1, i < 0 ? i : j);
            return -1;
        }
        for (long k = i; k <= j; k++)
            sel[k] = 1;
        if (*end == '\0')
            return 0;
        p = end + 1;
    }
}

/* The line that must be the same in a file --resume goes on with. */
static void verify_settings_line(const cont_args *a, char *buf, size_t n)
{
    snprintf(buf, n, "# settings: accuracy %g, segments %d, transient %g s, tolerance %g; "
                     "FD step in state and time / accuracy: base %g / %g, fd_large %g / %g, "
                     "fd_small %g / %g, accurate %g / %g; sim: disturbances %g and %g, "
                     "touchdowns %d + %d at accuracy %g, modes %d, tolerance %g",
             a->accuracy, a->segments, a->transient, a->tolerance,
             verify_settings[0].fd, a->accuracy * verify_settings[0].accuracy_factor,
             verify_settings[1].fd, a->accuracy * verify_settings[1].accuracy_factor,
             verify_settings[2].fd, a->accuracy * verify_settings[2].accuracy_factor,
             verify_settings[3].fd, a->accuracy * verify_settings[3].accuracy_factor,
             VERIFY_SIM_EPS, 10 * VERIFY_SIM_EPS, VERIFY_SIM_SKIP, VERIFY_SIM_STRIDES + 2,
             a->accuracy * verify_settings[VERIFY_ACCURATE].accuracy_factor, VERIFY_SIM_MODES,
             VERIFY_SIM_TOL);
}

static int write_verified(const cont_args *a, const verify_row *rows, const int *done, int n,
                          int argc, char **argv)
{
    out_file o;
    char err[512], line[512];
    if (out_file_open(&o, NULL, a->out, err, sizeof err)) {
        fprintf(stderr, "horse continue: %s\n", err);
        return HORSE_EXIT_FAILURE;
    }
    out_provenance(o.f, argc, argv,
                   "Floquet multipliers of branch points re-evaluated at four FD settings, "
                   "no Newton, and twice from simulation (docs/orbit.md, \"Are the branch's "
                   "multipliers numerical?\"); agree = 1 when the two simulated max "
                   "|multiplier| (a, b) are within the tolerance and of one kind (real +, "
                   "real -, complex); spread is the four FD moduli's range");
    fprintf(o.f, "# branch: %s\n", a->verify);
    verify_settings_line(a, line, sizeof line);
    fprintf(o.f, "%s\n# points:", line);
    for (int k = 0, first = 1; k < n; k++)
        if (done[k]) {
            fprintf(o.f, "%s%d", first ? " " : ",", k);
            first = 0;
        }
    fprintf(o.f, "\npoint,u_m_per_s,mean_speed_m_per_s,stored_max_modulus");
    for (int s = 0; s < VERIFY_SETTINGS; s++)
        fprintf(o.f, ",max_modulus_%s,lead_re_%s,lead_im_%s,residual_%s",
                verify_settings[s].name, verify_settings[s].name, verify_settings[s].name,
                verify_settings[s].name);
    for (int j = 0; j < VERIFY_SIMS; j++)
        fprintf(o.f, ",max_modulus_sim_%c,lead_re_sim_%c,lead_im_sim_%c,fit_residual_sim_%c,"
                     "modes_sim_%c", 'a' + j, 'a' + j, 'a' + j, 'a' + j, 'a' + j);
    fprintf(o.f, ",spread,base_minus_stored,sim_b_minus_a,accurate_minus_sim_a,agree,"
                 "evaluations,cpu_s\n");
    for (int k = 0; k < n; k++) {
        if (!done[k])
            continue;
        const verify_row *r = &rows[k];
        fprintf(o.f, "%d,%.10g,%.10g,%.8g", r->point, r->u, r->speed, r->stored);
        for (int s = 0; s < VERIFY_SETTINGS; s++)
            fprintf(o.f, ",%.8g,%.8g,%.8g,%.3e", r->mod[s], r->re[s], r->im[s], r->residual[s]);
        for (int j = 0; j < VERIFY_SIMS; j++)
            fprintf(o.f, ",%.8g,%.8g,%.8g,%.3e,%d", r->mod_sim[j], r->re_sim[j], r->im_sim[j],
                    r->fit_sim[j], r->rank_sim[j]);
        fprintf(o.f, ",%.3e,%.3e,%.3e,%.3e,%d,%ld,%.1f\n", r->spread, r->diff, r->sim_diff,
                r->fd_diff, r->agree, r->evaluations, r->cpu_s);
    }
    if (out_file_commit(&o, err, sizeof err)) {
        fprintf(stderr, "horse continue: %s\n", err);
        return HORSE_EXIT_FAILURE;
    }
    return HORSE_EXIT_OK;
}

/* The rows --out already has (--resume), into rows and done. */
static int read_verified(const cont_args *a, int n, verify_row *rows, int *done)
{
    char err[512], want[512], line[1024];
    verify_settings_line(a, want, sizeof want);
    FILE *f = fopen(a->out, "r");
    if (!f)
        return HORSE_EXIT_OK;    /* nothing yet */
    int same = 0;
    while (fgets(line, sizeof line, f))
        if (strncmp(line, "# settings:", 11) == 0) {
            line[strcspn(line, "\n")] = '\0';
            same = strcmp(line, want) == 0;
        }
    fclose(f);
    if (!same) {
        fprintf(stderr, "horse continue: --resume: %s was made with other settings than\n"
                        "  %s\n  (or is no --verify output)\n", a->out, want);
        return HORSE_EXIT_BAD_INPUT;
    }
    csv_table t;
    if (csv_load(a->out, &t, err, sizeof err)) {
        fprintf(stderr, "horse continue: --resume: %s\n", err);
        return HORSE_EXIT_BAD_INPUT;
    }
    int rc = HORSE_EXIT_OK;
    for (int i = 0; i < t.n_rows && rc == HORSE_EXIT_OK; i++) {
        double k = csv_number(&t, i, "point");
        if (!(k >= 0 && k < n && k == floor(k))) {
            fprintf(stderr, "horse continue: --resume: %s, row %d: point is not one of the "
                            "branch's 0..%d\n", a->out, i + 1, n - 1);
            rc = HORSE_EXIT_BAD_INPUT;
            break;
        }
        verify_row *r = &rows[(int)k];
        r->point = (int)k;
        r->u = csv_number(&t, i, "u_m_per_s");
        r->speed = csv_number(&t, i, "mean_speed_m_per_s");
        r->stored = csv_number(&t, i, "stored_max_modulus");
        for (int s = 0; s < VERIFY_SETTINGS; s++) {
            char name[64];
            const char *sn = verify_settings[s].name;
            snprintf(name, sizeof name, "max_modulus_%s", sn);
            r->mod[s] = csv_number(&t, i, name);
            snprintf(name, sizeof name, "lead_re_%s", sn);
            r->re[s] = csv_number(&t, i, name);
            snprintf(name, sizeof name, "lead_im_%s", sn);
            r->im[s] = csv_number(&t, i, name);
            snprintf(name, sizeof name, "residual_%s", sn);
            r->residual[s] = csv_number(&t, i, name);
        }
        for (int j = 0; j < VERIFY_SIMS; j++) {
            char name[64];
            snprintf(name, sizeof name, "max_modulus_sim_%c", 'a' + j);
            r->mod_sim[j] = csv_number(&t, i, name);
            snprintf(name, sizeof name, "lead_re_sim_%c", 'a' + j);
            r->re_sim[j] = csv_number(&t, i, name);
            snprintf(name, sizeof name, "lead_im_sim_%c", 'a' + j);
            r->im_sim[j] = csv_number(&t, i, name);
            snprintf(name, sizeof name, "fit_residual_sim_%c", 'a' + j);
            r->fit_sim[j] = csv_number(&t, i, name);
            snprintf(name, sizeof name, "modes_sim_%c", 'a' + j);
            r->rank_sim[j] = (int)csv_number(&t, i, name);
        }
        r->sim_diff = csv_number(&t, i, "sim_b_minus_a");
        r->fd_diff = csv_number(&t, i, "accurate_minus_sim_a");
        r->spread = csv_number(&t, i, "spread");
        r->diff = csv_number(&t, i, "base_minus_stored");
        r->agree = csv_number(&t, i, "agree") == 1;
        r->evaluations = (long)csv_number(&t, i, "evaluations");
        r->cpu_s = csv_number(&t, i, "cpu_s");
        done[(int)k] = 1;
    }
    csv_free(&t);
    return rc;
}

/* One setting at point p: the map rebuilt at p's U from x0 on sim, the
 * Jacobian at the rebuilt pass (tolerance infinite: no Newton step), the
 * multipliers. 0, or non-zero with a message. */
static int verify_one(cont_run *b, horse_sim *sim, double fd, const branch_point *p,
                      verify_row *row, int s, long *flows)
{
    b->ctx.map.sim = sim;
    b->o.fd_step = b->o.fd_time = fd;
    b->o.tol = INFINITY;
    double period = p->period;
    if (cont_remap(b, p->x0, p->u, period) != HORSE_EXIT_OK) {
        fprintf(stderr, "horse continue: %s\n", b->err);
        return 1;
    }
    shoot_problem pr = stride_map_problem(&b->ctx.map);
    shoot_result r;
    if (shoot_solve(&pr, &b->o, b->J, b->x, &period, &r)) {
        fprintf(stderr, "horse continue: --verify: point %d: %s\n", row->point, r.message);
        return 1;
    }
    row->mod[s] = r.max_modulus;
    cont_lead_multiplier(&r, &row->re[s], &row->im[s]);
    row->residual[s] = fmax(r.residual, r.phase_residual);
    *flows = r.flows;
    fprintf(stderr, "horse continue: --verify: point %d: the rebuilt pass closes to %.2e, "
                    "misses the section by %.2e m\n", row->point, r.residual, r.phase_residual);
    return 0;
}

/* Simulated estimate j at p on sim (the accurate setting's simulator, on which b's
 * map was rebuilt at p's U: it gives the section state's discrete part); x0
 * disturbed. */
static int verify_sim(cont_run *b, horse_sim *sim, const branch_point *p, int j,
                      verify_row *row)
{
    double v[CONT_SECTION_DIM];
    memcpy(v, p->x0, sizeof v);
    stride_map_disturb(v, CONT_SECTION_DIM, j == 0 ? VERIFY_SIM_EPS : 10 * VERIFY_SIM_EPS, j);
    horse_state start;
    stride_map_unpack(&b->ctx.map.tmpl[0], v, &start);
    stride_modes sm;
    int rc = stride_modes_estimate(sim, &start, VERIFY_SIM_SKIP, VERIFY_SIM_STRIDES,
                                   VERIFY_SIM_TOL, VERIFY_SIM_MODES, &sm);
    if (rc) {
        fprintf(stderr, "horse continue: --verify: point %d: the simulated estimate %c: %s\n",
                row->point, 'a' + j, sm.err);
        return 1;
    }
    row->mod_sim[j] = sm.max_modulus;
    row->re_sim[j] = sm.re[0];
    row->im_sim[j] = fabs(sm.im[0]);
    row->fit_sim[j] = sm.fit_residual;
    row->rank_sim[j] = sm.rank;
    return 0;
}

static void verify_point(const cont_args *a, cont_run *b, horse_sim *const *sims,
                         const branch_point *p, int k, verify_row *row)
{
    row->point = k;
    row->u = p->u;
    row->speed = p->speed;
    row->stored = p->max_modulus;
    row->evaluations = 0;
    row->cpu_s = 0.0;
    double lo = INFINITY, hi = -INFINITY;
    int ok = 1;
    for (int s = 0; s < VERIFY_SETTINGS && !interrupt_signal(); s++) {
        const struct verify_setting *vs = &verify_settings[s];
        row->mod[s] = row->re[s] = row->im[s] = row->residual[s] = NAN;
        b->ctx.map.evaluations = 0;
        double t0 = cpu_seconds();
        long flows = 0;
        if (verify_one(b, sims[s], vs->fd, p, row, s, &flows))
            ok = 0;
        double dt = cpu_seconds() - t0;
        row->evaluations += b->ctx.map.evaluations;
        row->cpu_s += dt;
        if (interrupt_signal())
            break;
        fprintf(stderr, "horse continue: --verify: point %d (U %.4f m/s), FD %g, accuracy %g: "
                        "max |multiplier| %.4f (%+.4f %+.4fi); %ld segment flows, %ld "
                        "evaluations, %.1f s CPU\n",
                k, p->u, vs->fd, a->accuracy * vs->accuracy_factor, row->mod[s], row->re[s],
                row->im[s], flows, b->ctx.map.evaluations, dt);
        lo = fmin(lo, row->mod[s]);
        hi = fmax(hi, row->mod[s]);
    }
    row->spread = ok ? hi - lo : NAN;
    row->diff = row->mod[0] - row->stored;
    /* One rebuilt map serves both simulated estimates. */
    horse_sim *sim = sims[VERIFY_ACCURATE];
    b->ctx.map.sim = sim;
    double t_map = cpu_seconds();
    int mapped = interrupt_signal() || cont_remap(b, p->x0, p->u, p->period) == HORSE_EXIT_OK;
    row->cpu_s += cpu_seconds() - t_map;
    if (!mapped) {
        fprintf(stderr, "horse continue: %s\n", b->err);
        ok = 0;
    }
    for (int j = 0; j < VERIFY_SIMS; j++) {
        row->mod_sim[j] = row->re_sim[j] = row->im_sim[j] = row->fit_sim[j] = NAN;
        row->rank_sim[j] = 0;
        if (interrupt_signal() || !mapped)
            continue;
        double t0 = cpu_seconds();
        if (verify_sim(b, sim, p, j, row))
            ok = 0;
        row->cpu_s += cpu_seconds() - t0;
        if (!interrupt_signal())
            fprintf(stderr, "horse continue: --verify: point %d (U %.4f m/s), simulated %c: max "
                            "|multiplier| %.4f (%+.4f %+.4fi), %d modes, fit residual %.1e\n",
                    k, p->u, 'a' + j, row->mod_sim[j], row->re_sim[j], row->im_sim[j],
                    row->rank_sim[j], row->fit_sim[j]);
    }
    row->sim_diff = row->mod_sim[1] - row->mod_sim[0];
    row->fd_diff = row->mod[VERIFY_ACCURATE] - row->mod_sim[0];
    row->agree = ok && fabs(row->sim_diff) <= a->tolerance &&
                 strcmp(stride_modes_kind(row->re_sim[0], row->im_sim[0]),
                        stride_modes_kind(row->re_sim[1], row->im_sim[1])) == 0;
}

int continue_verify(const cont_args *a, int argc, char **argv)
{
    static family fam;
    static cont_run b;
    static branch_point pts[BRANCH_FILE_MAX_POINTS];
    static verify_row rows[BRANCH_FILE_MAX_POINTS];
    int sel[BRANCH_FILE_MAX_POINTS] = {0}, done[BRANCH_FILE_MAX_POINTS] = {0};
    const char *inputs[FAMILY_MAX + 1];
    for (int i = 0; i < a->n_gaits; i++)
        inputs[i] = a->gaits[i];
    inputs[a->n_gaits] = a->verify;
    if (cli_check_output("continue", inputs, a->n_gaits + 1, NULL, a->out))
        return HORSE_EXIT_BAD_INPUT;
    int n = 0;
    int rc = continue_load_family(a, &fam);
    if (rc)
        return rc;
    char err[1024];
    rc = branch_file_read(a->verify, 1, pts, &n, err, sizeof err);
    if (rc) {
        fprintf(stderr, "horse continue: --verify: %s\n", err);
        return rc;
    }
    if (a->verify_points) {
        if (parse_point_list(a->verify_points, n, a->verify, sel))
            return HORSE_EXIT_BAD_INPUT;
    } else {
        for (int k = 0; k < n; k++)
            sel[k] = 1;
    }
    if (a->from_set && fabs(a->from - pts[0].u) > 1e-9) {
        fprintf(stderr, "horse continue: --verify: %s starts at U = %g m/s, not at --from %g\n",
                a->verify, pts[0].u, a->from);
        return HORSE_EXIT_BAD_INPUT;
    }
    if (a->resume && (rc = read_verified(a, n, rows, done)) != HORSE_EXIT_OK)
        return rc;
    cont_settings set = continue_settings(a);
    rc = cont_open(&b, &fam, &set);
    if (rc) {
        fprintf(stderr, "horse continue: %s\n", b.err);
        return rc;
    }
    horse_sim *sims[VERIFY_SETTINGS];
    horse_sim *fine = NULL;
    for (int s = 0; s < VERIFY_SETTINGS; s++) {
        if (verify_settings[s].accuracy_factor == 1.0) {
            sims[s] = b.sim;
            continue;
        }
        if (!fine) {
            horse_config cfg = stride_map_at_accuracy(
                &fam.cfg[0], a->accuracy * verify_settings[s].accuracy_factor);
            fine = horse_sim_create(&cfg, err, sizeof err);
            if (!fine) {
                fprintf(stderr, "horse continue: %s: %s\n", fam.path[0], err);
                cont_close(&b);
                return HORSE_EXIT_BAD_INPUT;
            }
        }
        sims[s] = fine;
    }
    interrupt_install();
    /* The section's height and templates as the branch had them: point 0's
     * member's reference pass (as --resume does), when there is work. */
    int todo = 0;
    for (int k = 0; k < n; k++)
        todo += sel[k] && !done[k];
    if (todo && (rc = cont_first_point(&b, pts[0].u, NULL)) != HORSE_EXIT_OK)
        fprintf(stderr, "horse continue: %s\n", b.err);
    int failed = 0;
    for (int k = 0; k < n && rc == HORSE_EXIT_OK; k++) {
        if (!sel[k] || done[k])
            continue;
        verify_point(a, &b, sims, &pts[k], k, &rows[k]);
        if (interrupt_signal()) {
            int kept = 0;
            for (int j = 0; j < n; j++)
                kept += done[j];
            fprintf(stderr, "horse continue: interrupted at point %d; %s keeps the %d points "
                            "done (--resume goes on)\n", k, a->out, kept);
            rc = 128 + interrupt_signal();
            break;
        }
        failed += isnan(rows[k].spread) || isnan(rows[k].mod_sim[0]) || isnan(rows[k].mod_sim[1]);
        done[k] = 1;
        rc = write_verified(a, rows, done, n, argc, argv);
    }
    if (rc == HORSE_EXIT_OK) {
        int agree = 0, total = 0;
        for (int k = 0; k < n; k++)
            if (sel[k] && done[k]) {
                const verify_row *r = &rows[k];
                total++;
                agree += r->agree;
                printf("point %d, U %.4f m/s: simulated %.4f (%s) and %.4f (%s): %s; FD: "
                       "base %.4f, 10x %.4f, 0.1x %.4f, accuracy / 100 %.4f (%s), spread %.4f, "
                       "stored %.4f\n",
                       k, r->u, r->mod_sim[0], stride_modes_kind(r->re_sim[0], r->im_sim[0]),
                       r->mod_sim[1], stride_modes_kind(r->re_sim[1], r->im_sim[1]),
                       r->agree ? "agree" : "DISAGREE", r->mod[0], r->mod[1], r->mod[2],
                       r->mod[3], stride_modes_kind(r->re[3], r->im[3]), r->spread, r->stored);
            }
        printf("%s: %d of %d points agree within %g\n", a->out, agree, total, a->tolerance);
        if (failed)
            rc = HORSE_EXIT_FAILURE;
    }
    horse_sim_destroy(fine);
    cont_close(&b);
    return rc;
}
