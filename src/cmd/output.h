/*
 * output.h - what a batch run writes, as the command line asks (--json,
 * --summary, --csv FILE|-): the report or the JSON summary on the standard
 * output, the CSV trace there or in a file saved whole or not at all, the
 * drive as an SVG figure (--svg FILE), saved whole once the run has
 * succeeded.  The report is held until the run has succeeded: a failed run
 * prints none.
 */
#ifndef EVSIM_OUTPUT_H
#define EVSIM_OUTPUT_H

#include <stdbool.h>

#include "batch.h"
#include "options.h"
#include "savefile.h"

struct fail;

struct output {
    const char *csv;                 /* --csv FILE or "-" */
    const char *svg;                 /* --svg FILE: the drive as a figure */
    struct drive_figure *figure;     /* collecting it, while the run goes */
    bool json;                       /* --json */
    bool table;                      /* the table of increments in the report (not --summary) */
    struct savefile save;            /* the CSV file, while it is written */
    FILE *held;                      /* the report, held in memory until the run succeeds */
    char *held_text;
    size_t held_len;
};

/* The options, and an option_group's function that takes them into an
 * output (ctx). */
extern const struct option_def output_options[];
int output_take(void *ctx, int id, const char *value, struct fail *why);

/* --csv and --json together: a --csv that names the standard output by
 * another name (/dev/stdout, the file it is redirected to) becomes "-", as
 * if given so; NULL, or what is wrong when both would write the standard
 * output. */
const char *output_stdout_clash(const char **csv, bool json);

/* Can the files asked for (--csv FILE, --svg FILE) be written?  0, or
 * EXIT_BAD_INPUT after saying which cannot and why: known before the run,
 * not after it. */
int output_check(const struct output *o);

/* The streams of a run into *b: 0, or EXIT_BAD_INPUT after saying the CSV
 * file cannot be written, or 1 after saying there is no memory to hold the
 * report. */
int output_open(struct output *o, struct batch_output *b);

/* The run came to rc: the CSV file and the figure kept whole and then the
 * report printed (or, if the run or a file failed, all given up).  rc, or 1
 * after saying what cannot be written. */
int output_close(struct output *o, int rc);

#endif
