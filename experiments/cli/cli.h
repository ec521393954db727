/* Small helpers shared by the subcommands: option parsing in the style of
 * `horse simulate` and `horse check`, and reading a gait file with its
 * --set overrides into a checked horse_config. */
#ifndef HORSE_CLI_H
#define HORSE_CLI_H

#include <stddef.h>
#include <stdio.h>
#include "family.h"
#include "horse.h"

#define CLI_MAX_SETS 256

/* A whole finite number in [min, max]: 1 and *out set, else 0. */
int cli_number(const char *s, double min, double max, double *out);

/* A macro's value as a string literal, for --help: CLI_STR(ORBIT_SEGMENTS) is "8". */
#define CLI_STR_(x) #x
#define CLI_STR(x) CLI_STR_(x)

/* Read the gait file, set the output interval (> 0: seconds between
 * samples; <= 0: keep the file's), apply the --set overrides in order and
 * check the result. On failure prints "horse CMD: message" to stderr and
 * returns HORSE_EXIT_BAD_INPUT; 0 on success. */
int cli_load_config(const char *cmd, const char *gait, const char *const *sets, int n_sets,
                    double output_interval, horse_config *cfg);

/* The gait files paths[0..n-1] (2 <= n <= FAMILY_MAX) as one family (family.h):
 * loaded, sorted by speed and checked; messages printed as "horse CMD: ...". An
 * exit status. The paths must outlive f. */
int cli_load_family(const char *cmd, const char *const *paths, int n, family *f);

/* Before the work starts: remember the inputs named on the command line and
 * check that the output DIR/NAME (dir may be NULL; name may be NULL: nothing
 * to check) may be written (experiments/lib/out_file.h). On failure prints
 * "horse CMD: message" and returns HORSE_EXIT_BAD_INPUT; 0 on success. */
int cli_check_output(const char *cmd, const char *const *inputs, int n_inputs, const char *dir,
                     const char *name);

/* File name without directory and without a trailing ".ini":
 * "experiments/gaits/gallop-6.8.ini" -> "gallop-6.8". */
void cli_gait_stem(const char *gait, char *buf, size_t n);

/* A JSON string literal for s (quotes, backslashes, control characters escaped). */
void cli_json_string(FILE *f, const char *s);

/* A JSON number, or null when v is not finite. */
void cli_json_number(FILE *f, double v);

#endif
