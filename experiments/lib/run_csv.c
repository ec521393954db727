/* The CSV record of one run: see run_csv.h. */
#define _POSIX_C_SOURCE 200809L

#include "run_csv.h"

#include "out_file.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

struct run_csv {
    out_file out;
    long rows;
};

static const char *const limb_names[LIMB_COUNT] = { "hind1", "hind2", "fore1", "fore2" };

static const char *const limb_columns[] = {
    "contact", "phase", "fx", "fz", "angle", "angle_vertical", "length",
    "foot_x", "foot_z", "foot_vx", "foot_vz", "slip", "slid", "hip_torque", "leg_force"
};

int run_csv_header(FILE *f)
{
    fputs("t,com_x,com_z,com_vx,com_vz,pitch,pitch_rate,body_x,body_z,back_angle,neck_angle,"
          "ground_k", f);
    for (int l = 0; l < LIMB_COUNT; l++)
        for (size_t k = 0; k < sizeof limb_columns / sizeof limb_columns[0]; k++)
            fprintf(f, ",%s_%s", limb_names[l], limb_columns[k]);
    fputs(",e_kinetic,e_gravity,e_elastic,work_actuators,dissipated_ground,dissipated_stops,"
          "dissipated_friction,energy_balance\n", f);
    return ferror(f) ? -1 : 0;
}

int run_csv_row(FILE *f, const horse_sample *s)
{
    fprintf(f, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g", s->t, s->com_x,
            s->com_z, s->com_vx, s->com_vz, s->pitch, s->pitch_rate, s->body_x, s->body_z,
            s->back_angle, s->neck_angle, s->ground_k);
    for (int l = 0; l < LIMB_COUNT; l++)
        fprintf(f, ",%d,%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g", s->contact[l],
                s->phase[l], s->fx[l], s->fz[l], s->angle[l], s->angle_vertical[l],
                s->length[l], s->foot_x[l], s->foot_z[l], s->foot_vx[l], s->foot_vz[l],
                s->slip[l], s->slid[l], s->hip_torque[l], s->leg_force[l]);
    fprintf(f, ",%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", s->e_kinetic, s->e_gravity,
            s->e_elastic, s->work_actuators, s->dissipated_ground, s->dissipated_stops,
            s->dissipated_friction, s->energy_balance);
    return ferror(f) ? -1 : 0;
}

run_csv *run_csv_open(const char *path, char *err, size_t errlen)
{
    run_csv *w = calloc(1, sizeof *w);
    if (!w) {
        snprintf(err, errlen, "%s: out of memory", path);
        return NULL;
    }
    if (out_file_open(&w->out, NULL, path, err, errlen) != 0) {
        free(w);
        return NULL;
    }
    if (run_csv_header(w->out.f) != 0) {
        snprintf(err, errlen, "%s: write failed: %s", path, strerror(errno ? errno : EIO));
        run_csv_abort(w);
        return NULL;
    }
    return w;
}

int run_csv_write(run_csv *w, const horse_sample *s)
{
    if (run_csv_row(w->out.f, s) != 0)
        return -1;
    w->rows++;
    return 0;
}

long run_csv_rows(const run_csv *w)
{
    return w->rows;
}

int run_csv_commit(run_csv *w, char *err, size_t errlen)
{
    int rc = out_file_commit(&w->out, err, errlen);
    free(w);
    return rc;
}

void run_csv_abort(run_csv *w)
{
    if (!w)
        return;
    out_file_abort(&w->out);
    free(w);
}
