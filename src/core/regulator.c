/*
 * regulator.c - the report's LQR cases (Table V, VI) and the reduced-order
 * plant's responses under them (Fig 23, 24; Eq 60-68), the latter integrated
 * with GSL's ODE driver; and Table VII's figures for that plant over a
 * schedule, integrated exactly with the matrix exponential.
 */
#include <math.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_odeiv2.h>

#include "lqr.h"
#include "sim.h"

/* Eq 60's steady state: x1 = 6 u, x2 = 0.63 x1 / 0.5 = 7.56 u. */
#define PLANT_DC_KMH_PER_V 7.56
#define PLANT_DC_V_PER_V 6.0

/* Table V. */
static const double table5[7][3] = {
    { 1, 1, 1 }, { 1, 10, 1 }, { 1, 100, 1 }, { 1, 1000, 1 }, { 1, 1, 10 }, { 1, 1, 100 },
    { 1, 1, 1000 },
};

/* K3* of Table VI: the gain on the reference speed, referred to the open-loop
 * command v_as / 7.56.  From Eq 64, 67-68 with the plant's exact ratios
 * x1s = v_as / 1.26 and V_cs = v_as / 7.56: K3* = 1 + 6 K1 + 7.56 K2. */
static double reference_gain(double kx1, double kx2)
{
    return 1.0 + PLANT_DC_V_PER_V * kx1 + PLANT_DC_KMH_PER_V * kx2;
}

/* Table VI's K3* and the eigenvalues of Eq 60's A - b K' under the gains. */
static enum sim_status closed_loop(struct sim_lqr *out)
{
    struct lqr_plant p;
    double k[2] = { out->kx1, out->kx2 };

    lqr_reduced_plant(&p);
    out->k3 = reference_gain(out->kx1, out->kx2);
    return lqr_closed_loop_eigenvalues(&p, k, out->eig_re, out->eig_im) == GSL_SUCCESS
               ? SIM_OK
               : SIM_ENUMERIC;
}

enum sim_status sim_lqr_weights(double q11, double q22, double r, struct sim_lqr *out)
{
    struct lqr_plant p;
    double q[2] = { q11, q22 }, pm[4], k[2];

    memset(out, 0, sizeof *out);
    out->q11 = q11;
    out->q22 = q22;
    out->r = r;
    if (!(q11 >= 0.0) || !(q22 >= 0.0) || !(r > 0.0) || !isfinite(q11 + q22 + r))
        return SIM_EDECK;
    lqr_reduced_plant(&p);
    if (lqr_care(&p, q, r, pm, &out->residual) != GSL_SUCCESS)
        return SIM_ENUMERIC;
    lqr_gain(&p, pm, r, k);
    out->kx1 = out->k1 = k[0];
    out->kx2 = out->k2 = k[1];
    return closed_loop(out);
}

enum sim_status sim_lqr_case(int case_no, struct sim_lqr *out)
{
    enum sim_status st;

    if (case_no >= 1 && case_no <= 7) {
        st = sim_lqr_weights(table5[case_no - 1][0], table5[case_no - 1][1],
                             table5[case_no - 1][2], out);
        out->case_no = case_no;
        return st;
    }
    if (case_no != 8)
        return SIM_EDECK;
    /* Case 8: an operator in the loop as a pure gain of 1 on the velocity
     * error.  Table VI lists that gain as K1* = 1.0, K2* = 0.0; the state
     * feedback is on the speed, which its eigenvalues -5.25 +- j3.86 show. */
    memset(out, 0, sizeof *out);
    out->case_no = 8;
    out->q11 = out->q22 = out->r = (double)NAN;
    out->k1 = 1.0;
    out->k2 = 0.0;
    out->kx1 = 0.0;
    out->kx2 = 1.0;
    return closed_loop(out);
}

struct response {
    const struct sim_lqr *g;
    enum sim_lqr_test test;
    double v_as;
};

/* Eq 60 under Eq 64: x' = A x + b u + [0, 0.63] d. */
static double hill(const struct response *r, double t)
{
    /* A 3 % grade decelerates by g 0.03 = 1.0595 km/h per s; Eq 60 writes
     * it as 0.63 d. */
    return r->test == SIM_LQR_HILL && t >= 2.0 && t < 12.0
               ? -(SIM_LQR_HILL_PCT / 100.0) * 9.81 * 3.6 / 0.63
               : 0.0;
}

/* Eq 64's set-point law for the set point v_as (km/h), the reference in
 * the report's convention (K3*). */
static double set_point_law(const struct sim_lqr *g, const double *x, double v_as)
{
    return -g->kx1 * x[0] - g->kx2 * x[1] + g->k3 * v_as / PLANT_DC_KMH_PER_V;
}

