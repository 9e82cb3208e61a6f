/*
 * sweep_judge.h - which designs of a sweep do the job, and which of those
 * is best: requirements on any figure a row has (`--require
 * rms_deviation_kmh<=3`), each row met or failed and by which; the
 * designs no other beats on two figures (`--pareto range_km,-battery_kg`);
 * the best on one figure of those that meet the requirements; and how
 * many did, or which requirement failed most.  Rows come one at a time in
 * the grid's order; the Pareto set is kept as it grows, never the rows.
 */
#ifndef EVSIM_SWEEP_JUDGE_H
#define EVSIM_SWEEP_JUDGE_H

#include <stdbool.h>
#include <stddef.h>

#include "report.h"
#include "sweep.h"

struct fail;

#define JUDGE_MAX_REQUIRE 16

enum judge_op { JUDGE_LE, JUDGE_GE, JUDGE_LT, JUDGE_GT };

struct requirement {
    char text[128];                  /* as given: "range_km>=80" */
    char key[64];
    int fig;                         /* its index among a row's figures */
    enum judge_op op;
    double value;
};

/* A figure to make large (sign +1) or small (-1). */
struct objective {
    char key[64];
    int fig;
    int sign;
};

/* A design kept: where on the grid, and its figures on the objectives. */
struct judged_design {
    long long index;
    double values[SWEEP_MAX_AXES];
    double a, b;                     /* the objectives' figures (b: the Pareto set's second) */
};

struct sweep_judge {
    struct requirement req[JUDGE_MAX_REQUIRE];
    int nreq;
    struct objective pareto[2];
    bool has_pareto;
    struct objective best_by;        /* the figure the best is best on */
    bool has_best_by;
    long long ran, met;              /* designs that ran; of those, that meet every requirement */
    long long failed_by[JUDGE_MAX_REQUIRE];
    struct judged_design *front;     /* the Pareto set so far */
    size_t nfront, cap;
    struct judged_design best;
    bool has_best;
};

/* A judge with no requirement, no Pareto figures and no figure to be best on. */
void judge_init(struct sweep_judge *j);
void judge_free(struct sweep_judge *j);

/* --require TEXT: "KEY<=V", ">=", "<" or ">" of a numeric figure the rows
 * have.  0, or EXIT_BAD_INPUT with what is wrong in *why (a name not among
 * the figures is refused with their list). */
int judge_require(struct sweep_judge *j, const char *text, const struct report_figure *names,
                  int nfig, struct fail *why);

/* --pareto A,B: two figures, each to make large, or small when it begins
 * with '-'.  0, or EXIT_BAD_INPUT with *why. */
int judge_pareto(struct sweep_judge *j, const char *text, const struct report_figure *names,
                 int nfig, struct fail *why);

/* The figure the best is best on, and which way (+1 large, -1 small). */
void judge_best_by(struct sweep_judge *j, const char *key, int fig, int sign);

/* Which way a summary figure is better: +1 large (range_km), -1 small
 * (rms_deviation_kmh, a cost), 0 neither (the time, the passes). */
int judge_better(const char *key);

/* One row, in the grid's order: whether it meets every requirement (a
 * design that did not run meets none), and those it fails, bit i for
 * requirement i.  0, or -1 if memory for the Pareto set could not be had. */
int judge_row(struct sweep_judge *j, const struct sweep_row *row, bool *meets, unsigned *failed);

/* The texts of the requirements in failed (judge_row's), "; " between them. */
void judge_fails_text(const struct sweep_judge *j, unsigned failed, char *buf, size_t n);

/* The Pareto set in order, the best on its first figure first (and so the
 * worst on its second). */
void judge_front_sorted(struct sweep_judge *j);

/* The requirement most designs failed, or -1. */
int judge_most_failed(const struct sweep_judge *j);

#endif
