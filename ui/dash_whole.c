/*
 * dash_whole.c - a replay's recording as a whole: how long it runs, and
 * the whole drive it holds, run once to its end for the picture w shows (a
 * replay's own drive has only got as far as it has played).  At the end of
 * any drive the picture is of the drive itself.
 */
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>

#include "dash.h"
#include "fail.h"
#include "recording.h"
#include "scenario.h"
#include "session.h"
#include "sim.h"
#include "status.h"

double dash_whole_length(const struct dash *d)
{
    const struct session *s = &d->drive;
    int passes = s->deck->schedule.repeat;

    if (d->opts->play != NULL && d->opts->play->has_result)
        return d->opts->play->result.time_s;
    return sim_schedule_duration(s->schedule) * (passes > 0 ? passes : 1);
}

double dash_whole_span(const struct dash *d)
{
    const struct session *s = dash_whole_picture(d);
    int passes;

    if (s == NULL)
        s = &d->drive;
    passes = s->deck->schedule.repeat;
    return fmax(sim_schedule_duration(s->schedule) * (passes > 0 ? passes : 1),
                sim_time(s->sim));
}

void dash_whole_toggle(struct dash *d)
{
    d->whole.shown = !d->whole.shown;
}

/* The whole recording, played once on the replay's deck, schedule and
 * increment (dash_play.c).  Only a replay shown whole before its end needs
 * it: at its end the replay is the whole drive already.  One that cannot be
 * played again is said once, and the replay so far stands for it. */
void dash_whole_ready(struct dash *d)
{
    struct dash_whole *w = &d->whole;
    struct scenario_result res;
    struct fail why;

    if (d->opts->play == NULL || !w->shown || d->drive.ended || d->layout.too_small
        || w->recorded != NULL || w->failed)
        return;
    fail_clear(&why);
    if (dash_play_recording(d->opts->play_setup, d->opts->play, &res, &why) != 0) {
        char cause[FAIL_TEXT_MAX] = "out of memory";

        if (why.n > 0)
            fail_line_text(&why, 0, NULL, cause, sizeof cause);
        w->failed = true;
        dash_say(d, "the whole recording cannot be shown: %s", cause);
    } else {
        w->recorded = res.session;
        res.session = NULL;
    }
    scenario_result_free(&res);
}

void dash_whole_verify(struct dash *d)
{
    const struct recording *rec = d->opts->play;
    const struct session *s = &d->drive;
    struct recording_result got;

    if (rec == NULL || !s->ended || !rec->has_result)
        return;
    recording_result_of(s->k, &s->totals, s->trace_hash, &got);
    if (recording_same_result(&rec->result, &got)) {
        dash_say(d, "the replay is its recording's drive, increment for increment");
        return;
    }
    dash_say(d, "this recording no longer reproduces its drive: it recorded %.4f km in %.1f s, "
                "the replay gives %.4f km in %.1f s (made by evsim %s)",
             rec->result.distance_km, rec->result.time_s, got.distance_km, got.time_s,
             rec->version);
    status_hold(&d->status, d->now, 3.0 * STATUS_SHOW_S);
}

const struct session *dash_whole_picture(const struct dash *d)
{
    const struct dash_whole *w = &d->whole;

    if (!w->shown && !d->drive.ended)
        return NULL;
    if (d->opts->play == NULL || d->drive.ended || w->recorded == NULL)
        return &d->drive;
    return w->recorded;
}

void dash_whole_free(struct dash *d)
{
    if (d->whole.recorded != NULL)
        session_stop(d->whole.recorded);
    free(d->whole.recorded);
    d->whole.recorded = NULL;
}
