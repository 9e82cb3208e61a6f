/*
 * driver_view.c - what a controller of the user's own sees (driver.h): the
 * vehicle as it starts, its state at a sample as named fields, and the
 * pedal its answer works.  Lua scripts and programs share it.
 */
#include "driver.h"

#include <stdio.h>
#include <string.h>

const struct driver_view_field driver_view_fields[DRIVER_VIEW_FIELDS] = {
    { "t", VIEW_NUMBER, "the drive's time, s" },
    { "dt", VIEW_NUMBER, "the time between samples, s" },
    { "speed_kmh", VIEW_NUMBER, "the car's speed, km/h" },
    { "schedule_kmh", VIEW_NUMBER, "the schedule's speed now, km/h" },
    { "accel_kmh_s", VIEW_NUMBER, "the car's acceleration over the last increment, km/h per s" },
    { "grade_pct", VIEW_NUMBER, "the road's grade where the car is, % (uphill positive)" },
    { "motor_rpm", VIEW_NUMBER, "the motor's speed, rpm" },
    { "motor_v", VIEW_NUMBER, "the motor's voltage, V" },
    { "armature_a", VIEW_NUMBER, "the armature current, A" },
    { "max_armature_a", VIEW_NUMBER, "the motor's current limit, A" },
    { "pack_v", VIEW_NUMBER, "the pack's voltage at rest (no load), V" },
    { "battery_left_pct", VIEW_NUMBER, "the charge left, % (100 full)" },
    { "step", VIEW_NUMBER, "the step in use, 0 off (a chopper: 0)" },
    { "steps", VIEW_NUMBER, "the stage's steps (a chopper: 0)" },
    { "gear", VIEW_NUMBER, "the gear, 1 first (a CVT: 0)" },
    { "distance_km", VIEW_NUMBER, "the distance driven, km" },
    { "limited", VIEW_BOOL, "the last increment met the current or voltage limit" },
    { "brake_g", VIEW_NUMBER, "the deceleration a full brake gives, g" },
};

void driver_view(const struct sim_driver *d, const struct sim *s, const struct sim_state *st,
                 double *v)
{
    const struct sim_config *c = sim_get_config(s);
    int k = 0;

    v[k++] = st->t_s;
    v[k++] = d->interval_s;
    v[k++] = st->speed_kmh;
    v[k++] = sim_schedule_at(s, st->t_s);
    v[k++] = d->accel_kmh_s;
    v[k++] = sim_grade_pct(&c->env, st->distance_km);
    v[k++] = st->motor_rpm;
    v[k++] = st->motor_v;
    v[k++] = st->armature_a;
    v[k++] = c->motor.max_current_a;
    v[k++] = st->pack_v;
    v[k++] = 100.0 - st->discharge_pct;
    v[k++] = st->step;
    v[k++] = sim_stage_steps(c);
    v[k++] = st->gear;
    v[k++] = st->distance_km;
    v[k++] = st->limited;
    v[k++] = SIM_BRAKE_MAX_G;
}

void driver_ask_pedal(const struct sim_state *st, double accel, double brake,
                      struct driver_ask *ask)
{
    ask->state = -1;
    ask->motor_v = driver_clamp(accel, 0.0, 1.0) * st->motor_v_max;
    ask->brake = driver_clamp(brake, 0.0, 1.0);
}

/* The top speed: full power on a level road in still air, from rest, for
 * at most TOP_SPEED_DRIVE_S, until the speed gains less than
 * TOP_SPEED_SETTLED_KMH over TOP_SPEED_WINDOW_S. */
#define TOP_SPEED_DRIVE_S 600.0
#define TOP_SPEED_WINDOW_S 20.0
#define TOP_SPEED_SETTLED_KMH 0.05

/* The top speed so far, and where it was a window ago. */
struct top_watch {
    double best, mark_t, mark_kmh;
};

/* Enough once the speed has gained less than TOP_SPEED_SETTLED_KMH over a
 * TOP_SPEED_WINDOW_S. */
static bool top_settled(void *ctx, const struct sim_record *r)
{
    struct top_watch *w = ctx;

    w->best = r->speed_kmh > w->best ? r->speed_kmh : w->best;
    if (r->t_s - w->mark_t < TOP_SPEED_WINDOW_S)
        return false;
    if (r->speed_kmh - w->mark_kmh < TOP_SPEED_SETTLED_KMH)
        return true;
    w->mark_t = r->t_s;
    w->mark_kmh = r->speed_kmh;
    return false;
}

