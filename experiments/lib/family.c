/* A family of gaits (family.h). */
#include "family.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "gait_file.h"
#include "status.h"

static int by_speed(const horse_config *x, const horse_config *y)
{
    return (x->gait.speed > y->gait.speed) - (x->gait.speed < y->gait.speed);
}

int family_make(family *f, const horse_config *cfg, const char *const *path, int n,
                char *err, size_t errlen)
{
    f->n = n;
    for (int i = 0; i < n; i++)
        if (cfg[i].sim.drive != DRIVE_GALLOP || cfg[i].ground.change_time >= 0 ||
            cfg[i].state_given) {
            snprintf(err, errlen, "%s: a family member must gallop autonomously from its "
                                  "[start] (sim.drive gallop, no ground.change_time, no "
                                  "[state])", path[i]);
            return ANALYSIS_BAD_INPUT;
        }
    /* Insertion sort of indices: the paths go with their configs. */
    int order[FAMILY_MAX];
    for (int i = 0; i < n; i++)
        order[i] = i;
    for (int i = 1; i < n; i++)
        for (int j = i; j > 0 && by_speed(&cfg[order[j - 1]], &cfg[order[j]]) > 0; j--) {
            int t = order[j];
            order[j] = order[j - 1];
            order[j - 1] = t;
        }
    for (int i = 0; i < n; i++) {
        f->cfg[i] = cfg[order[i]];
        f->path[i] = path[order[i]];
        if (i > 0 && !(f->cfg[i].gait.speed > f->cfg[i - 1].gait.speed)) {
            snprintf(err, errlen, "%s and %s have the same gait.speed (%g m/s)", f->path[i - 1],
                     f->path[i], f->cfg[i].gait.speed);
            return ANALYSIS_BAD_INPUT;
        }
    }
    size_t count;
    const gait_param *params = gait_params(&count);
    for (int i = 1; i < n; i++)
        for (size_t k = 0; k < count; k++) {
            const gait_param *p = &params[k];
            if (strcmp(p->section, "gait") == 0 || strcmp(p->section, "start") == 0)
                continue;
            char v0[64], v1[64];
            gait_param_format(p, &f->cfg[0], v0, sizeof v0);
            gait_param_format(p, &f->cfg[i], v1, sizeof v1);
            if (strcmp(v0, v1) != 0) {
                snprintf(err, errlen, "%s.%s differs: %s in %s, %s in %s (a family shares "
                                      "every key outside [gait] and [start])",
                         p->section, p->key, v0, f->path[0], v1, f->path[i]);
                return ANALYSIS_BAD_INPUT;
            }
        }
    return ANALYSIS_OK;
}

horse_gait family_at(const family *f, double u)
{
    int i = 0;
    while (i + 2 < f->n && u > f->cfg[i + 1].gait.speed)
        i++;
    const horse_gait *g0 = &f->cfg[i].gait, *g1 = &f->cfg[i + 1].gait;
    double w = (u - g0->speed) / (g1->speed - g0->speed);
    horse_gait g;
    g.speed = u;
    for (int l = 0; l < LIMB_COUNT; l++)
        g.aerial_angle[l] = g0->aerial_angle[l] + w * (g1->aerial_angle[l] - g0->aerial_angle[l]);
    g.v_target_hind = g0->v_target_hind + w * (g1->v_target_hind - g0->v_target_hind);
    g.v_target_fore = g0->v_target_fore + w * (g1->v_target_fore - g0->v_target_fore);
    return g;
}

int family_member(const family *f, double u)
{
    int member = -1;
    for (int i = 0; i < f->n; i++)
        if (fabs(f->cfg[i].gait.speed - u) < 1e-9)
            member = i;
    return member;
}
