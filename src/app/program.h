/*
 * program.h - a controller's program, as the core's exec driver needs it
 * served (sim_driver_host): started from its command split as a shell would
 * split it (no shell), one line to its standard input and one back from its
 * standard output within a timeout, its standard error passed on line by
 * line, and at the end its input closed, a kill if it lingers, and the
 * child reaped.
 */
#ifndef EVSIM_PROGRAM_H
#define EVSIM_PROGRAM_H

#include <stddef.h>

#include "sim.h"

#define PROGRAM_TIMEOUT_S 2.0        /* for each reply, unless asked otherwise */
#define PROGRAM_MAX_WORDS 64

/* What the host needs besides the program: how long to wait, and where the
 * lines a controller prints go (NULL: dropped). */
struct program_service {
    double timeout_s;
    void (*say)(void *ctx, const char *line);
    void *say_ctx;
    const char *name;                /* the controller, to put before its lines */
};

/* A host for the core's drivers, serving programs as service says; the
 * host keeps service's address. */
void program_host(struct sim_driver_host *host, struct program_service *service);

/* Split a command as a shell would split it, without expanding anything:
 * blanks between words, '...' literally, "..." with \" \\ \$ \` escaped, \
 * before any other character.  The words into argv (at most max - 1, then
 * NULL) from buf; 0, or -1 with why. */
int program_split(const char *command, char *buf, size_t n, char **argv, int max,
                  const char **why);

#endif
