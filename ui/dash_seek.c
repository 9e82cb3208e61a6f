/*
 * dash_seek.c - a replay's place moved: to a time at once (from the start
 * if that is behind), by a step from where it is, or to a time typed in.
 * Back from its end it waits there, paused, to be looked at (at the fastest
 * rate it would be at the end again at once).
 */
#include <math.h>
#include <stdbool.h>

#include "cli.h"
#include "dash.h"
#include "session.h"
#include "sim.h"

void dash_seek_to(struct dash *d, double t)
{
    struct session *s = &d->drive;
    bool was_over = s->ended;

    if (t < sim_time(s->sim) - 1e-9) {
        if (session_restart(s) != SIM_OK) {
            dash_say(d, "cannot seek: out of memory");
            return;
        }
    }
    while (!s->ended && sim_time(s->sim) < t - 1e-9)
        session_step(s);
    session_update_quality(s);
    d->owed = 0.0;
    d->overlay = OVERLAY_NONE;
    dash_pace_notice(d);
    if (was_over && !s->ended) {
        d->paused = true;
        dash_say(d, "at %.1f s, paused: p plays on", sim_time(s->sim));
        return;
    }
    /* At the end, what the end says stands. */
    if (was_over || !s->ended)
        dash_say(d, "at %.1f s", sim_time(s->sim));
}

void dash_seek_by(struct dash *d, double seconds)
{
    dash_seek_to(d, fmax(0.0, sim_time(d->drive.sim) + seconds));
}

void dash_seek_typed(struct dash *d)
{
    double t;

    if (cli_number(d->goto_text, &t) && t >= 0.0)
        dash_seek_to(d, t);
    else
        dash_say(d, "go to: '%s' is not a time in seconds", d->goto_text);
}
