/*
 * dash_replay.c - a replay's recording as a whole: how long it runs, and
 * the whole drive it holds, run once to its end for the picture w shows (a
 * replay's own drive has only got as far as it has played).
 */
#include <stdlib.h>

#include "dash.h"
#include "recorder.h"
#include "session.h"
#include "sim.h"

double dash_replay_length(const struct dash *d)
{
    const struct session *s = &d->drive;
    int passes = s->deck->schedule.repeat;

    if (d->opts->play != NULL && d->opts->play->has_result)
        return d->opts->play->result.time_s;
    return sim_schedule_duration(s->schedule) * (passes > 0 ? passes : 1);
}

/* The recording is played as the replay plays it, to its end: the same
 * increments, so its samples up to any time are the replay's own.  A
 * replay at its end is the whole drive already; one that cannot be played
 * again (no memory) is said once, and the replay so far stands for it. */
const struct session *dash_replay_whole(struct dash *d)
{
    const struct session *s = &d->drive;

    if (d->opts->play == NULL || d->recorded_failed)
        return NULL;
    if (s->ended)
        return s;
    if (d->recorded.sim != NULL)
        return &d->recorded;
    if (session_start(&d->recorded, s->deck, s->schedule, s->dt) != SIM_OK) {
        session_stop(&d->recorded);
        d->recorded_failed = true;
        dash_say(d, "the whole recording cannot be shown: out of memory");
        return NULL;
    }
    recorder_play(&d->recorded, d->opts->play);
    while (!d->recorded.ended)
        session_step(&d->recorded);
    session_update_quality(&d->recorded);
    return &d->recorded;
}

void dash_replay_free(struct dash *d)
{
    session_stop(&d->recorded);
}
