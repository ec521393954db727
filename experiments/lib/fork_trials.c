/* Trials forked from one run at its ground change (see fork_trials.h). */
#define _POSIX_C_SOURCE 200809L
#include "fork_trials.h"

#include <errno.h>
#include <signal.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "interrupt.h"
#include "status.h"

/* One answer, written whole: it is smaller than PIPE_BUF, so a write is atomic. */
typedef struct response {
    int rc;
    char err[256];
    _Alignas(max_align_t) unsigned char result[FORK_TRIALS_MAX_RESULT]; /* holds any struct */
} response;
_Static_assert(sizeof(response) <= 4096, "a response must fit one atomic pipe write");

struct fork_trials {
    pid_t pid;                  /* the template */
    int req, resp;              /* our ends: trial values out, responses in */
    size_t result_size;
};

/* The template's side. */
typedef struct template_ctx {
    int req, resp;
    const fork_trial_ops *ops;
    int is_trial;               /* 1 in a trial's child */
    double x;                   /* that trial's value */
} template_ctx;

/* All n bytes, through EINTR and short transfers: 0, or -1 at an error or
 * the end of the pipe. */
static int transfer(int fd, void *buf, size_t n, int out)
{
    unsigned char *p = buf;
    while (n > 0) {
        ssize_t k = out ? write(fd, p, n) : read(fd, p, n);
        if (k < 0 && errno == EINTR)
            continue;
        if (k <= 0)
            return -1;
        p += k;
        n -= (size_t)k;
    }
    return 0;
}

static int read_all(int fd, void *buf, size_t n) { return transfer(fd, buf, n, 0); }
static int write_all(int fd, const void *buf, size_t n) { return transfer(fd, (void *)buf, n, 1); }

/* In the template or a trial: a response, or exit when the caller is gone. */
static void respond(int fd, const response *r)
{
    if (write_all(fd, r, sizeof *r))
        _exit(1);
}

static void answer(int fd, int rc, const char *err)
{
    response r;
    memset(&r, 0, sizeof r);
    r.rc = rc;
    snprintf(r.err, sizeof r.err, "%s", err);
    respond(fd, &r);
}

/* The change hook in the template: wait for trial values and fork a child for
 * each, which returns from here with its change made and runs on. The
 * template itself never returns: it exits when the caller closes the pipe. */
static void serve(horse_ground_change *c, void *user)
{
    template_ctx *t = user;
    double x;
    while (read_all(t->req, &x, sizeof x) == 0) {
        pid_t pid = fork();
        if (pid == 0) {
            t->is_trial = 1;
            t->x = x;
            t->ops->set_change(c, x, t->ops->user);
            return;
        }
        if (pid < 0) {
            char why[200];
            snprintf(why, sizeof why, "cannot fork a trial: %s", strerror(errno));
            answer(t->resp, ANALYSIS_FAILED, why);
            continue;
        }
        int status;
        while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
            ;
        /* A trial that exited 0 has answered; one that did not, has not. */
        if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
            answer(t->resp, ANALYSIS_FAILED, WIFSIGNALED(status) ? "a trial's process died"
                                                                 : "a trial's process failed");
    }
    _exit(0);
}

static void template_main(template_ctx *t, run_record *rec, const horse_config *cfg,
                          double t_end)
{
    rec->change_hook = serve;
    rec->change_user = t;
    char err[256] = "";
    int rc = run_record_run(rec, cfg, t_end, err, sizeof err);
    response r;
    memset(&r, 0, sizeof r);
    r.rc = rc;
    snprintf(r.err, sizeof r.err, "%s", err);
    if (t->is_trial) {
        if (rc == 0)
            t->ops->result(rec, t->x, r.result, t->ops->user);
        respond(t->resp, &r);
        _exit(0);
    }
    /* The run ended before the change (it fell, or stopped): each trial is
     * this very run. */
    double x;
    while (read_all(t->req, &x, sizeof x) == 0) {
        if (rc == 0)
            t->ops->result(rec, x, r.result, t->ops->user);
        respond(t->resp, &r);
    }
    _exit(0);
}

fork_trials *fork_trials_start(run_record *rec, const horse_config *cfg, double t_end,
                               const fork_trial_ops *ops, char *err, size_t errlen)
{
    if (ops->result_size > FORK_TRIALS_MAX_RESULT) {
        snprintf(err, errlen, "a trial's result is too large to send (%zu bytes)",
                 ops->result_size);
        return NULL;
    }
    fork_trials *ft = calloc(1, sizeof *ft);
    int req[2], resp[2];
    if (!ft || pipe(req) != 0) {
        snprintf(err, errlen, "cannot start the trials: %s", strerror(errno));
        free(ft);
        return NULL;
    }
    if (pipe(resp) != 0) {
        snprintf(err, errlen, "cannot start the trials: %s", strerror(errno));
        close(req[0]);
        close(req[1]);
        free(ft);
        return NULL;
    }
    /* Buffered output would be written again by every process that exits. */
    fflush(NULL);
    pid_t pid = fork();
    if (pid == 0) {
        close(req[1]);
        close(resp[0]);
        template_ctx t = { req[0], resp[1], ops, 0, 0.0 };
        template_main(&t, rec, cfg, t_end);
    }
    close(req[0]);
    close(resp[1]);
    if (pid < 0) {
        snprintf(err, errlen, "cannot fork the trials' template run: %s", strerror(errno));
        close(req[1]);
        close(resp[0]);
        free(ft);
        return NULL;
    }
    ft->pid = pid;
    ft->req = req[1];
    ft->resp = resp[0];
    ft->result_size = ops->result_size;
    return ft;
}

int fork_trials_run(fork_trials *ft, double x, void *out, char *err, size_t errlen)
{
    /* A template that is gone must not kill the caller with SIGPIPE. */
    struct sigaction ign, old;
    memset(&ign, 0, sizeof ign);
    ign.sa_handler = SIG_IGN;
    sigaction(SIGPIPE, &ign, &old);
    response r;
    int rc = 0;
    if (write_all(ft->req, &x, sizeof x) || read_all(ft->resp, &r, sizeof r)) {
        snprintf(err, errlen, "the trials' template process died");
        rc = ANALYSIS_FAILED;
    }
    sigaction(SIGPIPE, &old, NULL);
    if (rc)
        return rc;
    /* A SIGTERM sent to this process alone: the trial ran to its end, and the
     * search stops here as a run of its own would have. */
    if (interrupt_signal())
        return 128 + interrupt_signal();
    if (r.rc == 0)
        memcpy(out, r.result, ft->result_size);
    else
        snprintf(err, errlen, "%s", r.err);
    return r.rc;
}

void fork_trials_stop(fork_trials *ft)
{
    if (!ft)
        return;
    close(ft->req);             /* the template reads the end and exits */
    close(ft->resp);
    while (waitpid(ft->pid, NULL, 0) < 0 && errno == EINTR)
        ;
    free(ft);
}
