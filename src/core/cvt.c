/*
 * cvt.c - the continuously variable transmission: the motor held at its base
 * speed, the efficiency from the CVT's measured map (report ch. II; the
 * listing's TRASEFF).
 */
#include <stdio.h>

#include "drivetrain.h"
#include "transmission.h"

static int cvt_gears(const struct sim_transmission *t)
{
    (void)t;
    return 0;
}

static void cvt_check(const struct sim_transmission *t, deck_report_fn report, void *ctx)
{
    char why[200];
    int i;

    for (i = 1; i < t->cvt_rows; i++) {
        if (t->cvt_speed_ratios[i] <= t->cvt_speed_ratios[i - 1])
            break;
    }
    if (i < t->cvt_rows) {
        snprintf(why, sizeof why, "speed ratios must increase: %g after %g",
                 t->cvt_speed_ratios[i], t->cvt_speed_ratios[i - 1]);
        report(ctx, "speed_ratios", why);
    }
}

/* The map as a table: speed ratios by 5 %, 10 %, ... 100 % of rated power. */
static enum sim_status cvt_build(struct model *m)
{
    const struct sim_transmission *t = &m->cfg.trans;
    double cols[SIM_CVT_COLS];

    for (int j = 0; j < SIM_CVT_COLS; j++)
        cols[j] = 5.0 * (j + 1);
    m->cvt_map = interp_table_new((size_t)t->cvt_rows, t->cvt_speed_ratios, SIM_CVT_COLS, cols,
                                  &t->cvt_eff_pct[0][0]);
    return m->cvt_map != NULL ? SIM_OK : SIM_ENUMERIC;
}

static int cvt_gear_for(const struct pt_increment *inc, int from, double v_ms)
{
    (void)inc;
    (void)from;
    (void)v_ms;
    return -1;
}

static double cvt_motor_rpm(const struct model *m, double v_ms, int gear)
{
    (void)v_ms;
    (void)gear;
    return m->cfg.motor.base_rpm;
}

/* A CVT holds the motor at base speed: its rotating parts are not
 * accelerated, so only the wheels' 2 % of Eq 19 remains (the listing's
 * MCF = 1.02 for IS = 0). */
static void cvt_shaft(struct pt_increment *inc, struct pt_trial *t)
{
    t->gear = -1;
    t->mcf = 1.02;
    t->rpm = inc->m->cfg.motor.base_rpm;
}

/* TRASEFF: speed ratio = drive-shaft rpm / base rpm.  The listing enters
 * the map with P * eta_A; the CVT's output is the axle's input, P / eta_A. */
static double cvt_eff_pct(const struct pt_increment *inc, const struct pt_trial *t, double pspd,
                          double pp)
{
    const struct model *m = inc->m;
    const struct sim_config *c = &m->cfg;
    double shaft = t->vbar_ms * TRANS_RPM_PER_RAD_S / c->vehicle.rolling_radius_m
                   * c->vehicle.axle_ratio;
    double kw = t->demand_w / 1000.0;
    double pp_cvt = m->listing ? kw * t->eta_a / c->trans.cvt_rated_kw
                               : kw / (t->eta_a / 100.0) / c->trans.cvt_rated_kw * 100.0;

    (void)pspd;
    (void)pp;
    return trans_cvt_eff_pct(m->cvt_map, shaft / c->motor.base_rpm, pp_cvt, m->motor.edges);
}

/* A trial up to the motor, with this kind's shaft and efficiency inlined. */
static void cvt_drivetrain(struct pt_increment *inc, double v1_kmh, struct pt_trial *t)
{
    drivetrain_trial(cvt_shaft, drivetrain_axle_eq23, cvt_eff_pct, inc, v1_kmh, t);
}

static int cvt_gear_shown(int gear)
{
    (void)gear;
    return 0;
}

static void cvt_summary(const struct sim_config *cfg, char *out, size_t n)
{
    const struct sim_transmission *t = &cfg->trans;

    snprintf(out, n, "CVT, %.1f kW rated, %d speed ratios %.2f to %.2f, axle %.2f",
             t->cvt_rated_kw, t->cvt_rows, t->cvt_speed_ratios[0],
             t->cvt_speed_ratios[t->cvt_rows - 1], cfg->vehicle.axle_ratio);
}

static void cvt_report(const struct sim_config *cfg, char *out, size_t n)
{
    snprintf(out, n,
             "CONTINUOUSLY VARIABLE TRANSMISSION VARIABLES ARE:\n"
             "    POWER RATING = %.1f KW\n",
             cfg->trans.cvt_rated_kw);
}

static void cvt_gear_text(const struct sim_config *cfg, const struct sim_record *r, char *out,
                          size_t n)
{
    (void)cfg;
    snprintf(out, n, "CVT %5.0f rpm", r->motor_rpm);
}

static const struct sim_transmission_ops cvt_ops = {
    .keys = WHEN_CVT,
    .gears = cvt_gears,
    .check = cvt_check,
    .build = cvt_build,
    .gear_for = cvt_gear_for,
    .motor_rpm = cvt_motor_rpm,
    .drivetrain = cvt_drivetrain,
    .gear_shown = cvt_gear_shown,
};

const struct sim_transmission_kind transmission_cvt_kind = {
    .word = "cvt",
    .title = "CVT",
    .description = "a continuously variable transmission with an efficiency map; the motor "
                   "then runs at its base speed",
    .card_code = 0,
    .summary = cvt_summary,
    .report = cvt_report,
    .gear_text = cvt_gear_text,
    .ops = &cvt_ops,
};
