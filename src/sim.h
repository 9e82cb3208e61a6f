/*
 * sim.h - the evsim simulation core: the one public header.
 *
 * evsim implements the 1983 AFIT program EVSIM (report AU-AFIT-EN-TR-83-4).
 * A front end fills a struct sim_config (from sim_config_default() and a deck
 * read with sim_deck_parse()), checks it with sim_config_validate() and asks
 * for a sim_summary.  The core never prints, never reads files and never
 * exits: decks come in as text buffers, problems go out as sim_diag records.
 */
#ifndef EVSIM_SIM_H
#define EVSIM_SIM_H

#include <stdbool.h>
#include <stddef.h>

#define SIM_MAX_GEARS 8         /* forward gears of a multi-ratio gearbox */
#define SIM_MAX_STEPS 8         /* steps of a step-voltage controller */
#define SIM_MOTOR_MAX_ROWS 10   /* motor speeds of the efficiency map (report App. D) */
#define SIM_MOTOR_COLS 30       /* 10 %, 20 %, ... 300 % of rated motor power */
#define SIM_CVT_MAX_ROWS 10     /* speed ratios of the CVT efficiency map */
#define SIM_CVT_COLS 20         /* 5 %, 10 %, ... 100 % of rated CVT input power */
#define SIM_NAME_MAX 64
#define SIM_PATH_MAX 512

/* Which program the core reproduces: the physics of the report's equations
 * (default), or the 1983 FORTRAN listing increment for increment
 * (docs/compat-1983.md lists every difference). */
enum sim_compat { SIM_COMPAT_DEFAULT, SIM_COMPAT_1983 };

enum sim_transmission_type { SIM_TRANS_GEARS, SIM_TRANS_CVT };
enum sim_motor_type { SIM_MOTOR_SERIES, SIM_MOTOR_SHUNT };
enum sim_controller_type { SIM_CTL_STEP, SIM_CTL_CHOPPER };
enum sim_program_option { SIM_PROGRAM_EVALUATE, SIM_PROGRAM_DESIGN };

/* Driving schedules the core carries (report ch. III, SPEC §9). */
enum sim_cycle {
    SIM_CYCLE_UDDS,             /* EPA urban schedule, the report's FUDS */
    SIM_CYCLE_HWFET,
    SIM_CYCLE_US06,
    SIM_CYCLE_J227A_B,
    SIM_CYCLE_J227A_C,
    SIM_CYCLE_J227A_D,
    SIM_CYCLE_CRUISE,           /* constant speed, the report's range test */
    SIM_CYCLE_FILE              /* a user's two-column file */
};

enum sim_speed_unit { SIM_UNIT_UNSTATED, SIM_UNIT_KMH, SIM_UNIT_MPH };

/* Table II, vehicle. */
struct sim_vehicle {
    double drag_coefficient;    /* C_D, dimensionless */
    double frontal_area_m2;     /* FA, m^2, before any design rescaling (Eq 21) */
    double payload_kg;          /* PM, full payload; the test mass carries half (Eq 18) */
    double fixed_mass_kg;       /* FM, body, seats, instruments, kg */
    double rolling_radius_m;    /* r, tyre rolling radius, m */
    double rolling_coefficient; /* C_R*, rolling coefficient at zero speed (Eq 2) */
    double axle_ratio;          /* AR, rear-axle reduction */
    double max_speed_kmh;       /* VMAX, maximum design speed: the rated speed of Eq 23, km/h */
};

/* Table II, other parameters: the environment. */
struct sim_environment {
    double temperature_c;            /* T, ambient and electrolyte temperature, deg C */
    double electricity_cost_per_kwh; /* ECOST, price of mains electricity, $/kWh */
    double fuel_cost_per_litre;      /* FCOST, price of petrol, $/litre */
};

