/*
 * batch.c - a batch run's whole output (batch.h): the EVSIM report, the CSV
 * trace and the JSON summary of a run, driven or played back, and of the
 * design option; and keeping a finished run in the history.
 */
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "batch.h"
#include "history.h"
#include "recorder.h"
#include "report.h"
#include "savefile.h"
#include "session.h"
#include "setup.h"

enum { OUT_JSON, OUT_SUMMARY, OUT_CSV };

const struct option_def batch_output_options[] = {
    { "json", NULL, "the summary as one JSON object, instead of the report", OUT_JSON, NULL },
    { "summary", NULL, "the report without its table of increments", OUT_SUMMARY, NULL },
    { "csv", "FILE|-", "the trace of every increment as CSV, to a file or the standard output",
      OUT_CSV, NULL },
    { NULL, NULL, NULL, 0, NULL },
};

int batch_take_output(void *ctx, int id, const char *value)
{
    struct batch_output *out = ctx;

    if (id == OUT_JSON)
        out->json = true;
    else if (id == OUT_SUMMARY)
        out->table = false;
    else
        out->csv = value;
    return 0;
}

const char *batch_output_stdout(const char **csv, bool json)
{
    /* --csv /dev/stdout (or the file the output is redirected to) is --csv -:
     * the trace alone, not interleaved with the report. */
    if (*csv != NULL && savefile_descriptor(*csv) == 1)
        *csv = "-";
    if (json && *csv != NULL && strcmp(*csv, "-") == 0)
        return "--json and --csv - both want the standard output";
    return NULL;
}

int batch_driver_failed(const char *prefix, const struct sim_driver_fault *f)
{
    cli_error("%s%s", prefix, f->text);
    return f->kind == SIM_FAULT_CONTROLLER ? EXIT_BAD_INPUT : 1;
}

/* Who drives a run: the session's driver, or the first a recording of a
 * run hands the wheel to; "" for none. */
static void driven_by(const struct session *s, const struct recording *play, char *out,
                      size_t n)
{
    out[0] = '\0';
    if (play == NULL) {
        snprintf(out, n, "%s", session_driver_name(s));
    } else if (play->n_events > 0 && play->events[0].kind == EVENT_DRIVER
               && play->events[0].k == 0 && play->events[0].driver != NULL) {
        struct sim_driver_spec who = { .cls = play->events[0].driver,
                                       .variant = play->events[0].a,
                                       .source = play->events[0].source };

        sim_driver_describe(&who, out, n);
    }
}

/* Where a run's records go: the report's table, the CSV, the result. */
struct run_out {
    const struct batch_output *o;
    FILE *report, *csv;
    struct recording_result *res;
};

/* The headers of the report's table and of the CSV, where they go. */
static void put_header(const struct run_out *out)
{
    if (out->report != NULL && out->o->table)
        report_table_header(out->report);
    if (out->csv != NULL)
        report_csv_header(out->csv);
}

/* One increment's record: a row of the report's table and of the CSV. */
static void put_record(const struct run_out *out, const struct sim_record *r)
{
    if (out->report != NULL && out->o->table)
        report_table_row(out->report, r);
    if (out->csv != NULL)
        report_csv_row(out->csv, r);
}

/* A run through a session: a dashboard drive or a controller of the user's
 * own played back, its recorded commands each at the increment it came; or
 * a controller of the user's own driving, what it asks kept for a
 * recording (into oc). */
