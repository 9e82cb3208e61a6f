/*
 * driver.c - who decides the command (report ch. IV-V, SPEC §10): a simulated
 * human operator, the microcomputer controllers of types 1-3, and the LQR
 * set-point regulator, each realised by the power stage in use.
 *
 * The operator and the LQR form a motor-voltage demand and a brake, and the
 * stage turns the demand into a state: the nearest of off and the steps at
 * their no-load voltages, or a chopper voltage, in 255 levels for the 8-bit
 * stage.  The microcomputer asks for an acceleration and meets it from its
 * table of what each state gives: a state (types 1, 2) or a voltage (type 3).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim.h"

/* The microcomputer's acceleration limits on its set point (km/h per s): the
 * FUDS climbs at up to 5.3 and falls at up to 5.3, so these only cut steps. */
#define MICRO_ACCEL_KMH_S 6.0
#define MICRO_DECEL_KMH_S 9.0

/* Eq 67-68's steady state of the reduced plant: motor volts per km/h. */
#define HOLD_V_PER_KMH (1.0 / 1.26)

/* A contactor (relay) stage holds a state at least this long before it
 * switches again: relays are not switched 8 times a second. */
#define CONTACTOR_DWELL_S 0.5

/* The automated drivers brake when they are this much faster than their
 * set point with nothing asked of the motor, and fully this much further on. */
#define BRAKE_DEAD_KMH 1.0
#define BRAKE_FULL_KMH 6.0

/* The operator (documented in evsim(1)): sees the speed as it was this long
 * ago, aims at the schedule this far ahead, moves the pedal at most this
 * often and in notches; errors within the band are let be. */
#define OPERATOR_DELAY_S 0.8
#define OPERATOR_PREVIEW_S 1.5
#define OPERATOR_INTERVAL_S 1.0
#define OPERATOR_BAND_KMH 1.5
#define OPERATOR_NOTCHES 8           /* of a continuous (chopper) pedal */
#define OPERATOR_HISTORY 64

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

struct sim_driver {
    struct sim_driver_spec spec;
    int states;                      /* 3, 6, 256 or SIM_STAGE_DECK */
    struct sim_command held;
    double held_since;               /* when the held state last changed */
    double next_sample_t;
    double interval_s;
    char name[32];
    /* microcomputer and LQR */
    double v_set;                    /* rate-limited set point, km/h */
    double v_set_rate;               /* its climb, km/h per s */
    double v_set_t;
    double integral;                 /* type 3's integral of the error, km/h s */
    struct sim_lqr lqr;
    /* operator */
    double hist_t[OPERATOR_HISTORY], hist_v[OPERATOR_HISTORY];
    int hist_n, hist_next;
    bool pedal_set;
    double pedal_v;                  /* the pedal's motor voltage */
    /* micro: km/h per s by state (0 off) or chopper voltage, and speed bin */
    int table_rows;
    double table_v[TABLE_LEVELS];    /* the chopper's voltage of each row */
    double table[TABLE_LEVELS][TABLE_BINS];
};

/* The micro's table, made as it takes the wheel (the test bed's EPROM held
 * it): one increment of each state, or chopper voltage, from each speed. */
static enum sim_status table_build(struct sim_driver *d, struct sim *s)
{
    const struct sim_config *c = sim_get_config(s);
    struct sim_state now;

    sim_get_state(s, &now);
    d->table_rows = c->ctl.type == SIM_CTL_STEP ? c->ctl.steps + 1 : TABLE_LEVELS;
    for (int k = 0; k < d->table_rows; k++) {
        struct sim_command cmd = { k, 0.0, 0.0, 0 };

        if (c->ctl.type != SIM_CTL_STEP) {
            d->table_v[k] = now.motor_v_max * k / (TABLE_LEVELS - 1);
            cmd.step = 0;
            cmd.motor_v = d->table_v[k];
        }

        for (int j = 0; j < TABLE_BINS; j++) {
            enum sim_status st = sim_probe_accel(s, j * TABLE_STEP_KMH, &cmd, 1.0 / SIM_SAMPLE_HZ,
                                                 &d->table[k][j]);

            if (st != SIM_OK)
                return st;
        }
    }
    return SIM_OK;
}

/* Every row's acceleration at speed v, between the table's speeds (evenly
 * spaced, so the bin is found by division, not searched), held at its ends. */
static void table_column(const struct sim_driver *d, double v_kmh, double *accel)
{
    double x = fmax(v_kmh, 0.0) / TABLE_STEP_KMH;
    int j = (int)x;

    for (int k = 0; k < d->table_rows; k++)
        accel[k] = j >= TABLE_BINS - 1
                       ? d->table[k][TABLE_BINS - 1]
                       : d->table[k][j] + (x - j) * (d->table[k][j + 1] - d->table[k][j]);
}

