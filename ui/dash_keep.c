/*
 * dash_keep.c - the drive in the history of runs: a finished drive is kept
 * (who drove it, each driver's share, its totals and quality, and its
 * recording if saved whole), and a recording saved later is noted in its
 * row, so that the history can race it as a ghost.
 */
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>

#include "batch.h"
#include "dash.h"
#include "fail.h"
#include "history.h"
#include "session.h"
#include "status.h"

/* The history keeps recordings by their absolute paths. */
static void absolute(const char *path, char *out, size_t n)
{
    char buf[PATH_MAX];

    snprintf(out, n, "%s", realpath(path, buf) != NULL ? buf : path);
}

void dash_keep_drive(struct dash *d, const char *recording)
{
    char who[64], shares[200], rec[4096] = "", msg[sizeof d->status.text];
    struct fail note;

    if (d->opts->play != NULL || d->setup == NULL || d->history_id != 0
        || d->drive.failed != SIM_OK)
        return;
    session_owner(&d->drive, who, sizeof who);
    /* Each driver's share for the history, "" if one drove it all. */
    if (session_shares_text(&d->drive, shares, sizeof shares, sizeof shares - 1) < 2)
        shares[0] = '\0';
    if (recording != NULL)
        absolute(recording, rec, sizeof rec);
    fail_clear(&note);
    d->history_id = batch_keep("drive", d->setup, who, shares, 0, &d->drive.totals,
                               &d->drive.quality, rec, &note);
    /* What the history says (a drive kept pending, say) stays up longer. */
    status_clear(&d->status);
    if (note.n > 0) {
        fail_line_text(&note, 0, NULL, msg, sizeof msg);
        dash_say(d, "%s", msg);
        status_hold(&d->status, d->now, 6.0);
    }
}

void dash_keep_note_saved(struct dash *d)
{
    char err[FAIL_TEXT_MAX] = "", rec[4096];
    struct fail why;
    struct history *h;

    if (d->history_id == 0)
        return;
    /* A drive still pending has no row yet to note it in. */
    if (d->history_id == BATCH_PENDING) {
        dash_say(d, "the history does not know the recording: the drive is pending");
        return;
    }
    fail_clear(&why);
    h = history_open(NULL, HISTORY_WRITE, &why);
    absolute(d->saved_path, rec, sizeof rec);
    if (h == NULL || history_set_recording(h, d->history_id, rec, &why) != 0) {
        if (why.n > 0)
            fail_line_text(&why, 0, NULL, err, sizeof err);
        dash_say(d, "the history does not know the recording: %s", err);
    } else if (history_note(h)[0] != '\0') {
        dash_say(d, "%s", history_note(h));
    }
    history_close(h);
}
