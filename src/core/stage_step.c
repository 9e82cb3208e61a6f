/*
 * stage_step.c - step-voltage battery switching: the pack's modules switched
 * by relays and diodes into series-parallel networks, each step a fraction
 * of the pack's voltage (report ch. II, Eq 44; the listing's VSTEP).
 */
#include <stdio.h>

#include "stage.h"
#include "transmission.h"

static int step_steps(const struct sim_controller *c)
{
    return c->steps;
}

static double step_pack_ohm(const struct sim_controller *c)
{
    return c->resistances_ohm[c->steps - 1];
}

static double step_pack_ohm_now(const struct model *m)
{
    return m->steps.r_src[m->steps.steps - 1];
}

/* The top step's no-load voltage. */
static double step_max_motor_v(const struct model *m, double vb0)
{
    return m->steps.fraction[m->steps.steps - 1] * vb0;
}

/* VSTEP's choice, or the held step; the engine helps only when the top step
 * still falls short (and the current limit is not what holds it back). */
static bool step_backward(struct pt_increment *inc, struct pt_trial *t)
{
    struct model *m = inc->m;

    if (inc->hold_step >= 0)
        ctl_step_point(&m->steps, &m->motor, inc->hold_step, t->rpm, inc->vb0, 0.0, true,
                       &t->ctl);
    else
        ctl_step_select(&m->steps, &m->motor, t->rpm, inc->vb0, t->p_req_w, !m->listing,
                        &t->ctl);
    t->p_motor_w = t->ctl.motor.p_out_w;
    return t->p_motor_w < t->p_req_w && t->ctl.step == m->steps.steps - 1
           && !t->ctl.current_limited;
}

static bool step_forward(struct pt_increment *inc, struct pt_trial *t)
{
    struct model *m = inc->m;

    if (inc->cmd->step <= 0)
        return false;
    ctl_step_point(&m->steps, &m->motor, inc->cmd->step - 1, t->rpm, inc->vb0, 0.0,
                   !m->listing, &t->ctl);
    return true;
}

static bool step_at_most(const struct model *m, const struct ctl_point *pt)
{
    return pt->step >= m->steps.steps - 1;
}

/* The highest step at or below `step` (1-based, 0 off) that the motor may
 * take at the increment's starting speed: the current limit. */
static int step_within_current(const struct pt_increment *inc, int step)
{
    const struct model *m = inc->m;
    double rpm = m->trans->motor_rpm(m, inc->v0_ms, inc->hold_gear >= 0 ? inc->hold_gear
                                                                        : inc->gear);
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

/* A step past the top is the top, and the stage holds back a step that
 * would pass the current limit. */
static bool step_command_within(const struct pt_increment *inc, const struct sim_command *asked,
                                struct sim_command *out)
{
    int top = inc->m->steps.steps;
    int within = asked->step < 0 ? 0 : asked->step > top ? top : asked->step;

    *out = *asked;
    out->step = within > 1 ? step_within_current(inc, within) : within;
    return out->step < within;
}

/* VSTEP's rule at the trial: within the current limit, and the step below
 * short of 80 %.  That last can only fail if the speed came down from where
 * the step was chosen (less is needed), and the output is at most
 * min(P_in, E_a I_a), so the map is rarely looked up. */
static bool step_hold_stands(const struct pt_increment *inc, const struct pt_trial *t,
                             bool came_down)
{
    const struct model *m = inc->m;
    int s = inc->hold_step;

    if (s < 0)
        return true;
    if (s > 0 && t->ctl.motor.i_a > m->motor.max_current_a)
        return false;
    if (s > 0 && came_down) {
        double want = CTL_STEP_ACCEPT_SHARE * t->p_req_w, i_below;
        struct ctl_point below;

        if (ctl_step_bound_w(&m->steps, &m->motor, s - 1, t->rpm, inc->vb0, &i_below) < want)
            return true;
        ctl_step_point(&m->steps, &m->motor, s - 1, t->rpm, inc->vb0, 0.0, true, &below);
        if (below.motor.p_out_w >= want && below.motor.i_a <= m->motor.max_current_a)
            return false;
    }
    return true;
}

/* The listing charges the armature current times the step's fraction. */
static double step_listing_pack_a(const struct model *m, const struct ctl_point *pt)
{
    return m->steps.fraction[pt->step] * pt->motor.i_a;
}

/* The network's I R: the armature (and field) current through R_m; the
 * relays lose nothing. */
static void step_losses_w(const struct model *m, const struct ctl_point *pt, double i_b,
                          double *pack_w, double *stage_w)
{
    double i_m = pt->motor.i_supply;

    (void)i_b;
    *pack_w = i_m * i_m * m->steps.r_src[pt->step];
    *stage_w = 0.0;
}

static void step_summary(const struct sim_config *cfg, double pack_v, char *out, size_t n)
{
    size_t used = (size_t)snprintf(out, n, "%d-step battery switching:", cfg->ctl.steps);

    for (int i = 0; i < cfg->ctl.steps && used < n; i++)
        used += (size_t)snprintf(out + used, n - used, " %.1f", cfg->ctl.fractions[i] * pack_v);
    if (used < n)
        snprintf(out + used, n - used, " V at rest");
}

static void step_report(const struct sim_config *cfg, char *out, size_t n)
{
    size_t used = (size_t)snprintf(out, n, "%d STEP CONTROLLER VARIABLES ARE:\n", cfg->ctl.steps);

    for (int i = 0; i < cfg->ctl.steps && used < n; i++)
        used += (size_t)snprintf(out + used, n - used,
                                 "    VOLTAGE FRACTION = %.3f   SOURCE IMPEDANCE = %.4f OHMS\n",
                                 cfg->ctl.fractions[i], cfg->ctl.resistances_ohm[i]);
}

static void step_brief(const struct sim_config *cfg, char *out, size_t n)
{
    snprintf(out, n, "%d steps", cfg->ctl.steps);
}

static void step_gauge(const struct sim_config *cfg, const struct sim_record *r,
                       double motor_v_max, struct sim_gauge *out)
{
    (void)motor_v_max;
    out->label = "step";
    out->fraction = (double)r->step / cfg->ctl.steps;
    snprintf(out->value, sizeof out->value, "%d of %d", r->step, cfg->ctl.steps);
}

/* The 1983 car does not regenerate (docs/design.md §3). */
static void step_regenerate(struct pt_increment *inc, struct pt_trial *t, double braking_w)
{
    (void)inc;
    (void)t;
    (void)braking_w;
}

static const struct sim_stage_ops step_ops = {
    .keys = WHEN_STEP,
    .steps = step_steps,
    .pack_ohm = step_pack_ohm,
    .pack_ohm_now = step_pack_ohm_now,
    .max_motor_v = step_max_motor_v,
    .backward = step_backward,
    .forward = step_forward,
    .at_most = step_at_most,
    .command_within = step_command_within,
    .hold_stands = step_hold_stands,
    .listing_pack_a = step_listing_pack_a,
    .regenerate = step_regenerate,
    .losses_w = step_losses_w,
};

const struct sim_stage_kind stage_step_kind = {
    .word = "step",
    .title = "battery switching",
    .description = "battery switching with relays and diodes, a fraction of the pack's "
                   "voltage on each step (Eq 44)",
    .card_code = 1,
    /* Relays are not switched 8 times a second: a state is held this long. */
    .dwell_s = 0.5,
    .pedal_notches = 0,
    .summary = step_summary,
    .report = step_report,
    .brief = step_brief,
    .gauge = step_gauge,
    .ops = &step_ops,
};
