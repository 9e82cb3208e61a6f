/*
 * program.c - a controller's program over pipes (program.h).  The child gets
 * a pipe for each of its standard streams and dies with evsim
 * (PR_SET_PDEATHSIG), in a session and process group of its own, which is
 * killed whole when it lingers.  Its input is written without blocking, so a
 * program that stops reading cannot stop evsim; a write to a program that
 * has gone is an answer ("it exited"), never a SIGPIPE.
 */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "program.h"

#define PROGRAM_BUF 8192             /* the longest line of an answer */
#define PROGRAM_REAP_STEP_MS 10
#define PROGRAM_LINGER_S 0.5         /* a program whose input has closed may take this to exit */
#define LAST_WORDS_MS 100            /* for a program's stderr after it has gone */
#define ERR_CHUNK_MAX (64 << 10)     /* stderr passed on at one go, at most */


struct program {
    pid_t pid;                       /* and its process group's id */
    int in, out, err;                /* its stdin (ours to write), stdout and stderr */
    char obuf[PROGRAM_BUF];          /* what it wrote to stdout not yet taken */
    size_t olen;
    char ebuf[PROGRAM_BUF];          /* a line of stderr being written */
    size_t elen;
    bool overlong;                   /* a line of stdout longer than obuf */
    char last_words[200];            /* its last line on stderr */
    int status;                      /* as waitpid gave it, once reaped */
    bool reaped;
    bool answered;                   /* it has answered once (its start-up is behind it) */
};

int program_split(const char *command, char *buf, size_t n, char **argv, int max,
                  const char **why)
{
    const char *p = command;
    size_t k = 0;
    int argc = 0;

    for (;;) {
        bool word = false;

        while (*p == ' ' || *p == '\t' || *p == '\n')
            p++;
        if (*p == '\0')
            break;
        if (argc == max - 1) {
            *why = "too many words";
            return -1;
        }
        argv[argc++] = buf + k;
        while (*p != '\0' && (word || (*p != ' ' && *p != '\t' && *p != '\n'))) {
            char c = *p++;

            word = false;
            if (c == '\'') {
                while (*p != '\'' && *p != '\0' && k + 1 < n)
                    buf[k++] = *p++;
                if (*p++ != '\'') {
                    *why = "a ' is not closed";
                    return -1;
                }
                continue;
            }
            if (c == '"') {
                while (*p != '"' && *p != '\0' && k + 1 < n) {
                    if (*p == '\\' && p[1] != '\0' && strchr("\"\\$`", p[1]) != NULL)
                        p++;
                    buf[k++] = *p++;
                }
                if (*p++ != '"') {
                    *why = "a \" is not closed";
                    return -1;
                }
                continue;
            }
            if (c == '\\') {
                if (*p == '\0') {
                    *why = "it ends in a \\";
                    return -1;
                }
                c = *p++;
            }
            if (k + 1 < n)
                buf[k++] = c;
        }
        if (k + 1 >= n) {
            *why = "the command is too long";
            return -1;
        }
        buf[k++] = '\0';
    }
    argv[argc] = NULL;
    if (argc == 0) {
        *why = "the command is empty";
        return -1;
    }
    return 0;
}

static double now_s(void)
{
    struct timespec ts;

    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* The child, between fork and exec: its streams, death with its parent, the
 * signals as a new program expects them; an exec that fails writes errno to
 * report (which closes on a successful exec). */
static void child(char **argv, char **envp, const int *in, const int *out, const int *err,
                  int report, pid_t parent)
{
    sigset_t none;
    int e;

    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, NULL);
    signal(SIGPIPE, SIG_DFL);
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    signal(SIGHUP, SIG_DFL);
    /* A session of its own: not the terminal's signals, and a group that
     * can be killed whole with what it starts. */
    setsid();
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent)
        _exit(127);   /* evsim went before the death signal was armed */
    if (dup2(in[0], STDIN_FILENO) < 0 || dup2(out[1], STDOUT_FILENO) < 0
        || dup2(err[1], STDERR_FILENO) < 0)
        _exit(127);
    execvpe(argv[0], argv, envp);
    e = errno;
    if (write(report, &e, sizeof e) < 0)
        _exit(127);
    _exit(127);
}

