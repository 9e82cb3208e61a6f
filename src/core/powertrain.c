/* powertrain.c - one increment's power balance at a trial terminal speed (report ch. III, Fig 9). */
#include <math.h>
#include <string.h>

#include "hybrid.h"
#include "powertrain.h"
#include "stage.h"
#include "transmission.h"

int pt_top_gear(const struct model *m, bool engaged)
{
    /* The listing sets IS = ISH for a hybrid, so its car never uses the
     * gears above the engine's; the physics holds them only while the engine
     * is engaged ("only the first three gears are used during hybrid
     * augmentation", ch. III). */
    if (m->cfg.hybrid.present && (m->listing || engaged))
        return m->hybrid_top_gear;
    return m->top_gear;
}

/* Road load and drivetrain efficiency at v1: everything before the motor. */
static void road_and_drivetrain(struct pt_increment *inc, double v1_kmh, struct pt_trial *t)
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
    t->engine_on = false;
    t->vbar_ms = 0.5 * (inc->v0_ms + v1);
    m->trans->shaft(inc, t);   /* the gear, the motor's speed and Eq 19 */
    /* Eq 1-12 at the average speed. */
    roadload_increment(&m->road, &inc->way, t->mcf, inc->v0_ms, v1, inc->dt_s, &t->rl);
    t->demand_w = t->rl.power_w + inc->brake_n * t->vbar_ms;
    if (t->vbar_ms == 0.0 || t->demand_w == 0.0)
        return;
    /* PSPD: the listing takes the trial's terminal speed, the physics the
     * average speed at which the forces are taken. */
    pspd = (m->listing ? v1_kmh : t->vbar_ms * 3.6) / c->vehicle.max_speed_kmh * 100.0;
    pp = t->demand_w / m->pmax_w * 100.0;
    t->eta_a = trans_axle_eff_pct(pspd, pp);                         /* Eq 23 */
    t->eta_t = m->trans->eff_pct(inc, t, pspd, pp);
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

/* The hybrid engine covers the shortfall up to its maximum (Eq 59); held
 * saturated, it gives its maximum. */
static void engine_shortfall(struct pt_increment *inc, struct pt_trial *t)
{
    const struct sim_hybrid *h = &inc->m->cfg.hybrid;
    double need = t->p_req_w - t->p_motor_w;
    double most = hybrid_max_power_w(t->rpm, h->speed_ratio, h->coupling_pct);

    if (inc->hold_engine_off || need <= 0.0)
        return;
    t->engine_on = true;
    t->p_engine_w = need < most && !inc->hold_saturated ? need : most;
}

void pt_trial_backward(struct pt_increment *inc, double v1_kmh, struct pt_trial *t)
{
    struct model *m = inc->m;
    bool engaged;

    road_and_drivetrain(inc, v1_kmh, t);
    /* Nothing is needed decelerating, unless a held step or saturation keeps
     * the motor on while the terminal speed is sought: then it pushes. */
    if (t->p_req_w <= 0.0 && (t->vbar_ms == 0.0 || (inc->hold_step < 0 && !inc->hold_saturated)))
        return;
    t->drawn = true;
    /* VSTEP and VCHOP test the trial's terminal speed against VH. */
    engaged = m->cfg.hybrid.present && (m->listing ? v1_kmh >= m->cfg.hybrid.engage_kmh
                                                    : inc->engaged);
    /* The stage meets the request as far as it can; where it falls short at
     * its most, the engine covers the rest. */
    if (m->stage->backward(inc, t) && engaged)
        engine_shortfall(inc, t);
}

void pt_trial_forward(struct pt_increment *inc, double v1_kmh, struct pt_trial *t)
{
    struct model *m = inc->m;

    road_and_drivetrain(inc, v1_kmh, t);
    if (!m->stage->forward(inc, t))
        return;
    t->drawn = true;
    t->p_motor_w = t->ctl.motor.p_out_w;
    /* With the pedal at the top of the power stage the engaged engine gives
     * all it has, as it helps backward-facing only at the top step. */
    if (inc->engaged && m->stage->at_most(m, &t->ctl)) {
        const struct sim_hybrid *h = &m->cfg.hybrid;

        t->engine_on = true;
        t->p_engine_w = hybrid_max_power_w(t->rpm, h->speed_ratio, h->coupling_pct);
    }
}

double pt_required_slope(const struct pt_increment *inc, const struct pt_trial *t)
{
    double dp_dv = 0.5 * t->rl.total_n + t->vbar_ms * inc->m->test_mass_kg * t->mcf / inc->dt_s;

    if (t->eta_a <= 0.0 || t->eta_t <= 0.0)
        return dp_dv / 3.6;
    return dp_dv / 3.6 / (t->eta_a / 100.0) / (t->eta_t / 100.0);
}

double pt_balance(const struct pt_trial *t)
{
    return t->p_motor_w + t->p_engine_w - t->p_req_w;
}
