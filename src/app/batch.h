/*
 * batch.h - a batch run's whole output, as `evsim run`, `evsim design` and
 * `evsim replay --batch` make it, and a finished run kept in the history.
 */
#ifndef EVSIM_BATCH_H
#define EVSIM_BATCH_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "options.h"
#include "recording.h"
#include "sim.h"

struct run_setup;

/* What a run prints. */
struct batch_output {
    const char *csv;          /* --csv FILE or "-" */
    bool json;                /* --json */
    bool table;               /* the table of increments in the report */
};

/* The output options: --json, --summary, --csv FILE|-; an option_group's
 * function takes them into a batch_output (ctx). */
extern const struct option_def batch_output_options[];
int batch_take_output(void *ctx, int id, const char *value);

/* --csv and --json together: a --csv that names the standard output by
 * another name (/dev/stdout, the file it is redirected to) becomes "-", as
 * if given so; NULL, or what is wrong when both would write the standard
 * output. */
const char *batch_output_stdout(const char **csv, bool json);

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

/* A driver that failed: its message, after prefix ("" or "compare: "); the
 * exit status, EXIT_BAD_INPUT for a fault of its own making (a script that
 * does not load or run, an answer that is not one), 1 for one that went
 * silent (its program exited or did not answer). */
int batch_driver_failed(const char *prefix, const struct sim_driver_fault *f);

/* A run's whole output (the report, or the JSON summary; the CSV trace):
 * as `evsim run` makes it, or playing a recording back.  What it came to
 * to *oc.  0, or an exit status after a message. */
int batch_run(struct run_setup *setup, const struct batch_output *out,
              const struct recording *play, struct batch_outcome *oc);

/* One run of setup as batch_run makes it (the schedule or a built-in
 * driver), for its figures alone: nothing printed, nothing kept.  0, or
 * an exit status with the message (for after "evsim: ") in why.  Safe in
 * threads of their own, each with its own setup (the deck's text and the
 * schedule may be shared: they are read, not written). */
int batch_evaluate(struct run_setup *setup, struct sim_totals *tot, struct sim_quality *q,
                   char *why, size_t whylen);

/* The design option's iterations and the final vehicle's run, to report
 * (or NULL) and csv (or NULL); the JSON summary to stdout if json. */
int batch_design(struct run_setup *setup, FILE *report, FILE *csv, bool table, bool json);

/* Keep a finished run in the history (shares: each driver's, "" for one
 * driver); a warning, not a failure, if it cannot be kept or must wait for
 * another evsim to let go of the history: to stderr, or into err if it is
 * not NULL (the dashboard has the terminal).  The run's id, BATCH_PENDING
 * if it waits to be kept, or 0 if it is not kept. */
#define BATCH_PENDING (-1LL)
long long batch_keep(const char *kind, const struct run_setup *setup, const char *driver,
                     const char *shares, int states, const struct sim_totals *t,
                     const struct sim_quality *q, const char *recording, char *err,
                     size_t errlen);

#endif
