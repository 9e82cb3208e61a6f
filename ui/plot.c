/*
 * plot.c - a speed-against-time plot (plot.h).  Cells are drawn with their
 * colour pair given apart from their attributes, as setcchar takes it.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot.h"
#include "theme.h"
#include "widgets.h"

#define SPEED_TICK_KMH 20.0
#define GHOST_DASH_PX 2              /* the ghost's dashes and gaps, pixels along it */
#define SPAN_STEP_S 0.25             /* a compressed column's schedule, sampled this often */

static bool band_room(struct plot *p, int w)
{
    double *lo, *hi;
    int *top, *bottom;

    if (w <= p->band_cap)
        return true;
    lo = realloc(p->band_lo, (size_t)w * sizeof *lo);
    if (lo == NULL)
        return false;
    p->band_lo = lo;
    hi = realloc(p->band_hi, (size_t)w * sizeof *hi);
    if (hi == NULL)
        return false;
    p->band_hi = hi;
    top = realloc(p->band_top, (size_t)w * sizeof *top);
    if (top == NULL)
        return false;
    p->band_top = top;
    bottom = realloc(p->band_bottom, (size_t)w * sizeof *bottom);
    if (bottom == NULL)
        return false;
    p->band_bottom = bottom;
    p->band_cap = w;
    return true;
}

void plot_free(struct plot *p)
{
    free(p->band_lo);
    free(p->band_hi);
    free(p->band_top);
    free(p->band_bottom);
    p->band_lo = p->band_hi = NULL;
    p->band_top = p->band_bottom = NULL;
    p->band_cap = 0;
}

double plot_top_kmh(const struct sim_schedule *s)
{
    double top = 0.0;

    for (size_t i = 0; i < sim_schedule_count(s); i++)
        top = fmax(top, sim_schedule_point_kmh(s, i));
    return fmax(2.0, ceil((top + 5.0) / SPEED_TICK_KMH)) * SPEED_TICK_KMH;
}

bool plot_begin(struct plot *p, struct canvas *canvas, const struct rect *r, bool unicode,
                double t0, double s_per_col, double top_kmh, int present)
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
    if (!band_room(p, canvas->width))
        return false;
    canvas_clear(canvas);
    p->canvas = canvas;
    p->pw = canvas_px_per_col(mode);
    p->ph = canvas_px_per_row(mode);
    p->t0 = t0;
    p->s_per_col = s_per_col;
    p->top_kmh = top_kmh;
    p->present = present;
    p->shaded = theme_corridor();
    return true;
}

static int px_of_t(const struct plot *p, double t)
{
    return (int)floor((t - p->t0) / p->s_per_col * p->pw);
}

static int px_of_v(const struct plot *p, double v)
{
    int h = p->rows * p->ph;
    int y = h - 1 - (int)lround(fmax(v, 0.0) / p->top_kmh * (h - 1));

    return y < 0 ? 0 : y;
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
            p->band_top[x] = p->band_bottom[x] = -1;
            continue;
        }
        if (span) {
            span_band(s, from, to, &smin, &smax, &p->band_lo[x], &p->band_hi[x]);
        } else {
            session_band(s, t, &p->band_lo[x], &p->band_hi[x]);
            smin = smax = session_schedule_kmh(s, t);
        }
        ys = px_of_v(p, smin);
        ys2 = px_of_v(p, smax);
        ylo = px_of_v(p, p->band_lo[x]);
        yhi = px_of_v(p, p->band_hi[x]);
        p->band_top[x] = yhi;
        p->band_bottom[x] = ylo;
        if (!p->shaded) {
            canvas_line(c, prev_lo >= 0 ? x - 1 : x, prev_lo >= 0 ? prev_lo : ylo, x, ylo,
                        LAYER_BAND);
            canvas_line(c, prev_hi >= 0 ? x - 1 : x, prev_hi >= 0 ? prev_hi : yhi, x, yhi,
                        LAYER_BAND);
        }
        canvas_line(c, prev_s >= 0 ? x - 1 : x, prev_s >= 0 ? prev_s : ys, x, ys, LAYER_SCHEDULE);
        if (ys2 != ys)
            canvas_line(c, x, ys, x, ys2, LAYER_SCHEDULE);
        prev_s = ys;
        prev_lo = ylo;
        prev_hi = yhi;
    }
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

