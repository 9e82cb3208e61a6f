/*
 * view_overview.c - the whole drive in one picture: the cycle compressed to
 * the screen, its band's corridor, your speed over it (red where it left the
 * band), who drove which stretch beneath, and the summary beside it (or
 * under it on a narrow terminal).  The end of a drive shows it; a replay
 * shows it whenever w is pressed.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "frame.h"
#include "plot.h"
#include "session.h"
#include "theme.h"
#include "views.h"
#include "widgets.h"

#define SIDE_MIN_COLS 110            /* wide enough for the summary beside the picture */
#define SIDE_COLS 42
#define SUMMARY_ROWS 10
#define SUMMARY_LABEL 13             /* a label and its gap */
#define SUMMARY_VALUE 26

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

/* Is the picture on the canvas that of s as it is now, in r?  If not, it
 * is noted as being drawn now. */
static bool picture_current(struct view_overview_state *st, const struct dash_frame *f,
                            const struct session *s, const struct rect *r)
{
    if (st->drawn.s == s && st->drawn.drive_no == f->drive_no && st->drawn.hist_n == s->hist_n
        && memcmp(&st->drawn.r, r, sizeof *r) == 0 && st->drawn.unicode == f->unicode)
        return true;
    st->drawn.s = s;
    st->drawn.drive_no = f->drive_no;
    st->drawn.hist_n = s->hist_n;
    st->drawn.r = *r;
    st->drawn.unicode = f->unicode;
    return false;
}

/* The time the picture spans: the whole cycle (every pass), or as far as
 * the drive went if that is further (until empty). */
static double span_s(const struct session *s)
{
    int passes = s->deck->schedule.repeat;
    double whole = sim_schedule_duration(s->schedule) * (passes > 0 ? passes : 1);

    return fmax(whole, sim_time(s->sim));
}

/* Who drove which stretch, a row under the time axis: each stretch its
 * driver's name, in turn plain and bold. */
static void draw_stretches(const struct session *s, const struct plot *p, int y)
{
    struct session_stretch st[32];
    int n = session_stretches(s, st, 32);
    double end = sim_time(s->sim);

    widget_blank(y, p->r.x, p->r.w);
    attrset(theme_attr(STYLE_LABEL));
    mvaddstr(y, p->r.x, "who");
    for (int i = 0; i < n; i++) {
        int from = (int)floor(st[i].from_s / p->s_per_col);
        int to = (int)floor((i + 1 < n ? st[i + 1].from_s : end) / p->s_per_col);
        int x = p->r.x + PLOT_LABEL_COLS + from, w = to - from;
        attr_t a = theme_attr(i % 2 == 0 ? STYLE_VALUE : STYLE_BAR);

        if (w < 1)
            w = 1;
        if (from >= p->cols)
            break;
        if (from + w > p->cols)
            w = p->cols - from;
        attrset(a | A_REVERSE);
        for (int k = 0; k < w; k++)
            mvaddch(y, x + k, ' ');
        /* A name only where it fits whole: "yo" beside "micro 3" misleads. */
        if ((size_t)w > strlen(st[i].who))
            widget_text(y, x, w, a | A_REVERSE, "%s", st[i].who);
    }
    attrset(A_NORMAL);
}

/* The summary, a line a figure, label and value, each short enough for
 * half of an 80-column screen (SUMMARY_LABEL + SUMMARY_VALUE). */
