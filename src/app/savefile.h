/*
 * savefile.h - writing a file so that it is always either the old one or the
 * whole new one: write a temporary beside it, flush it to disk, rename it.
 * No temporary outlives the process that made it (the next save in that
 * place removes one a kill left).  A path that names a device, a pipe or
 * an open descriptor (/dev/null, a FIFO, /dev/stdout, /proc/self/fd/N) is
 * written to as it is, at its end, never replaced; a symbolic link to a
 * file stays a link, and the file it names is the one replaced.
 */
#ifndef EVSIM_SAVEFILE_H
#define EVSIM_SAVEFILE_H

#include <stdio.h>

struct savefile {
    FILE *f;                 /* write here */
    char path[4096];
    char dir[4096];          /* the directory it is in */
    char tmp[4096 + 64];     /* the temporary's name, "" while it has none */
    int unnamed;             /* an O_TMPFILE, named only as it is committed */
    int direct;              /* path is a device or a pipe: written as it is, not replaced */
};

/* Begin writing path.  0, or -1 with *why set. */
int savefile_open(struct savefile *s, const char *path, const char **why);

/* Flush, sync and move into place.  0, or -1 with *why set (the old file stays). */
int savefile_commit(struct savefile *s, const char **why);

/* Give up: the temporary goes, the old file stays. */
void savefile_abort(struct savefile *s);

/* 1 or 2 if path is the file this process's standard output or error is
 * (/dev/stdout, a link to it, the file the shell redirected to), else -1. */
int savefile_descriptor(const char *path);

/* Could path be saved to now (a run's output checked before the run)?  0,
 * or -1 with *why ("Permission denied", "is a directory"). */
int savefile_check(const char *path, const char **why);

/* For the crash tests: a function called at each stage of a save, where a
 * test can kill the process to see that the old file or the new one stays. */
enum {
    SAVEFILE_STAGE_OPENED = 1,       /* the temporary is open */
    SAVEFILE_STAGE_WRITTEN,          /* all written, not yet flushed */
    SAVEFILE_STAGE_SYNCED,           /* on disk, not yet named */
    SAVEFILE_STAGE_NAMED,            /* named beside the file, not yet renamed over it */
    SAVEFILE_STAGE_RENAMED           /* in place, the directory not yet synced */
};
void savefile_set_stage_hook(void (*hook)(int stage));

#endif
