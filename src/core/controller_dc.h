/*
 * controller_dc.h - the DC controllers' work on a motor (report ch. II,
 * Eq 44-47; the listing's VSTEP and VCHOP), written once as inline functions
 * that take the motor's equations as parameters.  Each DC motor kind
 * instantiates them with its own (CTL_DC_STAGES) and offers them as its
 * motor_dc_ops' stage operations: the equations, constant there, inline into
 * the loops (the listing's I*R iteration, VSTEP's steps, the chopper's
 * solve, VCHOP's branch), so that a stage makes one call into the motor a trial where it
 * would make one a step and iteration.  Only motor kinds and controller.c
 * include this.
 */
#ifndef EVSIM_CONTROLLER_DC_H
#define EVSIM_CONTROLLER_DC_H

#include <math.h>

#include "controller.h"
#include "solve.h"

#define CTL_STEP_MAX_ITER 200   /* the listing's drop iteration contracts by R_m/(R + C) < 1 */

/* A motor kind's equations as the loops below take them (motor_dc_ops). */
typedef void ctl_dc_at_voltage_fn(const struct motor_model *m, double rpm, double v,
                                  struct motor_point *pt);
typedef double ctl_dc_conductance_fn(const struct motor_model *m, double rpm);
typedef double ctl_dc_voltage_fn(const struct motor_model *m, double rpm, double i_a);
typedef bool ctl_dc_vchop_demand_fn(const struct motor_model *m, double rpm, double r_src,
                                    double p_req_w, double eta, struct motor_vchop *q);
typedef void ctl_dc_vchop_at_fn(const struct motor_model *m, double rpm, double r_src,
                                struct motor_vchop *q);
typedef void ctl_dc_vchop_point_fn(const struct motor_model *m, double rpm,
                                   const struct motor_vchop *q, struct motor_point *pt);

/* The motor as a step stage sees it at a speed: the speed it is evaluated
 * at (no less than its kind's floor) and, for the physics' closed form, the
 * conductance it presents there, the same on every step. */
struct ctl_dc_step_motor {
    double n;                /* rpm */
    double g;                /* S; unused by the listing's iteration */
};

static inline struct ctl_dc_step_motor ctl_dc_step_motor_at(ctl_dc_conductance_fn *conductance,
                                                            const struct motor_model *m,
                                                            double rpm, bool listing)
{
    double floor = m->dc->step_min_rpm;
    struct ctl_dc_step_motor sm = { rpm < floor ? floor : rpm, 0.0 };

    if (!listing)
        sm.g = conductance(m, sm.n);
    return sm;
}

/* The motor point on step `step` without the efficiency map. */
static inline void ctl_dc_step_point_raw(ctl_dc_at_voltage_fn *at_voltage,
                                         const struct step_stage *st, const struct motor_model *m,
                                         int step, const struct ctl_dc_step_motor *sm, double vb0,
                                         double i_start, bool listing, struct ctl_point *out)
{
    double f = st->fraction[step], r = st->r_src[step], n = sm->n;
    double v;

    if (!listing) {
        /* V = f V_B0 - g V R has the closed-form fixed point below; the
         * physics also carries a shunt field's current through the network. */
        v = f * vb0 / (1.0 + sm->g * r);
        at_voltage(m, n, v, &out->motor);
    } else {
        /* The listing starts from the previous step's current and stops
         * when the drop moves by less than 0.3 V; it counts the armature
         * current only. */
        double dv = i_start * r;

        for (int iter = 0; iter < CTL_STEP_MAX_ITER; iter++) {
            v = fmax(f * vb0 - dv, 0.0);
            at_voltage(m, n, v, &out->motor);
            if (fabs(out->motor.i_a * r - dv) <= CTL_STEP_DROP_TOL_V)
                break;
            dv = out->motor.i_a * r;
        }
    }
    out->step = step;
    out->battery_a = f * (listing ? out->motor.i_a : out->motor.i_supply);
    out->battery_w = out->motor.p_in_w;
    out->current_limited = false;
    out->voltage_limited = false;
}

/* ctl_step_point (controller.h). */
static inline void ctl_dc_step_point(ctl_dc_at_voltage_fn *at_voltage,
                                     ctl_dc_conductance_fn *conductance,
                                     const struct step_stage *st, const struct motor_model *m,
                                     int step, double rpm, double vb0, double i_start, bool exact,
                                     struct ctl_point *out)
{
    struct ctl_dc_step_motor sm = ctl_dc_step_motor_at(conductance, m, rpm, !exact);

    ctl_dc_step_point_raw(at_voltage, st, m, step, &sm, vb0, i_start, !exact, out);
    motor_output(m, &out->motor);
}

