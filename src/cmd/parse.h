/*
 * parse.h - a command line read against a command's option tables
 * (options.h), its help printed, its mistakes said with the usage.
 */
#ifndef EVSIM_PARSE_H
#define EVSIM_PARSE_H

#include <stddef.h>

#include "options.h"

struct run_options;

/* options_parse for a command: 0 with the other arguments in
 * argv[*first..argc); OPTIONS_HELP after printing the help (the command
 * exits 0); or an exit status after printing what is wrong. */
int parse_options(const char *cmd, const char *usage, int argc, char **argv,
                  const struct option_group *groups, size_t n_groups, int *first);

/* The command line of a command that runs a deck: its option groups read,
 * its one argument (if any) the deck, and a controller of the user's own's
 * lines to stderr.  As parse_options returns. */
int parse_run(const char *cmd, const char *usage, int argc, char **argv,
              const struct option_group *groups, size_t n_groups, struct run_options *o);

/* "evsim: CMD: WHAT", the usage and where the options are listed, to
 * stderr; EXIT_BAD_INPUT. */
int parse_usage_error(const char *cmd, const char *usage, const char *what);

#endif
