/* Atomically written output files (experiments/out_file.h). */
#define _POSIX_C_SOURCE 200809L

#include "out_file.h"

#include <errno.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int out_file_open(out_file *o, const char *dir, const char *name, char *err, size_t errlen)
{
    memset(o, 0, sizeof *o);
    int n = dir ? snprintf(o->path, sizeof o->path, "%s/%s", dir, name)
                : snprintf(o->path, sizeof o->path, "%s", name);
    if (n < 0 || (size_t)n >= sizeof o->path) {
        snprintf(err, errlen, "%s: path too long", name);
        return -1;
    }
    /* The directory is created if missing. */
    char parent[sizeof o->path];
    memcpy(parent, o->path, sizeof parent);
    char *slash = strrchr(parent, '/');
    if (slash && slash != parent) {
        *slash = '\0';
        if (out_mkdir(parent, err, errlen) != 0)
            return -1;
    }
    snprintf(o->tmp, sizeof o->tmp, "%s.tmp.%ld", o->path, (long)getpid());
    o->f = fopen(o->tmp, "w");
    if (!o->f) {
        snprintf(err, errlen, "%s: cannot create: %s", o->tmp, strerror(errno));
        return -1;
    }
    return 0;
}

int out_file_commit(out_file *o, char *err, size_t errlen)
{
    if (!o->f) {
        snprintf(err, errlen, "%s: not open", o->path);
        return -1;
    }
    int bad = ferror(o->f);
    int saved = errno;
    if (fclose(o->f) != 0 && !bad) {
        bad = 1;
        saved = errno;
    }
    o->f = NULL;
    if (bad) {
        snprintf(err, errlen, "%s: write failed: %s", o->tmp, strerror(saved));
        remove(o->tmp);
        return -1;
    }
    if (rename(o->tmp, o->path) != 0) {
        snprintf(err, errlen, "%s: cannot rename to %s: %s", o->tmp, o->path, strerror(errno));
        remove(o->tmp);
        return -1;
    }
    return 0;
}

void out_file_abort(out_file *o)
{
    if (!o->f)
        return;
    fclose(o->f);
    o->f = NULL;
    remove(o->tmp);
}

int out_mkdir(const char *dir, char *err, size_t errlen)
{
    char buf[4096];
    size_t len = strlen(dir);
    if (len == 0 || len >= sizeof buf) {
        snprintf(err, errlen, "bad directory name '%s'", dir);
        return -1;
    }
    memcpy(buf, dir, len + 1);
    for (size_t i = 1; i <= len; i++) {
        if (buf[i] != '/' && buf[i] != '\0')
            continue;
        char c = buf[i];
        buf[i] = '\0';
        if (mkdir(buf, 0777) != 0 && errno != EEXIST) {
            snprintf(err, errlen, "%s: cannot create directory: %s", buf, strerror(errno));
            return -1;
        }
        buf[i] = c;
    }
    struct stat st;
    if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode)) {
        snprintf(err, errlen, "%s: not a directory", dir);
        return -1;
    }
    return 0;
}

void out_provenance(FILE *f, int argc, char **argv, const char *text)
{
    fputs("# written by: horse", f);
    for (int i = 0; i < argc; i++)
        fprintf(f, " %s", argv[i]);
    fputc('\n', f);
    if (!text)
        return;
    const char *p = text;
    while (*p) {
        const char *nl = strchr(p, '\n');
        size_t len = nl ? (size_t)(nl - p) : strlen(p);
        fprintf(f, "# %.*s\n", (int)len, p);
        p += len;
        if (*p == '\n')
            p++;
    }
}