/* From the sample before the left edge, so that the line enters the plot,
 * to the first past its right. */
void plot_series(struct plot *p, const double *ts, const double *kmh, const unsigned char *out,
                 size_t n, enum canvas_layer layer, enum plot_style style)
{
    struct canvas *c = p->canvas;
    size_t i = first_at(ts, n, p->t0);
    double t_end = p->t0 + (double)p->cols * p->s_per_col;
    int px = 0, py = 0, phase = 0;
    bool first = true, heavy = style == PLOT_HEAVY && p->ph > 1;

    for (i = i > 0 ? i - 1 : 0; i < n; i++) {
        int x = px_of_t(p, ts[i]), y = px_of_v(p, kmh[i]);
        int bx = x < 0 ? 0 : x >= c->width ? c->width - 1 : x;
        enum canvas_layer l = layer;
        bool outside = out != NULL ? out[i] != 0
                                   : kmh[i] > p->band_hi[bx] + 1e-9
                                         || kmh[i] < p->band_lo[bx] - 1e-9;

        if (style == PLOT_HEAVY && outside)
            l = LAYER_ACTUAL_OUT;
        if (style == PLOT_DASHED) {
            canvas_dashed(c, first ? x : px, first ? y : py, x, y, GHOST_DASH_PX, &phase, l);
        } else {
            canvas_line(c, first ? x : px, first ? y : py, x, y, l);
            if (heavy)
                canvas_line(c, first ? x : px, (first ? y : py) - 1, x, y - 1, l);
        }
        first = false;
        px = x;
        py = y;
        if (ts[i] > t_end)
            break;
    }
}

/* Is a cell inside the band's corridor: at least half of its height within
 * the band at its middle pixel column. */
static bool in_corridor(const struct plot *p, int col, int row)
{
    int x = col * p->pw + p->pw / 2, top = row * p->ph, bottom = top + p->ph - 1;
    int from, to;

    if (p->band_top[x] < 0)
        return false;
    from = top > p->band_top[x] ? top : p->band_top[x];
    to = bottom < p->band_bottom[x] ? bottom : p->band_bottom[x];
    return 2 * (to - from + 1) >= p->ph;
}

static void put_cell(int y, int x, wchar_t ch, attr_t attr, short pair)
{
    cchar_t cc;
    wchar_t s[2] = { ch, L'\0' };

    setcchar(&cc, s, attr, pair, NULL);
    mvadd_wch(y, x, &cc);
}

/* Ticks at least 8 columns apart, in round seconds. */
static double tick_s(const struct plot *p)
{
    static const double ticks[] = { 10, 20, 30, 60, 120, 300, 600, 1200, 1800, 3600 };
    double want = (p->cols >= 100 ? 10.0 : 20.0) * fmax(p->s_per_col, 1e-9);

    if (p->s_per_col <= 1.0 + 1e-9)
        return p->cols >= 100 ? 10.0 : 20.0;
    for (size_t i = 0; i < sizeof ticks / sizeof ticks[0]; i++)
        if (ticks[i] >= want)
            return ticks[i];
    return 3600.0 * ceil(want / 3600.0);
}

