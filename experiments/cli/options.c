/* Table-driven option parsing (experiments/cli/options.h). */
#include "options.h"

#include <math.h>
#include <string.h>

#include "cli.h"
#include "commands.h"

/* Where the help of an option starts by default:
 * "  --time S            simulated time". */
#define HELP_COLUMN 22

/* A bound as people write it: 3, 0.5, 0.001, 1e5 (not 100000), 1e6 (not
 * 1e+06), 1e-4 (not 0.0001). */
static void bound_text(double v, char *buf, size_t n)
{
    double e = v != 0 ? floor(log10(fabs(v))) : 0;
    double mantissa = v / pow(10, e);
    if ((fabs(v) >= 1e4 || fabs(v) < 1e-3) && v != 0 && mantissa == floor(mantissa))
        snprintf(buf, n, "%ge%d", mantissa, (int)e);
    else
        snprintf(buf, n, "%g", v);
}

/* "(0, 1e6] s", "[3, 511]" */
static void range_text(const opt *o, char *buf, size_t n)
{
    char lo[32], hi[32];
    bound_text(o->min, lo, sizeof lo);
    bound_text(o->max, hi, sizeof hi);
    snprintf(buf, n, "%s%s, %s]%s%s", o->min_open ? "(" : "[", lo, hi, o->unit ? " " : "",
             o->unit ? o->unit : "");
}

int opt_bad_usage(const opt_command *c, const char *fmt, const char *what)
{
    fprintf(stderr, "horse %s: ", c->name);
    fprintf(stderr, fmt, what);
    fprintf(stderr, "\n\n");
    opt_usage(c, stderr);
    return HORSE_EXIT_BAD_INPUT;
}

/* The same with two strings: "--time: 'x' is not ...". */
static int bad_value(const opt_command *c, const opt *o, const char *value)
{
    char range[96] = "";
    if (o->kind == OPT_NUMBER || o->kind == OPT_INTEGER) {
        char r[80];
        range_text(o, r, sizeof r);
        snprintf(range, sizeof range, " in %s", r);
    }
    fprintf(stderr, "horse %s: %s: '%s' is not %s%s\n\n", c->name, o->name, value,
            o->noun ? o->noun : "a valid value", range);
    opt_usage(c, stderr);
    return HORSE_EXIT_BAD_INPUT;
}

void opt_usage(const opt_command *c, FILE *f)
{
    int column = c->help_column > 0 ? c->help_column : HELP_COLUMN;
    if (c->print_synopsis)
        c->print_synopsis(f);
    else
        fputs(c->synopsis, f);
    for (int k = 0; k < c->n_opts; k++) {
        const opt *o = &c->opts[k];
        if (!o->help)
            continue;               /* described in the synopsis instead */
        char left[64];
        if (o->kind == OPT_HELP)
            snprintf(left, sizeof left, "-h, %s", o->name);
        else if (o->metavar)
            snprintf(left, sizeof left, "%s %s", o->name, o->metavar);
        else
            snprintf(left, sizeof left, "%s", o->name);
        fprintf(f, "  %-*s", column - 2, left);
        if (strlen(left) >= (size_t)column - 2)
            fprintf(f, "\n%*s", column, "");
        for (const char *h = o->help; *h; h++) {
            fputc(*h, f);
            if (*h == '\n')
                fprintf(f, "%*s", column, "");
        }
        fputc('\n', f);
    }
    if (c->print_epilog)
        c->print_epilog(f);
    else
        fputs(c->epilog, f);
}

/* "--name VALUE" or "--name=VALUE" for options with a value, "--name" alone
 * for flags: the entry argv[*i] is, or NULL. */
static const opt *find(const opt_command *c, const char *arg)
{
    for (int k = 0; k < c->n_opts; k++) {
        const opt *o = &c->opts[k];
        size_t n = strlen(o->name);
        if (strncmp(arg, o->name, n) != 0)
            continue;
        int takes_value = o->kind != OPT_FLAG && o->kind != OPT_HELP;
        if (arg[n] == '\0' || (takes_value && arg[n] == '='))
            return o;
    }
    if (strcmp(arg, "-h") == 0)
        for (int k = 0; k < c->n_opts; k++)
            if (c->opts[k].kind == OPT_HELP)
                return &c->opts[k];
    return NULL;
}

