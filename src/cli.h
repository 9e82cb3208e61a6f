/*
 * cli.h - the command line front end: its commands and what they share.
 * Only the front end prints, reads files and exits.
 */
#ifndef EVSIM_CLI_H
#define EVSIM_CLI_H

#include <stdbool.h>
#include <stdio.h>

#include "recording.h"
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

/* The dashboard on argv's deck and options (argv[0] is the command name). */
int cmd_drive_exec(int argc, char **argv);

struct run_setup;

/* What a run prints. */
struct run_output {
    const char *csv;          /* --csv FILE or "-" */
    bool json;                /* --json */
    bool table;               /* the table of increments in the report */
    const char *record;       /* --record FILE */
};

/* What a run came to: the recording's result, its totals and quality. */
struct run_outcome {
    struct recording_result res;
    struct sim_totals tot;
    struct sim_quality q;
};

/* A run's whole output (the report, or the JSON summary; the CSV trace):
 * as `evsim run` makes it, or playing a recording back.  What it came to
 * to *oc.  0, or an exit status after a message. */
int cmd_run_output(struct run_setup *setup, const struct run_output *out,
                   const struct recording *play, struct run_outcome *oc);

/* Keep a finished run in the history; a warning, not a failure, if it
 * cannot be kept: to stderr, or into err if it is not NULL (the dashboard
 * has the terminal).  The run's id, or 0. */
long long cmd_keep_history(const char *kind, const struct run_setup *setup, const char *driver,
                           int states, const struct sim_totals *t, const struct sim_quality *q,
                           const char *recording, char *err, size_t errlen);

/* The design option's iterations and the final vehicle's run, to report
 * (or NULL) and csv (or NULL); the JSON summary to stdout if json
 * (cmd_run.c, shared with `evsim design`). */
int cmd_run_design(struct run_setup *setup, FILE *report, FILE *csv, bool table, bool json);

/* The reference deck built into the binary. */
#define CLI_REFERENCE_DECK "testbed.deck"

/* A deck read into a configuration. */
struct loaded_deck {
    struct sim_config cfg;
    char name[SIM_PATH_MAX];  /* as given, or "testbed.deck (built in)" */
    char dir[SIM_PATH_MAX];   /* directory its relative paths are read from; "" for built in */
    char *text;               /* the deck's text, owned */
    size_t len;
};

/* Read and parse the deck at path, or the built-in reference deck if path is
 * NULL.  On failure print every problem to stderr and return EXIT_BAD_INPUT;
 * 0 on success.  Free with deckfile_free(). */
int deckfile_load(const char *path, struct loaded_deck *out);
void deckfile_free(struct loaded_deck *d);

/* Print a deck's problems to stderr, one a line, and how many more. */
void deckfile_print_diags(const struct sim_diags *diags);

/* Read a whole file (at most max bytes) into a NUL-terminated buffer.  On
 * failure return NULL with *why set to a message such as "No such file or
 * directory" or "is a directory". */
char *deckfile_read(const char *path, size_t max, size_t *len, const char **why);

/* A command-line number: all of s, finite.  False for anything else. */
bool cli_number(const char *s, double *out);

/* Print "evsim: " and the message to stderr. */
void cli_error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

#endif
