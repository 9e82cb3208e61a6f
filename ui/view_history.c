/*
 * view_history.c - the history box: your drives of this deck and schedule
 * beside the controllers' runs, in the shape of the report's Table IV (the
 * best range each driver got, its change against yours, the RMS speed
 * deviation), as the history action gathered them (dash_history.c).
 */
#include <stdio.h>
#include <string.h>

#include "fit.h"
#include "frame.h"
#include "theme.h"
#include "views.h"
#include "widgets.h"

#define HISTORY_NAME_W 24            /* the driver column */

void view_history(const struct dash_frame *f)
{
    const struct dash_history_table *t = f->history;
    struct rect in = widget_box_centred(DASH_HISTORY_ROWS + 7, 76,
                                        "history: this deck and schedule", f->unicode);
    attr_t l = theme_attr(STYLE_LABEL), v = theme_attr(STYLE_VALUE);

    if (t->err[0] != '\0') {
        struct fit_line lines[DASH_HISTORY_ROWS + 6];
        int n = fit_wrap(t->err, in.w, lines, DASH_HISTORY_ROWS + 6);

        for (int i = 0; i < n && i < in.h; i++)
            widget_text(in.y + i, in.x, in.w, A_NORMAL, "%.*s", lines[i].len,
                        t->err + lines[i].from);
        return;
    }
    widget_text(in.y, in.x, in.w, l, "%-24s %4s %9s %8s %8s %5s", "driver", "runs", "range km",
                "change %", "rms km/h", "band");
    for (int i = 0; i < t->n; i++) {
        const struct dash_history_best *b = &t->rows[i];
        const char *mark = strcmp(b->kind, "run") == 0   ? " (run)"
                           : strcmp(b->kind, "now") == 0 ? " (now)"
                                                         : "";
        char name[64], label[96];

        /* Your drives as they are, the batch runs and those run now marked;
         * a name said shorter by rule, never cut, to fit its column. */
        fit_name(b->driver, HISTORY_NAME_W - (int)strlen(mark), name, sizeof name);
        snprintf(label, sizeof label, "%s%s", name, mark);
        widget_text(in.y + 1 + i, in.x, in.w, v, "%-24s %4d %9.1f %8s %8.2f %5d", label, b->runs,
                    b->range_km, "", b->rms_kmh, b->violations);
        if (t->base_km > 0.0)
            widget_text(in.y + 1 + i, in.x + 40, 8, v, "%+8.1f",
                        (b->range_km - t->base_km) / t->base_km * 100.0);
    }
    if (t->n == 0)
        widget_text(in.y + 1, in.x, in.w, A_NORMAL, "%s",
                    "nothing yet: finish a drive, or 'evsim run --controller micro:2'");
    widget_text(in.y + in.h - 3, in.x, in.w, theme_attr(STYLE_DIM),
                "The best range (distance per discharge) over whole schedules; change");
    widget_text(in.y + in.h - 2, in.x, in.w, theme_attr(STYLE_DIM),
                "against %s.  Unmarked: drives in the dashboard; (run): evsim",
                t->base != NULL ? t->base : "nobody yet");
    widget_text(in.y + in.h - 1, in.x, in.w, theme_attr(STYLE_DIM), "%s",
                "run's; (now): run as this opened, not kept.  Any key closes.");
}
