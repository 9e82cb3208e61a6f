/*
 * sweep_join.h - the CSV files of a sweep's shards (`evsim sweep --shard
 * K/N --csv FILE`, K = 1 to N) joined into the whole sweep's table, byte
 * for byte as one run without --shard writes it: the header once, then the
 * rows interleaved as the shards took them (the grid's i-th design is
 * shard i mod N's, its (i div N)-th row).  The files are given in the
 * shards' order; a file out of order, of another sweep, cut short or left
 * out is found (the headers differ, the counts do not fit N interleaved
 * parts, the axes' values do not rise in the grid's order, or the rows are
 * not every combination of the axes' values) and said.
 */
#ifndef EVSIM_SWEEP_JOIN_H
#define EVSIM_SWEEP_JOIN_H

#include <stdio.h>

struct fail;

/* Join the n files at paths (shard 1 first) to out, as they are read.  0,
 * or an exit status with what is wrong in *why (EXIT_BAD_INPUT for the
 * files, 1 if memory could not be had); out then holds the table up to
 * where it went wrong, so a caller writing a file keeps it only whole
 * (savefile.h). */
int sweep_join(const char *const *paths, int n, FILE *out, struct fail *why);

#endif
