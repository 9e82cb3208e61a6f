/*
 * drivetrain.h - a trial's power up to the motor (report ch. III, Fig 9):
 * the road load at the trial's speed, then the axle's and the
 * transmission's efficiency, then the shaft power required.  Written once as
 * an inline function of a transmission kind's shaft and efficiency, which
 * each kind instantiates as its `drivetrain` operation (gearbox.c, cvt.c):
 * the kind's own work, constant there, inlines into it, so that a trial makes
 * one call into the transmission where it would make one for each.  Only
 * transmission kinds include this.
 */
#ifndef EVSIM_DRIVETRAIN_H
#define EVSIM_DRIVETRAIN_H

#include "model.h"
#include "powertrain.h"
#include "roadload.h"
#include "transmission.h"

/* A kind's gear, motor speed and Eq 19's rotating-mass factor at the
 * trial's average speed t->vbar_ms. */
typedef void drivetrain_shaft_fn(struct pt_increment *inc, struct pt_trial *t);

/* A kind's efficiency (%) at PSPD pspd % of the maximum design speed and PP
 * pp % of the maximum motor power (Eq 23's), the trial's eta_A set. */
typedef double drivetrain_eff_fn(const struct pt_increment *inc, const struct pt_trial *t,
                                 double pspd, double pp);

/* A kind's axle efficiency (%) at the same PSPD and PP, before its own. */
typedef double drivetrain_axle_fn(double pspd, double pp);

/* Eq 22-23: the report's rear axle, behind a gearbox or a CVT. */
static inline double drivetrain_axle_eq23(double pspd, double pp)
{
    return trans_axle_eff_pct(pspd, pp);
}

/* The transmission kind's `drivetrain` with its shaft, its axle and eff_pct. */
static inline void drivetrain_trial(drivetrain_shaft_fn *shaft, drivetrain_axle_fn *axle_pct,
                                    drivetrain_eff_fn *eff_pct, struct pt_increment *inc,
                                    double v1_kmh, struct pt_trial *t)
{
    struct model *m = inc->m;
    const struct sim_config *c = &m->cfg;
    double v1 = v1_kmh / 3.6, pspd, pp;

    /* Every field a caller reads is set here or below (no memset: this runs
     * several times an increment). */
    t->v1_kmh = v1_kmh;
    t->eta_a = t->eta_t = 0.0;
    t->drawn = false;
    t->p_req_w = t->p_motor_w = t->p_engine_w = t->regen_w = 0.0;
    t->regen_shaft_w = t->regen_ac_w = t->regen_pack_w = t->regen_a = 0.0;
    t->engine_on = false;
    t->vbar_ms = 0.5 * (inc->v0_ms + v1);
    shaft(inc, t);   /* the gear, the motor's speed and Eq 19 */
    /* Eq 1-12 at the average speed. */
    roadload_increment(&m->road, &inc->way, t->mcf, inc->v0_ms, v1, inc->dt_s, &t->rl);
    t->demand_w = t->rl.power_w + inc->brake_n * t->vbar_ms;
    if (t->vbar_ms == 0.0 || t->demand_w == 0.0)
        return;
    /* PSPD: the listing takes the trial's terminal speed, the physics the
     * average speed at which the forces are taken. */
    pspd = (m->listing ? v1_kmh : t->vbar_ms * 3.6) / c->vehicle.max_speed_kmh * 100.0;
    pp = t->demand_w / m->pmax_w * 100.0;
    t->eta_a = axle_pct(pspd, pp);                                   /* Eq 23 */
    t->eta_t = eff_pct(inc, t, pspd, pp);
    if (t->demand_w < 0.0) {
        /* Decelerating: what would reach the motor is regeneration energy
         * available; the 1983 car does not regenerate.  As a requirement it
         * is negative, so any motor output balances it. */
        t->regen_w = -t->demand_w * t->eta_a * t->eta_t / 1.0e4;
        t->p_req_w = -t->regen_w;
        return;
    }
    t->p_req_w = t->demand_w / (t->eta_a / 100.0) / (t->eta_t / 100.0);
}

#endif
