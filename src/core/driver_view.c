/*
 * driver_view.c - what a controller of the user's own sees (driver.h): the
 * vehicle's state at a sample as named fields, and the pedal its answer
 * works.  Lua scripts and programs share it.
 */
#include "driver.h"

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
