/*
 * drive_figure.c - a drive as an SVG figure (drive_figure.h).  Three
 * panels on one time axis: speed (the schedule, its band, the speed driven
 * and the stretches outside the band), armature current, and the battery's
 * charge left; between the first two, a strip of who drove.  A line never
 * has more than two points a pixel column (the least and the most of the
 * column, in the order they came), so a drive of any length makes a figure
 * of the same size, its spikes kept.
 */
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "drive_figure.h"
#include "svg.h"

struct sample {
    double t, sched, speed, current, left;
};

struct stretch {
    double t;
    char who[64];
};

struct drive_figure {
    char deck[256], schedule[256];
    struct sample *s;
    size_t n, cap;
    struct stretch *who;
    size_t n_who, cap_who;
};

/* The page and its panels, in the figure's pixels. */
#define FIG_W 1000.0
#define FIG_H 740.0
#define PLOT_X 80.0
#define PLOT_W 890.0
#define SPEED_Y 70.0
#define SPEED_H 330.0
#define WHO_Y 410.0
#define WHO_H 20.0
#define CURRENT_Y 455.0
#define CURRENT_H 115.0
#define BATTERY_Y 595.0
#define BATTERY_H 90.0
#define COLUMNS ((size_t)PLOT_W)

static const char STYLE[] =
    "text { font-family: sans-serif; font-size: 12px; fill: #222222; }\n"
    ".page { fill: #ffffff; }\n"
    ".title { font-size: 16px; font-weight: bold; }\n"
    ".frame { fill: none; stroke: #444444; stroke-width: 1; }\n"
    ".grid { stroke: #dddddd; stroke-width: 0.6; }\n"
    ".tick { stroke: #444444; stroke-width: 1; }\n"
    ".band { fill: #005faf; fill-opacity: 0.16; stroke: none; }\n"
    ".schedule { fill: none; stroke: #af8700; stroke-width: 1.2; stroke-dasharray: 5 2; }\n"
    ".speed { fill: none; stroke: #008700; stroke-width: 2.2; stroke-linejoin: round; }\n"
    ".outside { fill: none; stroke: #d70000; stroke-width: 3; stroke-linejoin: round; }\n"
    ".current { fill: none; stroke: #0087af; stroke-width: 1.2; }\n"
    ".battery { fill: none; stroke: #875faf; stroke-width: 1.8; }\n"
    ".who { stroke: #ffffff; stroke-width: 0.5; }\n"
    ".who-name { font-size: 11px; fill: #ffffff; }\n"
    ".legend { font-size: 11px; }\n";

/* Who drove, a colour a stretch in turn (each at least 3:1 on white). */
static const char *const WHO_FILL[] = { "#005faf", "#875faf", "#008787", "#af5f00", "#5f5f5f" };

struct drive_figure *drive_figure_new(void)
{
    return calloc(1, sizeof(struct drive_figure));
}

void drive_figure_free(struct drive_figure *fig)
{
    if (fig == NULL)
        return;
    free(fig->s);
    free(fig->who);
    free(fig);
}

/* Room for one more of n in *p, growing by half again. */
static int grow(void **p, size_t n, size_t *cap, size_t size)
{
    void *bigger;
    size_t want;

    if (n < *cap)
        return 0;
    want = *cap < 256 ? 256 : *cap + *cap / 2;
    bigger = realloc(*p, want * size);
    if (bigger == NULL)
        return -1;
    *p = bigger;
    *cap = want;
    return 0;
}

int drive_figure_add(struct drive_figure *fig, const struct sim_record *r)
{
    if (grow((void **)&fig->s, fig->n, &fig->cap, sizeof fig->s[0]) != 0)
        return -1;
    fig->s[fig->n++] = (struct sample){ r->t_s, r->sched_kmh, r->speed_kmh, r->armature_a,
                                        100.0 - r->discharge_pct };
    return 0;
}

void drive_figure_title(struct drive_figure *fig, const char *deck, const char *schedule)
{
    snprintf(fig->deck, sizeof fig->deck, "%s", deck != NULL ? deck : "");
    snprintf(fig->schedule, sizeof fig->schedule, "%s", schedule != NULL ? schedule : "");
}

/* Who drove, each stretch's driver in turn: "micro 3", "you, then micro 3". */
static void drivers_text(const struct drive_figure *fig, char *buf, size_t n)
{
    size_t used = 0;

    snprintf(buf, n, "%s", fig->n_who == 0 ? "the schedule" : "");
    for (size_t i = 0; i < fig->n_who && used < n; i++)
        used += (size_t)snprintf(buf + used, n - used, "%s%s", i == 0 ? "" : ", then ",
                                 fig->who[i].who);
}

