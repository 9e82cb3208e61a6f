/*
 * diag.h - collecting the problems found in a deck as sim_diag records, each
 * with the line, section and key it belongs to.
 */
#ifndef EVSIM_DIAG_H
#define EVSIM_DIAG_H

#include "sim.h"

/* Add a problem; past SIM_MAX_DIAGS it is only counted. */
void diag_add(struct sim_diags *d, int line, const char *section, const char *key,
              const char *fmt, ...) __attribute__((format(printf, 5, 6)));

/* Order the problems by line (stable), so they read like a compiler's. */
void diag_sort(struct sim_diags *d);

#endif
