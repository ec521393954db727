/* A family of gaits: gait files that share every fixed parameter (every key
 * outside [gait] and [start]) and differ in the paper's six per-speed unknowns,
 * ordered by gait.speed. Between two members the unknowns are linear in the nominal
 * speed U; beyond the ends, along the end interval (docs/orbit.md, "Continuation
 * across speed"). */
#ifndef HORSE_FAMILY_H
#define HORSE_FAMILY_H

#include <stddef.h>

#include "horse.h"

#define FAMILY_MAX 32

typedef struct family {
    int n;
    horse_config cfg[FAMILY_MAX];    /* ordered by gait.speed */
    const char *path[FAMILY_MAX];    /* the caller's names of the members, same order */
} family;

/* f from n loaded configurations and their paths (2 <= n <= FAMILY_MAX): sorted by
 * speed, checked to gallop autonomously, to have distinct speeds and to share every
 * fixed parameter. A status code (status.h); the message names the file and key. */
int family_make(family *f, const horse_config *cfg, const char *const *path, int n,
                char *err, size_t errlen);

/* The six unknowns at nominal speed u (m/s). */
horse_gait family_at(const family *f, double u);

/* The member whose speed is u (within 1e-9 m/s), or -1. */
int family_member(const family *f, double u);

#endif
