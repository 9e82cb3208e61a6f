/*
 * scenario.c - one run of a vehicle over a schedule (scenario.h): by the
 * core alone (sim_drive) when the schedule or one of the core's controllers
 * drives, or through a session when a recording is played back or a
 * controller of the user's own drives, so that every command it gives is
 * kept for a recording of the run.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "fail.h"
#include "scenario.h"
#include "session.h"

int scenario_driver_failed(const char *prefix, const struct sim_driver_fault *f,
                           struct fail *why)
{
    return fail_add(why, f->kind == SIM_FAULT_CONTROLLER ? EXIT_BAD_INPUT : 1, "", "%s%s", prefix,
                    f->text);
}

/* A run whose increments are counted and hashed. */
struct counted {
    const struct scenario *sc;
    struct scenario_result *out;
};

/* The increment counted and hashed, then the caller's. */
static void count_record(void *ctx, const struct sim_record *r)
{
    struct counted *c = ctx;

    c->out->increments++;
    c->out->trace_hash = session_hash_record(c->out->trace_hash, r);
    if (c->sc->each != NULL)
        c->sc->each(c->sc->ctx, r);
}

/* The core's controllers, or the schedule followed backward-facing. */
static int run_sim(const struct scenario *sc, const struct sim_config *cfg, int states,
                   struct scenario_result *out, struct fail *why)
{
    struct sim *s;
    struct sim_driver *drv = NULL;
    struct counted counted = { sc, out };
    sim_record_fn each = sc->hash ? count_record : sc->each;
    enum sim_status st = sim_create(cfg, sc->schedule, &s);
    int rc = 0;

    if (st != SIM_OK)
        return fail_add(why, 1, "", "%s: cannot build the vehicle's models (%s)", sc->name,
                        st == SIM_ENOMEM ? "out of memory" : "a map is not a table");
    if (sc->judge)
        sim_judge(s);
    if (sc->driver.cls != NULL
        && (st = sim_driver_create(&sc->driver, s, states, &drv, NULL)) != SIM_OK) {
        rc = fail_add(why, 1, "", "%s: cannot create the controller (%s)", sc->name,
                      st == SIM_ENOMEM    ? "out of memory"
                      : st == SIM_ENUMERIC ? sim_cause(s)
                                           : "no such controller");
        sim_free(s);
        return rc;
    }
    if (sc->started != NULL)
        sc->started(sc->ctx, drv != NULL ? sim_driver_name(drv) : "", false);
    out->increments = 0;
    out->trace_hash = SESSION_HASH_START;
    st = sim_drive(s, drv, sc->dt, each, sc->hash ? &counted : sc->ctx);
    out->end_s = sim_time(s);
    if (st == SIM_EDRIVER)
        rc = scenario_driver_failed("", sim_driver_fault(drv), why);
    else if (st != SIM_OK)
        rc = fail_add(why, 1, "", "%s: %s", sc->name, sim_cause(s));
    if (rc == 0) {
        sim_get_totals(s, &out->tot);
        if (sc->judge && sim_get_quality(s, &out->q) != SIM_OK)
            rc = fail_add(why, 1, "", "%s: out of memory judging the drive's quality", sc->name);
    }
    if (sc->driver.cls != NULL)
        sim_driver_describe(&sc->driver, out->driver, sizeof out->driver);
    else
        snprintf(out->driver, sizeof out->driver, "schedule");
    sim_driver_free(drv);
    sim_free(s);
    return rc;
}

/* Who drives a session's run: its driver, or the first a recording hands
 * the wheel to; "" for none. */
static void driven_by(const struct scenario *sc, const struct session *s, char *out, size_t n)
{
    out[0] = '\0';
    if (!sc->replay) {
        snprintf(out, n, "%s", session_driver_name(s));
    } else if (sc->n_play > 0 && sc->play[0].kind == EVENT_DRIVER && sc->play[0].k == 0
               && sc->play[0].driver != NULL) {
        struct sim_driver_spec who = { .cls = sc->play[0].driver,
                                       .variant = sc->play[0].a,
                                       .source = sc->play[0].source };

        sim_driver_describe(&who, out, n);
    }
}

