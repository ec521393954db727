/* The genetic algorithm of `horse search`: its random stream and its
 * operators (selection, crossover, mutation, elitism). */
#ifndef HORSE_SEARCH_GA_H
#define HORSE_SEARCH_GA_H

#include "search_state.h"

/* The best candidates kept unchanged from one generation to the next. */
#define ELITES 2

/* Index of the best candidate: highest fitness, lowest index on a tie. */
int search_best_index(const eval_result *res, int n);

/* Generation 0: the base's genes, then uniform samples. */
void search_first_generation(const search *s, double *pop);

/* Generation g from generation g - 1. keep[i] = 1 for a copied elite (its
 * result is copied too). */
void search_next_generation(const search *s, int g, const double *old, const eval_result *old_res,
                            double *pop, eval_result *res, int *keep);

#endif
