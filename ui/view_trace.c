/*
 * view_trace.c - the speed trace, as a dynamometer driver's aid shows it: the
 * schedule scrolling from the right with the tolerance band (SPEC §14)
 * around it, the car's speed drawn over it up to the present moment, which
 * stands at seven tenths of the width so that the schedule ahead is in view.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "dash.h"
#include "theme.h"

#define LABEL_COLS 5                 /* "100 |" */
#define SECONDS_PER_COL 1.0
#define PRESENT_AT 0.7               /* of the plot's width */
#define MIN_AHEAD_S 22.0             /* at least this much schedule ahead */
#define SPEED_TICK_KMH 20.0

/* Per pixel column: the band's edges there. */
static double *band_lo, *band_hi;
static int band_cap;

static bool band_room(int w)
{
    double *lo, *hi;

    if (w <= band_cap)
        return true;
    lo = realloc(band_lo, (size_t)w * sizeof *lo);
    if (lo == NULL)
        return false;
    band_lo = lo;
    hi = realloc(band_hi, (size_t)w * sizeof *hi);
    if (hi == NULL)
        return false;
    band_hi = hi;
    band_cap = w;
    return true;
}

/* The speed axis: the schedule's top and some room, in whole ticks; found
 * once for each schedule the dashboard drives. */
static double speed_top(struct dash *d)
{
    const struct sim_schedule *sc = d->drive.schedule;
    double top = 0.0;

    if (d->top_for == sc)
        return d->top_kmh;
    for (size_t i = 0; i < sim_schedule_count(sc); i++)
        top = fmax(top, sim_schedule_point_kmh(sc, i));
    d->top_for = sc;
    d->top_kmh = fmax(2.0, ceil((top + 5.0) / SPEED_TICK_KMH)) * SPEED_TICK_KMH;
    return d->top_kmh;
}

struct plot {
    int cols, rows;                  /* cells */
    int pw, ph;                      /* pixels per cell */
    int present;                     /* the column of the present moment */
    double t0;                       /* time at the left edge */
    double top_kmh;
};

static int px_of_t(const struct plot *p, double t)
{
    return (int)floor((t - p->t0) / SECONDS_PER_COL * p->pw);
}

static int px_of_v(const struct plot *p, double v)
{
    int h = p->rows * p->ph;
    int y = h - 1 - (int)lround(fmax(v, 0.0) / p->top_kmh * (h - 1));

    return y < 0 ? 0 : y;
}

static void put_cell(int y, int x, wchar_t ch, attr_t attr)
{
    cchar_t cc;
    wchar_t s[2] = { ch, L'\0' };

    setcchar(&cc, s, attr, 0, NULL);
    mvadd_wch(y, x, &cc);
}

