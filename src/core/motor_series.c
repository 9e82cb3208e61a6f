/* motor_series.c - the DC series motor, field and armature in series (report ch. II, Eq 32-33). */
#include <math.h>

#include "controller_dc.h"
#include "motor.h"

/* Eq 32: I_a = V_M / (R_f + R_a + n k*), where C = n k* is the back-EMF per
 * ampere of field current; Eq 33: E_a I_a = n k* I_a^2. */
static void series_at_voltage(const struct motor_model *m, double rpm, double v,
                              struct motor_point *pt)
{
    double c = rpm * m->k_star;

    motor_point_begin(pt, rpm, v);
    pt->i_a = v / (m->r_f + m->r_a + c);
    pt->i_f = pt->i_a;
    pt->i_supply = pt->i_a;
    pt->ea_ia_w = c * pt->i_a * pt->i_a;
    pt->p_in_w = v * pt->i_a;
}

/* Eq 32 inverted. */
static double series_voltage_for_current(const struct motor_model *m, double rpm, double i_a)
{
    return i_a * (m->r_f + m->r_a + rpm * m->k_star);
}

/* Eq 32: one current through both windings. */
static double series_supply_conductance(const struct motor_model *m, double rpm)
{
    return 1.0 / (m->r_a + m->r_f + rpm * m->k_star);
}

/* Any positive constants make a series motor that runs at every speed. */
static void series_check(const struct sim_motor *mc, deck_report_fn report, void *ctx)
{
    (void)mc;
    (void)report;
    (void)ctx;
}

/* VCHOP's series branch: E_a I_a from the request and the map's efficiency,
 * then I_a = sqrt(E_a I_a / C) and the pack voltage it needs through the
 * source resistance and the chopper's 3 % and 1.5 V (Eq 44-47).
 * Inline, so that VCHOP's branch (CTL_DC_STAGES) takes it in as it takes in
 * the other equations: at its size the compiler would call it. */
static inline bool series_vchop_demand(const struct motor_model *m, double rpm, double r_src,
                                       double p_req_w, double eta, struct motor_vchop *q)
{
    double c = rpm * m->k_star, r = m->r_a + m->r_f;

    if (c <= 0.0) {
        /* At rest a series motor converts no power (Eq 33). */
        q->voltage_bound = false;
        return false;
    }
    q->e = fmax(p_req_w, p_req_w * c / (eta * (c + r)));
    q->i = sqrt(q->e / c);
    q->v = q->i * (r_src + 1.03 * (r + c)) + CTL_CHOPPER_JUNCTION_V;
    q->vmax = m->max_current_a * (r_src + 1.03 * (r + c)) + CTL_CHOPPER_JUNCTION_V;
    return true;
}

static void series_vchop_at(const struct motor_model *m, double rpm, double r_src,
                            struct motor_vchop *q)
{
    double c = rpm * m->k_star, r = m->r_a + m->r_f;

    q->i = (q->v - CTL_CHOPPER_JUNCTION_V) / (r_src + 1.03 * (r + c));
    q->e = c * q->i * q->i;
}

static void series_vchop_point(const struct motor_model *m, double rpm,
                               const struct motor_vchop *q, struct motor_point *pt)
{
    double c = rpm * m->k_star, r = m->r_a + m->r_f;

    pt->rpm = rpm;
    pt->v = q->i * (r + c);
    pt->i_a = q->i;
    pt->i_f = q->i;
    pt->i_supply = q->i;
    pt->ea_ia_w = q->e;
    pt->p_in_w = q->e + q->i * q->i * r;
}

CTL_DC_STAGES(series)

static const struct motor_dc_ops series_dc = {
    .at_voltage = series_at_voltage,
    .voltage_for_current = series_voltage_for_current,
    .supply_conductance = series_supply_conductance,
    .vchop_demand = series_vchop_demand,
    .vchop_at = series_vchop_at,
    .vchop_point = series_vchop_point,
    .step_min_rpm = 0.0,
    .step_point = series_step_point,
    .step_bound_w = series_step_bound_w,
    .step_select = series_step_select,
    .chopper_at_voltage = series_chopper_at_voltage,
    .chopper_for_power = series_chopper_for_power,
    .chopper_listing = series_chopper_listing,
};

static const struct sim_motor_ops series_ops = {
    .keys = WHEN_DC,
    .check = series_check,
    .build = motor_dc_build,
    .mass_kg = motor_dc_mass_kg,
    .dc = &series_dc,
};

const struct sim_motor_kind motor_series_kind = {
    .word = "series",
    .title = "series",
    .description = "a DC series motor, field and armature in series (Eq 32-33)",
    .card_code = 1,
    .summary = motor_dc_summary,
    .report = motor_dc_report,
    .gauge = motor_dc_gauge,
    .ops = &series_ops,
};