static int drive_session(struct run_setup *setup, const struct recording *play,
                         const struct run_out *out, struct batch_outcome *oc)
{
    struct session s;
    enum sim_status st = session_start(&s, &setup->deck.cfg, setup->schedule, setup->dt);

    if (st != SIM_OK) {
        cli_error("%s: cannot build the vehicle's models", setup->deck.name);
        return 1;
    }
    if (play != NULL) {
        recorder_play(&s, play);
    } else if ((st = session_set_driver(&s, &setup->driver)) != SIM_OK) {
        int rc = st == SIM_EDRIVER ? batch_driver_failed("", &s.fault) : 1;

        if (st != SIM_EDRIVER)
            cli_error("%s: cannot create the controller (%s)", setup->deck.name,
                      st == SIM_ENOMEM ? "out of memory" : "no such controller");
        session_stop(&s);
        return rc;
    }
    /* A run by a controller of the user's own names it, played back or not
     * (its sample rate is its own affair). */
    if (out->report != NULL && (play == NULL || play->kind == RECORDING_RUN)) {
        char name[300];

        driven_by(&s, play, name, sizeof name);
        if (name[0] != '\0')
            fprintf(out->report, "DRIVEN BY %s ON %d STATES, A CONTROLLER OF YOUR OWN\n\n",
                    name, setup->states == SIM_STAGE_DECK ? 0 : setup->states);
    }
    put_header(out);
    while (!s.ended) {
        session_step(&s);
        if (s.failed != SIM_OK) {
            int rc = 1;

            if (s.failed == SIM_EDRIVER)
                rc = batch_driver_failed("", &s.fault);
            else if (s.failed == SIM_EDECK)
                cli_error("%s: a driver in the recording (before increment %ld) cannot drive",
                          setup->deck.name, s.k + 1);
            else
                cli_error("%s: %s", setup->deck.name, sim_cause(s.sim));
            session_stop(&s);
            return rc;
        }
        put_record(out, &s.last);
    }
    oc->tot = s.totals;
    oc->q = s.quality;
    session_owner(&s, oc->driver, sizeof oc->driver);
    out->res->increments = s.k;
    out->res->trace_hash = s.trace_hash;
    if (play == NULL) {
        /* The session's events are the recording's: it keeps them, and
         * whether they are all there. */
        oc->events = s.events;
        oc->n_events = s.n_events;
        oc->events_failed = s.events_failed;
        s.events = NULL;
    }
    session_stop(&s);
    return 0;
}

static void each_record(void *ctx, const struct sim_record *r)
{
    struct run_out *out = ctx;

    out->res->increments++;
    out->res->trace_hash = session_hash_record(out->res->trace_hash, r);
    put_record(out, r);
}

/* A driver that failed, into why: batch_driver_failed's message and status. */
static int driver_failed(const struct sim_driver_fault *f, char *why, size_t n)
{
    snprintf(why, n, "%s", f->text);
    return f->kind == SIM_FAULT_CONTROLLER ? EXIT_BAD_INPUT : 1;
}

/* The run itself: every increment to the report and the CSV; a driver, if
 * one was asked for, decides each command.  On failure what went wrong to
 * why (for after "evsim: "), and the exit status. */
static int drive(struct run_setup *setup, struct run_out *out, struct sim_totals *tot,
                 struct sim_quality *q, char *why, size_t whylen)
{
    struct sim *s;
    struct sim_driver *drv = NULL;
    enum sim_status st = sim_create(&setup->deck.cfg, setup->schedule, &s);

    if (st != SIM_OK) {
        snprintf(why, whylen, "%s: cannot build the vehicle's models (%s)", setup->deck.name,
                 st == SIM_ENOMEM ? "out of memory" : "a map is not a table");
        return 1;
    }
    sim_judge(s);
    if (setup->driver.cls != NULL
        && (st = sim_driver_create(&setup->driver, s, setup->states, &drv, NULL)) != SIM_OK) {
        snprintf(why, whylen, "%s: cannot create the controller (%s)", setup->deck.name,
                 st == SIM_ENOMEM    ? "out of memory"
                 : st == SIM_ENUMERIC ? sim_cause(s)
                                      : "no such controller");
        sim_free(s);
        return 1;
    }
    if (out->report != NULL && drv != NULL)
        fprintf(out->report, "DRIVEN BY %s ON %d STATES, SAMPLED AT %.0f HZ\n\n",
                sim_driver_name(drv), setup->states == SIM_STAGE_DECK ? 0 : setup->states,
                SIM_SAMPLE_HZ);
    put_header(out);
    /* A run for its figures alone (res NULL) hands its records to no one. */
    if (out->res != NULL) {
        out->res->increments = 0;
        out->res->trace_hash = SESSION_HASH_START;
    }
    st = sim_drive(s, drv, setup->dt, out->res != NULL ? each_record : NULL, out);
    if (st != SIM_OK) {
        int rc = 1;

        if (st == SIM_EDRIVER)
            rc = driver_failed(sim_driver_fault(drv), why, whylen);
        else
            snprintf(why, whylen, "%s: %s", setup->deck.name, sim_cause(s));
        sim_driver_free(drv);
        sim_free(s);
        return rc;
    }
    sim_get_totals(s, tot);
    if (sim_get_quality(s, q) != SIM_OK) {
        snprintf(why, whylen, "%s: out of memory judging the drive's quality", setup->deck.name);
        sim_driver_free(drv);
        sim_free(s);
        return 1;
    }
    sim_driver_free(drv);
    sim_free(s);
    return 0;
}

