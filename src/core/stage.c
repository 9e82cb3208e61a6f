/*
 * stage.c - the power stages of Table IV: the controller hardware a command is
 * realised by.  Three states are a contactor switch (off, half and full pack),
 * six the five-step battery switch with off, 256 an 8-bit chopper.
 */
#include <math.h>

#include "stage.h"

int sim_stage_steps(const struct sim_config *cfg)
{
    return cfg->ctl.kind->ops->steps(&cfg->ctl);
}

int sim_stage_pedal_notches(const struct sim_config *cfg)
{
    int steps = sim_stage_steps(cfg);

    return steps > 0 ? steps : cfg->ctl.kind->pedal_notches;
}

/* A step's source resistance when the deck gives none for it: the pack in
 * 1/f parallel strings of f of its cells each, R f^2 for pack resistance R
 * (the reference's 0.036, 0.009 and 0.001 ohm at 1, 1/2 and 1/6). */
static double network_ohm(double pack_ohm, double fraction)
{
    return pack_ohm * fraction * fraction;
}

/* The deck's step nearest a fraction, or -1 (a stage without steps). */
static int nearest_step(const struct sim_controller *c, double fraction)
{
    int best = -1;

    for (int i = 0; i < c->kind->ops->steps(c); i++) {
        if (best < 0 || fabs(c->fractions[i] - fraction) < fabs(c->fractions[best] - fraction))
            best = i;
    }
    return best;
}

enum sim_status sim_config_power_stage(const struct sim_config *cfg, int states,
                                       struct sim_config *out)
{
    static const double five[5] = { 1.0 / 6.0, 1.0 / 3.0, 0.5, 2.0 / 3.0, 1.0 };
    const struct sim_controller *c = &cfg->ctl;
    double pack_ohm = c->kind->ops->pack_ohm(c);
    struct sim_controller *o = &out->ctl;

    *out = *cfg;
    /* An inverter's motor has no DC stage to put in its place: every
     * driver works the inverter itself, its voltage a share of the torque
     * (docs/design.md §17.5). */
    if (cfg->motor.kind->ops->pm != NULL)
        return states == SIM_STAGE_DECK || states == 3 || states == 6 || states == 256
                   ? SIM_OK
                   : SIM_EDECK;
    switch (states) {
    case SIM_STAGE_DECK:
        return SIM_OK;
    case 3:
        o->kind = &stage_step_kind;
        o->steps = 2;
        o->fractions[0] = 0.5;
        o->fractions[1] = 1.0;
        for (int i = 0; i < 2; i++) {
            int k = nearest_step(c, o->fractions[i]);

            o->resistances_ohm[i] = k >= 0 && fabs(c->fractions[k] - o->fractions[i]) < 0.02
                                        ? c->resistances_ohm[k]
                                        : network_ohm(pack_ohm, o->fractions[i]);
        }
        return SIM_OK;
    case 6:
        if (sim_stage_steps(cfg) == 5)
            return SIM_OK;
        o->kind = &stage_step_kind;
        o->steps = 5;
        for (int i = 0; i < 5; i++) {
            o->fractions[i] = five[i];
            o->resistances_ohm[i] = network_ohm(pack_ohm, five[i]);
        }
        return SIM_OK;
    case 256:
        o->kind = &stage_chopper_kind;
        o->chopper_resistance_ohm = pack_ohm;
        return SIM_OK;
    default:
        return SIM_EDECK;
    }
}
