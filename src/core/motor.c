/* motor.c - what every kind of motor shares: the efficiency map and the rating scale (Eq 38-41). */

#include "motor.h"

void motor_point_begin(struct motor_point *pt, double rpm, double v)
{
    pt->rpm = rpm;
    pt->v = v;
    pt->eff_pct = 0.0;
    pt->p_out_w = 0.0;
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
