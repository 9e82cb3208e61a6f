/*
 * interp.h - the report's efficiency maps as two-dimensional tables with
 * bilinear interpolation (the listing's PTREFF and TRASEFF), through GSL.
 */
#ifndef EVSIM_INTERP_H
#define EVSIM_INTERP_H

#include <stddef.h>

/* What a look-up does outside the table. */
enum interp_edges {
    INTERP_CLAMP,     /* hold the edge value on every side (the default mode) */
    INTERP_LISTING    /* the listing: hold below the first row and column,
                         extrapolate linearly past the last ones (docs/design.md §12.7) */
};

struct interp_table;

/* Build a table of rows x cols values z[row * cols + col] over a strictly
 * increasing row axis (e.g. motor rpm) and column axis (e.g. % of rated
 * power).  A single row is allowed: the look-up is then linear in the column
 * only.  Returns NULL on a bad axis or no memory. */
struct interp_table *interp_table_new(size_t rows, const double *row_axis, size_t cols,
                                      const double *col_axis, const double *z);

void interp_table_free(struct interp_table *t);

/* The value at (row_x, col_x).  NaN if GSL reports a failure, so that the
 * caller's finiteness check turns it into an error. */
double interp_table_eval(struct interp_table *t, double row_x, double col_x,
                         enum interp_edges edges);

#endif