int drive_figure_driver(struct drive_figure *fig, double t_s, const char *who)
{
    const char *name = who == NULL || who[0] == '\0' ? "the schedule" : who;

    if (fig->n_who > 0 && strcmp(fig->who[fig->n_who - 1].who, name) == 0)
        return 0;
    if (grow((void **)&fig->who, fig->n_who, &fig->cap_who, sizeof fig->who[0]) != 0)
        return -1;
    fig->who[fig->n_who].t = t_s;
    snprintf(fig->who[fig->n_who].who, sizeof fig->who[0].who, "%s", name);
    fig->n_who++;
    return 0;
}

/* An axis: the values lo..hi onto the pixels from y + h (lo) up to y (hi). */
struct axis {
    double lo, hi, y, h;
};

static double axis_y(const struct axis *a, double v)
{
    return a->y + a->h * (1.0 - (v - a->lo) / (a->hi - a->lo));
}

/* The time axis: t0..t1 across the plot. */
struct time_axis {
    double t0, t1;
};

static double time_x(const struct time_axis *ta, double t)
{
    return PLOT_X + PLOT_W * (t - ta->t0) / (ta->t1 - ta->t0);
}

/* Buffers for a line's points, at most two a column and its ends. */
struct line_buf {
    double x[2 * COLUMNS + 4], y[2 * COLUMNS + 4];
    size_t n;
};

/* The samples from..to (exclusive) of the value v(s) as a line on a, thinned
 * to the least and most of each pixel column, in the order they came. */
static void thin(const struct drive_figure *fig, const struct time_axis *ta,
                 const struct axis *a, size_t from, size_t to,
                 double (*v)(const struct sample *), struct line_buf *out)
{
    size_t i = from;

    out->n = 0;
    while (i < to && out->n + 2 <= sizeof out->x / sizeof out->x[0]) {
        long col = lround(floor(time_x(ta, fig->s[i].t)));
        size_t lo = i, hi = i, j = i;

        for (; j < to && lround(floor(time_x(ta, fig->s[j].t))) == col; j++) {
            if (v(&fig->s[j]) < v(&fig->s[lo]))
                lo = j;
            if (v(&fig->s[j]) > v(&fig->s[hi]))
                hi = j;
        }
        for (int k = 0; k < 2; k++) {
            size_t pick = (lo < hi) == (k == 0) ? lo : hi;

            if (k == 1 && lo == hi)
                break;
            out->x[out->n] = time_x(ta, fig->s[pick].t);
            out->y[out->n] = axis_y(a, v(&fig->s[pick]));
            out->n++;
        }
        i = j;
    }
}

static double of_sched(const struct sample *s) { return s->sched; }
static double of_speed(const struct sample *s) { return s->speed; }
static double of_current(const struct sample *s) { return s->current; }
static double of_left(const struct sample *s) { return s->left; }

/* A panel's frame, its grid and labelled ticks on y, and its unit. */
static void panel(FILE *f, const struct axis *a, const char *unit)
{
    double ticks[16];
    size_t n = svg_ticks(a->lo, a->hi, a->h > 200.0 ? 6 : a->h > 100.0 ? 3 : 2, ticks, 16);
    char label[32];

    for (size_t i = 0; i < n; i++) {
        double y = axis_y(a, ticks[i]);

        svg_line(f, "grid", PLOT_X, y, PLOT_X + PLOT_W, y);
        svg_line(f, "tick", PLOT_X - 5.0, y, PLOT_X, y);
        snprintf(label, sizeof label, "%g", ticks[i]);
        svg_text(f, NULL, PLOT_X - 8.0, y + 4.0, SVG_END, 0.0, label);
    }
    svg_rect(f, "frame", PLOT_X, a->y, PLOT_W, a->h);
    svg_text(f, NULL, 22.0, a->y + a->h / 2.0, SVG_MIDDLE, -90.0, unit);
}

/* The time axis under the last panel: ticks, labels, its unit. */
static void time_ticks(FILE *f, const struct time_axis *ta, double bottom)
{
    double ticks[32];
    size_t n = svg_ticks(ta->t0, ta->t1, 10, ticks, 32);
    char label[32];

    for (size_t i = 0; i < n; i++) {
        double x = time_x(ta, ticks[i]);

        svg_line(f, "tick", x, bottom, x, bottom + 5.0);
        snprintf(label, sizeof label, "%g", ticks[i]);
        svg_text(f, NULL, x, bottom + 18.0, SVG_MIDDLE, 0.0, label);
    }
    svg_text(f, NULL, PLOT_X + PLOT_W / 2.0, bottom + 36.0, SVG_MIDDLE, 0.0, "time, s");
}

/* Where the band's limits go, sample by sample. */
struct band_out {
    double *lower, *upper;
};

