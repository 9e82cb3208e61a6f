/*
 * battery_li_ion.c - a lithium-ion pack of today (docs/design.md §17.3): NMC
 * cells in series, their open-circuit voltage against their state of charge,
 * a series resistance and one RC pair scaled by the cells' capacity, a usable
 * window, and charge and discharge power limits; its charge counted in
 * ampere-hours of the pack's own current.
 */
#include <math.h>
#include <stdio.h>

#include "battery.h"
#include "model.h"

/* docs/design.md §17.3: a generic NMC/graphite cell's open-circuit voltage
 * at 0 %, 10 %, ... 100 % state of charge, V, and its nominal voltage. */
static const double ocv_v[LI_ION_OCV_POINTS] = { 3.00, 3.45, 3.56, 3.62, 3.67, 3.73,
                                                 3.80, 3.88, 3.96, 4.06, 4.18 };

double li_ion_cell_ocv_v(double soc_pct)
{
    double x = soc_pct / 10.0;
    int k;

    if (!(x > 0.0))
        return ocv_v[0];
    if (x >= (double)(LI_ION_OCV_POINTS - 1))
        return ocv_v[LI_ION_OCV_POINTS - 1];
    k = (int)x;
    return ocv_v[k] + (x - (double)k) * (ocv_v[k + 1] - ocv_v[k]);
}

/* The integral of the cell's OCV over its charge from 0 to soc_pct, V %:
 * the curve is linear between its points, so each piece is a trapezium. */
static double ocv_integral(double soc_pct)
{
    double sum = 0.0;

    for (int k = 0; k + 1 < LI_ION_OCV_POINTS && 10.0 * k < soc_pct; k++) {
        double hi = fmin(soc_pct, 10.0 * (k + 1));

        sum += 0.5 * (ocv_v[k] + li_ion_cell_ocv_v(hi)) * (hi - 10.0 * k);
    }
    return sum;
}

double li_ion_window_mean_v(double soc_min_pct, double soc_max_pct)
{
    return (ocv_integral(soc_max_pct) - ocv_integral(soc_min_pct)) / (soc_max_pct - soc_min_pct);
}

/* The cell's state of charge (%) at discharge fraction df of the window: df
 * 0 is its top, 1 its bottom; regeneration may take it a little past. */
static double cell_soc_pct(const struct sim_battery *b, double df)
{
    double soc = b->soc_max_pct - df * (b->soc_max_pct - b->soc_min_pct);

    return soc < 0.0 ? 0.0 : soc > 100.0 ? 100.0 : soc;
}

/* The window must be open; the rest are the key table's ranges. */
static void li_ion_check(const struct sim_battery *b, deck_report_fn report, void *ctx)
{
    char why[200];

    if (b->soc_min_pct >= b->soc_max_pct) {
        snprintf(why, sizeof why, "%g %% is not above soc_min_pct (%g %%): no usable window",
                 b->soc_max_pct, b->soc_min_pct);
        report(ctx, "soc_max_pct", why);
    }
}

/* docs/design.md §17.3: the cells in series from the nominal voltage (96 of
 * 3.7 V unless given), the capacity that holds the usable energy over the
 * window at the curve's mean voltage there, and the mass from the specific
 * energy unless given. */
static void li_ion_build(struct model *m)
{
    struct sim_battery *b = &m->cfg.battery;
    double mean_v = li_ion_window_mean_v(b->soc_min_pct, b->soc_max_pct);

    if (isnan(b->nominal_v))
        b->nominal_v = LI_ION_DEFAULT_CELLS * LI_ION_CELL_NOMINAL_V;
    m->pack_cells = fmax(1.0, round(b->nominal_v / LI_ION_CELL_NOMINAL_V));
    m->pack_ah = b->energy_kwh * 1000.0 / (m->pack_cells * mean_v);
    m->cell_ah = m->pack_ah / ((b->soc_max_pct - b->soc_min_pct) / 100.0);
    if (isnan(b->mass_kg))
        b->mass_kg = b->energy_kwh * 1000.0 / b->specific_energy_wh_kg;
    m->battery_mass_kg = b->mass_kg;
    m->nominal_battery_kg = b->mass_kg;
}

/* The deck's starting charge, in percent of the usable window. */
static double li_ion_initial_ah(const struct model *m)
{
    return (1.0 - m->cfg.battery.initial_charge_pct / 100.0) * m->pack_ah;
}

