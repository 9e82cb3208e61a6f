/*
 * fail.h - what went wrong, as the application layer tells it: a record
 * of lines, each where (a file and line, a file, or nothing: evsim's own)
 * and what, and the exit status the failure calls for.  The app layer
 * fills one and returns; it never prints.  The commands print the lines
 * to stderr, the dashboard shows them on its screen.
 */
#ifndef EVSIM_FAIL_H
#define EVSIM_FAIL_H

#include <stddef.h>

#include "sim.h"

#define FAIL_MAX_LINES 24            /* a deck's SIM_MAX_DIAGS problems and what frames them */
#define FAIL_WHERE_MAX (SIM_PATH_MAX + 24)
#define FAIL_TEXT_MAX 640

struct fail_line {
    char where[FAIL_WHERE_MAX];      /* "FILE:LINE", "FILE", or "" for evsim's own */
    char text[FAIL_TEXT_MAX];        /* what, and why */
};

struct fail {
    int status;                      /* 0: nothing failed (lines may still say something);
                                        EXIT_BAD_INPUT (2): the input is at fault; 1: the input
                                        was good and evsim could not do it */
    int n;                           /* lines */
    struct fail_line line[FAIL_MAX_LINES];
};

/* Nothing wrong, nothing to say. */
void fail_clear(struct fail *f);

/* Add a line (past FAIL_MAX_LINES it is lost) and set the status, if it
 * is not 0; the status, so that a failing function can end with
 * `return fail_add(why, EXIT_BAD_INPUT, path, "cannot read deck: %s", e)`. */
int fail_add(struct fail *f, int status, const char *where, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

/* A deck's or a schedule's problems, each a line at its place (diags->file
 * and the problem's line), and "and N more problems"; status
 * EXIT_BAD_INPUT. */
int fail_diags(struct fail *f, const struct sim_diags *diags);

/* Put text before the first line's own ("the run is not kept: ..."). */
void fail_preface(struct fail *f, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* Line i as it is printed: at a file's line "FILE:LINE: TEXT" (as a
 * compiler's messages, so an editor jumps to it); any other line the
 * program's, "PROGRAM: FILE: TEXT" or "PROGRAM: TEXT" ("evsim: x.deck:
 * cannot read deck: ...", "evsim: out of memory").  Program NULL leaves the
 * program out, as a screen that needs no program's name shows it. */
void fail_line_text(const struct fail *f, int i, const char *program, char *buf, size_t n);

#endif
