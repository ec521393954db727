/* Every output file of the command line goes through here, so that no output
 * ever destroys a file:
 *   - "-" is standard output, and so is a name of it (/dev/stdout);
 *   - an output that names an input of the same run (same device and inode,
 *     so also through a symlink or a hard link) is refused;
 *   - a new or existing regular file is written to TARGET.tmp.PID beside it and
 *     renamed onto it only when complete, so a reader (gnuplot, make figures'
 *     freshness test) never sees a half-written file; for a symlink TARGET is
 *     the file it points to, so the link stays a link;
 *   - anything else that exists (a device such as /dev/null, a FIFO, a path
 *     under /dev or /proc such as /dev/stdout, a symlink to one of these) is
 *     opened and written in place, never replaced;
 *   - every write, flush and close is checked: a failure leaves no temporary
 *     file and nothing new under the final name;
 *   - after SIGINT or SIGTERM (experiments/lib/interrupt.h) nothing is committed. */
#ifndef HORSE_OUT_FILE_H
#define HORSE_OUT_FILE_H

#include <stddef.h>
#include <stdio.h>

typedef struct out_file {
    FILE *f;                    /* write here */
    char path[4096];            /* the name as given, for messages */
    char target[4096];          /* where the bytes go: path, or a symlink's target */
    char tmp[4160];             /* the temporary file; "" when written in place */
    int in_place;               /* standard output, a device, a FIFO */
} out_file;

/* Remember PATH as an input of this run (a gait file, a CSV read): outputs
 * that name the same file are refused. Inputs that do not exist are ignored. */
void out_file_input(const char *path);

/* Check, before the work, that DIR/NAME (dir may be NULL: name is the path)
 * may be written: not an input, not a symlink loop, and (dir NULL) its folder
 * exists. 0, else -1 and a message. */
int out_file_check(const char *dir, const char *name, char *err, size_t errlen);

/* 1 if path is "-" or names this process's standard output. */
int out_file_is_stdout(const char *path);

/* Open DIR/NAME for writing. DIR, a command's own output folder, is made if
 * missing; with dir NULL the folder of NAME must exist (as for cp). 0 on
 * success, else -1 with a message naming the path in err. */
int out_file_open(out_file *o, const char *dir, const char *name, char *err, size_t errlen);

/* Flush, check, close and rename into place. 0 on success, else -1 with a
 * message naming the path in err (the temporary file is removed). */
int out_file_commit(out_file *o, char *err, size_t errlen);

/* Close and remove the temporary file (no-op if not open). */
void out_file_abort(out_file *o);

/* mkdir -p. 0 on success, else -1 with a message in err. */
int out_mkdir(const char *dir, char *err, size_t errlen);

/* "# " comment lines naming what wrote the file: the command line and the
 * gait file, then the free text (may hold several lines, may be NULL). */
void out_provenance(FILE *f, int argc, char **argv, const char *text);

#endif
