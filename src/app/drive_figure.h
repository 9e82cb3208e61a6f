/*
 * drive_figure.h - a drive as a figure for a report, in SVG: the schedule,
 * its tolerance band (docs/design.md §14) and the speed driven, the
 * stretches outside the band marked; who drove each stretch; and beneath,
 * on the same time axis, the motor's armature current and the battery's
 * charge left.  Axes in their units, a title naming the deck, the schedule
 * and the driver.  `evsim run --svg` and `evsim replay --batch --svg`
 * collect one as the records come and write it at the end.
 */
#ifndef EVSIM_DRIVE_FIGURE_H
#define EVSIM_DRIVE_FIGURE_H

#include <stdio.h>

#include "sim.h"

struct drive_figure;

/* An empty figure, or NULL when memory is short. */
struct drive_figure *drive_figure_new(void);
void drive_figure_free(struct drive_figure *fig);

/* One increment's record, in the order they come.  0, or -1 when memory
 * is short (the figure is then incomplete: write none). */
int drive_figure_add(struct drive_figure *fig, const struct sim_record *r);

/* The deck's name and the schedule's, for the title (copied). */
void drive_figure_title(struct drive_figure *fig, const char *deck, const char *schedule);

/* From t_s on, `who` drives ("" or NULL: the schedule itself).  0, or -1
 * when memory is short. */
int drive_figure_driver(struct drive_figure *fig, double t_s, const char *who);

/* What a figure drew, for a caller that checks it. */
struct drive_figure_counts {
    size_t samples;                  /* records drawn from */
    size_t outside;                  /* stretches outside the band, each marked */
    size_t stretches;                /* stretches of who drove */
};

/* The figure to f, titled with the deck's name, the schedule's and who
 * drove (each stretch's driver in turn); the numbers of what it drew to
 * *counts (may be NULL).  0, or -1 when memory is short (nothing written). */
int drive_figure_write(const struct drive_figure *fig, FILE *f, struct drive_figure_counts *counts);

#endif
