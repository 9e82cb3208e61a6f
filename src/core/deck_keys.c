/* deck_keys.c - the table of deck keys (report Table II), read by deck.c and config.c. */
#include <string.h>
#include <strings.h>

#include "deck_keys.h"
#include "sim.h"

#define OFF(field) offsetof(struct sim_config, field)

/* Scalar numbers: [lo, hi] or with open ends. */
#define NUM(sec, key, field, lo, lo_open, hi, hi_open, unit, when, req, what)                \
    { sec, key, DECK_NUMBER, OFF(field), 0, lo, hi, lo_open, hi_open, 0, 0, unit, NULL, when,  \
      req, what, NULL }
#define INT(sec, key, field, lo, hi, when, req, what)                                          \
    { sec, key, DECK_INTEGER, OFF(field), 0, lo, hi, false, false, 0, 0, "", NULL, when, req,  \
      what, NULL }
#define CHOICE(sec, key, field, words, when, req, what)                                        \
    { sec, key, DECK_CHOICE, OFF(field), 0, 0, 0, false, false, 0, 0, "", words, when, req,    \
      what, NULL }
#define KIND(sec, key, field, table, when, req, what)                                           \
    { sec, key, DECK_KIND, OFF(field), 0, 0, 0, false, false, 0, 0, "", NULL, when, req, what,  \
      &table }
#define LIST(sec, key, field, count, most, lo, lo_open, hi, hi_open, unit, when, req, what)   \
    { sec, key, DECK_LIST, OFF(field), OFF(count), lo, hi, lo_open, hi_open, most, 0, unit,    \
      NULL, when, req, what, NULL }
#define TABLE(sec, key, field, most, ncols, lo, lo_open, hi, hi_open, unit, when, req, what)  \
    { sec, key, DECK_TABLE, OFF(field), 0, lo, hi, lo_open, hi_open, most, ncols, unit, NULL,  \
      when, req, what, NULL }

static const struct deck_choice cycles[] = {
    { "udds", SIM_CYCLE_UDDS },       { "fuds", SIM_CYCLE_UDDS },
    { "hwfet", SIM_CYCLE_HWFET },     { "us06", SIM_CYCLE_US06 },
    { "j227a-b", SIM_CYCLE_J227A_B }, { "j227a-c", SIM_CYCLE_J227A_C },
    { "j227a-d", SIM_CYCLE_J227A_D }, { "cruise", SIM_CYCLE_CRUISE },
    { "file", SIM_CYCLE_FILE },       { "wltc", SIM_CYCLE_WLTC },
    { "wltc-low", SIM_CYCLE_WLTC_LOW }, { "wltc-medium", SIM_CYCLE_WLTC_MEDIUM },
    { "wltc-high", SIM_CYCLE_WLTC_HIGH }, { "wltc-extra-high", SIM_CYCLE_WLTC_EXTRA_HIGH },
    { NULL, 0 }
};
static const struct deck_choice speed_units[] = {
    { "kmh", SIM_UNIT_KMH }, { "km/h", SIM_UNIT_KMH }, { "mph", SIM_UNIT_MPH }, { NULL, 0 }
};
static const struct deck_choice program_options[] = {
    { "evaluate", SIM_PROGRAM_EVALUATE }, { "design", SIM_PROGRAM_DESIGN }, { NULL, 0 }
};
static const struct deck_choice road_loads[] = {
    { "report", SIM_ROAD_REPORT }, { "coastdown", SIM_ROAD_COASTDOWN }, { NULL, 0 }
};
static const struct deck_choice compat_modes[] = {
    { "default", SIM_COMPAT_DEFAULT }, { "1983", SIM_COMPAT_1983 }, { NULL, 0 }
};

/* A kind key reads and names its table's rows: each table's three
 * functions for struct deck_kinds, the config's field that holds the row. */
#define KIND_TABLE(table, member)                                                              \
    static const char *table##_word_at(size_t i)                                               \
    {                                                                                          \
        return sim_##table##_kind_at(i) != NULL ? sim_##table##_kind_at(i)->word : NULL;       \
    }                                                                                          \
    static bool table##_set(struct sim_config *cfg, const char *word)                          \
    {                                                                                          \
        const struct sim_##table##_kind *k = sim_##table##_kind_find(word);                    \
                                                                                               \
        if (k != NULL)                                                                         \
            cfg->member = k;                                                                   \
        return k != NULL;                                                                      \
    }                                                                                          \
    static const char *table##_word_of(const struct sim_config *cfg)                           \
    {                                                                                          \
        return cfg->member != NULL ? cfg->member->word : NULL;                                 \
    }                                                                                          \
    static const struct deck_kinds table##_kinds = { table##_word_at, table##_set,             \
                                                     table##_word_of }