/* ctl_step_bound_w (controller.h). */
static inline double ctl_dc_step_bound_w(ctl_dc_at_voltage_fn *at_voltage,
                                         ctl_dc_conductance_fn *conductance,
                                         const struct step_stage *st, const struct motor_model *m,
                                         int step, double rpm, double vb0, double *i_a)
{
    struct ctl_dc_step_motor sm = ctl_dc_step_motor_at(conductance, m, rpm, false);
    struct ctl_point pt;

    ctl_dc_step_point_raw(at_voltage, st, m, step, &sm, vb0, 0.0, false, &pt);
    *i_a = pt.motor.i_a;
    return fmin(pt.motor.p_in_w, pt.motor.ea_ia_w);
}

/* ctl_step_select (controller.h), VSTEP.  The output never exceeds
 * min(P_in, E_a I_a) (Eq 40-41 with eta <= 100 %), so a step that cannot
 * reach the share is passed over without the map look-up. */
static inline void ctl_dc_step_select(ctl_dc_at_voltage_fn *at_voltage,
                                      ctl_dc_conductance_fn *conductance,
                                      const struct step_stage *st, const struct motor_model *m,
                                      double rpm, double vb0, double p_req_w, bool exact,
                                      struct ctl_point *out)
{
    double want = CTL_STEP_ACCEPT_SHARE * p_req_w;
    double i_prev = 0.0;
    int top = st->steps - 1;
    struct ctl_dc_step_motor sm = ctl_dc_step_motor_at(conductance, m, rpm, !exact);

    for (int s = 0; s <= top; s++) {
        struct ctl_point pt;

        ctl_dc_step_point_raw(at_voltage, st, m, s, &sm, vb0, i_prev, !exact, &pt);
        if (s > 0 && pt.motor.i_a > m->max_current_a) {
            /* Fall back one step, iterating from the current just found. */
            ctl_dc_step_point(at_voltage, conductance, st, m, s - 1, rpm, vb0, pt.motor.i_a,
                              exact, out);
            out->current_limited = true;
            return;
        }
        if (s == top || fmin(pt.motor.p_in_w, pt.motor.ea_ia_w) >= want) {
            motor_output(m, &pt.motor);
            if (s == top || pt.motor.p_out_w >= want) {
                pt.voltage_limited = s == top && pt.motor.p_out_w < p_req_w;
                *out = pt;
                return;
            }
        }
        i_prev = pt.motor.i_a;
    }
}

/* ctl_chopper_max_v (controller.h).  Eq 45-47: at full conduction
 * V_M = (V_B - 1.5) / 1.03 with V_B = V_B0 - I_M R_B and I_M = g V_M, so
 * V_M = (V_B0 - 1.5) / (1.03 + g R_B). */
static inline double ctl_dc_chopper_max_v(ctl_dc_conductance_fn *conductance,
                                          ctl_dc_voltage_fn *voltage_for_current,
                                          const struct motor_model *m, double rpm, double vb0,
                                          double r_src, bool *current_limit)
{
    double g = conductance(m, rpm);
    double v_volt = fmax((vb0 - CTL_CHOPPER_JUNCTION_V) / (1.0 + CTL_CHOPPER_RESISTIVE + g * r_src),
                         0.0);
    double v_cur = voltage_for_current(m, rpm, m->max_current_a);

    *current_limit = v_cur < v_volt;
    return *current_limit ? v_cur : v_volt;
}

/* The chopper at motor voltage v, its most vmax (which the current limit
 * sets if current_limit) found once for the speed and pack. */
static inline void ctl_dc_chopper_point(ctl_dc_at_voltage_fn *at_voltage,
                                        const struct motor_model *m, double rpm, double vb0,
                                        double r_src, double v, double vmax, bool current_limit,
                                        struct ctl_point *out)
{
    double i_m, p_b, disc;

    out->current_limited = false;
    out->voltage_limited = false;
    if (v >= vmax) {
        v = vmax;
        out->current_limited = current_limit;
        out->voltage_limited = !current_limit;
    }
    if (v < 0.0)
        v = 0.0;
    at_voltage(m, rpm, v, &out->motor);
    motor_output(m, &out->motor);
    out->step = -1;
    /* Eq 44 with Eq 45's E_a ~ V_M: the chopper draws (V_M + 1.5 + 0.03 V_M) I_M. */
    i_m = out->motor.i_supply;
    p_b = ((1.0 + CTL_CHOPPER_RESISTIVE) * v + CTL_CHOPPER_JUNCTION_V) * i_m;
    disc = fmax(vb0 * vb0 - 4.0 * r_src * p_b, 0.0);
    /* The smaller root of R_B I^2 - V_B0 I + P_B = 0, in the form that does
     * not cancel when R_B I is small against V_B0. */
    out->battery_a = p_b > 0.0 ? 2.0 * p_b / (vb0 + sqrt(disc)) : 0.0;
    out->battery_w = p_b;
}

