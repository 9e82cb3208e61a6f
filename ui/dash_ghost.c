/*
 * dash_ghost.c - a ghost to race: another drive of this schedule, a
 * recording played in advance, whose speed the trace draws dashed beside
 * yours (--ghost FILE, or g for your best saved drive).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dash.h"
#include "fail.h"
#include "history.h"
#include "recorder.h"
#include "recording.h"
#include "scenario.h"
#include "session.h"
#include "setup.h"
#include "sim.h"
#include "status.h"

void dash_ghost_free(struct dash *d)
{
    free(d->ghost.t);
    free(d->ghost.kmh);
    d->ghost.t = d->ghost.kmh = NULL;
    d->ghost.n = 0;
}

/* The recording at path and its setup, if this evsim plays it: a drive,
 * or a run by whoever drove it. */
static bool ghost_read(const char *path, struct recording *rec, struct run_setup *setup)
{
    struct fail why;
    int rc;

    fail_clear(&why);
    rc = recorder_load(path, rec, &why);
    if (rc == 0 && recorder_setup(rec, setup, &why) != 0) {
        recording_free(rec);
        rc = 1;
    }
    return rc == 0;
}

/* The one place a ghost is run: the recording played through to its end
 * (dash_play.c) on the vehicle and schedule of its own setup; 0, or why
 * not. */
static int ghost_run(const struct run_setup *setup, const struct recording *rec,
                     struct scenario_result *res, struct fail *why)
{
    return dash_play_recording(setup, rec, res, why);
}

/* The ghost's speeds from the drive played again, and what to say of it:
 * a changed evsim may drive it otherwise than it went. */
static void ghost_take(struct dash *d, const struct recording *rec, struct session *s,
                       const char *name)
{
    struct recording_result got;

    recording_result_of(s->k, &s->totals, s->trace_hash, &got);
    dash_ghost_free(d);
    d->ghost.t = s->hist_t;
    d->ghost.kmh = s->hist_kmh;
    d->ghost.n = s->hist_n;
    s->hist_t = s->hist_kmh = NULL;
    if (rec->has_result && !recording_same_result(&rec->result, &got))
        dash_say(d, "racing %s (g to drop it); made by evsim %s, it no longer drives as "
                    "it went", name, rec->version);
    else
        dash_say(d, "racing %s (g to drop it)", name);
}

/* Race the recording at path, named name on the status line. */
static bool ghost_play(struct dash *d, const char *path, const char *name)
{
    struct recording rec;
    struct run_setup setup;
    struct scenario_result res;
    struct fail why;
    bool ok = false;

    if (!ghost_read(path, &rec, &setup)) {
        dash_say(d, "cannot race %s: not a recording this evsim can play", path);
        return false;
    }
    fail_clear(&why);
    if (strcmp(sim_schedule_name(setup.schedule), d->schedule_name) != 0) {
        dash_say(d, "the ghost drove %s, not %s",
                 status_schedule_label(sim_schedule_name(setup.schedule)),
                 status_schedule_label(d->schedule_name));
    } else if (ghost_run(&setup, &rec, &res, &why) != 0) {
        char cause[FAIL_TEXT_MAX] = "";

        if (why.n > 0)
            fail_line_text(&why, 0, NULL, cause, sizeof cause);
        dash_say(d, "cannot race %s: played again it stops at t = %.1f s (%s)", name, res.end_s,
                 cause);
        scenario_result_free(&res);
    } else {
        ghost_take(d, &rec, res.session, name);
        scenario_result_free(&res);
        ok = true;
    }
    setup_free(&setup);
    recording_free(&rec);
    return ok;
}

bool dash_ghost_load(struct dash *d, const char *path)
{
    const char *slash = strrchr(path, '/');

    return ghost_play(d, path, slash != NULL ? slash + 1 : path);
}

/* The best of your drives the history has a recording of. */
struct pick {
    const char *schedule;
    double rms;
    char path[4096];
};

static void pick_best(void *ctx, const struct history_run *r)
{
    struct pick *p = ctx;

    if (strcmp(r->driver, "you") != 0 || r->recording[0] == '\0'
        || strcmp(r->schedule, p->schedule) != 0 || strcmp(r->end, "schedule") != 0)
        return;
    if (p->path[0] == '\0' || r->rms_kmh < p->rms) {
        p->rms = r->rms_kmh;
        snprintf(p->path, sizeof p->path, "%s", r->recording);
    }
}

static bool ghost_best(struct dash *d)
{
    struct history_filter f = { NULL, NULL, NULL, "you", 500 };
    struct pick p;
    char err[FAIL_TEXT_MAX] = "", hash[17];
    struct fail why;
    struct history *h;

    fail_clear(&why);
    h = history_open(NULL, HISTORY_READ, &why);
    if (why.n > 0)
        fail_line_text(&why, 0, NULL, err, sizeof err);
    memset(&p, 0, sizeof p);
    p.schedule = d->schedule_name;
    if (h == NULL || d->setup == NULL) {
        dash_say(d, "no history: %s", h == NULL ? err : "this drive has no deck to match");
        history_close(h);
        return false;
    }
    dash_history_deck_hash(d, hash);
    f.deck_hash = hash;
    if (history_list(h, &f, pick_best, &p, &why) != 0) {
        history_close(h);
        fail_line_text(&why, why.n - 1, NULL, err, sizeof err);
        dash_say(d, "cannot read the history: %s", err);
        return false;
    }
    history_close(h);
    if (p.path[0] == '\0') {
        dash_say(d, "no saved drive of yours over this deck and schedule to race yet");
        return false;
    }
    return ghost_play(d, p.path, "your best");
}

void dash_ghost_toggle(struct dash *d)
{
    if (d->ghost.n > 0) {
        dash_ghost_free(d);
        dash_say(d, "no ghost");
    } else {
        ghost_best(d);
    }
}
