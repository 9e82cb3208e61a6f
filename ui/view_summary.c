/*
 * view_summary.c - the drive's summary under its whole picture: a figure
 * a line (who drove it, time and distance, energy, cost, the speed's
 * deviation, the band, SAE J2951's ratings), in as many columns as the
 * screen has 40 columns for, each figure in the longest of its forms that
 * fits its column, so that none is cut (docs/design.md §14 for the band).
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "fit.h"
#include "frame.h"
#include "session.h"
#include "theme.h"
#include "views.h"
#include "widgets.h"

#define SUMMARY_COL_W 40             /* a column: a label, its value and a gap */
#define SUMMARY_COLS_MAX 4
#define SUMMARY_LABEL_W 10           /* "driven by" and a space */
#define SUMMARY_LINES 11
#define SUMMARY_FORMS 4

struct summary_line {
    const char *label;
    char form[SUMMARY_FORMS][96];    /* the value, longest first */
    int n;
};

static void add_form(struct summary_line *l, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

static void add_form(struct summary_line *l, const char *fmt, ...)
{
    va_list ap;

    if (l->n == SUMMARY_FORMS)
        return;
    va_start(ap, fmt);
    vsnprintf(l->form[l->n++], sizeof l->form[0], fmt, ap);
    va_end(ap);
}

/* Who drove it, most first: every driver whole as far as they fit, then
 * fewer of them ("+2 more"), then the first's name said shorter. */
static void driven_by(const struct session *s, int width, struct summary_line *l)
{
    struct session_share sh[8];
    int n = session_shares(s, sh, 8);
    char name[64], more[24] = "";

    session_shares_text(s, l->form[l->n++], sizeof l->form[0], (size_t)width);
    if (n == 0)
        return;
    if (n > 1)
        snprintf(more, sizeof more, ", +%d more", n - 1);
    fit_name(sh[0].who, width - (int)strlen(more) - 6, name, sizeof name);
    add_form(l, "%s %.0f %%%s", name, 100.0 * sh[0].share, more);
}

static int summary_lines(const struct session *s, int width, struct summary_line *lines)
{
    const struct sim_totals *t = &s->totals;
    const struct sim_quality *q = &s->quality;
    struct summary_line *l = lines;

    memset(lines, 0, SUMMARY_LINES * sizeof *lines);
    l->label = "driven by";
    driven_by(s, width, l++);
    l->label = "time";
    add_form(l++, "%.1f s, %.3f km", t->time_s, t->distance_km);
    l->label = "battery";
    add_form(l, "%.3f kWh, %.1f %% used", t->battery_kwh, t->discharge_pct);
    add_form(l++, "%.3f kWh", t->battery_kwh);
    l->label = "motor";
    add_form(l, "%.3f kWh, engine %.3f kWh", t->motor_kwh, t->engine_kwh);
    add_form(l, "%.3f kWh, engine %.3f", t->motor_kwh, t->engine_kwh);
    add_form(l++, "%.3f kWh", t->motor_kwh);
    l->label = "cost";
    add_form(l, "$%.4f/km, fuel $%.4f", t->electric_cost_per_km, t->fuel_cost_per_km);
    add_form(l++, "$%.4f/km", t->electric_cost_per_km + t->fuel_cost_per_km);
    l->label = "off by";
    add_form(l, "rms %.2f, max %.1f km/h", t->rms_deviation_kmh, t->max_deviation_kmh);
    add_form(l++, "rms %.2f, max %.1f", t->rms_deviation_kmh, t->max_deviation_kmh);
    /* The band as everywhere else: violations, their seconds; and on a line
     * of its own how long and how far the car was behind it at full power,
     * which the report's rule excuses, so that no violations cannot read as
     * a schedule kept. */
    l->label = "band";
    add_form(l, "%d out, %.1f s", q->violations, q->violation_s);
    add_form(l++, "%d out, %.0f s", q->violations, q->violation_s);
    l->label = "behind";
    add_form(l, "%.0f s at full power, %.1f km/h", q->excused_s, q->excused_kmh);
    add_form(l, "%.0f s flat out, %.1f km/h", q->excused_s, q->excused_kmh);
    add_form(l++, "%.0f s, %.1f km/h", q->excused_s, q->excused_kmh);
    l->label = "J2951 %";
    if (isfinite(q->eer))
        add_form(l++, "ER %+.1f DR %+.1f EER %+.1f", q->er, q->dr, q->eer);
    else
        add_form(l++, "ER %+.1f DR %+.1f EER none", q->er, q->dr);
    l->label = "J2951";
    add_form(l++, "ASCR %+.1f %%, IWR %+.1f %%", q->ascr, q->iwr);
    l->label = "RMSSE";
    add_form(l, "%.2f km/h (J2951's)", q->rmsse_kmh);
    add_form(l++, "%.2f km/h", q->rmsse_kmh);
    return (int)(l - lines);
}

/* The columns the summary is laid in on a screen cols wide. */
static int columns_for(int cols)
{
    int n = cols / SUMMARY_COL_W;

    return n < 1 ? 1 : n > SUMMARY_COLS_MAX ? SUMMARY_COLS_MAX : n;
}

int view_summary_rows(int cols)
{
    int n = columns_for(cols);

    return (SUMMARY_LINES + n - 1) / n;
}

void view_summary(const struct dash_frame *f, const struct session *s, int y)
{
    struct summary_line lines[SUMMARY_LINES];
    int ncol = columns_for(f->cols), rows = view_summary_rows(f->cols);
    int cw = f->cols / ncol, vw = cw - SUMMARY_LABEL_W - 2;
    int n = summary_lines(s, vw, lines);

    for (int i = 0; i < n; i++) {
        const char *forms[SUMMARY_FORMS];
        int x = (i / rows) * cw + 1, row = y + i % rows;

        for (int k = 0; k < lines[i].n; k++)
            forms[k] = lines[i].form[k];
        widget_text(row, x, SUMMARY_LABEL_W, theme_attr(STYLE_LABEL), "%s", lines[i].label);
        widget_text(row, x + SUMMARY_LABEL_W, vw, theme_attr(STYLE_VALUE), "%s",
                    fit_first(vw, forms, (size_t)lines[i].n));
    }
}