static double li_ion_open_circuit_v(const struct model *m, double df)
{
    return m->pack_cells * li_ion_cell_ocv_v(cell_soc_pct(&m->cfg.battery, df));
}

/* Coulomb counting: the pack's own current, nothing referred. */
static double li_ion_reckoned_a(const struct model *m, double i_b)
{
    (void)m;
    return i_b;
}

/* The window's share drawn: a lithium-ion cell gives its charge nearly
 * whatever the rate (no Peukert term, unlike Eq 48-52). */
static double li_ion_discharge(const struct model *m, double ah, double t_s, double rate_a)
{
    (void)rate_a;
    if (t_s <= 0.0)
        return 0.0;
    return ah / m->pack_ah;
}

/* The pack's thermal management holds its cells near 25 C, at which the
 * resistances are given (docs/design.md §17.3). */
static double li_ion_resistance_factor(const struct model *m)
{
    (void)m;
    return 1.0;
}

static void li_ion_summary(const struct model *m, struct sim_summary *out)
{
    out->pack_voltage_v = li_ion_open_circuit_v(m, 0.0);
    out->pack_capacity_ah = m->pack_ah;
    out->pack_energy_kwh = m->cfg.battery.energy_kwh;
    out->modules = m->pack_cells;
}

/* A cell of C Ah has r / C ohm; cells in series add. */
static void li_ion_resistances(const struct model *m, double *r0_ohm, double *r1_ohm,
                               double *tau_s)
{
    const struct sim_battery *b = &m->cfg.battery;

    *r0_ohm = m->pack_cells * b->r0_ohm_ah / m->cell_ah;
    *r1_ohm = m->pack_cells * b->r1_ohm_ah / m->cell_ah;
    *tau_s = b->rc_tau_s;
}

/* The limits in usable energies an hour (C rates); charging tapers to
 * nothing over the top tenth of the window, where a charger's constant
 * voltage would hold the cells (docs/design.md §17.3). */
static void li_ion_power_limits(const struct model *m, double df, double *discharge_w,
                                double *charge_w)
{
    const struct sim_battery *b = &m->cfg.battery;
    double taper = df >= LI_ION_TAPER_DF ? 1.0 : df <= 0.0 ? 0.0 : df / LI_ION_TAPER_DF;

    *discharge_w = b->discharge_c * b->energy_kwh * 1000.0;
    *charge_w = b->charge_c * b->energy_kwh * 1000.0 * taper;
}

static void li_ion_text(const struct sim_config *cfg, const struct sim_summary *s, char *out,
                        size_t n)
{
    snprintf(out, n,
             "li-ion, %.1f kWh usable (%.0f-%.0f %% of charge), %.0f cells in series, "
             "%.1f V full, %.1f Ah, %.0f kg, %.4f ohm",
             cfg->battery.energy_kwh, cfg->battery.soc_min_pct, cfg->battery.soc_max_pct,
             s->modules, s->pack_voltage_v, s->pack_capacity_ah, s->battery_mass_kg,
             s->pack_resistance_ohm);
}

static void li_ion_report(const struct sim_config *cfg, char *out, size_t n)
{
    snprintf(out, n,
             "LITHIUM-ION BATTERY VARIABLES ARE:\n"
             "    USABLE ENERGY = %.1f KWHR\n"
             "    CHARGE WINDOW = %.0f TO %.0f PERCENT\n",
             cfg->battery.energy_kwh, cfg->battery.soc_min_pct, cfg->battery.soc_max_pct);
}

static const struct sim_battery_ops li_ion_ops = {
    .keys = WHEN_LI_ION,
    .reports_wall = true,
    .check = li_ion_check,
    .build = li_ion_build,
    .initial_ah = li_ion_initial_ah,
    .open_circuit_v = li_ion_open_circuit_v,
    .reckoned_a = li_ion_reckoned_a,
    .discharge = li_ion_discharge,
    .resistance_factor = li_ion_resistance_factor,
    .summary = li_ion_summary,
    .resistances = li_ion_resistances,
    .power_limits = li_ion_power_limits,
};

const struct sim_battery_kind battery_li_ion_kind = {
    .word = "li-ion",
    .title = "lithium-ion",
    .description = "a lithium-ion pack of NMC cells: open-circuit voltage against state of "
                   "charge, a series resistance and one RC pair, a usable window and power "
                   "limits",
    .card_code = -1,
    .summary = li_ion_text,
    .report = li_ion_report,
    .ops = &li_ion_ops,
};