static void take_band(void *ctx, size_t i, double lo, double hi)
{
    struct band_out *b = ctx;

    b->lower[i] = lo;
    b->upper[i] = hi;
}

/* The band's limits at each sample: the tolerance band over the schedule
 * (docs/design.md §14), in one pass over the drive. */
static int band_limits(const struct drive_figure *fig, double **lower, double **upper)
{
    double *t = malloc(fig->n * sizeof *t), *sched = malloc(fig->n * sizeof *sched);
    struct band_out b = { malloc(fig->n * sizeof *b.lower), malloc(fig->n * sizeof *b.upper) };
    bool done = t != NULL && sched != NULL && b.lower != NULL && b.upper != NULL;

    for (size_t i = 0; done && i < fig->n; i++) {
        t[i] = fig->s[i].t;
        sched[i] = fig->s[i].sched;
    }
    done = done && sim_tolerance_bands(t, sched, fig->n, take_band, &b);
    free(t);
    free(sched);
    if (!done) {
        free(b.lower);
        free(b.upper);
        return -1;
    }
    *lower = b.lower;
    *upper = b.upper;
    return 0;
}

/* The band as one shape: its upper edge forward, its lower edge back, at
 * most a point a column each way and the last sample's. */
static void band_shape(FILE *f, const struct drive_figure *fig, const struct time_axis *ta,
                       const struct axis *a, const double *lower, const double *upper,
                       struct line_buf *buf)
{
    size_t idx[COLUMNS + 2], n = 0, step = fig->n / COLUMNS + 1;

    for (size_t i = 0;; i += step) {
        idx[n++] = i < fig->n ? i : fig->n - 1;
        if (idx[n - 1] == fig->n - 1)
            break;
    }
    buf->n = 0;
    for (size_t k = 0; k < n; k++) {
        buf->x[buf->n] = time_x(ta, fig->s[idx[k]].t);
        buf->y[buf->n++] = axis_y(a, upper[idx[k]]);
    }
    for (size_t k = n; k-- > 0;) {
        buf->x[buf->n] = time_x(ta, fig->s[idx[k]].t);
        buf->y[buf->n++] = axis_y(a, lower[idx[k]]);
    }
    svg_polygon(f, "band", buf->x, buf->y, buf->n);
}

/* Each stretch outside the band as a heavier red line over the speed. */
static size_t outside_lines(FILE *f, const struct drive_figure *fig, const struct time_axis *ta,
                            const struct axis *a, const double *lower, const double *upper,
                            struct line_buf *buf)
{
    size_t count = 0;

    svg_group(f, "outside", NULL);
    for (size_t i = 0; i < fig->n;) {
        size_t j = i;

        while (j < fig->n && (fig->s[j].speed < lower[j] || fig->s[j].speed > upper[j]))
            j++;
        if (j > i) {
            /* From the sample before it left the band to the one it came back at. */
            size_t from = i > 0 ? i - 1 : i, to = j < fig->n ? j + 1 : j;

            thin(fig, ta, a, from, to, of_speed, buf);
            svg_polyline(f, "outside", buf->x, buf->y, buf->n);
            count++;
            i = j;
        } else {
            i++;
        }
    }
    svg_group_end(f);
    return count;
}

/* The legend in the speed panel's upper right corner. */
static void legend(FILE *f)
{
    static const struct {
        const char *cls, *text;
    } items[] = { { "schedule", "schedule" }, { "speed", "speed" },
                  { "outside", "outside the band" } };
    double x = PLOT_X + PLOT_W - 150.0, y = SPEED_Y + 18.0;
    char band[48];

    snprintf(band, sizeof band, "band \xc2\xb1%.1f km/h", SIM_TOLERANCE_KMH);
    svg_group(f, "legend", "legend");
    svg_rect(f, "band", x, y - 8.0, 24.0, 10.0);
    svg_text(f, "legend", x + 30.0, y + 1.0, SVG_START, 0.0, band);
    for (size_t i = 0; i < sizeof items / sizeof items[0]; i++) {
        y += 16.0;
        svg_line(f, items[i].cls, x, y - 3.0, x + 24.0, y - 3.0);
        svg_text(f, "legend", x + 30.0, y + 1.0, SVG_START, 0.0, items[i].text);
    }
    svg_group_end(f);
}

