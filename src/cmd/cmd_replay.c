/*
 * cmd_replay.c - `evsim replay FILE`: a saved drive played back, in the
 * dashboard (at any rate, with pause and seek) or with --batch as the same
 * report `evsim run` prints; either way it says whether the recording still
 * reproduces the drive bit for bit.
 */
#include <stdio.h>
#include <string.h>

#include "batch.h"
#include "build-config.h"
#include "cli.h"
#include "cmd.h"
#include "dash_options.h"
#include "dashboard.h"
#include "fail.h"
#include "options.h"
#include "output.h"
#include "parse.h"
#include "rate.h"
#include "recorder.h"
#include "recording.h"
#include "say.h"
#include "setup.h"

#define USAGE "FILE [--batch [--json] [--csv FILE|-] [--svg FILE] [--summary]] [OPTIONS]"

static int usage_error(const char *what)
{
    return parse_usage_error("replay", USAGE, what);
}

static const struct option_def replay_options[] = {
    { "batch", NULL, "play it without the dashboard: the report evsim run prints", 0, NULL },
    { NULL, NULL, NULL, 0, NULL },
};

static int take_batch(void *ctx, int id, const char *value, struct fail *why)
{
    bool *batch = ctx;

    (void)id;
    (void)value;
    (void)why;
    *batch = true;
    return 0;
}

/* Does the replay give what was recorded?  Says so on stderr if not. */
static int check_result(const char *file, const struct recording *rec,
                        const struct recording_result *got)
{
    if (!rec->has_result) {
        say_error("%s: the drive was not finished when it was saved: played to its end "
                  "without a recorded result to compare",
                  file);
        return 0;
    }
    if (recording_same_result(&rec->result, got))
        return 0;
    say_error("%s: this recording no longer reproduces its drive: it recorded %.4f km in "
              "%.1f s (%.4f kWh, %.2f %% discharge), the replay gives %.4f km in %.1f s "
              "(%.4f kWh, %.2f %%)%s; it was made by evsim %s, this is evsim %s",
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
    struct output out = { .table = true };
    struct batch_output streams;
    struct dash_options dash;
    struct recording rec;
    struct run_setup setup;
    struct batch_outcome oc;
    struct fail why;
    const char *file = NULL, *clash;
    bool batch = false;
    const struct option_group groups[] = {
        { replay_options, take_batch, &batch },
        { output_options, output_take, &out },
        { dash_option_defs, dash_take_option, &dash },
    };
    int rc, first;

    memset(&dash, 0, sizeof dash);
    memset(&oc, 0, sizeof oc);
    fail_clear(&why);
    dash.rate = RATE_ONE;
    rc = parse_options("replay", USAGE, argc, argv, groups, sizeof groups / sizeof groups[0],
                       &first);
    if (rc != 0)
        return rc == OPTIONS_HELP ? 0 : rc;
    if (argc - first > 1)
        return usage_error("one recording at a time");
    if (first < argc)
        file = argv[first];
    if (file == NULL)
        return usage_error("which recording?");
    if (!batch && (out.json || out.csv != NULL || out.svg != NULL || !out.table))
        return usage_error("--json, --csv, --svg and --summary go with --batch");
    clash = output_stdout_clash(&out.csv, out.json);
    if (clash != NULL)
        return usage_error(clash);
    if (output_check(&out) != 0)
        return EXIT_BAD_INPUT;
    if (recorder_load(file, &rec, &why) != 0)
        return say_fail(&why);
    /* Its refusals say what was refused, and where. */
    rc = recorder_setup(&rec, &setup, &why);
    if (rc != 0) {
        recording_free(&rec);
        return say_fail(&why);
    }
    if (batch) {
        rc = output_open(&out, &streams);
        if (rc == 0) {
            rc = batch_run(&setup, &streams, &rec, &oc, &why);
            if (rc != 0)
                say_fail(&why);
            rc = output_close(&out, rc);
        }
        if (rc == 0)
            rc = check_result(file, &rec, &oc.res);
        batch_outcome_free(&oc);
        if (fflush(stdout) != 0) {
            say_error("cannot write the standard output");
            rc = 1;
        }
    } else {
        dash.play = &rec;
        dash.play_setup = &setup;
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
