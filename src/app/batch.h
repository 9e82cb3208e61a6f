/*
 * batch.h - a batch run's whole output, as `evsim run`, `evsim design` and
 * `evsim replay --batch` make it: the EVSIM report with its table of
 * increments, the CSV trace and the JSON summary, into the streams the
 * command opened; and a finished run kept in the history.
 */
#ifndef EVSIM_BATCH_H
#define EVSIM_BATCH_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "recording.h"
#include "sim.h"

struct fail;
struct run_setup;

/* Where a run's output goes: each stream NULL for none. */
struct batch_output {
    FILE *report;                    /* the EVSIM report */
    bool table;                      /* the report's table of increments */
    FILE *csv;                       /* the trace of every increment */
    FILE *json;                      /* the summary as one JSON object, a line */
    struct drive_figure *figure;     /* the drive as a figure (drive_figure.h), collected */
};

/* What a run came to: the recording's result, its totals and quality; for
 * a controller of the user's own, every command it gave (owned; a
 * recording of the run plays them back). */
struct batch_outcome {
    char driver[64];                 /* who drove it: "schedule", "micro 3", a drive's owner */
    struct recording_result res;
    struct sim_totals tot;
    struct sim_quality q;
    struct session_event *events;
    size_t n_events;
    bool events_failed;              /* out of memory keeping them: not all there, no recording */
};

/* Free the outcome's commands (its events); the rest is its own. */
void batch_outcome_free(struct batch_outcome *oc);

/* A run's whole output, as `evsim run` makes it, or playing a recording
 * back (the design option unless played).  What it came to to *oc.  0, or
 * an exit status with what went wrong in *why. */
int batch_run(struct run_setup *setup, const struct batch_output *out,
              const struct recording *play, struct batch_outcome *oc, struct fail *why);

/* One run of setup as batch_run makes it (the schedule or a built-in
 * driver), for its figures alone: nothing written, nothing kept.  0, or an
 * exit status with what went wrong in *why.  Safe in threads of their own,
 * each with its own setup (the deck's text and the schedule may be shared:
 * they are read, not written). */
int batch_evaluate(struct run_setup *setup, struct sim_totals *tot, struct sim_quality *q,
                   struct fail *why);

/* The design option's iterations and the final vehicle's run, to out
 * (the report, the CSV, the JSON summary).  0, or an exit status with *why. */
int batch_design(struct run_setup *setup, const struct batch_output *out, struct fail *why);

/* Keep a finished run in the history (shares: each driver's, "" for one
 * driver).  A run that cannot be kept is no failure: *note (status 0) says
 * why, or that it must wait for another evsim to let go of the history, or
 * what keeping it met.  The run's id, BATCH_PENDING if it waits to be
 * kept, or 0 if it is not kept. */
#define BATCH_PENDING (-1LL)
long long batch_keep(const char *kind, const struct run_setup *setup, const char *driver,
                     const char *shares, int states, const struct sim_totals *t,
                     const struct sim_quality *q, const char *recording, struct fail *note);

#endif
