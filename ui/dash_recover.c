/*
 * dash_recover.c - a drive a crash or a kill cut short, offered as the
 * dashboard opens: recovered (its journal's drive replayed to where it
 * stopped, paused there for you to drive on) or discarded.
 */
#include <errno.h>
#include <string.h>
#include <unistd.h>

#include "dash.h"
#include "recording.h"
#include "session.h"
#include "setup.h"
#include "sim.h"

void dash_recover(struct dash *d)
{
    const struct dash_options *o = d->opts;
    const struct run_setup *rs = o->recover_setup;
    struct session *s = &d->drive;

    session_stop(s);
    d->drive_no++;
    dash_history_forget(d);   /* its deck and schedule may be others */
    if (session_start(s, &rs->deck.cfg, rs->schedule, rs->dt) != SIM_OK) {
        dash_say(d, "cannot recover the drive: its vehicle does not build");
        return;
    }
    /* As the drive it takes over: a controller that fails hands back. */
    s->forgiving = true;
    session_play(s, o->recover->events, o->recover->n_events);
    while (!s->ended && s->k < o->recover_k)
        session_step(s);
    session_play(s, NULL, 0);
    session_update_quality(s);
    d->setup = rs;
    d->script_of = o->recover;
    d->argc = o->recover->argc;
    d->argv = (const char *const *)o->recover->argv;
    d->deck_name = rs->deck.name;
    d->schedule_name = sim_schedule_name(rs->schedule);
    d->paused = true;
    d->owed = 0.0;
    dash_journal_anew(d);
    unlink(o->recover_path);
    dash_pace_notice(d);
    dash_say(d, "recovered at %.1f s, paused: p drives on", sim_time(s->sim));
}

void dash_recover_discard(struct dash *d)
{
    if (unlink(d->opts->recover_path) == 0)
        dash_say(d, "the cut-short drive is discarded");
    else
        dash_say(d, "cannot discard %s: %s", d->opts->recover_path, strerror(errno));
}
