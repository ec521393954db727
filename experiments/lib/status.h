/* The status codes of the analysis library (experiments/lib/). Its functions
 * return one of these, or 128 + the signal when interrupted (interrupt.h),
 * and put any message in the caller's error buffer: the library prints
 * nothing. The values are the command line's exit statuses
 * (experiments/cli/commands.h), so a subcommand can pass one on as it is. */
#ifndef HORSE_STATUS_H
#define HORSE_STATUS_H

enum analysis_status {
    ANALYSIS_OK = 0,
    ANALYSIS_FAILED = 1,         /* the model could not be built, the integrator failed, memory */
    ANALYSIS_BAD_INPUT = 2,      /* a gait the model rejects or the analysis does not apply to */
    ANALYSIS_FELL = 3            /* the horse fell */
};

#endif
