/*
 * batch.c - a batch run's whole output (batch.h): the EVSIM report, the CSV
 * trace and the JSON summary of a run, driven or played back, and of the
 * design option; and keeping a finished run in the history.  The run itself
 * is scenario_run's.
 */
#include <ctype.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "batch.h"
#include "drive_figure.h"
#include "fail.h"
#include "history.h"
#include "recorder.h"
#include "report.h"
#include "scenario.h"
#include "setup.h"

/* A run's output as its records come: the report's table, the CSV. */
struct run_out {
    const struct batch_output *o;
    const struct run_setup *setup;
    bool played_drive;               /* a dashboard drive played back: its report names no driver */
    bool design;                     /* the design option's last run, whoever drives it */
    bool figure_short;               /* memory ran out collecting the figure */
};

/* The stage a run's driver works, in the report's capitals: one of Table
 * IV's ("256 STATES"), or the deck's own in its kind's words ("THE DECK'S
 * BATTERY SWITCHING (5 STEPS)", "THE DECK'S CHOPPER"). */
static void stage_words(const struct sim_config *cfg, int states, char *out, size_t n)
{
    const struct sim_stage_kind *kind = cfg->ctl.kind;
    char brief[64];

    kind->brief(cfg, brief, sizeof brief);
    if (states != SIM_STAGE_DECK)
        snprintf(out, n, "%d STATES", states);
    else if (strcmp(brief, kind->title) == 0)
        snprintf(out, n, "THE DECK'S %s", kind->title);
    else
        snprintf(out, n, "THE DECK'S %s (%s)", kind->title, brief);
    for (char *c = out; *c != '\0'; c++)
        *c = (char)toupper((unsigned char)*c);
}

/* Who drives, then the headers of the report's table and of the CSV. */
static void put_header(void *ctx, const char *driver, bool played)
{
    struct run_out *out = ctx;
    char stage[160];

    if (out->o->report != NULL && driver[0] != '\0' && !out->played_drive) {
        stage_words(&out->setup->deck.cfg, out->setup->states, stage, sizeof stage);
        if (played && !out->design)
            fprintf(out->o->report, "DRIVEN BY %s ON %s, A CONTROLLER OF YOUR OWN\n\n", driver,
                    stage);
        else
            fprintf(out->o->report, "DRIVEN BY %s ON %s, SAMPLED AT %.0f HZ\n\n", driver, stage,
                    SIM_SAMPLE_HZ);
    }
    if (out->o->report != NULL && out->o->table)
        report_table_header(out->o->report);
    if (out->o->csv != NULL)
        report_csv_header(out->o->csv);
    if (out->o->figure != NULL) {
        drive_figure_title(out->o->figure, out->setup->deck.name,
                           sim_schedule_name(out->setup->schedule));
        if (drive_figure_driver(out->o->figure, 0.0, driver) != 0)
            out->figure_short = true;
    }
}

/* One increment's record: a row of the report's table and of the CSV. */
static void put_record(void *ctx, const struct sim_record *r)
{
    struct run_out *out = ctx;

    if (out->o->report != NULL && out->o->table)
        report_table_row(out->o->report, r);
    if (out->o->csv != NULL)
        report_csv_row(out->o->csv, r);
    if (out->o->figure != NULL && drive_figure_add(out->o->figure, r) != 0)
        out->figure_short = true;
}

/* The run as setup makes it, or playing a recording back (or NULL): a
 * drive, or a run by a controller of the user's own, from its recorded
 * commands. */
static void scenario_of(const struct run_setup *setup, const struct recording *play,
                        struct scenario *sc)
{
    if (play != NULL)
        recorder_scenario(play, setup, sc);
    else
        setup_scenario(setup, sc);
}

/* The run as setup makes it (played from play's commands, or NULL), each
 * record to the report's table and the CSV of out. */
static int run_reported(struct run_setup *setup, const struct recording *play,
                        struct run_out *ro, struct scenario_result *res, struct fail *why)
{
    struct scenario sc;

    int rc;

    scenario_of(setup, play, &sc);
    sc.hash = true;
    sc.started = put_header;
    sc.each = put_record;
    sc.ctx = ro;
    rc = scenario_run(&sc, res, why);
    if (rc == 0 && ro->figure_short)
        rc = fail_add(why, 1, "", "out of memory for the drive's figure");
    return rc;
}

int batch_evaluate(struct run_setup *setup, struct sim_totals *tot, struct sim_quality *q,
                   struct fail *why)
{
    struct scenario sc;
    struct scenario_result res;
    int rc;

