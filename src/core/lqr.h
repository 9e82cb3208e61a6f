/*
 * lqr.h - the optimal set-point regulator of report ch. V (Eq 60-68): the
 * continuous-time algebraic Riccati equation for a small linear plant, its
 * gain, and the closed loop's eigenvalues, with GSL's linear algebra.
 */
#ifndef EVSIM_LQR_H
#define EVSIM_LQR_H

#include <stddef.h>

#define LQR_MAX_N 4

/* A single-input plant x' = A x + b u, n states, row-major A. */
struct lqr_plant {
    size_t n;
    double a[LQR_MAX_N * LQR_MAX_N];
    double b[LQR_MAX_N];
};

/* Eq 60-62: the reduced-order EV, x1 motor voltage (V), x2 velocity (km/h),
 * u the controller voltage V_c (V). */
void lqr_reduced_plant(struct lqr_plant *p);

/* Eq 66: the stabilising P of A'P + PA + Q - P b b' P / r = 0 for diagonal
 * Q >= 0 (q[i]) and r > 0: the Hamiltonian's stable invariant subspace
 * (gsl_eigen_nonsymmv), refined by Newton-Kleinman steps.  *residual is the
 * largest |entry| of the left side at the answer.  Returns 0, or a GSL status
 * (GSL_EINVAL for r <= 0 or a negative q, GSL_ENOPROG if no stabilising
 * solution was found). */
int lqr_care(const struct lqr_plant *p, const double *q, double r, double *pmat,
             double *residual);

/* Eq 65: K' = b' P / r. */
void lqr_gain(const struct lqr_plant *p, const double *pmat, double r, double *k);

/* Eigenvalues of A - b K' (re[i], im[i]), sorted by real part, most negative
 * first.  Returns 0 or a GSL status. */
int lqr_closed_loop_eigenvalues(const struct lqr_plant *p, const double *k, double *re,
                                double *im);

#endif
