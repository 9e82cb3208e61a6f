/* powertrain.c - one increment's power balance at a trial terminal speed (report ch. III, Fig 9). */
#include <math.h>
#include <string.h>

#include "hybrid.h"
#include "powertrain.h"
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

/* The motor's speed at v_ms in gear (0-based; PTRSPD), or its base speed
 * behind a CVT. */
static double motor_rpm_at(const struct sim_config *c, double v_ms, int gear)
{
    if (c->trans.type != SIM_TRANS_GEARS)
        return c->motor.base_rpm;
    return trans_motor_rpm(v_ms, c->vehicle.rolling_radius_m, c->vehicle.axle_ratio,
                           c->trans.ratios[gear]);
}

/* Road load and drivetrain efficiency at v1: everything before the motor. */
static void road_and_drivetrain(struct pt_increment *inc, double v1_kmh, struct pt_trial *t)
{
    struct model *m = inc->m;
    const struct sim_config *c = &m->cfg;
    double v1 = v1_kmh / 3.6, mcf = 1.02, pspd, pp;

    /* Every field a caller reads is set here or below (no memset: this runs
     * several times an increment). */
    t->v1_kmh = v1_kmh;
    t->eta_a = t->eta_t = 0.0;
    t->drawn = false;
    t->p_req_w = t->p_motor_w = t->p_engine_w = t->regen_w = 0.0;
    t->engine_on = false;
    t->vbar_ms = 0.5 * (inc->v0_ms + v1);
    if (c->trans.type == SIM_TRANS_GEARS) {
        int top = pt_top_gear(m, inc->engaged);

        t->gear = inc->hold_gear >= 0
                      ? inc->hold_gear
                      : trans_select_gear(c->trans.ratios, top, inc->gear, t->vbar_ms,
                                          c->vehicle.rolling_radius_m, c->vehicle.axle_ratio,
                                          c->trans.upshift_rpm, c->trans.downshift_rpm);
        /* Eq 19 with the gear in use. */
        mcf = roadload_mcf(c->vehicle.axle_ratio, c->trans.ratios[t->gear],
                           c->vehicle.rolling_radius_m);
        t->rpm = motor_rpm_at(c, t->vbar_ms, t->gear);
        if (m->listing)
            inc->gear = t->gear;   /* PTRSPD changes KK for the next trial too */
    } else {
        /* A CVT holds the motor at base speed: its rotating parts are not
         * accelerated, so only the wheels' 2 % of Eq 19 remains (the listing's
         * MCF = 1.02 for IS = 0). */
        t->gear = -1;
        t->rpm = c->motor.base_rpm;
    }
    /* Eq 1-12 at the average speed. */
    t->mcf = mcf;
    roadload_increment(&m->road, &inc->way, mcf, inc->v0_ms, v1, inc->dt_s, &t->rl);
    t->demand_w = t->rl.power_w + inc->brake_n * t->vbar_ms;
    if (t->vbar_ms == 0.0 || t->demand_w == 0.0)
        return;
    /* PSPD: the listing takes the trial's terminal speed, the physics the
     * average speed at which the forces are taken. */
    pspd = (m->listing ? v1_kmh : t->vbar_ms * 3.6) / c->vehicle.max_speed_kmh * 100.0;
    pp = t->demand_w / m->pmax_w * 100.0;
    t->eta_a = trans_axle_eff_pct(pspd, pp);                         /* Eq 23 */
    if (t->gear >= 0) {
        double pspd_t = pspd * c->trans.ratios[t->gear] / c->trans.ratios[pt_top_gear(m, inc->engaged)];

        t->eta_t = trans_gearbox_eff_pct(m->gear_factor[t->gear], pspd_t, pp);   /* Eq 26 */
    } else {
        /* TRASEFF: speed ratio = drive-shaft rpm / base rpm.  The listing
         * enters the map with P * eta_A; the CVT's output is the axle's
         * input, P / eta_A. */
        double shaft = t->vbar_ms * TRANS_RPM_PER_RAD_S / c->vehicle.rolling_radius_m
                       * c->vehicle.axle_ratio;
        double kw = t->demand_w / 1000.0;
        double pp_cvt = m->listing ? kw * t->eta_a / c->trans.cvt_rated_kw
                                   : kw / (t->eta_a / 100.0) / c->trans.cvt_rated_kw * 100.0;

        t->eta_t = trans_cvt_eff_pct(m->cvt_map, shaft / c->motor.base_rpm, pp_cvt,
                                     m->motor.edges);
    }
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
    if (m->cfg.ctl.type == SIM_CTL_STEP) {
        if (inc->hold_step >= 0)
            ctl_step_point(&m->steps, &m->motor, inc->hold_step, t->rpm, inc->vb0, 0.0, true,
                           &t->ctl);
        else
            ctl_step_select(&m->steps, &m->motor, t->rpm, inc->vb0, t->p_req_w, !m->listing,
                            &t->ctl);
        t->p_motor_w = t->ctl.motor.p_out_w;
        /* The engine helps only when the top step still falls short. */
        if (engaged && t->p_motor_w < t->p_req_w && t->ctl.step == m->steps.steps - 1
            && !t->ctl.current_limited)
            engine_shortfall(inc, t);
        return;
    }
    if (m->listing) {
        bool exact;

        ctl_chopper_listing(&m->motor, t->rpm, inc->vb0, m->chopper_r_ohm, t->p_req_w, &t->ctl,
                            &exact);
        t->p_motor_w = exact ? t->p_req_w : t->ctl.motor.p_out_w;
        if (!exact && engaged)
            engine_shortfall(inc, t);
        return;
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
    if (engaged && t->p_motor_w < t->p_req_w)
        engine_shortfall(inc, t);
}

int pt_step_within_current(const struct pt_increment *inc, int step)
{
    const struct model *m = inc->m;
    const struct sim_config *c = &m->cfg;
    double rpm = motor_rpm_at(c, inc->v0_ms, inc->hold_gear >= 0 ? inc->hold_gear : inc->gear);
    double i_a;
    /* VSTEP's rule (docs/design.md §5): no step above the first may draw more than the
     * maximum armature current.  The stage judges the current at the speed
     * the increment starts from, as a current relay would, so the terminal
     * speed's balance stays continuous. */
    while (step > 1) {
        (void)ctl_step_bound_w(&m->steps, &m->motor, step - 1, rpm, inc->vb0, &i_a);
        if (i_a <= m->motor.max_current_a)
            break;
        step--;
    }
    return step;
}

void pt_trial_forward(struct pt_increment *inc, double v1_kmh, struct pt_trial *t)
{
    struct model *m = inc->m;
    const struct sim_command *cmd = inc->cmd;
    bool full;

    road_and_drivetrain(inc, v1_kmh, t);
    if (m->cfg.ctl.type == SIM_CTL_STEP) {
        if (cmd->step <= 0)
            return;
        ctl_step_point(&m->steps, &m->motor, cmd->step - 1, t->rpm, inc->vb0, 0.0, !m->listing,
                       &t->ctl);
        full = cmd->step >= m->steps.steps;
    } else {
        if (cmd->motor_v <= 0.0)
            return;
        ctl_chopper_at_voltage(&m->motor, t->rpm, inc->vb0, m->chopper_r_ohm, cmd->motor_v,
                               &t->ctl);
        full = t->ctl.voltage_limited || t->ctl.current_limited;
    }
    t->drawn = true;
    t->p_motor_w = t->ctl.motor.p_out_w;
    /* With the pedal at the top of the power stage the engaged engine gives
     * all it has, as it helps backward-facing only at the top step. */
    if (inc->engaged && full) {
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
