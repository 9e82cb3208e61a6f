/* motor.c - DC series and shunt motor models (report ch. II, Eq 27-43). */
#include <math.h>

#include "motor.h"

/* Eq 27-33 and 34-37.  C = n k* is the back-EMF per ampere of field current. */
void motor_at_voltage(const struct motor_model *m, double rpm, double v,
                      struct motor_point *pt)
{
    double c = rpm * m->k_star;

    pt->rpm = rpm;
    pt->v = v;
    pt->eff_pct = 0.0;
    pt->p_out_w = 0.0;
    if (m->type == SIM_MOTOR_SERIES) {
        /* Eq 32: I_a = V_M / (R_f + R_a + n k*); Eq 33: E_a I_a = n k* I_a^2. */
        pt->i_a = v / (m->r_f + m->r_a + c);
        pt->i_f = pt->i_a;
        pt->ea_ia_w = c * pt->i_a * pt->i_a;
        pt->p_in_w = v * pt->i_a;
        return;
    }
    /* Eq 35: I_f = V_f / R_f with V_f = V_a; Eq 36: I_a = (V - n k* V/R_f) / R_a;
     * Eq 37: E_a I_a = n k* V (V - n k* V/R_f) / (R_a R_f). */
    pt->i_f = v / m->r_f;
    pt->i_a = v * (1.0 - c / m->r_f) / m->r_a;
    if (pt->i_a < 0.0)
        pt->i_a = 0.0;
    pt->ea_ia_w = c * pt->i_f * pt->i_a;
    pt->p_in_w = v * (pt->i_a + pt->i_f);
}

/* The map's columns are percent of rated power, entered by E_a I_a as the
 * listing's PTREFF does. */
double motor_eff_pct(const struct motor_model *m, double rpm, double ea_ia_w)
{
    double eta = interp_table_eval(m->eff, rpm, ea_ia_w / m->rated_w * 100.0, m->edges);

    /* A map extrapolated past its edges (1983 mode) may leave (0, 100]. */
    return eta < MOTOR_EFF_FLOOR_PCT ? MOTOR_EFF_FLOOR_PCT : eta > 100.0 ? 100.0 : eta;
}

/* Eq 40 (series): P_out = {E_a I_a + I_a^2 (R_a + R_f)} eta_M; Eq 41 (shunt):
 * P_out = {E_a I_a + I_a^2 R_a + I_f^2 R_f} eta_M.  Both brackets are the
 * electrical input, so the map gives overall efficiency as measured; the cap
 * at E_a I_a keeps the output below the power converted. */
void motor_output(const struct motor_model *m, struct motor_point *pt)
{
    double out;

    if (pt->ea_ia_w <= 0.0) {
        pt->eff_pct = 0.0;
        pt->p_out_w = 0.0;
        return;
    }
    pt->eff_pct = motor_eff_pct(m, pt->rpm, pt->ea_ia_w);
    out = pt->eff_pct / 100.0 * pt->p_in_w;
    pt->p_out_w = out > pt->ea_ia_w ? pt->ea_ia_w : out;
}

double motor_voltage_for_current(const struct motor_model *m, double rpm, double i_a)
{
    double c = rpm * m->k_star;

    if (m->type == SIM_MOTOR_SERIES)
        return i_a * (m->r_f + m->r_a + c);
    if (c >= m->r_f)
        return HUGE_VAL;   /* a double, where INFINITY is a float */
    return i_a * m->r_a / (1.0 - c / m->r_f);
}

/* Eq 38-39: the same voltage and speed at another power means proportionally
 * more current, so every resistance-like constant scales inversely. */
void motor_scale_rating(struct motor_model *m, double new_w)
{
    double ratio = m->rated_w / new_w;

    m->k_star *= ratio;
    m->r_a *= ratio;
    m->r_f *= ratio;
    m->max_current_a /= ratio;
    m->rated_w = new_w;
}