int batch_evaluate(struct run_setup *setup, struct sim_totals *tot, struct sim_quality *q,
                   char *why, size_t whylen)
{
    struct batch_output o = { .table = false };
    struct run_out out = { .o = &o };

    return drive(setup, &out, tot, q, why, whylen);
}

/* The design option: each iteration's reason, as the listing prints it. */
static void print_iteration(void *ctx, const struct sim_design_step *step)
{
    FILE *f = ctx;

    if (f == NULL)
        return;
    if (step->reason == SIM_DESIGN_MET) {
        fprintf(f, "ITERATION %d: THE SCHEDULE WAS MET (DISCHARGE %.1f %%, AT MOST %.1f KM/HR "
                   "BEHIND)\n",
                step->iteration, step->discharge_pct, -step->deviation_kmh);
        return;
    }
    fprintf(f, "ITERATION %d: CYCLE TERMINATED AT %.0f S DUE TO INSUFFICIENT %s (%s)\n",
            step->iteration, step->stopped_s,
            step->reason == SIM_DESIGN_BATTERY ? "BATTERY CAPACITY" : "POWER",
            step->reason == SIM_DESIGN_BATTERY ? "discharge over the limit"
                                                : "too far behind the schedule");
    fprintf(f, "    NEXT ITERATION WILL USE: MOTOR POWER = %.1f KW, BATTERY MASS = %.0f KG, "
               "TEST MASS = %.1f KG, FRONTAL AREA = %.3f M^2\n",
            step->motor_kw, step->battery_kg, step->test_mass_kg, step->frontal_area_m2);
}

/* Run the design option, then the final vehicle once more for its trace. */
int batch_design(struct run_setup *setup, FILE *report, FILE *csv, bool table, bool json)
{
    struct sim_config final;
    struct sim_totals tot;
    struct sim_quality q;
    struct batch_output o = { .json = json, .table = table };
    struct recording_result res;
    struct run_out out = { .o = &o, .report = report, .csv = csv, .res = &res };
    enum sim_status st;
    char why[SIM_PATH_MAX + 300];
    int rc;

    st = sim_design(&setup->deck.cfg, setup->schedule, setup->dt, print_iteration, report, &final,
                    &tot);
    if (st == SIM_ENOCONVERGE) {
        cli_error("%s: the design option found no vehicle in %d iterations (ended at %.1f kW, "
                  "%.0f kg)",
                  setup->deck.name, SIM_DESIGN_MAX_ITERATIONS, final.motor.rated_kw,
                  final.battery.mass_kg);
        return 1;
    }
    if (st != SIM_OK) {
        cli_error("%s: the design option failed (status %d)", setup->deck.name, (int)st);
        return 1;
    }
    setup->deck.cfg = final;
    rc = drive(setup, &out, &tot, &q, why, sizeof why);
    if (rc != 0) {
        cli_error("%s", why);
        return rc;
    }
    if (report != NULL) {
        fprintf(report, "\nFINAL VEHICLE PARAMETERS ARE:\n");
        fprintf(report, "    MOTOR POWER = %.1f KW   BATTERY MASS = %.0f KG\n",
                final.motor.rated_kw, final.battery.mass_kg);
        fprintf(report, "    FRONTAL AREA = %.3f M^2\n", final.vehicle.frontal_area_m2);
        report_recap(report, &final, &tot, &q);
    }
    if (json) {
        struct report_context ctx = { setup->deck.name, sim_schedule_name(setup->schedule),
                                      "schedule (the design option)" };

        report_json_summary(stdout, &final, &tot, &q, &ctx);
        fputc('\n', stdout);
    }
    return 0;
}

