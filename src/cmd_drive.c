/*
 * cmd_drive.c - `evsim drive [DECK]` (and `evsim` alone, on the reference
 * deck): the dashboard, where you drive the schedule live or watch one of
 * the controllers drive it.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "dash.h"
#include "setup.h"

#define DRIVE_DT (1.0 / SIM_SAMPLE_HZ)   /* the test bed's 8 Hz */

static int usage_error(const char *what)
{
    cli_error("drive: %s; see 'man evsim'", what);
    return EXIT_BAD_INPUT;
}

/* --rate: 1/4, 1/2, 1 .. 64, or max. */
static int parse_rate(const char *arg, int *rate)
{
    for (int r = 0; r < DASH_RATES; r++) {
        char num[16];
        double f = dash_rate_factor(r);

        if (isinf(f))
            snprintf(num, sizeof num, "max");
        else if (f < 1.0)
            snprintf(num, sizeof num, "1/%.0f", 1.0 / f);
        else
            snprintf(num, sizeof num, "%.0f", f);
        if (strcmp(arg, num) == 0 || (strcmp(arg, "0.25") == 0 && r == 0)
            || (strcmp(arg, "0.5") == 0 && r == 1)) {
            *rate = r;
            return 0;
        }
    }
    return -1;
}

int cmd_drive_exec(int argc, char **argv)
{
    struct run_options opts;
    struct run_setup setup;
    struct dash_options dash;
    char what[160];
    double dt = DRIVE_DT;
    int rc;

    memset(&opts, 0, sizeof opts);
    memset(&dash, 0, sizeof dash);
    dash.rate = DASH_RATE_ONE;
    for (int i = 1; i < argc; i++) {
        rc = setup_parse_option(argc, argv, &i, &opts);
        if (rc == EXIT_BAD_INPUT)
            return rc;
        if (rc == 1)
            continue;
        if (strcmp(argv[i], "--no-color") == 0) {
            dash.no_color = true;
        } else if (strcmp(argv[i], "--ascii") == 0) {
            dash.ascii = true;
        } else if (strcmp(argv[i], "--paused") == 0) {
            dash.paused = true;
        } else if (strcmp(argv[i], "--stats") == 0) {
            dash.stats = true;
        } else if (strcmp(argv[i], "--rate") == 0) {
            if (i + 1 >= argc || parse_rate(argv[i + 1], &dash.rate) != 0)
                return usage_error("--rate takes 1/4, 1/2, 1, 2, 4, 8, 16, 32, 64 or max");
            i++;
        } else if (argv[i][0] == '-' && argv[i][1] != '\0') {
            snprintf(what, sizeof what, "unknown option '%s'", argv[i]);
            return usage_error(what);
        } else if (opts.deck != NULL) {
            return usage_error("one deck at a time");
        } else {
            opts.deck = argv[i];
        }
    }
    if (opts.step_s > 0.0) {
        if (opts.step_s > DRIVE_DT + 1e-12)
            return usage_error("--step: the dashboard steps at 1/8 s (0.125) or finer");
        dt = opts.step_s;
    }
    /* The session fits each driver's power stage itself, on the deck as it is. */
    dash.driver_given = opts.controller_given;
    dash.driver = opts.driver;
    opts.controller_given = false;
    rc = setup_load(&opts, &setup);
    if (rc != 0)
        return rc;
    rc = dashboard_run(&setup.deck.cfg, setup.schedule, dt, setup.deck.name, &dash);
    setup_free(&setup);
    return rc;
}

const struct cmd_entry cmd_drive_entry = {
    "drive", "[DECK] [OPTIONS]", "drive a deck live in the dashboard (evsim alone: the reference deck)",
    cmd_drive_exec,
};