/* ctl_chopper_at_voltage (controller.h). */
static inline void ctl_dc_chopper_at_voltage(ctl_dc_at_voltage_fn *at_voltage,
                                             ctl_dc_conductance_fn *conductance,
                                             ctl_dc_voltage_fn *voltage_for_current,
                                             const struct motor_model *m, double rpm, double vb0,
                                             double r_src, double v, struct ctl_point *out)
{
    bool current_limit;
    double vmax = ctl_dc_chopper_max_v(conductance, voltage_for_current, m, rpm, vb0, r_src,
                                       &current_limit);

    ctl_dc_chopper_point(at_voltage, m, rpm, vb0, r_src, v, vmax, current_limit, out);
}

/* The solver's view: the chopper's most is the same at every voltage it tries. */
struct ctl_dc_chopper_target {
    const struct motor_model *m;
    double rpm, vb0, r_src, p_req_w, vmax;
    bool current_limit;
};

/* The solver's function: the output at voltage v less the request. */
static inline double ctl_dc_chopper_shortfall(ctl_dc_at_voltage_fn *at_voltage, double v,
                                              void *params)
{
    const struct ctl_dc_chopper_target *t = params;
    struct ctl_point pt;

    ctl_dc_chopper_point(at_voltage, t->m, t->rpm, t->vb0, t->r_src, v, t->vmax, t->current_limit,
                         &pt);
    return pt.motor.p_out_w - t->p_req_w;
}

/* ctl_chopper_for_power (controller.h); shortfall is ctl_dc_chopper_shortfall
 * with the same at_voltage. */
static inline int ctl_dc_chopper_for_power(ctl_dc_at_voltage_fn *at_voltage,
                                           ctl_dc_conductance_fn *conductance,
                                           ctl_dc_voltage_fn *voltage_for_current,
                                           solve_fn shortfall, const struct motor_model *m,
                                           double rpm, double vb0, double r_src, double p_req_w,
                                           struct ctl_point *out)
{
    bool current_limit;
    double vmax = ctl_dc_chopper_max_v(conductance, voltage_for_current, m, rpm, vb0, r_src,
                                       &current_limit);
    struct ctl_dc_chopper_target t = { m, rpm, vb0, r_src, p_req_w, vmax, current_limit };
    double v, lo, hi, flo, fhi;
    /* To a milliwatt of the request, far inside the increment's own balance. */
    struct solve_tol tol = { 0.0, 1e-3, NULL };
    int status;

    if (p_req_w <= 0.0) {
        ctl_dc_chopper_point(at_voltage, m, rpm, vb0, r_src, 0.0, vmax, current_limit, out);
        return 0;
    }
    ctl_dc_chopper_point(at_voltage, m, rpm, vb0, r_src, vmax, vmax, current_limit, out);
    if (out->motor.p_out_w <= p_req_w)
        return 0;
    /* The input is V^2 times the motor's conductance, so the output grows
     * about as V^2: start the bracket there and widen it if need be. */
    v = vmax * sqrt(p_req_w / out->motor.p_out_w);
    lo = 0.98 * v;
    hi = fmin(1.02 * v, vmax);
    flo = shortfall(lo, &t);
    fhi = shortfall(hi, &t);
    /* Otherwise the whole range: nothing at rest, the most at vmax. */
    if (flo > 0.0) {
        lo = 0.0;
        flo = -p_req_w;
    }
    if (fhi < 0.0) {
        hi = vmax;
        fhi = out->motor.p_out_w - p_req_w;
    }
    tol.xtol = 1e-9 * vmax;
    status = solve_bracketed(shortfall, &t, lo, flo, hi, fhi, &tol, &v);
    if (status != 0)
        return status;
    ctl_dc_chopper_point(at_voltage, m, rpm, vb0, r_src, v, vmax, current_limit, out);
    return 0;
}

/* ctl_chopper_listing (controller.h), VCHOP as docs/design.md §12.6 reads
 * it: the motor kind's branch finds the point for the request (motor_vchop);
 * exact delivery when neither limit holds, else the point at the limit that
 * holds. */
