/* Output files that never destroy a file (experiments/lib/out_file.h). */
#define _POSIX_C_SOURCE 200809L

#include "out_file.h"

#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "interrupt.h"

/* ------------------------------------------------------------ inputs */

#define MAX_INPUTS 256
#define MAX_LINKS 40            /* as the kernel's ELOOP limit */

typedef struct input {
    dev_t dev;
    ino_t ino;
    char name[512];
} input;

/* Gait files may be read from worker threads. */
static pthread_mutex_t inputs_lock = PTHREAD_MUTEX_INITIALIZER;
static input inputs[MAX_INPUTS];
static int n_inputs;

void out_file_input(const char *path)
{
    struct stat st;
    if (strcmp(path, "-") == 0 || stat(path, &st) != 0)
        return;
    pthread_mutex_lock(&inputs_lock);
    int known = 0;
    for (int i = 0; i < n_inputs; i++)
        known |= inputs[i].dev == st.st_dev && inputs[i].ino == st.st_ino;
    if (!known && n_inputs < MAX_INPUTS) {
        input *in = &inputs[n_inputs++];
        in->dev = st.st_dev;
        in->ino = st.st_ino;
        snprintf(in->name, sizeof in->name, "%s", path);
    }
    pthread_mutex_unlock(&inputs_lock);
}

/* The input that st is, or NULL. */
static const char *which_input(const struct stat *st, char *buf, size_t n)
{
    const char *found = NULL;
    pthread_mutex_lock(&inputs_lock);
    for (int i = 0; i < n_inputs && !found; i++)
        if (inputs[i].dev == st->st_dev && inputs[i].ino == st->st_ino) {
            snprintf(buf, n, "%s", inputs[i].name);
            found = buf;
        }
    pthread_mutex_unlock(&inputs_lock);
    return found;
}

/* ------------------------------------------------------------- paths */

static int under_pseudo_fs(const char *p)
{
    return strncmp(p, "/dev/", 5) == 0 || strncmp(p, "/proc/", 6) == 0;
}

/* Follow the symlinks of path: target gets the last name, which is not a
 * symlink (it may not exist). The walk stops at a name under /dev or /proc
 * (/dev/stdout, /proc/self/fd/1) and sets *special: such a file is the
 * system's, so it is written in place even when it is a regular file. */
static int resolve(const char *path, char *target, size_t n, int *special, char *err,
                   size_t errlen)
{
    char cur[4096], link[4096];
    snprintf(cur, sizeof cur, "%s", path);
    *special = 0;
    for (int hop = 0;; hop++) {
        /* Links there (/proc/self/fd/1 -> "pipe:[123]") are the kernel's,
         * not names: open them as they are. */
        if (under_pseudo_fs(cur)) {
            *special = 1;
            break;
        }
        struct stat st;
        if (lstat(cur, &st) != 0 || !S_ISLNK(st.st_mode))
            break;
        if (hop == MAX_LINKS) {
            snprintf(err, errlen, "%s: too many levels of symbolic links", path);
            return -1;
        }
        ssize_t len = readlink(cur, link, sizeof link - 1);
        if (len < 0) {
            snprintf(err, errlen, "%s: cannot read the link %s: %s", path, cur, strerror(errno));
            return -1;
        }
        link[len] = '\0';
        /* A relative link is relative to the directory that holds it. */
        const char *slash = strrchr(cur, '/');
        char next[4096];
        int w = link[0] == '/' || !slash
                    ? snprintf(next, sizeof next, "%s", link)
                    : snprintf(next, sizeof next, "%.*s/%s", (int)(slash - cur), cur, link);
        if (w < 0 || (size_t)w >= sizeof next) {
            snprintf(err, errlen, "%s: the path it links to is too long", path);
            return -1;
        }
        memcpy(cur, next, sizeof cur);
    }
    if (strlen(cur) >= n) {
        snprintf(err, errlen, "%s: path too long", path);
        return -1;
    }
    memcpy(target, cur, strlen(cur) + 1);
    return 0;
}

static int join(char *buf, size_t n, const char *dir, const char *name, char *err, size_t errlen)
{
    int w = dir ? snprintf(buf, n, "%s/%s", dir, name) : snprintf(buf, n, "%s", name);
    if (w < 0 || (size_t)w >= n) {
        snprintf(err, errlen, "%s: path too long", name);
        return -1;
    }
    if (!buf[0]) {
        snprintf(err, errlen, "an empty output file name");
        return -1;
    }
    return 0;
}

/* Resolve path and refuse an input of the run. *exists and *st describe the
 * target. */
static int examine(const char *path, char *target, size_t n, int *special, int *exists,
                   struct stat *st, char *err, size_t errlen)
{
    if (resolve(path, target, n, special, err, errlen) != 0)
        return -1;
    *exists = stat(target, st) == 0;
    if (!*exists && errno != ENOENT) {
        snprintf(err, errlen, "%s: %s", path, strerror(errno));
        return -1;
    }
    char name[512];
    if (*exists && which_input(st, name, sizeof name)) {
        snprintf(err, errlen, "%s: refusing to write over %s, an input of this run", path, name);
        return -1;
    }
    if (*exists && S_ISDIR(st->st_mode)) {
        snprintf(err, errlen, "%s: is a directory", path);
        return -1;
    }
    return 0;
}

/* The folder of path: made if missing when make (a command's own output folder),
 * else it must exist, as for cp and tee: a typo in a path must not leave folders
 * behind and a result where nobody looks. 0, else -1 with a message. */
