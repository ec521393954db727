/* A branch file: the CSV of horse continue, one row a point (continuation.h), and
 * why the branch ended as its last comment line, so that --resume does not try
 * again. Written whole or not at all (out_file.h). */
#ifndef HORSE_BRANCH_FILE_H
#define HORSE_BRANCH_FILE_H

#include <stddef.h>

#include "continuation.h"

#define BRANCH_FILE_MAX_POINTS 400
#define BRANCH_FILE_ENDED_MARK "# the branch ended"

/* The n points to path, with the provenance of argv; ended (NULL: none) is why
 * the branch ended. A status code (status.h), the message in err. */
int branch_file_write(const char *path, const branch_point *pts, int n, const char *ended,
                      int argc, char **argv, char *err, size_t errlen);

/* The points of path into pts (*n of them; at least `least`, at most
 * BRANCH_FILE_MAX_POINTS). A status code; the message in err. */
int branch_file_read(const char *path, int least, branch_point *pts, int *n, char *err,
                     size_t errlen);

/* The ended line of path, without its "# ", into why (empty if none). */
void branch_file_ended(const char *path, char *why, size_t n);

#endif