static inline void ctl_dc_chopper_listing(ctl_dc_at_voltage_fn *at_voltage,
                                          ctl_dc_vchop_demand_fn *vchop_demand,
                                          ctl_dc_vchop_at_fn *vchop_at,
                                          ctl_dc_vchop_point_fn *vchop_point,
                                          const struct motor_model *m, double rpm, double vb0,
                                          double r_src, double p_req_w, struct ctl_point *out,
                                          bool *exact)
{
    double eta = motor_eff_pct(m, rpm, p_req_w) / 100.0;
    struct motor_vchop q;
    bool limited = false;

    out->step = -1;
    out->current_limited = false;
    out->voltage_limited = false;
    *exact = false;
    if (!vchop_demand(m, rpm, r_src, p_req_w, eta, &q)) {
        at_voltage(m, rpm, 0.0, &out->motor);
        out->battery_a = 0.0;
        out->battery_w = 0.0;
        out->voltage_limited = q.voltage_bound;
        return;
    }
    if (q.v > q.vmax) {
        limited = true;
        q.v = q.vmax;
        q.i = m->max_current_a;
    }
    if (q.v <= vb0 && !limited) {
        *exact = true;
        vchop_point(m, rpm, &q, &out->motor);
        out->motor.p_in_w = p_req_w / eta;
        out->motor.eff_pct = eta * 100.0;
        out->motor.p_out_w = p_req_w;
        out->battery_a = q.i;
        out->battery_w = out->motor.p_in_w;
        return;
    }
    if (q.v > vb0) {
        q.v = vb0;
        out->voltage_limited = true;
    } else {
        out->current_limited = true;
    }
    vchop_at(m, rpm, r_src, &q);
    vchop_point(m, rpm, &q, &out->motor);
    out->motor.eff_pct = motor_eff_pct(m, rpm, q.e);
    out->motor.p_out_w = fmin(out->motor.eff_pct / 100.0 * out->motor.p_in_w, q.e);
    out->battery_a = q.i;
    out->battery_w = out->motor.p_in_w;
}

/*
 * A DC motor kind's stage operations (motor_dc_ops' step_point ...
 * chopper_listing): the functions above with its own equations.  In
 * motor_NAME.c, after NAME_at_voltage, NAME_supply_conductance,
 * NAME_voltage_for_current, NAME_vchop_demand, NAME_vchop_at and
 * NAME_vchop_point, CTL_DC_STAGES(NAME) defines NAME_step_point,
 * NAME_step_bound_w, NAME_step_select, NAME_chopper_at_voltage,
 * NAME_chopper_for_power and NAME_chopper_listing for its motor_dc_ops.
 */
#define CTL_DC_STAGES(name)                                                                    \
    static void name##_step_point(const struct step_stage *st, const struct motor_model *m,    \
                                  int step, double rpm, double vb0, double i_start,            \
                                  bool exact, struct ctl_point *out)                           \
    {                                                                                          \
        ctl_dc_step_point(name##_at_voltage, name##_supply_conductance, st, m, step, rpm, vb0, \
                          i_start, exact, out);                                                \
    }                                                                                          \
    static double name##_step_bound_w(const struct step_stage *st,                             \
                                      const struct motor_model *m, int step, double rpm,       \
                                      double vb0, double *i_a)                                 \
    {                                                                                          \
        return ctl_dc_step_bound_w(name##_at_voltage, name##_supply_conductance, st, m, step,  \
                                   rpm, vb0, i_a);                                             \
    }                                                                                          \
    static void name##_step_select(const struct step_stage *st, const struct motor_model *m,   \
                                   double rpm, double vb0, double p_req_w, bool exact,         \
                                   struct ctl_point *out)                                      \
    {                                                                                          \
        ctl_dc_step_select(name##_at_voltage, name##_supply_conductance, st, m, rpm, vb0,      \
                           p_req_w, exact, out);                                               \
    }                                                                                          \
    static void name##_chopper_at_voltage(const struct motor_model *m, double rpm, double vb0, \
                                          double r_src, double v, struct ctl_point *out)       \
    {                                                                                          \
        ctl_dc_chopper_at_voltage(name##_at_voltage, name##_supply_conductance,                \
                                  name##_voltage_for_current, m, rpm, vb0, r_src, v, out);     \
    }                                                                                          \
    static double name##_chopper_shortfall(double v, void *params)                             \
    {                                                                                          \
        return ctl_dc_chopper_shortfall(name##_at_voltage, v, params);                         \
    }                                                                                          \
    static int name##_chopper_for_power(const struct motor_model *m, double rpm, double vb0,   \
                                        double r_src, double p_req_w, struct ctl_point *out)   \
    {                                                                                          \
        return ctl_dc_chopper_for_power(name##_at_voltage, name##_supply_conductance,          \
                                        name##_voltage_for_current, name##_chopper_shortfall,  \
                                        m, rpm, vb0, r_src, p_req_w, out);                     \
    }                                                                                          \
    static void name##_chopper_listing(const struct motor_model *m, double rpm, double vb0,    \
                                       double r_src, double p_req_w, struct ctl_point *out,    \
                                       bool *exact)                                            \
    {                                                                                          \
        ctl_dc_chopper_listing(name##_at_voltage, name##_vchop_demand, name##_vchop_at,        \
                               name##_vchop_point, m, rpm, vb0, r_src, p_req_w, out, exact);   \
    }

#endif
