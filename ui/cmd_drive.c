/*
 * cmd_drive.c - `evsim drive [DECK]` (and `evsim` alone, on the reference
 * deck): the dashboard, where you drive the schedule live or watch one of
 * the controllers drive it.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app.h"
#include "dash.h"
#include "terminal.h"

#define DRIVE_DT (1.0 / SIM_SAMPLE_HZ)   /* the test bed's 8 Hz */

static int usage_error(const char *what)
{
    cli_error("drive: %s; see 'man evsim'", what);
    return EXIT_BAD_INPUT;
}

/* A drive a crash or a kill cut short, read back to offer it.  A journal
 * that does not read is set aside (as .bad) so that it is not offered again. */
static bool find_orphan(char *path, size_t n, struct recording *rec, struct run_setup *setup,
                        long *at_k)
{
    char bad[4200];

    if (!journal_find_orphan(path, n))
        return false;
    if (journal_load(path, rec, at_k) == 0) {
        if (recorder_setup(rec, setup) == 0)
            return true;
        recording_free(rec);
    }
    snprintf(bad, sizeof bad, "%s.bad", path);
    if (rename(path, bad) == 0)
        fprintf(stderr, "evsim: the cut-short drive cannot be recovered; set aside as %s\n", bad);
    return false;
}

int cmd_drive_exec(int argc, char **argv)
{
    struct run_options opts;
    struct run_setup setup;
    struct dash_options dash;
    char what[160];
    char *kept[SETUP_MAX_ARGS];
    char orphan[4096];
    struct recording rec;
    struct run_setup rec_setup;
    bool have_orphan;
    double dt = DRIVE_DT;
    int nkept = 0, rc;

    memset(&opts, 0, sizeof opts);
    memset(&dash, 0, sizeof dash);
    dash.rate = DASH_RATE_ONE;
    for (int i = 1; i < argc; i++) {
        rc = setup_parse_option(argc, argv, &i, &opts);
        if (rc == EXIT_BAD_INPUT)
            return rc;
        if (rc == 1)
            continue;
        rc = dash_parse_option(argc, argv, &i, &dash, what, sizeof what);
        if (rc < 0)
            return usage_error(what);
        if (rc == 1)
            continue;
        if (strcmp(argv[i], "--ghost") == 0) {
            if (i + 1 >= argc)
                return usage_error("--ghost needs a recording to race");
            dash.ghost = argv[++i];
        } else if (setup_take_deck(argv[i], &opts, what, sizeof what) != 0) {
            return usage_error(what);
        }
    }
    /* What the drive runs with, for its recording: who drives is the
     * drive's own (an event in it), not an option. */
    for (int k = 0; k < opts.nargs; k++) {
        if (strcmp(opts.args[k], "--controller") == 0)
            k++;
        else
            kept[nkept++] = opts.args[k];
    }
    if (opts.states != SIM_STAGE_DECK)
        return usage_error("--states is for evsim run: the dashboard fits each controller's own "
                           "stage (micro types 3, 6, 256 states; the LQR 256)");
    if (opts.step_s > 0.0) {
        if (opts.step_s > DRIVE_DT + 1e-12)
            return usage_error("--step: the dashboard steps at 1/8 s (0.125) or finer");
        dt = opts.step_s;
    }
    /* The session fits each driver's power stage itself, on the deck as it is. */
    dash.driver = opts.driver;
    memset(&opts.driver, 0, sizeof opts.driver);
    rc = setup_load(&opts, &setup);
    if (rc != 0)
        return rc;
    setup.dt = dt;
    dash.setup = &setup;
    dash.argc = nkept;
    dash.argv = kept;
    have_orphan = term_is_tty() && find_orphan(orphan, sizeof orphan, &rec, &rec_setup,
                                                &dash.recover_k);
    if (have_orphan) {
        dash.recover_path = orphan;
        dash.recover = &rec;
        dash.recover_setup = &rec_setup;
    }
    rc = dashboard_run(&setup.deck.cfg, setup.schedule, dt, setup.deck.name, &dash);
    if (have_orphan) {
        setup_free(&rec_setup);
        recording_free(&rec);
    }
    setup_free(&setup);
    return rc;
}

const struct cmd_entry cmd_drive_entry = {
    "drive", "[DECK] [OPTIONS]", "drive a deck live in the dashboard (evsim alone: the reference deck)",
    cmd_drive_exec,
};