static int summary_lines(const struct session *s, char lines[SUMMARY_ROWS][2][96])
{
    const struct sim_totals *t = &s->totals;
    const struct sim_quality *q = &s->quality;
    int n = 0;

    snprintf(lines[n][0], sizeof lines[0][0], "driven by");
    session_shares_text(s, lines[n++][1], sizeof lines[0][1], SUMMARY_VALUE);
    snprintf(lines[n][0], sizeof lines[0][0], "time");
    snprintf(lines[n++][1], sizeof lines[0][1], "%.1f s, %.3f km", t->time_s, t->distance_km);
    snprintf(lines[n][0], sizeof lines[0][0], "battery");
    snprintf(lines[n++][1], sizeof lines[0][1], "%.3f kWh, %.1f %% used", t->battery_kwh,
             t->discharge_pct);
    snprintf(lines[n][0], sizeof lines[0][0], "motor/engine");
    snprintf(lines[n++][1], sizeof lines[0][1], "%.3f / %.3f kWh", t->motor_kwh, t->engine_kwh);
    snprintf(lines[n][0], sizeof lines[0][0], "cost");
    snprintf(lines[n++][1], sizeof lines[0][1], "$%.4f/km, fuel $%.4f", t->electric_cost_per_km,
             t->fuel_cost_per_km);
    snprintf(lines[n][0], sizeof lines[0][0], "off by, km/h");
    snprintf(lines[n++][1], sizeof lines[0][1], "rms %.2f, max %.1f", t->rms_deviation_kmh,
             t->max_deviation_kmh);
    /* The band as everywhere else: violations, their seconds. */
    snprintf(lines[n][0], sizeof lines[0][0], "band");
    if (q->excused_s > 0.0)
        snprintf(lines[n++][1], sizeof lines[0][1], "%d out, %.1f s (%.0f excused)",
                 q->violations, q->violation_s, q->excused_s);
    else
        snprintf(lines[n++][1], sizeof lines[0][1], "%d out, %.1f s", q->violations,
                 q->violation_s);
    snprintf(lines[n][0], sizeof lines[0][0], "J2951 %%");
    if (isfinite(q->eer))
        snprintf(lines[n++][1], sizeof lines[0][1], "ER %+.1f DR %+.1f EER %+.1f", q->er, q->dr,
                 q->eer);
    else
        snprintf(lines[n++][1], sizeof lines[0][1], "ER %+.1f DR %+.1f EER none", q->er, q->dr);
    snprintf(lines[n][0], sizeof lines[0][0], "J2951");
    snprintf(lines[n++][1], sizeof lines[0][1], "ASCR %+.1f %%, IWR %+.1f %%", q->ascr, q->iwr);
    snprintf(lines[n][0], sizeof lines[0][0], "RMSSE");
    snprintf(lines[n++][1], sizeof lines[0][1], "%.2f km/h (J2951's)", q->rmsse_kmh);
    return n;
}

void view_overview(const struct dash_frame *f, struct view_overview_state *st, double top_kmh)
{
    /* A replay's picture is of its whole recording, now marked on it. */
    const struct session *s = f->picture;
    int top = 1, bottom = f->rows - 1, side = f->cols >= SIDE_MIN_COLS;
    int pw = side ? f->cols - SIDE_COLS - 1 : f->cols;
    int sum_rows = side ? 0 : (SUMMARY_ROWS + 1) / 2;
    /* The title, the plot (legend, rows, axis), who drove, the summary. */
    struct rect r = { 0, top + 1, pw, bottom - top - 1 - 1 - sum_rows - 1 };
    char lines[SUMMARY_ROWS][2][96];
    const unsigned char *out = judged(st, s, f->drive_no);
    double span = span_s(s), per_col;
    int present = -1;
    int n;

    for (int y = top; y < bottom; y++) {
        move(y, 0);
        clrtoeol();
    }
    per_col = span / (r.w - PLOT_LABEL_COLS - 1);
    if (f->picture_marks_now)
        present = (int)(sim_time(f->drive->sim) / per_col);
    if (present >= 0)
        widget_text(top, 1, f->cols - 2, theme_attr(STYLE_VALUE),
                    "%s: the whole drive, the replay at %.1f s %s", f->picture_title,
                    sim_time(f->drive->sim), f->unicode ? "\u25b2" : "^");
    else
        widget_text(top, 1, f->cols - 2, theme_attr(STYLE_VALUE), "%s: the whole drive",
                    f->picture_title);
    if (r.h < 5)
        return;
    /* The picture is drawn again only when the drive or the screen changed;
     * each frame puts it on the screen, the replay's place moved. */
    if (!picture_current(st, f, s, &r)) {
        if (!plot_begin(&st->plot, &st->canvas, &r, f->unicode, theme_corridor(), 0.0, per_col,
                        top_kmh, present))
            return;
        plot_schedule(&st->plot, s, true);
        plot_series(&st->plot, s->hist_t, s->hist_kmh, out, out != NULL ? s->hist_n : 0,
                    LAYER_ACTUAL, PLOT_HEAVY);
    }
    st->plot.present = present;
    plot_draw(&st->plot, false);
    draw_stretches(s, &st->plot, r.y + r.h);
    n = summary_lines(s, lines);
    for (int i = 0; i < n; i++) {
        int x, y, lw = SUMMARY_LABEL;

        if (side) {
            x = pw + 1;
            y = top + 2 + i;
        } else {
            x = (i / sum_rows) * (f->cols / 2) + 1;
            y = r.y + r.h + 1 + i % sum_rows;
        }
        widget_text(y, x, lw, theme_attr(STYLE_LABEL), "%s", lines[i][0]);
        widget_text(y, x + lw, (side ? SIDE_COLS : f->cols / 2) - lw - 1, theme_attr(STYLE_VALUE),
                    "%s", lines[i][1]);
    }
    if (s->failed != SIM_OK)
        widget_text(bottom - 1, 1, f->cols - 2, theme_attr(STYLE_BAR_ALARM), "%s",
                    sim_cause(s->sim));
}
