/*
 * dash_play.c - a recording played through to its end by the app layer's
 * one run (scenario_run), as a replay plays it: the same increments, so
 * that its samples up to any time are the replay's own.  A ghost's speeds
 * and a replay's whole picture are made so.
 */
#include <string.h>

#include "dash.h"
#include "recording.h"
#include "scenario.h"
#include "sim.h"

int dash_play_recording(const struct dash_play *on, const struct recording *rec,
                        struct scenario_result *res, struct fail *why)
{
    struct scenario sc;

    memset(&sc, 0, sizeof sc);
    sc.name = on->name;
    sc.cfg = on->cfg;
    sc.schedule = on->schedule;
    sc.dt = on->dt;
    /* The deck's own stage: the drive fits each driver's as it takes the
     * wheel, as the recording says. */
    sc.states = SIM_STAGE_DECK;
    sc.replay = true;
    sc.play = rec->events;
    sc.n_play = rec->n_events;
    /* A drive saved before its end stops where it was saved. */
    sc.play_stop = rec->stopped && rec->has_result ? rec->result.increments : 0;
    sc.keep_session = true;
    return scenario_run(&sc, res, why);
}
