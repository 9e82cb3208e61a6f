/* test_lqr.c - the LQR set-point regulator (report ch. V, Eq 60-68, Tables V-VI). */
#include "ensure.h"

#include <string.h>

#include <gsl/gsl_errno.h>

#include "lqr.h"
#include "sim.h"

/* Table VI, with case 2's misprinted -0.20 read as -2.03 (docs/design.md §10).  The
 * report's gains are cut, not rounded, to three decimals: 2.4386 prints as
 * 2.438. */
static const struct {
    double eig1, eig2, k1, k2, k3;
} table6[8] = {
    { -60.82, -0.79, 0.852, 0.475, 9.70 },     { -60.79, -2.03, 0.872, 2.438, 24.70 },
    { -60.50, -6.26, 0.937, 9.155, 75.85 },    { -57.11, -20.93, 1.125, 30.607, 239.14 },
    { -21.44, -0.75, 0.194, 0.137, 3.22 },     { -11.66, -0.60, 0.029, 0.028, 1.39 },
    { -10.18, -0.51, 0.003, 0.003, 1.04 },     { -5.25, -5.25, 1.0, 0.0, 8.59 },
};

/* K1*, K2* to three decimals and the eigenvalues to two, as Table VI prints
 * them; K3* within 0.05 (the report's is from the rounded 0.8 and 0.13 of
 * Eq 67-68, evsim's from the plant's exact ratios). */
static void table_vi(void **state)
{
    (void)state;
    for (int c = 1; c <= 8; c++) {
        struct sim_lqr g;

        assert_int_equal(sim_lqr_case(c, &g), SIM_OK);
        assert_int_equal(g.case_no, c);
        ENSURE_NEAR(g.k1, table6[c - 1].k1, 0.001);
        ENSURE_NEAR(g.k2, table6[c - 1].k2, 0.001);
        ENSURE_NEAR(g.k3, table6[c - 1].k3, 0.05);
        ENSURE_NEAR(g.eig_re[0], table6[c - 1].eig1, 0.01);
        ENSURE_NEAR(g.eig_re[1], table6[c - 1].eig2, 0.01);
        if (c < 8) {
            ENSURE_NEAR(g.eig_im[0], 0.0, 1e-9);
            assert_true(g.residual < 1e-9);
        }
    }
}

/* Case 8, an operator as a gain of 1 on the velocity error: A - b [0 1] has
 * trace -10.5 and determinant 5 + 37.8, so lambda = -5.25 +- j sqrt(42.8 -
 * 27.5625) = -5.25 +- j3.9035 (Table VI prints 3.86). */
static void case_8(void **state)
{
    struct sim_lqr g;

    (void)state;
    assert_int_equal(sim_lqr_case(8, &g), SIM_OK);
    ENSURE_NEAR(g.kx1, 0.0, 0.0);
    ENSURE_NEAR(g.kx2, 1.0, 0.0);
    ENSURE_NEAR(g.eig_im[0], sqrt(42.8 - 27.5625), 1e-9);
    ENSURE_NEAR(g.eig_im[1], -sqrt(42.8 - 27.5625), 1e-9);
    ENSURE_NEAR(g.k3, 8.56, 1e-9);
    assert_true(isnan(g.q11));
    assert_int_equal(sim_lqr_case(9, &g), SIM_EDECK);
    assert_int_equal(sim_lqr_case(0, &g), SIM_EDECK);
}

/* An independent solution of Eq 66 for the 2x2 plant: with P = [[p1 p2]
 * [p2 p3]] and b = [60 0], the three scalar equations are
 *   -20 p1 + 1.26 p2 + q11 - 3600 p1^2 / r = 0
 *   -10.5 p2 + 0.63 p3 - 3600 p1 p2 / r = 0
 *   -p3 + q22 - 3600 p2^2 / r = 0;
 * the first gives p1 from p2 (its positive root), the third p3, and the
 * second is then one equation in p2, solved here by bisection. */
static void independent_care(double q11, double q22, double r, double *k1, double *k2)
{
    double lo = 0.0, hi = sqrt(q22 * r / 3600.0), p1 = 0.0, p2 = 0.0;

    for (int it = 0; it < 200; it++) {
        double p3, g;

        p2 = 0.5 * (lo + hi);
        p1 = (-20.0 + sqrt(400.0 + 4.0 * 3600.0 / r * (1.26 * p2 + q11))) / (2.0 * 3600.0 / r);
        p3 = q22 - 3600.0 * p2 * p2 / r;
        g = -10.5 * p2 + 0.63 * p3 - 3600.0 * p1 * p2 / r;
        if (g > 0.0)
            lo = p2;
        else
            hi = p2;
    }
    *k1 = 60.0 * p1 / r;
    *k2 = 60.0 * p2 / r;
}

