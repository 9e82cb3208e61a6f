/*
 * sweep.h - a design sweep (`evsim sweep`): a grid of designs, the motor's
 * rating by the pack's mass and any deck keys, each run as `evsim run
 * --motor-kw X --battery-kg Y --set KEY=V` runs it, across threads, the
 * rows handed over in the grid's order.
 */
#ifndef EVSIM_SWEEP_H
#define EVSIM_SWEEP_H

#include <stdbool.h>
#include <stddef.h>

#include "report.h"
#include "setup.h"

struct fail;

#define SWEEP_MAX_AXES 6                 /* the motor, the pack and four --vary keys */
#define SWEEP_MAX_DESIGNS 10000000LL     /* 10^7: a grid is a study, not a search */

/* One axis of the grid: A, A + STEP, ... up to B. */
struct sweep_axis {
    char name[136];          /* "motor_kw", "battery_kg", or a --vary key, "SECTION.KEY" */
    char sec[64], key[64];   /* a --vary key's section and key; "" for the sizes */
    double a, b, step;
    int decimals;            /* of A and STEP as written (1e-1: 1): each value rounded to
                                them; -1 none */
    long long n;             /* how many values */
};

/* "A:B:STEP" (or one value, "A") into ax->a, b, step, decimals and n: B
 * included within a rounding tolerance.  False with what is wrong in why
 * ("reversed: A is above B"). */
bool sweep_axis_parse(const char *text, struct sweep_axis *ax, char *why, size_t n);

/* The axis's i-th value, A + i * STEP (not summed step by step), rounded
 * to the decimals of A and STEP so that 0.1 steps give 0.3, not
 * 0.30000000000000004. */
double sweep_axis_value(const struct sweep_axis *ax, long long i);

/* v in the fewest digits that read back as v exactly (%.15g to %.17g):
 * the text `evsim run` is given for a row. */
void sweep_number_text(double v, char *buf, size_t n);
int sweep_number_digits(double v);

/* A sweep: the options every design runs with (their sizes the deck's),
 * the deck read once, the grid, and how it is shared out. */
struct sweep {
    const struct run_options *o;
    const struct run_setup *base;        /* setup_load's, of o */
    struct sweep_axis axes[SWEEP_MAX_AXES];
    int naxes;
    int motor_axis, battery_axis;        /* their index in axes, or -1 */
    long long total;                     /* designs on the grid */
    int shard_k, shard_n;                /* this shard, 1..N, of N (1 of 1: all) */
    int jobs;                            /* threads */
};

/* One design's row. */
struct sweep_row {
    long long index;                     /* on the whole grid, from 0 */
    double values[SWEEP_MAX_AXES];       /* on each axis */
    int rc;                              /* 0: it ran; else why says what it came to */
    char why[300];
    struct report_figure fig[REPORT_MAX_FIGURES];
    int nfig;
};

/* The designs of this shard: index i with i % N == K - 1. */
long long sweep_shard_count(const struct sweep *sw);

/* Every design of this shard to fn, in the grid's order, from the calling
 * thread (the others only run designs); and, unless progress is NULL, how
 * many of the shard's designs have run to progress, from the calling
 * thread after each design it runs itself (rows are handed over a chunk at
 * a time, long after the designs ran).  0 (with a note in *why if fewer
 * threads could be had than asked for), or 1 if memory could not be had,
 * with *why. */
typedef void (*sweep_row_fn)(void *ctx, const struct sweep_row *row);
typedef void (*sweep_progress_fn)(void *ctx, long long done);
int sweep_run(const struct sweep *sw, sweep_row_fn fn, sweep_progress_fn progress, void *ctx,
              struct fail *why);

#endif