static void close_fd(int *fd)
{
    if (*fd >= 0)
        close(*fd);
    *fd = -1;
}

/* Wait for the child for up to wait_s, then kill it; reap it.  What it
 * started goes with it: its process group is killed either way. */
static void reap(struct program *pr, double wait_s)
{
    double until = now_s() + wait_s;

    if (pr->reaped)
        return;
    while (waitpid(pr->pid, &pr->status, WNOHANG) == 0) {
        if (now_s() >= until) {
            kill(-pr->pid, SIGKILL);
            kill(pr->pid, SIGKILL);
            waitpid(pr->pid, &pr->status, 0);
            break;
        }
        poll(NULL, 0, PROGRAM_REAP_STEP_MS);
    }
    kill(-pr->pid, SIGKILL);
    pr->reaped = true;
}

/* "exited with status 3", "was killed by signal 9". */
static void how_it_ended(const struct program *pr, char *out, size_t n)
{
    size_t used;

    if (WIFEXITED(pr->status))
        used = (size_t)snprintf(out, n, "it exited with status %d", WEXITSTATUS(pr->status));
    else if (WIFSIGNALED(pr->status))
        used = (size_t)snprintf(out, n, "it was killed by signal %d (%s)", WTERMSIG(pr->status),
                                strsignal(WTERMSIG(pr->status)));
    else
        used = (size_t)snprintf(out, n, "it ended");
    if (pr->last_words[0] != '\0' && used < n)
        snprintf(out + used, n - used, "; its last words: '%s'", pr->last_words);
}

/* Pass on what it has written to stderr, a line at a time, waiting up to
 * wait_ms for more (a program that has gone: for its last words). */
static void drain_err(struct program *pr, const struct program_service *sv, int wait_ms)
{
    char chunk[1024];
    ssize_t got;
    size_t taken = 0;

    /* At most ERR_CHUNK_MAX at a go: a program that floods its stderr is
     * read from again at the next sample, and cannot hold evsim here. */
    while (pr->err >= 0 && taken < ERR_CHUNK_MAX) {
        struct pollfd p = { pr->err, POLLIN, 0 };

        if (poll(&p, 1, wait_ms) <= 0)
            return;
        got = read(pr->err, chunk, sizeof chunk);
        if (got <= 0) {
            if (got < 0 && errno == EINTR)
                continue;
            close_fd(&pr->err);
            break;
        }
        taken += (size_t)got;
        for (ssize_t i = 0; i < got; i++) {
            if (chunk[i] != '\n' && pr->elen + 1 < sizeof pr->ebuf) {
                pr->ebuf[pr->elen++] = chunk[i];
                continue;
            }
            pr->ebuf[pr->elen] = '\0';
            snprintf(pr->last_words, sizeof pr->last_words, "%.199s", pr->ebuf);
            if (sv->say != NULL)
                sv->say(sv->say_ctx, pr->ebuf);
            pr->elen = 0;
        }
    }
}

/* evsim's environment, with PYTHONUNBUFFERED=1: Python buffers its output
 * on a pipe, and a controller must answer at once.  Made before the fork. */
static char **child_environment(void)
{
    static char unbuffered[] = "PYTHONUNBUFFERED=1";
    size_t n = 0, k = 0;
    char **envp;

    while (environ != NULL && environ[n] != NULL)
        n++;
    envp = malloc((n + 2) * sizeof *envp);
    if (envp == NULL)
        return NULL;
    for (size_t i = 0; i < n; i++)
        if (strncmp(environ[i], "PYTHONUNBUFFERED=", 17) != 0)
            envp[k++] = environ[i];
    envp[k++] = unbuffered;
    envp[k] = NULL;
    return envp;
}

