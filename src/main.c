/* main.c - evsim's command line: pick the command and run it. */
#include <locale.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "cli.h"
#include "build-config.h"

static const struct cmd_entry *const cmd_table[] = {
    &cmd_drive_entry,
    &cmd_check_entry,
    &cmd_run_entry,
    &cmd_design_entry,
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

static void usage(FILE *f)
{
    fprintf(f, "usage: evsim COMMAND [ARGS]\n\n"
               "evsim simulates an electric vehicle as the 1983 AFIT program EVSIM did.\n\n"
               "commands:\n");
    for (size_t i = 0; i < sizeof cmd_table / sizeof cmd_table[0]; i++)
        fprintf(f, "  %-6s %-18s %s\n", cmd_table[i]->name, cmd_table[i]->usage,
                cmd_table[i]->summary);
    fprintf(f, "\nevsim alone opens the dashboard on the reference deck and the FUDS.\n"
               "Without a DECK, evsim uses its built-in reference deck (%s).\n"
               "See evsim(1) and evsim-deck(5).\n",
            CLI_REFERENCE_DECK);
}

int main(int argc, char **argv)
{
    /* Numbers are read and printed with a '.' whatever the user's locale;
     * only the character set follows it (for the dashboard). */
    setlocale(LC_ALL, "");
    setlocale(LC_NUMERIC, "C");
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
    if (strcmp(argv[1], "--version") == 0) {
        printf("evsim %s\n", PACKAGE_VERSION);
        return 0;
    }
    /* Options alone are the dashboard's: evsim --paused, evsim --controller micro:3. */
    if (argv[1][0] == '-' && argv[1][1] != '\0') {
        argv[0] = drive_name;
        return cmd_drive_exec(argc, argv);
    }
    for (size_t i = 0; i < sizeof cmd_table / sizeof cmd_table[0]; i++) {
        if (strcmp(argv[1], cmd_table[i]->name) == 0)
            return cmd_table[i]->exec(argc - 1, argv + 1);
    }
    cli_error("unknown command '%s'; try 'evsim --help'", argv[1]);
    return EXIT_BAD_INPUT;
}
