/* cmd_run.c - `evsim run [DECK]`: the EVSIM report of one run, or its CSV trace or JSON summary. */
#include <stdio.h>
#include <string.h>

#include "batch.h"
#include "cli.h"
#include "cmd.h"
#include "fail.h"
#include "options.h"
#include "output.h"
#include "parse.h"
#include "recorder.h"
#include "recording.h"
#include "savefile.h"
#include "say.h"
#include "setup.h"
#include "sim.h"

#define USAGE "[DECK] [OPTIONS]"

static int usage_error(const char *what)
{
    return parse_usage_error("run", USAGE, what);
}

/* run's own options. */
struct run_own {
    const char *record;
    bool keep;
};

enum { OPT_RECORD, OPT_NO_HISTORY };

static const struct option_def run_options[] = {
    { "record", "FILE", "keep the run as a recording (evsim replay plays it back)", OPT_RECORD,
      NULL },
    { "no-history", NULL, "do not keep the run in the history", OPT_NO_HISTORY, NULL },
    { NULL, NULL, NULL, 0, NULL },
};

static int take_own(void *ctx, int id, const char *value, struct fail *why)
{
    struct run_own *own = ctx;

    (void)why;
    if (id == OPT_RECORD)
        own->record = value;
    else
        own->keep = false;
    return 0;
}

/* --record FILE: the run as a recording, saved whole or not at all; a
 * controller of the user's own's commands are moved into it from oc. */
static int save_run(const struct run_setup *setup, const char *path, int argc,
                    const char *const *argv, struct batch_outcome *oc)
{
    const char *kept[SETUP_MAX_ARGS];
    struct recording rec;
    struct fail fail;
    const char *why;
    int n = 0;

    if (oc->events_failed) {
        say_error("out of memory: the drive's commands were not all kept");
        return 1;
    }
    /* A controller of the user's own is played back from what it asked,
     * which the recording holds; it is not named among the options. */
    for (int i = 0; i < argc; i++) {
        if (oc->events != NULL && strcmp(argv[i], "--controller") == 0)
            i++;
        else
            kept[n++] = argv[i];
    }
    fail_clear(&fail);
    if (recorder_begin(&rec, RECORDING_RUN, setup, n, kept, &fail) != 0)
        return say_fail(&fail);
    rec.events = oc->events;
    rec.n_events = oc->n_events;
    oc->events = NULL;
    oc->n_events = 0;
    rec.has_result = true;
    rec.result = oc->res;
    if (recorder_save(&rec, path, &why) != 0) {
        say_error("%s: cannot save the recording: %s", path, why);
        recording_free(&rec);
        return 1;
    }
    recording_free(&rec);
    return 0;
}

static int cmd_run_exec(int argc, char **argv)
{
    struct run_options opts;
    struct output out = { .table = true };
    struct batch_output streams;
    struct run_own own = { NULL, true };
    struct run_setup setup;
    struct batch_outcome oc;
    struct fail why;
    const struct option_group groups[] = {
        { setup_deck_options, setup_take, &opts },
        { setup_driver_options, setup_take, &opts },
        { setup_run_options, setup_take, &opts },
        { setup_size_options, setup_take, &opts },
        { output_options, output_take, &out },
        { run_options, take_own, &own },
    };
    const char *clash;
    int rc;

    memset(&opts, 0, sizeof opts);
    memset(&oc, 0, sizeof oc);
    fail_clear(&why);
    rc = parse_run("run", USAGE, argc, argv, groups, sizeof groups / sizeof groups[0], &opts);
    if (rc != 0)
        return rc == OPTIONS_HELP ? 0 : rc;
    clash = output_stdout_clash(&out.csv, out.json);
    if (clash != NULL)
        return usage_error(clash);
    /* An output that cannot be written is known before the run, not after. */
    if (output_check(&out) != 0)
        return EXIT_BAD_INPUT;
    if (own.record != NULL) {
        const char *err;

        if (savefile_check(own.record, &err) != 0) {
            say_error("%s: cannot write: %s", own.record, err);
            return EXIT_BAD_INPUT;
        }
    }
    rc = setup_load(&opts, &setup, &why);
    if (rc != 0)
        return say_fail(&why);
    if (own.record != NULL && setup.deck.cfg.program.option == SIM_PROGRAM_DESIGN) {
        setup_free(&setup);
        return usage_error("--record keeps a run, not the design option's iterations");
    }
    rc = output_open(&out, &streams);
    if (rc == 0) {
        rc = batch_run(&setup, &streams, NULL, &oc, &why);
        if (rc != 0)
            say_fail(&why);
        rc = output_close(&out, rc);
    }
    if (rc == 0 && own.record != NULL)
        rc = save_run(&setup, own.record, opts.nargs, opts.args, &oc);
    if (rc == 0 && own.keep && setup.deck.cfg.program.option != SIM_PROGRAM_DESIGN) {
        char who[32];

        if (setup.driver.cls != NULL)
            sim_driver_describe(&setup.driver, who, sizeof who);
        else
            snprintf(who, sizeof who, "schedule");
        fail_clear(&why);
        batch_keep("run", &setup, who, "", setup.states, &oc.tot, &oc.q,
                   own.record != NULL ? own.record : "", &why);
        say_fail(&why);
    }
    batch_outcome_free(&oc);
    setup_free(&setup);
    if (fflush(stdout) != 0) {
        say_error("cannot write the standard output");
        return 1;
    }
    return rc;
}

const struct cmd_entry cmd_run_entry = {
    "run", USAGE, "run a deck over its schedule and print the EVSIM report",
    cmd_run_exec,
};

