/*
 * options.h - each command's options declared as tables, tmux-style, and
 * read with getopt_long: the command's own, and the groups it shares (a
 * run's overrides, its outputs, the dashboard's).  The tables also give the
 * usage and `evsim CMD --help`.
 */
#ifndef EVSIM_OPTIONS_H
#define EVSIM_OPTIONS_H

#include <stddef.h>

/* One option. */
struct option_def {
    const char *name;                /* the long name, without "--"; NULL ends a table */
    const char *arg;                 /* its value's name in the help ("FILE"), NULL for a flag */
    const char *help;                /* one line for --help */
    int id;                          /* what the group's function switches on */
    void (*choices)(char *out, size_t n);   /* what the value may be, after the help; or NULL */
};

/* A group of options and who takes them: take(ctx, id, value) returns 0,
 * or an exit status after a message (a bad value). */
struct option_group {
    const struct option_def *defs;
    int (*take)(void *ctx, int id, const char *value);
    void *ctx;
};

/* What --help printed: the command should exit 0. */
#define OPTIONS_HELP (-1)

/* Read argv (argv[0] the command's name) against the groups.  The other
 * arguments are left, in order, in argv[*first..argc).  0; OPTIONS_HELP
 * after printing the command's help for -h or --help; or EXIT_BAD_INPUT
 * after a message naming the option (unknown, ambiguous, or missing its
 * value) and the usage, or whatever a group's function returned. */
int options_parse(const char *cmd, const char *usage, int argc, char **argv,
                  const struct option_group *groups, size_t n_groups, int *first);

/* "evsim: CMD: WHAT", the usage and where the options are listed (unless
 * usage is NULL: options that are not a command line's), to stderr;
 * EXIT_BAD_INPUT. */
int options_usage_error(const char *cmd, const char *usage, const char *what);

/* The command's usage and every option of its groups, to stdout. */
void options_help(const char *cmd, const char *usage, const struct option_group *groups,
                  size_t n_groups);

#endif
