/*
 * dash_restart.c - the drive again from the start (r): a replay plays
 * again as recorded; a drive starts anew, yours, at the wall clock's pace,
 * with a recording and a row in the history of its own.
 */
#include <stdio.h>

#include "dash.h"
#include "rate.h"
#include "session.h"
#include "sim.h"

void dash_restart(struct dash *d)
{
    char saved[sizeof d->saved_path + 16] = "";

    /* The drive just saved is named before the new one's message. */
    if (d->saved_path[0] != '\0' && dash_save_current(d))
        snprintf(saved, sizeof saved, "saved to %s; ", d->saved_path);
    if ((d->opts->play != NULL ? session_restart(&d->drive) : session_new_drive(&d->drive))
        != SIM_OK) {
        dash_say(d, "cannot restart: out of memory");
        return;
    }
    d->drive_no++;
    d->zoom.from_s = d->zoom.span_s = 0.0;
    dash_journal_restart(d);
    d->owed = 0.0;
    d->overlay = OVERLAY_NONE;
    if (d->opts->play != NULL) {
        dash_say(d, "from the start");
        return;
    }
    d->saved_path[0] = '\0';
    d->saved_events = -1;
    d->history_id = 0;
    d->rate = RATE_ONE;
    d->paused = false;
    dash_say(d, "%sa new drive: you drive, at %s (? lists who can take the wheel)", saved,
             rate_label(d->rate, d->unicode));
}
