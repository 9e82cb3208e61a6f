/* solve.c - bracketed root finding by Brent's method (Brent 1973, ch. 4).
 *
 * Written out here rather than through GSL's gsl_root_fsolver_brent: the
 * engine solves for a terminal speed at every increment, and GSL's solver
 * evaluates the bracket's ends again, returns to its caller at every
 * iteration and tests convergence there, which together cost more than the
 * few function evaluations a well-started bracket needs.  The statuses are
 * GSL's, for gsl_strerror. */
#include <float.h>
#include <stdbool.h>
#include <math.h>

#include <gsl/gsl_errno.h>

#include "solve.h"

#define SOLVE_MAX_ITER 100

/* Is b close enough: within the bracket's tolerance, or a residual small
 * against what f balances there? */
static bool residual_met(double fb, double b, const struct solve_tol *tol, void *params)
{
    return tol->ftol > 0.0
           && fabs(fb) <= tol->ftol * (tol->scale != NULL ? tol->scale(b, params) : 1.0);
}

int solve_bracketed(solve_fn f, void *params, double lo, double f_lo, double hi, double f_hi,
                    const struct solve_tol *tol, double *root)
{
    double a = lo, b = hi, fa = f_lo, fb = f_hi, c, fc, d, e;

    if (!isfinite(fa) || !isfinite(fb))
        return GSL_EBADFUNC;
    /* An end of the bracket that is a root needs no search. */
    if (fa == 0.0) {
        *root = lo;
        return GSL_SUCCESS;
    }
    if (fb == 0.0) {
        *root = hi;
        return GSL_SUCCESS;
    }
    if ((fa > 0.0) == (fb > 0.0))
        return GSL_EINVAL;
    /* b is the best estimate, [b, c] brackets the root, a is the previous b. */
    c = a;
    fc = fa;
    d = e = b - a;
    for (int iter = 0; iter < SOLVE_MAX_ITER; iter++) {
        double tol1, m;

        if ((fb > 0.0) == (fc > 0.0)) {
            c = a;
            fc = fa;
            d = e = b - a;
        }
        if (fabs(fc) < fabs(fb)) {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        tol1 = 2.0 * DBL_EPSILON * fabs(b) + 0.5 * tol->xtol;
        m = 0.5 * (c - b);
        if (fabs(m) <= tol1 || fb == 0.0 || residual_met(fb, b, tol, params)) {
            *root = b;
            return GSL_SUCCESS;
        }
        if (fabs(e) >= tol1 && fabs(fa) > fabs(fb)) {
            /* Interpolate: linearly from two points, inversely quadratically
             * from three; accept it only if it falls well inside the bracket
             * and shrinks faster than bisection has been. */
            double sr = fb / fa, p, q;

            if (a == c) {
                p = 2.0 * m * sr;
                q = 1.0 - sr;
            } else {
                double qa = fa / fc, r = fb / fc;

                p = sr * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
                q = (qa - 1.0) * (r - 1.0) * (sr - 1.0);
            }
            if (p > 0.0)
                q = -q;
            else
                p = -p;
            if (2.0 * p < fmin(3.0 * m * q - fabs(tol1 * q), fabs(e * q))) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += fabs(d) > tol1 ? d : m > 0.0 ? tol1 : -tol1;
        fb = f(b, params);
        if (!isfinite(fb))
            return GSL_EBADFUNC;
    }
    return GSL_EMAXITER;
}
