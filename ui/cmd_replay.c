/*
 * cmd_replay.c - `evsim replay FILE`: a saved drive played back, in the
 * dashboard (at any rate, with pause and seek) or with --batch as the same
 * report `evsim run` prints; either way it says whether the recording still
 * reproduces the drive bit for bit.
 */
#include <stdio.h>
#include <string.h>

#include "app.h"
#include "build-config.h"
#include "dash.h"

static int usage_error(const char *what)
{
    cli_error("replay: %s\nusage: evsim replay FILE [--batch [--json] [--csv FILE|-] [--summary]] "
              "[--rate R] [--paused] [--no-color] [--ascii]",
              what);
    return EXIT_BAD_INPUT;
}

/* Does the replay give what was recorded?  Says so on stderr if not. */
static int check_result(const char *file, const struct recording *rec,
                        const struct recording_result *got)
{
    if (!rec->has_result) {
        fprintf(stderr, "%s: the drive was not finished when it was saved: played to its end "
                        "without a recorded result to compare\n", file);
        return 0;
    }
    if (recording_same_result(&rec->result, got))
        return 0;
    fprintf(stderr, "%s: this recording no longer reproduces its drive: it recorded %.4f km in "
                    "%.1f s (%.4f kWh, %.2f %% discharge), the replay gives %.4f km in %.1f s "
                    "(%.4f kWh, %.2f %%)%s; it was made by evsim %s, this is evsim %s\n",
            file, rec->result.distance_km, rec->result.time_s, rec->result.battery_kwh,
            rec->result.discharge_pct, got->distance_km, got->time_s, got->battery_kwh,
            got->discharge_pct,
            rec->result.trace_hash != got->trace_hash ? ", increment by increment it differs"
                                                      : "",
            rec->version, PACKAGE_VERSION);
    return 1;
}

static int cmd_replay_exec(int argc, char **argv)
{
    struct batch_output out = { NULL, false, true, NULL };
    struct dash_options dash;
    struct recording rec;
    struct run_setup setup;
    struct batch_outcome oc;
    const char *file = NULL;
    char what[160];
    bool batch = false;
    int rc;

    memset(&dash, 0, sizeof dash);
    memset(&oc, 0, sizeof oc);
    dash.rate = DASH_RATE_ONE;
    for (int i = 1; i < argc; i++) {
        rc = setup_parse_output(argc, argv, &i, &out, what, sizeof what);
        if (rc == 0)
            rc = dash_parse_option(argc, argv, &i, &dash, what, sizeof what);
        if (rc < 0)
            return usage_error(what);
        if (rc == 1)
            continue;
        if (strcmp(argv[i], "--batch") == 0) {
            batch = true;
        } else if (argv[i][0] == '-' && argv[i][1] != '\0') {
            snprintf(what, sizeof what, "unknown option '%s'", argv[i]);
            return usage_error(what);
        } else if (file != NULL) {
            return usage_error("one recording at a time");
        } else {
            file = argv[i];
        }
    }
    if (file == NULL)
        return usage_error("which recording?");
    if (!batch && (out.json || out.csv != NULL || !out.table))
        return usage_error("--json, --csv and --summary go with --batch");
    if (out.json && out.csv != NULL && strcmp(out.csv, "-") == 0)
        return usage_error("--json and --csv - both want the standard output");
    rc = recorder_load(file, &rec);
    if (rc != 0)
        return rc;
    rc = recorder_setup(&rec, &setup);
    if (rc != 0) {
        fprintf(stderr, "%s: the recording's deck does not load in this evsim (%s; it was made by "
                        "evsim %s)\n", file, PACKAGE_VERSION, rec.version);
        recording_free(&rec);
        return rc;
    }
    if (batch) {
        rc = batch_run(&setup, &out, &rec, &oc);
        if (rc == 0)
            rc = check_result(file, &rec, &oc.res);
        if (fflush(stdout) != 0) {
            cli_error("cannot write the standard output");
            rc = 1;
        }
    } else if (rec.kind != RECORDING_DRIVE) {
        cli_error("%s: a recording of 'evsim run'; play it with --batch", file);
        rc = EXIT_BAD_INPUT;
    } else {
        dash.play = &rec;
        dash.play_file = file;
        rc = dashboard_run(&setup.deck.cfg, setup.schedule, setup.dt, setup.deck.name, &dash);
    }
    setup_free(&setup);
    recording_free(&rec);
    return rc;
}

const struct cmd_entry cmd_replay_entry = {
    "replay", "FILE [OPTIONS]", "play a saved drive back, in the dashboard or --batch",
    cmd_replay_exec,
};
