/* Output files of the figure and table subcommands: each is written to
 * PATH.tmp.PID in the same directory and renamed to PATH only when it is
 * complete, so a reader (gnuplot, make figures' freshness test) never sees a
 * half-written file. */
#ifndef HORSE_OUT_FILE_H
#define HORSE_OUT_FILE_H

#include <stddef.h>
#include <stdio.h>

typedef struct out_file {
    FILE *f;                    /* write here */
    char path[4096];
    char tmp[4160];
} out_file;

/* Open DIR/NAME (dir may be NULL: name is the path), creating its directory
 * if missing. 0 on success, else -1 with a message in err. */
int out_file_open(out_file *o, const char *dir, const char *name, char *err, size_t errlen);

/* Flush, close, rename into place. 0 on success, else -1 with a message in
 * err (the temporary file is removed). */
int out_file_commit(out_file *o, char *err, size_t errlen);

/* Close and remove the temporary file (no-op if not open). */
void out_file_abort(out_file *o);

/* mkdir -p. 0 on success, else -1 with a message in err. */
int out_mkdir(const char *dir, char *err, size_t errlen);

/* "# " comment lines naming what wrote the file: the command line and the
 * gait file, then the free text (may hold several lines, may be NULL). */
void out_provenance(FILE *f, int argc, char **argv, const char *text);

#endif
