/*
 * pending.h - a run kept while another evsim held the history: a file of
 * its own under pending/ beside the history, there whole or not at all,
 * until an evsim that opens the history to write folds it in (history.c).
 */
#ifndef EVSIM_PENDING_H
#define EVSIM_PENDING_H

#include <stddef.h>

#include "history_run.h"

/* Where a history's pending runs wait: the directory, and the start of the
 * names of its runs there (the history's own name), so that histories side
 * by side keep their runs apart. */
struct pending_place {
    char dir[4096];
    char prefix[256];
};

/* The place of the history at path. */
void pending_place_of(struct pending_place *p, const char *path);

/* Write run as a new pending file; its path to out.  0, or -1 with err. */
int pending_write(const struct pending_place *p, const struct history_run *run, char *out,
                  size_t n, char *err, size_t errlen);

/* The names of the runs waiting, oldest first, into *names (pending_free
 * them).  How many, 0 with no directory; or -1 with err. */
int pending_list(const struct pending_place *p, char ***names, char *err, size_t errlen);
void pending_free(char **names, int n);

/* The path of one of them. */
void pending_path(const struct pending_place *p, const char *name, char *out, size_t n);

/* Read a pending file.  0, or -1 with err naming the file and line. */
int pending_read(const char *path, struct history_run *run, char *err, size_t errlen);

#endif
