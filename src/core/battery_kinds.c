/*
 * battery_kinds.c - the table of battery kinds: the only file that names
 * every kind.  A kind's file (battery_NAME.c, defining battery_NAME_kind)
 * calls battery.c's fits and never this table, so the table, the kinds and
 * the fits form no cycle.
 */
#include "kind_table.h"
#include "sim.h"

extern const struct sim_battery_kind battery_lead_acid_kind, battery_li_ion_kind;

/* In the order the deck's messages and evsim-deck(5) list them; the first
 * is a deck's when it names none. */
static const struct sim_battery_kind *const kinds[] = {
    &battery_lead_acid_kind,
    &battery_li_ion_kind,
};

KIND_TABLE_LOOKUPS(sim_battery_kind, kinds)