/* The schedule and its band, column of pixels by column. */
static void draw_schedule(struct canvas *c, const struct plot *p, const struct session *s)
{
    int prev_s = -1, prev_lo = -1, prev_hi = -1;

    for (int x = 0; x < c->width; x++) {
        double t = p->t0 + (x + 0.5) / p->pw * SECONDS_PER_COL;
        int ys, ylo, yhi;

        if (t < 0.0) {
            band_lo[x] = -INFINITY;
            band_hi[x] = INFINITY;
            continue;
        }
        session_band(s, t, &band_lo[x], &band_hi[x]);
        ys = px_of_v(p, session_schedule_kmh(s, t));
        ylo = px_of_v(p, band_lo[x]);
        yhi = px_of_v(p, band_hi[x]);
        canvas_line(c, prev_lo >= 0 ? x - 1 : x, prev_lo >= 0 ? prev_lo : ylo, x, ylo, LAYER_BAND);
        canvas_line(c, prev_hi >= 0 ? x - 1 : x, prev_hi >= 0 ? prev_hi : yhi, x, yhi, LAYER_BAND);
        canvas_line(c, prev_s >= 0 ? x - 1 : x, prev_s >= 0 ? prev_s : ys, x, ys, LAYER_SCHEDULE);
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

/* A speed series across the view, from the sample before its left edge so
 * that the line enters it, to the first past its right.  Judged, a sample
 * outside the band takes the layer that says so. */
static void draw_series(struct canvas *c, const struct plot *p, const double *ts,
                        const double *kmh, size_t n, enum canvas_layer layer, bool judged)
{
    size_t i = first_at(ts, n, p->t0);
    double t_end = p->t0 + (double)p->cols * SECONDS_PER_COL;
    int px = 0, py = 0;
    bool first = true;

    for (i = i > 0 ? i - 1 : 0; i < n; i++) {
        int x = px_of_t(p, ts[i]), y = px_of_v(p, kmh[i]);
        int bx = x < 0 ? 0 : x >= c->width ? c->width - 1 : x;
        enum canvas_layer l = layer;

        if (judged && (kmh[i] > band_hi[bx] + 1e-9 || kmh[i] < band_lo[bx] - 1e-9))
            l = LAYER_ACTUAL_OUT;
        canvas_line(c, first ? x : px, first ? y : py, x, y, l);
        first = false;
        px = x;
        py = y;
        if (ts[i] > t_end)
            break;
    }
}

static void draw_axes(const struct dash *d, const struct plot *p, const struct rect *r)
{
    attr_t label = theme_attr(STYLE_LABEL);
    int base = r->y + 1, bottom = r->y + 1 + p->rows;
    int present = p->present;
    double tick = p->cols >= 100 ? 10.0 : 20.0;

    attrset(label);
    for (int row = 0; row < p->rows; row++)
        mvaddstr(base + row, r->x + LABEL_COLS - 1, d->unicode ? "\u2502" : "|");
    for (double v = 0.0; v <= p->top_kmh + 1e-9; v += SPEED_TICK_KMH) {
        int row = px_of_v(p, v) / p->ph;

        mvprintw(base + row, r->x, "%3.0f", v);
        mvaddstr(base + row, r->x + LABEL_COLS - 1, d->unicode ? "\u2524" : "+");
    }
    /* Seconds along the bottom, and the present moment. */
    move(bottom, r->x);
    clrtoeol();
    mvaddstr(bottom, r->x + LABEL_COLS - 1, d->unicode ? "\u2514" : "+");
    for (double t = ceil(fmax(p->t0, 0.0) / tick) * tick;; t += tick) {
        int col = (int)floor((t - p->t0) / SECONDS_PER_COL);
        char num[16];
        int len = snprintf(num, sizeof num, "%.0f", t);

        if (col + len / 2 >= p->cols - 2)
            break;
        if (col - len / 2 >= 0 && abs(col - present) > len / 2 + 1)
            mvaddstr(bottom, r->x + LABEL_COLS + col - len / 2, num);
    }
    mvaddstr(bottom, r->x + LABEL_COLS + p->cols - 1, "s");
    attrset(theme_attr(STYLE_VALUE));
    mvaddstr(bottom, r->x + LABEL_COLS + present, d->unicode ? "\u25b2" : "^");
    attrset(A_NORMAL);
}

static void draw_legend(const struct dash *d, const struct rect *r)
{
    static const struct {
        enum canvas_layer layer;
        const char *uni, *ascii, *what;
    } keys[] = {
        { LAYER_GHOST, "\u2500\u2500", "++", "ghost" },
        { LAYER_SCHEDULE, "\u2500\u2500", "--", "schedule" },
        { LAYER_BAND, "\u00b7\u00b7", "..", "band +-3.2 km/h" },
        { LAYER_ACTUAL, "\u2501\u2501", "##", "speed" },
        { LAYER_ACTUAL_OUT, "\u2501\u2501", "@@", "outside the band" },
    };
    int x = r->x + r->w;

    move(r->y, r->x);
    clrtoeol();
    attrset(theme_attr(STYLE_LABEL));
    mvaddstr(r->y, r->x, "km/h");
    for (int i = (int)(sizeof keys / sizeof keys[0]) - 1; i >= (d->ghost_n > 0 ? 0 : 1); i--) {
        x -= 4 + (int)strlen(keys[i].what) + 1;
        attrset(theme_layer_attr(keys[i].layer));
        mvaddstr(r->y, x, d->unicode ? keys[i].uni : keys[i].ascii);
        attrset(theme_attr(STYLE_LABEL));
        mvaddstr(r->y, x + 3, keys[i].what);
    }
    attrset(A_NORMAL);
}

void view_trace(struct dash *d)
{
    const struct rect *r = &d->layout.trace;
    const struct session *s = &d->drive;
    enum canvas_mode mode = d->unicode ? CANVAS_BRAILLE : CANVAS_ASCII;
    struct plot p;

    p.cols = r->w - LABEL_COLS - 1;
    p.rows = r->h - 2;
    if (p.cols < 10 || p.rows < 3)
        return;
    if (d->canvas.px == NULL || d->canvas.cols != p.cols || d->canvas.rows != p.rows
        || d->canvas.mode != mode) {
        canvas_free(&d->canvas);
        if (!canvas_init(&d->canvas, mode, p.cols, p.rows))
            return;
    }
    if (!band_room(d->canvas.width))
        return;
    canvas_clear(&d->canvas);
    p.pw = canvas_px_per_col(mode);
    p.ph = canvas_px_per_row(mode);
    p.top_kmh = speed_top(d);
    p.present = (int)(p.cols * PRESENT_AT);
    if ((p.cols - p.present) * SECONDS_PER_COL < MIN_AHEAD_S)
        p.present = p.cols - (int)ceil(MIN_AHEAD_S / SECONDS_PER_COL);
    p.t0 = sim_time(s->sim) - p.present * SECONDS_PER_COL;

    draw_schedule(&d->canvas, &p, s);
    draw_series(&d->canvas, &p, d->ghost_t, d->ghost_kmh, d->ghost_n, LAYER_GHOST, false);
    draw_series(&d->canvas, &p, s->hist_t, s->hist_kmh, s->hist_n, LAYER_ACTUAL, true);
    for (int row = 0; row < p.rows; row++) {
        for (int col = 0; col < p.cols; col++) {
            enum canvas_layer layer;
            wchar_t ch = canvas_cell(&d->canvas, col, row, &layer);

            put_cell(r->y + 1 + row, r->x + LABEL_COLS + col, ch, theme_layer_attr(layer));
        }
    }
    draw_legend(d, r);
    draw_axes(d, &p, r);
}
