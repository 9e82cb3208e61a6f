/*
 * driver_lqr.c - the optimal set-point regulator in the full vehicle (report
 * ch. V, Eq 64): Table V's cases 1-8, sampled at 8 Hz on the 8-bit stage.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "driver.h"

/* The report ran its regulators on the 8-bit stage (ch. V). */
static int lqr_states(int variant, int requested)
{
    (void)variant;
    return requested == SIM_STAGE_DECK ? 256 : requested;
}

static enum sim_status lqr_create(struct sim_driver *d, struct sim *s)
{
    struct sim_lqr *g = malloc(sizeof *g);

    (void)s;
    if (g == NULL)
        return SIM_ENOMEM;
    d->self = g;
    if (sim_lqr_case(d->spec.variant, g) != SIM_OK)
        return SIM_ENUMERIC;
    return SIM_OK;
}

/* Eq 64 sampled at 8 Hz: V_c = -K1 x1 - K2 x2 + K3* v_as / 7.56 with x2 the
 * measured speed.  The motor-voltage loop's pole (-57 to -61 s^-1, Table VI)
 * settles within one 1/8 s sample (e^-7 < 0.001), so x1 is taken settled at
 * 6 V_c (Eq 60's first row): V_c = (K3* v_as / 7.56 - K2 x2) / (1 + 6 K1).
 * (Holding V_c over the sample against the continuous x1 would make that
 * fast loop unstable at 8 Hz; feeding back the measured motor voltage would
 * not do either, since a series motor at low speed needs far more voltage
 * than the reduced model's x1 = x2 / 1.26.)  The stage applies x1 = 6 V_c;
 * it gives no negative voltage.  Below the voltage that holds the set point
 * (Eq 67) the regulator asks to slow down. */
static enum sim_status lqr_sample(struct sim_driver *d, const struct sim *s,
                                  const struct sim_state *st, struct driver_ask *ask)
{
    const struct sim_lqr *g = d->self;
    double v_as = sim_schedule_speed_kmh(sim_get_schedule(s), st->t_s + d->interval_s);
    double u = (g->k3 * v_as / 7.56 - g->kx2 * st->speed_kmh) / (1.0 + 6.0 * g->kx1);

    ask->motor_v = 6.0 * fmax(u, 0.0);
    ask->brake = driver_brake_for(ask->motor_v > DRIVER_HOLD_V_PER_KMH * v_as, st->speed_kmh,
                                  v_as);
    return SIM_OK;
}

static void lqr_describe(const struct sim_driver_spec *spec, char *out, size_t n)
{
    snprintf(out, n, "LQR case %d", spec->variant);
}

static const struct sim_driver_ops lqr_ops = {
    .states = lqr_states,
    .create = lqr_create,
    .sample = lqr_sample,
    .describe = lqr_describe,
    .free = free,
};

const struct sim_driver_class driver_lqr_class = {
    .name = "lqr",
    .title = "the LQR regulator",
    .variant_word = "case",
    .variant_min = 1,
    .variant_max = 8,
    .shown = { 1, 3, 8 },
    .key = 'l',
    .key_label = "LQR",
    .compare = SIM_COMPARE_REGULATORS,
    .ops = &lqr_ops,
};
