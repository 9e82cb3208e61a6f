/*
 * heatmap.h - a figure over two axes as a block of characters, for a batch
 * command's standard output: each cell a character of a ten-step ramp
 * (and, on a colour terminal, its colour), the axes labelled with their
 * values, and a legend of what each step stands for.  No curses.
 */
#ifndef EVSIM_HEATMAP_H
#define EVSIM_HEATMAP_H

#include <stdbool.h>
#include <stdio.h>

struct heatmap {
    const char *title;       /* the first line */
    const char *x_name, *y_name;   /* the axes: across (columns) and up (rows) */
    const double *x, *y;     /* their values, rising */
    int nx, ny;
    const double *z;         /* z[ix * ny + iy]; NaN: no figure (drawn blank) */
    const unsigned char *mark;   /* as z: HEATMAP_FAILS, _PARETO, _BEST or'ed; NULL: none */
    bool color;              /* ANSI 256-colour backgrounds as well as the characters */
    int width, height;       /* the most columns and map rows to use */
};

/* What a cell may be marked as: a design that fails a requirement (drawn
 * hatched, '/', without its colour), one of the Pareto set ('o'), the best
 * ('B', over 'o'). */
#define HEATMAP_FAILS 1u
#define HEATMAP_PARETO 2u
#define HEATMAP_BEST 4u

/* Draw the map to f: at most width columns and height rows of cells (an
 * axis with more values is sampled evenly, its ends kept). */
void heatmap_print(FILE *f, const struct heatmap *h);

#endif
