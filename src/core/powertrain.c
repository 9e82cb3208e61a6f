/* powertrain.c - one increment's power balance at a trial terminal speed (report ch. III, Fig 9). */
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

    m->trans->drivetrain(inc, v1_kmh, t);   /* everything before the motor */
    /* Nothing is needed decelerating, unless a held step or saturation keeps
     * the motor on while the terminal speed is sought: then it pushes. */
    if (t->p_req_w <= 0.0 && (t->vbar_ms == 0.0 || (inc->hold_step < 0 && !inc->hold_saturated))) {
        /* Following the schedule down, the brakes take what the road load
         * does not: the motor first, as its stage lets it (§17.5). */
        if (t->demand_w < 0.0)
            m->stage->regenerate(inc, t, -t->demand_w);
        return;
    }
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

    m->trans->drivetrain(inc, v1_kmh, t);   /* everything before the motor */
    /* The brake pedal's force goes to the motor first, as its stage lets it
     * (docs/design.md §17.5); the car slows the same either way. */
    if (inc->brake_n > 0.0 && t->vbar_ms > 0.0)
        m->stage->regenerate(inc, t, inc->brake_n * t->vbar_ms);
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