static void draw_axes(const struct plot *p, bool unicode)
{
    attr_t label = theme_attr(STYLE_LABEL);
    int base = p->r.y + 1, bottom = p->r.y + 1 + p->rows, x0 = p->r.x;
    double tick = tick_s(p);

    attrset(label);
    for (int row = 0; row < p->rows; row++)
        mvaddstr(base + row, x0 + PLOT_LABEL_COLS - 1, unicode ? "\u2502" : "|");
    for (double v = 0.0; v <= p->top_kmh + 1e-9; v += SPEED_TICK_KMH) {
        int row = px_of_v(p, v) / p->ph;

        mvprintw(base + row, x0, "%3.0f", v);
        mvaddstr(base + row, x0 + PLOT_LABEL_COLS - 1, unicode ? "\u2524" : "+");
    }
    /* Seconds along the bottom, and the present moment. */
    widget_blank(bottom, x0, p->r.w);
    mvaddstr(bottom, x0 + PLOT_LABEL_COLS - 1, unicode ? "\u2514" : "+");
    for (double t = ceil(fmax(p->t0, 0.0) / tick) * tick;; t += tick) {
        int col = (int)floor((t - p->t0) / p->s_per_col);
        char num[16];
        int len = snprintf(num, sizeof num, "%.0f", t);

        if (col + len / 2 >= p->cols - 2)
            break;
        if (col - len / 2 >= 0 && (p->present < 0 || abs(col - p->present) > len / 2 + 1))
            mvaddstr(bottom, x0 + PLOT_LABEL_COLS + col - len / 2, num);
    }
    mvaddstr(bottom, x0 + PLOT_LABEL_COLS + p->cols - 1, "s");
    if (p->present >= 0) {
        attrset(theme_attr(STYLE_VALUE));
        mvaddstr(bottom, x0 + PLOT_LABEL_COLS + p->present, unicode ? "\u25b2" : "^");
    }
    attrset(A_NORMAL);
}

static void draw_legend(const struct plot *p, bool unicode, bool ghost)
{
    static const struct {
        enum canvas_layer layer;
        const char *uni, *ascii, *what;
    } keys[] = {
        { LAYER_GHOST, "\u2504\u2504", "++", "ghost" },
        { LAYER_SCHEDULE, "\u2500\u2500", "--", "schedule" },
        { LAYER_BAND, "\u00b7\u00b7", "..", "band +-3.2 km/h" },
        { LAYER_ACTUAL, "\u2501\u2501", "##", "speed" },
        { LAYER_ACTUAL_OUT, "\u2501\u2501", "@@", "outside the band" },
    };
    int x = p->r.x + p->r.w, y = p->r.y;

    widget_blank(y, p->r.x, p->r.w);
    attrset(theme_attr(STYLE_LABEL));
    mvaddstr(y, p->r.x, "km/h");
    for (int i = (int)(sizeof keys / sizeof keys[0]) - 1; i >= (ghost ? 0 : 1); i--) {
        bool band = keys[i].layer == LAYER_BAND;

        x -= 4 + (int)strlen(keys[i].what) + 1;
        /* The band is its shade where it is shaded, its dots where not. */
        attrset(theme_layer_attr(band && p->shaded ? LAYER_NONE : keys[i].layer,
                                 band && p->shaded));
        mvaddstr(y, x, band && p->shaded ? "  " : unicode ? keys[i].uni : keys[i].ascii);
        attrset(theme_attr(STYLE_LABEL));
        mvaddstr(y, x + 3, keys[i].what);
    }
    attrset(A_NORMAL);
}

void plot_draw(const struct plot *p, bool unicode, bool ghost)
{
    for (int row = 0; row < p->rows; row++) {
        for (int col = 0; col < p->cols; col++) {
            enum canvas_layer layer;
            wchar_t ch = canvas_cell_top(p->canvas, col, row, &layer);
            attr_t attr;
            short pair;

            theme_layer(layer, p->shaded && in_corridor(p, col, row), &attr, &pair);
            put_cell(p->r.y + 1 + row, p->r.x + PLOT_LABEL_COLS + col, ch, attr, pair);
        }
    }
    draw_legend(p, unicode, ghost);
    draw_axes(p, unicode);
}
