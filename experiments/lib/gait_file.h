/* Gait files: a horse_config as an INI file.
 *
 * One table of parameter descriptors (model/config_params.h, gait_params()
 * here) is the single source for the file parser, for `--set section.key=value`,
 * for the `horse params` listing and for horse_config_check. A file is read on top of horse_default_config(); the [gait] section
 * and its seven keys are required, every other key is an optional override.
 *
 *   [gait]        speed, hind1_angle, hind2_angle, fore1_angle, fore2_angle,
 *                 v_target_hind, v_target_fore            (required)
 *   [controller]  horse_control_params
 *   [model]       horse_body_params (arrays as NAME_hind / NAME_fore)
 *   [ground]      horse_ground_params
 *   [start]       horse_start_params
 *   [sim]         horse_sim_options (integrator and drive by name)
 *   [state]       optional: a full initial state (horse_config.state; every
 *                 key or none; see gait_state_params and docs/orbit.md)
 *
 * Error messages have the form
 *   FILE:LINE: [section] key: what is wrong (allowed range ... unit)
 * (no LINE for a missing key or an unreadable file). */
#ifndef HORSE_GAIT_FILE_H
#define HORSE_GAIT_FILE_H

#include <stddef.h>
#include <stdio.h>
#include "config_params.h"
#include "horse.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Return codes: each kind of failure has its own. */
enum gait_status {
    GAIT_OK = 0,
    GAIT_ERR_FILE,       /* missing or unreadable file */
    GAIT_ERR_SYNTAX,     /* a line that is neither [section] nor key = value; a line too long; bad --set form */
    GAIT_ERR_SECTION,    /* unknown section (or a key outside any section) */
    GAIT_ERR_KEY,        /* unknown key in a known section */
    GAIT_ERR_DUPLICATE,  /* a key given twice */
    GAIT_ERR_MISSING,    /* a required [gait] key is missing */
    GAIT_ERR_NUMBER,     /* not a full finite number (or integer, or known name); empty value */
    GAIT_ERR_RANGE,      /* a number outside the allowed range */
    GAIT_ERR_WRITE       /* gait_file_write could not write or rename */
};

/* The parameter descriptors are the model's (model/config_params.h): the
 * gait file is their text form. */
typedef horse_param gait_param;
enum gait_param_type {
    GP_DOUBLE = HORSE_PARAM_DOUBLE,
    GP_INT = HORSE_PARAM_INT,
    GP_ENUM = HORSE_PARAM_ENUM
};

/* The table, in file order. */
const gait_param *gait_params(size_t *count);

/* NULL if unknown. */
const gait_param *gait_param_find(const char *section, const char *key);

/* The keys of the optional [state] section (horse_config.state): kept out of
 * gait_params() and `horse params`. A file that has the section must give
 * every key; reading it sets state_given (and state.t = 0), writing a
 * config with state_given writes it. --set state.KEY=V changes one key of a
 * gait that has the section. */
const gait_param *gait_state_params(size_t *count);

/* Names of the sections in file order, NULL-terminated. */
extern const char *const gait_sections[];

/* Text of the value in c (shortest form that reads back exactly; the name for GP_ENUM). */
void gait_param_format(const gait_param *p, const horse_config *c, char *buf, size_t n);

/* "[0, 20] m/s", "(0, 1000] kg", "merson|rk3|..." */
void gait_param_range(const gait_param *p, char *buf, size_t n);

/* Parse text into the field of c. On failure returns GAIT_ERR_NUMBER or
 * GAIT_ERR_RANGE and writes what is wrong, with the allowed range, into why;
 * c is left unchanged. */
int gait_param_parse(const gait_param *p, horse_config *c, const char *text,
                     char *why, size_t whylen);

/* Fill c with horse_default_config(), then read path over it.
 * Returns GAIT_OK or a gait_status with the message in err. */
int gait_file_read(const char *path, horse_config *c, char *err, size_t errlen);

/* Apply one override "section.key=value" (as given to --set). */
int gait_file_set(horse_config *c, const char *assignment, char *err, size_t errlen);

/* Write the [gait] section and every key of the other sections whose value
 * differs from horse_default_config(). comment (may be NULL, may hold
 * several lines) goes at the top as ';' lines. Written through
 * experiments/lib/out_file.h: path is either the old file or the complete new one.
 * Returns GAIT_OK, or GAIT_ERR_WRITE with the message in err. */
int gait_file_write(const char *path, const horse_config *c, const char *comment, char *err,
                    size_t errlen);

/* The `horse params` listing: every key, its default, unit, range and doc;
 * markdown != 0 prints a Markdown table. */
void gait_params_print(FILE *f, int markdown);

#ifdef __cplusplus
}
#endif
#endif
