/*
 * stage_inverter.c - the inverter of a car of today (docs/design.md §17.4-17.5):
 * it drives a permanent-magnet motor at the torque asked, held to the motor's
 * envelope and the pack's power, draws the motor's electrical power and its
 * own loss from the pack, and regenerates under braking up to the
 * generating envelope, the pack's charge limit and what the pack has room
 * for, fading out at low speed.
 */
#include <math.h>
#include <stdio.h>

#include "battery.h"
#include "stage.h"
#include "transmission.h"

/* docs/design.md §17.5: regeneration fades out linearly from this speed to
 * the next, where friction alone stops the car. */
#define INVERTER_REGEN_FULL_KMH 12.0
#define INVERTER_REGEN_NONE_KMH 4.0

/* Halvings of the torque's bracket at a power limit: to a part in 10^12 of
 * the torque asked. */
#define INVERTER_LIMIT_ROUNDS 40

/* The deck gives no source resistance: the pack's own is its kind's. */
static double inverter_pack_ohm(const struct sim_controller *c)
{
    (void)c;
    return 0.0;
}

static double inverter_pack_ohm_now(const struct model *m)
{
    return m->pack_r0_ohm;
}

/* A driver's voltage is a share of the pack's: the share of the torque. */
static double inverter_max_motor_v(const struct model *m, double vb0)
{
    (void)m;
    return vb0;
}

/* docs/design.md §17.4: the inverter's loss is its switches' and it grows
 * with the phase current they carry: the current is the torque's share of
 * the peak torque to base speed, the power's share of the peak power above
 * it (the voltage at its most), so at low speed and high torque (pulling
 * away, braking to a stop) the inverter loses a larger share of the power
 * than at speed. */
static double inverter_loss_w(const struct model *m, double omega, double torque_nm)
{
    double per_unit = fabs(torque_nm) / m->motor.peak_nm * fmax(omega, m->motor.base_rad_s)
                      / m->motor.base_rad_s;

    return m->cfg.ctl.inverter_loss_pct / 100.0 * m->pmax_w * per_unit;
}

/* docs/design.md §17.4: the motor's electrical power at shaft torque
 * torque_nm at omega (negative generating): its T omega and its own loss. */
static double ac_power_w(const struct model *m, double rpm, double omega, double torque_nm)
{
    return torque_nm * omega + m->motor.pm->loss_w(&m->motor, rpm, torque_nm);
}

/* docs/design.md §17.4: the pack's terminal power for it, the motor's and
 * the inverter's losses taken from it one way, added to it the other. */
static double dc_power_w(const struct model *m, double rpm, double omega, double torque_nm)
{
    return ac_power_w(m, rpm, omega, torque_nm) + inverter_loss_w(m, omega, torque_nm);
}

/* The torque between 0 and torque_nm at which the pack's power is limit_w,
 * where the power at torque_nm is past the limit and at no torque (the
 * losses alone) is not: by bisection, which holds however the losses bend
 * the power (generating, they turn it back at high torque). */
static double torque_for_power(const struct model *m, double rpm, double omega, double torque_nm,
                               double limit_w)
{
    double lo = 0.0, hi = torque_nm, past = dc_power_w(m, rpm, omega, torque_nm) - limit_w;

    for (int k = 0; k < INVERTER_LIMIT_ROUNDS; k++) {
        double mid = 0.5 * (lo + hi), f = dc_power_w(m, rpm, omega, mid) - limit_w;

        if ((f > 0.0) == (past > 0.0))
            hi = mid;
        else
            lo = mid;
    }
    return lo;
}

/* docs/design.md §17.4: the motor point at torque torque_nm (>= 0), held to
 * the envelope and to the pack's discharge limit and the most its circuit
 * can give (§17.3: e^2 / 4 R0, of which 99.9 %, so that the pack's closed
 * form keeps a root short of its vertex); into t. */
