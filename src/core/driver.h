/*
 * driver.h - what every driver shares (report ch. IV-V, docs/design.md §10): the class's
 * functions, the sampling frame driver.c runs them in, and the power stage
 * that turns what a driver asks into a command.  One driver a file:
 * driver_operator.c, driver_micro.c, driver_lqr.c, driver_lua.c,
 * driver_exec.c; the table is driver_classes.c's.
 */
#ifndef EVSIM_DRIVER_H
#define EVSIM_DRIVER_H

#include <stdbool.h>
#include <stddef.h>

#include "sim.h"

/* Eq 67-68's steady state of the reduced plant: motor volts per km/h. */
#define DRIVER_HOLD_V_PER_KMH (1.0 / 1.26)

/* What a driver asks of the power stage at a sample. */
struct driver_ask {
    double motor_v;                  /* a motor voltage, V: the stage's nearest state, or the
                                        chopper's voltage (in 255 levels on the 8-bit stage) */
    int state;                       /* or, if >= 0, a step stage's state by number (0 off) */
    double brake;                    /* 0 (off) to 1 */
};

/* The frame each driver runs in: the sampling clock, the command held
 * between samples and the contactors' dwell. */
struct sim_driver {
    struct sim_driver_spec spec;     /* spec.cls its class */
    void *self;                      /* the class's own state */
    int states;                      /* 3, 6, 256 or SIM_STAGE_DECK */
    double interval_s;               /* between samples, s: the class sets it */
    struct sim_command held;
    double held_since;               /* when the held state last changed, s */
    double next_sample_t;
    double seen_t, seen_kmh;         /* the speed at the last increment, for its acceleration */
    double accel_kmh_s;              /* over the last increment */
    char name[300];
    struct sim_driver_fault fault;   /* why it failed, for sim_driver_fault */
};

struct sim_driver_ops {
    /* The power stage it works, asked for `requested` (sim_driver_states). */
    int (*states)(int variant, int requested);
    /* Fill d->self and d->interval_s for the vehicle of s as it is now;
     * SIM_EDRIVER with d->fault filled if it cannot start.  On a failure
     * the frame frees d->self as far as it was made. */
    enum sim_status (*create)(struct sim_driver *d, struct sim *s);
    /* Every increment, before any sample (NULL: nothing to watch). */
    void (*watch)(void *self, const struct sim_state *st);
    /* A sample: what to ask of the stage.  SIM_OK, or SIM_EDRIVER with
     * d->fault filled (driver_fail). */
    enum sim_status (*sample)(struct sim_driver *d, const struct sim *s,
                              const struct sim_state *st, struct driver_ask *ask);
    /* The name for showing. */
    void (*describe)(const struct sim_driver_spec *spec, char *out, size_t n);
    /* Its state freed: NULL, or as far as create made it. */
    void (*free)(void *self);
};

/* What a controller of the user's own sees at a sample: the same fields,
 * by the same names, for a Lua script (the table s) and a program (its
 * JSON line); evsim-controller(7) documents them. */
enum driver_view_kind { VIEW_NUMBER, VIEW_BOOL };

struct driver_view_field {
    const char *name;
    enum driver_view_kind kind;
    const char *what;                /* with its unit, for the documentation */
};

#define DRIVER_VIEW_FIELDS 18

extern const struct driver_view_field driver_view_fields[DRIVER_VIEW_FIELDS];

/* The fields' values now, in the order of driver_view_fields. */
void driver_view(const struct sim_driver *d, const struct sim *s, const struct sim_state *st,
                 double *values);

/* The vehicle a controller of the user's own is told of as it starts (Lua's
 * init(deck), a program's first line), the same fields by the same names;
 * evsim-controller(7) documents them. */
struct driver_vehicle {
    double test_mass_kg, rated_kw, max_kw, max_armature_a;
    double max_speed_kmh;            /* the deck's design limit ([vehicle] max_speed_kmh) */
    double top_speed_kmh;            /* the most the car holds on the level at full power,
                                        the hybrid engine engaged as a drive engages it, from
                                        a full pack, km/h */
    double nominal_v, motor_v_max;
    int steps;                       /* the stage's steps (a chopper: 0) */
    const double *step_fractions;    /* [steps], the sim's own */
    const char *schedule;
    double schedule_s;
};

/* The vehicle of s, its top speed found once (a drive at full power on the
 * level); SIM_ENOMEM, or SIM_ENUMERIC if the power balance cannot be solved. */
enum sim_status driver_vehicle_of(struct sim *s, struct driver_vehicle *out);

/* It as one JSON object, {"type": "init", ...} with dt, the time between
 * samples, s; false if n is too short. */
bool driver_vehicle_json(const struct driver_vehicle *v, double dt, char *out, size_t n);

/* A power stage's state for an accelerator of 0-1 and a brake of 0-1, as the
 * operator's pedal is met: the motor voltage of that share of the most. */
void driver_ask_pedal(const struct sim_state *st, double accel, double brake,
                      struct driver_ask *ask);

/* The power stage's states as no-load motor voltages, [0] off; 0 for a
 * chopper, which has a voltage rather than states. */
int driver_stage_voltages(const struct sim_config *c, const struct sim_state *st, double *v);

/* The brake of the automated drivers: faster than the set point with
 * nothing asked of the motor. */
double driver_brake_for(bool motor_asked, double speed_kmh, double set_kmh);

/* v, or lo or hi if it lies beyond one of them. */
double driver_clamp(double v, double lo, double hi);

/* A class's own power stage: the one asked for (the deck's by default). */
int driver_states_asked(int variant, int requested);

/* The driver failed: fill its fault; SIM_EDRIVER. */
enum sim_status driver_fail(struct sim_driver *d, enum sim_fault_kind kind, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

#endif
