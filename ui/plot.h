/*
 * plot.h - a speed-against-time plot on the screen, as a dynamometer
 * driver's aid draws it: the schedule inside the tolerance band's corridor
 * (shaded where there is colour), speed series over it, the axes and the
 * legend.  The live trace (view_trace.c) and the whole drive in one picture
 * (view_overview.c) both draw with it.
 */
#ifndef EVSIM_UI_PLOT_H
#define EVSIM_UI_PLOT_H

#include <stdbool.h>
#include <stddef.h>

#include "canvas.h"
#include "layout.h"
#include "session.h"
#include "sim.h"

#define PLOT_LABEL_COLS 5            /* "100 |" */

struct plot {
    struct rect r;                   /* the legend row, the plot's rows, the time axis row */
    int cols, rows;                  /* the plot's cells */
    int pw, ph;                      /* pixels a cell */
    double t0;                       /* time at the left edge, s */
    double s_per_col;                /* seconds a column */
    double top_kmh;                  /* the speed axis's top */
    int present;                     /* the column to mark as now, or -1 */
    bool shaded;                     /* the band is a shaded corridor, not dots */
    struct canvas *canvas;
    /* Per pixel column: the band's edges, km/h and pixel rows (top the
     * smaller row; -1 where the drive has not begun). */
    double *band_lo, *band_hi;
    int *band_top, *band_bottom;
    int band_cap;
};

/* How a speed series is drawn: your speed heavy (two pixels deep in
 * Braille) and red where a flag says it left the band; a ghost dashed.  (The
 * schedule is plot_schedule's, a plain line.) */
enum plot_style { PLOT_HEAVY, PLOT_DASHED };

/* A plot in r (a legend row, then at least 3 rows, then the axis row) of
 * the time from t0 at s_per_col seconds a column, the speeds to top_kmh,
 * drawn on canvas.  False if r is too small or memory is short. */
bool plot_begin(struct plot *p, struct canvas *canvas, const struct rect *r, bool unicode,
                double t0, double s_per_col, double top_kmh, int present);
/* The plot's own arrays freed (its canvas is the caller's). */
void plot_free(struct plot *p);

/* The band and the schedule of the session across the plot.  span: each
 * pixel column's band is the widest over the time it covers (a compressed
 * plot), else the band at its middle; the schedule's line is drawn from its
 * points. */
void plot_schedule(struct plot *p, const struct session *s, bool span);

/* A speed series of n samples (times ascending); out[i] nonzero marks a
 * sample outside the band (NULL: judge it against the plot's band). */
void plot_series(struct plot *p, const double *ts, const double *kmh, const unsigned char *out,
                 size_t n, enum canvas_layer layer, enum plot_style style);

/* Onto the screen: the cells, the axes (ticks a readable distance apart,
 * the present marked) and the legend (the ghost's if ghost). */
void plot_draw(const struct plot *p, bool unicode, bool ghost);

/* The speed axis for a schedule: its top and some room, in whole ticks. */
double plot_top_kmh(const struct sim_schedule *s);

#endif
