/*
 * dash_pace.c - the drive's pace: the simulation run for the wall time that
 * has passed at the chosen rate (at the fastest, for a fixed share of each
 * frame), paused, or stepped by hand; and what any run of increments
 * brings, noticed once it is over.
 */
#include <math.h>
#include <time.h>

#include "dash.h"
#include "rate.h"
#include "session.h"
#include "sim.h"
#include "status.h"

/* The wall time a frame can owe: a process stopped a while does not race. */
#define MAX_CATCHUP_S 0.25
#define FAST_SHARE_S 0.03            /* simulation per frame at the fastest rate, */
#define FAST_SIM_S 40.0              /* and no more than this much simulated time (1000x): the
                                        trace is still seen to go by */

double dash_pace_clock(void)
{
    struct timespec ts;

    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

bool dash_pace_held(const struct dash *d)
{
    return d->paused || d->drive.ended || d->overlay != OVERLAY_NONE || d->layout.too_small;
}

void dash_pace_notice(struct dash *d)
{
    /* A controller of yours failed: the wheel came back to you, the
     * accelerator off; the drive waits under its message. */
    dash_wheel_fault(d, false);
    if (d->drive.ended && d->overlay == OVERLAY_NONE) {
        d->overlay = OVERLAY_END;
        dash_keep_drive(d, dash_save_current(d) ? d->saved_path : NULL);
        dash_whole_verify(d);
    }
}

/* Does the drive go on: not over, and no controller of yours has just
 * failed (the drive stops where it did, for its message)? */
static bool goes_on(const struct session *s)
{
    return !s->ended && s->fault.kind == SIM_FAULT_NONE;
}

/* As fast as it goes: increments for the frame's share, but no further
 * than FAST_SIM_S of drive time a frame. */
static void run_flat_out(struct dash *d)
{
    struct session *s = &d->drive;
    double until = dash_pace_clock() + FAST_SHARE_S, sim_until = sim_time(s->sim) + FAST_SIM_S;

    do {
        for (int i = 0; i < 16 && goes_on(s); i++)
            session_step(s);
    } while (goes_on(s) && dash_pace_clock() < until && sim_time(s->sim) < sim_until);
    d->owed = 0.0;
}

/* At a rate: the increments the wall time owes.  The simulation gets its
 * share of the frame at any rate; what it cannot do in it is dropped, and
 * the title says it lags. */
static void run_at_rate(struct dash *d, double wall, double rate)
{
    struct session *s = &d->drive;
    double until = dash_pace_clock() + FAST_SHARE_S;
    int n = 0;

    d->owed += fmin(wall, MAX_CATCHUP_S) * rate;
    d->lagging = false;
    while (d->owed >= s->dt - 1e-9 && goes_on(s)) {
        session_step(s);
        d->owed -= s->dt;
        if (++n % 16 == 0 && dash_pace_clock() >= until) {
            d->lagging = d->owed >= s->dt;
            d->owed = 0.0;
            break;
        }
    }
    if (!goes_on(s))
        d->owed = 0.0;
}

void dash_pace_advance(struct dash *d, double wall)
{
    double rate = rate_factor(d->rate);

    if (isinf(rate))
        run_flat_out(d);
    else
        run_at_rate(d, wall, rate);
    dash_pace_notice(d);
}

void dash_pace_pause(struct dash *d)
{
    d->paused = !d->paused;
    dash_say(d, d->paused ? "paused: p resumes, . steps an increment, > a second" : "running");
}

void dash_pace_change(struct dash *d, int by)
{
    d->rate += by;
    d->rate = d->rate < 0 ? 0 : d->rate > RATE_MAX ? RATE_MAX : d->rate;
    dash_say(d, "rate %s", rate_label(d->rate, d->unicode));
}

void dash_pace_step(struct dash *d, int increments)
{
    if (!d->paused) {
        dash_say(d, "pause first (p), then . steps an increment and > a second");
        return;
    }
    for (int i = 0; i < increments && goes_on(&d->drive); i++)
        session_step(&d->drive);
    session_update_quality(&d->drive);
    dash_pace_notice(d);
}