int sim_driver_states(const struct sim_driver_spec *spec, int requested)
{
    static const int micro_states[4] = { 0, 3, 6, 256 };

    if (spec->kind == SIM_DRIVER_MICRO && spec->micro_type >= 1 && spec->micro_type <= 3)
        return micro_states[spec->micro_type];
    /* The report ran its regulators on the 8-bit stage (ch. V). */
    if (spec->kind == SIM_DRIVER_LQR && requested == SIM_STAGE_DECK)
        return 256;
    return requested;
}

enum sim_status sim_driver_create(const struct sim_driver_spec *spec, struct sim *s,
                                  int states, struct sim_driver **out)
{
    struct sim_driver *d;
    enum sim_status st;

    if ((spec->kind == SIM_DRIVER_MICRO && (spec->micro_type < 1 || spec->micro_type > 3))
        || (spec->kind == SIM_DRIVER_LQR && (spec->lqr_case < 1 || spec->lqr_case > 8))
        || (states != SIM_STAGE_DECK && states != 3 && states != 6 && states != 256))
        return SIM_EDECK;
    d = calloc(1, sizeof *d);
    if (d == NULL)
        return SIM_ENOMEM;
    d->spec = *spec;
    d->states = states;
    d->held.clutch = -1;
    d->interval_s = spec->kind == SIM_DRIVER_OPERATOR ? OPERATOR_INTERVAL_S : 1.0 / SIM_SAMPLE_HZ;
    d->next_sample_t = sim_time(s);
    d->v_set = sim_speed_kmh(s);
    d->v_set_t = sim_time(s);
    switch (spec->kind) {
    case SIM_DRIVER_OPERATOR:
        snprintf(d->name, sizeof d->name, "operator");
        break;
    case SIM_DRIVER_MICRO:
        snprintf(d->name, sizeof d->name, "micro %d", spec->micro_type);
        if ((st = table_build(d, s)) != SIM_OK) {
            free(d);
            return st;
        }
        break;
    case SIM_DRIVER_LQR:
        snprintf(d->name, sizeof d->name, "LQR case %d", spec->lqr_case);
        if (sim_lqr_case(spec->lqr_case, &d->lqr) != SIM_OK) {
            free(d);
            return SIM_ENUMERIC;
        }
        break;
    }
    *out = d;
    return SIM_OK;
}

void sim_driver_free(struct sim_driver *d)
{
    free(d);
}

const char *sim_driver_name(const struct sim_driver *d)
{
    return d->name;
}

/* The power stage's states as no-load motor voltages: [0] off. */
static int stage_voltages(const struct sim_config *c, const struct sim_state *st, double *v)
{
    if (c->ctl.type != SIM_CTL_STEP)
        return 0;
    v[0] = 0.0;
    for (int i = 0; i < c->ctl.steps; i++)
        v[i + 1] = c->ctl.fractions[i] * st->pack_v;
    return c->ctl.steps + 1;
}

static double clamp(double v, double lo, double hi)
{
    return v < lo ? lo : v > hi ? hi : v;
}

/* The brake of the automated drivers: faster than the set point with
 * nothing asked of the motor. */
static double brake_for(bool motor_asked, double speed_kmh, double set_kmh)
{
    double over = speed_kmh - set_kmh - BRAKE_DEAD_KMH;

    return !motor_asked && over > 0.0 ? clamp(over / BRAKE_FULL_KMH, 0.0, 1.0) : 0.0;
}

/* The power stage realises a motor-voltage demand. */
static void realize(const struct sim_driver *d, const struct sim_config *c,
                    const struct sim_state *st, double demand_v, double brake,
                    struct sim_command *cmd)
{
    double v[SIM_MAX_STEPS + 1];
    int n = stage_voltages(c, st, v);

    cmd->clutch = -1;
    cmd->brake = clamp(brake, 0.0, 1.0);
    cmd->step = 0;
    cmd->motor_v = 0.0;
    if (n == 0) {
        double vmax = st->motor_v_max, want = clamp(demand_v, 0.0, vmax);

        if (d->states == 256 && vmax > 0.0)
            want = round(want / vmax * 255.0) / 255.0 * vmax;
        cmd->motor_v = want;
        return;
    }
    for (int i = 1; i < n; i++) {
        if (fabs(v[i] - demand_v) < fabs(v[cmd->step] - demand_v))
            cmd->step = i;
    }
}

/* A step stage's state, as the micro's table names it. */
static void realize_step(int step, double brake, struct sim_command *cmd)
{
    cmd->clutch = -1;
    cmd->brake = clamp(brake, 0.0, 1.0);
    cmd->step = step;
    cmd->motor_v = 0.0;
}

/* The set point the microcomputer and the LQR follow: the schedule's speed
 * now, through the acceleration limits. */
