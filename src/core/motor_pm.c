/*
 * motor_pm.c - the permanent-magnet synchronous motor of a car of today
 * (docs/design.md §17.4): its torque envelope, constant torque to base
 * speed and constant power to its most speed, and its losses in either
 * quadrant, a generic map scaled to its peak power.  An inverter drives it
 * (stage_inverter.c).
 */
#include <math.h>
#include <stdio.h>

#include "model.h"
#include "motor.h"
#include "transmission.h"

/* Nothing the key table's ranges leave open. */
static void pm_check(const struct sim_motor *mc, deck_report_fn report, void *ctx)
{
    (void)mc;
    (void)report;
    (void)ctx;
}

/* docs/design.md §17.4: the base speed is the most speed over the
 * constant-power ratio, the peak torque the peak power there, and the
 * generic map's losses are its shares of the peak power.  The DC fields of
 * the configuration the run shows are filled with what they mean for it:
 * its rating the peak power, its base speed, PMAX = the peak power. */
static enum sim_status pm_build(struct model *m)
{
    struct sim_motor *mc = &m->cfg.motor;
    double peak_w = mc->peak_power_kw * 1000.0;

    m->motor.max_rad_s = mc->max_speed_rpm / TRANS_RPM_PER_RAD_S;
    m->motor.base_rad_s = m->motor.max_rad_s / mc->constant_power_ratio;
    m->motor.peak_nm = peak_w / m->motor.base_rad_s;
    m->motor.copper_w = mc->copper_loss_pct / 100.0 * peak_w;
    m->motor.iron_w = mc->iron_loss_pct / 100.0 * peak_w;
    m->motor.windage_w = mc->windage_loss_pct / 100.0 * peak_w;
    m->motor.rated_w = peak_w;
    m->motor.edges = INTERP_CLAMP;
    mc->rated_kw = mc->peak_power_kw;
    mc->base_rpm = m->motor.base_rad_s * TRANS_RPM_PER_RAD_S;
    mc->max_power_ratio = 1.0;
    m->pmax_w = peak_w;
    return SIM_OK;
}

/* docs/design.md §17.4: a traction motor with its inverter gives about
 * 1.4 kW of peak power a kilogram. */
static double pm_mass_kg(const struct model *m)
{
    return m->cfg.motor.peak_power_kw / PM_KW_PER_KG;
}

static double pm_torque_max(const struct motor_model *m, double rpm)
{
    double w = fabs(rpm) / TRANS_RPM_PER_RAD_S;

    if (w >= m->max_rad_s)
        return 0.0;
    if (w <= m->base_rad_s)
        return m->peak_nm;
    return m->peak_nm * m->base_rad_s / w;
}

/* docs/design.md §17.4: copper loss with the square of the torque (the
 * current), iron loss with the speed to the 1.5 (hysteresis and eddy
 * currents together), friction and windage with its square; the same in
 * either quadrant, so generating loses as motoring does.  Light load is
 * where the speed's losses are a large share of the power, and the
 * efficiency falls there. */
static double pm_loss_w(const struct motor_model *m, double rpm, double torque_nm)
{
    double s = fabs(rpm) / TRANS_RPM_PER_RAD_S / m->base_rad_s, t = torque_nm / m->peak_nm;

    return m->copper_w * t * t + m->iron_w * s * sqrt(s) + m->windage_w * s * s;
}

static const struct motor_pm_ops pm_machine = {
    .torque_max_nm = pm_torque_max,
    .loss_w = pm_loss_w,
};

static void pm_summary(const struct sim_config *cfg, const struct sim_summary *s, char *out,
                       size_t n)
{
    const struct sim_motor *mc = &cfg->motor;
    double base = mc->max_speed_rpm / mc->constant_power_ratio;

    (void)s;
    snprintf(out, n,
             "permanent-magnet, %.1f kW peak, %.0f N m to %.0f rpm, %.0f rpm most; losses "
             "%.2f %% copper, %.2f %% iron, %.2f %% windage",
             mc->peak_power_kw, mc->peak_power_kw * 1000.0 / (base / TRANS_RPM_PER_RAD_S), base,
             mc->max_speed_rpm, mc->copper_loss_pct, mc->iron_loss_pct, mc->windage_loss_pct);
}

static void pm_report(const struct sim_config *cfg, char *out, size_t n)
{
    const struct sim_motor *mc = &cfg->motor;

    snprintf(out, n,
             "MOTOR VARIABLES ARE:\n"
             "    MOTOR TYPE = PERMANENT MAGNET\n"
             "    PEAK POWER = %.1f KW\n"
             "    BASE SPEED = %.0f RPM\n"
             "    MAXIMUM SPEED = %.0f RPM\n",
             mc->peak_power_kw, mc->max_speed_rpm / mc->constant_power_ratio, mc->max_speed_rpm);
}

/* Its torque, the shaft's power over its speed, against the envelope there
 * (motoring; generating, the torque the motor takes back from the wheels). */
static void pm_gauge(const struct sim_config *cfg, const struct sim_record *r,
                     struct sim_gauge *out)
{
    const struct sim_motor *mc = &cfg->motor;
    double omega = r->motor_rpm / TRANS_RPM_PER_RAD_S;
    double base = mc->max_speed_rpm / mc->constant_power_ratio / TRANS_RPM_PER_RAD_S;
    double peak_w = mc->peak_power_kw * 1000.0, most = peak_w / base, torque;

    if (omega > base)
        most = omega * TRANS_RPM_PER_RAD_S >= mc->max_speed_rpm ? 0.0 : peak_w / omega;
    torque = omega > 0.0 ? r->motor_kw * 1000.0 / omega : 0.0;
    out->label = "torque";
    out->fraction = most > 0.0 ? fmin(fabs(torque) / most, 1.0) : 0.0;
    snprintf(out->value, sizeof out->value, "%.0f/%.0f Nm", torque, most);
}

static const struct sim_motor_ops pm_ops = {
    .keys = WHEN_PM,
    .check = pm_check,
    .build = pm_build,
    .mass_kg = pm_mass_kg,
    .dc = NULL,
    .pm = &pm_machine,
};

const struct sim_motor_kind motor_pm_kind = {
    .word = "pm",
    .title = "permanent-magnet",
    .description = "a permanent-magnet synchronous motor: constant torque to base speed, "
                   "constant power to its most, its losses a generic map scaled to its peak power",
    .card_code = -1,
    .summary = pm_summary,
    .report = pm_report,
    .gauge = pm_gauge,
    .ops = &pm_ops,
};
