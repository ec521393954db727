/* The genes of `horse search` (search_genes.h). */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gait_file.h"
#include "search_genes.h"

double *search_param_field(const gait_param *p, horse_config *c)
{
    return (double *)((char *)c + p->offset);
}

void search_apply_genes(const search *s, const double *x, horse_config *c)
{
    for (int k = 0; k < s->n_genes; k++)
        *search_param_field(s->genes[k].p, c) = x[k];
}

/* Adds or replaces a gene. Returns 0, or 1 with a message in err. */
static int add_gene(search *s, const char *section, const char *key, double lo, double hi,
                    char *err, size_t errlen)
{
    const gait_param *p = gait_param_find(section, key);
    if (!p) {
        snprintf(err, errlen, "unknown key '%s.%s' (`horse params` lists them)", section, key);
        return 1;
    }
    if (p->type != GP_DOUBLE) {
        snprintf(err, errlen, "%s.%s is not a real number; only real numbers can be genes",
                 section, key);
        return 1;
    }
    if (strcmp(section, "gait") == 0 && strcmp(key, "speed") == 0) {
        snprintf(err, errlen, "gait.speed is --speed, not a gene");
        return 1;
    }
    char range[160];
    gait_param_range(p, range, sizeof range);
    if (!(lo < hi)) {
        snprintf(err, errlen, "%s.%s: the range needs min < max (got %.17g:%.17g)", section, key,
                 lo, hi);
        return 1;
    }
    if (lo < p->min || hi > p->max || (p->min_open && lo == p->min)) {
        snprintf(err, errlen, "%s.%s: %.17g:%.17g leaves the allowed range %s", section, key, lo,
                 hi, range);
        return 1;
    }
    gene *g = NULL;
    for (int k = 0; k < s->n_genes; k++)
        if (s->genes[k].p == p)
            g = &s->genes[k];
    if (!g) {
        if (s->n_genes == MAX_GENES) {
            snprintf(err, errlen, "more than %d genes", MAX_GENES);
            return 1;
        }
        g = &s->genes[s->n_genes++];
    }
    g->p = p;
    snprintf(g->name, sizeof g->name, "%s.%s", section, key);
    g->min = lo;
    g->max = hi;
    return 0;
}

/* "section.key=min:max" */
int search_parse_gene(search *s, const char *text, int *seen_user, char *err, size_t errlen)
{
    char buf[256], sec[64], key[96];
    if (strlen(text) >= sizeof buf) {
        snprintf(err, errlen, "--gene '%s': too long", text);
        return 1;
    }
    strcpy(buf, text);
    char *eq = strchr(buf, '=');
    char *dot = strchr(buf, '.');
    char *colon = eq ? strchr(eq + 1, ':') : NULL;
    if (!eq || !dot || dot > eq || !colon || dot == buf || dot + 1 == eq ||
        (size_t)(dot - buf) >= sizeof sec || (size_t)(eq - dot - 1) >= sizeof key) {
        snprintf(err, errlen, "--gene '%s': expected section.key=min:max", text);
        return 1;
    }
    memcpy(sec, buf, (size_t)(dot - buf));
    sec[dot - buf] = '\0';
    memcpy(key, dot + 1, (size_t)(eq - dot - 1));
    key[eq - dot - 1] = '\0';
    *colon = '\0';
    char *end;
    double lo, hi;
    errno = 0;
    lo = strtod(eq + 1, &end);
    if (end == eq + 1 || *end || !isfinite(lo)) {
        snprintf(err, errlen, "--gene '%s': '%s' is not a number", text, eq + 1);
        return 1;
    }
    hi = strtod(colon + 1, &end);
    if (end == colon + 1 || *end || !isfinite(hi)) {
        snprintf(err, errlen, "--gene '%s': '%s' is not a number", text, colon + 1);
        return 1;
    }
    const gait_param *p = gait_param_find(sec, key);
    for (int k = 0; p && k < s->n_genes; k++)
        if (s->genes[k].p == p && seen_user[k]) {
            snprintf(err, errlen, "--gene '%s': %s.%s is given twice", text, sec, key);
            return 1;
        }
    char why[400];
    if (add_gene(s, sec, key, lo, hi, why, sizeof why) != 0) {
        snprintf(err, errlen, "--gene '%s': %s", text, why);
        return 1;
    }
    for (int k = 0; k < s->n_genes; k++)
        if (s->genes[k].p == p)
            seen_user[k] = 1;
    return 0;
}

int search_default_genes(search *s)
{
    static const char *const angles[] = { "hind1_angle", "hind2_angle", "fore1_angle",
                                          "fore2_angle" };
    char err[256];
    double U = s->speed;
    for (int k = 0; k < 4; k++)
        if (add_gene(s, "gait", angles[k], -0.3, 0.9, err, sizeof err))
            return 1;
    if (add_gene(s, "gait", "v_target_hind", fmax(0.0, U - 0.5), fmin(20.0, U + 2.5), err,
                 sizeof err))
        return 1;
    if (add_gene(s, "gait", "v_target_fore", fmax(0.0, U - 2.0), fmin(20.0, U + 0.5), err,
                 sizeof err))
        return 1;
    return 0;
}
