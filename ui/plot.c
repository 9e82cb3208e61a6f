/*
 * plot.c - a speed-against-time plot laid out and drawn on its canvas
 * (plot.h): the speed axis's scale, the band and the schedule, the speed
 * series, and what each cell shows.  No curses: plot_draw.c puts it on the
 * screen.
 */
#include <math.h>
#include <stdlib.h>

#include "plot.h"

#define SPEED_TICK_KMH 20.0
#define GHOST_DASH_PX 2              /* the ghost's dashes and gaps, pixels along it */
#define SPAN_STEP_S 0.25             /* a compressed column's schedule, sampled this often */
#define HEAVY_PX 1                   /* your speed: this many pixels either side of its own */
#define BLOCK_EIGHTHS 0x2580         /* U+2581 is the lower eighth block, U+2587 seven */

static bool room_for(double **a, double **b, int *cap, int n)
{
    double *x, *y;

    if (n <= *cap)
        return true;
    x = realloc(*a, (size_t)n * sizeof *x);
    if (x == NULL)
        return false;
    *a = x;
    y = realloc(*b, (size_t)n * sizeof *y);
    if (y == NULL)
        return false;
    *b = y;
    *cap = n;
    return true;
}

void plot_free(struct plot *p)
{
    free(p->band_lo);
    free(p->band_hi);
    free(p->cell_lo);
    free(p->cell_hi);
    p->band_lo = p->band_hi = p->cell_lo = p->cell_hi = NULL;
    p->band_cap = p->cell_cap = 0;
}

double plot_top_kmh(const struct sim_schedule *s)
{
    double top = 0.0;

    for (size_t i = 0; i < sim_schedule_count(s); i++)
        top = fmax(top, sim_schedule_point_kmh(s, i));
    return fmax(2.0, ceil((top + 5.0) / SPEED_TICK_KMH)) * SPEED_TICK_KMH;
}

/* The speed axis: labels a whole number of rows apart (at least two, so
 * that they read), every one the same, from 0 on the bottom row to at least
 * top_kmh; wider apart in speed on a short plot.  A label marks its row's
 * bottom pixel. */
static void scale(struct plot *p, double top_kmh)
{
    static const double steps[] = { SPEED_TICK_KMH, 40.0, 50.0, 100.0, 200.0 };
    int n = (int)(sizeof steps / sizeof steps[0]), ticks = 1, per = 1;

    for (int i = 0; i < n; i++) {
        p->tick_kmh = steps[i];
        ticks = (int)ceil(top_kmh / steps[i] - 1e-9);
        per = (p->rows - 1) / (ticks > 0 ? ticks : 1);
        if (per >= 2)
            break;
    }
    p->tick_rows = per > 0 ? per : 1;
    p->kmh_per_px = p->tick_kmh / (p->tick_rows * p->ph);
    p->top_kmh = (p->rows * p->ph - 1) * p->kmh_per_px;
}

bool plot_begin(struct plot *p, struct canvas *canvas, const struct rect *r, bool unicode,
                bool shaded, double t0, double s_per_col, double top_kmh, int present)
{
    enum canvas_mode mode = unicode ? CANVAS_BRAILLE : CANVAS_ASCII;

    p->r = *r;
    p->cols = r->w - PLOT_LABEL_COLS - 1;
    p->rows = r->h - 2;
    if (p->cols < 10 || p->rows < 3)
        return false;
    if (canvas->px == NULL || canvas->cols != p->cols || canvas->rows != p->rows
        || canvas->mode != mode) {
        canvas_free(canvas);
        if (!canvas_init(canvas, mode, p->cols, p->rows))
            return false;
    }
    if (!room_for(&p->band_lo, &p->band_hi, &p->band_cap, canvas->width)
        || !room_for(&p->cell_lo, &p->cell_hi, &p->cell_cap, p->cols))
        return false;
    canvas_clear(canvas);
    p->canvas = canvas;
    p->unicode = unicode;
    p->shaded = shaded;
    p->pw = canvas_px_per_col(mode);
    p->ph = canvas_px_per_row(mode);
    p->t0 = t0;
    p->s_per_col = s_per_col;
    p->present = present;
    scale(p, top_kmh);
    return true;
}

static int px_of_t(const struct plot *p, double t)
{
    return (int)floor((t - p->t0) / p->s_per_col * p->pw);
}

int plot_px_of_kmh(const struct plot *p, double kmh)
{
    int h = p->rows * p->ph;
    int y = h - 1 - (int)lround(fmax(kmh, 0.0) / p->kmh_per_px);

    return y < 0 ? 0 : y;
}

