/*
 * motor.h - what every kind of motor offers (report ch. II, Eq 27-43): the
 * operations of a kind (motor_series.c, motor_shunt.c; the table is
 * motor_kinds.c's), and what all kinds share: output through the efficiency
 * map and the rating scale of the design option.
 */
#ifndef EVSIM_MOTOR_H
#define EVSIM_MOTOR_H

#include <stdbool.h>
#include <stddef.h>

#include "deck_keys.h"
#include "interp.h"
#include "sim.h"

struct ctl_point;
struct model;
struct motor_pm_ops;
struct step_stage;

/* A permanent-magnet motor with its inverter gives this much peak power a
 * kilogram (docs/design.md §17.4), for its mass. */
#define PM_KW_PER_KG 1.4

/* The efficiency map is held in [this, 100] % when a look-up extrapolates. */
#define MOTOR_EFF_FLOOR_PCT 1.0

struct motor_model {
    const struct motor_dc_ops *dc;   /* its kind's, as a DC controller drives it */
    const struct motor_pm_ops *pm;   /* its kind's, as an inverter drives it */
    /* A permanent-magnet motor (docs/design.md §17.4): */
    double peak_nm;          /* torque below base speed, N m */
    double base_rad_s;       /* base speed, rad/s */
    double max_rad_s;        /* most speed, rad/s */
    double copper_w;         /* copper loss at peak torque, W */
    double iron_w;           /* iron loss at base speed, W */
    double windage_w;        /* friction and windage at base speed, W */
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
    double i_supply;         /* what the supply carries: I_a, and a shunt field's I_f with it */
    double ea_ia_w;          /* electromagnetic power E_a I_a, W */
    double p_in_w;           /* electrical input V_M (I_a + I_f) for shunt, V_M I_a for series, W */
    double eff_pct;          /* eta_M from the map at (n, E_a I_a) */
    double p_out_w;          /* shaft output, W (Eq 40-41) */
};

/* The 1983 listing's VCHOP (docs/design.md §12.6) has a branch of its own for each
 * motor; a kind of 1983 fills in these for its branch. */
struct motor_vchop {
    double e;                /* E_a I_a, W */
    double i;                /* armature current, A */
    double v;                /* the voltage VCHOP compares with the pack's, V */
    double vmax;             /* that voltage at the maximum armature current */
    bool voltage_bound;      /* no root: whether the motor's own voltage is what stops it */
};

/* What the DC controllers (the step switch, the chopper) ask of a motor: a
 * DC machine's currents and powers at a voltage.  Every operation is set. */
struct motor_dc_ops {
    /* Currents and powers at voltage v and speed rpm, before the efficiency
     * map (eff_pct and p_out_w 0); a motor never drives current back into
     * its supply. */
    void (*at_voltage)(const struct motor_model *m, double rpm, double v, struct motor_point *pt);
    /* The voltage that drives armature current i_a at speed rpm; HUGE_VAL
     * where no voltage can (past a shunt motor's no-load speed). */
    double (*voltage_for_current)(const struct motor_model *m, double rpm, double i_a);
    /* The current the supply carries per volt at speed rpm: the motor seen
     * from its controller as a conductance, S. */
    double (*supply_conductance)(const struct motor_model *m, double rpm);
    /* The listing's VCHOP: the point that delivers p_req_w at the map's
     * efficiency eta (0-1) through source resistance r_src, into q; false
     * where its formulas have no root (q->voltage_bound says why). */
    bool (*vchop_demand)(const struct motor_model *m, double rpm, double r_src, double p_req_w,
                         double eta, struct motor_vchop *q);
    /* ... q->i and q->e at the voltage q->v it was held to. */
    void (*vchop_at)(const struct motor_model *m, double rpm, double r_src, struct motor_vchop *q);
    /* ... the motor point of q (v, currents, E_a I_a and the input the
     * listing charges at a limit); the map is left to the caller. */
    void (*vchop_point)(const struct motor_model *m, double rpm, const struct motor_vchop *q,
                        struct motor_point *pt);
    /* The least speed the listing's VSTEP evaluates the motor at, rpm. */
    double step_min_rpm;
    /* The step switch's and the chopper's work on this motor, as
     * controller.h's ctl_step_point, ctl_step_bound_w, ctl_step_select,
     * ctl_chopper_at_voltage, ctl_chopper_for_power and ctl_chopper_listing
     * say (which call these): controller_dc.h's loops with the kind's
     * equations inlined (CTL_DC_STAGES), one call a trial where the loops
     * would call the equations many times. */
    void (*step_point)(const struct step_stage *st, const struct motor_model *m, int step,
                       double rpm, double vb0, double i_start, bool exact, struct ctl_point *out);
    double (*step_bound_w)(const struct step_stage *st, const struct motor_model *m, int step,
                           double rpm, double vb0, double *i_a);
    void (*step_select)(const struct step_stage *st, const struct motor_model *m, double rpm,
                        double vb0, double p_req_w, bool exact, struct ctl_point *out);
    void (*chopper_at_voltage)(const struct motor_model *m, double rpm, double vb0,
                               double r_src, double v, struct ctl_point *out);
    int (*chopper_for_power)(const struct motor_model *m, double rpm, double vb0, double r_src,
                             double p_req_w, struct ctl_point *out);
    void (*chopper_listing)(const struct motor_model *m, double rpm, double vb0, double r_src,
                            double p_req_w, struct ctl_point *out, bool *exact);
};