static int parent_folder(const char *path, int make, char *err, size_t errlen)
{
    char parent[4096];
    snprintf(parent, sizeof parent, "%s", path);
    char *slash = strrchr(parent, '/');
    if (!slash || slash == parent)
        return 0;
    *slash = '\0';
    if (make)
        return out_mkdir(parent, err, errlen);
    struct stat st;
    if (stat(parent, &st) != 0) {
        snprintf(err, errlen, "%s: cannot write it: no folder %s (%s)", path, parent,
                 strerror(errno));
        return -1;
    }
    if (!S_ISDIR(st.st_mode)) {
        snprintf(err, errlen, "%s: cannot write it: %s is not a folder", path, parent);
        return -1;
    }
    return 0;
}

int out_file_check(const char *dir, const char *name, char *err, size_t errlen)
{
    char path[4096], target[4096];
    if (join(path, sizeof path, dir, name, err, errlen) != 0)
        return -1;
    if (!dir && strcmp(path, "-") == 0)
        return 0;
    if (!dir && parent_folder(path, 0, err, errlen) != 0)
        return -1;
    int special, exists;
    struct stat st;
    return examine(path, target, sizeof target, &special, &exists, &st, err, errlen);
}

/* -------------------------------------------------------------- files */

/* Our standard output itself (/dev/stdout, /dev/fd/1, or the file the shell
 * redirected it to): written through the stdout stream, so that its bytes and
 * the ones printed to stdout do not overwrite each other. */
static int is_our_stdout(const struct stat *st)
{
    struct stat so;
    return fstat(STDOUT_FILENO, &so) == 0 && so.st_dev == st->st_dev && so.st_ino == st->st_ino;
}

int out_file_is_stdout(const char *path)
{
    struct stat st;
    return strcmp(path, "-") == 0 || (stat(path, &st) == 0 && is_our_stdout(&st));
}

int out_file_open(out_file *o, const char *dir, const char *name, char *err, size_t errlen)
{
    memset(o, 0, sizeof *o);
    if (join(o->path, sizeof o->path, dir, name, err, errlen) != 0)
        return -1;
    if (!dir && strcmp(o->path, "-") == 0) {
        o->f = stdout;
        o->in_place = 1;
        memcpy(o->target, "-", 2);
        return 0;
    }
    if (parent_folder(o->path, dir != NULL, err, errlen) != 0)
        return -1;
    int special, exists;
    struct stat st;
    if (examine(o->path, o->target, sizeof o->target, &special, &exists, &st, err, errlen) != 0)
        return -1;
    if (exists && is_our_stdout(&st)) {
        o->f = stdout;
        o->in_place = 1;
        return 0;
    }
    /* Interrupts are polled from here on, so a Ctrl-C reaches commit or abort. */
    interrupt_install();

    if (exists && (special || !S_ISREG(st.st_mode))) {
        o->in_place = 1;
        o->f = fopen(o->path, "w");
        if (!o->f) {
            snprintf(err, errlen, "%s: cannot open: %s", o->path, strerror(errno));
            return -1;
        }
        return 0;
    }
    snprintf(o->tmp, sizeof o->tmp, "%s.tmp.%ld", o->target, (long)getpid());
    /* Exclusive: never clobber a file of another run. */
    int fd = open(o->tmp, O_WRONLY | O_CREAT | O_EXCL, 0666);
    if (fd < 0) {
        snprintf(err, errlen, "%s: cannot create %s: %s", o->path, o->tmp, strerror(errno));
        o->tmp[0] = '\0';
        return -1;
    }
    if (exists)
        fchmod(fd, st.st_mode & 07777);   /* a replaced file keeps its permissions */
    o->f = fdopen(fd, "w");
    if (!o->f) {
        snprintf(err, errlen, "%s: cannot open %s: %s", o->path, o->tmp, strerror(errno));
        close(fd);
        unlink(o->tmp);
        o->tmp[0] = '\0';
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
    errno = 0;
    int bad = fflush(o->f) != 0 || ferror(o->f);
    int e = errno;
    if (!bad && o->tmp[0] && fsync(fileno(o->f)) != 0) {
        bad = 1;
        e = errno;
    }
    if (o->f != stdout && fclose(o->f) != 0 && !bad) {
        bad = 1;
        e = errno;
    }
    o->f = NULL;
    int sig = interrupt_signal();
    if (bad)
        snprintf(err, errlen, "%s: write failed: %s", o->path, strerror(e ? e : EIO));
    else if (sig)
        snprintf(err, errlen, "%s: not written: interrupted by %s", o->path,
                 sig == SIGTERM ? "SIGTERM" : "SIGINT");
    if (!bad && !sig && o->tmp[0] && rename(o->tmp, o->target) != 0) {
        bad = 1;
        snprintf(err, errlen, "%s: cannot rename %s to %s: %s", o->path, o->tmp, o->target,
                 strerror(errno));
    }
    if ((bad || sig) && o->tmp[0])
        unlink(o->tmp);
    o->tmp[0] = '\0';
    return bad || sig ? -1 : 0;
}

void out_file_abort(out_file *o)
{
    if (o->f && o->f != stdout)
        fclose(o->f);
    else if (o->f)
        fflush(stdout);
    o->f = NULL;
    if (o->tmp[0])
        unlink(o->tmp);
    o->tmp[0] = '\0';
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
