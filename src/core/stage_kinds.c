/*
 * stage_kinds.c - the table of power-stage kinds: the only file that names
 * every kind.  A kind's file (stage_NAME.c, defining stage_NAME_kind) calls
 * the controller's and the power balance's helpers and never this table, so
 * the table, the kinds and the helpers form no cycle.
 */
#include "kind_table.h"
#include "sim.h"

extern const struct sim_stage_kind stage_step_kind, stage_chopper_kind, stage_inverter_kind;

/* In the order the deck's messages and evsim-deck(5) list them; the first
 * is a new configuration's until a deck names one. */
static const struct sim_stage_kind *const kinds[] = {
    &stage_step_kind,
    &stage_chopper_kind,
    &stage_inverter_kind,
};

KIND_TABLE_LOOKUPS(sim_stage_kind, kinds)