/* What an inverter asks of a synchronous machine (docs/design.md §17.4):
 * its torque envelope and its loss in either quadrant.  Every operation is set. */
struct motor_pm_ops {
    /* The most torque at speed rpm, motoring or generating, N m: the peak
     * torque to base speed, the peak power above it, none past the most speed. */
    double (*torque_max_nm)(const struct motor_model *m, double rpm);
    /* Its loss at speed rpm and shaft torque torque_nm (negative
     * generating), W: the electrical power is T omega plus this. */
    double (*loss_w)(const struct motor_model *m, double rpm, double torque_nm);
};

/* What a kind of motor does: its checks, and the machine it is to the
 * stages that drive it.  A machine another kind of stage drives (an
 * inverter's synchronous motor) is a group of operations of its own beside
 * dc, and a kind leaves NULL the groups it is not. */
struct sim_motor_ops {
    /* Its own deck keys are read when this holds (deck_keys.c). */
    enum deck_when keys;
    /* Problems of its keys together (the ranges are the key table's). */
    void (*check)(const struct sim_motor *mc, deck_report_fn report, void *ctx);
    /* Its part of the model: the machine's constants into m->motor, the
     * maximum power m->pmax_w, and m->cfg.motor's derived fields.
     * SIM_OK, or SIM_ENUMERIC if a map cannot be made into a table. */
    enum sim_status (*build)(struct model *m);
    /* Its mass with its controls, kg (Eq 42-43 for the report's). */
    double (*mass_kg)(const struct model *m);
    const struct motor_dc_ops *dc;
    const struct motor_pm_ops *pm;
};

/* The DC kinds' shared part of the model: the efficiency map as a table,
 * the constants, PMAX = P_r max_power_ratio. */
enum sim_status motor_dc_build(struct model *m);

/* Eq 42-43 for the DC kinds; the listing has no rated-speed factor. */
double motor_dc_mass_kg(const struct model *m);

/* `check`'s line and the report's lines of a DC motor. */
void motor_dc_summary(const struct sim_config *cfg, const struct sim_summary *s, char *out,
                      size_t n);
void motor_dc_report(const struct sim_config *cfg, char *out, size_t n);

/* The gauges' line of a DC motor: its armature current against AMAX. */
void motor_dc_gauge(const struct sim_config *cfg, const struct sim_record *r,
                    struct sim_gauge *out);

/* The kind's currents and powers at voltage v and speed rpm. */
static inline void motor_at_voltage(const struct motor_model *m, double rpm, double v,
                                    struct motor_point *pt)
{
    m->dc->at_voltage(m, rpm, v, pt);
}

/* The kind's voltage for armature current i_a at speed rpm. */
static inline double motor_voltage_for_current(const struct motor_model *m, double rpm,
                                               double i_a)
{
    return m->dc->voltage_for_current(m, rpm, i_a);
}

/* A point at speed rpm and voltage v, before its currents: no output yet. */
void motor_point_begin(struct motor_point *pt, double rpm, double v);

/* eta_M (%) from the map at speed rpm and electromagnetic power ea_ia_w. */
double motor_eff_pct(const struct motor_model *m, double rpm, double ea_ia_w);

/* Eq 40-41: P_out = eta_M (E_a I_a + copper losses) = eta_M P_in, capped at
 * E_a I_a; fills pt->eff_pct and pt->p_out_w. */
void motor_output(const struct motor_model *m, struct motor_point *pt);

/* Eq 38-39: rescale to rated power new_w at the same voltage and speed:
 * k*, R_a, R_f by P_r/P_r', the maximum current by P_r'/P_r. */
void motor_scale_rating(struct motor_model *m, double new_w);

#endif
