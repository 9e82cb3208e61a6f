/*
 * powertrain.h - the power balance of one increment at a trial terminal speed
 * (report ch. III, Fig 9): road load, then axle and transmission efficiency,
 * then the controller and motor, then the hybrid engine.  Backward-facing the
 * power needed picks the controller's step; forward-facing a command does.
 */
#ifndef EVSIM_POWERTRAIN_H
#define EVSIM_POWERTRAIN_H

#include <stdbool.h>

#include "controller.h"
#include "model.h"
#include "roadload.h"

/* What holds for the whole increment. */
struct pt_increment {
    struct model *m;
    double v0_ms;                 /* speed at the start */
    double dt_s;
    double vb0;                   /* no-load pack voltage from the discharge so far */
    double v1_v;                  /* the pack's RC-pair voltage at the start, V */
    double df;                    /* the discharge fraction at the start */
    double ah_drawn;              /* the charge drawn so far (reckoned Ah), the most that
                                     regeneration can give back */
    struct roadload_way way;      /* the grade where the car is and the wind now */
    int gear;                     /* gear to shift from, 0-based (1983: each trial's) */
    bool engaged;                 /* hybrid engine engaged (default mode: for the increment) */
    const struct sim_command *cmd;   /* forward-facing command, or NULL */
    double brake_n;               /* service brake force, N */
    /* What a trial may not change (the physics holds the gear, the step or
     * the saturation chosen at the scheduled speed while it finds the
     * terminal speed, so the balance is continuous in it); -1 or false: free. */
    int hold_gear;
    int hold_step;
    bool hold_saturated;          /* chopper at its most, engine at its most */
    bool hold_engine_off;         /* the motor alone has too much: the engine stays out */
    int status;                   /* first GSL failure met, 0 if none */
};

/* One trial terminal speed. */
struct pt_trial {
    double v1_kmh;
    double vbar_ms;               /* (v0 + v1) / 2 */
    int gear;                     /* 0-based; -1 with a CVT */
    double mcf;                   /* Eq 19 in that gear */
    struct roadload rl;
    double demand_w;              /* road-load power plus the brake's, at the wheels */
    double eta_a, eta_t;          /* axle and transmission efficiency, % */
    double rpm;                   /* motor speed */
    bool drawn;                   /* the motor draws from the battery */
    double p_req_w;               /* shaft power the demand needs; minus the regeneration
                                     power while decelerating */
    double p_motor_w;             /* motor shaft output */
    double p_engine_w;            /* engine output at the shaft */
    double regen_w;               /* power reaching the motor while decelerating */
    /* Regeneration (docs/design.md §17.5): what the motor takes of the
     * braking, as its stage lets it; 0 for a stage that does not. */
    double regen_shaft_w;         /* shaft power the motor takes, W (>= 0) */
    double regen_ac_w;            /* the electrical power it gives the inverter, W (>= 0) */
    double regen_pack_w;          /* power into the pack at its terminals, W (<= 0) */
    double regen_a;               /* the pack current it makes, A (<= 0) */
    bool engine_on;
    struct ctl_point ctl;         /* valid when drawn */
};

/* Backward-facing: the power at v1 and what the controller gives for it. */
void pt_trial_backward(struct pt_increment *inc, double v1_kmh, struct pt_trial *t);

/* Forward-facing: the power at v1 and what inc->cmd gives. */
void pt_trial_forward(struct pt_increment *inc, double v1_kmh, struct pt_trial *t);

/* Shaft power available less shaft power required: the increment's terminal
 * speed is where this is zero.  Positive when nothing is drawn while
 * decelerating (any power would do). */
double pt_balance(const struct pt_trial *t);

/* d(shaft power required)/d(v1), W per km/h, from the trial's own forces:
 * the inertial term M MCF v-bar / dt and half the force (Eq 6-12).  The
 * motor's own fall of power with speed is left out, so a Newton step with it
 * overshoots the crossing a little and brackets it. */
double pt_required_slope(const struct pt_increment *inc, const struct pt_trial *t);

/* Which gear is the highest the increment may use. */
int pt_top_gear(const struct model *m, bool engaged);

#endif
