/*
 * driver.c - who decides the command (report ch. IV-V, docs/design.md §10): the
 * frame every driver runs in (driver_classes.c holds the table of classes).  A
 * driver samples at its own rate and asks the power stage for a motor voltage
 * or a state; the stage turns it into a command (the nearest of off and the
 * steps at their no-load voltages, or a chopper voltage, in 255 levels on the
 * 8-bit stage), and a step stage's contactors hold a state for their dwell.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "driver.h"

/* The automated drivers brake when they are this much faster than their
 * set point with nothing asked of the motor, and fully this much further on. */
#define BRAKE_DEAD_KMH 1.0
#define BRAKE_FULL_KMH 6.0

void sim_driver_describe(const struct sim_driver_spec *spec, char *out, size_t n)
{
    if (spec->cls == NULL)
        snprintf(out, n, "nobody");
    else
        spec->cls->ops->describe(spec, out, n);
}

int sim_driver_states(const struct sim_driver_spec *spec, int requested)
{
    return spec->cls->ops->states(spec->variant, requested);
}

int sim_driver_variant_for(const struct sim_driver_class *cls, int states)
{
    struct sim_driver_spec spec = { .cls = cls, .variant = 0 };

    for (int v = cls->variant_min; v <= cls->variant_max; v++) {
        spec.variant = v;
        if (sim_driver_states(&spec, states) == states)
            return v;
    }
    return -1;
}

int driver_states_asked(int variant, int requested)
{
    (void)variant;
    return requested;
}

enum sim_status driver_fail(struct sim_driver *d, enum sim_fault_kind kind, const char *fmt, ...)
{
    va_list ap;

    d->fault.kind = kind;
    va_start(ap, fmt);
    vsnprintf(d->fault.text, sizeof d->fault.text, fmt, ap);
    va_end(ap);
    return SIM_EDRIVER;
}

enum sim_status sim_driver_create(const struct sim_driver_spec *spec, struct sim *s,
                                  int states, struct sim_driver **out,
                                  struct sim_driver_fault *fault)
{
    const struct sim_driver_class *c = spec->cls;
    struct sim_driver *d;
    enum sim_status st;

    if (c == NULL || (c->variant_max > 0 && (spec->variant < c->variant_min
                                             || spec->variant > c->variant_max))
        || (states != SIM_STAGE_DECK && states != 3 && states != 6 && states != 256))
        return SIM_EDECK;
    d = calloc(1, sizeof *d);
    if (d == NULL)
        return SIM_ENOMEM;
    d->spec = *spec;
    d->states = states;
    d->held.clutch = -1;
    d->interval_s = 1.0 / SIM_SAMPLE_HZ;
    d->next_sample_t = sim_time(s);
    d->seen_t = sim_time(s);
    d->seen_kmh = sim_speed_kmh(s);
    c->ops->describe(spec, d->name, sizeof d->name);
    st = c->ops->create(d, s);
    if (st != SIM_OK) {
        /* What the class had built of itself goes with the frame. */
        if (fault != NULL)
            *fault = d->fault;
        c->ops->free(d->self);
        free(d);
        return st;
    }
    *out = d;
    return SIM_OK;
}

void sim_driver_free(struct sim_driver *d)
{
    if (d == NULL)
        return;
    d->spec.cls->ops->free(d->self);
    free(d);
}

const char *sim_driver_name(const struct sim_driver *d)
{
    return d->name;
}

const struct sim_driver_fault *sim_driver_fault(const struct sim_driver *d)
{
    return &d->fault;
}

double sim_driver_sample_hz(const struct sim_driver *d)
{
    return 1.0 / d->interval_s;
}

double sim_schedule_at(const struct sim *s, double t_s)
{
    const struct sim_schedule *sc = sim_get_schedule(s);
    int passes = sim_get_config(s)->schedule.repeat;

    /* Pass after pass the schedule starts again; after the last, rest. */
    if (passes > 0 && t_s > sim_schedule_duration(sc) * passes)
        return 0.0;
    return sim_schedule_speed_kmh(sc, fmax(t_s, 0.0));
}

int driver_stage_voltages(const struct sim_config *c, const struct sim_state *st, double *v)
{
    int steps = sim_stage_steps(c);

    if (steps == 0)
        return 0;
    v[0] = 0.0;
    for (int i = 0; i < steps; i++)
        v[i + 1] = c->ctl.fractions[i] * st->pack_v;
    return steps + 1;
}

