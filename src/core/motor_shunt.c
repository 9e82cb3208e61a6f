/*
 * motor_shunt.c - the DC shunt motor: separately excited, its field on the
 * armature's voltage (report ch. II, Eq 34-37).
 */
#include <math.h>
#include <stdio.h>

#include "controller_dc.h"
#include "motor.h"

/* Eq 35: I_f = V_f / R_f with V_f = V_a; Eq 36: I_a = (V - n k* V/R_f) / R_a;
 * Eq 37: E_a I_a = n k* V (V - n k* V/R_f) / (R_a R_f).  Turning above its
 * no-load speed (n k* >= R_f) it would drive current back; the controller's
 * contactors and diodes block it, so its armature current is 0. */
static void shunt_at_voltage(const struct motor_model *m, double rpm, double v,
                             struct motor_point *pt)
{
    double c = rpm * m->k_star;

    motor_point_begin(pt, rpm, v);
    pt->i_f = v / m->r_f;
    pt->i_a = v * (1.0 - c / m->r_f) / m->r_a;
    if (pt->i_a < 0.0)
        pt->i_a = 0.0;
    pt->i_supply = pt->i_a + pt->i_f;
    pt->ea_ia_w = c * pt->i_f * pt->i_a;
    pt->p_in_w = v * (pt->i_a + pt->i_f);
}

/* Eq 36 inverted; none at or above the no-load speed. */
static double shunt_voltage_for_current(const struct motor_model *m, double rpm, double i_a)
{
    double c = rpm * m->k_star;

    if (c >= m->r_f)
        return HUGE_VAL;   /* a double, where INFINITY is a float */
    return i_a * m->r_a / (1.0 - c / m->r_f);
}

/* Eq 35-36: the armature's conductance, none past no-load, and the field's. */
static double shunt_supply_conductance(const struct motor_model *m, double rpm)
{
    double c = rpm * m->k_star;
    double g = c >= m->r_f ? 0.0 : (1.0 - c / m->r_f) / m->r_a;

    return g + 1.0 / m->r_f;
}

/* Eq 36: at n k* >= R_f the back-EMF meets the supply and no armature current flows. */
static void shunt_check(const struct sim_motor *mc, deck_report_fn report, void *ctx)
{
    char why[200];

    if (mc->base_rpm * mc->k_star < mc->field_ohm)
        return;
    snprintf(why, sizeof why,
             "a shunt motor with this k* is past its no-load speed at its base speed "
             "(n k* = %g ohm is not below R_f = %g ohm)",
             mc->base_rpm * mc->k_star, mc->field_ohm);
    report(ctx, "k_star_ohm_per_rpm", why);
}

/* VCHOP's shunt branch compares the motor voltage itself with the pack's.
 * Inline, so that VCHOP's branch (CTL_DC_STAGES) takes it in as it takes in
 * the other equations: at its size the compiler would call it. */
static inline bool shunt_vchop_demand(const struct motor_model *m, double rpm, double r_src,
                                      double p_req_w, double eta, struct motor_vchop *q)
{
    double c = rpm * m->k_star;

    (void)r_src;
    if (c >= m->r_f) {
        /* Above no-load speed the shunt formulas have no real root. */
        q->voltage_bound = true;
        return false;
    }
    q->e = fmax(p_req_w, p_req_w / eta * c / (m->r_f + m->r_a * m->r_f / (m->r_f - c)));
    q->v = sqrt(q->e * m->r_a * m->r_f * m->r_f / (c * (m->r_f - c)));
    q->vmax = m->max_current_a * m->r_a * m->r_f / (m->r_f - c);
    q->i = q->e * m->r_f / (q->v * c);
    return true;
}

static void shunt_vchop_at(const struct motor_model *m, double rpm, double r_src,
                           struct motor_vchop *q)
{
    double c = rpm * m->k_star;

    (void)r_src;
    q->e = c * q->v * q->v * (1.0 - c / m->r_f) / (m->r_a * m->r_f);
    q->i = q->e * m->r_f / (c * q->v);
}

static void shunt_vchop_point(const struct motor_model *m, double rpm,
                              const struct motor_vchop *q, struct motor_point *pt)
{
    pt->rpm = rpm;
    pt->v = q->v;
    pt->i_a = q->i;
    pt->i_f = q->v / m->r_f;
    pt->i_supply = pt->i_a + pt->i_f;
    pt->ea_ia_w = q->e;
    pt->p_in_w = q->e + q->i * q->i * m->r_a + q->v * q->v / m->r_f;
}

CTL_DC_STAGES(shunt)

static const struct motor_dc_ops shunt_dc = {
    .at_voltage = shunt_at_voltage,
    .voltage_for_current = shunt_voltage_for_current,
    .supply_conductance = shunt_supply_conductance,
    .vchop_demand = shunt_vchop_demand,
    .vchop_at = shunt_vchop_at,
    .vchop_point = shunt_vchop_point,
    .step_min_rpm = CTL_SHUNT_MIN_RPM,
    .step_point = shunt_step_point,
    .step_bound_w = shunt_step_bound_w,
    .step_select = shunt_step_select,
    .chopper_at_voltage = shunt_chopper_at_voltage,
    .chopper_for_power = shunt_chopper_for_power,
    .chopper_listing = shunt_chopper_listing,
};

static const struct sim_motor_ops shunt_ops = {
    .keys = WHEN_DC,
    .check = shunt_check,
    .build = motor_dc_build,
    .mass_kg = motor_dc_mass_kg,
    .dc = &shunt_dc,
};

const struct sim_motor_kind motor_shunt_kind = {
    .word = "shunt",
    .title = "shunt",
    .description = "a DC shunt motor, separately excited with the field on the armature's "
                   "voltage (Eq 36-37)",
    .card_code = 0,
    .summary = motor_dc_summary,
    .report = motor_dc_report,
    .gauge = motor_dc_gauge,
    .ops = &shunt_ops,
};
