/*
 * cmd.h - evsim's commands, tmux-style: each a cmd_entry in a file of its
 * own (cmd_NAME.c: its option table and its body), main.c's table of them.
 * The commands are the top layer: they read the command line, call the
 * application layer (src/app) and the dashboard (ui/), print and exit.
 */
#ifndef EVSIM_CMD_H
#define EVSIM_CMD_H

/* One command. */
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
extern const struct cmd_entry cmd_label_entry;

/* evsim sweep --join FILE...: the shards' CSV files joined (argv as the
 * sweep command's). */
int cmd_sweep_join_exec(int argc, char **argv);

/* The dashboard on argv's deck and options (argv[0] is the command name):
 * evsim alone, or with a deck or options and no command. */
int cmd_drive_exec(int argc, char **argv);

#endif