static double control(const struct response *r, const double *x)
{
    return set_point_law(r->g, x, r->v_as);
}

/* Eq 60 closed by Eq 64, for GSL's integrator; the disturbance enters the
 * speed as x1 does (Eq 60's 0.63 d). */
static int plant_rhs(double t, const double *x, double *dx, void *params)
{
    const struct response *r = params;
    struct lqr_plant p;
    double u = control(r, x);

    lqr_reduced_plant(&p);
    dx[0] = p.a[0] * x[0] + p.a[1] * x[1] + p.b[0] * u;
    dx[1] = p.a[2] * x[0] + p.a[3] * x[1] + p.b[1] * u + p.a[2] * hill(r, t);
    return GSL_SUCCESS;
}

enum sim_status sim_lqr_response(const struct sim_lqr *g, enum sim_lqr_test test, double dt,
                                 double t_end, sim_lqr_fn fn, void *ctx)
{
    struct response r = { g, test, SIM_LQR_TEST_KMH };
    gsl_odeiv2_system sys = { plant_rhs, NULL, 2, &r };
    gsl_odeiv2_driver *drv;
    double x[2], t = 0.0;
    enum sim_status st = SIM_OK;

    if (!(dt > 0.0) || !(t_end > 0.0) || t_end / dt > 1e7)
        return SIM_EDECK;
    if (test == SIM_LQR_STEP) {
        x[0] = x[1] = 0.0;
    } else {
        /* At the set point: x = x_s (Eq 67). */
        x[1] = r.v_as;
        x[0] = r.v_as / 1.26;
    }
    drv = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-4, 1e-10, 1e-10);
    if (drv == NULL)
        return SIM_ENOMEM;
    for (long i = 0;; i++) {
        struct sim_lqr_sample s = { t, x[0], x[1], control(&r, x), hill(&r, t) };
        double next = (double)(i + 1) * dt;

        fn(ctx, &s);
        if (next > t_end + 1e-9)
            break;
        if (gsl_odeiv2_driver_apply(drv, &t, next, x) != GSL_SUCCESS) {
            st = SIM_ENUMERIC;
            break;
        }
    }
    gsl_odeiv2_driver_free(drv);
    return st;
}

/*
 * Table VII on the reduced-order plant.  Eq 64 with the set point of Eq 67-68
 * moving with the schedule: u = -K'(x - x_s(t)) + V_cs(t), x_s = [v_as / 1.26,
 * v_as], V_cs = v_as / 7.56 (the plant's exact ratios, as reference_gain()
 * takes them), i.e. u = -K' x + K3* v_as(t) / 7.56.  The law is the static
 * regulator of Eq 65-66 fed the schedule's speed now: nothing anticipates
 * the set point's climb, so the car lags a ramp by the loop's time constant.
 * u is not clamped: Eq 60 is linear, the Riccati law of Eq 66 is the
 * unconstrained optimum for it, and Fig 23's responses are of that plant.
 *
 * The set point is linear between the schedule's points, so with z = [x1, x2,
 * v_as, dv_as/dt] the closed loop is z' = M z between points, and
 * z(t + h) = e^(Mh) z(t) exactly (a first-order hold on the set point).  The
 * three integrals are Simpson's rule over the exact states at steps of at
 * most 1 / steps_per_s within each stretch between points.
 */
#define SEG_N 4

struct segment_sums {
    const struct sim_lqr *g;
    double sq_err, sq_effort, abs_u, peak_u, peak_x1;
};

/* The integrands at z: (x2 - v_as)^2, (u - V_cs)^2, |u|. */
static void segment_point(struct segment_sums *s, const double *z, double w)
{
    double u = set_point_law(s->g, z, z[2]);
    double du = u - z[2] / PLANT_DC_KMH_PER_V;

    s->sq_err += w * (z[1] - z[2]) * (z[1] - z[2]);
    s->sq_effort += w * du * du;
    s->abs_u += w * fabs(u);
    s->peak_u = fmax(s->peak_u, fabs(u));
    s->peak_x1 = fmax(s->peak_x1, fabs(z[0]));
}

static void apply(const gsl_matrix *e, double *z)
{
    double y[SEG_N];

    for (size_t i = 0; i < SEG_N; i++) {
        y[i] = 0.0;
        for (size_t j = 0; j < SEG_N; j++)
            y[i] += gsl_matrix_get(e, i, j) * z[j];
    }
    memcpy(z, y, sizeof y);
}

/* e = e^(M h) for the closed loop under g: Eq 60's A - b K' on the plant's
 * states, b K3* / 7.56 on the set point, whose slope is its derivative. */