/* "--out needs a file name", "--time needs a value" */
static int needs_value(const opt_command *c, const opt *o)
{
    if (o->kind == OPT_SET)
        return opt_bad_usage(c, "%s", "--set needs section.key=value");
    fprintf(stderr, "horse %s: %s needs %s\n\n", c->name, o->name,
            (o->kind == OPT_STRING || o->kind == OPT_LIST) && o->noun ? o->noun : "a value");
    opt_usage(c, stderr);
    return HORSE_EXIT_BAD_INPUT;
}

static void *field(void *args, size_t offset)
{
    return (char *)args + offset;
}

static int take_value(const opt_command *c, void *args, const opt *o, const char *v)
{
    switch (o->kind) {
    case OPT_STRING:
        if (!v[0])
            return needs_value(c, o);
        *(const char **)field(args, o->dest) = v;
        return 0;
    case OPT_NUMBER: {
        double x;
        int ok = cli_number(v, o->min, o->max, &x) && !(o->min_open && x <= o->min);
        if (!ok)
            return bad_value(c, o, v);
        *(double *)field(args, o->dest) = x;
        return 0;
    }
    case OPT_INTEGER: {
        double x;
        if (!cli_number(v, o->min, o->max, &x) || x != floor(x))
            return bad_value(c, o, v);
        *(int *)field(args, o->dest) = (int)x;
        return 0;
    }
    case OPT_SET: {
        int *n = field(args, c->n_sets);
        if (*n == CLI_MAX_SETS)
            return opt_bad_usage(c, "%s", "more than 256 --set options");
        ((const char **)field(args, c->sets))[(*n)++] = v;
        return 0;
    }
    case OPT_LIST: {
        opt_list *l = field(args, o->dest);
        if (!v[0])
            return needs_value(c, o);
        if (l->n >= (int)o->max || l->n >= OPT_LIST_MAX) {
            char msg[96];
            snprintf(msg, sizeof msg, "more than %d %s options", l->n, o->name);
            return opt_bad_usage(c, "%s", msg);
        }
        l->item[l->n++] = v;
        return 0;
    }
    }
    return 0;
}

int opt_parse(const opt_command *c, void *args, int argc, char **argv, int *n_positional)
{
    int only_positional = 0;
    *n_positional = 0;
    for (int i = 1; i < argc; i++) {
        const char *arg = argv[i];
        if (only_positional || arg[0] != '-' || strcmp(arg, "-") == 0) {
            if (*n_positional == c->max_positional) {
                if (c->max_positional == 0)
                    fprintf(stderr, "horse %s: unknown argument '%s'\n\n", c->name, arg);
                else if (c->max_positional == 1)
                    fprintf(stderr, "horse %s: one %s only (extra argument '%s')\n\n", c->name,
                            c->positional_what, arg);
                else
                    fprintf(stderr, "horse %s: more than %d %ss\n\n", c->name,
                            c->max_positional, c->positional_what);
                opt_usage(c, stderr);
                return HORSE_EXIT_BAD_INPUT;
            }
            ((const char **)field(args, c->positional))[(*n_positional)++] = arg;
            continue;
        }
        if (strcmp(arg, "--") == 0) {
            only_positional = 1;
            continue;
        }
        const opt *o = find(c, arg);
        if (!o)
            return opt_bad_usage(c, "unknown option '%s'", arg);
        if (o->kind == OPT_FLAG || o->kind == OPT_HELP) {
            *(int *)field(args, o->dest) = 1;
            continue;
        }
        const char *eq = arg + strlen(o->name);
        const char *v;
        if (*eq == '=') {
            v = eq + 1;
        } else if (i + 1 < argc) {
            v = argv[++i];
        } else {
            return needs_value(c, o);
        }
        int rc = take_value(c, args, o, v);
        if (rc)
            return rc;
    }
    return 0;
}
