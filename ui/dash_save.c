/*
 * dash_save.c - the drive saved as a recording (s): in the current
 * directory unless saved before, written whole or not at all, and noted in
 * the history's row of the drive.
 */
#include <stdbool.h>
#include <time.h>

#include "dash.h"
#include "fail.h"
#include "recorder.h"
#include "recording.h"
#include "session.h"

bool dash_save_current(const struct dash *d)
{
    return d->saved_path[0] != '\0'
           && d->saved_events == (long)d->drive.n_events + (d->drive.ended ? 1 : 0);
}

bool dash_save_unsaved(const struct dash *d)
{
    return d->opts->play == NULL && d->drive.stepped && !dash_save_current(d);
}

/* A new drive's recording is named by when it was saved. */
static void name_recording(struct dash *d)
{
    time_t now = time(NULL);
    struct tm tm;

    localtime_r(&now, &tm);
    strftime(d->saved_path, sizeof d->saved_path, "evsim-drive-%Y%m%d-%H%M%S.evrec", &tm);
}

bool dash_save_drive(struct dash *d)
{
    struct recording rec;
    struct fail fail;
    const char *why;

    if (d->opts->play != NULL) {
        dash_say(d, "this is a recording already: %s", d->opts->play_file);
        return false;
    }
    if (d->setup == NULL) {
        dash_say(d, "this drive cannot be saved");
        return false;
    }
    if (d->saved_path[0] == '\0')
        name_recording(d);
    fail_clear(&fail);
    if (recorder_begin(&rec, RECORDING_DRIVE, d->setup, d->argc, d->argv, &fail) != 0
        || recorder_take_script(&rec, d->script_of, &fail) != 0
        || recorder_take_session(&rec, &d->drive, &fail) != 0) {
        recording_free(&rec);
        dash_say(d, "cannot save: out of memory");
        return false;
    }
    if (recorder_save(&rec, d->saved_path, &why) != 0) {
        dash_say(d, "cannot save %s: %s", d->saved_path, why);
        recording_free(&rec);
        return false;
    }
    recording_free(&rec);
    d->saved_events = (long)d->drive.n_events + (d->drive.ended ? 1 : 0);
    dash_say(d, "saved to %s (evsim replay plays it back)", d->saved_path);
    dash_keep_note_saved(d);
    return true;
}