/* A pixel row's middle is its speed: pixel y spans rows [y, y + 1) / ph. */
double plot_row_of_kmh(const struct plot *p, double kmh)
{
    return ((double)p->rows * p->ph - 0.5 - fmax(kmh, 0.0) / p->kmh_per_px) / p->ph;
}

/* A pixel column's time span, s. */
static void column_span(const struct plot *p, int x, double *from, double *to)
{
    *from = p->t0 + (double)x / p->pw * p->s_per_col;
    *to = p->t0 + (double)(x + 1) / p->pw * p->s_per_col;
}

/* The schedule's lowest and highest over [from, to], and the band over it. */
static void span_band(const struct session *s, double from, double to, double *smin,
                      double *smax, double *lo, double *hi)
{
    double bmin = HUGE_VAL, bmax = -HUGE_VAL;

    *smin = HUGE_VAL;
    *smax = -HUGE_VAL;
    for (double t = from - SIM_TOLERANCE_WINDOW_S; t <= to + SIM_TOLERANCE_WINDOW_S + 1e-9;
         t += SPAN_STEP_S) {
        double v = session_schedule_kmh(s, fmax(t, 0.0));

        bmin = fmin(bmin, v);
        bmax = fmax(bmax, v);
        if (t >= from - 1e-9 && t <= to + 1e-9) {
            *smin = fmin(*smin, v);
            *smax = fmax(*smax, v);
        }
    }
    if (!isfinite(*smin))
        *smin = *smax = session_schedule_kmh(s, fmax(from, 0.0));
    *lo = fmax(bmin - SIM_TOLERANCE_KMH, 0.0);
    *hi = bmax + SIM_TOLERANCE_KMH;
}

/* Each cell column's band, for its shade: the widest of its pixel
 * columns' in a compressed plot, else the band at the cell's middle. */
static void cell_bands(struct plot *p, const struct session *s, bool span)
{
    for (int col = 0; col < p->cols; col++) {
        double t = p->t0 + (col + 0.5) * p->s_per_col;

        p->cell_lo[col] = HUGE_VAL;
        p->cell_hi[col] = -HUGE_VAL;
        if (t < 0.0)
            continue;
        if (!span) {
            session_band(s, t, &p->cell_lo[col], &p->cell_hi[col]);
            continue;
        }
        for (int x = col * p->pw; x < (col + 1) * p->pw; x++) {
            if (isinf(p->band_lo[x]))
                continue;
            p->cell_lo[col] = fmin(p->cell_lo[col], p->band_lo[x]);
            p->cell_hi[col] = fmax(p->cell_hi[col], p->band_hi[x]);
        }
    }
}

/* The band's edges are drawn as lines of the canvas whatever the look:
 * without a shade they are the band; with one they show, to the pixel, in
 * the cells a line crosses them in (plot_cell_at). */
void plot_schedule(struct plot *p, const struct session *s, bool span)
{
    struct canvas *c = p->canvas;
    int prev_s = -1, prev_lo = -1, prev_hi = -1;

    for (int x = 0; x < c->width; x++) {
        double from, to, smin, smax, t;
        int ys, ys2, ylo, yhi;

        column_span(p, x, &from, &to);
        t = 0.5 * (from + to);
        if (t < 0.0) {
            p->band_lo[x] = -HUGE_VAL;
            p->band_hi[x] = HUGE_VAL;
            continue;
        }
        if (span) {
            span_band(s, from, to, &smin, &smax, &p->band_lo[x], &p->band_hi[x]);
        } else {
            session_band(s, t, &p->band_lo[x], &p->band_hi[x]);
            smin = smax = session_schedule_kmh(s, t);
        }
        ys = plot_px_of_kmh(p, smin);
        ys2 = plot_px_of_kmh(p, smax);
        ylo = plot_px_of_kmh(p, p->band_lo[x]);
        yhi = plot_px_of_kmh(p, p->band_hi[x]);
        canvas_line(c, prev_lo >= 0 ? x - 1 : x, prev_lo >= 0 ? prev_lo : ylo, x, ylo, LAYER_BAND);
        canvas_line(c, prev_hi >= 0 ? x - 1 : x, prev_hi >= 0 ? prev_hi : yhi, x, yhi, LAYER_BAND);
        canvas_line(c, prev_s >= 0 ? x - 1 : x, prev_s >= 0 ? prev_s : ys, x, ys, LAYER_SCHEDULE);
        if (ys2 != ys)
            canvas_line(c, x, ys, x, ys2, LAYER_SCHEDULE);
        prev_s = ys;
        prev_lo = ylo;
        prev_hi = yhi;
    }
    cell_bands(p, s, span);
}

