/*
 * reducer.c - the single-speed reducer of a car of today: one fixed ratio
 * from the motor to the wheels, a constant efficiency in place of the
 * report's axle and gearbox fits, and a rotating-mass factor of its own
 * (docs/design.md §17.2).
 */
#include <stdio.h>

#include "drivetrain.h"
#include "roadload.h"
#include "transmission.h"

static int reducer_gears(const struct sim_transmission *t)
{
    (void)t;
    return 1;
}

/* The key table's ranges say all there is to say of one ratio. */
static void reducer_check(const struct sim_transmission *t, deck_report_fn report, void *ctx)
{
    (void)t;
    (void)report;
    (void)ctx;
}

/* One gear, the top with or without an engine. */
static enum sim_status reducer_build(struct model *m)
{
    m->top_gear = 0;
    m->hybrid_top_gear = 0;
    m->gear_factor[0] = 1.0;
    return SIM_OK;
}

static int reducer_gear_for(const struct pt_increment *inc, int from, double v_ms)
{
    (void)inc;
    (void)from;
    (void)v_ms;
    return 0;
}

/* n = v 9.549 / r * AR * ratio: the deck's axle ratio and the reducer's
 * multiply, so a deck may give the whole reduction in either. */
static double reducer_motor_rpm(const struct model *m, double v_ms, int gear)
{
    const struct sim_config *c = &m->cfg;

    (void)gear;
    return trans_motor_rpm(v_ms, c->vehicle.rolling_radius_m, c->vehicle.axle_ratio,
                           c->trans.single_ratio);
}

/* docs/design.md §17.2: the rotating-mass factor is the deck's (1.02 unless
 * given: Eq 19's wheels and axles).  Eq 19's quadratic term is the 1983 DC
 * armature's inertia, which a small permanent-magnet rotor does not have. */
static void reducer_shaft(struct pt_increment *inc, struct pt_trial *t)
{
    const struct model *m = inc->m;

    t->gear = 0;
    t->mcf = m->cfg.trans.single_mass_factor;
    t->rpm = reducer_motor_rpm(m, t->vbar_ms, 0);
}

/* The reducer is the final drive: Eq 23's hypoid rear axle is not there. */
static double reducer_axle_pct(double pspd, double pp)
{
    (void)pspd;
    (void)pp;
    return 100.0;
}

/* A constant, as single-stage helical gears hold nearly theirs over their
 * range (docs/design.md §17.2). */
static double reducer_eff_pct(const struct pt_increment *inc, const struct pt_trial *t,
                              double pspd, double pp)
{
    (void)t;
    (void)pspd;
    (void)pp;
    return inc->m->cfg.trans.single_eff_pct;
}

/* A trial up to the motor, with this kind's shaft and efficiency inlined. */
static void reducer_drivetrain(struct pt_increment *inc, double v1_kmh, struct pt_trial *t)
{
    drivetrain_trial(reducer_shaft, reducer_axle_pct, reducer_eff_pct, inc, v1_kmh, t);
}

static int reducer_gear_shown(int gear)
{
    (void)gear;
    return 1;
}

static void reducer_summary(const struct sim_config *cfg, char *out, size_t n)
{
    const struct sim_transmission *t = &cfg->trans;

    snprintf(out, n, "single-speed reducer %.2f, axle %.2f, %.1f %% efficient, mass factor %.3f",
             t->single_ratio, cfg->vehicle.axle_ratio, t->single_eff_pct, t->single_mass_factor);
}

static void reducer_report(const struct sim_config *cfg, char *out, size_t n)
{
    const struct sim_transmission *t = &cfg->trans;

    snprintf(out, n,
             "SINGLE SPEED REDUCER VARIABLES ARE:\n"
             "    RATIO = %.3f\n"
             "    EFFICIENCY = %.1f PERCENT\n",
             t->single_ratio, t->single_eff_pct);
}

static void reducer_gear_text(const struct sim_config *cfg, const struct sim_record *r,
                              char *out, size_t n)
{
    (void)cfg;
    snprintf(out, n, "1/1 %5.0f rpm", r->motor_rpm);
}

static const struct sim_transmission_ops reducer_ops = {
    .keys = WHEN_SINGLE,
    .gears = reducer_gears,
    .check = reducer_check,
    .build = reducer_build,
    .gear_for = reducer_gear_for,
    .motor_rpm = reducer_motor_rpm,
    .drivetrain = reducer_drivetrain,
    .gear_shown = reducer_gear_shown,
};

const struct sim_transmission_kind transmission_single_kind = {
    .word = "single",
    .title = "single-speed reducer",
    .description = "a single-speed reducer: one ratio, a constant efficiency and a "
                   "rotating-mass factor of its own",
    .card_code = -1,
    .summary = reducer_summary,
    .report = reducer_report,
    .gear_text = reducer_gear_text,
    .ops = &reducer_ops,
};
