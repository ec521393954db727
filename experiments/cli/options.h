/* The option table of a subcommand: each option is one entry (name, kind,
 * destination, range, metavar, help), and the parser, its error messages and
 * the option list of --help are all made from that entry, so a range is
 * typed once.
 *
 * Messages: "horse CMD: --time: 'x' is not a time in (0, 1e6] s", "horse CMD:
 * --time needs a value", "horse CMD: unknown option '--x'", each followed by
 * the usage text on stderr and exit status 2 (HORSE_EXIT_BAD_INPUT). */
#ifndef HORSE_OPTIONS_H
#define HORSE_OPTIONS_H

#include <stddef.h>
#include <stdio.h>

enum opt_kind {
    OPT_FLAG,        /* int *dest = 1 */
    OPT_HELP,        /* -h, --help: int *dest = 1 */
    OPT_STRING,      /* const char **dest = the value, which must not be empty */
    OPT_NUMBER,      /* double *dest, a finite number in [min, max] ((min, max] if min_open) */
    OPT_INTEGER,     /* int *dest, a whole number in [min, max] */
    OPT_SET,         /* --set S.K=V: appended to the command's sets (CLI_MAX_SETS) */
    OPT_LIST         /* opt_list *dest: each value appended, at most max of them;
                      * the value must not be empty */
};

/* The values of a repeatable option other than --set, in order. */
#define OPT_LIST_MAX 32
typedef struct opt_list {
    const char *item[OPT_LIST_MAX];
    int n;
} opt_list;

typedef struct opt {
    const char *name;           /* "--time" (OPT_HELP: "--help"; -h is implied) */
    int kind;                   /* enum opt_kind */
    size_t dest;                /* offsetof(the command's argument struct, field) */
    double min, max;            /* OPT_NUMBER, OPT_INTEGER; OPT_LIST: max = how many */
    int min_open;               /* OPT_NUMBER: min itself is not allowed */
    const char *metavar;        /* "S"; NULL for flags */
    const char *noun;           /* what a value is: "a time", "a file name"
                                 * (OPT_STRING, OPT_LIST: "--out needs a file name") */
    const char *unit;           /* after the range in messages: "s"; NULL: none */
    const char *help;           /* the --help line; '\n' continues it under the column;
                                 * NULL: not listed (the synopsis describes it) */
} opt;

typedef struct opt_command {
    const char *name;           /* "simulate" */
    const char *synopsis;       /* --help text before the option list (no printf escapes) */
    const char *epilog;         /* --help text after it */
    /* Instead of the strings, when not NULL: for text that prints numbers. */
    void (*print_synopsis)(FILE *f);
    void (*print_epilog)(FILE *f);
    const opt *opts;
    int n_opts;
    size_t positional;          /* offset of a const char *[max_positional] */
    int max_positional;
    const char *positional_what;    /* "gait file": messages "one gait file only" */
    size_t sets, n_sets;        /* OPT_SET: offsets of const char *[CLI_MAX_SETS] and int */
    int help_column;            /* where the option help starts; 0: 22 */
} opt_command;

/* The --help text: synopsis, one line (or more) per option, epilog. */
void opt_usage(const opt_command *c, FILE *f);

/* Parse argv[1..argc-1] into the fields of args. 0 on success, else prints
 * the message and the usage to stderr and returns HORSE_EXIT_BAD_INPUT.
 * *n_positional gets the count of positional arguments; "--" ends the
 * options and "-" is a positional argument. */
int opt_parse(const opt_command *c, void *args, int argc, char **argv, int *n_positional);

/* "horse CMD: " + the message, then the usage on stderr; returns
 * HORSE_EXIT_BAD_INPUT. For checks the table cannot express. */
int opt_bad_usage(const opt_command *c, const char *fmt, const char *what);

#endif
