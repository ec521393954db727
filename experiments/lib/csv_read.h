/* Reading back the CSV files the figure subcommands write: '#' comment
 * lines, one header row of column names, then rows of comma-separated
 * fields (no quoting: our fields never hold commas). */
#ifndef HORSE_CSV_READ_H
#define HORSE_CSV_READ_H

#include <stddef.h>

typedef struct csv_table {
    int n_cols, n_rows;
    char **names;               /* n_cols */
    char **cells;               /* n_rows * n_cols, row-major */
    char *text;                 /* the storage every pointer points into */
} csv_table;

/* 0 on success, else -1 with a message in err (a row whose field count
 * differs from the header's is an error). */
int csv_load(const char *path, csv_table *t, char *err, size_t errlen);
void csv_free(csv_table *t);

/* Column index by name, -1 if absent. */
int csv_column(const csv_table *t, const char *name);

/* Field text, NULL if the row or column does not exist. */
const char *csv_text(const csv_table *t, int row, const char *name);

/* Field as a number; NAN if absent or not a number ("nan" is NAN). */
double csv_number(const csv_table *t, int row, const char *name);

#endif