KIND_TABLE(transmission, trans.kind);
KIND_TABLE(motor, motor.kind);
KIND_TABLE(stage, ctl.kind);
KIND_TABLE(battery, battery.kind);

const struct deck_section deck_sections[] = {
    { "vehicle", true },   { "environment", true }, { "transmission", true },
    { "motor", true },     { "controller", true },  { "battery", true },
    { "hybrid", false },   { "schedule", false },   { "program", false },
};
const size_t deck_section_count = sizeof deck_sections / sizeof deck_sections[0];

const struct deck_key deck_keys[] = {
    /* Table II, vehicle parameters. */
    CHOICE("vehicle", "road_load", vehicle.road_load, road_loads, WHEN_ALWAYS, false,
           "road load: report (Eq 1-5) or coastdown (F = A + B v + C v^2)"),
    NUM("vehicle", "target_a_lbf", vehicle.target_a_lbf, 0, false, 1000, false, "lbf",
        WHEN_COASTDOWN, true, "coastdown coefficient A"),
    NUM("vehicle", "target_b_lbf_per_mph", vehicle.target_b_lbf_per_mph, -5, false, 10, false,
        "lbf/mph", WHEN_COASTDOWN, true, "coastdown coefficient B"),
    NUM("vehicle", "target_c_lbf_per_mph2", vehicle.target_c_lbf_per_mph2, 0, true, 1, false,
        "lbf/mph^2", WHEN_COASTDOWN, true, "coastdown coefficient C"),
    NUM("vehicle", "test_mass_kg", vehicle.test_mass_kg, 100, false, 50000, false, "kg",
        WHEN_COASTDOWN, true, "equivalent test weight (replaces the built-up test mass)"),
    NUM("vehicle", "drag_coefficient", vehicle.drag_coefficient, 0, true, 2, false, "",
        WHEN_REPORT_ROAD, true, "aerodynamic drag coefficient C_D"),
    NUM("vehicle", "frontal_area_m2", vehicle.frontal_area_m2, 0, true, 20, false, "m^2",
        WHEN_REPORT_ROAD, true, "frontal area FA"),
    NUM("vehicle", "payload_kg", vehicle.payload_kg, 0, false, 50000, false, "kg",
        WHEN_REPORT_ROAD, true, "full payload PM (the test mass carries half)"),
    NUM("vehicle", "fixed_mass_kg", vehicle.fixed_mass_kg, 0, true, 100000, false, "kg",
        WHEN_REPORT_ROAD, true, "fixed mass FM"),
    NUM("vehicle", "rolling_radius_m", vehicle.rolling_radius_m, 0.05, false, 3, false, "m",
        WHEN_ALWAYS, true, "tyre rolling radius r"),
    NUM("vehicle", "rolling_coefficient", vehicle.rolling_coefficient, 0, true, 0.1, false, "",
        WHEN_REPORT_ROAD, true, "rolling coefficient C_R* at zero speed"),
    NUM("vehicle", "axle_ratio", vehicle.axle_ratio, 0, true, 40, false, "", WHEN_ALWAYS, true,
        "axle ratio AR"),
    NUM("vehicle", "aux_kw", vehicle.aux_kw, 0, false, 100, false, "kW", WHEN_ALWAYS, false,
        "auxiliary load from the pack"),
    NUM("vehicle", "max_design_speed_kmh", vehicle.max_speed_kmh, 0, true, 500, false, "km/h",
        WHEN_ALWAYS, true, "maximum design speed VMAX"),

    /* Table II, other parameters: the environment. */
    NUM("environment", "ambient_temperature_c", env.temperature_c, -30, false, 55, false,
        "deg C", WHEN_ALWAYS, true, "ambient temperature T"),
    NUM("environment", "electricity_cost_per_kwh", env.electricity_cost_per_kwh, 0, false, 100,
        false, "$/kWh", WHEN_ALWAYS, true, "electricity price ECOST"),
    NUM("environment", "fuel_cost_per_litre", env.fuel_cost_per_litre, 0, false, 100, false,
        "$/litre", WHEN_ALWAYS, true, "fuel price FCOST"),
    NUM("environment", "grade_pct", env.grade_pct, -30, false, 30, false, "%", WHEN_ALWAYS,
        false, "constant road grade"),
    LIST("environment", "grade_profile_km_pct", env.grade_profile, env.grade_points,
         2 * SIM_MAX_GRADE_POINTS, -1000, false, 100000, false, "", WHEN_ALWAYS, false,
         "grade profile as pairs of distance (km) and grade (%)"),
    NUM("environment", "hill_start_km", env.hill_start_km, 0, false, 100000, false, "km",
        WHEN_ALWAYS, false, "where the simulated hill begins"),
    NUM("environment", "hill_length_km", env.hill_length_km, 0, false, 1000, false, "km",
        WHEN_ALWAYS, false, "length of the simulated hill"),
    NUM("environment", "hill_grade_pct", env.hill_grade_pct, -30, false, 30, false, "%",
        WHEN_ALWAYS, false, "grade of the simulated hill"),
    NUM("environment", "headwind_kmh", env.headwind_kmh, -200, false, 200, false, "km/h",
        WHEN_ALWAYS, false, "constant head wind"),
    NUM("environment", "gust_kmh", env.gust_kmh, 0, false, 200, false, "km/h", WHEN_ALWAYS,
        false, "gust strength above the head wind"),
    NUM("environment", "gust_period_s", env.gust_period_s, 1, false, 100000, false, "s",
        WHEN_ALWAYS, false, "time from one gust to the next"),

    /* Table II, transmission. */
    KIND("transmission", "type", trans.kind, transmission_kinds, WHEN_ALWAYS, true,
         "transmission type"),
    LIST("transmission", "gear_ratios", trans.ratios, trans.gears, SIM_MAX_GEARS, 0.2, false,
         20, false, "", WHEN_GEARS, true, "gear ratios GR, first gear first"),
    NUM("transmission", "upshift_rpm", trans.upshift_rpm, 0, true, 30000, false, "rpm",
        WHEN_GEARS, true, "motor upshift speed"),
    NUM("transmission", "downshift_rpm", trans.downshift_rpm, 0, false, 30000, false, "rpm",
        WHEN_GEARS, true, "motor downshift speed"),
    NUM("transmission", "rated_power_kw", trans.cvt_rated_kw, 0, true, 2000, false, "kW",
        WHEN_CVT, true, "rated CVT input power PRATT"),
    LIST("transmission", "speed_ratios", trans.cvt_speed_ratios, trans.cvt_rows,
         SIM_CVT_MAX_ROWS, 0, true, 20, false, "", WHEN_CVT, true,
         "CVT speed ratios (output/input) of the map's rows"),
    TABLE("transmission", "efficiency_pct", trans.cvt_eff_pct, SIM_CVT_MAX_ROWS, SIM_CVT_COLS, 0,
          true, 100, false, "%", WHEN_CVT, true,
          "CVT efficiency map, one row per speed ratio, 5 % to 100 % of rated power"),
    NUM("transmission", "ratio", trans.single_ratio, 0.2, false, 30, false, "", WHEN_SINGLE,
        true, "reducer ratio, motor speed over axle-input speed"),
    NUM("transmission", "reducer_efficiency_pct", trans.single_eff_pct, 50, false, 100, false,
        "%", WHEN_SINGLE, false, "reducer efficiency, constant"),
    NUM("transmission", "rotating_mass_factor", trans.single_mass_factor, 1, false, 2, false,
        "", WHEN_SINGLE, false, "rotating-mass factor on the test mass"),

    /* Table II, motor. */
    KIND("motor", "type", motor.kind, motor_kinds, WHEN_ALWAYS, true, "motor type"),
    NUM("motor", "rated_power_kw", motor.rated_kw, 0.1, false, 2000, false, "kW", WHEN_DC,
        true, "rated motor power P_r"),
    NUM("motor", "base_speed_rpm", motor.base_rpm, 100, false, 30000, false, "rpm", WHEN_DC,
        true, "base (rated) speed n_r"),
    NUM("motor", "k_star_ohm_per_rpm", motor.k_star, 0, true, 0.1, false, "ohm/rpm",
        WHEN_DC, true, "motor constant k*"),
    NUM("motor", "armature_resistance_ohm", motor.armature_ohm, 0, true, 100, false, "ohm",
        WHEN_DC, true, "armature resistance R_a"),
    NUM("motor", "field_resistance_ohm", motor.field_ohm, 0, true, 10000, false, "ohm",
        WHEN_DC, true, "field resistance R_f"),
    NUM("motor", "max_power_ratio", motor.max_power_ratio, 1, false, 10, false, "",
        WHEN_DC, true, "maximum power over rated power"),
    NUM("motor", "max_armature_current_a", motor.max_current_a, 0, true, 50000, false, "A",
        WHEN_DC, true, "maximum armature current AMAX"),
    LIST("motor", "efficiency_speeds_rpm", motor.eff_rpm, motor.eff_rows, SIM_MOTOR_MAX_ROWS, 0,
         true, 50000, false, "rpm", WHEN_DC, true,
         "motor speeds of the efficiency map's rows"),
    TABLE("motor", "efficiency_pct", motor.eff_pct, SIM_MOTOR_MAX_ROWS, SIM_MOTOR_COLS, 1, false,
          100, false, "%", WHEN_DC, true,
          "motor efficiency map, one row per speed, 10 % to 300 % of rated power"),
    NUM("motor", "peak_power_kw", motor.peak_power_kw, 1, false, 2000, false, "kW", WHEN_PM, true,
        "peak power"),
    NUM("motor", "max_speed_rpm", motor.max_speed_rpm, 1000, false, 50000, false, "rpm", WHEN_PM,
        false, "most speed"),
    NUM("motor", "constant_power_ratio", motor.constant_power_ratio, 1, false, 10, false, "",
        WHEN_PM, false, "most speed over base speed"),
    NUM("motor", "copper_loss_pct", motor.copper_loss_pct, 0, false, 30, false, "%", WHEN_PM,
        false, "copper loss at peak torque, % of peak power"),
    NUM("motor", "iron_loss_pct", motor.iron_loss_pct, 0, false, 10, false, "%", WHEN_PM, false,
        "iron loss at base speed, % of peak power"),
    NUM("motor", "windage_loss_pct", motor.windage_loss_pct, 0, false, 10, false, "%", WHEN_PM,
        false, "friction and windage at base speed, % of peak power"),

    /* Table II, controller. */
    KIND("controller", "type", ctl.kind, stage_kinds, WHEN_ALWAYS, true, "controller type"),
    LIST("controller", "voltage_fractions", ctl.fractions, ctl.steps, SIM_MAX_STEPS, 0, true, 1,
         false, "", WHEN_STEP, true, "voltage fraction of each step, lowest first"),
    LIST("controller", "source_resistances_ohm", ctl.resistances_ohm, ctl.steps, SIM_MAX_STEPS,
         0, true, 10, false, "ohm", WHEN_STEP, true,
         "source resistance of each step at 25 deg C"),
    NUM("controller", "source_resistance_ohm", ctl.chopper_resistance_ohm, 0, true, 10, false,
        "ohm", WHEN_CHOPPER, true, "chopper source resistance at 25 deg C"),
    NUM("controller", "inverter_loss_pct", ctl.inverter_loss_pct, 0, false, 20, false, "%",
        WHEN_INVERTER, false, "inverter loss at full current, % of the motor's peak power"),

    /* Table II, battery. */
    KIND("battery", "type", battery.kind, battery_kinds, WHEN_ALWAYS, false, "battery type"),
    /* Lead-acid's check requires these two; a lithium-ion pack derives them. */
    NUM("battery", "nominal_voltage_v", battery.nominal_v, 1, false, 2000, false, "V",
        WHEN_ALWAYS, false, "nominal pack voltage VNOM"),
    NUM("battery", "mass_kg", battery.mass_kg, 1, false, 50000, false, "kg", WHEN_ALWAYS, false,
        "pack mass BM"),
    NUM("battery", "energy_kwh", battery.energy_kwh, 0.1, false, 1000, false, "kWh", WHEN_LI_ION,
        true, "usable energy"),
    NUM("battery", "soc_min_pct", battery.soc_min_pct, 0, false, 50, false, "%", WHEN_LI_ION,
        false, "bottom of the usable window of charge"),
    NUM("battery", "soc_max_pct", battery.soc_max_pct, 50, false, 100, false, "%", WHEN_LI_ION,
        false, "top of the usable window of charge"),
    NUM("battery", "r0_ohm_ah", battery.r0_ohm_ah, 0, true, 1, false, "ohm Ah", WHEN_LI_ION,
        false, "a cell's series resistance times its capacity"),
    NUM("battery", "r1_ohm_ah", battery.r1_ohm_ah, 0, false, 1, false, "ohm Ah", WHEN_LI_ION,
        false, "a cell's RC-pair resistance times its capacity"),
    NUM("battery", "rc_time_constant_s", battery.rc_tau_s, 0.1, false, 10000, false, "s",
        WHEN_LI_ION, false, "the RC pair's time constant"),
    NUM("battery", "discharge_c_rate", battery.discharge_c, 0.1, false, 50, false, "per hour",
        WHEN_LI_ION, false, "discharge power limit in usable energies an hour"),
    NUM("battery", "charge_c_rate", battery.charge_c, 0, false, 50, false, "per hour",
        WHEN_LI_ION, false, "charge power limit in usable energies an hour"),
    NUM("battery", "specific_energy_wh_per_kg", battery.specific_energy_wh_kg, 10, false, 1000,
        false, "Wh/kg", WHEN_LI_ION, false, "usable energy per kg of pack, for its mass"),
    NUM("battery", "charger_efficiency_pct", battery.charger_eff_pct, 10, false, 100, false, "%",
        WHEN_ALWAYS, false, "charger efficiency from the wall to the cells"),
    NUM("battery", "initial_charge_pct", battery.initial_charge_pct, 1, false, 100, false, "%",
        WHEN_LI_ION, false, "the charge a run starts at, % of the usable window"),

    /* Table II, hybrid. */
    NUM("hybrid", "speed_ratio", hybrid.speed_ratio, 0, true, 20, false, "", WHEN_HYBRID, true,
        "engine speed over motor speed HR"),
    NUM("hybrid", "coupling_efficiency_pct", hybrid.coupling_pct, 0, true, 100, false, "%",
        WHEN_HYBRID, true, "coupling efficiency"),
    NUM("hybrid", "engagement_speed_kmh", hybrid.engage_kmh, 0, false, 500, false, "km/h",
        WHEN_HYBRID, true, "engagement speed VH"),
    INT("hybrid", "gear", hybrid.gear, 1, SIM_MAX_GEARS, WHEN_HYBRID_GEARS, true,
        "highest gear used with the engine ISH"),
    NUM("hybrid", "engine_mass_kg", hybrid.engine_mass_kg, 0, false, 5000, false, "kg",
        WHEN_HYBRID, false, "engine and coupling mass"),
    NUM("hybrid", "fuel_consumption_l_per_kwh", hybrid.fuel_l_per_kwh, 0, true, 5, false,
        "litre/kWh", WHEN_HYBRID, false, "brake-specific fuel consumption"),

    /* Table II, other parameters: the speed schedule. */
    CHOICE("schedule", "cycle", schedule.cycle, cycles, WHEN_ALWAYS, false, "driving schedule"),
    NUM("schedule", "cruise_speed_kmh", schedule.cruise_kmh, 0, true, 300, false, "km/h",
        WHEN_CRUISE, true, "cruise speed"),
    NUM("schedule", "cruise_duration_s", schedule.cruise_s, 1, false, 1e6, false, "s",
        WHEN_CRUISE, false, "length of one cruise pass"),
    NUM("schedule", "cruise_ramp_kmh_per_s", schedule.cruise_ramp_kmh_s, 0, false, 50, false,
        "km/h per s", WHEN_CRUISE, false, "rate at which the cruise schedule climbs from rest"),
    { "schedule", "file", DECK_PATH, OFF(schedule.file), 0, 0, 0, false, false, 0, 0, "", NULL,
      WHEN_FILE, true, "schedule file (time s, speed), relative to the deck", NULL },
    CHOICE("schedule", "speed_unit", schedule.unit, speed_units, WHEN_FILE, false,
           "speed unit of the schedule file"),
    NUM("schedule", "time_step_s", schedule.time_step_s, SIM_STEP_MIN_S, false, SIM_STEP_MAX_S,
        false, "s", WHEN_ALWAYS, false, "simulation increment T"),
    { "schedule", "repeat", DECK_REPEAT, OFF(schedule.repeat), 0, 1, 100000, false, false, 0, 0,
      "", NULL, WHEN_ALWAYS, false, "passes of the schedule", NULL },

    /* Table II, program option. */
    CHOICE("program", "option", program.option, program_options, WHEN_ALWAYS, false,
           "program option"),
    NUM("program", "max_discharge_pct", program.max_discharge_pct, 0, true, 100, false, "%",
        WHEN_DESIGN, true, "design limit on battery discharge DSMAX"),
    NUM("program", "max_speed_deviation_kmh", program.max_deviation_kmh, 0, true, 200, false,
        "km/h", WHEN_DESIGN, true, "design limit on falling behind the schedule DVMAX"),
    CHOICE("program", "compat", program.compat, compat_modes, WHEN_ALWAYS, false,
           "compatibility mode"),
};
const size_t deck_key_count = sizeof deck_keys / sizeof deck_keys[0];

const struct deck_key *deck_key_find(const char *section, const char *name)
{
    for (size_t i = 0; i < deck_key_count; i++) {
        if (strcasecmp(deck_keys[i].section, section) == 0
            && strcasecmp(deck_keys[i].name, name) == 0)
            return &deck_keys[i];
    }
    return NULL;
}

int deck_section_find(const char *name)
{
    for (size_t i = 0; i < deck_section_count; i++) {
        if (strcasecmp(deck_sections[i].name, name) == 0)
            return (int)i;
    }
    return -1;
}