/* Why a session's increment failed, into *why; the exit status. */
static int session_failed(const struct scenario *sc, const struct session *s, struct fail *why)
{
    if (s->failed == SIM_EDRIVER)
        return scenario_driver_failed("", &s->fault, why);
    if (s->failed == SIM_EDECK)
        return fail_add(why, 1, "",
                        "%s: a driver in the recording (before increment %ld) cannot drive",
                        sc->name, s->k + 1);
    return fail_add(why, 1, "", "%s: %s", sc->name, sim_cause(s->sim));
}

/* A session's run: a recording's commands played back, or a controller of
 * the user's own driving, what it asks kept (or, to keep the whole drive,
 * any driver on the stage it asked for, or the schedule itself). */
static int run_session(const struct scenario *sc, const struct sim_config *cfg, int states,
                       struct session *s, struct scenario_result *out, struct fail *why)
{
    enum sim_status st = session_start(s, cfg, sc->schedule, sc->dt);
    char name[300];

    if (st != SIM_OK)
        return fail_add(why, 1, "", "%s: cannot build the vehicle's models", sc->name);
    if (sc->replay) {
        session_play(s, sc->play, sc->n_play);
        s->script_stop = sc->play_stop;
    } else if ((st = session_drive_as_run(s, &sc->driver, states)) != SIM_OK) {
        if (st == SIM_EDRIVER)
            return scenario_driver_failed("", &s->fault, why);
        return fail_add(why, 1, "", "%s: cannot create the controller (%s)", sc->name,
                        st == SIM_ENOMEM ? "out of memory" : "no such controller");
    }
    if (sc->started != NULL) {
        driven_by(sc, s, name, sizeof name);
        sc->started(sc->ctx, name, true);
    }
    while (!s->ended) {
        session_step(s);
        out->end_s = sim_time(s->sim);
        if (s->failed != SIM_OK)
            return session_failed(sc, s, why);
        if (sc->each != NULL)
            sc->each(sc->ctx, &s->last);
    }
    out->tot = s->totals;
    out->q = s->quality;
    session_owner(s, out->driver, sizeof out->driver);
    out->increments = s->k;
    out->trace_hash = s->trace_hash;
    if (!sc->replay && !sc->keep_session) {
        /* The session's events are the recording's: the result keeps them,
         * and whether they are all there (a session kept whole keeps its own). */
        out->events = s->events;
        out->n_events = s->n_events;
        out->events_failed = s->events_failed;
        s->events = NULL;
    }
    return 0;
}

int scenario_run(const struct scenario *sc, struct scenario_result *out, struct fail *why)
{
    struct sim_config staged;
    const struct sim_config *cfg = sc->cfg;
    int states = sc->states;
    int rc;

    memset(out, 0, sizeof *out);
    if (sc->fit_stage) {
        if (sc->driver.cls != NULL)
            states = sim_driver_states(&sc->driver, states);
        if (sim_config_power_stage(sc->cfg, states, &staged) != SIM_OK)
            return fail_add(why, 1, "", "%s: no power stage of %d states", sc->name, states);
        cfg = &staged;
    }
    if (!sc->replay && !sc->keep_session
        && (sc->driver.cls == NULL || sc->driver.cls->arg == NULL))
        return run_sim(sc, cfg, states, out, why);
    out->session = malloc(sizeof *out->session);
    if (out->session == NULL)
        return fail_add(why, 1, "", "%s: out of memory", sc->name);
    rc = run_session(sc, cfg, states, out->session, out, why);
    if (rc != 0 || !sc->keep_session) {
        session_stop(out->session);
        free(out->session);
        out->session = NULL;
    }
    return rc;
}

void scenario_result_free(struct scenario_result *r)
{
    free(r->events);
    r->events = NULL;
    r->n_events = 0;
    if (r->session != NULL) {
        session_stop(r->session);
        free(r->session);
        r->session = NULL;
    }
}
