/* `horse params`: the parameter table (model/config_params.c) as gait-file keys. */
#include <stddef.h>

#include "commands.h"
#include "gait_file.h"
#include "options.h"

typedef struct params_args {
    int markdown, help;
} params_args;

#define ARG(field) offsetof(params_args, field)

static const opt params_opts[] = {
    { "--markdown", OPT_FLAG, ARG(markdown), 0, 0, 0, NULL, NULL, NULL,
      "print a Markdown table" },
    { "--help", OPT_HELP, ARG(help), 0, 0, 0, NULL, NULL, NULL, "this text" },
};

static const opt_command params_command = {
    "params",
    "usage: horse params [--markdown]\n"
    "\n"
    "List every key a gait file (or simulate --set section.key=value) accepts:\n"
    "section.key, default, SI unit, allowed range and a one-line description.\n"
    "The seven [gait] keys are required in every gait file; every other key\n"
    "overrides the model's default.\n"
    "\n",
    "",
    NULL, NULL,
    params_opts, sizeof params_opts / sizeof params_opts[0],
    0, 0, NULL, 0, 0, 15,
};

void usage_params(FILE *f)
{
    opt_usage(&params_command, f);
}

int cmd_params(int argc, char **argv)
{
    params_args a = { 0, 0 };
    int n;
    int rc = opt_parse(&params_command, &a, argc, argv, &n);
    if (rc)
        return rc;
    if (a.help) {
        usage_params(stdout);
        return HORSE_EXIT_OK;
    }
    gait_params_print(stdout, a.markdown);
    return fflush(stdout) == 0 ? HORSE_EXIT_OK : HORSE_EXIT_FAILURE;
}