int batch_run(struct run_setup *setup, const struct batch_output *out,
              const struct recording *play, struct batch_outcome *oc)
{
    struct savefile save;
    struct recording_result *res = &oc->res;
    FILE *report = stdout, *csv = NULL;
    const char *why;
    int rc;

    /* The report goes to the standard output unless something else does. */
    if (out->json || (out->csv != NULL && strcmp(out->csv, "-") == 0))
        report = NULL;
    if (out->csv != NULL && strcmp(out->csv, "-") == 0) {
        csv = stdout;
    } else if (out->csv != NULL) {
        if (savefile_open(&save, out->csv, &why) != 0) {
            fprintf(stderr, "%s: cannot write: %s\n", out->csv, why);
            return EXIT_BAD_INPUT;
        }
        csv = save.f;
    }
    if (report != NULL)
        report_constants(report, &setup->deck.cfg, setup->schedule, setup->dt);
    if (setup->deck.cfg.program.option == SIM_PROGRAM_DESIGN && play == NULL) {
        rc = batch_design(setup, report, csv, out->table, out->json);
    } else {
        /* A drive, or a run by a controller of the user's own, is played
         * from its recorded commands; such a controller drives a session,
         * which keeps what it asks. */
        bool played = play != NULL && (play->kind == RECORDING_DRIVE || play->n_events > 0);
        bool yours = play == NULL && setup->driver.cls != NULL && setup->driver.cls->arg != NULL;
        struct run_out ro = { .o = out, .report = report, .csv = csv, .res = res };

        if (played || yours) {
            rc = drive_session(setup, play, &ro, oc);
        } else {
            char failed[SIM_PATH_MAX + 300];

            rc = drive(setup, &ro, &oc->tot, &oc->q, failed, sizeof failed);
            if (rc != 0)
                cli_error("%s", failed);
            if (setup->driver.cls != NULL)
                sim_driver_describe(&setup->driver, oc->driver, sizeof oc->driver);
            else
                snprintf(oc->driver, sizeof oc->driver, "schedule");
        }
        if (rc == 0)
            recording_result_of(res->increments, &oc->tot, res->trace_hash, res);
        if (rc == 0 && report != NULL)
            report_recap(report, &setup->deck.cfg, &oc->tot, &oc->q);
        if (rc == 0 && out->json) {
            struct report_context ctx = { setup->deck.name, sim_schedule_name(setup->schedule),
                                          oc->driver };

            report_json_summary(stdout, &setup->deck.cfg, &oc->tot, &oc->q, &ctx);
            fputc('\n', stdout);
        }
    }
    if (out->csv != NULL && strcmp(out->csv, "-") != 0) {
        if (rc != 0) {
            savefile_abort(&save);
        } else if (savefile_commit(&save, &why) != 0) {
            fprintf(stderr, "%s: cannot write: %s\n", out->csv, why);
            rc = 1;
        }
    }
    return rc;
}

void batch_outcome_free(struct batch_outcome *oc)
{
    free(oc->events);
    oc->events = NULL;
    oc->n_events = 0;
}

/* What keeping the run came to, for the user: to stderr, or into err if
 * it is not NULL. */
static void history_say(const char *what, const char *why, char *err, size_t errlen)
{
    if (err != NULL)
        snprintf(err, errlen, "%s%s", what, why);
    else
        fprintf(stderr, "evsim: %s%s\n", what, why);
}

long long batch_keep(const char *kind, const struct run_setup *setup, const char *driver,
                     const char *shares, int states, const struct sim_totals *t,
                     const struct sim_quality *q, const char *recording, char *errout,
                     size_t errlen)
{
    char err[1200], path[PATH_MAX];
    struct history_run run;
    long long id = 0;
    int rc;

    history_fill(&run, kind, setup->deck.name, setup->deck.text, setup->deck.len,
                 sim_schedule_name(setup->schedule), driver,
                 states == SIM_STAGE_DECK ? 0 : states, t, q);
    snprintf(run.shares, sizeof run.shares, "%s", shares);
    /* Where the recording is, from anywhere. */
    snprintf(run.recording, sizeof run.recording, "%s",
             recording[0] != '\0' && realpath(recording, path) != NULL ? path : recording);
    rc = history_keep(NULL, &run, &id, err, sizeof err);
    if (rc < 0) {
        history_say("the run is not kept in the history: ", err, errout, errlen);
        return 0;
    }
    /* Pending, where it waits; kept, what folding in earlier ones met. */
    if (err[0] != '\0')
        history_say("", err, errout, errlen);
    return rc == HISTORY_PENDING ? BATCH_PENDING : id;
}
