/*
 * sweep_figure.h - a sweep's carpet as a figure for a report, in SVG: one
 * figure of the designs over the motor's rating (across) and the pack's
 * mass (up), each design a cell in viridis (perceptually uniform, readable
 * to colour-blind eyes and in grey) with its colour bar; the designs that
 * fail a requirement hatched, the Pareto set and the best marked; one
 * panel for each combination of --vary values.  The same marks as the
 * terminal's heat map (heatmap.h).
 */
#ifndef EVSIM_SWEEP_FIGURE_H
#define EVSIM_SWEEP_FIGURE_H

#include <stddef.h>
#include <stdio.h>

struct sweep_carpet {
    const char *title;               /* the figure's: the figure, the deck */
    const char *key;                 /* the figure drawn, for the colour bar */
    const double *x, *y;             /* the axes' values, rising */
    int nx, ny;
    int panels;                      /* maps, one for each combination of --vary values */
    const char *const *panel_titles; /* each panel's ("vehicle.payload_kg = 100"), or NULL */
    const double *z;                 /* z[(panel * nx + ix) * ny + iy]; NaN: no figure */
    const unsigned char *mark;       /* as z: HEATMAP_FAILS, _PARETO, _BEST or'ed; or NULL */
};

/* What was drawn, for a caller that checks it. */
struct sweep_figure_counts {
    size_t cells, hatched, pareto, best;
};

/* The carpet to f.  The counts to *counts (may be NULL). */
void sweep_figure_write(const struct sweep_carpet *c, FILE *f, struct sweep_figure_counts *counts);

#endif
