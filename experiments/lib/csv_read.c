/* Reading our own CSV files back (experiments/lib/csv_read.h). */
#include "csv_read.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char *slurp(const char *path, char *err, size_t errlen)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return NULL;
    }
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap + 1);
    while (buf) {
        n += fread(buf + n, 1, cap - n, f);
        if (n < cap)
            break;
        cap *= 2;
        char *b = realloc(buf, cap + 1);
        if (!b) {
            free(buf);
            buf = NULL;
        } else {
            buf = b;
        }
    }
    int bad = ferror(f);
    fclose(f);
    if (!buf || bad) {
        free(buf);
        snprintf(err, errlen, "%s: cannot read", path);
        return NULL;
    }
    buf[n] = '\0';
    return buf;
}

/* Split line (modified in place) at commas into out[max]; returns the count. */
static int split(char *line, char **out, int max)
{
    int n = 0;
    char *p = line;
    for (;;) {
        if (n < max)
            out[n] = p;
        n++;
        char *c = strchr(p, ',');
        if (!c)
            break;
        *c = '\0';
        p = c + 1;
    }
    return n;
}

int csv_load(const char *path, csv_table *t, char *err, size_t errlen)
{
    memset(t, 0, sizeof *t);
    t->text = slurp(path, err, errlen);
    if (!t->text)
        return -1;
    /* Count lines to size the arrays. */
    size_t lines = 1;
    for (const char *p = t->text; *p; p++)
        lines += *p == '\n';
    char **fields = NULL;
    int cap_fields = 0, header = 0, lineno = 0;
    char *save = t->text;
    while (save && *save) {
        char *line = save;
        char *nl = strchr(line, '\n');
        if (nl) {
            *nl = '\0';
            save = nl + 1;
        } else {
            save = NULL;
        }
        lineno++;
        size_t len = strlen(line);
        if (len && line[len - 1] == '\r')
            line[--len] = '\0';
        if (line[0] == '#' || line[0] == '\0')
            continue;
        if (!header) {
            int n = split(line, NULL, 0);
            /* split with max 0 only counts; do it again for real */
            t->names = malloc(sizeof *t->names * (size_t)n);
            cap_fields = n;
            fields = malloc(sizeof *fields * lines * (size_t)n);
            if (!t->names || !fields) {
                free(fields);
                csv_free(t);
                snprintf(err, errlen, "%s: out of memory", path);
                return -1;
            }
            /* The counting pass cut the line at its commas: walk the pieces. */
            char *p = line;
            for (int k = 0; k < n; k++) {
                t->names[k] = p;
                p += strlen(p) + 1;
            }
            t->n_cols = n;
            header = 1;
            continue;
        }
        char *row[1024];
        int n = split(line, row, 1024);
        if (n != t->n_cols) {
            snprintf(err, errlen, "%s:%d: %d fields, the header has %d", path, lineno, n,
                     t->n_cols);
            free(fields);
            csv_free(t);
            return -1;
        }
        for (int k = 0; k < n; k++)
            fields[(size_t)t->n_rows * (size_t)cap_fields + (size_t)k] = row[k];
        t->n_rows++;
    }
    if (!header) {
        snprintf(err, errlen, "%s: no header row", path);
        csv_free(t);
        return -1;
    }
    t->cells = fields;
    return 0;
}

void csv_free(csv_table *t)
{
    free(t->names);
    free(t->cells);
    free(t->text);
    memset(t, 0, sizeof *t);
}

int csv_column(const csv_table *t, const char *name)
{
    for (int k = 0; k < t->n_cols; k++)
        if (strcmp(t->names[k], name) == 0)
            return k;
    return -1;
}

const char *csv_text(const csv_table *t, int row, const char *name)
{
    int c = csv_column(t, name);
    if (c < 0 || row < 0 || row >= t->n_rows)
        return NULL;
    return t->cells[(size_t)row * (size_t)t->n_cols + (size_t)c];
}

double csv_number(const csv_table *t, int row, const char *name)
{
    const char *s = csv_text(t, row, name);
    if (!s || !s[0])
        return NAN;
    char *end;
    double v = strtod(s, &end);
    return *end == '\0' ? v : NAN;
}
