/*
 * frame.c - a frame of the dashboard's state (frame.h): read from it, never
 * written to it.
 */
#include <string.h>

#include "dash.h"
#include "frame.h"
#include "rate.h"
#include "recording.h"
#include "setup.h"
#include "sim.h"
#include "status.h"

/* The question of recovery's words, while it is asked. */
static void fill_recover(struct frame_recover *r, const struct dash_options *o)
{
    r->deck_name = o->recover->deck_name;
    r->schedule = status_schedule_label(sim_schedule_name(o->recover_setup->schedule));
    r->path = o->recover_path;
    r->stopped_s = (double)o->recover_k * o->recover->dt;
}

void frame_fill(struct dash_frame *f, const struct dash *d)
{
    memset(f, 0, sizeof *f);
    f->drive = &d->drive;
    f->drive_no = d->drive_no;
    f->deck_name = d->deck_name;
    f->schedule = status_schedule_label(d->schedule_name);
    f->yours = d->yours.cls;
    f->replay = d->opts->play != NULL;
    f->replay_s = dash_whole_length(d);
    f->ghost_t = d->ghost.t;
    f->ghost_kmh = d->ghost.kmh;
    f->ghost_n = d->ghost.n;
    f->picture = dash_whole_picture(d);
    f->picture_title = d->drive.ended ? status_end_reason(&d->drive) : "The recording";
    f->picture_marks_now = f->picture != NULL && f->picture != &d->drive;
    f->picture_all_s = dash_whole_span(d);
    dash_zoom_window(d, &f->picture_from_s, &f->picture_span_s);
    f->rate = rate_label(d->rate, d->unicode);
    f->paused = d->paused;
    f->lagging = d->lagging;
    f->layout = &d->layout;
    f->cols = d->cols;
    f->rows = d->rows;
    f->unicode = d->unicode;
    f->quit_armed = d->quit_armed;
    f->message = status_showing(&d->status, d->now);
    f->overlay = d->overlay;
    f->help_top = d->help_top;
    f->help_more = d->help_more;
    f->goto_text = d->goto_text;
    f->history = &d->history;
    if (d->overlay == OVERLAY_RECOVER)
        fill_recover(&f->recover, d->opts);
    f->fault_text = d->fault.text;
    f->fault_taking = d->fault.taking;
}
