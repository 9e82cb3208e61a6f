/*
 * view_overview.c - the whole drive in one picture, the screen's whole
 * width: the cycle compressed to it (or the part of it zoomed to), its
 * band's corridor, your speed over it (red where it left the band); under
 * it a strip of how far off the schedule each stretch was, who drove which
 * stretch (named wherever a name fits, in a colour each driver), and the
 * summary (view_summary.c).  The end of a drive shows it; a replay shows
 * it whenever w is pressed.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fit.h"
#include "frame.h"
#include "plot.h"
#include "session.h"
#include "theme.h"
#include "views.h"
#include "widgets.h"

#define OFF_FULL_KMH 8.0             /* the strip's full block: 8 km/h RMS or more */
#define STRETCHES_MAX 32

/* Is each sample of the drive outside its band?  Judged once each, as the
 * drive grows (a new drive, or one that shrank, starts again). */
static const unsigned char *judged(struct view_overview_state *st, const struct session *s,
                                   unsigned long drive_no)
{
    if (st->judged_no != drive_no || st->judged_n > s->hist_n) {
        st->judged_no = drive_no;
        st->judged_n = 0;
    }
    if (st->judged_cap < s->hist_n) {
        size_t cap = s->hist_n + 4096;
        unsigned char *p = realloc(st->judged, cap);

        if (p == NULL)
            return NULL;
        st->judged = p;
        st->judged_cap = cap;
    }
    for (; st->judged_n < s->hist_n; st->judged_n++) {
        double lo, hi, v = s->hist_kmh[st->judged_n];

        session_band(s, s->hist_t[st->judged_n], &lo, &hi);
        st->judged[st->judged_n] = v > hi + 1e-9 || v < lo - 1e-9;
    }
    return st->judged;
}

/* Is the picture on the canvas that of s as it is now, in r, over the time
 * shown?  If not, it is noted as being drawn now. */
static bool picture_current(struct view_overview_state *st, const struct dash_frame *f,
                            const struct session *s, const struct rect *r)
{
    if (st->drawn.s == s && st->drawn.drive_no == f->drive_no && st->drawn.hist_n == s->hist_n
        && memcmp(&st->drawn.r, r, sizeof *r) == 0 && st->drawn.unicode == f->unicode
        && st->drawn.from_s == f->picture_from_s && st->drawn.span_s == f->picture_span_s)
        return true;
    st->drawn.s = s;
    st->drawn.drive_no = f->drive_no;
    st->drawn.hist_n = s->hist_n;
    st->drawn.r = *r;
    st->drawn.unicode = f->unicode;
    st->drawn.from_s = f->picture_from_s;
    st->drawn.span_s = f->picture_span_s;
    return false;
}

/* Each column's RMS deviation of your speed from the schedule, over the
 * samples in its time (-1 where it has none). */
static bool measure_off(struct view_overview_state *st, const struct session *s,
                        const struct plot *p)
{
    size_t i = 0;

    if (st->off_cap < p->cols) {
        double *o = realloc(st->off_kmh, (size_t)p->cols * sizeof *o);

        if (o == NULL)
            return false;
        st->off_kmh = o;
        st->off_cap = p->cols;
    }
    while (i < s->hist_n && s->hist_t[i] < p->t0)
        i++;
    for (int col = 0; col < p->cols; col++) {
        double to = p->t0 + (col + 1) * p->s_per_col, sum = 0.0;
        int n = 0;

        for (; i < s->hist_n && s->hist_t[i] < to; i++, n++) {
            double e = s->hist_kmh[i] - session_schedule_kmh(s, s->hist_t[i]);

            sum += e * e;
        }
        st->off_kmh[col] = n > 0 ? sqrt(sum / n) : -1.0;
    }
    return true;
}

/* How far off the schedule each column was: an eighths block a km/h of
 * RMS deviation (a full one from OFF_FULL_KMH), green within the band's
 * 3.2 km/h, amber to twice it, red beyond; in ASCII . - + #, by the same
 * steps.  It reads without colour by its height. */
static void draw_off(const struct view_overview_state *st, const struct plot *p, int y)
{
    static const char *const eighths[8] = { "\u2581", "\u2582", "\u2583", "\u2584",
                                            "\u2585", "\u2586", "\u2587", "\u2588" };
    static const char *const ascii[4] = { ".", "-", "+", "#" };

    widget_blank(y, p->r.x, p->r.w);
    widget_text(y, p->r.x, PLOT_LABEL_COLS, theme_attr(STYLE_LABEL), "%s", "off");
    for (int col = 0; col < p->cols; col++) {
        double e = st->off_kmh[col];
        int k = (int)ceil(fmin(e, OFF_FULL_KMH) / OFF_FULL_KMH * 8.0);
        int level = e <= 1.0 ? 0 : e <= SIM_TOLERANCE_KMH ? 1 : e <= 2.0 * SIM_TOLERANCE_KMH ? 2 : 3;
        static const enum style looks[4] = { STYLE_BAR, STYLE_BAR, STYLE_BAR_WARN,
                                              STYLE_BAR_ALARM };

        if (e < 0.0)
            continue;
        widget_text(y, p->r.x + PLOT_LABEL_COLS + col, 1, theme_attr(looks[level]), "%s",
                    p->unicode ? eighths[k < 1 ? 0 : k - 1] : ascii[level]);
    }
}

/* Each stretch's look: one a driver, in the order they first took the
 * wheel. */