    scenario_of(setup, NULL, &sc);
    rc = scenario_run(&sc, &res, why);
    *tot = res.tot;
    *q = res.q;
    scenario_result_free(&res);
    return rc;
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
int batch_design(struct run_setup *setup, const struct batch_output *out, struct fail *why)
{
    struct sim_config final;
    struct sim_totals tot;
    struct run_out ro = { out, setup, false, true, false };
    struct scenario_result res;
    enum sim_status st;
    int rc;

    st = sim_design(&setup->deck.cfg, setup->schedule, setup->dt, print_iteration, out->report,
                    &final, &tot);
    if (st == SIM_ENOCONVERGE)
        return fail_add(why, 1, "",
                        "%s: the design option found no vehicle in %d iterations (ended at %.1f "
                        "kW, %.0f kg)",
                        setup->deck.name, SIM_DESIGN_MAX_ITERATIONS, final.motor.rated_kw,
                        final.battery.mass_kg);
    if (st != SIM_OK)
        return fail_add(why, 1, "", "%s: the design option failed (status %d)", setup->deck.name,
                        (int)st);
    setup->deck.cfg = final;
    rc = run_reported(setup, NULL, &ro, &res, why);
    scenario_result_free(&res);
    if (rc != 0)
        return rc;
    if (out->report != NULL) {
        fprintf(out->report, "\nFINAL VEHICLE PARAMETERS ARE:\n");
        fprintf(out->report, "    MOTOR POWER = %.1f KW   BATTERY MASS = %.0f KG\n",
                final.motor.rated_kw, final.battery.mass_kg);
        fprintf(out->report, "    FRONTAL AREA = %.3f M^2\n", final.vehicle.frontal_area_m2);
        report_recap(out->report, &final, &res.tot, &res.q);
    }
    if (out->json != NULL) {
        struct report_context ctx = { setup->deck.name, sim_schedule_name(setup->schedule),
                                      "schedule (the design option)" };

        report_json_summary(out->json, &final, &res.tot, &res.q, &ctx);
        fputc('\n', out->json);
    }
    return 0;
}

int batch_run(struct run_setup *setup, const struct batch_output *out,
              const struct recording *play, struct batch_outcome *oc, struct fail *why)
{
    struct run_out ro = { out, setup, play != NULL && play->kind == RECORDING_DRIVE, false, false };
    struct scenario_result res;
    int rc;

    if (out->report != NULL)
        report_constants(out->report, &setup->deck.cfg, setup->schedule, setup->dt);
    if (setup->deck.cfg.program.option == SIM_PROGRAM_DESIGN && play == NULL)
        return batch_design(setup, out, why);
    rc = run_reported(setup, play, &ro, &res, why);
    snprintf(oc->driver, sizeof oc->driver, "%s", res.driver);
    oc->tot = res.tot;
    oc->q = res.q;
    oc->events = res.events;
    oc->n_events = res.n_events;
    oc->events_failed = res.events_failed;
    res.events = NULL;
    scenario_result_free(&res);
    if (rc != 0)
        return rc;
    recording_result_of(res.increments, &oc->tot, res.trace_hash, &oc->res);
    if (out->report != NULL)
        report_recap(out->report, &setup->deck.cfg, &oc->tot, &oc->q);
    if (out->json != NULL) {
        struct report_context ctx = { setup->deck.name, sim_schedule_name(setup->schedule),
                                      oc->driver };

        report_json_summary(out->json, &setup->deck.cfg, &oc->tot, &oc->q, &ctx);
        fputc('\n', out->json);
    }
    return 0;
}

void batch_outcome_free(struct batch_outcome *oc)
{
    free(oc->events);
    oc->events = NULL;
    oc->n_events = 0;
}

long long batch_keep(const char *kind, const struct run_setup *setup, const char *driver,
                     const char *shares, int states, const struct sim_totals *t,
                     const struct sim_quality *q, const char *recording, struct fail *note)
{
    char path[PATH_MAX];
    struct history_run run;
    struct fail kept;
    long long id = 0;
    int rc;

    history_fill(&run, kind, setup->deck.name, setup->deck.text, setup->deck.len,
                 sim_schedule_name(setup->schedule), driver,
                 states == SIM_STAGE_DECK ? 0 : states, t, q);
    snprintf(run.shares, sizeof run.shares, "%s", shares);
    /* Where the recording is, from anywhere. */
    snprintf(run.recording, sizeof run.recording, "%s",
             recording[0] != '\0' && realpath(recording, path) != NULL ? path : recording);
    fail_clear(&kept);
    rc = history_keep(NULL, &run, &id, &kept);
    if (rc < 0) {
        fail_add(note, 0, "", "the run is not kept in the history: %s",
                 kept.n > 0 ? kept.line[0].text : "");
        return 0;
    }
    /* Pending, where it waits; kept, what folding in earlier ones met. */
    if (kept.n > 0)
        fail_add(note, 0, "", "%s", kept.line[0].text);
    return rc == HISTORY_PENDING ? BATCH_PENDING : id;
}
