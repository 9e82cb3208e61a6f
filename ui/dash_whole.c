/*
 * dash_whole.c - a replay's recording as a whole: how long it runs, and
 * the whole drive it holds, run once to its end for the picture w shows (a
 * replay's own drive has only got as far as it has played).  At the end of
 * any drive the picture is of the drive itself.
 */
#include <stdbool.h>

#include "dash.h"
#include "recorder.h"
#include "recording.h"
#include "session.h"
#include "sim.h"

double dash_whole_length(const struct dash *d)
{
    const struct session *s = &d->drive;
    int passes = s->deck->schedule.repeat;

    if (d->opts->play != NULL && d->opts->play->has_result)
        return d->opts->play->result.time_s;
    return sim_schedule_duration(s->schedule) * (passes > 0 ? passes : 1);
}

void dash_whole_toggle(struct dash *d)
{
    d->whole.shown = !d->whole.shown;
}

/* The one place the whole recording is run: played as the replay plays it,
 * to its end, the same increments, so that its samples up to any time are
 * the replay's own.  False if it cannot be (no memory). */
static bool whole_play(const struct session *replay, const struct recording *rec,
                       struct session *out)
{
    if (session_start(out, replay->deck, replay->schedule, replay->dt) != SIM_OK) {
        session_stop(out);
        return false;
    }
    recorder_play(out, rec);
    while (!out->ended)
        session_step(out);
    session_update_quality(out);
    return true;
}

/* Only a replay shown whole before its end needs it: at its end the replay
 * is the whole drive already.  One that cannot be played again is said
 * once, and the replay so far stands for it. */
void dash_whole_ready(struct dash *d)
{
    struct dash_whole *w = &d->whole;

    if (d->opts->play == NULL || !w->shown || d->drive.ended || d->layout.too_small
        || w->recorded.sim != NULL || w->failed)
        return;
    if (!whole_play(&d->drive, d->opts->play, &w->recorded)) {
        w->failed = true;
        dash_say(d, "the whole recording cannot be shown: out of memory");
    }
}

const struct session *dash_whole_picture(const struct dash *d)
{
    const struct dash_whole *w = &d->whole;

    if (!w->shown && !d->drive.ended)
        return NULL;
    if (d->opts->play == NULL || d->drive.ended || w->recorded.sim == NULL)
        return &d->drive;
    return &w->recorded;
}

void dash_whole_free(struct dash *d)
{
    session_stop(&d->whole.recorded);
}