static void weights_of_ones_own(void **state)
{
    static const double w[][3] = { { 5, 50, 2 }, { 0.3, 7, 0.05 }, { 20, 2, 300 }, { 0, 4, 1 } };

    (void)state;
    for (size_t i = 0; i < sizeof w / sizeof w[0]; i++) {
        struct sim_lqr g;
        double k1, k2;

        assert_int_equal(sim_lqr_weights(w[i][0], w[i][1], w[i][2], &g), SIM_OK);
        independent_care(w[i][0], w[i][1], w[i][2], &k1, &k2);
        ENSURE_REL(g.k1, k1, 1e-8);
        ENSURE_REL(g.k2, k2, 1e-8);
        assert_true(g.residual < 1e-8);
        assert_true(g.eig_re[0] < 0.0 && g.eig_re[1] < 0.0);
    }
}

/* Bad weights are refused; a plant with no stabilising solution is found. */
static void bad_weights(void **state)
{
    struct sim_lqr g;
    struct lqr_plant p;
    double q[2] = { 1.0, 1.0 }, pm[4], res;

    (void)state;
    assert_int_equal(sim_lqr_weights(1, 1, 0, &g), SIM_EDECK);
    assert_int_equal(sim_lqr_weights(-1, 1, 1, &g), SIM_EDECK);
    /* An unstable mode the input cannot reach: x2' = x2, b = [60 0], no coupling. */
    lqr_reduced_plant(&p);
    p.a[2] = 0.0;
    p.a[3] = 1.0;
    assert_int_not_equal(lqr_care(&p, q, 1.0, pm, &res), GSL_SUCCESS);
}

struct trace {
    double t[2000], v[2000], u[2000];
    int n;
};

static void keep(void *ctx, const struct sim_lqr_sample *s)
{
    struct trace *tr = ctx;

    if (tr->n < 2000) {
        tr->t[tr->n] = s->t_s;
        tr->v[tr->n] = s->speed_kmh;
        tr->u[tr->n] = s->control_v;
        tr->n++;
    }
}

static double time_to(const struct trace *tr, double kmh)
{
    for (int i = 0; i < tr->n; i++) {
        if (tr->v[i] >= kmh)
            return tr->t[i];
    }
    return HUGE_VAL;
}

/* Fig 23: every case settles at the 40 km/h set point (Eq 67-68 make it the
 * steady state); case 3 gets there much sooner than case 1, case 8 between. */
static void step_response(void **state)
{
    struct trace t1 = { .n = 0 }, t3 = { .n = 0 }, t8 = { .n = 0 };
    struct sim_lqr g;

    (void)state;
    assert_int_equal(sim_lqr_case(1, &g), SIM_OK);
    assert_int_equal(sim_lqr_response(&g, SIM_LQR_STEP, 0.05, 30.0, keep, &t1), SIM_OK);
    assert_int_equal(sim_lqr_case(3, &g), SIM_OK);
    assert_int_equal(sim_lqr_response(&g, SIM_LQR_STEP, 0.05, 30.0, keep, &t3), SIM_OK);
    assert_int_equal(sim_lqr_case(8, &g), SIM_OK);
    assert_int_equal(sim_lqr_response(&g, SIM_LQR_STEP, 0.05, 30.0, keep, &t8), SIM_OK);
    ENSURE_NEAR(t1.v[t1.n - 1], SIM_LQR_TEST_KMH, 0.05);
    ENSURE_NEAR(t3.v[t3.n - 1], SIM_LQR_TEST_KMH, 1e-6);
    ENSURE_NEAR(t8.v[t8.n - 1], SIM_LQR_TEST_KMH, 1e-4);
    /* Case 1's slow pole -0.80 s^-1: 90 % in about ln 10 / 0.8 = 2.9 s;
     * case 3's -6.27: in about 0.4 s. */
    ENSURE_NEAR(time_to(&t1, 36.0), log(10.0) / 0.7976, 0.3);
    assert_true(time_to(&t3, 36.0) < 0.6);
    assert_true(time_to(&t8, 36.0) > time_to(&t3, 36.0));
    assert_true(time_to(&t8, 36.0) < time_to(&t1, 36.0));
    /* The control voltage settles at V_cs = 40 / 7.56. */
    ENSURE_NEAR(t3.u[t3.n - 1], 40.0 / 7.56, 1e-5);
}

