/* solve.c - bracketed root finding with GSL's Brent solver. */
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include "solve.h"

#define SOLVE_MAX_ITER 100

struct solver {
    gsl_root_fsolver *brent;
};

struct solver *solve_new(void)
{
    struct solver *s = malloc(sizeof *s);

    if (s == NULL)
        return NULL;
    s->brent = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    if (s->brent == NULL) {
        free(s);
        return NULL;
    }
    return s;
}

void solve_free(struct solver *s)
{
    if (s == NULL)
        return;
    gsl_root_fsolver_free(s->brent);
    free(s);
}

int solve_bracketed(struct solver *s, solve_fn f, void *params, double lo, double hi,
                    const struct solve_tol *tol, double *root)
{
    gsl_function fn = { f, params };
    double flo = f(lo, params), fhi = f(hi, params);
    int status;

    if (!isfinite(flo) || !isfinite(fhi))
        return GSL_EBADFUNC;
    /* An end of the bracket that is a root needs no search (and GSL would
     * refuse a bracket without a strict sign change). */
    if (flo == 0.0) {
        *root = lo;
        return GSL_SUCCESS;
    }
    if (fhi == 0.0) {
        *root = hi;
        return GSL_SUCCESS;
    }
    if ((flo > 0.0) == (fhi > 0.0))
        return GSL_EINVAL;
    status = gsl_root_fsolver_set(s->brent, &fn, lo, hi);
    if (status != GSL_SUCCESS)
        return status;
    for (int iter = 0; iter < SOLVE_MAX_ITER; iter++) {
        status = gsl_root_fsolver_iterate(s->brent);
        if (status != GSL_SUCCESS)
            return status;
        lo = gsl_root_fsolver_x_lower(s->brent);
        hi = gsl_root_fsolver_x_upper(s->brent);
        *root = gsl_root_fsolver_root(s->brent);
        /* The callers' f remembers its recent values, so this costs nothing. */
        if (gsl_root_test_interval(lo, hi, tol->xtol, 0.0) == GSL_SUCCESS)
            return GSL_SUCCESS;
        if (tol->ftol > 0.0) {
            double fr = fabs(f(*root, params));

            if (fr <= tol->ftol * (tol->scale != NULL ? tol->scale(*root, params) : 1.0))
                return GSL_SUCCESS;
        }
    }
    return GSL_EMAXITER;
}
