/*
 * driver_micro.c - the test bed's microcomputer controllers, types 1-3
 * (report ch. IV, docs/design.md §10): a velocity feedback asks for an acceleration,
 * met from stored data of what each state of the stage gives - by "a
 * subsequent table look up" (types 1, 2) or by having "solved an equation"
 * for the chopper's voltage (type 3).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "driver.h"

/* The microcomputer's acceleration limits on its set point (km/h per s): the
 * FUDS climbs at up to 5.3 and falls at up to 5.3, so these only cut steps. */
#define MICRO_ACCEL_KMH_S 6.0
#define MICRO_DECEL_KMH_S 9.0

/* The microcomputer's stored data: the acceleration each state of its stage
 * gives on a level road, every TABLE_STEP_KMH from rest; for the chopper,
 * TABLE_LEVELS voltages from off to full. */
#define TABLE_STEP_KMH 2.0
#define TABLE_BINS 64
#define TABLE_LEVELS 33
/* Its velocity feedback: the acceleration asked is the set point's climb and
 * the error over MICRO_TRACK_S, the error's integral over
 * MICRO_TRACK_S * MICRO_RESET_S. */
#define MICRO_TRACK_S 1.5
#define MICRO_RESET_S 6.0
/* A step stage's off and steps fit the table's rows. */
_Static_assert(SIM_MAX_STEPS + 1 <= TABLE_LEVELS, "a step stage has more states than rows");

struct micro {
    double v_set;                    /* rate-limited set point, km/h */
    double v_set_rate;               /* its climb, km/h per s */
    double v_set_t;
    double integral;                 /* the error's integral, km/h s */
    /* km/h per s by state (0 off) or chopper voltage, and speed bin */
    int table_rows;
    double table_v[TABLE_LEVELS];    /* the chopper's voltage of each row */
    double table[TABLE_LEVELS][TABLE_BINS];
};

/* The micro's table, made as it takes the wheel (the test bed's EPROM held
 * it): one increment of each state, or chopper voltage, from each speed. */
static enum sim_status table_build(struct micro *m, struct sim *s)
{
    int steps = sim_stage_steps(sim_get_config(s));
    struct sim_state now;

    sim_get_state(s, &now);
    /* A row a state, off and the steps; or levels of a continuous voltage. */
    m->table_rows = steps > 0 ? steps + 1 : TABLE_LEVELS;
    for (int k = 0; k < m->table_rows; k++) {
        struct sim_command cmd = { k, 0.0, 0.0, 0 };

        if (steps == 0) {
            m->table_v[k] = now.motor_v_max * k / (TABLE_LEVELS - 1);
            cmd.step = 0;
            cmd.motor_v = m->table_v[k];
        }

        for (int j = 0; j < TABLE_BINS; j++) {
            enum sim_status st = sim_probe_accel(s, j * TABLE_STEP_KMH, &cmd, 1.0 / SIM_SAMPLE_HZ,
                                                 &m->table[k][j]);

            if (st != SIM_OK)
                return st;
        }
    }
    return SIM_OK;
}

/* Every row's acceleration at speed v, between the table's speeds (evenly
 * spaced, so the bin is found by division, not searched), held at its ends. */
static void table_column(const struct micro *m, double v_kmh, double *accel)
{
    double x = fmax(v_kmh, 0.0) / TABLE_STEP_KMH;
    int j = (int)x;

    for (int k = 0; k < m->table_rows; k++)
        accel[k] = j >= TABLE_BINS - 1
                       ? m->table[k][TABLE_BINS - 1]
                       : m->table[k][j] + (x - j) * (m->table[k][j + 1] - m->table[k][j]);
}

/* Each type brings its stage: 3 states (a contactor controller), 6 (the
 * five battery-switching steps and off), 256 (an 8-bit chopper). */
static int micro_states(int variant, int requested)
{
    static const int states[4] = { 0, 3, 6, 256 };

    return variant >= 1 && variant <= 3 ? states[variant] : requested;
}

static enum sim_status micro_create(struct sim_driver *d, struct sim *s)
{
    struct micro *m = calloc(1, sizeof *m);

    if (m == NULL)
        return SIM_ENOMEM;
    d->self = m;
    m->v_set = sim_speed_kmh(s);
    m->v_set_t = sim_time(s);
    return table_build(m, s);
}

/* The set point the microcomputer follows: the schedule's speed a sample
 * ahead, through the acceleration limits. */
