/* The subcommands of `horse` (experiments/cli/horse.c dispatches to them).
 * Each gets argv[0] = its own name and handles its own --help. */
#ifndef HORSE_COMMANDS_H
#define HORSE_COMMANDS_H

#include <stdio.h>

#include "status.h"

/* Exit statuses shared by every subcommand. */
enum horse_exit {
    HORSE_EXIT_OK = 0,
    HORSE_EXIT_FAILURE = 1,      /* internal failure: integrator, I/O */
    HORSE_EXIT_BAD_INPUT = 2,    /* bad command line or gait file */
    HORSE_EXIT_FELL = 3,         /* simulate: the horse fell */
    HORSE_EXIT_UNSTABLE = 4,     /* check: ran, but not a stable limit cycle */
    HORSE_EXIT_INTERRUPTED = 130 /* SIGINT (SIGTERM: 143) */
};

/* The analysis library's status codes (experiments/lib/status.h) pass on as they are. */
_Static_assert((int)ANALYSIS_OK == (int)HORSE_EXIT_OK &&
                   (int)ANALYSIS_FAILED == (int)HORSE_EXIT_FAILURE &&
                   (int)ANALYSIS_FELL == (int)HORSE_EXIT_FELL,
               "status.h and commands.h disagree");

typedef struct horse_command {
    const char *name;
    const char *summary;                 /* one line for `horse --help` */
    int (*run)(int argc, char **argv);
    void (*usage)(FILE *f);
} horse_command;

int cmd_simulate(int argc, char **argv);
void usage_simulate(FILE *f);

int cmd_bench(int argc, char **argv);
void usage_bench(FILE *f);

int cmd_params(int argc, char **argv);
void usage_params(FILE *f);

int cmd_search(int argc, char **argv);
void usage_search(FILE *f);

int cmd_check(int argc, char **argv);
void usage_check(FILE *f);

int cmd_continue(int argc, char **argv);
void usage_continue(FILE *f);

int cmd_gait(int argc, char **argv);
void usage_gait(FILE *f);

/* The figure and table experiments (make figures). */
int cmd_phases(int argc, char **argv);
void usage_phases(FILE *f);

int cmd_sequence(int argc, char **argv);
void usage_sequence(FILE *f);

int cmd_disturb(int argc, char **argv);
void usage_disturb(FILE *f);

int cmd_sweep(int argc, char **argv);
void usage_sweep(FILE *f);

int cmd_cut(int argc, char **argv);
void usage_cut(FILE *f);

int cmd_table(int argc, char **argv);
void usage_table(FILE *f);

/* How each foot meets the ground: touchdown velocity, force peaks, friction. */
int cmd_touchdown(int argc, char **argv);
void usage_touchdown(FILE *f);

/* The gallop's exact limit cycle and its Floquet multipliers (docs/orbit.md). */
int cmd_orbit(int argc, char **argv);
void usage_orbit(FILE *f);

/* How the gallop's stability changes with one key, from simulation (docs/orbit.md). */
int cmd_scan(int argc, char **argv);
void usage_scan(FILE *f);

/* Numerics: the work-precision study and the numerical regression check. */
int cmd_precision(int argc, char **argv);
void usage_precision(FILE *f);

int cmd_regress(int argc, char **argv);
void usage_regress(FILE *f);

#endif