double driver_clamp(double v, double lo, double hi)
{
    return v < lo ? lo : v > hi ? hi : v;
}

double driver_brake_for(bool motor_asked, double speed_kmh, double set_kmh)
{
    double over = speed_kmh - set_kmh - BRAKE_DEAD_KMH;

    return !motor_asked && over > 0.0 ? driver_clamp(over / BRAKE_FULL_KMH, 0.0, 1.0) : 0.0;
}

/* The power stage realises what was asked: a state by number, or the
 * nearest state to a motor voltage, or the chopper's voltage. */
static void realize(const struct sim_driver *d, const struct sim_config *c,
                    const struct sim_state *st, const struct driver_ask *ask,
                    struct sim_command *cmd)
{
    double v[SIM_MAX_STEPS + 1];
    int n;

    cmd->clutch = -1;
    cmd->brake = driver_clamp(ask->brake, 0.0, 1.0);
    cmd->step = 0;
    cmd->motor_v = 0.0;
    if (ask->state >= 0) {
        cmd->step = ask->state;
        return;
    }
    n = driver_stage_voltages(c, st, v);
    if (n == 0) {
        double vmax = st->motor_v_max, want = driver_clamp(ask->motor_v, 0.0, vmax);

        if (d->states == 256 && vmax > 0.0)
            want = round(want / vmax * 255.0) / 255.0 * vmax;
        cmd->motor_v = want;
        return;
    }
    for (int i = 1; i < n; i++) {
        if (fabs(v[i] - ask->motor_v) < fabs(v[cmd->step] - ask->motor_v))
            cmd->step = i;
    }
}

/* A sample's command as the stage and its contactors let it through. */
static void hold(struct sim_driver *d, const struct sim_config *c, const struct sim_state *st,
                 const struct driver_ask *ask)
{
    struct sim_command next;

    realize(d, c, st, ask, &next);
    /* A step stage's contactors keep their state for the dwell time; the
     * brake and a chopper answer at once. */
    if (c->ctl.kind->dwell_s > 0.0 && next.step != d->held.step
        && st->t_s - d->held_since < c->ctl.kind->dwell_s - 1e-9)
        next.step = d->held.step;
    /* Never the brake against the motor: a contactor state held on keeps
     * the brake off, and the brake takes the chopper off. */
    if (next.step > 0)
        next.brake = 0.0;
    else if (next.brake > 0.0)
        next.motor_v = 0.0;
    if (next.step != d->held.step || next.motor_v != d->held.motor_v)
        d->held_since = st->t_s;
    d->held = next;
}

enum sim_status sim_drive(struct sim *s, struct sim_driver *d, double dt, sim_record_fn each,
                          void *ctx)
{
    struct sim_command cmd;
    struct sim_record r;
    enum sim_status st;

    while (!sim_finished(s)) {
        if (d != NULL && sim_driver_command(d, s, &cmd) != SIM_OK)
            return SIM_EDRIVER;
        st = sim_step(s, dt, d != NULL ? &cmd : NULL, &r);
        if (st != SIM_OK)
            return st;
        if (each != NULL)
            each(ctx, &r);
    }
    return SIM_OK;
}

enum sim_status sim_driver_command(struct sim_driver *d, const struct sim *s,
                                   struct sim_command *cmd)
{
    struct sim_state st;
    enum sim_status status = SIM_OK;

    sim_get_state(s, &st);
    if (st.t_s > d->seen_t + 1e-12) {
        d->accel_kmh_s = (st.speed_kmh - d->seen_kmh) / (st.t_s - d->seen_t);
        d->seen_t = st.t_s;
        d->seen_kmh = st.speed_kmh;
    }
    if (d->spec.cls->ops->watch != NULL)
        d->spec.cls->ops->watch(d->self, &st);
    if (st.t_s + 1e-9 >= d->next_sample_t) {
        struct driver_ask ask = { 0.0, -1, 0.0 };

        status = d->spec.cls->ops->sample(d, s, &st, &ask);
        if (status == SIM_OK)
            hold(d, sim_get_config(s), &st, &ask);
        while (d->next_sample_t <= st.t_s + 1e-9)
            d->next_sample_t += d->interval_s;
    }
    *cmd = d->held;
    return status;
}
