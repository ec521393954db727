/* Sliding-window stability after a ground cut (experiments/lib/recovery.h). */
#include "recovery.h"

#include <math.h>

int recovery_window(const stride_log *log, int first, int n, int strict, stability_report *rep)
{
    if (first < 0 || first + n > log->count)
        return -1;
    if (stability_assess(log, first, n, RECOVERY_ALPHA, rep) != 0)
        return -1;
    return rep->stable && (!strict || rep->clean_cycles == n);
}

int recovery_first_stable(const stride_log *log, int from, int max_start, int n, int strict,
                          stability_report *rep)
{
    for (int k = from; k <= from + max_start; k++) {
        int w = recovery_window(log, k, n, strict, rep);
        if (w < 0)
            return -1;
        if (w == 1)
            return k;
    }
    return -1;
}

double recovery_change_time(const run_record *r, double requested)
{
    int contact[LIMB_COUNT] = { 0 };
    int n = 0;
    for (size_t k = 0; k < r->n_events; k++) {
        const run_event *e = &r->events[k];
        if (e->t >= requested && n == 0)
            return requested;       /* every foot was already out at that moment */
        if (e->kind == HORSE_EV_TOUCHDOWN && !contact[e->limb]) {
            contact[e->limb] = 1;
            n++;
        } else if (e->kind == HORSE_EV_LIFTOFF && contact[e->limb]) {
            contact[e->limb] = 0;
            if (--n == 0 && e->t >= requested)
                return e->t;
        }
    }
    return n == 0 && r->result.t_end >= requested ? requested : NAN;
}
