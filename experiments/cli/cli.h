/* Small helpers shared by the subcommands: option parsing in the style of
 * `horse simulate` and `horse check`, and reading a gait file with its
 * --set overrides into a checked horse_config. */
#ifndef HORSE_CLI_H
#define HORSE_CLI_H

#include <stddef.h>
#include <stdio.h>
#include "horse.h"

#define CLI_MAX_SETS 256

/* "--name VALUE" or "--name=VALUE": returns 1 and sets *value if argv[*i] is
 * the option (advancing *i past a separate value); sets *missing if the
 * value is absent. Returns 0 if argv[*i] is another option. */
int cli_option_value(int argc, char **argv, int *i, const char *name, const char **value,
                     int *missing);

/* "--set S.K=V" or "--set=S.K=V": returns 1 if argv[*i] is the option, which
 * then goes to sets[*n_sets] (at most CLI_MAX_SETS) unless *problem names what
 * is wrong with it; returns 0 (and *problem NULL) if argv[*i] is another one. */
int cli_set_option(int argc, char **argv, int *i, const char **sets, int *n_sets,
                   const char **problem);

/* A whole finite number in [min, max]: 1 and *out set, else 0. */
int cli_number(const char *s, double min, double max, double *out);

/* A whole finite number in (0, max]. */
int cli_positive(const char *s, double max, double *out);

/* A whole integer in [min, max]. */
int cli_integer(const char *s, int min, int max, int *out);

/* Read the gait file, set the output interval (> 0: seconds between
 * samples; <= 0: keep the file's), apply the --set overrides in order and
 * check the result. On failure prints "horse CMD: message" to stderr and
 * returns HORSE_EXIT_BAD_INPUT; 0 on success. */
int cli_load_config(const char *cmd, const char *gait, const char *const *sets, int n_sets,
                    double output_interval, horse_config *cfg);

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
