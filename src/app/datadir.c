/*
 * datadir.c - evsim's data directory (datadir.h).
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "datadir.h"

/* What is wrong with a directory on the way, naming it; *why points here. */
static char problem[4200];

/* dir, a directory above a name evsim keeps, exists as a directory or is
 * made.  mkdir's EEXIST alone would take a file of that name for the
 * directory, and the history or journal would then fail with a message
 * about the file inside it. */
static int directory(const char *dir, const char **why)
{
    struct stat st;

    if (stat(dir, &st) == 0) {
        if (S_ISDIR(st.st_mode))
            return 0;
        snprintf(problem, sizeof problem,
                 "%s is %s, not a directory: evsim keeps its history and journals in a "
                 "directory of that name",
                 dir, S_ISREG(st.st_mode) ? "a file" : "something else");
        *why = problem;
        return -1;
    }
    /* Another evsim may make it between the look and the mkdir. */
    if (errno != ENOENT || (mkdir(dir, 0700) != 0 && errno != EEXIST)) {
        snprintf(problem, sizeof problem, "cannot make %s: %s", dir, strerror(errno));
        *why = problem;
        return -1;
    }
    return 0;
}

/* mkdir -p of every directory above the last '/' of path. */
static int make_parents(char *path, const char **why)
{
    for (char *p = path + 1; *p != '\0'; p++) {
        int rc;

        if (*p != '/')
            continue;
        *p = '\0';
        rc = directory(path, why);
        *p = '/';
        if (rc != 0)
            return -1;
    }
    return 0;
}

int datadir_path(const char *name, char *out, size_t n, const char **why)
{
    const char *xdg = getenv("XDG_DATA_HOME"), *home = getenv("HOME");
    int len;

    /* The XDG base directory spec: a relative XDG_DATA_HOME is to be ignored. */
    if (xdg != NULL && xdg[0] == '/')
        len = snprintf(out, n, "%s/evsim/%s", xdg, name);
    else if (home != NULL && home[0] != '\0')
        len = snprintf(out, n, "%s/.local/share/evsim/%s", home, name);
    else {
        *why = "neither XDG_DATA_HOME nor HOME is set";
        return -1;
    }
    if (len < 0 || (size_t)len >= n) {
        *why = "the path is too long";
        return -1;
    }
    return make_parents(out, why);
}
