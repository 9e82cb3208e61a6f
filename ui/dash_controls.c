/*
 * dash_controls.c - the car's controls while you drive: the pedal, one axis
 * of notches with the accelerator above off and the brake below it, and the
 * hybrid's clutch.  While a controller drives they are its, and a key says
 * so.
 */
#include <stdbool.h>

#include "dash.h"
#include "session.h"

/* Not done: the controls were not yours to move; say whose they are. */
static void say_refused(struct dash *d, bool done)
{
    if (!done)
        dash_say(d, "%s has the wheel: m takes it back", session_driver_name(&d->drive));
}

void dash_controls_pedal(struct dash *d, int notches)
{
    say_refused(d, session_pedal_move(&d->drive, notches));
}

/* A quarter of the accelerator (rounded up to whole steps), off the brake
 * first; never onto it. */
void dash_controls_quarter(struct dash *d, int way)
{
    struct session *s = &d->drive;
    int quarter = (session_pedal_notches(s) + 3) / 4, from = s->pedal, to;

    if (way > 0)
        to = from < 0 ? 0 : from + quarter;
    else
        to = from > quarter ? from - quarter : from > 0 ? 0 : from;
    say_refused(d, session_pedal_move(s, to - from));
}

void dash_controls_digit(struct dash *d, int digit)
{
    say_refused(d, session_pedal_digit(&d->drive, digit));
}

void dash_controls_brake(struct dash *d, bool full)
{
    say_refused(d, session_brake(&d->drive, full));
}

void dash_controls_clutch(struct dash *d)
{
    if (!session_clutch_toggle(&d->drive))
        dash_say(d, "this car has no hybrid engine");
    else
        dash_say(d, "clutch %s by hand (E gives it back to the engagement speed)",
                 d->drive.clutch ? "in" : "out");
}

void dash_controls_clutch_auto(struct dash *d)
{
    if (!session_clutch_auto(&d->drive))
        dash_say(d, "this car has no hybrid engine");
    else
        dash_say(d, "the clutch engages at %.0f km/h again", d->drive.deck->hybrid.engage_kmh);
}
