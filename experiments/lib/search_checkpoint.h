/* The checkpoint of `horse search` (GAIT.ini.ckpt): the population after
 * each generation, and what a --resume must match. */
#ifndef HORSE_SEARCH_CHECKPOINT_H
#define HORSE_SEARCH_CHECKPOINT_H

#include <stddef.h>
#include <stdint.h>

#include "search_state.h"

void search_ckpt_path(const char *out, char *buf, size_t n);

int search_write_checkpoint(const search *s, const char *path, int done, const double *pop,
                            const eval_result *res, char *err, size_t errlen);

/* Reads the checkpoint and checks it against s. Returns 0 and fills pop,
 * res, *done; 1 (message in err, for the caller to print) when it is unreadable or does not
 * match. */
int search_read_checkpoint(const search *s, const char *path, int *done, double *pop,
                           eval_result *res, char *err, size_t errlen);

/* FNV-1a over the text of every parameter of the base. */
uint64_t search_config_fingerprint(const horse_config *c);

#endif
