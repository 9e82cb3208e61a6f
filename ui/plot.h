/*
 * plot.h - a speed-against-time plot on the screen, as a dynamometer
 * driver's aid draws it: the schedule inside the tolerance band's corridor
 * (shaded where there is colour, its edges to an eighth of a cell), speed
 * series over it, the axes and the legend.  The live trace (view_trace.c)
 * and the whole drive in one picture (view_overview.c) both draw with it.
 * plot.c lays the plot out and draws it on its canvas, no curses, so that
 * each cell can be asked what it shows; plot_draw.c puts it on the screen.
 */
#ifndef EVSIM_UI_PLOT_H
#define EVSIM_UI_PLOT_H

#include <stdbool.h>
#include <stddef.h>
#include <wchar.h>

#include "canvas.h"
#include "layout.h"
#include "session.h"
#include "sim.h"

#define PLOT_LABEL_COLS 5            /* "100 |" */

struct plot {
    struct rect r;                   /* the legend row, the plot's rows, the time axis row */
    int cols, rows;                  /* the plot's cells */
    int pw, ph;                      /* pixels a cell */
    bool unicode;                    /* Braille and block cells, not ASCII */
    bool shaded;                     /* the band is a shaded corridor, not dots */
    double t0;                       /* time at the left edge, s */
    double s_per_col;                /* seconds a column */
    double kmh_per_px;               /* the speed a pixel row stands for */
    double tick_kmh;                 /* the speed axis's labels this far apart, */
    int tick_rows;                   /* this many rows apart */
    double top_kmh;                  /* the speed at the top pixel row */
    int present;                     /* the column to mark as now, or -1 */
    struct canvas *canvas;
    /* Per pixel column, the band's edges (km/h; -inf and +inf where the
     * drive has not begun), which a series is judged against; per cell
     * column, the band its shade is drawn to (lo > hi where none). */
    double *band_lo, *band_hi;
    double *cell_lo, *cell_hi;
    int band_cap, cell_cap;
};

/* How a speed series is drawn: your speed heavy (three pixels deep in
 * Braille, the schedule's one) and red where a flag says it left the band;
 * a ghost dashed.  (The schedule is plot_schedule's, a plain line.) */
enum plot_style { PLOT_HEAVY, PLOT_DASHED };

/* A plot in r (a legend row, then at least 3 rows, then the axis row) of
 * the time from t0 at s_per_col seconds a column, the speeds to at least
 * top_kmh in labels an even number of rows apart, drawn on canvas; the
 * band shaded or its edges dotted.  False if r is too small or memory is
 * short. */
bool plot_begin(struct plot *p, struct canvas *canvas, const struct rect *r, bool unicode,
                bool shaded, double t0, double s_per_col, double top_kmh, int present);
/* The plot's own arrays freed (its canvas is the caller's). */
void plot_free(struct plot *p);

/* The band and the schedule of the session across the plot.  span: each
 * column's band is the widest over the time it covers (a compressed plot),
 * else the band at its middle; the schedule's line is drawn from its
 * points. */
void plot_schedule(struct plot *p, const struct session *s, bool span);

/* A speed series of n samples (times ascending); out[i] nonzero marks a
 * sample outside the band (NULL: judge it against the plot's band). */
void plot_series(struct plot *p, const double *ts, const double *kmh, const unsigned char *out,
                 size_t n, enum canvas_layer layer, enum plot_style style);

/* How a cell of the plot shows the band under what is drawn in it: not
 * at all, wholly, or (an edge in a cell with nothing else in it) its lower
 * or upper `eighths` of the cell. */
enum plot_shade { PLOT_SHADE_NONE, PLOT_SHADE_FULL, PLOT_SHADE_LOWER, PLOT_SHADE_UPPER };

struct plot_cell {
    wchar_t ch;                      /* Braille, ASCII or ' ' */
    enum canvas_layer layer;         /* the highest drawn in it */
    enum plot_shade shade;
    int eighths;                     /* PLOT_SHADE_LOWER, _UPPER: 1-7 */
};

/* A cell of the plot: a line's glyph (with the band's edge dots where one
 * crosses it, so that the edge is seen to the pixel), or the band's shade
 * to an eighth of the cell. */
void plot_cell_at(const struct plot *p, int col, int row, struct plot_cell *out);

/* A speed's place: its pixel row, and its continuous row (0 the top of the
 * plot; a cell's rows are [row, row + 1)). */
int plot_px_of_kmh(const struct plot *p, double kmh);
double plot_row_of_kmh(const struct plot *p, double kmh);

/* Onto the screen (plot_draw.c): the cells, the axes (ticks a readable
 * distance apart, the present marked) and the legend (the ghost's if
 * ghost). */
void plot_draw(const struct plot *p, bool ghost);

/* The speed axis for a schedule: its top and some room, in whole ticks. */
double plot_top_kmh(const struct sim_schedule *s);

#endif
