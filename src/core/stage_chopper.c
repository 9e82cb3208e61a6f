/*
 * stage_chopper.c - the chopper: a motor voltage anywhere up to what the pack
 * gives, less its junction drop and resistive loss (report ch. II, Eq 44-47;
 * the listing's VCHOP).
 */
#include <math.h>
#include <stdio.h>

#include "stage.h"

static double chopper_pack_ohm(const struct sim_controller *c)
{
    return c->chopper_resistance_ohm;
}

static double chopper_pack_ohm_now(const struct model *m)
{
    return m->chopper_r_ohm;
}

/* Eq 47 at rest. */
static double chopper_max_motor_v(const struct model *m, double vb0)
{
    (void)m;
    return (vb0 - CTL_CHOPPER_JUNCTION_V) / (1.0 + CTL_CHOPPER_RESISTIVE);
}

/* The listing's VCHOP, or the physics: the voltage that delivers the
 * request, or the most (held saturated, it gives its most). */
static bool chopper_backward(struct pt_increment *inc, struct pt_trial *t)
{
    struct model *m = inc->m;

    if (m->listing) {
        bool exact;

        ctl_chopper_listing(&m->motor, t->rpm, inc->vb0, m->chopper_r_ohm, t->p_req_w, &t->ctl,
                            &exact);
        t->p_motor_w = exact ? t->p_req_w : t->ctl.motor.p_out_w;
        return !exact;
    }
    if (inc->hold_saturated) {
        ctl_chopper_at_voltage(&m->motor, t->rpm, inc->vb0, m->chopper_r_ohm, HUGE_VAL, &t->ctl);
    } else {
        int st = ctl_chopper_for_power(&m->motor, t->rpm, inc->vb0, m->chopper_r_ohm,
                                       t->p_req_w, &t->ctl);

        if (st != 0 && inc->status == 0)
            inc->status = st;
    }
    t->p_motor_w = t->ctl.motor.p_out_w;
    return t->p_motor_w < t->p_req_w;
}

static bool chopper_forward(struct pt_increment *inc, struct pt_trial *t)
{
    struct model *m = inc->m;

    if (inc->cmd->motor_v <= 0.0)
        return false;
    ctl_chopper_at_voltage(&m->motor, t->rpm, inc->vb0, m->chopper_r_ohm, inc->cmd->motor_v,
                           &t->ctl);
    return true;
}

/* The listing charges the armature current. */
static double chopper_listing_pack_a(const struct model *m, const struct ctl_point *pt)
{
    (void)m;
    return pt->motor.i_a;
}

/* The pack's I^2 R, and Eq 44-45's junction drop and resistive loss on the
 * motor current. */
static void chopper_losses_w(const struct model *m, const struct ctl_point *pt, double i_b,
                             double *pack_w, double *stage_w)
{
    *pack_w = i_b * i_b * m->chopper_r_ohm;
    *stage_w = (CTL_CHOPPER_JUNCTION_V + CTL_CHOPPER_RESISTIVE * pt->motor.v) * pt->motor.i_supply;
}

static void chopper_summary(const struct sim_config *cfg, double pack_v, char *out, size_t n)
{
    (void)pack_v;
    snprintf(out, n, "chopper, %.4f ohm source", cfg->ctl.chopper_resistance_ohm);
}

static void chopper_report(const struct sim_config *cfg, char *out, size_t n)
{
    snprintf(out, n,
             "CHOPPER CONTROLLER VARIABLES ARE:\n"
             "    SOURCE IMPEDANCE = %.4f OHMS\n"
             "    ASSUMED JUNCTION DROP = %.1f VOLTS\n"
             "    ASSUMED RESISTIVE LOSSES = %.0f%%\n",
             cfg->ctl.chopper_resistance_ohm, CTL_CHOPPER_JUNCTION_V,
             100.0 * CTL_CHOPPER_RESISTIVE);
}

static void chopper_brief(const struct sim_config *cfg, char *out, size_t n)
{
    (void)cfg;
    snprintf(out, n, "chopper");
}

/* The voltage as a share of the most, in the 8-bit stage's 255 levels. */
static void chopper_gauge(const struct sim_config *cfg, const struct sim_record *r,
                          double motor_v_max, struct sim_gauge *out)
{
    (void)cfg;
    out->label = "chopper";
    out->fraction = motor_v_max > 0.0 ? fmin(r->motor_v / motor_v_max, 1.0) : 0.0;
    snprintf(out->value, sizeof out->value, "%3.0f/255", out->fraction * 255.0);
}

/* The 1983 car does not regenerate (docs/design.md §3). */
static void chopper_regenerate(struct pt_increment *inc, struct pt_trial *t, double braking_w)
{
    (void)inc;
    (void)t;
    (void)braking_w;
}

static const struct sim_stage_ops chopper_ops = {
    .keys = WHEN_CHOPPER,
    .steps = stage_continuous_steps,
    .pack_ohm = chopper_pack_ohm,
    .pack_ohm_now = chopper_pack_ohm_now,
    .max_motor_v = chopper_max_motor_v,
    .backward = chopper_backward,
    .forward = chopper_forward,
    .at_most = stage_continuous_at_most,
    .command_within = stage_continuous_command_within,
    .hold_stands = stage_continuous_hold_stands,
    .listing_pack_a = chopper_listing_pack_a,
    .regenerate = chopper_regenerate,
    .losses_w = chopper_losses_w,
};

const struct sim_stage_kind stage_chopper_kind = {
    .word = "chopper",
    .title = "chopper",
    .description = "a chopper, the motor's voltage continuous up to the pack's (Eq 44-47)",
    .card_code = 2,
    .dwell_s = 0.0,
    .pedal_notches = 20,
    .summary = chopper_summary,
    .report = chopper_report,
    .brief = chopper_brief,
    .gauge = chopper_gauge,
    .ops = &chopper_ops,
};
