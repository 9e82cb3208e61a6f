/* lqr.c - the Riccati equation, gain and closed-loop eigenvalues of the LQR set-point regulator (report ch. V, Eq 60-68). */
#include <math.h>
#include <stdbool.h>
#include <string.h>

#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_permutation.h>
#include <gsl/gsl_vector.h>

#include "lqr.h"

#define LQR_NEWTON_STEPS 50
#define LQR_TOL 1e-12

/* Eq 60: x1' = -10 x1 + 60 u; x2' = 0.63 x1 - 0.5 x2 (+ 0.63 d). */
void lqr_reduced_plant(struct lqr_plant *p)
{
    memset(p, 0, sizeof *p);
    p->n = 2;
    p->a[0] = -10.0;
    p->a[1] = 0.0;
    p->a[2] = 0.63;
    p->a[3] = -0.5;
    p->b[0] = 60.0;
    p->b[1] = 0.0;
}

/* The left side of Eq 66 for P; its largest |entry|. */
static double care_residual(const struct lqr_plant *p, const double *q, double r, const double *pm)
{
    size_t n = p->n;
    double pb[LQR_MAX_N], worst = 0.0;

    for (size_t i = 0; i < n; i++) {
        pb[i] = 0.0;
        for (size_t k = 0; k < n; k++)
            pb[i] += pm[i * n + k] * p->b[k];
    }
    for (size_t i = 0; i < n; i++) {
        for (size_t j = 0; j < n; j++) {
            double v = (i == j ? q[i] : 0.0) - pb[i] * pb[j] / r;

            for (size_t k = 0; k < n; k++)
                v += p->a[k * n + i] * pm[k * n + j] + pm[i * n + k] * p->a[k * n + j];
            if (fabs(v) > worst)
                worst = fabs(v);
        }
    }
    return worst;
}

/* Solve the Lyapunov equation Ac' X + X Ac = -M for X (n x n) as the linear
 * system (I kron Ac' + Ac' kron I) vec X = -vec M, with GSL's LU. */
static int lyapunov(const double *ac, const double *m, size_t n, double *x)
{
    size_t nn = n * n;
    gsl_matrix *big = gsl_matrix_calloc(nn, nn);
    gsl_vector *rhs = gsl_vector_alloc(nn), *sol = gsl_vector_alloc(nn);
    gsl_permutation *perm = gsl_permutation_alloc(nn);
    int sign, st;

    if (big == NULL || rhs == NULL || sol == NULL || perm == NULL) {
        st = GSL_ENOMEM;
        goto done;
    }
    /* Row (i, j) of  sum_k Ac[k][i] X[k][j] + X[i][k] Ac[k][j]  = -M[i][j]. */
    for (size_t i = 0; i < n; i++) {
        for (size_t j = 0; j < n; j++) {
            size_t row = i * n + j;

            for (size_t k = 0; k < n; k++) {
                *gsl_matrix_ptr(big, row, k * n + j) += ac[k * n + i];
                *gsl_matrix_ptr(big, row, i * n + k) += ac[k * n + j];
            }
            gsl_vector_set(rhs, row, -m[i * n + j]);
        }
    }
    st = gsl_linalg_LU_decomp(big, perm, &sign);
    if (st == GSL_SUCCESS)
        st = gsl_linalg_LU_solve(big, perm, rhs, sol);
    if (st == GSL_SUCCESS) {
        for (size_t i = 0; i < nn; i++)
            x[i] = gsl_vector_get(sol, i);
    }
done:
    gsl_matrix_free(big);
    gsl_vector_free(rhs);
    gsl_vector_free(sol);
    gsl_permutation_free(perm);
    return st;
}

/* The Hamiltonian [[A, -b b'/r], [-Q, -A']]: its n eigenvectors of negative
 * real part span [X1; X2], and P = X2 X1^-1 (real for a real plant). */