/* The first of n sample times at or after t. */
static size_t first_at(const double *ts, size_t n, double t)
{
    size_t lo = 0, hi = n;

    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;

        if (ts[mid] < t)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

/* One step of a series from (x0, y0) to (x1, y1): a plain line, a heavy
 * one (the pixels either side drawn too, so that it is three deep), or a
 * dash of a dashed one. */
static void series_step(struct plot *p, int x0, int y0, int x1, int y1, enum canvas_layer l,
                        enum plot_style style, int *phase)
{
    int heavy = style == PLOT_HEAVY && p->ph > 1 ? HEAVY_PX : 0;

    if (style == PLOT_DASHED) {
        canvas_dashed(p->canvas, x0, y0, x1, y1, GHOST_DASH_PX, phase, l);
        return;
    }
    for (int dy = -heavy; dy <= heavy; dy++)
        canvas_line(p->canvas, x0, y0 + dy, x1, y1 + dy, l);
}

/* From the sample before the left edge, so that the line enters the plot,
 * to the first past its right. */
void plot_series(struct plot *p, const double *ts, const double *kmh, const unsigned char *out,
                 size_t n, enum canvas_layer layer, enum plot_style style)
{
    struct canvas *c = p->canvas;
    size_t i = first_at(ts, n, p->t0);
    double t_end = p->t0 + (double)p->cols * p->s_per_col;
    int px = 0, py = 0, phase = 0;
    bool first = true;

    for (i = i > 0 ? i - 1 : 0; i < n; i++) {
        int x = px_of_t(p, ts[i]), y = plot_px_of_kmh(p, kmh[i]);
        int bx = x < 0 ? 0 : x >= c->width ? c->width - 1 : x;
        enum canvas_layer l = layer;
        bool outside = out != NULL ? out[i] != 0
                                   : kmh[i] > p->band_hi[bx] + 1e-9
                                         || kmh[i] < p->band_lo[bx] - 1e-9;

        if (style == PLOT_HEAVY && outside)
            l = LAYER_ACTUAL_OUT;
        series_step(p, first ? x : px, first ? y : py, x, y, l, style, &phase);
        first = false;
        px = x;
        py = y;
        if (ts[i] > t_end)
            break;
    }
}

/* How much of a cell row the band covers in a cell column, and whether its
 * upper and lower edges fall inside the row. */
static double coverage(const struct plot *p, int col, int row, bool *upper_in, bool *lower_in)
{
    double top, bottom;

    *upper_in = *lower_in = false;
    if (p->cell_lo[col] > p->cell_hi[col])
        return 0.0;
    top = plot_row_of_kmh(p, p->cell_hi[col]);
    bottom = plot_row_of_kmh(p, p->cell_lo[col]);
    *upper_in = top > row && top < row + 1;
    *lower_in = bottom > row && bottom < row + 1;
    return fmax(0.0, fmin(bottom, row + 1.0) - fmax(top, (double)row));
}

/* A cell with nothing but the band in it: its shade to the nearest eighth
 * where one edge crosses it (the band below the upper edge, above the
 * lower), else whole or none. */
static void shade_alone(const struct plot *p, int col, int row, struct plot_cell *out)
{
    bool upper_in, lower_in;
    double cover = coverage(p, col, row, &upper_in, &lower_in);
    int k = (int)lround(cover * 8.0);

    out->shade = cover >= 0.5 ? PLOT_SHADE_FULL : PLOT_SHADE_NONE;
    if (!p->unicode || upper_in == lower_in || k <= 0 || k >= 8) {
        if (k >= 8)
            out->shade = PLOT_SHADE_FULL;
        else if (k <= 0)
            out->shade = PLOT_SHADE_NONE;
        return;
    }
    out->shade = upper_in ? PLOT_SHADE_LOWER : PLOT_SHADE_UPPER;
    out->eighths = k;
    out->ch = (wchar_t)(BLOCK_EIGHTHS + (upper_in ? k : 8 - k));
    out->layer = LAYER_BAND;
}

void plot_cell_at(const struct plot *p, int col, int row, struct plot_cell *out)
{
    enum canvas_layer top;
    bool upper_in, lower_in;

    out->ch = canvas_cell_top(p->canvas, col, row, &top);
    out->layer = top;
    out->shade = PLOT_SHADE_NONE;
    out->eighths = 0;
    if (!p->shaded)
        return;
    if (top > LAYER_BAND) {
        /* A line: its glyph, and the band's edge dots beneath it. */
        out->ch = canvas_cell_over(p->canvas, col, row, LAYER_BAND, &top);
        out->shade = coverage(p, col, row, &upper_in, &lower_in) >= 0.5 ? PLOT_SHADE_FULL
                                                                          : PLOT_SHADE_NONE;
        return;
    }
    out->ch = L' ';
    out->layer = LAYER_NONE;
    shade_alone(p, col, row, out);
}
