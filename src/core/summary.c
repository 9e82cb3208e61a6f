/* summary.c - the derived figures `evsim check` shows (Eq 17-18, 42-43, 48-58). */
#include "battery.h"
#include "mass.h"
#include "model.h"

enum sim_status sim_config_summary(const struct sim_config *cfg, struct sim_summary *out)
{
    const struct sim_battery *b = &cfg->battery;
    struct model m;
    enum sim_status st = model_build(&m, cfg);

    if (st != SIM_OK)
        return st;
    out->engine_mass_kg = cfg->hybrid.present ? cfg->hybrid.engine_mass_kg : 0.0;
    out->motor_mass_kg = m.motor_mass_kg;
    out->test_mass_kg = m.test_mass_kg;
    out->gross_mass_kg = mass_gross_kg(cfg->vehicle.fixed_mass_kg, cfg->vehicle.payload_kg,
                                       b->mass_kg, m.motor_mass_kg);
    out->frontal_area_m2 = m.road.area_m2;
    out->max_motor_kw = m.pmax_w / 1000.0;
    out->pack_voltage_v = battery_pack_noload_v(0.0, b->nominal_v);
    /* Eq 53 refers the pack to the report's 72 V, 350 kg pack: a pack current
     * I_B loads it like I_B (350/BM)(VNOM/72), so 80 A on the reference
     * module is 80 (BM/350)(72/VNOM) A on this pack. */
    out->pack_capacity_ah = battery_capacity_ah(80.0, cfg->env.temperature_c)
                            * (b->mass_kg / BATTERY_NOMINAL_MASS_KG)
                            * (BATTERY_NOMINAL_V / b->nominal_v);
    out->pack_energy_kwh = out->pack_capacity_ah * b->nominal_v / 1000.0;
    out->modules = b->nominal_v / 6.0;
    out->pack_resistance_ohm = cfg->ctl.type == SIM_CTL_STEP ? m.steps.r_src[m.steps.steps - 1]
                                                             : m.chopper_r_ohm;
    model_free(&m);
    return SIM_OK;
}