/* Fig 24: a 3 % hill from 2 s to 12 s.  Case 1 sags furthest; cases 3 and 8
 * hold the speed closely (ch. V: "respond about equally well"). */
static void hill_response(void **state)
{
    double sag[3];
    const int cases[3] = { 1, 3, 8 };

    (void)state;
    for (int c = 0; c < 3; c++) {
        struct trace tr = { .n = 0 };
        struct sim_lqr g;
        double low = HUGE_VAL;

        assert_int_equal(sim_lqr_case(cases[c], &g), SIM_OK);
        assert_int_equal(sim_lqr_response(&g, SIM_LQR_HILL, 0.05, 20.0, keep, &tr), SIM_OK);
        ENSURE_NEAR(tr.v[0], SIM_LQR_TEST_KMH, 1e-9);
        for (int i = 0; i < tr.n; i++)
            low = fmin(low, tr.v[i]);
        sag[c] = SIM_LQR_TEST_KMH - low;
        ENSURE_NEAR(tr.v[tr.n - 1], SIM_LQR_TEST_KMH, 0.6);
    }
    assert_true(sag[0] > 3.0 * sag[1]);
    assert_true(sag[0] > 3.0 * sag[2]);
    assert_true(sag[1] < 0.5 && sag[2] < 0.5);
}

static struct sim_schedule *table7_schedule(enum sim_cycle cycle)
{
    struct sim_schedule_ref ref = {
        .cycle = cycle, .cruise_kmh = 88.0, .cruise_s = 300.0, .time_step_s = 1.0, .repeat = 1,
    };
    struct sim_diags d = { .file = "test" };
    struct sim_schedule *s = NULL;

    assert_int_equal(sim_schedule_make(&ref, SIM_COMPAT_DEFAULT, &s, &d), SIM_OK);
    return s;
}

/* Table VII on the reduced plant: the states are exact between the
 * schedule's points (the matrix exponential), the integrals Simpson's rule
 * on the steps; the figures at the default steps agree with four times as
 * many to 1e-6, and a tenth as many are within 0.1 % of the RMS (the cruise
 * step at t = 0 wakes the -60 s^-1 pole, which ten steps a second miss). */
static void table7_converges(void **state)
{
    const int cases[3] = { 1, 3, 8 };
    struct sim_schedule *seg[2] = { table7_schedule(SIM_CYCLE_UDDS),
                                    table7_schedule(SIM_CYCLE_CRUISE) };

    (void)state;
    for (int c = 0; c < 3; c++) {
        struct sim_lqr g;

        assert_int_equal(sim_lqr_case(cases[c], &g), SIM_OK);
        for (int k = 0; k < 2; k++) {
            struct sim_lqr_figures fine, dflt, coarse, named;

            assert_int_equal(sim_lqr_segment(&g, seg[k], 300.0, 4.0 * SIM_LQR_SEGMENT_STEPS_PER_S,
                                             &fine),
                             SIM_OK);
            assert_int_equal(
                sim_lqr_segment(&g, seg[k], 300.0, SIM_LQR_SEGMENT_STEPS_PER_S, &dflt), SIM_OK);
            assert_int_equal(sim_lqr_segment(&g, seg[k], 300.0, 100.0, &coarse), SIM_OK);
            ENSURE_REL(dflt.rms_kmh, fine.rms_kmh, 1e-6);
            ENSURE_REL(dflt.effort_v2s, fine.effort_v2s, 1e-6);
            ENSURE_REL(dflt.abs_u_vs, fine.abs_u_vs, 1e-6);
            ENSURE_REL(coarse.rms_kmh, fine.rms_kmh, 1e-3);
            /* sim_lqr_table7 is this with the defaults. */
            assert_int_equal(sim_lqr_table7(&g, k == 0 ? SIM_LQR_URBAN : SIM_LQR_CRUISE, &named),
                             SIM_OK);
            ENSURE_NEAR(named.rms_kmh, dflt.rms_kmh, 0.0);
            ENSURE_NEAR(named.effort_v2s, dflt.effort_v2s, 0.0);
            ENSURE_NEAR(named.seconds, 300.0, 0.0);
        }
    }
    sim_schedule_free(seg[0]);
    sim_schedule_free(seg[1]);
}

/* X of A'X + XA = -W for 2x2 A and symmetric W, by Cramer's rule on its
 * three scalar equations (unknowns X11, X12, X22). */
