/*
 * motor_kinds.c - the table of motor kinds: the only file that names every
 * kind.  A kind's file (motor_NAME.c, defining motor_NAME_kind) calls
 * motor.c's helpers and never this table, so the table, the kinds and the
 * helpers form no cycle.
 */
#include "kind_table.h"
#include "sim.h"

extern const struct sim_motor_kind motor_series_kind, motor_shunt_kind, motor_pm_kind;

/* In the order the deck's messages and evsim-deck(5) list them; the first
 * is a new configuration's until a deck names one. */
static const struct sim_motor_kind *const kinds[] = {
    &motor_series_kind,
    &motor_shunt_kind,
    &motor_pm_kind,
};

KIND_TABLE_LOOKUPS(sim_motor_kind, kinds)
