/*
 * fault.h - programming errors in the core (not bad input, which goes back
 * as a status): SIM_ASSERT tells the front end's hook (sim_set_assert_hook)
 * what failed and where, then aborts.  The core itself never prints.
 */
#ifndef EVSIM_FAULT_H
#define EVSIM_FAULT_H

#define SIM_ASSERT(cond)                                                                          \
    do {                                                                                          \
        if (!(cond))                                                                              \
            fault_assert(#cond, __FILE__, __LINE__);                                              \
    } while (0)

/* The hook, then abort(). */
_Noreturn void fault_assert(const char *cond, const char *file, int line);

#endif
