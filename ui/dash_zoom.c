/*
 * dash_zoom.c - the whole drive's picture zoomed and panned, a long drive
 * being a forest of spikes squeezed to the screen: + halves the time it
 * shows (about a replay's place while it is in view, else about the
 * middle), - doubles it, back to the whole drive; Left and Right move it
 * a quarter of itself; Home shows the whole drive again.
 */
#include <math.h>

#include "dash.h"
#include "session.h"
#include "sim.h"

#define ZOOM_MIN_S 20.0              /* the least the picture shows, s */

void dash_zoom_window(const struct dash *d, double *from_s, double *span_s)
{
    double all = dash_whole_span(d);

    if (!(d->zoom.span_s > 0.0) || d->zoom.span_s >= all) {
        *from_s = 0.0;
        *span_s = all;
        return;
    }
    *span_s = d->zoom.span_s;
    *from_s = fmax(0.0, fmin(d->zoom.from_s, all - *span_s));
}

/* The window from `from` of `span` seconds, kept within the drive. */
static void show(struct dash *d, double from, double span)
{
    double all = dash_whole_span(d);

    if (span >= all - 1e-9) {
        dash_zoom_all(d);
        return;
    }
    d->zoom.span_s = span;
    d->zoom.from_s = fmax(0.0, fmin(from, all - span));
    dash_say(d, "%.0f to %.0f s of %.0f: +/- zoom, Left/Right pan, Home all", d->zoom.from_s,
             d->zoom.from_s + span, all);
}

void dash_zoom_by(struct dash *d, int way)
{
    double from, span, mid, now = sim_time(d->drive.sim), next;

    dash_zoom_window(d, &from, &span);
    /* About the replay's place when the picture marks it in view. */
    mid = d->opts->play != NULL && !d->drive.ended && now >= from && now <= from + span
              ? now
              : from + 0.5 * span;
    next = way > 0 ? fmax(ZOOM_MIN_S, 0.5 * span) : 2.0 * span;
    if (way > 0 && span <= ZOOM_MIN_S + 1e-9) {
        dash_say(d, "as close as it goes: %.0f s across", span);
        return;
    }
    show(d, mid - 0.5 * next, next);
}

void dash_zoom_pan(struct dash *d, int way)
{
    double from, span;

    dash_zoom_window(d, &from, &span);
    if (span >= dash_whole_span(d) - 1e-9) {
        dash_say(d, "the whole drive is shown: + zooms in, then Left/Right pan");
        return;
    }
    show(d, from + way * 0.25 * span, span);
}

void dash_zoom_all(struct dash *d)
{
    d->zoom.from_s = 0.0;
    d->zoom.span_s = 0.0;
    dash_say(d, "the whole drive: + zooms in");
}