static double set_point(struct micro *m, double interval_s, const struct sim *s,
                        const struct sim_state *st)
{
    double want = sim_schedule_speed_kmh(sim_get_schedule(s), st->t_s + interval_s);
    double dt = st->t_s - m->v_set_t;

    if (dt > 0.0) {
        double next = driver_clamp(want, m->v_set - MICRO_DECEL_KMH_S * dt,
                                   m->v_set + MICRO_ACCEL_KMH_S * dt);

        m->v_set_rate = (next - m->v_set) / dt;
        m->v_set = next;
    }
    m->v_set_t = st->t_s;
    return m->v_set;
}

/* The velocity feedback, the same for the three types: the acceleration
 * that brings the speed (error e) to the set point. */
static double micro_want(const struct micro *m, double e)
{
    return m->v_set_rate + (e + m->integral / MICRO_RESET_S) / MICRO_TRACK_S;
}

/* The error's integral, after the want was formed from it: it stands still
 * while the stage cannot give what is asked (past its first or last row at
 * the speed now, or the last increment at its current or voltage limit: the
 * table is of a level road and the pack as it was) and empties when the set
 * point falls, so it cannot wind up. */
static void micro_integrate(struct micro *m, double interval_s, const struct sim_state *st,
                            const double *accel, double e, double want)
{
    bool stuck = ((want >= accel[m->table_rows - 1] || st->limited) && e > 0.0)
                 || (want <= accel[0] && e < 0.0);

    if (m->v_set_rate < -0.5)
        m->integral = 0.0;
    else if (!stuck)
        m->integral = driver_clamp(m->integral + e * interval_s, -20.0, 20.0);
}

/* Types 1 and 2 (the report: "stored data and a subsequent table look up"):
 * off if coasting gives the want, else the lowest state that gives at least
 * it (the top if none does).  A coarse stage then alternates a state that
 * gives too much with off, held by the contactor dwell; taking the nearest
 * state instead would leave the car at rest while the set point climbs, the
 * first step's surge from rest being far from any want. */
static int micro_table_state(const struct micro *m, const double *accel, double want)
{
    if (want <= accel[0])
        return 0;
    for (int k = 1; k < m->table_rows; k++) {
        if (accel[k] >= want)
            return k;
    }
    return m->table_rows - 1;
}

/* Type 3 ("solved an equation"): the chopper voltage whose acceleration at
 * the speed now is the want, between the table's voltages (the acceleration
 * rises with the voltage). */
static double micro_chopper_v(const struct micro *m, const double *accel, double want)
{
    if (want <= accel[0])
        return 0.0;
    for (int k = 1; k < m->table_rows; k++) {
        if (want <= accel[k])
            return m->table_v[k - 1] + (want - accel[k - 1]) / fmax(accel[k] - accel[k - 1], 1e-9)
                                           * (m->table_v[k] - m->table_v[k - 1]);
    }
    return m->table_v[m->table_rows - 1];
}

static enum sim_status micro_sample(struct sim_driver *d, const struct sim *s,
                                    const struct sim_state *st, struct driver_ask *ask)
{
    struct micro *m = d->self;
    double accel[TABLE_LEVELS], set, e, want;

    set = set_point(m, d->interval_s, s, st);
    e = set - st->speed_kmh;
    want = micro_want(m, e);
    table_column(m, st->speed_kmh, accel);
    micro_integrate(m, d->interval_s, st, accel, e, want);
    if (sim_stage_steps(sim_get_config(s)) > 0) {
        ask->state = micro_table_state(m, accel, want);   /* the table names the state */
        ask->brake = driver_brake_for(ask->state > 0, st->speed_kmh, set);
    } else {
        ask->motor_v = micro_chopper_v(m, accel, want);
        ask->brake = driver_brake_for(ask->motor_v > 0.0, st->speed_kmh, set);
    }
    return SIM_OK;
}

static void micro_describe(const struct sim_driver_spec *spec, char *out, size_t n)
{
    snprintf(out, n, "micro %d", spec->variant);
}

static const struct sim_driver_ops micro_ops = {
    .states = micro_states,
    .create = micro_create,
    .sample = micro_sample,
    .describe = micro_describe,
    .free = free,
};

const struct sim_driver_class driver_micro_class = {
    .name = "micro",
    .title = "the microcomputer",
    .variant_word = "type",
    .variant_min = 1,
    .variant_max = 3,
    .shown = { 1, 2, 3 },
    .key = 'c',
    .key_label = "micro",
    .compare = SIM_COMPARE_STAGES,
    .ops = &micro_ops,
};
