/*
 * controller.h - the motor controllers (report ch. II, Eq 44-47): step-voltage
 * battery switching (the listing's VSTEP) and the chopper (VCHOP).  Both give
 * the motor operating point and the battery current for a command or for the
 * power the schedule requires.
 */
#ifndef EVSIM_CONTROLLER_H
#define EVSIM_CONTROLLER_H

#include <stdbool.h>

#include "motor.h"
#include "solve.h"

/* VSTEP evaluates a shunt motor at no less than this speed (rpm): at rest its
 * full-field armature current would be V / R_a, far past any limit.  The
 * shunt kind gives it as its step_min_rpm. */
#define CTL_SHUNT_MIN_RPM 1000.0

/* VSTEP takes the first step whose power reaches this share of the power
 * required: the listing's reading of "the step closest to the power required". */
#define CTL_STEP_ACCEPT_SHARE 0.8

/* The listing iterates the I*R drop until it changes by less than this (V). */
#define CTL_STEP_DROP_TOL_V 0.3

/* Eq 44-47: a chopper loses 1.5 V of junction drop and 3 % of the motor power. */
#define CTL_CHOPPER_JUNCTION_V 1.5
#define CTL_CHOPPER_RESISTIVE 0.03

struct step_stage {
    int steps;
    double fraction[SIM_MAX_STEPS];   /* f_m of the pack's no-load voltage */
    double r_src[SIM_MAX_STEPS];      /* R_m at the run's temperature and battery mass, ohm */
};

/* A controller's answer: the motor point and what the battery delivers. */
struct ctl_point {
    struct motor_point motor;
    int step;                 /* the stage's state in use, 0-based (a step); -1 for a stage
                                 without states (a chopper) */
    double battery_a;         /* I_B, pack current */
    double battery_w;         /* pack terminal output V_B I_B */
    bool current_limited;     /* the maximum armature current bounded the point */
    bool voltage_limited;     /* the pack voltage bounded the point */
    double open_circuit_v;    /* an inverter's: the pack's no-load voltage the point was
                                 solved from, V (docs/design.md §17.4); 0 otherwise */
};

/* Step m of a step-voltage controller: V_M = f_m V_B0 - I_a R_m.  exact solves
 * the I*R drop in closed form; otherwise the listing's iteration from current
 * i_start with CTL_STEP_DROP_TOL_V.  The battery current is f_m I_a (power
 * balance through the series-parallel network); the output is filled in. */
void ctl_step_point(const struct step_stage *st, const struct motor_model *m, int step,
                    double rpm, double vb0, double i_start, bool exact, struct ctl_point *out);

/* The most step `step` can give at rpm, min(P_in, E_a I_a) (Eq 40-41 with
 * eta <= 100 %), without the map; *i_a gets its armature current. */
double ctl_step_bound_w(const struct step_stage *st, const struct motor_model *m, int step,
                        double rpm, double vb0, double *i_a);

/* VSTEP's choice for a required output p_req_w (W): the lowest step whose output
 * reaches CTL_STEP_ACCEPT_SHARE of it, the top step if none does, and one step
 * back if a step above the first draws more than the maximum current. */
void ctl_step_select(const struct step_stage *st, const struct motor_model *m, double rpm,
                     double vb0, double p_req_w, bool exact, struct ctl_point *out);

/* Eq 47 and the current limit: the highest motor voltage a chopper can apply
 * at full conduction from no-load pack voltage vb0 through source resistance
 * r_src, and the voltage at the maximum armature current; *limit says which
 * is lower (true for the current). */
double ctl_chopper_max_v(const struct motor_model *m, double rpm, double vb0, double r_src,
                         bool *current_limit);

/* The chopper applying motor voltage v (held to ctl_chopper_max_v): the
 * battery current follows from power balance, V_B0 I_B - R_B I_B^2 =
 * (V_M + V_C) I_M with the loss V_C = 1.5 + 0.03 V_M of Eq 45. */
void ctl_chopper_at_voltage(const struct motor_model *m, double rpm, double vb0, double r_src,
                            double v, struct ctl_point *out);

/* The chopper delivering p_req_w if it can (the motor voltage found with the
 * solver), or its maximum.  Returns 0, or a GSL status if the solver failed. */
int ctl_chopper_for_power(const struct motor_model *m, double rpm,
                          double vb0, double r_src, double p_req_w, struct ctl_point *out);

/* The listing's VCHOP (docs/design.md §12.6) for p_req_w: exact delivery when neither
 * limit holds, else the limited point; the battery current is the armature
 * current, as the listing charges it.  *exact says whether the request was met
 * without a limit, in which case out->motor.p_out_w is p_req_w. */
void ctl_chopper_listing(const struct motor_model *m, double rpm, double vb0, double r_src,
                         double p_req_w, struct ctl_point *out, bool *exact);

#endif