static void drive_at(struct pt_increment *inc, struct pt_trial *t, double torque_nm, bool held)
{
    const struct model *m = inc->m;
    double omega = t->rpm / TRANS_RPM_PER_RAD_S, most_nm, most_w, give_w, take_w, p;
    double r0 = m->pack_r0_ohm, e = inc->vb0 - inc->v1_v;
    bool vertex;

    most_nm = m->motor.pm->torque_max_nm(&m->motor, t->rpm);
    t->ctl.current_limited = held || torque_nm >= most_nm;
    if (torque_nm > most_nm)
        torque_nm = most_nm;
    m->battery->power_limits(m, inc->df, &give_w, &take_w);
    (void)take_w;                    /* the charge limit is regeneration's (inverter_regenerate) */
    most_w = r0 > 0.0 ? fmin(give_w, 0.999 * e * e / (4.0 * r0)) : give_w;
    p = dc_power_w(m, t->rpm, omega, torque_nm);
    t->ctl.voltage_limited = p > most_w;
    if (t->ctl.voltage_limited) {
        torque_nm = torque_for_power(m, t->rpm, omega, torque_nm, most_w);
        p = dc_power_w(m, t->rpm, omega, torque_nm);
    }
    t->ctl.step = -1;
    t->ctl.open_circuit_v = inc->vb0;
    t->ctl.battery_w = p;
    t->ctl.battery_a = pack_current_for_power(inc->vb0, inc->v1_v, r0, p, &vertex);
    motor_point_begin(&t->ctl.motor, t->rpm, t->ctl.battery_a != 0.0 ? p / t->ctl.battery_a : e);
    t->ctl.motor.i_a = t->ctl.battery_a;
    t->ctl.motor.i_f = 0.0;
    t->ctl.motor.i_supply = t->ctl.battery_a;
    t->ctl.motor.ea_ia_w = torque_nm * omega;
    t->ctl.motor.p_in_w = ac_power_w(m, t->rpm, omega, torque_nm);
    t->ctl.motor.p_out_w = torque_nm * omega;
    t->ctl.motor.eff_pct = p > 0.0 ? 100.0 * t->ctl.motor.p_out_w / p : 0.0;
    t->p_motor_w = t->ctl.motor.p_out_w;
}

/* The torque the wheels need, or the most (held saturated, its most). */
static bool inverter_backward(struct pt_increment *inc, struct pt_trial *t)
{
    double omega = t->rpm / TRANS_RPM_PER_RAD_S;
    double want = omega > 0.0 ? t->p_req_w / omega : HUGE_VAL;

    drive_at(inc, t, inc->hold_saturated ? HUGE_VAL : fmax(want, 0.0), inc->hold_saturated);
    return t->p_motor_w < t->p_req_w;
}

/* A driver's share of the pack's voltage is its share of the envelope's
 * torque at this speed (the pedal's notches are tenths of it). */
static bool inverter_forward(struct pt_increment *inc, struct pt_trial *t)
{
    const struct model *m = inc->m;
    double share = inc->cmd->motor_v / inc->vb0;

    if (!(share > 0.0))
        return false;
    drive_at(inc, t, fmin(share, 1.0) * m->motor.pm->torque_max_nm(&m->motor, t->rpm), false);
    return true;
}

static double inverter_listing_pack_a(const struct model *m, const struct ctl_point *pt)
{
    (void)m;
    return pt->battery_a;
}

/* docs/design.md §17.5: of braking_w at the wheels, what reaches the motor
 * through the drivetrain, held to the generating envelope and faded out at
 * low speed; its electrical power less its loss, through the inverter,
 * held to the pack's charge limit and to the charge drawn so far. */
