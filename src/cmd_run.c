/* cmd_run.c - `evsim run [DECK]`: the EVSIM report of one run, or its CSV trace or JSON summary. */
#include <stdio.h>
#include <string.h>

#include "app.h"

static int usage_error(const char *what)
{
    cli_error("run: %s\nusage: evsim run [DECK] [--card] [--compat 1983|default] "
              "[--schedule NAME|FILE] [--repeat N|until-empty] [--step SECONDS] "
              "[--controller operator|micro:N|lqr:CASE] [--states 3|6|256] [--grade PCT] "
              "[--wind KMH] [--gust KMH:PERIOD] [--hill START:LENGTH:PCT] "
              "[--csv FILE|-] [--json] [--summary] [--record FILE] [--no-history]",
              what);
    return EXIT_BAD_INPUT;
}

/* --record FILE: the run as a recording, saved whole or not at all. */
static int save_run(const struct run_setup *setup, const char *path, int argc, char **argv,
                    const struct recording_result *res)
{
    struct recording rec;
    const char *why;

    if (recorder_begin(&rec, RECORDING_RUN, setup, argc, argv) != 0)
        return 1;
    rec.has_result = true;
    rec.result = *res;
    if (recorder_save(&rec, path, &why) != 0) {
        fprintf(stderr, "%s: cannot save the recording: %s\n", path, why);
        recording_free(&rec);
        return 1;
    }
    recording_free(&rec);
    return 0;
}

static int cmd_run_exec(int argc, char **argv)
{
    struct run_options opts;
    struct batch_output out = { NULL, false, true, NULL };
    struct run_setup setup;
    struct batch_outcome oc;
    char what[160];
    bool keep = true;
    int rc;

    memset(&opts, 0, sizeof opts);
    memset(&oc, 0, sizeof oc);
    for (int i = 1; i < argc; i++) {
        rc = setup_parse_option(argc, argv, &i, &opts);
        if (rc == EXIT_BAD_INPUT)
            return rc;
        if (rc == 1)
            continue;
        rc = setup_parse_output(argc, argv, &i, &out, what, sizeof what);
        if (rc < 0)
            return usage_error(what);
        if (rc == 1)
            continue;
        if (strcmp(argv[i], "--record") == 0) {
            if (i + 1 >= argc)
                return usage_error("--record needs a file name");
            out.record = argv[++i];
        } else if (strcmp(argv[i], "--no-history") == 0) {
            keep = false;
        } else if (setup_take_deck(argv[i], &opts, what, sizeof what) != 0) {
            return usage_error(what);
        }
    }
    if (out.json && out.csv != NULL && strcmp(out.csv, "-") == 0)
        return usage_error("--json and --csv - both want the standard output");
    rc = setup_load(&opts, &setup);
    if (rc != 0)
        return rc;
    if (out.record != NULL && setup.deck.cfg.program.option == SIM_PROGRAM_DESIGN) {
        setup_free(&setup);
        return usage_error("--record keeps a run, not the design option's iterations");
    }
    rc = batch_run(&setup, &out, NULL, &oc);
    if (rc == 0 && out.record != NULL)
        rc = save_run(&setup, out.record, opts.nargs, opts.args, &oc.res);
    if (rc == 0 && keep && setup.deck.cfg.program.option != SIM_PROGRAM_DESIGN) {
        char who[32];

        if (setup.driver.cls != NULL)
            sim_driver_describe(&setup.driver, who, sizeof who);
        else
            snprintf(who, sizeof who, "schedule");
        batch_keep("run", &setup, who, setup.states, &oc.tot, &oc.q,
                         out.record != NULL ? out.record : "", NULL, 0);
    }
    setup_free(&setup);
    if (fflush(stdout) != 0) {
        cli_error("cannot write the standard output");
        return 1;
    }
    return rc;
}

const struct cmd_entry cmd_run_entry = {
    "run", "[DECK] [OPTIONS]", "run a deck over its schedule and print the EVSIM report",
    cmd_run_exec,
};