static void lyapunov2(const double *a, const double *w, double *x11, double *x12, double *x22)
{
    double m[3][3] = { { 2.0 * a[0], 2.0 * a[2], 0.0 },
                       { a[1], a[0] + a[3], a[2] },
                       { 0.0, 2.0 * a[1], 2.0 * a[3] } };
    double r[3] = { -w[0], -w[1], -w[3] }, det, sol[3];

    det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
          - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
          + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    for (int j = 0; j < 3; j++) {
        double t[3][3];

        memcpy(t, m, sizeof t);
        for (int i = 0; i < 3; i++)
            t[i][j] = r[i];
        sol[j] = (t[0][0] * (t[1][1] * t[2][2] - t[1][2] * t[2][1])
                  - t[0][1] * (t[1][0] * t[2][2] - t[1][2] * t[2][0])
                  + t[0][2] * (t[1][0] * t[2][1] - t[1][1] * t[2][0]))
                 / det;
    }
    *x11 = sol[0];
    *x12 = sol[1];
    *x22 = sol[2];
}

/* The cruise in closed form: with the set point held, d = x - x_s obeys
 * d' = (A - b K') d from d(0) = -x_s = -[88 / 1.26, 88], and x2 - v_as = d2,
 * u - V_cs = -K'd (Eq 64).  So each integral to infinity is d0' X d0 with X
 * from a Lyapunov equation; after 300 s the slowest pole (-0.80 s^-1) has
 * left nothing. */
static void table7_cruise_exact(void **state)
{
    const int cases[3] = { 1, 3, 8 };
    struct sim_schedule *cruise = table7_schedule(SIM_CYCLE_CRUISE);

    (void)state;
    for (int c = 0; c < 3; c++) {
        struct sim_lqr g;
        struct sim_lqr_figures f;
        double a[4], w_err[4] = { 0, 0, 0, 1 }, w_u[4], d0[2] = { -88.0 / 1.26, -88.0 };
        double x11, x12, x22, sq_err, sq_u;

        assert_int_equal(sim_lqr_case(cases[c], &g), SIM_OK);
        a[0] = -10.0 - 60.0 * g.kx1;
        a[1] = -60.0 * g.kx2;
        a[2] = 0.63;
        a[3] = -0.5;
        w_u[0] = g.kx1 * g.kx1;
        w_u[1] = w_u[2] = g.kx1 * g.kx2;
        w_u[3] = g.kx2 * g.kx2;
        lyapunov2(a, w_err, &x11, &x12, &x22);
        sq_err = x11 * d0[0] * d0[0] + 2.0 * x12 * d0[0] * d0[1] + x22 * d0[1] * d0[1];
        lyapunov2(a, w_u, &x11, &x12, &x22);
        sq_u = x11 * d0[0] * d0[0] + 2.0 * x12 * d0[0] * d0[1] + x22 * d0[1] * d0[1];
        assert_int_equal(sim_lqr_segment(&g, cruise, 300.0, SIM_LQR_SEGMENT_STEPS_PER_S, &f),
                         SIM_OK);
        ENSURE_REL(f.rms_kmh, sqrt(sq_err / 300.0), 1e-7);
        ENSURE_REL(f.effort_v2s, sq_u, 1e-6);
        /* The step asks K3* 88 / 7.56 at once, u unclamped. */
        ENSURE_REL(f.peak_control_v, g.k3 * 88.0 / 7.56, 1e-12);
    }
    sim_schedule_free(cruise);
}

/* Beyond the schedule, no steps, no segment: refused. */
static void table7_bad_arguments(void **state)
{
    struct sim_schedule *cruise = table7_schedule(SIM_CYCLE_CRUISE);
    struct sim_lqr g;
    struct sim_lqr_figures f;

    (void)state;
    assert_int_equal(sim_lqr_case(1, &g), SIM_OK);
    assert_int_equal(sim_lqr_segment(&g, cruise, 301.0, 100.0, &f), SIM_EDECK);
    assert_int_equal(sim_lqr_segment(&g, cruise, 0.0, 100.0, &f), SIM_EDECK);
    assert_int_equal(sim_lqr_segment(&g, cruise, 300.0, 0.0, &f), SIM_EDECK);
    assert_int_equal(sim_lqr_segment(&g, cruise, 300.0, (double)NAN, &f), SIM_EDECK);
    sim_schedule_free(cruise);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(table_vi),
        cmocka_unit_test(case_8),
        cmocka_unit_test(weights_of_ones_own),
        cmocka_unit_test(bad_weights),
        cmocka_unit_test(step_response),
        cmocka_unit_test(hill_response),
        cmocka_unit_test(table7_converges),
        cmocka_unit_test(table7_cruise_exact),
        cmocka_unit_test(table7_bad_arguments),
    };

    gsl_set_error_handler_off();
    return RUN_TESTS(tests);
}
