/*
 * view_trace.c - the live speed trace, as a dynamometer driver's aid shows
 * it: the schedule scrolling from the right inside the tolerance band's
 * corridor (docs/design.md §14), your speed a heavy line over it up to the present
 * moment, red where it leaves the corridor, and a ghost dashed.  The present
 * stands at seven tenths of the width so that the schedule ahead is in view.
 */
#include <math.h>

#include "frame.h"
#include "plot.h"
#include "theme.h"
#include "views.h"

#define SECONDS_PER_COL 1.0
#define PRESENT_AT 0.7               /* of the plot's width */
#define MIN_AHEAD_S 22.0             /* at least this much schedule ahead */

void view_trace(const struct dash_frame *f, struct view_trace_state *st, double top_kmh)
{
    const struct rect *r = &f->layout->trace;
    const struct session *s = f->drive;
    int cols = r->w - PLOT_LABEL_COLS - 1;
    int present = (int)(cols * PRESENT_AT);

    if ((cols - present) * SECONDS_PER_COL < MIN_AHEAD_S)
        present = cols - (int)ceil(MIN_AHEAD_S / SECONDS_PER_COL);
    if (!plot_begin(&st->plot, &st->canvas, r, f->unicode, theme_corridor(),
                    sim_time(s->sim) - present * SECONDS_PER_COL, SECONDS_PER_COL, top_kmh,
                    present))
        return;
    plot_schedule(&st->plot, s, false);
    plot_series(&st->plot, f->ghost_t, f->ghost_kmh, NULL, f->ghost_n, LAYER_GHOST, PLOT_DASHED);
    plot_series(&st->plot, s->hist_t, s->hist_kmh, NULL, s->hist_n, LAYER_ACTUAL, PLOT_HEAVY);
    plot_draw(&st->plot, f->ghost_n > 0);
}
