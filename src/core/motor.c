/* motor.c - what every kind of motor shares: the efficiency map and the rating scale (Eq 38-41). */

#include "motor.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>

#include "mass.h"
#include "model.h"

/* The map's columns are 10 %, 20 %, ... 300 % of rated power (report App. D). */
enum sim_status motor_dc_build(struct model *m)
{
    const struct sim_motor *mc = &m->cfg.motor;
    double cols[SIM_MOTOR_COLS];

    m->motor.k_star = mc->k_star;
    m->motor.r_a = mc->armature_ohm;
    m->motor.r_f = mc->field_ohm;
    m->motor.rated_w = mc->rated_kw * 1000.0;
    m->motor.max_current_a = mc->max_current_a;
    m->motor.edges = m->listing ? INTERP_LISTING : INTERP_CLAMP;
    for (int j = 0; j < SIM_MOTOR_COLS; j++)
        cols[j] = 10.0 * (j + 1);
    m->motor.eff = interp_table_new((size_t)mc->eff_rows, mc->eff_rpm, SIM_MOTOR_COLS, cols,
                                    &mc->eff_pct[0][0]);
    if (m->motor.eff == NULL)
        return SIM_ENUMERIC;
    m->pmax_w = m->motor.rated_w * mc->max_power_ratio;
    return SIM_OK;
}

/* Eq 42-43; the listing has no rated-speed factor (docs/design.md §12.7). */
double motor_dc_mass_kg(const struct model *m)
{
    return mass_motor_kg(m->motor.rated_w / 1000.0, m->cfg.motor.base_rpm, !m->listing);
}

void motor_dc_summary(const struct sim_config *cfg, const struct sim_summary *s, char *out,
                      size_t n)
{
    snprintf(out, n, "%s, %.1f kW rated at %.0f rpm, %.1f kW maximum, %.0f A",
             cfg->motor.kind->title, cfg->motor.rated_kw, cfg->motor.base_rpm, s->max_motor_kw,
             cfg->motor.max_current_a);
}

void motor_dc_gauge(const struct sim_config *cfg, const struct sim_record *r,
                    struct sim_gauge *out)
{
    double limit = cfg->motor.max_current_a;

    out->label = "armature";
    out->fraction = limit > 0.0 ? fabs(r->armature_a) / limit : 0.0;
    snprintf(out->value, sizeof out->value, "%.0f/%.0f A", fabs(r->armature_a), limit);
}

/* The motor's type in capitals, as the listing prints it. */
void motor_dc_report(const struct sim_config *cfg, char *out, size_t n)
{
    char word[64];
    size_t i;

    for (i = 0; cfg->motor.kind->title[i] != '\0' && i + 1 < sizeof word; i++)
        word[i] = (char)toupper((unsigned char)cfg->motor.kind->title[i]);
    word[i] = '\0';
    snprintf(out, n,
             "MOTOR VARIABLES ARE:\n"
             "    MOTOR TYPE = %s\n"
             "    RATED POWER = %.1f KW\n"
             "    BASE SPEED = %.0f RPM\n"
             "    MAX ARMATURE CURRENT = %.0f AMPS\n",
             word, cfg->motor.rated_kw, cfg->motor.base_rpm, cfg->motor.max_current_a);
}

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
