/* stage_continuous.c - what a continuous power stage's kinds share (stage.h):
 * a chopper and an inverter are asked for a voltage or a torque, not a state. */
#include "stage.h"

int stage_continuous_steps(const struct sim_controller *c)
{
    (void)c;
    return 0;
}

/* At full conduction (or full torque) one of its limits holds. */
bool stage_continuous_at_most(const struct model *m, const struct ctl_point *pt)
{
    (void)m;
    return pt->voltage_limited || pt->current_limited;
}

/* A command past the most is held to it where the stage solves its point. */
bool stage_continuous_command_within(const struct pt_increment *inc,
                                     const struct sim_command *asked, struct sim_command *out)
{
    (void)inc;
    *out = *asked;
    return false;
}

/* It has no states to hold: the point found is its free choice. */
bool stage_continuous_hold_stands(const struct pt_increment *inc, const struct pt_trial *t,
                                  bool came_down)
{
    (void)inc;
    (void)t;
    (void)came_down;
    return true;
}