static double set_point(struct sim_driver *d, const struct sim *s, const struct sim_state *st)
{
    double want = sim_schedule_speed_kmh(sim_get_schedule(s), st->t_s + d->interval_s);
    double dt = st->t_s - d->v_set_t;

    if (dt > 0.0) {
        double next = clamp(want, d->v_set - MICRO_DECEL_KMH_S * dt,
                            d->v_set + MICRO_ACCEL_KMH_S * dt);

        d->v_set_rate = (next - d->v_set) / dt;
        d->v_set = next;
    }
    d->v_set_t = st->t_s;
    return d->v_set;
}

/* The microcomputer's velocity feedback, the same for the three types: the
 * acceleration that brings the speed (error e) to the set point. */
static double micro_want(const struct sim_driver *d, double e)
{
    return d->v_set_rate + (e + d->integral / MICRO_RESET_S) / MICRO_TRACK_S;
}

/* The error's integral, after the want was formed from it: it stands still
 * while the stage cannot give what is asked (past its first or last row at
 * the speed now, or the last increment at its current or voltage limit: the
 * table is of a level road and the pack as it was) and empties when the set
 * point falls, so it cannot wind up. */
static void micro_integrate(struct sim_driver *d, const struct sim_state *st, const double *accel,
                            double e, double want)
{
    bool stuck = ((want >= accel[d->table_rows - 1] || st->limited) && e > 0.0)
                 || (want <= accel[0] && e < 0.0);

    if (d->v_set_rate < -0.5)
        d->integral = 0.0;
    else if (!stuck)
        d->integral = clamp(d->integral + e * d->interval_s, -20.0, 20.0);
}

/* Types 1 and 2 (the report: "stored data and a subsequent table look up"):
 * off if coasting gives the want, else the lowest state that gives at least
 * it (the top if none does).  A coarse stage then alternates a state that
 * gives too much with off, held by the contactor dwell; taking the nearest
 * state instead would leave the car at rest while the set point climbs, the
 * first step's surge from rest being far from any want. */
static int micro_table_state(const struct sim_driver *d, const double *accel, double want)
{
    if (want <= accel[0])
        return 0;
    for (int k = 1; k < d->table_rows; k++) {
        if (accel[k] >= want)
            return k;
    }
    return d->table_rows - 1;
}

/* Type 3 ("solved an equation"): the chopper voltage whose acceleration at
 * the speed now is the want, between the table's voltages (the acceleration
 * rises with the voltage). */
static double micro_chopper_v(const struct sim_driver *d, const double *accel, double want)
{
    if (want <= accel[0])
        return 0.0;
    for (int k = 1; k < d->table_rows; k++) {
        if (want <= accel[k])
            return d->table_v[k - 1] + (want - accel[k - 1]) / fmax(accel[k] - accel[k - 1], 1e-9)
                                           * (d->table_v[k] - d->table_v[k - 1]);
    }
    return d->table_v[d->table_rows - 1];
}

/* Eq 64 sampled at 8 Hz: V_c = -K1 x1 - K2 x2 + K3* v_as / 7.56 with x2 the
 * measured speed.  The motor-voltage loop's pole (-57 to -61 s^-1, Table VI)
 * settles within one 1/8 s sample (e^-7 < 0.001), so x1 is taken settled at
 * 6 V_c (Eq 60's first row): V_c = (K3* v_as / 7.56 - K2 x2) / (1 + 6 K1).
 * (Holding V_c over the sample against the continuous x1 would make that
 * fast loop unstable at 8 Hz; feeding back the measured motor voltage would
 * not do either, since a series motor at low speed needs far more voltage
 * than the reduced model's x1 = x2 / 1.26.)  The stage applies x1 = 6 V_c. */
static double lqr_demand(struct sim_driver *d, const struct sim *s, const struct sim_state *st,
                         double *v_as)
{
    double u;

    *v_as = sim_schedule_speed_kmh(sim_get_schedule(s), st->t_s + d->interval_s);
    u = (d->lqr.k3 * *v_as / 7.56 - d->lqr.kx2 * st->speed_kmh) / (1.0 + 6.0 * d->lqr.kx1);
    return 6.0 * fmax(u, 0.0);   /* the power stage gives no negative voltage */
}

/* The operator's memory of the speed, kept every increment. */
static void operator_remember(struct sim_driver *d, const struct sim_state *st)
{
    d->hist_t[d->hist_next] = st->t_s;
    d->hist_v[d->hist_next] = st->speed_kmh;
    d->hist_next = (d->hist_next + 1) % OPERATOR_HISTORY;
    if (d->hist_n < OPERATOR_HISTORY)
        d->hist_n++;
}

