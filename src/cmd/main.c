/* main.c - evsim's command line: pick the command and run it. */
#include <locale.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>

#include "build-config.h"
#include "cli.h"
#include "cmd.h"
#include "say.h"

static const struct cmd_entry *const cmd_table[] = {
    &cmd_drive_entry,
    &cmd_check_entry,
    &cmd_run_entry,
    &cmd_design_entry,
    &cmd_label_entry,
    &cmd_sweep_entry,
    &cmd_lqr_entry,
    &cmd_compare_entry,
    &cmd_replay_entry,
    &cmd_history_entry,
};

static char drive_name[] = "drive";

/* A programming error in the core: say where, then the core aborts (and the
 * dashboard's crash handler puts the terminal back). */
static void internal_error(const char *cond, const char *file, int line)
{
    fprintf(stderr, "evsim: internal error: %s (%s:%d)\n", cond, file, line);
}

#define N_COMMANDS (sizeof cmd_table / sizeof cmd_table[0])

static void usage(FILE *f)
{
    fprintf(f, "usage: evsim [COMMAND] [ARGS]\n\n"
               "evsim simulates an electric vehicle as the 1983 AFIT program EVSIM did.\n\n"
               "commands:\n");
    for (size_t i = 0; i < N_COMMANDS; i++)
        fprintf(f, "  %-8s %s\n", cmd_table[i]->name, cmd_table[i]->summary);
    fprintf(f, "\n'evsim help COMMAND' or 'evsim COMMAND --help' lists a command's options.\n"
               "evsim alone opens the dashboard on the reference deck and the FUDS;\n"
               "'evsim DECK' on that deck.\n"
               "Without a DECK, evsim uses its built-in reference deck (%s).\n"
               "See evsim(1), evsim-deck(5), evsim-recording(5) and evsim-controller(7).\n",
            CLI_REFERENCE_DECK);
}

static const struct cmd_entry *find_command(const char *name)
{
    for (size_t i = 0; i < N_COMMANDS; i++) {
        if (strcmp(name, cmd_table[i]->name) == 0)
            return cmd_table[i];
    }
    return NULL;
}

/* The command a mistyped name was meant to be (within a third of its
 * length, as a deck's keys are), or NULL. */
static const struct cmd_entry *nearest_command(const char *name)
{
    const struct cmd_entry *best = NULL;
    int best_d = 99;

    for (size_t i = 0; i < N_COMMANDS; i++) {
        int d = sim_word_distance(name, cmd_table[i]->name);

        if (d < best_d) {
            best_d = d;
            best = cmd_table[i];
        }
    }
    return sim_word_near(name, best_d) ? best : NULL;
}

/* evsim help [COMMAND]: the commands, or one command's options. */
static int help(int argc, char **argv)
{
    static char flag[] = "--help";
    const struct cmd_entry *c, *near;
    char *args[] = { NULL, flag, NULL };

    if (argc < 3) {
        usage(stdout);
        return 0;
    }
    c = find_command(argv[2]);
    near = c == NULL ? nearest_command(argv[2]) : NULL;
    if (near != NULL) {
        say_error("help: no command '%s'; did you mean '%s'?", argv[2], near->name);
        return EXIT_BAD_INPUT;
    }
    if (c == NULL) {
        say_error("help: no command '%s'; try 'evsim --help'", argv[2]);
        return EXIT_BAD_INPUT;
    }
    args[0] = argv[2];
    return c->exec(2, args);
}

int main(int argc, char **argv)
{
    const struct cmd_entry *near;

    /* Only the character set follows the user's locale (for the dashboard's
     * box drawing and braille); numbers are read and printed with a '.', and
     * the other categories are left at "C", which also spares a run the
     * dozen locale files it would otherwise open. */
    setlocale(LC_CTYPE, "");
    /* GSL's default handler aborts; every GSL status is checked instead. */
    gsl_set_error_handler_off();
    sim_set_assert_hook(internal_error);

    /* evsim's main job: the dashboard on the reference deck. */
    if (argc < 2) {
        char *drive_argv[] = { drive_name, NULL };

        return cmd_drive_exec(1, drive_argv);
    }
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
        usage(stdout);
        return 0;
    }
    if (strcmp(argv[1], "help") == 0)
        return help(argc, argv);
    if (strcmp(argv[1], "--version") == 0 || strcmp(argv[1], "-V") == 0) {
        printf("evsim %s\n", PACKAGE_VERSION);
        return 0;
    }
    /* Options alone are the dashboard's: evsim --paused, evsim --controller micro:3. */
    if (argv[1][0] == '-' && argv[1][1] != '\0') {
        argv[0] = drive_name;
        return cmd_drive_exec(argc, argv);
    }
    if (find_command(argv[1]) != NULL)
        return find_command(argv[1])->exec(argc - 1, argv + 1);
    /* A deck alone is the dashboard's too: evsim decks/testbed-chopper.deck. */
    if (access(argv[1], R_OK) == 0) {
        argv[0] = drive_name;
        return cmd_drive_exec(argc, argv);
    }
    near = nearest_command(argv[1]);
    if (near != NULL)
        say_error("unknown command '%s'; did you mean '%s'?", argv[1], near->name);
    else
        say_error("unknown command '%s'; try 'evsim --help' (a deck to drive: 'evsim drive DECK')",
                  argv[1]);
    return EXIT_BAD_INPUT;
}
