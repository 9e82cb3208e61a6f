/* fault.c - the core's assertion hook (fault.h). */
#include <stdlib.h>

#include "fault.h"
#include "sim.h"

static sim_assert_fn hook;

void sim_set_assert_hook(sim_assert_fn fn)
{
    hook = fn;
}

void fault_assert(const char *cond, const char *file, int line)
{
    if (hook != NULL)
        hook(cond, file, line);
    abort();
}
