/*
 * view_trace.c - the live speed trace, as a dynamometer driver's aid shows
 * it: the schedule scrolling from the right inside the tolerance band's
 * corridor (docs/design.md §14), your speed a heavy line over it up to the present
 * moment, red where it leaves the corridor, and a ghost dashed.  The present
 * stands at seven tenths of the width so that the schedule ahead is in view.
 */
#include <math.h>

#include "dash.h"
#include "plot.h"

#define SECONDS_PER_COL 1.0
#define PRESENT_AT 0.7               /* of the plot's width */
#define MIN_AHEAD_S 22.0             /* at least this much schedule ahead */

double dash_top_kmh(struct dash *d)
{
    if (d->top_for != d->drive.schedule) {
        d->top_for = d->drive.schedule;
        d->top_kmh = plot_top_kmh(d->drive.schedule);
    }
    return d->top_kmh;
}

void view_trace(struct dash *d)
{
    const struct rect *r = &d->layout.trace;
    const struct session *s = &d->drive;
    int cols = r->w - PLOT_LABEL_COLS - 1;
    int present = (int)(cols * PRESENT_AT);

    if ((cols - present) * SECONDS_PER_COL < MIN_AHEAD_S)
        present = cols - (int)ceil(MIN_AHEAD_S / SECONDS_PER_COL);
    if (!plot_begin(&d->plot, &d->canvas, r, d->unicode,
                    sim_time(s->sim) - present * SECONDS_PER_COL, SECONDS_PER_COL,
                    dash_top_kmh(d), present))
        return;
    plot_schedule(&d->plot, s, false);
    plot_series(&d->plot, d->ghost_t, d->ghost_kmh, NULL, d->ghost_n, LAYER_GHOST, PLOT_DASHED);
    plot_series(&d->plot, s->hist_t, s->hist_kmh, NULL, s->hist_n, LAYER_ACTUAL, PLOT_HEAVY);
    plot_draw(&d->plot, d->unicode, d->ghost_n > 0);
}