static int hamiltonian_guess(const struct lqr_plant *p, const double *q, double r, double *pm)
{
    size_t n = p->n, m = 2 * n, found = 0;
    gsl_matrix *h = gsl_matrix_calloc(m, m);
    gsl_vector_complex *eval = gsl_vector_complex_alloc(m);
    gsl_matrix_complex *evec = gsl_matrix_complex_alloc(m, m);
    gsl_eigen_nonsymmv_workspace *w = gsl_eigen_nonsymmv_alloc(m);
    gsl_matrix *x1 = gsl_matrix_alloc(n, n), *x2 = gsl_matrix_alloc(n, n);
    gsl_matrix *inv = gsl_matrix_alloc(n, n);
    gsl_permutation *perm = gsl_permutation_alloc(n);
    int st = GSL_SUCCESS, sign;

    if (h == NULL || eval == NULL || evec == NULL || w == NULL || x1 == NULL || x2 == NULL
        || inv == NULL || perm == NULL) {
        st = GSL_ENOMEM;
        goto done;
    }
    for (size_t i = 0; i < n; i++) {
        for (size_t j = 0; j < n; j++) {
            gsl_matrix_set(h, i, j, p->a[i * n + j]);
            gsl_matrix_set(h, i, n + j, -p->b[i] * p->b[j] / r);
            gsl_matrix_set(h, n + i, j, i == j ? -q[i] : 0.0);
            gsl_matrix_set(h, n + i, n + j, -p->a[j * n + i]);
        }
    }
    st = gsl_eigen_nonsymmv(h, eval, evec, w);
    if (st != GSL_SUCCESS)
        goto done;
    /* The stable eigenvectors; a complex pair gives its real and imaginary
     * parts, which span the same real subspace. */
    for (size_t k = 0; k < m && found < n; k++) {
        gsl_complex lambda = gsl_vector_complex_get(eval, k);

        if (GSL_REAL(lambda) >= 0.0)
            continue;
        for (size_t i = 0; i < n; i++) {
            gsl_complex top = gsl_matrix_complex_get(evec, i, k);
            gsl_complex bottom = gsl_matrix_complex_get(evec, n + i, k);
            bool imag_part = GSL_IMAG(lambda) < 0.0;

            gsl_matrix_set(x1, i, found, imag_part ? GSL_IMAG(top) : GSL_REAL(top));
            gsl_matrix_set(x2, i, found, imag_part ? GSL_IMAG(bottom) : GSL_REAL(bottom));
        }
        found++;
    }
    if (found < n) {
        st = GSL_ENOPROG;
        goto done;
    }
    st = gsl_linalg_LU_decomp(x1, perm, &sign);
    if (st == GSL_SUCCESS)
        st = gsl_linalg_LU_invert(x1, perm, inv);
    if (st != GSL_SUCCESS)
        goto done;
    for (size_t i = 0; i < n; i++) {
        for (size_t j = 0; j < n; j++) {
            double v = 0.0;

            for (size_t k = 0; k < n; k++)
                v += gsl_matrix_get(x2, i, k) * gsl_matrix_get(inv, k, j);
            pm[i * n + j] = v;
        }
    }
    /* Symmetric by construction, to rounding. */
    for (size_t i = 0; i < n; i++) {
        for (size_t j = i + 1; j < n; j++)
            pm[i * n + j] = pm[j * n + i] = 0.5 * (pm[i * n + j] + pm[j * n + i]);
    }
done:
    gsl_matrix_free(h);
    gsl_vector_complex_free(eval);
    gsl_matrix_complex_free(evec);
    if (w != NULL)
        gsl_eigen_nonsymmv_free(w);
    gsl_matrix_free(x1);
    gsl_matrix_free(x2);
    gsl_matrix_free(inv);
    gsl_permutation_free(perm);
    return st;
}

/* Eq 65: K' = b' P / r. */
void lqr_gain(const struct lqr_plant *p, const double *pm, double r, double *k)
{
    size_t n = p->n;

    for (size_t j = 0; j < n; j++) {
        k[j] = 0.0;
        for (size_t i = 0; i < n; i++)
            k[j] += p->b[i] * pm[i * n + j];
        k[j] /= r;
    }
}

