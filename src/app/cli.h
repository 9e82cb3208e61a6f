/*
 * cli.h - what the command line and a recording's options share: the exit
 * statuses and the numbers options take.  The commands themselves are
 * src/cmd's (cmd.h); so is what they print.
 */
#ifndef EVSIM_CLI_H
#define EVSIM_CLI_H

#include <stdbool.h>

#include "sim.h"

/* Exit statuses. */
#define EXIT_BAD_INPUT 2      /* a bad deck, schedule or command line */

/* The reference deck built into the binary. */
#define CLI_REFERENCE_DECK "testbed.deck"

/* A command-line number: all of s, finite.  False for anything else. */
bool cli_number(const char *s, double *out);

/* A command-line whole number from lo to hi, as cli_number reads it (so
 * "1e3" is 1000).  False for anything else. */
bool cli_whole(const char *s, long lo, long hi, long *out);

#endif
