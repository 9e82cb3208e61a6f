/* model.c - a vehicle's component models derived from its configuration (report ch. II-III). */
#include <stdlib.h>
#include <string.h>

#include "battery.h"
#include "mass.h"
#include "model.h"
#include "stage.h"
#include "transmission.h"

/* Eq 54-55, 58: a source resistance given at 25 C and the deck's battery mass,
 * at the run's temperature and battery mass.  The listing scales with the
 * mass only (docs/design.md §12.5). */
static double scaled_resistance(const struct model *m, double r_deck)
{
    double r = r_deck * (m->nominal_battery_kg / m->battery_mass_kg);

    return m->listing ? r : r * m->battery->resistance_factor(m);
}

static void update_resistances(struct model *m)
{
    for (int i = 0; i < m->steps.steps; i++)
        m->steps.r_src[i] = scaled_resistance(m, m->cfg.ctl.resistances_ohm[i]);
    m->chopper_r_ohm = scaled_resistance(m, m->cfg.ctl.chopper_resistance_ohm);
}

/* Eq 18 from the current masses; Eq 21 when the mass changes.  A coastdown's
 * car is tested at its equivalent test weight, which stands for the whole
 * car as built (docs/design.md §17.1): a design change leaves it. */
static void update_mass(struct model *m)
{
    const struct sim_config *c = &m->cfg;
    double old = m->test_mass_kg;

    if (c->vehicle.road_load == SIM_ROAD_COASTDOWN) {
        m->test_mass_kg = c->vehicle.test_mass_kg;
        m->road.mass_kg = m->test_mass_kg;
        return;
    }
    m->test_mass_kg = mass_test_kg(c->vehicle.fixed_mass_kg, c->vehicle.payload_kg,
                                   m->battery_mass_kg, m->motor_mass_kg);
    if (old > 0.0)
        m->road.area_m2 = mass_frontal_area_m2(m->road.area_m2, m->test_mass_kg, old);
    m->road.mass_kg = m->test_mass_kg;
}

/* The kind's mass (Eq 42-43 for the report's) plus the engine. */
static void update_motor_mass(struct model *m)
{
    const struct sim_config *c = &m->cfg;

    m->motor_mass_kg = c->motor.kind->ops->mass_kg(m)
                       + (c->hybrid.present ? c->hybrid.engine_mass_kg : 0.0);
}

enum sim_status model_build(struct model *m, const struct sim_config *cfg)
{
    const struct sim_motor *mc = &cfg->motor;
    enum sim_status st;

    memset(m, 0, sizeof *m);
    m->cfg = *cfg;
    m->battery = cfg->battery.kind->ops;
    m->listing = cfg->program.compat == SIM_COMPAT_1983;
    m->battery_mass_kg = cfg->battery.mass_kg;
    m->nominal_battery_kg = cfg->battery.mass_kg;
    m->battery->build(m);   /* a kind's derived pack: its cells, capacity and mass */
    m->battery->resistances(m, &m->pack_r0_ohm, &m->pack_r1_ohm, &m->pack_tau_s);
    m->aux_w = cfg->vehicle.aux_kw * 1000.0;

    m->motor.dc = mc->kind->ops->dc;
    m->motor.pm = mc->kind->ops->pm;
    st = mc->kind->ops->build(m);   /* the machine, its map and PMAX */
    if (st != SIM_OK) {
        model_free(m);
        return st;
    }
    m->trans = cfg->trans.kind->ops;
    st = m->trans->build(m);
    if (st != SIM_OK) {
        model_free(m);
        return st;
    }
    m->stage = cfg->ctl.kind->ops;
    m->steps.steps = m->stage->steps(&cfg->ctl);
    for (int i = 0; i < m->steps.steps; i++)
        m->steps.fraction[i] = cfg->ctl.fractions[i];
    update_resistances(m);

    m->road.rolling_coefficient = cfg->vehicle.rolling_coefficient;
    m->road.area_m2 = cfg->vehicle.frontal_area_m2;
    m->road.drag_coefficient = cfg->vehicle.drag_coefficient;
    m->road.temperature_c = cfg->env.temperature_c;
    m->road.law = cfg->vehicle.road_load;
    if (m->road.law == SIM_ROAD_COASTDOWN)
        roadload_coastdown_from(&m->road, &cfg->vehicle);
    update_motor_mass(m);
    update_mass(m);
    return SIM_OK;
}

void model_free(struct model *m)
{
    interp_table_free(m->motor.eff);
    interp_table_free(m->cvt_map);
    m->motor.eff = NULL;
    m->cvt_map = NULL;
}

void model_set_battery_mass(struct model *m, double mass_kg)
{
    m->battery_mass_kg = mass_kg;
    m->cfg.battery.mass_kg = mass_kg;
    update_resistances(m);
    update_mass(m);
}

void model_set_motor_rating(struct model *m, double rated_kw)
{
    motor_scale_rating(&m->motor, rated_kw * 1000.0);
    m->cfg.motor.rated_kw = rated_kw;
    m->cfg.motor.k_star = m->motor.k_star;
    m->cfg.motor.armature_ohm = m->motor.r_a;
    m->cfg.motor.field_ohm = m->motor.r_f;
    m->cfg.motor.max_current_a = m->motor.max_current_a;
    m->pmax_w = m->motor.rated_w * m->cfg.motor.max_power_ratio;
    update_motor_mass(m);
    update_mass(m);
}
