/* The CSV record of one run: one row per horse_sample.
 *
 * Columns (SI units: s, m, m/s, rad, rad/s, N, N m, J):
 *   t, com_x, com_z, com_vx, com_vz, pitch, pitch_rate, body_x, body_z,
 *   back_angle, neck_angle,
 *   then for each limb L in hind1 hind2 fore1 fore2:
 *     L_contact (0/1), L_phase (enum horse_limb_phase: 0 swing, 1 retract,
 *     2 hold, 3 stance), L_fx, L_fz, L_angle, L_angle_vertical, L_length,
 *     L_foot_x, L_foot_z, L_hip_torque, L_leg_force,
 *   then e_kinetic, e_gravity, e_elastic, work_actuators, dissipated_ground,
 *   dissipated_stops, energy_balance.
 * Numbers are printed with "%.9g".
 *
 * The file is written through experiments/lib/out_file.h: run_csv_commit puts it
 * in place, run_csv_abort removes it, so PATH is never a half-written file. */
#ifndef HORSE_RUN_CSV_H
#define HORSE_RUN_CSV_H

#include <stddef.h>
#include <stdio.h>
#include "horse.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct run_csv run_csv;

/* Create the temporary file and write the header. NULL on failure, with a
 * message in err. */
run_csv *run_csv_open(const char *path, char *err, size_t errlen);

/* 0 on success, -1 on a write error (errno set). */
int run_csv_write(run_csv *w, const horse_sample *s);

long run_csv_rows(const run_csv *w);

/* Flush, close and rename into place; frees w. 0 on success, else -1 with a
 * message in err (the temporary file is removed). */
int run_csv_commit(run_csv *w, char *err, size_t errlen);

/* Close and remove the temporary file; frees w. NULL is allowed. */
void run_csv_abort(run_csv *w);

/* The pieces, for writers to other streams. */
int run_csv_header(FILE *f);
int run_csv_row(FILE *f, const horse_sample *s);

#ifdef __cplusplus
}
#endif
#endif
