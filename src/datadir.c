/*
 * datadir.c - evsim's data directory (datadir.h).
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "datadir.h"

/* mkdir -p of every directory above the last '/' of path. */
static int make_parents(char *path, const char **why)
{
    for (char *p = path + 1; *p != '\0'; p++) {
        if (*p != '/')
            continue;
        *p = '\0';
        if (mkdir(path, 0700) != 0 && errno != EEXIST) {
            *why = strerror(errno);
            *p = '/';
            return -1;
        }
        *p = '/';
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
