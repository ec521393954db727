/* What horse continue's two modes share (experiments/cli/continuation.c, the branch;
 * experiments/cli/continuation_verify.c, --verify): the parsed options and the family
 * loaded from the gait files given. */
#ifndef HORSE_CLI_CONTINUATION_H
#define HORSE_CLI_CONTINUATION_H

#include "continuation.h"
#include "family.h"

typedef struct cont_args {
    const char *gaits[FAMILY_MAX];
    int n_gaits;
    const char *out, *verify, *verify_points;
    double from, to, step, accuracy, transient, tolerance;
    int from_set, to_set, points, segments, max_iter, resume, verbose, help;
} cont_args;

/* The gait files of a into f (messages printed). An exit status. */
int continue_load_family(const cont_args *a, family *f);

/* The library's settings from the options. */
cont_settings continue_settings(const cont_args *a);

/* horse continue --verify. An exit status. */
int continue_verify(const cont_args *a, int argc, char **argv);

#endif
