/*
 * battery_lead_acid.c - the report's lead-acid pack: six-volt, 29 kg
 * golf-cart modules, its charge reckoned on the report's 72 V, 350 kg pack
 * (report ch. II, Eq 48-58; battery.c holds the fits).
 */
#include <math.h>
#include <stdio.h>

#include "battery.h"
#include "model.h"

/* Its two keys are the pack's whole description: a deck must give both
 * (the key table leaves them optional for the kinds that derive them). */
static void lead_acid_check(const struct sim_battery *b, deck_report_fn report, void *ctx)
{
    if (isnan(b->nominal_v))
        report(ctx, "nominal_voltage_v", "missing; expected nominal pack voltage VNOM (V)");
    if (isnan(b->mass_kg))
        report(ctx, "mass_kg", "missing; expected pack mass BM (kg)");
}

/* Nothing to derive: the fits scale from the deck's voltage and mass. */
static void lead_acid_build(struct model *m)
{
    (void)m;
}

/* The report's runs start with the pack full. */
static double lead_acid_initial_ah(const struct model *m)
{
    (void)m;
    return 0.0;
}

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

/* Eq 55: twelve 0.003 ohm modules make the 72 V pack; its RC pair is none. */
static void lead_acid_resistances(const struct model *m, double *r0_ohm, double *r1_ohm,
                                  double *tau_s)
{
    *r0_ohm = battery_module_ohm(m->cfg.env.temperature_c, m->nominal_battery_kg,
                                 m->battery_mass_kg)
              * m->cfg.battery.nominal_v / 6.0;
    *r1_ohm = 0.0;
    *tau_s = 0.0;
}

/* The 1983 car's pack takes no charge back (docs/design.md §3); its
 * discharge is bounded by the stage and the motor, not by the pack. */
static void lead_acid_power_limits(const struct model *m, double df, double *discharge_w,
                                   double *charge_w)
{
    (void)m;
    (void)df;
    *discharge_w = HUGE_VAL;
    *charge_w = 0.0;
}

static void lead_acid_text(const struct sim_config *cfg, const struct sim_summary *s, char *out,
                           size_t n)
{
    snprintf(out, n,
             "%.0f V nominal, %.0f kg: %.1f V at rest, %.1f Ah at 80 A per module (%.0f C), "
             "%.1f kWh, %.4f ohm",
             cfg->battery.nominal_v, cfg->battery.mass_kg, s->pack_voltage_v,
             s->pack_capacity_ah, cfg->env.temperature_c, s->pack_energy_kwh,
             s->pack_resistance_ohm);
}

static void lead_acid_report(const struct sim_config *cfg, char *out, size_t n)
{
    snprintf(out, n,
             "BATTERY VARIABLES ARE:\n"
             "    NOMINAL VOLTAGE = %.0f\n"
             "    BATTERY MASS = %.0f\n",
             cfg->battery.nominal_v, cfg->battery.mass_kg);
}

static const struct sim_battery_ops lead_acid_ops = {
    .keys = WHEN_ALWAYS,
    .reports_wall = false,
    .check = lead_acid_check,
    .build = lead_acid_build,
    .initial_ah = lead_acid_initial_ah,
    .open_circuit_v = lead_acid_open_circuit_v,
    .reckoned_a = lead_acid_reckoned_a,
    .discharge = lead_acid_discharge,
    .resistance_factor = lead_acid_resistance_factor,
    .summary = lead_acid_summary,
    .resistances = lead_acid_resistances,
    .power_limits = lead_acid_power_limits,
};

const struct sim_battery_kind battery_lead_acid_kind = {
    .word = "lead-acid",
    .title = "lead-acid",
    .description = "the report's six-volt, 29 kg lead-acid golf-cart modules, their capacity, "
                   "resistance and voltage scaled with the pack's mass and voltage (Eq 48-58)",
    .card_code = -1,
    .summary = lead_acid_text,
    .report = lead_acid_report,
    .ops = &lead_acid_ops,
};
