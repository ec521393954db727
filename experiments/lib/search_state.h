/* The state of one `horse search` (experiments/cli/search.c), shared by its
 * files: the settings, the genes, the result of one candidate. */
#ifndef HORSE_SEARCH_STATE_H
#define HORSE_SEARCH_STATE_H

#include <stdint.h>

#include "gait_file.h"
#include "horse.h"
#include "interrupt.h"

#define MAX_GENES 32

typedef struct gene {
    const gait_param *p;
    char name[96];              /* section.key */
    double min, max;
} gene;

typedef struct eval_result {
    double fitness;
    int clean;                  /* clean strides after TRANSIENT */
    double margin;              /* s, smallest retraction margin of the strides after TRANSIENT */
    double t_end;               /* s */
    double speed;               /* m/s, the v of the fitness */
    double touch;               /* the touchdown term G (not checkpointed: recomputed for the summary) */
    double touch_speed;         /* m/s, the worst limb's mean foot speed along the ground at touchdown */
    double touch_slip;          /* m, the s of G */
} eval_result;

typedef struct search {
    horse_config base;          /* gait.speed = U */
    double base_speed;          /* m/s, the base file's own gait.speed */
    double speed, eval_time;
    double steady;              /* weight W of the steadiness term (0: none) */
    double touchdown;           /* weight of the touchdown term G (0: none) */
    double touchdown_over;      /* m/s; < 0: G's u is the worst limb's mean touchdown speed;
                                 * >= 0: the sum over the limbs of its excess over this */
    uint64_t seed;
    int population, generations;
    gene genes[MAX_GENES];
    int n_genes;
    uint64_t fingerprint;       /* of the base config */
} search;

/* SIGINT or SIGTERM came: every loop of the search stops. */
static inline int search_stopped(void)
{
    return interrupt_signal() != 0;
}

static inline double search_clip(double v, double lo, double hi)
{
    return v < lo ? lo : v > hi ? hi : v;
}

#endif