static int program_start(void *ctx, const char *command, void **link, char *why, size_t n)
{
    char words[4096], *argv[PROGRAM_MAX_WORDS], **envp;
    int in[2] = { -1, -1 }, out[2] = { -1, -1 }, err[2] = { -1, -1 }, report[2] = { -1, -1 };
    struct program *pr;
    const char *bad;
    ssize_t got;
    pid_t parent;
    int e;

    (void)ctx;
    if (program_split(command, words, sizeof words, argv, PROGRAM_MAX_WORDS, &bad) != 0) {
        snprintf(why, n, "cannot read the command: %s", bad);
        return -1;
    }
    envp = child_environment();
    pr = calloc(1, sizeof *pr);
    if (pr == NULL || envp == NULL || pipe2(in, O_CLOEXEC) != 0 || pipe2(out, O_CLOEXEC) != 0
        || pipe2(err, O_CLOEXEC) != 0 || pipe2(report, O_CLOEXEC) != 0) {
        snprintf(why, n, "cannot start it: %s",
                 strerror(pr == NULL || envp == NULL ? ENOMEM : errno));
        goto fail;
    }
    parent = getpid();
    pr->pid = fork();
    if (pr->pid < 0) {
        snprintf(why, n, "cannot start it: %s", strerror(errno));
        goto fail;
    }
    if (pr->pid == 0)
        child(argv, envp, in, out, err, report[1], parent);
    free(envp);
    envp = NULL;
    close(in[0]);
    close(out[1]);
    close(err[1]);
    close(report[1]);
    pr->in = in[1];
    pr->out = out[0];
    pr->err = err[0];
    /* Written without blocking: a program that stops reading is waited for
     * only as long as an answer is. */
    fcntl(pr->in, F_SETFL, fcntl(pr->in, F_GETFL) | O_NONBLOCK);
    /* The report pipe closes on exec, or brings exec's errno. */
    do
        got = read(report[0], &e, sizeof e);
    while (got < 0 && errno == EINTR);
    close(report[0]);
    if (got == (ssize_t)sizeof e) {
        reap(pr, 0.0);
        snprintf(why, n, "cannot run '%s': %s", argv[0], strerror(e));
        close_fd(&pr->in);
        close_fd(&pr->out);
        close_fd(&pr->err);
        free(pr);
        return -1;
    }
    *link = pr;
    return 0;
fail:
    free(envp);
    for (int i = 0; i < 2; i++) {
        close_fd(&in[i]);
        close_fd(&out[i]);
        close_fd(&err[i]);
        close_fd(&report[i]);
    }
    free(pr);
    return -1;
}

/* One line to it, by `until`, with SIGPIPE held off: a program that has
 * gone is an EPIPE here.  0; -1 if it has gone; -2 if it did not take the
 * line in time (its input is full: it does not read). */
static int write_line(struct program *pr, const char *line, double until)
{
    size_t len = strlen(line), done = 0;
    sigset_t pipe_set, old;
    struct timespec zero = { 0, 0 };
    int rc = 0;

    sigemptyset(&pipe_set);
    sigaddset(&pipe_set, SIGPIPE);
    sigprocmask(SIG_BLOCK, &pipe_set, &old);
    while (rc == 0 && done <= len) {
        const char *from = done < len ? line + done : "\n";
        size_t left = done < len ? len - done : 1;
        ssize_t w = write(pr->in, from, left);

        if (w >= 0) {
            done += (size_t)w;
        } else if (errno == EAGAIN) {
            struct pollfd p = { pr->in, POLLOUT, 0 };
            double wait = until - now_s();

            if (wait <= 0.0)
                rc = -2;
            else if (poll(&p, 1, (int)(wait * 1000.0) + 1) < 0 && errno != EINTR)
                rc = -1;
        } else if (errno != EINTR) {
            rc = -1;
        }
    }
    /* A SIGPIPE the write raised is taken here, not delivered. */
    if (rc == -1 && errno == EPIPE)
        sigtimedwait(&pipe_set, NULL, &zero);
    sigprocmask(SIG_SETMASK, &old, NULL);
    return rc;
}

/* Its next line of stdout into reply, waiting until `until`; 1 for a line,
 * 0 at the end of its output, -1 for a timeout, 2 for a line that is no
 * answer (longer than reply can hold, or with a NUL in it). */