static void who_looks(const struct session_stretch *st, int n, enum style *look)
{
    int drivers = 0;

    for (int i = 0; i < n; i++) {
        int k = 0;

        while (k < i && strcmp(st[k].who, st[i].who) != 0)
            k++;
        look[i] = k < i ? look[k] : (enum style)(STYLE_WHO_0 + drivers++ % THEME_WHO_LOOKS);
    }
}

/* Who drove which stretch, a row under the strip: each stretch in its
 * driver's look, named as fully as its width allows ("LQR case 8", "LQR
 * 8", "L8"), so that micro 1 and LQR 8 are told apart at any width. */
static void draw_stretches(const struct session *s, const struct plot *p, int y)
{
    struct session_stretch st[STRETCHES_MAX];
    enum style look[STRETCHES_MAX];
    int n = session_stretches(s, st, STRETCHES_MAX);
    double end = sim_time(s->sim);

    who_looks(st, n, look);
    widget_blank(y, p->r.x, p->r.w);
    widget_text(y, p->r.x, PLOT_LABEL_COLS, theme_attr(STYLE_LABEL), "%s", "who");
    for (int i = 0; i < n; i++) {
        double to_s = i + 1 < n ? st[i + 1].from_s : end;
        int from = (int)floor((st[i].from_s - p->t0) / p->s_per_col);
        int to = (int)floor((to_s - p->t0) / p->s_per_col);
        attr_t a = theme_attr(look[i]);
        char name[64];

        from = from < 0 ? 0 : from;
        to = to > p->cols ? p->cols : to;
        if (to <= from)
            to = from + 1;
        if (from >= p->cols || to_s < p->t0)
            continue;
        attrset(a);
        for (int k = from; k < to; k++)
            mvaddch(y, p->r.x + PLOT_LABEL_COLS + k, ' ');
        /* A name with a column to spare, so that it does not run into the
         * next stretch's. */
        fit_name(st[i].who, to - from - 1, name, sizeof name);
        widget_text(y, p->r.x + PLOT_LABEL_COLS + from, to - from, a, "%s", name);
    }
    attrset(A_NORMAL);
}

/* The heading: why the drive ended (or that it is the recording) and what
 * of it is shown; a replay's place; why the simulation failed. */
static void draw_heading(const struct dash_frame *f, const struct session *s, int y)
{
    char shown[96], where[64] = "", forms[3][400];
    const char *form[3];

    if (f->picture_span_s < f->picture_all_s - 1e-9)
        snprintf(shown, sizeof shown, "%.0f to %.0f s of the drive's %.0f", f->picture_from_s,
                 f->picture_from_s + f->picture_span_s, f->picture_all_s);
    else
        snprintf(shown, sizeof shown, "the whole drive");
    if (f->picture_marks_now)
        snprintf(where, sizeof where, ", the replay at %.1f s %s", sim_time(f->drive->sim),
                 f->unicode ? "\u25b2" : "^");
    snprintf(forms[0], sizeof forms[0], "%s: %s%s%s%s", f->picture_title, shown, where,
             s->failed != SIM_OK ? ": " : "", s->failed != SIM_OK ? sim_cause(s->sim) : "");
    snprintf(forms[1], sizeof forms[1], "%s: %s%s", f->picture_title, shown, where);
    snprintf(forms[2], sizeof forms[2], "%s", f->picture_title);
    for (int i = 0; i < 3; i++)
        form[i] = forms[i];
    widget_text(y, 1, f->cols - 2, theme_attr(s->failed != SIM_OK ? STYLE_BAR_ALARM : STYLE_VALUE),
                "%s", fit_first(f->cols - 2, form, 3));
}

void view_overview(const struct dash_frame *f, struct view_overview_state *st, double top_kmh)
{
    /* A replay's picture is of its whole recording, now marked on it. */
    const struct session *s = f->picture;
    int top = 1, bottom = f->rows - 1, sum_rows = view_summary_rows(f->cols);
    /* The heading, the plot (legend, rows, axis), how far off, who drove,
     * the summary. */
    struct rect r = { 0, top + 1, f->cols, bottom - top - 1 - 2 - sum_rows };
    const unsigned char *out = judged(st, s, f->drive_no);
    double per_col = f->picture_span_s / (r.w - PLOT_LABEL_COLS - 1);
    double now = sim_time(f->drive->sim);
    int present = -1;

    for (int y = top; y < bottom; y++) {
        move(y, 0);
        clrtoeol();
    }
    if (f->picture_marks_now && now >= f->picture_from_s
        && now <= f->picture_from_s + f->picture_span_s)
        present = (int)((now - f->picture_from_s) / per_col);
    draw_heading(f, s, top);
    if (r.h < 5)
        return;
    /* The picture is drawn again only when the drive, the screen or the
     * time shown changed; each frame puts it on the screen, the replay's
     * place moved. */
    if (!picture_current(st, f, s, &r)) {
        if (!plot_begin(&st->plot, &st->canvas, &r, f->unicode, theme_corridor(),
                        f->picture_from_s, per_col, top_kmh, present)
            || !measure_off(st, s, &st->plot)) {
            st->drawn.s = NULL;
            return;
        }
        plot_schedule(&st->plot, s, true);
        plot_series(&st->plot, s->hist_t, s->hist_kmh, out, out != NULL ? s->hist_n : 0,
                    LAYER_ACTUAL, PLOT_HEAVY);
    }
    st->plot.present = present;
    plot_draw(&st->plot, false);
    draw_off(st, &st->plot, r.y + r.h);
    draw_stretches(s, &st->plot, r.y + r.h + 1);
    view_summary(f, s, r.y + r.h + 2);
}
