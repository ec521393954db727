/* Helpers for the figure and table subcommands (experiments/cli/cli.h). */
#include "cli.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "gait_file.h"
#include "out_file.h"

int cli_number(const char *s, double min, double max, double *out)
{
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    if (end == s || *end != '\0' || !isfinite(v) || v < min || v > max)
        return 0;
    *out = v;
    return 1;
}

int cli_load_config(const char *cmd, const char *gait, const char *const *sets, int n_sets,
                    double output_interval, horse_config *cfg)
{
    char err[1024];
    if (gait_file_read(gait, cfg, err, sizeof err) != GAIT_OK) {
        fprintf(stderr, "horse %s: %s\n", cmd, err);
        return HORSE_EXIT_BAD_INPUT;
    }
    if (output_interval > 0)
        cfg->sim.output_interval = output_interval;
    for (int i = 0; i < n_sets; i++) {
        if (gait_file_set(cfg, sets[i], err, sizeof err) != GAIT_OK) {
            fprintf(stderr, "horse %s: %s\n", cmd, err);
            return HORSE_EXIT_BAD_INPUT;
        }
    }
    if (horse_config_check(cfg, err, sizeof err) != 0) {
        fprintf(stderr, "horse %s: %s: %s\n", cmd, gait, err);
        return HORSE_EXIT_BAD_INPUT;
    }
    return 0;
}

int cli_check_output(const char *cmd, const char *const *inputs, int n_inputs, const char *dir,
                     const char *name)
{
    for (int i = 0; i < n_inputs; i++)
        out_file_input(inputs[i]);
    char err[1024];
    if (name && out_file_check(dir, name, err, sizeof err) != 0) {
        fprintf(stderr, "horse %s: %s\n", cmd, err);
        return HORSE_EXIT_BAD_INPUT;
    }
    return 0;
}

void cli_gait_stem(const char *gait, char *buf, size_t n)
{
    const char *base = strrchr(gait, '/');
    base = base ? base + 1 : gait;
    size_t len = strlen(base);
    if (len > 4 && strcmp(base + len - 4, ".ini") == 0)
        len -= 4;
    if (len >= n)
        len = n - 1;
    memcpy(buf, base, len);
    buf[len] = '\0';
}

void cli_json_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        unsigned char ch = (unsigned char)*s;
        if (ch == '"' || ch == '\\')
            fprintf(f, "\\%c", ch);
        else if (ch == '\n')
            fputs("\\n", f);
        else if (ch < 0x20)
            fprintf(f, "\\u%04x", ch);
        else
            fputc(ch, f);
    }
    fputc('"', f);
}

void cli_json_number(FILE *f, double v)
{
    if (isfinite(v))
        fprintf(f, "%.9g", v);
    else
        fputs("null", f);
}

int cli_load_family(const char *cmd, const char *const *paths, int n, family *f)
{
    static horse_config loaded[FAMILY_MAX];
    for (int i = 0; i < n; i++) {
        int rc = cli_load_config(cmd, paths[i], NULL, 0, 0, &loaded[i]);
        if (rc)
            return rc;
    }
    char err[1024];
    int rc = family_make(f, loaded, paths, n, err, sizeof err);
    if (rc)
        fprintf(stderr, "horse %s: %s\n", cmd, err);
    return rc;
}
