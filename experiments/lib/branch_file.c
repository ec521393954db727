/* A branch file (branch_file.h). */
#include "branch_file.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "csv_read.h"
#include "out_file.h"
#include "status.h"

int branch_file_write(const char *path, const branch_point *pts, int n, const char *ended,
                      int argc, char **argv, char *err, size_t errlen)
{
    out_file o;
    if (out_file_open(&o, NULL, path, err, errlen))
        return ANALYSIS_FAILED;
    out_provenance(o.f, argc, argv,
                   "period-1 gallop branch by pseudo-arclength continuation "
                   "(docs/orbit.md); SI units");
    fprintf(o.f, "point,u_m_per_s,mean_speed_m_per_s,period_s,stride_length_m,max_modulus,"
                 "lead_re,lead_im,residual,newton_steps,jacobians");
    for (int i = 0; i < CONT_SECTION_DIM; i++)
        fprintf(o.f, ",x0_%d", i + 1);
    fprintf(o.f, "\n");
    for (int k = 0; k < n; k++) {
        const branch_point *p = &pts[k];
        fprintf(o.f, "%d,%.10g,%.10g,%.12g,%.10g,%.8g,%.8g,%.8g,%.3e,%d,%d", k, p->u, p->speed,
                p->period, p->speed * p->period, p->max_modulus, p->lead_re, p->lead_im,
                p->residual, p->iterations, p->jacobians);
        for (int i = 0; i < CONT_SECTION_DIM; i++)
            fprintf(o.f, ",%.17g", p->x0[i]);
        fprintf(o.f, "\n");
    }
    if (ended)
        fprintf(o.f, "%s after point %d: %s\n", BRANCH_FILE_ENDED_MARK, n - 1, ended);
    return out_file_commit(&o, err, errlen) ? ANALYSIS_FAILED : ANALYSIS_OK;
}

void branch_file_ended(const char *path, char *why, size_t n)
{
    why[0] = '\0';
    FILE *f = fopen(path, "r");
    if (!f)
        return;
    char line[1024];
    size_t mark = strlen(BRANCH_FILE_ENDED_MARK);
    while (fgets(line, sizeof line, f))
        if (strncmp(line, BRANCH_FILE_ENDED_MARK, mark) == 0) {
            line[strcspn(line, "\n")] = '\0';
            snprintf(why, n, "%s", line + 2);
        }
    fclose(f);
}

int branch_file_read(const char *path, int least, branch_point *pts, int *n, char *err,
                     size_t errlen)
{
    csv_table t;
    if (csv_load(path, &t, err, errlen))
        return ANALYSIS_BAD_INPUT;
    int rc = ANALYSIS_OK;
    if (t.n_rows < least || t.n_rows > BRANCH_FILE_MAX_POINTS) {
        snprintf(err, errlen, "%s has %d points (%d..%d needed)", path, t.n_rows, least,
                 BRANCH_FILE_MAX_POINTS);
        rc = ANALYSIS_BAD_INPUT;
    }
    for (int k = 0; k < t.n_rows && rc == ANALYSIS_OK; k++) {
        branch_point *p = &pts[k];
        p->u = csv_number(&t, k, "u_m_per_s");
        p->speed = csv_number(&t, k, "mean_speed_m_per_s");
        p->period = csv_number(&t, k, "period_s");
        p->max_modulus = csv_number(&t, k, "max_modulus");
        p->lead_re = csv_number(&t, k, "lead_re");
        p->lead_im = csv_number(&t, k, "lead_im");
        p->residual = csv_number(&t, k, "residual");
        p->iterations = (int)csv_number(&t, k, "newton_steps");
        p->jacobians = (int)csv_number(&t, k, "jacobians");
        int ok = isfinite(p->u) && p->period > 0;
        for (int i = 0; i < CONT_SECTION_DIM; i++) {
            char name[16];
            snprintf(name, sizeof name, "x0_%d", i + 1);
            p->x0[i] = csv_number(&t, k, name);
            ok = ok && isfinite(p->x0[i]);
        }
        if (!ok) {
            snprintf(err, errlen, "%s, point %d: a missing or non-numeric field (u_m_per_s, "
                                  "period_s or x0_1..x0_%d)", path, k, CONT_SECTION_DIM);
            rc = ANALYSIS_BAD_INPUT;
        }
    }
    *n = t.n_rows;
    csv_free(&t);
    return rc;
}
