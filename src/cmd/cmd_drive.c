/*
 * cmd_drive.c - `evsim drive [DECK]` (and `evsim` alone, on the reference
 * deck): the dashboard, where you drive the schedule live or watch one of
 * the controllers drive it.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "dash_options.h"
#include "dashboard.h"
#include "fail.h"
#include "journal.h"
#include "options.h"
#include "parse.h"
#include "rate.h"
#include "recorder.h"
#include "recording.h"
#include "say.h"
#include "session.h"
#include "setup.h"
#include "sim.h"
#include "terminal.h"

#define DRIVE_DT (1.0 / SIM_SAMPLE_HZ)   /* the test bed's 8 Hz */

#define USAGE "[DECK] [OPTIONS]"

static int usage_error(const char *what)
{
    return parse_usage_error("drive", USAGE, what);
}

static const struct option_def drive_options[] = {
    { "ghost", "FILE", "race a recording's drive as a ghost on the trace", 0, NULL },
    { NULL, NULL, NULL, 0, NULL },
};

static int take_ghost(void *ctx, int id, const char *value, struct fail *why)
{
    struct dash_options *dash = ctx;

    (void)id;
    (void)why;
    dash->ghost = value;
    return 0;
}

/* A drive a crash or a kill cut short, read back to offer it.  A journal
 * that does not read is set aside (as .bad) so that it is not offered again. */
static bool find_orphan(char *path, size_t n, struct recording *rec, struct run_setup *setup,
                        long *at_k)
{
    char bad[4200];
    struct fail why;

    if (!journal_find_orphan(path, n))
        return false;
    fail_clear(&why);
    if (journal_load(path, rec, at_k, &why) == 0) {
        if (recorder_setup(rec, setup, &why) == 0)
            return true;
        recording_free(rec);
    }
    say_fail(&why);
    snprintf(bad, sizeof bad, "%s.bad", path);
    if (rename(path, bad) == 0)
        fprintf(stderr, "evsim: the cut-short drive cannot be recovered; set aside as %s\n", bad);
    else
        fprintf(stderr, "evsim: the cut-short drive %s cannot be recovered, nor set aside: %s\n",
                path, strerror(errno));
    return false;
}

int cmd_drive_exec(int argc, char **argv)
{
    struct run_options opts;
    struct run_setup setup;
    struct dash_options dash;
    const struct option_group groups[] = {
        { setup_deck_options, setup_take, &opts },
        { setup_driver_options, setup_take, &opts },
        { setup_run_options, setup_take, &opts },
        { dash_option_defs, dash_take_option, &dash },
        { drive_options, take_ghost, &dash },
    };
    const char *kept[SETUP_MAX_ARGS];
    char orphan[4096];
    struct recording rec;
    struct run_setup rec_setup;
    struct fail why;
    bool have_orphan;
    double dt = DRIVE_DT;
    int nkept = 0, rc;

    memset(&opts, 0, sizeof opts);
    memset(&dash, 0, sizeof dash);
    dash.rate = RATE_ONE;
    fail_clear(&why);
    rc = parse_run("drive", USAGE, argc, argv, groups, sizeof groups / sizeof groups[0], &opts);
    if (rc != 0)
        return rc == OPTIONS_HELP ? 0 : rc;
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
    opts.session_stages = true;
    rc = setup_load(&opts, &setup, &why);
    if (rc != 0)
        return say_fail(&why);
    setup.dt = dt;
    dash.driver = setup.driver;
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
    "drive", USAGE, "drive a deck live in the dashboard (evsim alone: the reference deck)",
    cmd_drive_exec,
};
