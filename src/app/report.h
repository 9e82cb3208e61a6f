/*
 * report.h - the EVSIM report as the 1983 program printed it (Fig 12): the
 * vehicle constants, the table of increments and the energy recap; and the
 * same results as CSV (RFC 4180) and JSON.
 */
#ifndef EVSIM_REPORT_H
#define EVSIM_REPORT_H

#include <stdio.h>

#include "json.h"
#include "sim.h"

/* The constants block of Fig 12, with the derived masses. */
void report_constants(FILE *f, const struct sim_config *cfg, const struct sim_schedule *sched,
                      double dt);

/* The table of increments: a header with units, then one row each. */
void report_table_header(FILE *f);
void report_table_row(FILE *f, const struct sim_record *r);

/* The recap at the end of a run (docs/design.md §8). */
void report_recap(FILE *f, const struct sim_config *cfg, const struct sim_totals *t,
                  const struct sim_quality *q);

/* The per-increment trace as CSV: header row with units, CRLF line ends. */
void report_csv_header(FILE *f);
void report_csv_row(FILE *f, const struct sim_record *r);

/* A run's drive quality as "violations", "violation_s", "excused_s",
 * "excused_kmh" and the "j2951" object, members of the object j is writing. */
void report_json_quality(struct json *j, const struct sim_quality *q);

/* One figure of a run's summary as `run --json` names it ("j2951.er" for
 * the "er" of its "j2951" object), a number (NaN: null) or a word. */
struct report_figure {
    const char *key;
    double v;
    const char *word;                /* or NULL for a number */
};

#define REPORT_MAX_FIGURES 40

/* The summary's figures, in the order `run --json` prints them, into out
 * (REPORT_MAX_FIGURES); how many.  final_cfg as report_json_summary's. */
int report_summary_figures(const struct sim_config *final_cfg, const struct sim_totals *t,
                           const struct sim_quality *q, struct report_figure *out);

/* Figures as JSON members of the object j is writing, those of a group
 * ("j2951.er") in an object of their own. */
void report_json_figures(struct json *j, const struct report_figure *fig, int n);

/* The index of the numeric figure (not a word) called key among fig[0..n), or -1. */
int report_figure_index(const char *key, const struct report_figure *fig, int n);

/* The numeric figures' names, ", " between them, into buf (for a message
 * that lists what may be asked for). */
void report_figure_names(const struct report_figure *fig, int n, char *buf, size_t size);

/* How a summary's numbers are printed, in JSON and a sweep's CSV. */
#define REPORT_NUMBER_FORMAT JSON_NUMBER_FORMAT

/* What a run's figures are of: its deck's name, its schedule's, who drove
 * ("schedule" for the backward-facing run). */
struct report_context {
    const char *deck, *schedule, *controller;
};

/* The summary as one JSON object (without a newline); final_cfg is the
 * vehicle as run (after a design), or cfg; with ctx, a "context" object
 * saying what it is of (and the evsim that made it). */
void report_json_summary(FILE *f, const struct sim_config *final_cfg, const struct sim_totals *t,
                         const struct sim_quality *q, const struct report_context *ctx);

/* A run's end in words. */
const char *report_end_text(enum sim_end end);

#endif
