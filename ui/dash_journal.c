/*
 * dash_journal.c - the drive's journal: written as the drive goes, so that
 * a crash, a kill or a lost terminal leaves it to be recovered next time.
 * A journal that cannot be written stops, and the drive goes on without it.
 */
#include <stdbool.h>

#include "dash.h"
#include "fail.h"
#include "journal.h"
#include "recorder.h"
#include "recording.h"

/* The journal cannot be written: the drive goes on without it, and says so. */
static void journal_failed(struct dash *d, const char *why)
{
    dash_say(d, "the journal stopped (%s): a crash would lose this drive; s saves it", why);
    journal_close(d->journal, true);
    d->journal = NULL;
}

/* Not for replays: they are recordings already. */
void dash_journal_begin(struct dash *d)
{
    struct recording rec;
    struct fail fail;
    const char *why = "out of memory";   /* the recorder's failures; the journal says its own */

    if (d->journal == NULL || d->opts->play != NULL || d->setup == NULL)
        return;
    fail_clear(&fail);
    if (recorder_begin(&rec, RECORDING_DRIVE, d->setup, d->argc, d->argv, &fail) != 0
        || recorder_take_script(&rec, d->script_of, &fail) != 0
        || journal_open(d->journal, &rec, &why) != 0) {
        dash_say(d, "no journal for this drive (a crash would lose it): %s", why);
        d->journal = NULL;
    }
    recording_free(&rec);
}

void dash_journal_note(struct dash *d)
{
    const char *why;

    if (d->journal != NULL
        && journal_note(d->journal, &d->drive, d->now, dash_pace_held(d), &why) != 0)
        journal_failed(d, why);
}

void dash_journal_restart(struct dash *d)
{
    const char *why;

    if (d->journal != NULL && journal_restart(d->journal, &why) != 0)
        journal_failed(d, why);
}

/* The drive goes on in this process's journal; the old one has served. */
void dash_journal_anew(struct dash *d)
{
    if (d->journal == NULL)
        return;
    journal_close(d->journal, true);
    dash_journal_begin(d);
}

void dash_journal_close(struct dash *d, bool served)
{
    if (d->journal != NULL)
        journal_close(d->journal, served);
}