/* The speed the operator sees: as it was OPERATOR_DELAY_S ago. */
static double operator_sees(const struct sim_driver *d, const struct sim_state *st)
{
    double when = st->t_s - OPERATOR_DELAY_S, seen = st->speed_kmh;

    for (int i = 0; i < d->hist_n; i++) {
        int k = (d->hist_next - 1 - i + 2 * OPERATOR_HISTORY) % OPERATOR_HISTORY;

        seen = d->hist_v[k];
        if (d->hist_t[k] <= when)
            break;
    }
    return seen;
}

/* The operator, once a second, sets the pedal for the speed the trace shows
 * ahead: the voltage that would hold it, and more by 4 V per km/h it is short
 * of the speed seen; a pedal of eighths on a chopper, the states of a step
 * stage; the brake for a stop ahead or when well over the speed. */
static double operator_demand(struct sim_driver *d, const struct sim *s, const struct sim_state *st,
                              const struct sim_config *c, double *brake)
{
    double target = sim_schedule_speed_kmh(sim_get_schedule(s), st->t_s + OPERATOR_PREVIEW_S);
    double seen = operator_sees(d, st), e = target - seen, v[SIM_MAX_STEPS + 1];
    double want = HOLD_V_PER_KMH * target + 4.0 * e;
    int n = stage_voltages(c, st, v);

    *brake = 0.0;
    if (e < -3.0 * OPERATOR_BAND_KMH || (target < 1.0 && seen > 1.0)) {
        *brake = clamp(fmax(-e, seen - target) / 15.0, 0.1, 1.0);
        return 0.0;
    }
    if (fabs(e) < OPERATOR_BAND_KMH && d->pedal_set)
        return d->pedal_v;   /* close enough: the foot stays where it is */
    d->pedal_set = true;
    if (n > 0) {
        int k = 0;

        for (int i = 1; i < n; i++) {
            if (fabs(v[i] - want) < fabs(v[k] - want))
                k = i;
        }
        d->pedal_v = v[k];
    } else {
        double notch = st->motor_v_max / OPERATOR_NOTCHES;

        d->pedal_v = clamp(round(want / notch), 0, OPERATOR_NOTCHES) * notch;
    }
    return d->pedal_v;
}

void sim_driver_command(struct sim_driver *d, const struct sim *s, struct sim_command *cmd)
{
    const struct sim_config *c = sim_get_config(s);
    struct sim_state st;
    double demand = 0.0;

    sim_get_state(s, &st);
    if (d->spec.kind == SIM_DRIVER_OPERATOR)
        operator_remember(d, &st);
    if (st.t_s + 1e-9 >= d->next_sample_t) {
        double brake = 0.0, set;
        int table_step = -1;

        switch (d->spec.kind) {
        case SIM_DRIVER_OPERATOR:
            demand = operator_demand(d, s, &st, c, &brake);
            break;
        case SIM_DRIVER_MICRO: {
            double accel[TABLE_LEVELS], e, want;

            set = set_point(d, s, &st);
            e = set - st.speed_kmh;
            want = micro_want(d, e);
            table_column(d, st.speed_kmh, accel);
            micro_integrate(d, &st, accel, e, want);
            if (c->ctl.type == SIM_CTL_STEP) {
                table_step = micro_table_state(d, accel, want);
                brake = brake_for(table_step > 0, st.speed_kmh, set);
            } else {
                demand = micro_chopper_v(d, accel, want);
                brake = brake_for(demand > 0.0, st.speed_kmh, set);
            }
            break;
        }
        default:
            demand = lqr_demand(d, s, &st, &set);
            /* Below the voltage that holds the set point (Eq 67) it asks to
             * slow down. */
            brake = brake_for(demand > HOLD_V_PER_KMH * set, st.speed_kmh, set);
            break;
        }
        {
            struct sim_command next;

            if (table_step >= 0)
                realize_step(table_step, brake, &next);   /* the table names the state */
            else
                realize(d, c, &st, demand, brake, &next);
            /* A step stage's contactors keep their state for the dwell time;
             * the brake and a chopper answer at once. */
            if (c->ctl.type == SIM_CTL_STEP && next.step != d->held.step
                && st.t_s - d->held_since < CONTACTOR_DWELL_S - 1e-9)
                next.step = d->held.step;
            /* Never the brake against the motor: a contactor state held on
             * keeps the brake off, and the brake takes the chopper off. */
            if (next.step > 0)
                next.brake = 0.0;
            else if (next.brake > 0.0)
                next.motor_v = 0.0;
            if (next.step != d->held.step || next.motor_v != d->held.motor_v)
                d->held_since = st.t_s;
            d->held = next;
        }
        while (d->next_sample_t <= st.t_s + 1e-9)
            d->next_sample_t += d->interval_s;
    }
    *cmd = d->held;
}
