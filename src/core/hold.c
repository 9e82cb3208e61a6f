/* hold.c - a vehicle held at one command until a caller has seen enough (sim_hold, sim.h). */
#include "sim.h"

enum sim_status sim_hold(struct sim *s, const struct sim_command *cmd, double dt,
                         sim_enough_fn enough, void *ctx)
{
    struct sim_record r;

    while (!sim_finished(s)) {
        enum sim_status st = sim_step(s, dt, cmd, &r);

        if (st != SIM_OK)
            return st;
        if (enough(ctx, &r))
            break;
    }
    return SIM_OK;
}
