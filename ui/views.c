/*
 * views.c - the screen drawn from a frame (views.h): the views in their
 * places, the whole drive's picture where the trace would be once it is
 * asked for, and at most one thing laid over them.
 */
#include <stdlib.h>

#include <curses.h>

#include "canvas.h"
#include "frame.h"
#include "plot.h"
#include "views.h"

/* The speed axis's top for the drive's schedule, found once for each. */
static double top_kmh(struct views *v, const struct sim_schedule *schedule)
{
    if (v->top_for != schedule) {
        v->top_for = schedule;
        v->top_kmh = plot_top_kmh(schedule);
    }
    return v->top_kmh;
}

/* What is laid over the dashboard; the end has nothing over its picture. */
static void draw_overlay(const struct dash_frame *f)
{
    switch (f->overlay) {
    case OVERLAY_HELP:
        view_help(f);
        break;
    case OVERLAY_CONFIRM_QUIT:
        view_confirm(f, "Quit?  s saves first, y quits without saving, any other key goes back");
        break;
    case OVERLAY_CONFIRM_RESTART:
        view_confirm(f, "Start again?  s saves first, y starts over, any other key goes back");
        break;
    case OVERLAY_RECOVER:
        view_recover(f);
        break;
    case OVERLAY_HISTORY:
        view_history(f);
        break;
    case OVERLAY_GOTO:
        view_goto(f);
        break;
    case OVERLAY_FAULT:
        view_fault(f);
        break;
    case OVERLAY_END:
    case OVERLAY_NONE:
        break;
    }
}

void views_draw(const struct dash_frame *f, struct views *v)
{
    erase();
    if (f->layout->too_small) {
        view_too_small(f);
        refresh();
        return;
    }
    view_title(f);
    if (f->picture != NULL) {
        view_overview(f, &v->overview, top_kmh(v, f->drive->schedule));
    } else {
        view_trace(f, &v->trace, top_kmh(v, f->drive->schedule));
        view_gauges(f);
        view_annunciators(f);
    }
    view_status(f);
    draw_overlay(f);
    refresh();
}

void views_free(struct views *v)
{
    canvas_free(&v->trace.canvas);
    plot_free(&v->trace.plot);
    canvas_free(&v->overview.canvas);
    plot_free(&v->overview.plot);
    free(v->overview.judged);
    free(v->overview.off_kmh);
}