/* Table II, transmission: a multi-ratio gearbox or a CVT. */
struct sim_transmission {
    enum sim_transmission_type type;
    int gears;                       /* IS, forward gears */
    double ratios[SIM_MAX_GEARS];    /* GR, first gear first */
    double upshift_rpm;              /* UPSHFT, motor speed above which to shift up */
    double downshift_rpm;            /* DNSHFT, motor speed below which to shift down */
    double cvt_rated_kw;             /* PRATT, rated CVT input power, kW */
    int cvt_rows;                    /* ITSTP, speed ratios in the map */
    double cvt_speed_ratios[SIM_CVT_MAX_ROWS];          /* TSTP, output/input, ascending */
    double cvt_eff_pct[SIM_CVT_MAX_ROWS][SIM_CVT_COLS]; /* ETAT, % */
};

/* Table II, motor: a DC series or shunt motor (Eq 27-43). */
struct sim_motor {
    enum sim_motor_type type;
    double rated_kw;                 /* P_r, rated power, kW */
    double base_rpm;                 /* n_r, rated (base) speed, rpm */
    double k_star;                   /* k*, combined constant, ohm/rpm (Eq 31) */
    double armature_ohm;             /* R_a, ohm */
    double field_ohm;                /* R_f, ohm */
    double max_power_ratio;          /* PMAX / P_r */
    double max_current_a;            /* AMAX, maximum armature current, A */
    int eff_rows;                    /* IMSTP, motor speeds in the map */
    double eff_rpm[SIM_MOTOR_MAX_ROWS];                   /* RMSTP, rpm, ascending */
    double eff_pct[SIM_MOTOR_MAX_ROWS][SIM_MOTOR_COLS];   /* ETAM, % */
};

/* Table II, controller: step-voltage battery switching or a chopper (Eq 44-47). */
struct sim_controller {
    enum sim_controller_type type;
    int steps;                              /* ICSTP */
    double fractions[SIM_MAX_STEPS];        /* CSTP, fraction of pack voltage, ascending */
    double resistances_ohm[SIM_MAX_STEPS];  /* RBAT, source resistance per step at 25 C and the deck's battery mass */
    double chopper_resistance_ohm;          /* RBAT(1), chopper source resistance, same reference */
};

/* Table II, battery: lead-acid golf-cart modules (Eq 48-58). */
struct sim_battery {
    double nominal_v;                /* VNOM, nominal pack voltage, V */
    double mass_kg;                  /* BM, pack mass, kg */
};

/* Table II, hybrid: a parallel engine on the motor shaft (Eq 59). */
struct sim_hybrid {
    bool present;                    /* IHYB */
    double speed_ratio;              /* HR, engine rpm / motor rpm */
    double coupling_pct;             /* ETAH, coupling efficiency, % */
    double engage_kmh;               /* VH, engagement speed, km/h */
    int gear;                        /* ISH, highest gear used with the engine, 1-based */
    double engine_mass_kg;           /* mass added to MM (the listing's 10 kg) */
    double fuel_l_per_kwh;           /* brake-specific fuel consumption, litre/kWh */
};

/* The driving schedule a deck asks for; resolved into speeds by the engine. */
struct sim_schedule_ref {
    enum sim_cycle cycle;
    double cruise_kmh;               /* SIM_CYCLE_CRUISE: the speed, km/h */
    double cruise_s;                 /* SIM_CYCLE_CRUISE: length of one pass, s */
    char file[SIM_PATH_MAX];         /* SIM_CYCLE_FILE: path as written in the deck */
    enum sim_speed_unit unit;        /* SIM_CYCLE_FILE: speed unit, if the file does not say */
    double time_step_s;              /* T, simulation increment, s */
    int repeat;                      /* passes of the schedule; 0 = until the battery is empty */
};

/* Table II, program option. */
struct sim_program {
    enum sim_program_option option;  /* IPROG */
    double max_discharge_pct;        /* DSMAX, design option limit, % */
    double max_deviation_kmh;        /* DVMAX, design option limit, km/h behind schedule */
    enum sim_compat compat;
};