static int closed_loop_exp(const struct sim_lqr *g, double h, gsl_matrix *m, gsl_matrix *e)
{
    struct lqr_plant p;
    const double k[2] = { g->kx1, g->kx2 };

    lqr_reduced_plant(&p);
    gsl_matrix_set_zero(m);
    for (size_t i = 0; i < 2; i++) {
        for (size_t j = 0; j < 2; j++)
            gsl_matrix_set(m, i, j, (p.a[i * 2 + j] - p.b[i] * k[j]) * h);
        gsl_matrix_set(m, i, 2, p.b[i] * g->k3 / PLANT_DC_KMH_PER_V * h);
    }
    gsl_matrix_set(m, 2, 3, h);
    return gsl_linalg_exponential_ss(m, e, GSL_PREC_DOUBLE);
}

enum sim_status sim_lqr_segment(const struct sim_lqr *g, const struct sim_schedule *sched,
                                double t_end, double steps_per_s, struct sim_lqr_figures *out)
{
    struct segment_sums sums = { .g = g };
    gsl_matrix *m = gsl_matrix_alloc(SEG_N, SEG_N), *e = gsl_matrix_alloc(SEG_N, SEG_N);
    size_t n = sim_schedule_count(sched);
    double z[SEG_N] = { 0.0, 0.0, 0.0, 0.0 }, cached_h = -1.0;
    enum sim_status st = SIM_OK;

    memset(out, 0, sizeof *out);
    if (m == NULL || e == NULL) {
        st = SIM_ENOMEM;
        goto done;
    }
    if (!(t_end > 0.0) || !(t_end <= sim_schedule_duration(sched)) || !(steps_per_s >= 1.0)
        || t_end * steps_per_s > 1e8 || n < 2) {
        st = SIM_EDECK;
        goto done;
    }
    for (size_t i = 0; i + 1 < n && sim_schedule_time(sched, i) < t_end; i++) {
        double t0 = sim_schedule_time(sched, i), t1 = sim_schedule_time(sched, i + 1);
        double v0 = sim_schedule_point_kmh(sched, i), v1 = sim_schedule_point_kmh(sched, i + 1);
        double span = fmin(t1, t_end) - t0, h;
        long steps = (long)ceil(span * steps_per_s - 1e-9);

        if (steps < 1)
            steps = 1;
        h = span / (double)steps;
        /* The set point at the stretch's start is the point itself (from
         * rest: x = 0 at t = 0, whatever the first point says). */
        z[2] = v0;
        z[3] = (v1 - v0) / (t1 - t0);
        if (h != cached_h) {
            if (closed_loop_exp(g, 0.5 * h, m, e) != GSL_SUCCESS) {
                st = SIM_ENUMERIC;
                goto done;
            }
            cached_h = h;
        }
        for (long k = 0; k < steps; k++) {
            segment_point(&sums, z, h / 6.0);
            apply(e, z);
            segment_point(&sums, z, 4.0 * h / 6.0);
            apply(e, z);
            segment_point(&sums, z, h / 6.0);
        }
    }
    out->seconds = t_end;
    out->rms_kmh = sqrt(sums.sq_err / t_end);
    out->effort_v2s = sums.sq_effort;
    out->abs_u_vs = sums.abs_u;
    out->peak_control_v = sums.peak_u;
    out->peak_motor_v = sums.peak_x1;
    if (!isfinite(out->rms_kmh + out->effort_v2s + out->abs_u_vs))
        st = SIM_ENUMERIC;
done:
    gsl_matrix_free(m);
    gsl_matrix_free(e);
    return st;
}

enum sim_status sim_lqr_table7(const struct sim_lqr *g, enum sim_lqr_segment_kind which,
                               struct sim_lqr_figures *out)
{
    struct sim_schedule_ref ref = {
        .cycle = which == SIM_LQR_URBAN ? SIM_CYCLE_UDDS : SIM_CYCLE_CRUISE,
        .cruise_kmh = SIM_LQR_CRUISE_KMH,
        .cruise_s = SIM_LQR_SEGMENT_S,
        .cruise_ramp_kmh_s = 0.0,
        .time_step_s = 1.0,
        .repeat = 1,
    };
    struct sim_diags diags = { .file = "Table VII" };
    struct sim_schedule *sched = NULL;
    enum sim_status st;

    memset(out, 0, sizeof *out);
    st = sim_schedule_make(&ref, SIM_COMPAT_DEFAULT, &sched, &diags);
    if (st == SIM_OK)
        st = sim_lqr_segment(g, sched, SIM_LQR_SEGMENT_S, SIM_LQR_SEGMENT_STEPS_PER_S, out);
    sim_schedule_free(sched);
    return st;
}
