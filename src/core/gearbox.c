/*
 * gearbox.c - the multi-ratio gearbox: its gears shifted by the motor's
 * speed (PTRSPD), its efficiency by Eq 24-26 (report ch. II).
 */
#include <stdio.h>

#include "drivetrain.h"
#include "roadload.h"
#include "transmission.h"

static int gearbox_gears(const struct sim_transmission *t)
{
    return t->gears;
}

/* The ratios fall from first gear to top, and the shift band is open. */
static void gearbox_check(const struct sim_transmission *t, deck_report_fn report, void *ctx)
{
    char why[200];
    int i;

    for (i = 1; i < t->gears; i++) {
        if (t->ratios[i] >= t->ratios[i - 1])
            break;
    }
    if (i < t->gears) {
        snprintf(why, sizeof why, "ratios must fall from first gear to top gear: %g after %g",
                 t->ratios[i], t->ratios[i - 1]);
        report(ctx, "gear_ratios", why);
    }
    if (t->upshift_rpm <= t->downshift_rpm) {
        snprintf(why, sizeof why,
                 "%g rpm is not above downshift_rpm (%g rpm); the gearbox would hunt",
                 t->upshift_rpm, t->downshift_rpm);
        report(ctx, "upshift_rpm", why);
    }
}

/* Eq 24-25 for each gear, and the top gears with and without the engine. */
static enum sim_status gearbox_build(struct model *m)
{
    const struct sim_config *cfg = &m->cfg;

    m->top_gear = cfg->trans.gears - 1;
    m->hybrid_top_gear = cfg->hybrid.present ? cfg->hybrid.gear - 1 : m->top_gear;
    for (int i = 0; i < cfg->trans.gears; i++)
        m->gear_factor[i] = trans_gear_factor(cfg->trans.ratios[i], m->listing);
    return SIM_OK;
}

static int gearbox_gear_for(const struct pt_increment *inc, int from, double v_ms)
{
    const struct sim_config *c = &inc->m->cfg;

    return trans_select_gear(c->trans.ratios, pt_top_gear(inc->m, inc->engaged), from, v_ms,
                             c->vehicle.rolling_radius_m, c->vehicle.axle_ratio,
                             c->trans.upshift_rpm, c->trans.downshift_rpm);
}

/* PTRSPD. */
static double gearbox_motor_rpm(const struct model *m, double v_ms, int gear)
{
    const struct sim_config *c = &m->cfg;

    return trans_motor_rpm(v_ms, c->vehicle.rolling_radius_m, c->vehicle.axle_ratio,
                           c->trans.ratios[gear]);
}

/* The held gear, or the shift rule's; Eq 19 with the gear in use. */
static void gearbox_shaft(struct pt_increment *inc, struct pt_trial *t)
{
    struct model *m = inc->m;
    const struct sim_config *c = &m->cfg;

    t->gear = inc->hold_gear >= 0 ? inc->hold_gear : gearbox_gear_for(inc, inc->gear, t->vbar_ms);
    t->mcf = roadload_mcf(c->vehicle.axle_ratio, c->trans.ratios[t->gear],
                          c->vehicle.rolling_radius_m);
    t->rpm = gearbox_motor_rpm(m, t->vbar_ms, t->gear);
    if (m->listing)
        inc->gear = t->gear;   /* PTRSPD changes KK for the next trial too */
}

/* Eq 26 at the gear's share of the top gear's shaft speed. */
static double gearbox_eff_pct(const struct pt_increment *inc, const struct pt_trial *t,
                              double pspd, double pp)
{
    const struct model *m = inc->m;
    const double *ratios = m->cfg.trans.ratios;
    double pspd_t = pspd * ratios[t->gear] / ratios[pt_top_gear(m, inc->engaged)];

    return trans_gearbox_eff_pct(m->gear_factor[t->gear], pspd_t, pp);
}

/* A trial up to the motor, with this kind's shaft and efficiency inlined. */
static void gearbox_drivetrain(struct pt_increment *inc, double v1_kmh, struct pt_trial *t)
{
    drivetrain_trial(gearbox_shaft, drivetrain_axle_eq23, gearbox_eff_pct, inc, v1_kmh, t);
}

static int gearbox_gear_shown(int gear)
{
    return gear + 1;
}

static void gearbox_summary(const struct sim_config *cfg, char *out, size_t n)
{
    const struct sim_transmission *t = &cfg->trans;
    size_t used = (size_t)snprintf(out, n, "%d gears", t->gears);

    for (int i = 0; i < t->gears && used < n; i++)
        used += (size_t)snprintf(out + used, n - used, " %.2f", t->ratios[i]);
    if (used < n)
        snprintf(out + used, n - used, ", axle %.2f, shift up %.0f / down %.0f rpm",
                 cfg->vehicle.axle_ratio, t->upshift_rpm, t->downshift_rpm);
}

static void gearbox_report(const struct sim_config *cfg, char *out, size_t n)
{
    const struct sim_transmission *t = &cfg->trans;
    size_t used = (size_t)snprintf(out, n,
                                   "FIXED SPEED TRANSMISSION VARIABLES ARE:\n"
                                   "    MOTOR UPSHIFT SPEED = %.0f RPM\n"
                                   "    MOTOR DOWNSHIFT SPEED = %.0f RPM\n"
                                   "    GEAR RATIOS =",
                                   t->upshift_rpm, t->downshift_rpm);

    for (int i = 0; i < t->gears && used < n; i++)
        used += (size_t)snprintf(out + used, n - used, " %.3f", t->ratios[i]);
    if (used < n)
        snprintf(out + used, n - used, "\n");
}

static void gearbox_gear_text(const struct sim_config *cfg, const struct sim_record *r,
                              char *out, size_t n)
{
    snprintf(out, n, "%d/%d %5.0f rpm", r->gear > 0 ? r->gear : 1, cfg->trans.gears,
             r->motor_rpm);
}

static const struct sim_transmission_ops gearbox_ops = {
    .keys = WHEN_GEARS,
    .gears = gearbox_gears,
    .check = gearbox_check,
    .build = gearbox_build,
    .gear_for = gearbox_gear_for,
    .motor_rpm = gearbox_motor_rpm,
    .drivetrain = gearbox_drivetrain,
    .gear_shown = gearbox_gear_shown,
};

const struct sim_transmission_kind transmission_gearbox_kind = {
    .word = "gears",
    .title = "gearbox",
    .description = "a multi-ratio gearbox (Eq 24-26)",
    .card_code = 1,
    .summary = gearbox_summary,
    .report = gearbox_report,
    .gear_text = gearbox_gear_text,
    .ops = &gearbox_ops,
};
