/*
 * stage.h - what every kind of power stage does (report ch. II-IV, Eq 44-47,
 * Table IV): the operations of a kind (stage_step.c, stage_chopper.c; the
 * table is stage_kinds.c's), which the power balance, the engine's
 * accounting and the drivers call instead of asking which kind it is.
 */
#ifndef EVSIM_STAGE_H
#define EVSIM_STAGE_H

#include <stdbool.h>
#include <stddef.h>

#include "controller.h"
#include "deck_keys.h"
#include "model.h"
#include "powertrain.h"
#include "sim.h"

/* What a kind of power stage does.  Every operation is set. */
struct sim_stage_ops {
    /* Its own deck keys are read when this holds (deck_keys.c). */
    enum deck_when keys;
    /* sim_stage_steps: the states a driver picks by number beyond off. */
    int (*steps)(const struct sim_controller *c);
    /* The source resistance with the whole pack on the motor, as the deck
     * gives it (25 C, the deck's battery mass), ohm: the pack Table IV's
     * stages are built from. */
    double (*pack_ohm)(const struct sim_controller *c);
    /* ... and as the run has it (at T and BM, Eq 54-58). */
    double (*pack_ohm_now)(const struct model *m);
    /* The most motor voltage it gives at rest from no-load pack voltage vb0, V. */
    double (*max_motor_v)(const struct model *m, double vb0);
    /* Backward-facing: the motor point for t->p_req_w (or the held state,
     * inc->hold_step, or saturation) into t->ctl and t->p_motor_w; true if
     * it falls short at its most, where an engaged engine helps. */
    bool (*backward)(struct pt_increment *inc, struct pt_trial *t);
    /* Forward-facing: the point inc->cmd asks for; false if it asks nothing. */
    bool (*forward)(struct pt_increment *inc, struct pt_trial *t);
    /* Is the point the most the stage gives (its top step, a limit held)? */
    bool (*at_most)(const struct model *m, const struct ctl_point *pt);
    /* The command as the stage lets it through into *out; true if the
     * current limit held a state back. */
    bool (*command_within)(const struct pt_increment *inc, const struct sim_command *asked,
                           struct sim_command *out);
    /* Physics, backward-facing: would the free choice at trial t (found with
     * inc's state held; came_down: from a higher speed) choose the held state? */
    bool (*hold_stands)(const struct pt_increment *inc, const struct pt_trial *t,
                        bool came_down);
    /* The pack current the 1983 listing charges for the point, A. */
    double (*listing_pack_a)(const struct model *m, const struct ctl_point *pt);
    /* Regeneration (docs/design.md §17.5): the share of the trial's braking
     * the motor takes into t->regen_*; braking_w is the braking power at
     * the wheels.  A stage that does not regenerate leaves them 0. */
    void (*regenerate)(struct pt_increment *inc, struct pt_trial *t, double braking_w);
    /* The point's I^2 R in the pack and its network, and the stage's own
     * loss, W, at pack current i_b. */
    void (*losses_w)(const struct model *m, const struct ctl_point *pt, double i_b,
                     double *pack_w, double *stage_w);
};

/* The operations a continuous stage (a chopper, an inverter: a voltage or a
 * torque asked, not a state picked) shares: no steps; at its most when a
 * limit holds; a command taken as asked (the stage holds it to its most);
 * no state held, so a hold always stands. */
int stage_continuous_steps(const struct sim_controller *c);
bool stage_continuous_at_most(const struct model *m, const struct ctl_point *pt);
bool stage_continuous_command_within(const struct pt_increment *inc,
                                     const struct sim_command *asked, struct sim_command *out);
bool stage_continuous_hold_stands(const struct pt_increment *inc, const struct pt_trial *t,
                                  bool came_down);

/* Table IV's stages are these two kinds. */
extern const struct sim_stage_kind stage_step_kind, stage_chopper_kind;

#endif