/* Who drove: a coloured stretch each, named where the name fits. */
static size_t who_strip(FILE *f, const struct drive_figure *fig, const struct time_axis *ta)
{
    svg_group(f, "who", NULL);
    for (size_t i = 0; i < fig->n_who; i++) {
        double t0 = fig->who[i].t < ta->t0 ? ta->t0 : fig->who[i].t;
        double t1 = i + 1 < fig->n_who ? fig->who[i + 1].t : ta->t1;
        double x0 = time_x(ta, t0), x1 = time_x(ta, t1);
        char title[96];

        snprintf(title, sizeof title, "%s from %.1f s", fig->who[i].who, t0);
        svg_rect_fill(f, "who", x0, WHO_Y, x1 - x0, WHO_H,
                      WHO_FILL[i % (sizeof WHO_FILL / sizeof WHO_FILL[0])], title);
        /* About 6.5 pixels a character at 11 px. */
        if ((x1 - x0) > 6.5 * (double)strlen(fig->who[i].who) + 8.0)
            svg_text(f, "who-name", x0 + 4.0, WHO_Y + WHO_H - 6.0, SVG_START, 0.0,
                     fig->who[i].who);
    }
    svg_group_end(f);
    svg_text(f, NULL, PLOT_X - 8.0, WHO_Y + WHO_H - 6.0, SVG_END, 0.0, "who");
    return fig->n_who;
}

/* The least and the most of v over the samples, with a margin; lo and hi
 * at least floor and ceil. */
static struct axis value_axis(const struct drive_figure *fig, double (*v)(const struct sample *),
                              double floor_v, double ceil_v, double y, double h)
{
    struct axis a = { floor_v, ceil_v, y, h };

    for (size_t i = 0; i < fig->n; i++) {
        double x = v(&fig->s[i]);

        if (isfinite(x) && x < a.lo)
            a.lo = x;
        if (isfinite(x) && x > a.hi)
            a.hi = x;
    }
    a.hi += (a.hi - a.lo) * 0.05;
    return a;
}

static void series(FILE *f, const struct drive_figure *fig, const struct time_axis *ta,
                   const struct axis *a, double (*v)(const struct sample *), const char *cls,
                   struct line_buf *buf)
{
    thin(fig, ta, a, 0, fig->n, v, buf);
    svg_polyline(f, cls, buf->x, buf->y, buf->n);
}

int drive_figure_write(const struct drive_figure *fig, FILE *f, struct drive_figure_counts *counts)
{
    struct time_axis ta = { 0.0, fig->n > 0 ? fig->s[fig->n - 1].t : 1.0 };
    struct axis speed, sched, current, battery = { 0.0, 100.0, BATTERY_Y, BATTERY_H };
    double *lower = NULL, *upper = NULL;
    struct line_buf *buf = malloc(sizeof *buf);
    char title[1024], drivers[256];
    struct drive_figure_counts c = { fig->n, 0, 0 };

    if (buf == NULL || (fig->n > 0 && band_limits(fig, &lower, &upper) != 0)) {
        free(buf);
        return -1;
    }
    if (!(ta.t1 > ta.t0))
        ta.t1 = ta.t0 + 1.0;
    /* The speed axis holds the speed and the band over the schedule. */
    speed = value_axis(fig, of_speed, 0.0, 10.0, SPEED_Y, SPEED_H);
    sched = value_axis(fig, of_sched, 0.0, 10.0 - SIM_TOLERANCE_KMH, SPEED_Y, SPEED_H);
    if (speed.hi < sched.hi + SIM_TOLERANCE_KMH)
        speed.hi = sched.hi + SIM_TOLERANCE_KMH;
    current = value_axis(fig, of_current, 0.0, 1.0, CURRENT_Y, CURRENT_H);
    drivers_text(fig, drivers, sizeof drivers);
    snprintf(title, sizeof title, "%s \xe2\x80\x94 %s \xe2\x80\x94 %s", fig->deck, fig->schedule,
             drivers);

    svg_begin(f, FIG_W, FIG_H, title, STYLE);
    svg_text(f, "title", PLOT_X, 32.0, SVG_START, 0.0, title);
    svg_group(f, "speed-panel", NULL);
    panel(f, &speed, "speed, km/h");
    if (fig->n > 0)
        band_shape(f, fig, &ta, &speed, lower, upper, buf);
    series(f, fig, &ta, &speed, of_sched, "schedule", buf);
    series(f, fig, &ta, &speed, of_speed, "speed", buf);
    if (fig->n > 0)
        c.outside = outside_lines(f, fig, &ta, &speed, lower, upper, buf);
    legend(f);
    svg_group_end(f);
    c.stretches = who_strip(f, fig, &ta);
    svg_group(f, "current-panel", NULL);
    panel(f, &current, "armature, A");
    series(f, fig, &ta, &current, of_current, "current", buf);
    svg_group_end(f);
    svg_group(f, "battery-panel", NULL);
    panel(f, &battery, "battery, % left");
    series(f, fig, &ta, &battery, of_left, "battery", buf);
    svg_group_end(f);
    time_ticks(f, &ta, BATTERY_Y + BATTERY_H);
    svg_end(f);
    free(buf);
    free(lower);
    free(upper);
    if (counts != NULL)
        *counts = c;
    return 0;
}
