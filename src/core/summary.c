/* summary.c - the derived figures `evsim check` shows (Eq 17-18, 42-43, 48-58). */
#include "battery.h"
#include "mass.h"
#include "model.h"
#include "stage.h"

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
    out->battery_mass_kg = m.battery_mass_kg;
    m.battery->summary(&m, out);
    out->pack_resistance_ohm = m.stage->pack_ohm_now(&m);
    model_free(&m);
    return SIM_OK;
}
