/*
 * config.h - what a valid configuration is: the ranges of deck_keys.c, when
 * each key applies, and the relations between keys; shared by decks, card
 * decks and configurations built in code.
 */
#ifndef EVSIM_CONFIG_H
#define EVSIM_CONFIG_H

#include <stdbool.h>
#include <stddef.h>

#include "deck_keys.h"
#include "sim.h"

/* Is v inside key k's range? */
bool config_in_range(const struct deck_key *k, double v);

/* k's range in words, e.g. "more than 0 and at most 2000 kW". */
void config_range_text(const struct deck_key *k, char *buf, size_t size);

/* The choice key that decides `when`, or NULL (always, or the [hybrid] section). */
const struct deck_key *config_when_key(enum deck_when when);

/* Does `when` hold for cfg? */
bool config_when_holds(const struct sim_config *cfg, enum deck_when when);

/* `when` in words, with what cfg has instead: "[transmission] type = cvt (it is gears)". */
void config_when_text(const struct sim_config *cfg, enum deck_when when, char *buf, size_t size);

/* Reports a problem with key k. */
typedef void (*config_report_fn)(void *ctx, const struct deck_key *k, const char *text);

/* The relations between keys that each key alone cannot show: gear order and
 * shift band, ascending map axes, the hybrid's gear, a shunt motor's no-load
 * speed.  Every problem goes to report(). */
void config_check(const struct sim_config *cfg, config_report_fn report, void *ctx);

#endif
