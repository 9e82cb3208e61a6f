/*
 * dash_history.c - the history view's table, gathered as it opens (h): your
 * drives of this deck and schedule beside the controllers' runs, each
 * driver's best, and the changes against yours (or the operator's), as the
 * report's Table IV sets them; the report's drivers the history has no run
 * of are run then.  view_history.c draws it.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dash.h"
#include "fail.h"
#include "history.h"
#include "scenario.h"
#include "session.h"
#include "setup.h"
#include "sim.h"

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

void dash_history_deck_hash(const struct dash *d, char out[17])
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

/* The one place the view runs a driver: over the drive's deck and
 * schedule, as `evsim run` would drive it.  True if it finished the
 * schedule, its totals and quality in tot and q. */
static bool run_driver(const struct dash *d, const struct sim_driver_spec *spec,
                       struct sim_totals *tot, struct sim_quality *q)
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
    *tot = res.tot;
    *q = res.q;
    scenario_result_free(&res);
    return ok;
}

/* A driver's row from the run made now: the range is the distance per
 * discharge, as the report's Table IV gives it. */
static void row_of(const struct sim_driver_spec *spec, const struct sim_totals *tot,
                   const struct sim_quality *q, struct dash_history_best *b)
{
    memset(b, 0, sizeof *b);
    sim_driver_describe(spec, b->driver, sizeof b->driver);
    snprintf(b->kind, sizeof b->kind, "now");
    b->runs = 1;
    b->range_km = tot->distance_km * 100.0 / tot->discharge_pct;
    b->rms_kmh = tot->rms_deviation_kmh;
    b->violations = q->violations;
}

/* The driver's run now, as an earlier opening of the view made it or
 * made now; NULL if it could not finish. */
static const struct dash_history_best *ran_now(struct dash *d, const struct sim_driver_spec *spec,
                                               const char *name)
{
    struct dash_ran *r;
    struct sim_totals tot;
    struct sim_quality q;

    for (int i = 0; i < d->n_ran; i++)
        if (strcmp(d->ran[i].name, name) == 0)
            return d->ran[i].ok ? &d->ran[i].row : NULL;
    if (d->n_ran == DASH_HISTORY_ROWS)
        return NULL;
    r = &d->ran[d->n_ran++];
    snprintf(r->name, sizeof r->name, "%s", name);
    r->ok = run_driver(d, spec, &tot, &q);
    if (!r->ok)
        return NULL;
    row_of(spec, &tot, &q, &r->row);
    return &r->row;
}

/* The report's drivers the history has no run of yet are run now, on this
 * deck and schedule (a tenth of a second for the FUDS), so that a fresh
 * install's view has them beside yours. */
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

void dash_history_open(struct dash *d)
{
    struct dash_history_table *t = &d->history;
    struct gather g = { t, d->schedule_name };
    struct history_filter f = { NULL, NULL, NULL, NULL, 500 };
    char hash[17];
    struct history *h;
    struct fail why;

    memset(t, 0, sizeof *t);
    fail_clear(&why);
    h = history_open(NULL, HISTORY_READ, &why);
    if (h != NULL) {
        dash_history_deck_hash(d, hash);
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

void dash_history_forget(struct dash *d)
{
    d->n_ran = 0;
}
