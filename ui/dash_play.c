/*
 * dash_play.c - a recording played through to its end by the app layer's
 * one run (scenario_run), as a replay plays it (recorder_scenario): the
 * same increments, so that its samples up to any time are the replay's
 * own.  A ghost's speeds and a replay's whole picture are made so.
 */
#include "dash.h"
#include "recorder.h"
#include "recording.h"
#include "scenario.h"

int dash_play_recording(const struct run_setup *setup, const struct recording *rec,
                        struct scenario_result *res, struct fail *why)
{
    struct scenario sc;

    recorder_scenario(rec, setup, &sc);
    sc.keep_session = true;
    return scenario_run(&sc, res, why);
}
