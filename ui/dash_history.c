/*
 * dash_history.c - the dashboard and the history of runs: a finished drive
 * is kept, with its recording once saved; the history view sets your drives
 * of this deck and schedule beside the controllers' runs, in the shape of
 * the report's Table IV (the best range each driver got, its change against
 * yours, the RMS speed deviation); and a ghost - a recording played in
 * advance - races you on the trace.
 */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "batch.h"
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
#include "theme.h"
#include "widgets.h"

bool dash_saved_whole(const struct dash *d)
{
    return d->saved_path[0] != '\0'
           && d->saved_events == (long)d->drive.n_events + (d->drive.ended ? 1 : 0);
}

static void absolute(const char *path, char *out, size_t n)
{
    char buf[PATH_MAX];

    snprintf(out, n, "%s", realpath(path, buf) != NULL ? buf : path);
}

void dash_keep_drive(struct dash *d)
{
    char who[64], shares[200], rec[4096] = "", msg[sizeof d->status.text];
    struct fail note;

    if (d->opts->play != NULL || d->setup == NULL || d->history_id != 0 || d->drive.failed != SIM_OK)
        return;
    session_owner(&d->drive, who, sizeof who);
    /* Each driver's share for the history, "" if one drove it all. */
    if (session_shares_text(&d->drive, shares, sizeof shares, sizeof shares - 1) < 2)
        shares[0] = '\0';
    if (dash_saved_whole(d))
        absolute(d->saved_path, rec, sizeof rec);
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

void dash_note_saved(struct dash *d)
{
    char err[FAIL_TEXT_MAX], rec[4096];
    struct fail why;
    struct history *h;

    if (d->history_id == 0)
        return;
    fail_clear(&why);
    /* A drive still pending has no row yet to note it in. */
    if (d->history_id == BATCH_PENDING) {
        dash_say(d, "the history does not know the recording: the drive is pending");
        return;
    }
    h = history_open(NULL, HISTORY_WRITE, &why);
    absolute(d->saved_path, rec, sizeof rec);
    if (h == NULL || history_set_recording(h, d->history_id, rec, &why) != 0) {
        err[0] = '\0';
        if (why.n > 0)
            fail_line_text(&why, 0, NULL, err, sizeof err);
        dash_say(d, "the history does not know the recording: %s", err);
    }
    else if (history_note(h)[0] != '\0')
        dash_say(d, "%s", history_note(h));
    history_close(h);
}

/* The runs being gathered for the history view. */
struct gather {
    struct dash_history_table *t;
    const char *schedule;
};

/* You first, then the drivers in the core's table's order, then the
 * schedule-follower: a row's driver is the name its class gives. */
static int driver_order(const char *who)
{
    const struct sim_driver_class *c;
    size_t i;

    if (strcmp(who, "you") == 0)
        return 0;
    for (i = 0; (c = sim_driver_class_at(i)) != NULL; i++) {
        struct sim_driver_spec spec = { .cls = c, .variant = c->shown[0] };
        char name[64];
        size_t n;

        /* "micro 2" is the micro's; the name up to its variant says. */
        sim_driver_describe(&spec, name, sizeof name);
        n = c->variant_max > 0 && strrchr(name, ' ') != NULL ? (size_t)(strrchr(name, ' ') - name)
                                                             : strlen(name);
        if (strncmp(who, name, n) == 0)
            return (int)i + 1;
    }
    return strcmp(who, "schedule") == 0 ? (int)i + 1 : (int)i + 2;
}

static void gather_run(void *ctx, const struct history_run *r)
{
    struct gather *g = ctx;
    struct dash_history_table *t = g->t;
    struct dash_history_best *b = NULL;

    if (strcmp(r->schedule, g->schedule) != 0 || strcmp(r->end, "schedule") != 0)
        return;
    /* A driver's drives and its batch runs are rows of their own. */
    for (int i = 0; i < t->n; i++)
        if (strcmp(t->rows[i].driver, r->driver) == 0 && strcmp(t->rows[i].kind, r->kind) == 0)
            b = &t->rows[i];
    if (b == NULL) {
        if (t->n == DASH_HISTORY_ROWS)
            return;
        b = &t->rows[t->n++];
        memset(b, 0, sizeof *b);
        snprintf(b->driver, sizeof b->driver, "%s", r->driver);
        snprintf(b->kind, sizeof b->kind, "%s", r->kind);
    }
    /* The best run's figures, the first's until one goes further (a drive
     * that went nowhere still shows how it drove). */
    b->runs++;
    if (b->runs == 1 || r->range_km > b->range_km) {
        b->range_km = r->range_km;
        b->rms_kmh = r->rms_kmh;
        b->violations = r->violations;
    }
}

static int by_driver(const void *a, const void *b)
{
    const struct dash_history_best *x = a, *y = b;
    int ox = driver_order(x->driver), oy = driver_order(y->driver);

    return ox != oy ? ox - oy : strcmp(x->driver, y->driver);
}

/* The hash of the deck being driven, which the history knows it by. */
static void deck_hash(const struct dash *d, char out[17])
{
    history_deck_hash(d->setup != NULL ? d->setup->deck.text : "",
                      d->setup != NULL ? d->setup->deck.len : 0, out);
}

/* The longest schedule the view runs the controllers over as it opens. */
#define RUN_NOW_MAX_S 3600.0

/* Has the table a row of this driver's? */
static bool has_row(const struct dash_history_table *t, const char *driver)
{
    for (int i = 0; i < t->n; i++)
        if (strcmp(t->rows[i].driver, driver) == 0)
            return true;
    return false;
}

/* One driver over the drive's deck and schedule, as `evsim run` would
 * drive it: its row, or false if it could not finish. */
static bool run_now(const struct dash *d, const struct sim_driver_spec *spec,
                    struct dash_history_best *b)
{
    struct scenario sc = {
        .name = d->deck_name,
        .cfg = d->drive.deck,
        .schedule = d->drive.schedule,
        .dt = 1.0 / SIM_SAMPLE_HZ,
        .driver = *spec,
        .states = SIM_STAGE_DECK,
        .fit_stage = true,
        .judge = true,
    };
    struct scenario_result res;
    struct fail why;
    bool ok;

    fail_clear(&why);
    ok = scenario_run(&sc, &res, &why) == 0 && res.tot.end == SIM_END_SCHEDULE
         && res.tot.discharge_pct > 0.0;
    if (ok) {
        memset(b, 0, sizeof *b);
        sim_driver_describe(spec, b->driver, sizeof b->driver);
        snprintf(b->kind, sizeof b->kind, "now");
        b->runs = 1;
        b->range_km = res.tot.distance_km * 100.0 / res.tot.discharge_pct;
        b->rms_kmh = res.tot.rms_deviation_kmh;
        b->violations = res.q.violations;
    }
    scenario_result_free(&res);
    return ok;
}

/* The report's drivers the history has no run of yet are run now, on this
 * deck and schedule (a tenth of a second for the FUDS), so that a fresh
 * install's view has them beside yours. */
/* The driver's run now, as an earlier opening of the view made it or
 * made now; NULL if it could not finish. */
static const struct dash_history_best *ran_now(struct dash *d, const struct sim_driver_spec *spec,
                                               const char *name)
{
    struct dash_ran *r;

    for (int i = 0; i < d->n_ran; i++)
        if (strcmp(d->ran[i].name, name) == 0)
            return d->ran[i].ok ? &d->ran[i].row : NULL;
    if (d->n_ran == DASH_HISTORY_ROWS)
        return NULL;
    r = &d->ran[d->n_ran++];
    snprintf(r->name, sizeof r->name, "%s", name);
    r->ok = run_now(d, spec, &r->row);
    return r->ok ? &r->row : NULL;
}

static void run_missing(struct dash *d, struct dash_history_table *t)
{
    const struct sim_driver_class *c;
    int passes = d->drive.deck->schedule.repeat;

    if (passes < 1 || sim_schedule_duration(d->drive.schedule) * passes > RUN_NOW_MAX_S)
        return;
    for (size_t i = 0; (c = sim_driver_class_at(i)) != NULL && t->n < DASH_HISTORY_ROWS; i++) {
        for (int k = 0; k < SIM_DRIVER_SHOWN_MAX && c->arg == NULL && t->n < DASH_HISTORY_ROWS;
             k++) {
            struct sim_driver_spec spec = { .cls = c, .variant = c->shown[k] };
            const struct dash_history_best *row;
            char name[64];

            if (k > 0 && c->shown[k] == 0)
                break;
            sim_driver_describe(&spec, name, sizeof name);
            if (!has_row(t, name) && (row = ran_now(d, &spec, name)) != NULL)
                t->rows[t->n++] = *row;
        }
    }
}

/* The row the changes are measured against: the best of DRIVER's drives. */
static void base_row(struct dash_history_table *t, const char *driver, const char *name)
{
    for (int i = 0; i < t->n; i++)
        if (strcmp(t->rows[i].driver, driver) == 0 && t->rows[i].range_km > t->base_km) {
            t->base_km = t->rows[i].range_km;
            t->base = name;
        }
}

void dash_open_history(struct dash *d)
{
    struct dash_history_table *t = &d->history;
    struct gather g = { t, d->schedule_name };
    struct history_filter f = { NULL, NULL, NULL, NULL, 500 };
    char hash[17];
    struct history *h;
    struct fail why;

    memset(t, 0, sizeof *t);
    d->overlay = OVERLAY_HISTORY;
    fail_clear(&why);
    h = history_open(NULL, HISTORY_READ, &why);
    if (h != NULL) {
        deck_hash(d, hash);
        f.deck_hash = hash;
        if (history_list(h, &f, gather_run, &g, &why) != 0)
            t->n = 0;
        history_close(h);
    }
    if (why.n > 0) {
        fail_line_text(&why, 0, NULL, t->err, sizeof t->err);
        if (h == NULL)
            return;
    }
    if (t->err[0] == '\0')
        run_missing(d, t);
    qsort(t->rows, (size_t)t->n, sizeof t->rows[0], by_driver);
    /* The report's Table IV measures range against its operator: here,
     * you where you have driven the schedule, else the simulated operator. */
    base_row(t, "you", "yours");
    if (t->base == NULL)
        base_row(t, "operator", "the operator's");
}

void dash_ghost_free(struct dash *d)
{
    free(d->ghost_t);
    free(d->ghost_kmh);
    d->ghost_t = d->ghost_kmh = NULL;
    d->ghost_n = 0;
}

/* Play the recording at path through to its end, keeping its speeds. */
static bool play_ghost(struct dash *d, const char *path, const char *name)
{
    struct recording rec;
    struct run_setup setup;
    struct scenario_result res;
    struct scenario sc;
    struct recording_result got;
    struct fail why;
    const struct session *s;
    int rc;

    fail_clear(&why);
    rc = recorder_load(path, &rec, &why);
    if (rc == 0 && (rec.kind != RECORDING_DRIVE || recorder_setup(&rec, &setup, &why) != 0)) {
        recording_free(&rec);
        rc = 1;
    }
    if (rc != 0) {
        dash_say(d, "cannot race %s: not a dashboard drive this evsim can play", path);
        return false;
    }
    if (strcmp(sim_schedule_name(setup.schedule), d->schedule_name) != 0) {
        dash_say(d, "the ghost drove %s, not %s",
                 status_schedule_label(sim_schedule_name(setup.schedule)),
                 status_schedule_label(d->schedule_name));
        setup_free(&setup);
        recording_free(&rec);
        return false;
    }
    memset(&sc, 0, sizeof sc);
    sc.name = setup.deck.name;
    sc.cfg = &setup.deck.cfg;
    sc.schedule = setup.schedule;
    sc.dt = setup.dt;
    sc.states = setup.states;
    sc.replay = true;
    sc.play = rec.events;
    sc.n_play = rec.n_events;
    sc.play_stop = rec.stopped && rec.has_result ? rec.result.increments : 0;
    sc.keep_session = true;
    if (scenario_run(&sc, &res, &why) != 0) {
        char cause[FAIL_TEXT_MAX] = "";

        if (why.n > 0)
            fail_line_text(&why, 0, NULL, cause, sizeof cause);
        dash_say(d, "cannot race %s: played again it stops at t = %.1f s (%s)", name, res.end_s,
                 cause);
        scenario_result_free(&res);
        setup_free(&setup);
        recording_free(&rec);
        return false;
    }
    s = res.session;
    recording_result_of(s->k, &s->totals, s->trace_hash, &got);
    dash_ghost_free(d);
    d->ghost_t = s->hist_t;
    d->ghost_kmh = s->hist_kmh;
    d->ghost_n = s->hist_n;
    res.session->hist_t = res.session->hist_kmh = NULL;
    scenario_result_free(&res);
    /* The ghost is the drive played again; a changed evsim may drive it
     * otherwise than it went. */
    if (rec.has_result && !recording_same_result(&rec.result, &got))
        dash_say(d, "racing %s (g to drop it); made by evsim %s, it no longer drives as "
                    "it went", name, rec.version);
    else
        dash_say(d, "racing %s (g to drop it)", name);
    setup_free(&setup);
    recording_free(&rec);
    return true;
}

bool dash_load_ghost(struct dash *d, const char *path)
{
    const char *slash = strrchr(path, '/');

    return play_ghost(d, path, slash != NULL ? slash + 1 : path);
}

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

bool dash_ghost_best(struct dash *d)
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
    deck_hash(d, hash);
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
    return play_ghost(d, p.path, "your best");
}
