/*
 * solve.h - one-dimensional root finding for the models (Brent's method):
 * the terminal speed of an increment, a chopper's motor voltage.
 */
#ifndef EVSIM_SOLVE_H
#define EVSIM_SOLVE_H

typedef double (*solve_fn)(double x, void *params);

/* How close is close enough: x to within xtol, or |f(x)| <= ftol * scale(x)
 * at the solver's estimate (scale NULL for 1; ftol 0 for the interval test
 * only).  A scale lets the residual be judged against what f balances. */
struct solve_tol {
    double xtol, ftol;
    solve_fn scale;
};

/* Find x in [lo, hi] with f(x) = 0, f_lo = f(lo) and f_hi = f(hi) of
 * opposite signs (or one of them zero), to the tolerance.  The ends' values
 * are the caller's: it has just computed them to find the bracket.  Returns
 * 0 and sets *root, or a GSL status (GSL_EINVAL for no sign change,
 * GSL_EBADFUNC for a non-finite f, GSL_EMAXITER). */
int solve_bracketed(solve_fn f, void *params, double lo, double f_lo, double hi, double f_hi,
                    const struct solve_tol *tol, double *root);

#endif
