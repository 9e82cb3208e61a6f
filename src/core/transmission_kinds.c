/*
 * transmission_kinds.c - the table of transmission kinds: the only file that
 * names every kind.  A kind's file (gearbox.c, cvt.c) calls transmission.c's
 * fits and the power balance's helpers and never this table, so the table,
 * the kinds and the helpers form no cycle.
 */
#include "kind_table.h"
#include "sim.h"

extern const struct sim_transmission_kind transmission_gearbox_kind, transmission_cvt_kind,
    transmission_single_kind;

/* In the order the deck's messages and evsim-deck(5) list them; the first
 * is a new configuration's until a deck names one. */
static const struct sim_transmission_kind *const kinds[] = {
    &transmission_gearbox_kind,
    &transmission_cvt_kind,
    &transmission_single_kind,
};

KIND_TABLE_LOOKUPS(sim_transmission_kind, kinds)
