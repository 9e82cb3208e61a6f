/*
 * driver_operator.c - the simulated human operator (report ch. IV, docs/design.md §10):
 * a driver who sees the speed a moment late, aims at the trace a little
 * ahead, and moves the pedal once a second in notches.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "driver.h"

/* The operator (documented in evsim(1)): sees the speed as it was this long
 * ago, aims at the schedule this far ahead, moves the pedal at most this
 * often and in notches; errors within the band are let be. */
#define OPERATOR_DELAY_S 0.8
#define OPERATOR_PREVIEW_S 1.5
#define OPERATOR_INTERVAL_S 1.0
#define OPERATOR_BAND_KMH 1.5
#define OPERATOR_NOTCHES 8           /* of a continuous (chopper) pedal */
#define OPERATOR_HISTORY 64

struct operator {
    double hist_t[OPERATOR_HISTORY], hist_v[OPERATOR_HISTORY];
    int hist_n, hist_next;
    bool pedal_set;
    double pedal_v;                  /* the pedal's motor voltage */
};

static enum sim_status operator_create(struct sim_driver *d, struct sim *s)
{
    (void)s;
    d->self = calloc(1, sizeof(struct operator));
    if (d->self == NULL)
        return SIM_ENOMEM;
    d->interval_s = OPERATOR_INTERVAL_S;
    return SIM_OK;
}

/* The operator's memory of the speed, kept every increment. */
static void operator_watch(void *self, const struct sim_state *st)
{
    struct operator *o = self;

    o->hist_t[o->hist_next] = st->t_s;
    o->hist_v[o->hist_next] = st->speed_kmh;
    o->hist_next = (o->hist_next + 1) % OPERATOR_HISTORY;
    if (o->hist_n < OPERATOR_HISTORY)
        o->hist_n++;
}

/* The speed the operator sees: as it was OPERATOR_DELAY_S ago. */
static double operator_sees(const struct operator *o, const struct sim_state *st)
{
    double when = st->t_s - OPERATOR_DELAY_S, seen = st->speed_kmh;

    for (int i = 0; i < o->hist_n; i++) {
        int k = (o->hist_next - 1 - i + 2 * OPERATOR_HISTORY) % OPERATOR_HISTORY;

        seen = o->hist_v[k];
        if (o->hist_t[k] <= when)
            break;
    }
    return seen;
}

/* The operator, once a second, sets the pedal for the speed the trace shows
 * ahead: the voltage that would hold it, and more by 4 V per km/h it is short
 * of the speed seen; a pedal of eighths on a chopper, the states of a step
 * stage; the brake for a stop ahead or when well over the speed. */
static enum sim_status operator_sample(struct sim_driver *d, const struct sim *s,
                                       const struct sim_state *st, struct driver_ask *ask)
{
    struct operator *o = d->self;
    const struct sim_config *c = sim_get_config(s);
    double target = sim_schedule_speed_kmh(sim_get_schedule(s), st->t_s + OPERATOR_PREVIEW_S);
    double seen = operator_sees(o, st), e = target - seen, v[SIM_MAX_STEPS + 1];
    double want = DRIVER_HOLD_V_PER_KMH * target + 4.0 * e;
    int n = driver_stage_voltages(c, st, v);

    ask->brake = 0.0;
    if (e < -3.0 * OPERATOR_BAND_KMH || (target < 1.0 && seen > 1.0)) {
        ask->brake = driver_clamp(fmax(-e, seen - target) / 15.0, 0.1, 1.0);
        ask->motor_v = 0.0;
        return SIM_OK;
    }
    if (fabs(e) < OPERATOR_BAND_KMH && o->pedal_set) {
        ask->motor_v = o->pedal_v;   /* close enough: the foot stays where it is */
        return SIM_OK;
    }
    o->pedal_set = true;
    if (n > 0) {
        int k = 0;

        for (int i = 1; i < n; i++) {
            if (fabs(v[i] - want) < fabs(v[k] - want))
                k = i;
        }
        o->pedal_v = v[k];
    } else {
        double notch = st->motor_v_max / OPERATOR_NOTCHES;

        o->pedal_v = driver_clamp(round(want / notch), 0, OPERATOR_NOTCHES) * notch;
    }
    ask->motor_v = o->pedal_v;
    return SIM_OK;
}

static void operator_describe(const struct sim_driver_spec *spec, char *out, size_t n)
{
    (void)spec;
    snprintf(out, n, "operator");
}

static const struct sim_driver_ops operator_ops = {
    .states = driver_states_asked,
    .create = operator_create,
    .watch = operator_watch,
    .sample = operator_sample,
    .describe = operator_describe,
    .free = free,
};

const struct sim_driver_class driver_operator_class = {
    .name = "operator",
    .title = "the simulated operator",
    .key = 'o',
    .compare = SIM_COMPARE_STAGES,
    .ops = &operator_ops,
};
