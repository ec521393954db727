/* A stable limit cycle after a ground-stiffness cut (the paper's section
 * 2.4.4 and Fig. 7): the paper's 20-cycle stability test (footnote 5,
 * experiments/lib/stability.h) applied to a window of cycles that slides along
 * the run, starting at the first cycle after the cut. Two criteria:
 *   strict (as `horse check`): no trend is significant AND every cycle in the
 *     window is a clean gallop stride;
 *   paper: no trend is significant (footnote 5 as written). */
#ifndef HORSE_RECOVERY_H
#define HORSE_RECOVERY_H

#include "run_record.h"
#include "stability.h"

#define RECOVERY_ALPHA 0.05

/* 1: strides first .. first + n - 1 are a stable limit cycle by the
 * criterion (strict != 0: also every cycle clean); 0: not; -1: the log holds
 * fewer strides. rep is filled when the window exists. */
int recovery_window(const stride_log *log, int first, int n, int strict, stability_report *rep);

/* The first k in [from, from + max_start] whose window of n is stable by the
 * criterion, or -1 (none among the windows the log holds). */
int recovery_first_stable(const stride_log *log, int from, int max_start, int n, int strict,
                          stability_report *rep);

/* When the ground actually changed in a run whose [ground] change_time is
 * `requested`: the first moment at or after it with every foot out of the
 * ground (model/horse.h), from the run's events. NAN if never. */
double recovery_change_time(const run_record *r, double requested);

#endif
