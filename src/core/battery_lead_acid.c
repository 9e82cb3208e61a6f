/*
 * battery_lead_acid.c - the report's lead-acid pack: six-volt, 29 kg
 * golf-cart modules, its charge reckoned on the report's 72 V, 350 kg pack
 * (report ch. II, Eq 48-58; battery.c holds the fits).
 */
#include "battery.h"
#include "model.h"

/* The listing's VBAT: twelve modules of Eq 57 at no load, scaled to VNOM. */
static double lead_acid_open_circuit_v(const struct model *m, double df)
{
    return battery_pack_noload_v(df, m->cfg.battery.nominal_v);
}

/* Eq 53: the pack current referred to the report's module. */
static double lead_acid_reckoned_a(const struct model *m, double i_b)
{
    return battery_module_current_a(i_b, m->battery_mass_kg, m->cfg.battery.nominal_v);
}

/* Eq 51-52 at the run's temperature. */
static double lead_acid_discharge(const struct model *m, double ah, double t_s, double rate_a)
{
    return battery_discharge_fraction(ah, t_s, rate_a, m->cfg.env.temperature_c);
}

/* Eq 54. */
static double lead_acid_resistance_factor(const struct model *m)
{
    return battery_resistance_factor(m->cfg.env.temperature_c);
}

/* Eq 53 refers the pack to the report's 72 V, 350 kg pack: a pack current
 * I_B loads it like I_B (350/BM)(VNOM/72), so 80 A on the reference module
 * is 80 (BM/350)(72/VNOM) A on this pack. */
static void lead_acid_summary(const struct model *m, struct sim_summary *out)
{
    const struct sim_battery *b = &m->cfg.battery;

    out->pack_voltage_v = battery_pack_noload_v(0.0, b->nominal_v);
    out->pack_capacity_ah = battery_capacity_ah(80.0, m->cfg.env.temperature_c)
                            * (b->mass_kg / BATTERY_NOMINAL_MASS_KG)
                            * (BATTERY_NOMINAL_V / b->nominal_v);
    out->pack_energy_kwh = out->pack_capacity_ah * b->nominal_v / 1000.0;
    out->modules = b->nominal_v / 6.0;
}

static const struct sim_battery_ops lead_acid_ops = {
    .open_circuit_v = lead_acid_open_circuit_v,
    .reckoned_a = lead_acid_reckoned_a,
    .discharge = lead_acid_discharge,
    .resistance_factor = lead_acid_resistance_factor,
    .summary = lead_acid_summary,
};

const struct sim_battery_kind battery_lead_acid_kind = {
    .word = "lead-acid",
    .title = "lead-acid",
    .description = "the report's six-volt, 29 kg lead-acid golf-cart modules, their capacity, "
                   "resistance and voltage scaled with the pack's mass and voltage (Eq 48-58)",
    .card_code = -1,
    .ops = &lead_acid_ops,
};
