/* horse: the command line of the galloping horse model.
 *   horse SUBCOMMAND [ARGS...]      horse --help      horse help SUBCOMMAND */
#include <stdio.h>
#include <string.h>

#include "commands.h"

static const horse_command commands[] = {
    { "simulate", "run one gait file, write a CSV record and a summary", cmd_simulate, usage_simulate },
    { "bench", "time a gallop on this machine (realtime factor, cost per evaluation)", cmd_bench, usage_bench },
    { "params", "list every gait-file key with default, unit, range", cmd_params, usage_params },
    { "search", "genetic search for the gait parameters of a clean gallop at one speed", cmd_search, usage_search },
    { "check", "test a gait for a stable limit cycle (the paper's 20-cycle trend test)", cmd_check, usage_check },
    { "phases", "limb angles over the intervals of a stride, retraction onsets (Figs. 2-5)", cmd_phases, usage_phases },
    { "sequence", "stick figures of one stride at the phases of Fig. 6, animation frames", cmd_sequence, usage_sequence },
    { "disturb", "soften the ground once in flight, find the new limit cycle (Fig. 7)", cmd_disturb, usage_disturb },
    { "sweep", "stride frequency, length, cost of transport, leg stiffness per gait (Figs. 8-9)", cmd_sweep, usage_sweep },
    { "cut", "largest ground-stiffness cut a gait survives, by bisection (tables)", cmd_cut, usage_cut },
    { "touchdown", "foot velocity at touchdown, force peaks, friction demand per limb", cmd_touchdown, usage_touchdown },
    { "table", "collect the sweep, cut and phases rows into the CSV and LaTeX tables", cmd_table, usage_table },
    { "orbit", "exact limit cycle by multiple shooting, its Floquet multipliers, a start on it", cmd_orbit, usage_orbit },
    { "scan", "how the gallop's stability changes with one key: multipliers from simulation", cmd_scan, usage_scan },
    { "continue", "follow the limit cycle across speed (pseudo-arclength), its multipliers", cmd_continue, usage_continue },
    { "gait", "a gait at any speed of a family's verified stable range, started on its cycle", cmd_gait, usage_gait },
    { "precision", "work-precision study: error of each integrator and accuracy against a converged run", cmd_precision, usage_precision },
    { "regress", "write or check tests/reference/results.csv (numerical regression of the gaits)", cmd_regress, usage_regress },
};
#define N_COMMANDS (sizeof commands / sizeof commands[0])

static void usage(FILE *f)
{
    fprintf(f,
            "usage: horse SUBCOMMAND [ARGS...]\n"
            "       horse help SUBCOMMAND | horse SUBCOMMAND --help\n"
            "\n"
            "A reproduction of Herr & McMahon (2001), \"A galloping horse model\", on Simbody.\n"
            "\n"
            "subcommands:\n");
    for (size_t i = 0; i < N_COMMANDS; i++)
        fprintf(f, "  %-10s %s\n", commands[i].name, commands[i].summary);
    fprintf(f,
            "\n"
            "exit status: 0 success, 1 failure, 2 bad input (command line, gait file),\n"
            "3 the horse fell (simulate, check), 4 not stable (check), 130 interrupted\n");
}

static const horse_command *find(const char *name)
{
    for (size_t i = 0; i < N_COMMANDS; i++)
        if (strcmp(commands[i].name, name) == 0)
            return &commands[i];
    return NULL;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return HORSE_EXIT_BAD_INPUT;
    }
    const char *sub = argv[1];
    if (strcmp(sub, "--help") == 0 || strcmp(sub, "-h") == 0) {
        usage(stdout);
        return HORSE_EXIT_OK;
    }
    if (strcmp(sub, "help") == 0) {
        if (argc == 2) {
            usage(stdout);
            return HORSE_EXIT_OK;
        }
        const horse_command *c = find(argv[2]);
        if (!c || argc > 3) {
            if (c)
                fprintf(stderr, "horse help: one subcommand at a time\n\n");
            else
                fprintf(stderr, "horse help: unknown subcommand '%s'\n\n", argv[2]);
            usage(stderr);
            return HORSE_EXIT_BAD_INPUT;
        }
        c->usage(stdout);
        return HORSE_EXIT_OK;
    }
    const horse_command *c = find(sub);
    if (!c) {
        fprintf(stderr, "horse: unknown %s '%s'\n\n", sub[0] == '-' ? "option" : "subcommand",
                sub);
        usage(stderr);
        return HORSE_EXIT_BAD_INPUT;
    }
    return c->run(argc - 1, argv + 1);
}