/* The most the car of cfg holds on the level: driven as a controller drives
 * it, at full power with the hybrid engine engaged as the drive engages it
 * (so a hybrid's top speed has the engine's help, an electric car's has
 * not), the pack full at the start. */
static enum sim_status top_speed(const struct sim_config *cfg, double motor_v_max, int steps,
                                 double *out)
{
    const double t[2] = { 0.0, TOP_SPEED_DRIVE_S };
    const double v[2] = { cfg->vehicle.max_speed_kmh, cfg->vehicle.max_speed_kmh };
    const struct sim_command full = { .step = steps, .motor_v = motor_v_max, .clutch = -1 };
    struct sim_config level = *cfg;
    struct sim_schedule *sched = NULL;
    struct sim *s = NULL;
    struct top_watch w = { 0.0, 0.0, 0.0 };
    enum sim_status st;

    memset(&level.env, 0, sizeof level.env);
    level.env.temperature_c = cfg->env.temperature_c;
    level.schedule.repeat = 1;
    st = sim_schedule_from_points(t, v, 2, "top speed", &sched);
    if (st == SIM_OK)
        st = sim_create(&level, sched, &s);
    if (st == SIM_OK)
        st = sim_hold(s, &full, 1.0 / SIM_SAMPLE_HZ, top_settled, &w);
    sim_free(s);
    sim_schedule_free(sched);
    *out = w.best;
    return st;
}

enum sim_status driver_vehicle_of(struct sim *s, struct driver_vehicle *out)
{
    const struct sim_config *c = sim_get_config(s);
    struct sim_state st;

    sim_get_state(s, &st);
    *out = (struct driver_vehicle){
        .test_mass_kg = sim_test_mass_kg(s),
        .rated_kw = c->motor.rated_kw,
        .max_kw = c->motor.rated_kw * c->motor.max_power_ratio,
        .max_armature_a = c->motor.max_current_a,
        .max_speed_kmh = c->vehicle.max_speed_kmh,
        .nominal_v = c->battery.nominal_v,
        .motor_v_max = st.motor_v_max,
        .steps = sim_stage_steps(c),
        .step_fractions = c->ctl.fractions,
        .schedule = sim_schedule_name(sim_get_schedule(s)),
        .schedule_s = sim_schedule_duration(sim_get_schedule(s)),
    };
    return top_speed(c, st.motor_v_max, out->steps, &out->top_speed_kmh);
}

/* A JSON string's text: its quote and backslash escaped, control
 * characters as \u. */
static size_t json_text(const char *s, char *out, size_t n)
{
    size_t used = 0;

    for (; *s != '\0' && used + 7 < n; s++) {
        unsigned char ch = (unsigned char)*s;

        if (ch == '"' || ch == '\\')
            used += (size_t)snprintf(out + used, n - used, "\\%c", ch);
        else if (ch < 0x20)
            used += (size_t)snprintf(out + used, n - used, "\\u%04x", ch);
        else
            out[used++] = (char)ch;
    }
    out[used] = '\0';
    return used;
}

bool driver_vehicle_json(const struct driver_vehicle *v, double dt, char *out, size_t n)
{
    char name[256];
    size_t used;

    json_text(v->schedule, name, sizeof name);
    used = (size_t)snprintf(out, n,
                            "{\"type\": \"init\", \"test_mass_kg\": %.17g, \"rated_kw\": %.17g, "
                            "\"max_kw\": %.17g, \"max_armature_a\": %.17g, \"max_speed_kmh\": "
                            "%.17g, \"top_speed_kmh\": %.17g, \"nominal_v\": %.17g, "
                            "\"motor_v_max\": %.17g, \"steps\": %d, \"step_fractions\": [",
                            v->test_mass_kg, v->rated_kw, v->max_kw, v->max_armature_a,
                            v->max_speed_kmh, v->top_speed_kmh, v->nominal_v, v->motor_v_max,
                            v->steps);
    for (int i = 0; i < v->steps && used < n; i++)
        used += (size_t)snprintf(out + used, n - used, "%s%.17g", i > 0 ? ", " : "",
                                 v->step_fractions[i]);
    if (used < n)
        used += (size_t)snprintf(out + used, n - used,
                                 "], \"schedule\": \"%s\", \"schedule_s\": %.17g, \"dt\": %.17g}",
                                 name, v->schedule_s, dt);
    return used < n;
}
