/*
 * options.h - options declared as tables, tmux-style, and read with
 * getopt_long: a command line's (its command's own table and the groups it
 * shares), and a recording's, which keeps the options its run was made
 * with.  The commands print the usage and `evsim CMD --help` from the same
 * tables.
 */
#ifndef EVSIM_OPTIONS_H
#define EVSIM_OPTIONS_H

#include <stddef.h>

struct fail;

/* One option. */
struct option_def {
    const char *name;                /* the long name, without "--"; NULL ends a table */
    const char *arg;                 /* its value's name in the help ("FILE"), NULL for a flag */
    const char *help;                /* one line for --help */
    int id;                          /* what the group's function switches on */
    void (*choices)(char *out, size_t n);   /* what the value may be, after the help; or NULL */
};

/* A group of options and who takes them: take(ctx, id, value, why)
 * returns 0, or an exit status with what is wrong in *why (a bad value). */
struct option_group {
    const struct option_def *defs;
    int (*take)(void *ctx, int id, const char *value, struct fail *why);
    void *ctx;
};

/* -h or --help was given: the command prints its help and exits 0. */
#define OPTIONS_HELP (-1)

/* Read argv (argv[0] the command's name) against the groups.  The other
 * arguments are left, in order, in argv[*first..argc).  0; OPTIONS_HELP
 * for -h or --help (with usage NULL, options that are no command line's,
 * it is an unknown option); or EXIT_BAD_INPUT with *why naming the option
 * (unknown, ambiguous, or missing its value) and the usage, or whatever a
 * group's function returned. */
int options_parse(const char *cmd, const char *usage, int argc, char **argv,
                  const struct option_group *groups, size_t n_groups, int *first,
                  struct fail *why);

/* "CMD: WHAT", the usage and where the options are listed (unless usage
 * is NULL: options that are not a command line's) into *why;
 * EXIT_BAD_INPUT. */
int options_usage_fail(struct fail *why, const char *cmd, const char *usage, const char *what);

#endif