/* Newton-Kleinman: from a stabilising gain, P_{k+1} solves
 * (A - b K_k)' P + P (A - b K_k) = -(Q + r K_k K_k'). */
int lqr_care(const struct lqr_plant *p, const double *q, double r, double *pm, double *residual)
{
    size_t n = p->n;
    double k[LQR_MAX_N], ac[LQR_MAX_N * LQR_MAX_N], mm[LQR_MAX_N * LQR_MAX_N];
    double next[LQR_MAX_N * LQR_MAX_N], re[LQR_MAX_N], im[LQR_MAX_N];
    int st;

    if (!(r > 0.0) || n < 1 || n > LQR_MAX_N)
        return GSL_EINVAL;
    for (size_t i = 0; i < n; i++) {
        if (!(q[i] >= 0.0))
            return GSL_EINVAL;
    }
    st = hamiltonian_guess(p, q, r, pm);
    if (st != GSL_SUCCESS)
        return st;
    for (int it = 0; it < LQR_NEWTON_STEPS; it++) {
        double change = 0.0;

        lqr_gain(p, pm, r, k);
        for (size_t i = 0; i < n; i++) {
            for (size_t j = 0; j < n; j++) {
                ac[i * n + j] = p->a[i * n + j] - p->b[i] * k[j];
                mm[i * n + j] = (i == j ? q[i] : 0.0) + r * k[i] * k[j];
            }
        }
        st = lyapunov(ac, mm, n, next);
        if (st != GSL_SUCCESS)
            return st;
        for (size_t i = 0; i < n * n; i++) {
            change = fmax(change, fabs(next[i] - pm[i]));
            pm[i] = next[i];
        }
        if (change <= LQR_TOL * (1.0 + fabs(pm[0])))
            break;
    }
    *residual = care_residual(p, q, r, pm);
    /* The answer must stabilise the loop. */
    lqr_gain(p, pm, r, k);
    st = lqr_closed_loop_eigenvalues(p, k, re, im);
    if (st != GSL_SUCCESS)
        return st;
    for (size_t i = 0; i < n; i++) {
        if (!(re[i] < 0.0))
            return GSL_ENOPROG;
    }
    return GSL_SUCCESS;
}

/* The closed loop of Eq 60 under Eq 64: the eigenvalues of A - b K'. */
int lqr_closed_loop_eigenvalues(const struct lqr_plant *p, const double *k, double *re, double *im)
{
    size_t n = p->n;
    gsl_matrix *ac = gsl_matrix_alloc(n, n);
    gsl_vector_complex *eval = gsl_vector_complex_alloc(n);
    gsl_eigen_nonsymm_workspace *w = gsl_eigen_nonsymm_alloc(n);
    int st;

    if (ac == NULL || eval == NULL || w == NULL) {
        st = GSL_ENOMEM;
        goto done;
    }
    for (size_t i = 0; i < n; i++) {
        for (size_t j = 0; j < n; j++)
            gsl_matrix_set(ac, i, j, p->a[i * n + j] - p->b[i] * k[j]);
    }
    st = gsl_eigen_nonsymm(ac, eval, w);
    if (st != GSL_SUCCESS)
        goto done;
    for (size_t i = 0; i < n; i++) {
        re[i] = GSL_REAL(gsl_vector_complex_get(eval, i));
        im[i] = GSL_IMAG(gsl_vector_complex_get(eval, i));
    }
    /* Most negative first, a complex pair with its positive imaginary part first. */
    for (size_t i = 1; i < n; i++) {
        for (size_t j = i; j > 0 && (re[j] < re[j - 1] || (re[j] == re[j - 1] && im[j] > im[j - 1]));
             j--) {
            double t = re[j];

            re[j] = re[j - 1];
            re[j - 1] = t;
            t = im[j];
            im[j] = im[j - 1];
            im[j - 1] = t;
        }
    }
done:
    gsl_matrix_free(ac);
    gsl_vector_complex_free(eval);
    if (w != NULL)
        gsl_eigen_nonsymm_free(w);
    return st;
}
