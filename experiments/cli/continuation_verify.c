/* horse continue --verify (experiments/cli/continuation.h): the multipliers of a
 * branch file's points re-evaluated at four settings, without Newton (docs/orbit.md,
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

typedef struct verify_row {
    int point;
    double u, speed, stored;     /* the branch file's U, mean speed, max_modulus */
    double mod[VERIFY_SETTINGS], re[VERIFY_SETTINGS], im[VERIFY_SETTINGS];
    double residual[VERIFY_SETTINGS]; /* of the rebuilt map's pass, at that accuracy */
    long evaluations;            /* derivative evaluations of the segment flows, all four */
    double cpu_s;                /* process CPU seconds, all four */
    double spread;               /* largest minus smallest of the four moduli */
    double diff;                 /* base minus stored */
    int agree;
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
                     "fd_small %g / %g, accurate %g / %g",
             a->accuracy, a->segments, a->transient, a->tolerance,
             verify_settings[0].fd, a->accuracy * verify_settings[0].accuracy_factor,
             verify_settings[1].fd, a->accuracy * verify_settings[1].accuracy_factor,
             verify_settings[2].fd, a->accuracy * verify_settings[2].accuracy_factor,
             verify_settings[3].fd, a->accuracy * verify_settings[3].accuracy_factor);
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
                   "Floquet multipliers of branch points re-evaluated at four settings, no "
                   "Newton (docs/orbit.md, \"Are the branch's multipliers numerical?\"); "
                   "agree = 1 when the four max |multiplier| and base minus the branch's own "
                   "are within the tolerance");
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
    fprintf(o.f, ",spread,base_minus_stored,agree,evaluations,cpu_s\n");
    for (int k = 0; k < n; k++) {
        if (!done[k])
            continue;
        const verify_row *r = &rows[k];
        fprintf(o.f, "%d,%.10g,%.10g,%.8g", r->point, r->u, r->speed, r->stored);
        for (int s = 0; s < VERIFY_SETTINGS; s++)
            fprintf(o.f, ",%.8g,%.8g,%.8g,%.3e", r->mod[s], r->re[s], r->im[s], r->residual[s]);
        fprintf(o.f, ",%.3e,%.3e,%d,%ld,%.1f\n", r->spread, r->diff, r->agree, r->evaluations,
                r->cpu_s);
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
    row->agree = ok && row->spread <= a->tolerance && fabs(row->diff) <= a->tolerance;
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
        failed += isnan(rows[k].spread);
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
                printf("point %d, U %.4f m/s: stored %.4f; base %.4f, FD 10x %.4f, FD 0.1x "
                       "%.4f, accuracy / 100 %.4f: spread %.4f, base - stored %+.4f: %s\n",
                       k, r->u, r->stored, r->mod[0], r->mod[1], r->mod[2], r->mod[3],
                       r->spread, r->diff, r->agree ? "agree" : "DISAGREE");
            }
        printf("%s: %d of %d points agree within %g\n", a->out, agree, total, a->tolerance);
        if (failed)
            rc = HORSE_EXIT_FAILURE;
    }
    horse_sim_destroy(fine);
    cont_close(&b);
    return rc;
}