static void inverter_regenerate(struct pt_increment *inc, struct pt_trial *t, double braking_w)
{
    const struct model *m = inc->m;
    double omega = t->rpm / TRANS_RPM_PER_RAD_S, kmh = t->vbar_ms * 3.6, fade, torque, p;
    double give_w, take_w, room_a, room_w;

    if (!(omega > 0.0) || !(braking_w > 0.0) || kmh <= INVERTER_REGEN_NONE_KMH)
        return;
    fade = kmh >= INVERTER_REGEN_FULL_KMH ? 1.0
                                          : (kmh - INVERTER_REGEN_NONE_KMH)
                                                / (INVERTER_REGEN_FULL_KMH - INVERTER_REGEN_NONE_KMH);
    torque = braking_w * (t->eta_a / 100.0) * (t->eta_t / 100.0) / omega;
    torque = -fade * fmin(torque, m->motor.pm->torque_max_nm(&m->motor, t->rpm));
    p = dc_power_w(m, t->rpm, omega, torque);
    if (p >= 0.0)
        return;   /* at so little torque the losses take it all: friction alone */
    m->battery->power_limits(m, inc->df, &give_w, &take_w);
    /* The charge drawn so far, as a current over the increment, and the
     * power that current takes at the terminals: (e + R0 I) I (§17.3). */
    room_a = inc->ah_drawn * 3600.0 / inc->dt_s;
    room_w = (inc->vb0 - inc->v1_v + m->pack_r0_ohm * room_a) * room_a;
    take_w = fmin(take_w, room_w);
    if (-p > take_w) {
        if (take_w <= 0.0)
            return;
        torque = torque_for_power(m, t->rpm, omega, torque, -take_w);
        p = dc_power_w(m, t->rpm, omega, torque);
        if (p >= 0.0)
            return;
    }
    t->regen_shaft_w = -torque * omega;
    t->regen_ac_w = -ac_power_w(m, t->rpm, omega, torque);
    t->regen_pack_w = p;
    t->regen_a = pack_current_for_power(inc->vb0, inc->v1_v, m->pack_r0_ohm, p, NULL);
}

/* The pack's loss R0 I^2 + V1 I is the open circuit's power less the
 * terminals'; the inverter's between the terminals and the motor. */
static void inverter_losses_w(const struct model *m, const struct ctl_point *pt, double i_b,
                              double *pack_w, double *stage_w)
{
    (void)m;
    *pack_w = pt->open_circuit_v * i_b - pt->battery_w;
    *stage_w = pt->battery_w - pt->motor.p_in_w;
}

static void inverter_summary(const struct sim_config *cfg, double pack_v, char *out, size_t n)
{
    (void)pack_v;
    snprintf(out, n, "inverter, %.2f %% of peak power lost at full current",
             cfg->ctl.inverter_loss_pct);
}

static void inverter_report(const struct sim_config *cfg, char *out, size_t n)
{
    snprintf(out, n,
             "INVERTER VARIABLES ARE:\n"
             "    LOSS AT FULL CURRENT = %.2f PERCENT OF PEAK POWER\n",
             cfg->ctl.inverter_loss_pct);
}

static void inverter_brief(const struct sim_config *cfg, char *out, size_t n)
{
    (void)cfg;
    snprintf(out, n, "inverter");
}

/* The inverter's power from the pack (negative regenerating) against the
 * motor's peak. */
static void inverter_gauge(const struct sim_config *cfg, const struct sim_record *r,
                           double motor_v_max, struct sim_gauge *out)
{
    double peak = cfg->motor.peak_power_kw;

    (void)motor_v_max;
    out->label = "inverter";
    out->fraction = peak > 0.0 ? fmin(fabs(r->battery_kw) / peak, 1.0) : 0.0;
    snprintf(out->value, sizeof out->value, "%+.1f kW", r->battery_kw);
}

static const struct sim_stage_ops inverter_ops = {
    .keys = WHEN_INVERTER,
    .steps = stage_continuous_steps,
    .pack_ohm = inverter_pack_ohm,
    .pack_ohm_now = inverter_pack_ohm_now,
    .max_motor_v = inverter_max_motor_v,
    .backward = inverter_backward,
    .forward = inverter_forward,
    .at_most = stage_continuous_at_most,
    .command_within = stage_continuous_command_within,
    .hold_stands = stage_continuous_hold_stands,
    .listing_pack_a = inverter_listing_pack_a,
    .regenerate = inverter_regenerate,
    .losses_w = inverter_losses_w,
};

const struct sim_stage_kind stage_inverter_kind = {
    .word = "inverter",
    .title = "inverter",
    .description = "an inverter driving a permanent-magnet motor at the torque asked, and "
                   "regenerating under braking",
    .card_code = -1,
    .dwell_s = 0.0,
    .pedal_notches = 10,
    .regenerates = true,
    .summary = inverter_summary,
    .report = inverter_report,
    .brief = inverter_brief,
    .gauge = inverter_gauge,
    .ops = &inverter_ops,
};
