/*
 * views.h - the dashboard's views: each draws its part of the screen from a
 * frame (frame.h), and views_draw draws them all.  A view reads the frame
 * and changes nothing of the drive's; what it keeps between frames (the
 * trace's canvas, the whole drive's picture as last drawn) is its own
 * drawing state, in struct views.
 */
#ifndef EVSIM_UI_VIEWS_H
#define EVSIM_UI_VIEWS_H

#include <stdbool.h>
#include <stddef.h>

#include "canvas.h"
#include "frame.h"
#include "layout.h"
#include "plot.h"
#include "session.h"
#include "sim.h"

/* The live trace's drawing. */
struct view_trace_state {
    struct canvas canvas;
    struct plot plot;
};

/* The whole drive's picture: drawn again only when the drive, the screen
 * or the time it shows changed, so it keeps what it was drawn of (and each
 * column's RMS deviation from the schedule, for the strip under it); and
 * each sample of the drive, judged once, inside its band or not. */
struct view_overview_state {
    struct canvas canvas;
    struct plot plot;
    struct {
        const struct session *s;     /* NULL: nothing drawn yet */
        unsigned long drive_no;
        size_t hist_n;
        struct rect r;
        bool unicode;
        double from_s, span_s;
    } drawn;
    double *off_kmh;                 /* each column's, or -1 where it has no samples */
    int off_cap;
    unsigned long judged_no;         /* the drive the judgements are of */
    unsigned char *judged;           /* each sample outside its band? */
    size_t judged_n, judged_cap;
};

struct views {
    struct view_trace_state trace;
    struct view_overview_state overview;
    /* The speed axis's top, found once for each schedule. */
    const struct sim_schedule *top_for;
    double top_kmh;
};

/* The screen from the frame: the title, the trace and the gauges (or the
 * whole drive), the status line and what is laid over them. */
void views_draw(const struct dash_frame *f, struct views *v);
void views_free(struct views *v);

/* Each view (view_NAME.c). */
void view_title(const struct dash_frame *f);
void view_trace(const struct dash_frame *f, struct view_trace_state *st, double top_kmh);
void view_gauges(const struct dash_frame *f);
void view_annunciators(const struct dash_frame *f);
void view_status(const struct dash_frame *f);
void view_overview(const struct dash_frame *f, struct view_overview_state *st, double top_kmh);
void view_summary(const struct dash_frame *f, const struct session *s, int y);
int view_summary_rows(int cols);
void view_help(const struct dash_frame *f);
void view_confirm(const struct dash_frame *f, const char *question);
void view_recover(const struct dash_frame *f);
void view_goto(const struct dash_frame *f);
void view_fault(const struct dash_frame *f);
void view_history(const struct dash_frame *f);
void view_too_small(const struct dash_frame *f);

/* How many of the help's lines do not fit a screen of rows (0 or less: it
 * all fits), so that the help's scrolling can be kept within them. */
int view_help_overflow(int rows);

#endif