static int read_line(struct program *pr, const struct program_service *sv, double until,
                     char *reply, size_t n)
{
    for (;;) {
        char *nl = memchr(pr->obuf, '\n', pr->olen);
        struct pollfd p[2] = { { pr->out, POLLIN, 0 }, { pr->err, POLLIN, 0 } };
        double left = until - now_s();
        ssize_t got;

        if (nl == NULL && pr->olen == sizeof pr->obuf) {
            pr->overlong = true;   /* no line at all: the protocol is lost */
            return 2;
        }
        if (nl != NULL) {
            size_t len = (size_t)(nl - pr->obuf);

            if (len >= n || memchr(pr->obuf, '\0', len) != NULL) {
                pr->overlong = len >= n;
                return 2;          /* too long, or not text */
            }
            memcpy(reply, pr->obuf, len);
            reply[len] = '\0';
            if (len > 0 && reply[len - 1] == '\r')
                reply[len - 1] = '\0';
            memmove(pr->obuf, pr->obuf + len + 1, pr->olen - len - 1);
            pr->olen -= len + 1;
            return 1;
        }
        if (pr->out < 0)
            return 0;
        if (left <= 0.0)
            return -1;
        if (poll(p, pr->err >= 0 ? 2 : 1, (int)(left * 1000.0) + 1) < 0 && errno != EINTR)
            return -1;
        if ((p[1].revents & (POLLIN | POLLHUP)) != 0)
            drain_err(pr, sv, 0);
        if ((p[0].revents & (POLLIN | POLLHUP | POLLERR)) == 0)
            continue;
        got = read(pr->out, pr->obuf + pr->olen, sizeof pr->obuf - pr->olen);
        if (got < 0 && errno == EINTR)
            continue;
        if (got <= 0)
            close_fd(&pr->out);
        else
            pr->olen += (size_t)got;
    }
}

static int program_ask(void *ctx, void *link, const char *line, char *reply, size_t n, char *why,
                       size_t why_n)
{
    const struct program_service *sv = ctx;
    struct program *pr = link;
    int got;

    double until = now_s() + sv->timeout_s;
    int wrote;

    drain_err(pr, sv, 0);
    wrote = write_line(pr, line, until);
    if (reply == NULL && wrote == 0)
        return 0;   /* a line that asks no answer */
    got = wrote == -1 ? 0 : wrote == -2 ? -1 : read_line(pr, sv, until, reply, n);
    if (got == 1) {
        pr->answered = true;
        return 0;
    }
    if (got == 2) {
        /* What it said is passed back as the answer, for the driver to
         * quote and refuse. */
        if (pr->overlong)
            snprintf(reply, n, "(a line longer than %zu bytes)", n - 1);
        else
            snprintf(reply, n, "(a line with a NUL byte in it)");
        return 0;
    }
    if (got == 0) {
        /* Gone (or its output closed): reap it, then its last words. */
        reap(pr, PROGRAM_LINGER_S);
        drain_err(pr, sv, LAST_WORDS_MS);
        how_it_ended(pr, why, why_n);
        return -1;
    }
    if (wrote == -2)
        snprintf(why, why_n, "it did not read its input within %g s", sv->timeout_s);
    else
        /* The first answer waits for the program's start too (an
         * interpreter, its imports), which may be what took the time. */
        snprintf(why, why_n, "it did not answer within %g s%s", sv->timeout_s,
                 pr->answered ? ""
                              : " (its first answer waits for its start-up too; "
                                "--controller-timeout SECONDS allows longer)");
    return -1;
}

static void program_stop(void *ctx, void *link)
{
    const struct program_service *sv = ctx;
    struct program *pr = link;

    if (pr == NULL)
        return;
    close_fd(&pr->in);               /* its input ends: a well-made program exits */
    reap(pr, PROGRAM_LINGER_S);
    drain_err(pr, sv, LAST_WORDS_MS);
    close_fd(&pr->out);
    close_fd(&pr->err);
    free(pr);
}

static void program_say(void *ctx, const char *line)
{
    const struct program_service *sv = ctx;

    if (sv->say != NULL)
        sv->say(sv->say_ctx, line);
}

void program_host(struct sim_driver_host *host, struct program_service *service)
{
    host->ctx = service;
    host->start = program_start;
    host->ask = program_ask;
    host->stop = program_stop;
    host->say = program_say;
}
