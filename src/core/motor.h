/*
 * motor.h - DC series and shunt motors (report ch. II, Eq 27-43): current and
 * electromagnetic power at a voltage and speed, output through the efficiency
 * map, and the rating scale of the design option.
 */
#ifndef EVSIM_MOTOR_H
#define EVSIM_MOTOR_H

#include "interp.h"
#include "sim.h"

/* The efficiency map is held in [this, 100] % when a look-up extrapolates. */
#define MOTOR_EFF_FLOOR_PCT 1.0

struct motor_model {
    enum sim_motor_type type;
    double k_star;           /* k*, ohm/rpm */
    double r_a, r_f;         /* armature and field resistance, ohm */
    double rated_w;          /* P_r, W */
    double max_current_a;    /* AMAX */
    struct interp_table *eff;   /* eta_M (%) by rpm (rows) and % of P_r (columns) */
    enum interp_edges edges;
};

/* One operating point. */
struct motor_point {
    double rpm;              /* n */
    double v;                /* V_M, motor (armature) voltage */
    double i_a;              /* armature current */
    double i_f;              /* field current; equal to i_a for a series motor */
    double ea_ia_w;          /* electromagnetic power E_a I_a, W */
    double p_in_w;           /* electrical input V_M (I_a + I_f) for shunt, V_M I_a for series, W */
    double eff_pct;          /* eta_M from the map at (n, E_a I_a) */
    double p_out_w;          /* shaft output, W (Eq 40-41) */
};

/* Eq 32-33 (series) or Eq 36-37 with V_f = V_a (shunt): currents and powers at
 * voltage v and speed rpm, before the efficiency map.  A shunt motor turning
 * above its no-load speed (n k* >= R_f) would drive current back; the
 * controller's contactors and diodes block it, so its armature current is 0. */
void motor_at_voltage(const struct motor_model *m, double rpm, double v,
                      struct motor_point *pt);

/* eta_M (%) from the map at speed rpm and electromagnetic power ea_ia_w. */
double motor_eff_pct(const struct motor_model *m, double rpm, double ea_ia_w);

/* Eq 40-41: P_out = eta_M (E_a I_a + copper losses) = eta_M P_in, capped at
 * E_a I_a; fills pt->eff_pct and pt->p_out_w. */
void motor_output(const struct motor_model *m, struct motor_point *pt);

/* Voltage that drives armature current i_a at speed rpm (Eq 32 or 36 inverted);
 * infinite for a shunt motor at or above no-load speed. */
double motor_voltage_for_current(const struct motor_model *m, double rpm, double i_a);

/* Eq 38-39: rescale to rated power new_w at the same voltage and speed:
 * k*, R_a, R_f by P_r/P_r', the maximum current by P_r'/P_r. */
void motor_scale_rating(struct motor_model *m, double new_w);

#endif
