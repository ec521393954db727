/* The genes of `horse search`: which gait-file keys it varies, in which
 * ranges, and how a candidate's values go into a config. */
#ifndef HORSE_SEARCH_GENES_H
#define HORSE_SEARCH_GENES_H

#include <stddef.h>

#include "search_state.h"

/* Where parameter p lives in c. */
double *search_param_field(const gait_param *p, horse_config *c);

/* The candidate x (one value a gene) into c. */
void search_apply_genes(const search *s, const double *x, horse_config *c);

/* Adds or replaces a gene from --gene "section.key=min:max". Returns 0, or
 * 1 with a message in err. */
int search_parse_gene(search *s, const char *text, int *seen_user, char *err, size_t errlen);

/* The paper's six per-speed unknowns, in their ranges at s->speed. */
int search_default_genes(search *s);

#endif
