/* fixtures.h - the reference vehicle for the unit tests, from the built-in testbed.deck. */
#ifndef EVSIM_FIXTURES_H
#define EVSIM_FIXTURES_H

#include "model.h"
#include "sim.h"

/* Parse the built-in deck `name` (e.g. "testbed.deck"); fails the test if it
 * does not parse. */
void fixture_config(const char *name, struct sim_config *cfg);

/* Build the models of the built-in deck `name` in the given mode. */
void fixture_model(const char *name, enum sim_compat compat, struct model *m);

#endif
