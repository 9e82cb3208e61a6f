/* interp.c - bilinear look-up in the efficiency maps (listing's PTREFF, TRASEFF) with GSL. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_interp2d.h>

#include "interp.h"

struct interp_table {
    size_t nx, ny;          /* GSL's x is our column axis, y our row axis */
    double *xa, *ya, *za;   /* GSL keeps no data: the table owns its copies */
    gsl_interp2d *interp;
    gsl_interp_accel *xacc, *yacc;   /* one accelerator per axis */
};

static int strictly_increasing(const double *a, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(a[i]) || (i > 0 && a[i] <= a[i - 1]))
            return 0;
    }
    return 1;
}

struct interp_table *interp_table_new(size_t rows, const double *row_axis, size_t cols,
                                      const double *col_axis, const double *z)
{
    struct interp_table *t;
    /* GSL's bilinear interpolation needs two points per axis.  A one-row map
     * is stored twice, one rpm apart: bilinear interpolation between two equal
     * rows is exactly the one-dimensional look-up, and stays so when clamped
     * or extrapolated. */
    size_t ny = rows == 1 ? 2 : rows;

    if (rows < 1 || cols < 2 || !strictly_increasing(row_axis, rows)
        || !strictly_increasing(col_axis, cols))
        return NULL;
    t = calloc(1, sizeof *t);
    if (t == NULL)
        return NULL;
    t->nx = cols;
    t->ny = ny;
    t->xa = malloc(cols * sizeof *t->xa);
    t->ya = malloc(ny * sizeof *t->ya);
    t->za = malloc(cols * ny * sizeof *t->za);
    t->interp = gsl_interp2d_alloc(gsl_interp2d_bilinear, cols, ny);
    t->xacc = gsl_interp_accel_alloc();
    t->yacc = gsl_interp_accel_alloc();
    if (t->xa == NULL || t->ya == NULL || t->za == NULL || t->interp == NULL
        || t->xacc == NULL || t->yacc == NULL) {
        interp_table_free(t);
        return NULL;
    }
    memcpy(t->xa, col_axis, cols * sizeof *t->xa);
    memcpy(t->ya, row_axis, rows * sizeof *t->ya);
    if (rows == 1)
        t->ya[1] = row_axis[0] + 1.0;
    for (size_t j = 0; j < ny; j++) {
        size_t src = rows == 1 ? 0 : j;
        for (size_t i = 0; i < cols; i++) {
            if (gsl_interp2d_set(t->interp, t->za, i, j, z[src * cols + i]) != GSL_SUCCESS) {
                interp_table_free(t);
                return NULL;
            }
        }
    }
    if (gsl_interp2d_init(t->interp, t->xa, t->ya, t->za, cols, ny) != GSL_SUCCESS) {
        interp_table_free(t);
        return NULL;
    }
    return t;
}

void interp_table_free(struct interp_table *t)
{
    if (t == NULL)
        return;
    if (t->interp != NULL)
        gsl_interp2d_free(t->interp);
    if (t->xacc != NULL)
        gsl_interp_accel_free(t->xacc);
    if (t->yacc != NULL)
        gsl_interp_accel_free(t->yacc);
    free(t->xa);
    free(t->ya);
    free(t->za);
    free(t);
}

static double clamp(double v, double lo, double hi)
{
    return v < lo ? lo : v > hi ? hi : v;
}

double interp_table_eval(struct interp_table *t, double row_x, double col_x,
                         enum interp_edges edges)
{
    double x = col_x, y = row_x, z;
    int status;

    if (!isfinite(x) || !isfinite(y))
        return (double)NAN;
    if (edges == INTERP_CLAMP) {
        x = clamp(x, t->xa[0], t->xa[t->nx - 1]);
        y = clamp(y, t->ya[0], t->ya[t->ny - 1]);
        status = gsl_interp2d_eval_e(t->interp, t->xa, t->ya, t->za, x, y, t->xacc,
                                     t->yacc, &z);
    } else {
        /* PTREFF/TRASEFF use the first row or column as it is below the
         * table, and the last two past its end. */
        x = fmax(x, t->xa[0]);
        y = fmax(y, t->ya[0]);
        status = gsl_interp2d_eval_extrap_e(t->interp, t->xa, t->ya, t->za, x, y,
                                            t->xacc, t->yacc, &z);
    }
    return status == GSL_SUCCESS ? z : (double)NAN;
}
