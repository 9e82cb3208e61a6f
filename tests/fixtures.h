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

/* The whole of a file of the source tree ($EVSIM_SRCDIR, or .), e.g.
 * "man/evsim-deck.5", NUL-ended; the caller frees it.  Fails the test if it
 * cannot be read. */
char *fixture_source_text(const char *path);

/* A Lua controller of the user's own, "t.lua", running script (the
 * caller's, kept while the driver lives). */
struct sim_driver_spec fixture_lua(const char *script);

/* A Lua script that asks for the full accelerator until t = 10 s, then
 * fails: "the estimator is gone". */
extern const char fixture_lua_failing[];

#endif
