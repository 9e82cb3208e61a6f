/*
 * datadir.h - where evsim keeps what it keeps for the user between runs:
 * $XDG_DATA_HOME/evsim (~/.local/share/evsim without it), made on first use.
 */
#ifndef EVSIM_DATADIR_H
#define EVSIM_DATADIR_H

#include <stddef.h>

/* The path of name inside evsim's data directory (sub-directories made as
 * needed, not name itself).  0, or -1 with *why, which names the directory
 * at fault (valid until the next call). */
int datadir_path(const char *name, char *out, size_t n, const char **why);

#endif
