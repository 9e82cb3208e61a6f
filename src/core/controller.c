/*
 * controller.c - step-voltage and chopper motor controllers (report ch. II,
 * Eq 44-47; VSTEP, VCHOP): each runs as its motor's kind compiled it, the
 * kind's equations inlined into controller_dc.h's loops (motor_dc_ops).
 */
#include "controller.h"
#include "controller_dc.h"

void ctl_step_point(const struct step_stage *st, const struct motor_model *m, int step,
                    double rpm, double vb0, double i_start, bool exact, struct ctl_point *out)
{
    m->dc->step_point(st, m, step, rpm, vb0, i_start, exact, out);
}

double ctl_step_bound_w(const struct step_stage *st, const struct motor_model *m, int step,
                        double rpm, double vb0, double *i_a)
{
    return m->dc->step_bound_w(st, m, step, rpm, vb0, i_a);
}

void ctl_step_select(const struct step_stage *st, const struct motor_model *m, double rpm,
                     double vb0, double p_req_w, bool exact, struct ctl_point *out)
{
    m->dc->step_select(st, m, rpm, vb0, p_req_w, exact, out);
}

double ctl_chopper_max_v(const struct motor_model *m, double rpm, double vb0, double r_src,
                         bool *current_limit)
{
    return ctl_dc_chopper_max_v(m->dc->supply_conductance, m->dc->voltage_for_current, m, rpm,
                                vb0, r_src, current_limit);
}

void ctl_chopper_at_voltage(const struct motor_model *m, double rpm, double vb0, double r_src,
                            double v, struct ctl_point *out)
{
    m->dc->chopper_at_voltage(m, rpm, vb0, r_src, v, out);
}

int ctl_chopper_for_power(const struct motor_model *m, double rpm,
                          double vb0, double r_src, double p_req_w, struct ctl_point *out)
{
    return m->dc->chopper_for_power(m, rpm, vb0, r_src, p_req_w, out);
}

void ctl_chopper_listing(const struct motor_model *m, double rpm, double vb0, double r_src,
                         double p_req_w, struct ctl_point *out, bool *exact)
{
    m->dc->chopper_listing(m, rpm, vb0, r_src, p_req_w, out, exact);
}
