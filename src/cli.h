/*
 * cli.h - the command line: its commands (main.c's table; the dashboard's
 * two live in ui/), the exit statuses, and the errors and numbers every
 * front end and the app layer share.  Only the front ends and the app layer
 * print, read files and exit; the core never does.
 */
#ifndef EVSIM_CLI_H
#define EVSIM_CLI_H

#include <stdbool.h>
#include <stdio.h>

#include "sim.h"

/* Exit statuses. */
#define EXIT_BAD_INPUT 2      /* a bad deck, schedule or command line */

/* One command, tmux-style. */
struct cmd_entry {
    const char *name;
    const char *usage;        /* after "evsim NAME" */
    const char *summary;
    int (*exec)(int argc, char **argv);   /* argv[0] is the command name */
};

extern const struct cmd_entry cmd_check_entry;
extern const struct cmd_entry cmd_run_entry;
extern const struct cmd_entry cmd_design_entry;
extern const struct cmd_entry cmd_lqr_entry;
extern const struct cmd_entry cmd_compare_entry;
extern const struct cmd_entry cmd_drive_entry;
extern const struct cmd_entry cmd_replay_entry;
extern const struct cmd_entry cmd_history_entry;
extern const struct cmd_entry cmd_sweep_entry;

/* The dashboard on argv's deck and options (argv[0] is the command name). */
int cmd_drive_exec(int argc, char **argv);

/* The reference deck built into the binary. */
#define CLI_REFERENCE_DECK "testbed.deck"

/* A command-line number: all of s, finite.  False for anything else. */
bool cli_number(const char *s, double *out);

/* A command-line whole number from lo to hi, as cli_number reads it (so
 * "1e3" is 1000).  False for anything else. */
bool cli_whole(const char *s, long lo, long hi, long *out);

/* Print "evsim: " and the message to stderr. */
void cli_error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

#endif