struct sim_config {
    struct sim_vehicle vehicle;
    struct sim_environment env;
    struct sim_transmission trans;
    struct sim_motor motor;
    struct sim_controller ctl;
    struct sim_battery battery;
    struct sim_hybrid hybrid;
    struct sim_schedule_ref schedule;
    struct sim_program program;
};

/* One problem found in a deck.  line is 0 when the problem belongs to the
 * whole file; section and key are "" when they do not apply. */
struct sim_diag {
    int line;
    char section[24];
    char key[40];
    char text[200];
};

#define SIM_MAX_DIAGS 20

/* Problems found in one deck, in the order of their lines. */
struct sim_diags {
    char file[SIM_PATH_MAX];         /* the name to print: the path as the user gave it */
    int count;
    int dropped;                     /* problems found beyond SIM_MAX_DIAGS */
    struct sim_diag d[SIM_MAX_DIAGS];
};

enum sim_status {
    SIM_OK = 0,
    SIM_EDECK,                       /* the deck is not valid; see the sim_diags */
    SIM_ENOMEM,
    SIM_ENUMERIC                     /* a GSL call failed; the message says which */
};

/* Fill *cfg with the defaults of every optional key (see evsim-deck(5));
 * required keys are left NaN or unset so that a deck must give them. */
void sim_config_default(struct sim_config *cfg);

/* The reference test-bed vehicle of SPEC §11 with the hybrid, as shipped in
 * decks/testbed.deck; for tests and for front ends that want a car without a deck. */
void sim_config_reference(struct sim_config *cfg);

/* Parse a deck held in text[0..len) into *cfg, which should come from
 * sim_config_default().  diags->file names the deck in messages.  Returns
 * SIM_OK, or SIM_EDECK with every problem in *diags. */
enum sim_status sim_deck_parse(const char *text, size_t len, struct sim_config *cfg,
                               struct sim_diags *diags);

/* Check a configuration that did not come from a deck (line 0 in the diags). */
enum sim_status sim_config_validate(const struct sim_config *cfg, struct sim_diags *diags);

/* Format one problem as "file:line: [section] key: text" into buf. */
void sim_diag_format(const struct sim_diags *diags, int i, char *buf, size_t size);

/* What `evsim check` prints about a vehicle: the derived quantities of Eq 18,
 * 42-43 and 48-57 at the start of a run. */
struct sim_summary {
    double test_mass_kg;             /* VM, Eq 18 */
    double gross_mass_kg;            /* GVM, Eq 17 */
    double motor_mass_kg;            /* MM with the hybrid engine, Eq 42-43 */
    double engine_mass_kg;           /* the hybrid engine's part of MM */
    double frontal_area_m2;
    double max_motor_kw;             /* PMAX */
    double pack_voltage_v;           /* no-load pack voltage at full charge */
    double pack_capacity_ah;         /* at a steady 80 A per module-equivalent (Eq 50, 53) */
    double pack_energy_kwh;          /* capacity times nominal voltage */
    double modules;                  /* six-volt, 29 kg module equivalents */
    double pack_resistance_ohm;      /* top step (or chopper) source resistance at T (Eq 54-58) */
};

/* Derive the summary of a valid configuration: SIM_OK, or SIM_ENOMEM. */
enum sim_status sim_config_summary(const struct sim_config *cfg, struct sim_summary *out);

/* Names for printing. */
const char *sim_cycle_name(enum sim_cycle cycle);
const char *sim_compat_name(enum sim_compat compat);

/* The decks and schedules built into the binary (decks/ at build time). */
struct sim_builtin {
    const char *name;                /* file name, e.g. "testbed.deck" */
    const char *text;
    size_t len;
};

/* Look up a built-in file by name; NULL if there is none.  Index from 0 walks
 * them all with sim_builtin_at(). */
const struct sim_builtin *sim_builtin_find(const char *name);
const struct sim_builtin *sim_builtin_at(size_t index);

#endif /* EVSIM_SIM_H */
