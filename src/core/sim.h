/*
 * sim.h - the evsim simulation core: the one public header.
 *
 * evsim implements the 1983 AFIT program EVSIM (report AU-AFIT-EN-TR-83-4).
 * A front end fills a struct sim_config (from sim_config_default() and a deck
 * read with sim_deck_parse()), checks it with sim_config_validate() and asks
 * for a sim_summary.  The core never prints, never reads files and never
 * exits: decks come in as text buffers, problems go out as sim_diag records.
 *
 * The core checks every GSL status itself: a front end turns GSL's aborting
 * handler off (gsl_set_error_handler_off) before it uses the core.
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

enum sim_program_option { SIM_PROGRAM_EVALUATE, SIM_PROGRAM_DESIGN };

/* Driving schedules the core carries (report ch. III, docs/design.md §9). */
enum sim_cycle {
    SIM_CYCLE_UDDS,             /* EPA urban schedule, the report's FUDS */
    SIM_CYCLE_HWFET,
    SIM_CYCLE_US06,
    SIM_CYCLE_J227A_B,
    SIM_CYCLE_J227A_C,
    SIM_CYCLE_J227A_D,
    SIM_CYCLE_CRUISE,           /* constant speed, the report's range test */
    SIM_CYCLE_FILE,             /* a user's two-column file */
    SIM_CYCLE_WLTC,             /* WLTC class 3b, UN GTR No. 15, and its phases */
    SIM_CYCLE_WLTC_LOW,
    SIM_CYCLE_WLTC_MEDIUM,
    SIM_CYCLE_WLTC_HIGH,
    SIM_CYCLE_WLTC_EXTRA_HIGH
};

enum sim_speed_unit { SIM_UNIT_UNSTATED, SIM_UNIT_KMH, SIM_UNIT_MPH };

/* Component kinds, as the driver classes are kinds of driver: each kind of
 * motor, power stage, battery and transmission is one file's const row of
 * a table, and a configuration names its kind by a pointer to that row (so
 * the kind's operations are one load away in the simulation's inner loop,
 * and a config that names no row cannot be mistaken for one that does).
 * The rows carry the words the front ends show; what a kind does is the
 * core's own, behind ops.  docs/style.md "A new component kind". */
struct sim_motor_ops;

struct sim_config;
struct sim_gauge;
struct sim_record;
struct sim_summary;

struct sim_motor_kind {
    const char *word;                /* the deck's [motor] type = WORD */
    const char *title;               /* `check`'s name of it; the report's, in capitals */
    const char *description;         /* one line for evsim-deck(5) */
    int card_code;                   /* the card deck's MTYP; -1 for a kind it cannot name */
    /* What `check` says of cfg's motor, with its summary s. */
    void (*summary)(const struct sim_config *cfg, const struct sim_summary *s, char *out,
                    size_t n);
    /* The report's lines of it (each ending in a newline). */
    void (*report)(const struct sim_config *cfg, char *out, size_t n);
    /* The gauges' line for its load in record r: a DC motor's armature
     * current against its limit, a synchronous motor's torque against its
     * envelope at its speed. */
    void (*gauge)(const struct sim_config *cfg, const struct sim_record *r,
                  struct sim_gauge *out);
    const struct sim_motor_ops *ops;
};

/* The tables, from 0 until NULL; a kind by its deck word (any case) or its
 * card code, NULL if none. */
const struct sim_motor_kind *sim_motor_kind_at(size_t i);
const struct sim_motor_kind *sim_motor_kind_find(const char *word);
const struct sim_motor_kind *sim_motor_kind_card(int card_code);

struct sim_config;
struct sim_record;
struct sim_stage_ops;

/* One line of the dashboard's gauges. */
struct sim_gauge {
    const char *label;               /* "step" */
    double fraction;                 /* of the bar, 0-1 */
    char value[32];                  /* "3 of 5" */
};

/* A kind of power stage: the controller hardware between pack and motor. */
struct sim_stage_kind {
    const char *word;                /* the deck's [controller] type = WORD */
    const char *title;               /* a name for sentences: "battery switching" */
    const char *description;         /* one line for evsim-deck(5) */
    int card_code;                   /* the card deck's CTYP; -1 for a kind it cannot name */
    double dwell_s;                  /* how long it holds a state before it switches again
                                        (a step stage's contactors), s; 0 for none */
    bool regenerates;                /* it brakes with the motor (the dashboard's REGEN) */
    int pedal_notches;               /* a continuous stage's accelerator in the dashboard:
                                        its notches to the most (a chopper's 20, 5 % of its
                                        voltage; an inverter's 10, 10 % of the motor's
                                        torque); 0 for a stage of steps, which are its notches */
    /* What `check` says of cfg's stage, with the pack at rest at pack_v V. */
    void (*summary)(const struct sim_config *cfg, double pack_v, char *out, size_t n);
    /* The report's lines of it (each ending in a newline). */
    void (*report)(const struct sim_config *cfg, char *out, size_t n);
    /* Its size in a word or two: "5 steps", "chopper". */
    void (*brief)(const struct sim_config *cfg, char *out, size_t n);
    /* The gauges' line for the state in record r (motor_v_max: sim_state's). */
    void (*gauge)(const struct sim_config *cfg, const struct sim_record *r, double motor_v_max,
                  struct sim_gauge *out);
    const struct sim_stage_ops *ops;
};

const struct sim_stage_kind *sim_stage_kind_at(size_t i);
const struct sim_stage_kind *sim_stage_kind_find(const char *word);
const struct sim_stage_kind *sim_stage_kind_card(int card_code);

struct sim_transmission_ops;

/* A kind of transmission between the motor and the rear axle. */
struct sim_transmission_kind {
    const char *word;                /* the deck's [transmission] type = WORD */
    const char *title;               /* a name for sentences: "gearbox" */
    const char *description;         /* one line for evsim-deck(5) */
    int card_code;                   /* the card deck's IS: 0 for a CVT, 1 for any count of
                                        gears; -1 for a kind it cannot name */
    /* What `check` says of cfg's transmission. */
    void (*summary)(const struct sim_config *cfg, char *out, size_t n);
    /* The report's lines of it (each ending in a newline). */
    void (*report)(const struct sim_config *cfg, char *out, size_t n);
    /* The gauges' gear and motor speed in record r: "2/4  3000 rpm". */
    void (*gear_text)(const struct sim_config *cfg, const struct sim_record *r, char *out,
                      size_t n);
    const struct sim_transmission_ops *ops;
};

const struct sim_transmission_kind *sim_transmission_kind_at(size_t i);
const struct sim_transmission_kind *sim_transmission_kind_find(const char *word);
const struct sim_transmission_kind *sim_transmission_kind_card(int card_code);

struct sim_battery_ops;

struct sim_summary;

/* A kind of battery: its cells' chemistry and how the pack is built of them. */
struct sim_battery_kind {
    const char *word;                /* the deck's [battery] type = WORD */
    const char *title;               /* a name for sentences: "lead-acid" */
    const char *description;         /* one line for evsim-deck(5) */
    int card_code;                   /* the card deck has none: -1 */
    /* What `check` says of cfg's pack, with its summary s. */
    void (*summary)(const struct sim_config *cfg, const struct sim_summary *s, char *out,
                    size_t n);
    /* The report's lines of it (each ending in a newline). */
    void (*report)(const struct sim_config *cfg, char *out, size_t n);
    const struct sim_battery_ops *ops;
};

const struct sim_battery_kind *sim_battery_kind_at(size_t i);
const struct sim_battery_kind *sim_battery_kind_find(const char *word);
const struct sim_battery_kind *sim_battery_kind_card(int card_code);

/* The forward gears of cfg's transmission a driver or the engine's gear
 * limit can name, or 0 for one without gears (a CVT). */
int sim_transmission_gears(const struct sim_config *cfg);

/* The states of cfg's power stage that a driver picks by number beyond
 * off (a step stage's steps), or 0 for a stage whose voltage is continuous
 * (a chopper: a driver asks it for a voltage). */
int sim_stage_steps(const struct sim_config *cfg);

/* The accelerator's notches on cfg's power stage, off not counted: its
 * steps, or a continuous stage's kind's pedal_notches. */
int sim_stage_pedal_notches(const struct sim_config *cfg);

/* How the road load is taken (docs/design.md §1): the report's rolling and
 * air terms (Eq 1-5) from the car's build, or a chassis dynamometer's
 * coastdown coefficients F = A + B v + C v^2 at an equivalent test weight. */
enum sim_road_load { SIM_ROAD_REPORT, SIM_ROAD_COASTDOWN };

/* Table II, vehicle. */
struct sim_vehicle {
    enum sim_road_load road_load;   /* the report's (default) or a coastdown's */
    double target_a_lbf;        /* coastdown A, lbf (the EPA's target coefficient) */
    double target_b_lbf_per_mph;    /* coastdown B, lbf/mph */
    double target_c_lbf_per_mph2;   /* coastdown C, lbf/mph^2 */
    double test_mass_kg;        /* coastdown: the equivalent test weight, replacing Eq 18, kg */
    double drag_coefficient;    /* C_D, dimensionless */
    double frontal_area_m2;     /* FA, m^2, before any design rescaling (Eq 21) */
    double payload_kg;          /* PM, full payload; the test mass carries half (Eq 18) */
    double fixed_mass_kg;       /* FM, body, seats, instruments, kg */
    double rolling_radius_m;    /* r, tyre rolling radius, m */
    double rolling_coefficient; /* C_R*, rolling coefficient at zero speed (Eq 2) */
    double axle_ratio;          /* AR, rear-axle reduction */
    double max_speed_kmh;       /* VMAX, maximum design speed: the rated speed of Eq 23, km/h */
    double aux_kw;              /* auxiliary load from the pack, kW, at every moment */
};

/* Table II, other parameters: the environment. */
#define SIM_MAX_GRADE_POINTS 32

struct sim_environment {
    double temperature_c;            /* T, ambient and electrolyte temperature, deg C */
    double electricity_cost_per_kwh; /* ECOST, price of mains electricity, $/kWh */
    double fuel_cost_per_litre;      /* FCOST, price of petrol, $/litre */
    /* Disturbances (report ch. V): none in the report's evaluations. */
    double grade_pct;                /* constant road grade, %, uphill positive */
    int grade_points;                /* grade profile: (km, %) pairs, linear between */
    double grade_profile[2 * SIM_MAX_GRADE_POINTS];
    double hill_start_km, hill_length_km, hill_grade_pct;   /* one simulated hill */
    double headwind_kmh;             /* constant head wind, km/h (negative: tail wind) */
    double gust_kmh;                 /* gusts up to this on top of it, km/h */
    double gust_period_s;            /* one gust every this, s */
};

/* Grade (%) at a distance (km) and head wind (km/h) at a time (s). */
double sim_grade_pct(const struct sim_environment *env, double km);
double sim_headwind_kmh(const struct sim_environment *env, double t_s);

/* Table II, transmission: a multi-ratio gearbox or a CVT. */
struct sim_transmission {
    const struct sim_transmission_kind *kind;   /* its row of the transmission kinds */
    int gears;                       /* IS, forward gears */
    double ratios[SIM_MAX_GEARS];    /* GR, first gear first */
    double upshift_rpm;              /* UPSHFT, motor speed above which to shift up */
    double downshift_rpm;            /* DNSHFT, motor speed below which to shift down */
    double cvt_rated_kw;             /* PRATT, rated CVT input power, kW */
    int cvt_rows;                    /* ITSTP, speed ratios in the map */
    double cvt_speed_ratios[SIM_CVT_MAX_ROWS];          /* TSTP, output/input, ascending */
    double cvt_eff_pct[SIM_CVT_MAX_ROWS][SIM_CVT_COLS]; /* ETAT, % */
    double single_ratio;             /* a single-speed reducer's ratio, motor / axle input */
    double single_eff_pct;           /* its efficiency, %, constant */
    double single_mass_factor;       /* the inertia's rotating-mass factor with it (Eq 19's
                                        role), dimensionless */
};

/* Table II, motor: a DC series or shunt motor (Eq 27-43), or a permanent-magnet
 * synchronous motor of today (docs/design.md §17.4). */
struct sim_motor {
    const struct sim_motor_kind *kind;   /* its row of the motor kinds (sim_motor_kind_at) */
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
    double peak_power_kw;            /* pm: peak power, kW */
    double max_speed_rpm;            /* pm: most speed, rpm */
    double constant_power_ratio;     /* pm: most speed over base speed */
    double copper_loss_pct;          /* pm: copper loss at peak torque, % of peak power */
    double iron_loss_pct;            /* pm: iron loss at base speed, % of peak power */
    double windage_loss_pct;         /* pm: friction and windage at base speed, % */
};

/* Table II, controller: step-voltage battery switching or a chopper (Eq 44-47). */
struct sim_controller {
    const struct sim_stage_kind *kind;      /* its row of the power-stage kinds */
    int steps;                              /* ICSTP */
    double fractions[SIM_MAX_STEPS];        /* CSTP, fraction of pack voltage, ascending */
    double resistances_ohm[SIM_MAX_STEPS];  /* RBAT, source resistance per step at 25 C and the deck's battery mass */
    double chopper_resistance_ohm;          /* RBAT(1), chopper source resistance, same reference */
    double inverter_loss_pct;               /* an inverter's loss at full current, % of the
                                               motor's peak power */
};

/* Table II, battery: lead-acid golf-cart modules (Eq 48-58), or a lithium-ion
 * pack of today (docs/design.md §17.3). */
struct sim_battery {
    const struct sim_battery_kind *kind;   /* its row of the battery kinds */
    double nominal_v;                /* VNOM, nominal pack voltage, V (li-ion: NaN for
                                        its default) */
    double mass_kg;                  /* BM, pack mass, kg (li-ion: NaN for its default) */
    double energy_kwh;               /* li-ion: usable energy, kWh */
    double soc_min_pct, soc_max_pct; /* li-ion: the usable window of the cells' charge, % */
    double r0_ohm_ah;                /* li-ion: a cell's series resistance times its capacity,
                                        ohm Ah */
    double r1_ohm_ah;                /* li-ion: its RC pair's resistance likewise, ohm Ah */
    double rc_tau_s;                 /* li-ion: the RC pair's time constant, s */
    double discharge_c;              /* li-ion: discharge power limit, usable energies an hour */
    double charge_c;                 /* li-ion: charge power limit likewise */
    double specific_energy_wh_kg;    /* li-ion: usable energy per kg of pack, for its mass */
    double initial_charge_pct;       /* li-ion: the charge a run starts at, % of the window */
    double charger_eff_pct;          /* the charger's efficiency from the wall to the cells, % */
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

/* The increments a run may go by (a deck's time_step_s, --step, a
 * recording's step), s. */
#define SIM_STEP_MIN_S 0.001
#define SIM_STEP_MAX_S 10.0

/* The driving schedule a deck asks for; resolved into speeds by the engine. */
struct sim_schedule_ref {
    enum sim_cycle cycle;
    double cruise_kmh;               /* SIM_CYCLE_CRUISE: the speed, km/h */
    double cruise_s;                 /* SIM_CYCLE_CRUISE: length of one pass, s */
    double cruise_ramp_kmh_s;        /* SIM_CYCLE_CRUISE: the schedule's climb from rest, km/h per s (0: at once) */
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
    char item[64];                   /* card decks: "READ 5 (motor) KMOT", printed instead */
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
    SIM_ENUMERIC,                    /* a GSL call failed; the message says which */
    SIM_EFINISHED,                   /* the run has already ended */
    SIM_ENOCONVERGE,                 /* the design option found no vehicle */
    SIM_EDRIVER                      /* a driver failed; sim_driver_fault() says how */
};

/* A programming error in the core (a step re-entered, an argument no
 * caller should give) is told to this hook, what failed and where; the core
 * then aborts, unless the hook does not return (a test's longjmp).  By
 * default nothing is said. */
typedef void (*sim_assert_fn)(const char *cond, const char *file, int line);
void sim_set_assert_hook(sim_assert_fn fn);

/* Fill *cfg with the defaults of every optional key (see evsim-deck(5));
 * required keys are left NaN or unset so that a deck must give them. */
void sim_config_default(struct sim_config *cfg);

/* The reference test-bed vehicle of docs/design.md §11 with the hybrid, as shipped in
 * decks/testbed.deck; for tests and for front ends that want a car without a deck. */
void sim_config_reference(struct sim_config *cfg);

/* Parse a deck held in text[0..len) into *cfg, which should come from
 * sim_config_default().  diags->file names the deck in messages.  Returns
 * SIM_OK, or SIM_EDECK with every problem in *diags. */
enum sim_status sim_deck_parse(const char *text, size_t len, struct sim_config *cfg,
                               struct sim_diags *diags);

/* Set one key of *cfg as a deck's line "key = value" in its [section]
 * would, with the deck's checks and messages (line 0 in the diags): after
 * a deck is read, the command line's --set.  A list or a table is given
 * whole (a table row after row), and keeps the count of its pair (a map's
 * rows and their axis).  The relations between keys are left to
 * sim_config_validate() after the last.  SIM_OK, or SIM_EDECK with the
 * problem in *diags. */
enum sim_status sim_deck_set(struct sim_config *cfg, const char *section, const char *key,
                             const char *value, struct sim_diags *diags);

/* Check a configuration that did not come from a deck (line 0 in the diags). */
enum sim_status sim_config_validate(const struct sim_config *cfg, struct sim_diags *diags);

/* Format one problem as "file:line: [section] key: text" into buf: its
 * place, "file:line" ("file" for the whole file), and what it is,
 * "[section] key: text" (a card deck's READ item for the section and key). */
void sim_diag_format(const struct sim_diags *diags, int i, char *buf, size_t size);
void sim_diag_where(const struct sim_diags *diags, int i, char *buf, size_t size);
void sim_diag_text(const struct sim_diags *diags, int i, char *buf, size_t size);

/* How far apart two words are, for a "did you mean" (a deck's keys, the
 * commands): the letters to insert, delete or change (a's case ignored) to
 * make b of a; 99 for a word of more than 46. */
int sim_word_distance(const char *a, const char *b);

/* Is a word `distance` edits from name near enough to suggest ("did you
 * mean"): within about a third of name's length. */
bool sim_word_near(const char *name, int distance);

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
    double modules;                  /* six-volt, 29 kg module equivalents; li-ion: cells in
                                        series */
    double battery_mass_kg;          /* the pack's mass (li-ion: its default if not given) */
    double pack_resistance_ohm;      /* top step (or chopper) source resistance at T (Eq 54-58) */
};

/* Derive the summary of a valid configuration: SIM_OK, or SIM_ENOMEM. */
enum sim_status sim_config_summary(const struct sim_config *cfg, struct sim_summary *out);

/* ---- Driving schedules (report ch. III, docs/design.md §9). ---- */

struct sim_schedule;

/* The mile the core converts mph schedules with: 1.609344 km, or the
 * listing's 1.609 in 1983 mode. */
double sim_mile_km(enum sim_compat compat);

/* A schedule from a two-column text file of time (s) and speed held in
 * text[0..len): commas or white space between the columns, '#' comments, and
 * an optional header line whose words state the unit ("seconds,mph",
 * "time_s,speed_kmh").  unit says it for a file whose header does not; it is
 * an error for the two to disagree or for neither to say.  The first time is
 * 0 and times increase.  diags->file names the file in messages. */
enum sim_status sim_schedule_parse(const char *text, size_t len, enum sim_speed_unit unit,
                                   enum sim_compat compat, struct sim_schedule **out,
                                   struct sim_diags *diags);

/* A schedule the core carries: udds, hwfet, us06 (from the built-in copies of
 * decks/), the SAE J227a B, C and D cycles, or a cruise.  SIM_EDECK for
 * SIM_CYCLE_FILE, which needs sim_schedule_parse(). */
enum sim_status sim_schedule_make(const struct sim_schedule_ref *ref, enum sim_compat compat,
                                  struct sim_schedule **out, struct sim_diags *diags);

/* What a schedule may hold, however it is made (a file, a recording): its
 * points, and its length (past it costs and ranges are noise: 11.6 days). */
#define SIM_SCHEDULE_MAX_POINTS 2000000
#define SIM_SCHEDULE_MAX_S 1.0e6
#define SIM_SCHEDULE_MAX_KMH 400.0

/* A schedule from n points (t strictly increasing from 0 to at most
 * SIM_SCHEDULE_MAX_S, speeds km/h from 0 to SIM_SCHEDULE_MAX_KMH, at most
 * SIM_SCHEDULE_MAX_POINTS of them). */
enum sim_status sim_schedule_from_points(const double *t_s, const double *v_kmh, size_t n,
                                         const char *name, struct sim_schedule **out);

struct sim_schedule *sim_schedule_clone(const struct sim_schedule *s);
void sim_schedule_free(struct sim_schedule *s);

/* Length of one pass (s), its points and name. */
double sim_schedule_duration(const struct sim_schedule *s);
size_t sim_schedule_count(const struct sim_schedule *s);
double sim_schedule_time(const struct sim_schedule *s, size_t i);
double sim_schedule_point_kmh(const struct sim_schedule *s, size_t i);
const char *sim_schedule_name(const struct sim_schedule *s);

/* Scheduled speed (km/h) at time t of a pass, repeating the pass for t past
 * its end (a schedule is driven pass after pass). */
double sim_schedule_speed_kmh(const struct sim_schedule *s, double t_s);

/* Distance (km) of one pass driven exactly. */
double sim_schedule_distance_km(const struct sim_schedule *s);

/* ---- The simulation (report ch. III). ---- */

/* Forward-facing mode: what drives an increment instead of the schedule. */
struct sim_command {
    int step;                        /* step-voltage controller: 0 off, 1 .. steps */
    double motor_v;                  /* chopper: motor voltage asked for, V (held to its maximum) */
    double brake;                    /* service brake, 0 (off) to 1 (SIM_BRAKE_MAX_G) */
    int clutch;                      /* hybrid clutch: -1 at the engagement speed, 0 out, 1 in */
};

#define SIM_BRAKE_MAX_G 0.7          /* full brake decelerates the test mass at 0.7 g */

/* How the schedule's segment at an increment was driven. */
enum sim_phase { SIM_PHASE_FOLLOW, SIM_PHASE_COAST, SIM_PHASE_BRAKE };

/* One increment's outputs: docs/design.md §8's columns and what the dashboard shows. */
struct sim_record {
    double t_s;                      /* time at the end of the increment */
    double sched_kmh;                /* scheduled speed then */
    double speed_kmh;                /* actual (terminal) speed */
    double deviation_kmh;            /* actual - scheduled */
    double f_roll_n, f_air_n, f_accel_n;  /* F_R, F_D, F_AC at the average speed */
    double wheel_kw;                 /* road-load power P (Eq 12) */
    double motor_kw;                 /* motor shaft output */
    double engine_kw;                /* hybrid engine output at the motor shaft */
    double regen_kw;                 /* power reaching the motor while decelerating */
    double regen_pack_kw;            /* what regeneration put into the pack, kW (§17.5 of
                                        docs/design.md) */
    int gear;                        /* 1-based; 0 with a CVT */
    double motor_rpm;
    double engine_rpm;               /* 0 when the engine is not engaged */
    int step;                        /* step-voltage: 1-based step in use, 0 none; chopper: 0 */
    double motor_v;                  /* motor voltage V_M */
    double armature_a;               /* I_a */
    double battery_a;                /* pack current I_B */
    double battery_v;                /* pack terminal voltage */
    double battery_kw;               /* pack terminal output */
    double discharge_pct;            /* DF after the increment (Eq 51-52) */
    double charge_ah;                /* charge drawn so far, module-referred (Eq 53), Ah */
    bool current_limited;            /* the current limit bounded the motor */
    bool voltage_limited;            /* the pack's voltage bounded the motor */
    bool engine_engaged;
    double accel;                    /* the accelerator, 0-1: the state asked of the power stage
                                        (a driver's command; following the schedule, the one
                                        the stage chose) as a share of its most */
    double brake;                    /* the service brake a driver applied, 0-1 of
                                        SIM_BRAKE_MAX_G (the schedule followed applies none) */
    double fuel_l_h;                 /* the hybrid engine's fuel rate, L/h */
    enum sim_phase phase;
    int pass;                        /* 1-based pass of the schedule */
};

/* Why a run ended. */
enum sim_end {
    SIM_RUNNING = 0,
    SIM_END_SCHEDULE,                /* the schedule's passes are done */
    SIM_END_BATTERY,                 /* 100 % discharge */
    SIM_END_NO_DRAIN,                /* until-empty, but a pass drew no charge */
    SIM_END_PASS_LIMIT               /* until-empty stopped at SIM_MAX_PASSES */
};

#define SIM_MAX_PASSES 10000

/* Running totals (docs/design.md §8's recap and more). */
struct sim_totals {
    double time_s;
    double distance_km;
    double motor_kwh;                /* motor shaft output */
    double motor_input_kwh;          /* motor electrical input */
    double engine_kwh;
    double regen_kwh;                /* regeneration energy available */
    double regen_pack_kwh;           /* regeneration energy into the pack (§17.5 of
                                        docs/design.md) */
    double aux_kwh;                  /* the auxiliaries' energy from the pack (§17.6) */
    double wall_kwh;                 /* the energy from the wall to put back what the cells
                                        gave, through the charger (§17.6) */
    bool reports_wall;               /* the run says it (a pack of today: the report's keeps
                                        its cost basis of docs/design.md §8 alone) */
    double battery_kwh;              /* pack terminal output, integral of V_B I_B */
    double battery_chemical_kwh;     /* no-load voltage times current: what the cells gave */
    double battery_loss_kwh;         /* I^2 R in the pack and its switching network */
    double controller_loss_kwh;      /* chopper losses (Eq 44) */
    double ah;                       /* charge drawn, referred to the report's module (Eq 53) */
    double discharge_pct;            /* at the end */
    double fuel_l;
    double electric_cost;            /* $: energy / 0.6 * price (battery energy; 1983: motor) */
    double fuel_cost;                /* $ */
    double electric_cost_per_km, fuel_cost_per_km;
    bool cost_from_motor;            /* the 1983 basis: motor output, not battery output */
    double rms_deviation_kmh;
    double max_deviation_kmh;        /* largest |actual - scheduled| */
    double max_behind_kmh;           /* largest scheduled - actual */
    double end_speed_kmh;            /* speed at the end */
    long increments;
    int passes;                      /* passes begun */
    enum sim_end end;
};

struct sim;

/* A simulation of cfg (valid) over schedule (copied).  Returns SIM_OK,
 * SIM_ENOMEM or SIM_ENUMERIC. */
enum sim_status sim_create(const struct sim_config *cfg, const struct sim_schedule *schedule,
                           struct sim **out);
void sim_free(struct sim *s);

/* Advance one increment of dt seconds (cut short at the schedule's end):
 * backward-facing, following the schedule, when cmd is NULL; forward-facing
 * under cmd otherwise.  Fills *out.  SIM_ENUMERIC (with sim_cause()) if a
 * model met a numerical failure; calling it after the run has ended is a
 * programming error. */
enum sim_status sim_step(struct sim *s, double dt, const struct sim_command *cmd,
                         struct sim_record *out);

/* What a command would do from v_kmh on a level, still road with the pack
 * as it is now, over one increment of dt with the electric drive alone: the
 * acceleration, km/h per s.  The sim is left as it was.  SIM_ENUMERIC if the
 * balance cannot be solved (sim_cause says why). */
enum sim_status sim_probe_accel(struct sim *s, double v_kmh, const struct sim_command *cmd,
                                double dt, double *accel_kmh_s);

/* Has the run ended, and why; the totals so far. */
bool sim_finished(const struct sim *s);
void sim_get_totals(const struct sim *s, struct sim_totals *out);
double sim_time(const struct sim *s);
double sim_speed_kmh(const struct sim *s);
const struct sim_schedule *sim_get_schedule(const struct sim *s);
const char *sim_cause(const struct sim *s);

/* The vehicle as the run sees it (after any design change). */
const struct sim_config *sim_get_config(const struct sim *s);
double sim_test_mass_kg(const struct sim *s);

/* The schedule's speed (km/h) at the run's time t_s, pass after pass as the
 * run drives them, at rest once its passes are done (before the start, the
 * start's). */
double sim_schedule_at(const struct sim *s, double t_s);

/* ---- The window sticker (docs/design.md §17.8). ---- */

#define SIM_LABEL_KWH_PER_GALLON 33.705   /* the EPA's gallon of petrol in electricity */
#define SIM_LABEL_ADJUSTMENT 0.7          /* the label's: the unadjusted figures over 0.7 */
#define SIM_LABEL_CITY_SHARE 0.55         /* combined: 55 % city, 45 % highway */
#define SIM_LABEL_START_CHARGE_PCT 50.0   /* the cycles' runs start mid-window */
#define SIM_LABEL_STEP_S 0.05             /* the 0-60 mph run's increment */

struct sim_label {
    double udds_unadjusted_mpge;     /* the UDDS from the wall, MPGe */
    double hwfet_unadjusted_mpge;    /* the HWFET likewise */
    double city_kwh_per_100mi;       /* the UDDS from the wall over 0.7, kWh/100 mi */
    double highway_kwh_per_100mi;    /* the HWFET likewise */
    double combined_mpge;            /* 55 % city, 45 % highway, of the consumption */
    double range_mi;                 /* the usable energy over the pack's combined use */
    double accel_0_60_mph_s;         /* from rest at full pedal; NaN if it never gets there */
};

/* The label of a valid configuration cfg: its UDDS and HWFET run
 * backward-facing from the middle of a lithium-ion pack's window (a
 * lead-acid pack's from full), and a full-pedal run from rest.  SIM_OK,
 * SIM_ENOMEM, or a run's failure (SIM_ENUMERIC). */
enum sim_status sim_label(const struct sim_config *cfg, struct sim_label *out);

/* ---- The design option (docs/design.md §8). ---- */

/* Why a design iteration stopped. */
enum sim_design_reason {
    SIM_DESIGN_MET,                  /* the whole schedule ran within the limits */
    SIM_DESIGN_BATTERY,              /* discharge passed DSMAX: 100 kg of battery added */
    SIM_DESIGN_MOTOR                 /* the car fell DVMAX behind: 1 kW of motor added */
};

/* One iteration, as the listing prints it. */
struct sim_design_step {
    int iteration;                   /* 1-based */
    enum sim_design_reason reason;
    double stopped_s;                /* time into the run at which it stopped */
    double discharge_pct;            /* then */
    double deviation_kmh;            /* then (actual - scheduled) */
    double battery_kg;               /* for the next iteration (the final ones when met) */
    double motor_kw;
    double test_mass_kg;
    double frontal_area_m2;
};

typedef void (*sim_design_fn)(void *ctx, const struct sim_design_step *step);

#define SIM_DESIGN_MAX_ITERATIONS 500

/* Run the design option on cfg (its [program] limits) over schedule with
 * increments of dt: iterate battery mass and motor power until a run keeps
 * within both limits.  Each iteration goes to fn (may be NULL).  On SIM_OK,
 * *final holds the final vehicle and *totals its run.  SIM_ENOCONVERGE if
 * SIM_DESIGN_MAX_ITERATIONS were not enough. */
enum sim_status sim_design(const struct sim_config *cfg, const struct sim_schedule *schedule,
                           double dt, sim_design_fn fn, void *ctx, struct sim_config *final,
                           struct sim_totals *totals);

/* The vehicle of cfg with another motor or battery, as the design option
 * changes them: the motor rated motor_kw by Eq 38-39 (k*, R_a, R_f divided
 * and the current limit multiplied by the power ratio), the pack of
 * battery_kg with its source resistances by Eq 58, and the frontal area by
 * Eq 21 from the test masses (Eq 18) before and after.  A size of 0 keeps
 * the deck's; the two are independent (the design option's sqrt(R) growth
 * of the pack with the motor is its own).  SIM_OK, or model_build's status. */
enum sim_status sim_config_resize(const struct sim_config *cfg, double motor_kw,
                                  double battery_kg, struct sim_config *out);

/* ---- Who decides the command (report ch. IV-V, docs/design.md §10). ---- */

/* The power stage a controller drives (Table IV): the deck's own controller,
 * three states (off, half and full pack: a contactor controller), six (off
 * and five battery-switching steps) or 256 (an 8-bit chopper). */
#define SIM_STAGE_DECK 0

/* A vehicle whose controller is the power stage of `states` (3, 6, 256, or
 * SIM_STAGE_DECK for cfg's own): the steps or chopper are built from cfg's
 * pack and source resistances.  SIM_EDECK for another number. */
enum sim_status sim_config_power_stage(const struct sim_config *cfg, int states,
                                       struct sim_config *out);

/* The vehicle's state, as a controller measures it. */
struct sim_state {
    double t_s;
    double speed_kmh;
    double motor_v;                  /* measured motor voltage (last increment) */
    double armature_a;
    double motor_rpm;                /* last increment */
    int step;                        /* step stage: the step in use (0 off); chopper: 0 */
    int gear;                        /* 1-based; 0 with a CVT */
    double pack_v;                   /* no-load pack voltage now */
    double motor_v_max;              /* the most the power stage could give at rest, V */
    bool limited;                    /* the last increment met the current or voltage limit */
    double discharge_pct;
    double distance_km;
};

void sim_get_state(const struct sim *s, struct sim_state *out);

/* Change the power stage of a running sim (3, 6, 256 or SIM_STAGE_DECK, the
 * deck's own), as a controller that brings its own stage takes over; the car
 * carries on from where it is.  SIM_EDECK for another number, SIM_ENOMEM. */
enum sim_status sim_set_power_stage(struct sim *s, int states);

/* A kind of driver, as htop's meter classes are kinds of meter: one row of
 * the core's table, which the command line, recordings, the history, the
 * dashboard and `evsim compare` all look drivers up in.  The table is the
 * core's (sim_driver_class_at); a new controller is one file and one row. */
struct sim_driver_ops;               /* what the class does: the core's own */

/* Which of the report's comparisons a class takes part in (`evsim compare`). */
#define SIM_COMPARE_STAGES 1         /* Table IV: on each power stage of 3, 6 and 256 states */
#define SIM_COMPARE_REGULATORS 2     /* Table VII: its shown variants on the 8-bit stage */

#define SIM_DRIVER_SHOWN_MAX 4

struct sim_driver_class {
    const char *name;                /* the command-line word (--controller NAME[:VARIANT]),
                                        and the recordings' and the history's */
    const char *title;               /* in a sentence: "the microcomputer" */
    const char *variant_word;        /* what a variant is called: "type", "case"; NULL for none */
    int variant_min, variant_max;    /* the variants it takes; 0, 0 for none */
    int shown[SIM_DRIVER_SHOWN_MAX]; /* those the report compares and the dashboard's key steps
                                        through, 0-ended; the first is the default */
    const char *arg;                 /* a controller of the user's own: what follows "NAME:"
                                        ("FILE", "COMMAND"); NULL for the built-in ones */
    bool wants_text;                 /* the front end reads the file arg names into the spec */
    char key;                        /* the dashboard's key that hands it the wheel (again: its
                                        next shown variant), 0 for none */
    const char *key_label;           /* the key's word on the status line, NULL to leave it off */
    unsigned compare;                /* SIM_COMPARE_* */
    const struct sim_driver_ops *ops;
};

/* The table, from 0 until NULL; a class by its name, NULL if none. */
const struct sim_driver_class *sim_driver_class_at(size_t i);
const struct sim_driver_class *sim_driver_class_find(const char *name);

/* How a front end serves a controller of the user's own: the core never
 * starts a program or prints, so the front end does it for the driver. */
struct sim_driver_host {
    void *ctx;
    /* exec: start the program `command` (split as a shell would, no shell);
     * 0 with *link its handle, or -1 with why. */
    int (*start)(void *ctx, const char *command, void **link, char *why, size_t n);
    /* Send it one line and wait for one back (without their newlines; reply
     * NULL: send it and wait for none): 0; -1 with why if it exited or did
     * not answer (or take the line) within its time. */
    int (*ask)(void *ctx, void *link, const char *line, char *reply, size_t n, char *why,
               size_t why_n);
    /* End it (its input closed, then killed if it lingers) and reap it. */
    void (*stop)(void *ctx, void *link);
    /* A line the controller printed (lua's print, a program's stderr), or
     * NULL to drop them. */
    void (*say)(void *ctx, const char *line);
};

/* Who drives, as a front end asks for it.  cls NULL is nobody: you at the
 * pedal in the dashboard, the schedule itself in a batch run. */
struct sim_driver_spec {
    const struct sim_driver_class *cls;
    int variant;                     /* micro type 1-3, LQR case 1-8; 0 for a class without */
    /* A controller of the user's own (a class with an arg): */
    const char *source;              /* lua: the script's file; exec: the command, as given */
    const char *text;                /* lua: the script, text[0..len), which the front end
                                        read and keeps while the driver lives */
    size_t len;
    const struct sim_driver_host *host;   /* the front end's services, or NULL */
};

/* Why a driver failed: a fault of the controller's own making (a script
 * that does not load or run, a reply that is not one), or a controller that
 * went silent (its program exited or did not answer in time). */
enum sim_fault_kind { SIM_FAULT_NONE, SIM_FAULT_CONTROLLER, SIM_FAULT_SILENT };

struct sim_driver_fault {
    enum sim_fault_kind kind;
    char text[400];                  /* "pi.lua:12: attempt to ...", what the program said */
};

/* "operator", "micro:3", "lqr:8", "lua:FILE": the spec it names, false if
 * none.  For a class without variants the word is its name alone; for one
 * of the user's own, source points into word after the colon. */
bool sim_driver_parse(const char *word, struct sim_driver_spec *out);

/* What --controller takes, for a message: "operator, micro:1, micro:2, ..." */
void sim_driver_choices(char *out, size_t n);

/* The spec's name for showing: "operator", "micro 2", "LQR case 3". */
void sim_driver_describe(const struct sim_driver_spec *spec, char *out, size_t n);

/* The first variant of the class that works the power stage of `states`
 * states by itself (a micro type brings its own), or -1 if none: how Table
 * IV puts a class on each stage. */
int sim_driver_variant_for(const struct sim_driver_class *cls, int states);

/* The power stage a driver works, asked for `requested` states (3, 6, 256
 * or SIM_STAGE_DECK): micro types fix theirs (3, 6, 256), and the LQR takes
 * the 8-bit stage unless asked otherwise. */
int sim_driver_states(const struct sim_driver_spec *spec, int requested);

struct sim_driver;

/* A controller for the vehicle of s (whose config is already the power
 * stage's), sampling at its own rate (the microcomputer and the LQR at 8 Hz,
 * as the test bed's).  The microcomputer tabulates its stage from s as it is
 * (sim_probe_accel).  SIM_EDECK for a bad spec, SIM_ENOMEM, SIM_ENUMERIC if
 * the table cannot be made (sim_cause says why), SIM_EDRIVER if a
 * controller of the user's own cannot start (*fault says why; fault may be
 * NULL). */
enum sim_status sim_driver_create(const struct sim_driver_spec *spec, struct sim *s,
                                  int states, struct sim_driver **out,
                                  struct sim_driver_fault *fault);
void sim_driver_free(struct sim_driver *d);

/* The command for the next increment: what the driver asked at its last
 * sample, new samples taken as their moments come.  It reads the schedule
 * ahead of the vehicle's time.  SIM_OK, or SIM_EDRIVER when the driver
 * itself failed (sim_driver_fault says how); *cmd is then the last command. */
enum sim_status sim_driver_command(struct sim_driver *d, const struct sim *s,
                                   struct sim_command *cmd);

/* Run s to its end at increments of dt, each commanded by d (NULL: the
 * schedule followed, backward-facing), each record to each (NULL for none).
 * SIM_OK; SIM_EDRIVER when the driver failed (sim_driver_fault says how);
 * or an increment's failure (sim_cause says what). */
typedef void (*sim_record_fn)(void *ctx, const struct sim_record *r);
enum sim_status sim_drive(struct sim *s, struct sim_driver *d, double dt, sim_record_fn each,
                          void *ctx);

/* Hold s at one command cmd, increments of dt, until the run ends or
 * enough(ctx, record) says it has seen what it wanted (a full-pedal run's
 * top speed, its 0-60 mph).  SIM_OK, or an increment's failure (sim_cause
 * says what); enough is never shown a record of a failed increment. */
typedef bool (*sim_enough_fn)(void *ctx, const struct sim_record *r);
enum sim_status sim_hold(struct sim *s, const struct sim_command *cmd, double dt,
                         sim_enough_fn enough, void *ctx);

/* Its name for showing, as sim_driver_describe gives it; why it failed. */
const char *sim_driver_name(const struct sim_driver *d);
const struct sim_driver_fault *sim_driver_fault(const struct sim_driver *d);

/* How often it samples, Hz. */
double sim_driver_sample_hz(const struct sim_driver *d);

#define SIM_SAMPLE_HZ 8.0

/* ---- Drive quality (docs/design.md §14). ---- */

struct sim_quality {
    int violations;                  /* excursions outside the tolerance band of 2 s or more */
    double violation_s;              /* their total time */
    double er, dr, eer, ascr, iwr;   /* SAE J2951 ratings, % */
    double rmsse_kmh;                /* SAE J2951 RMS speed error */
    double excused_s;                /* time below the band at full power, which is allowed */
    double excused_kmh;              /* ... and the most the car was below the band then, km/h:
                                        how far behind a car too weak for the schedule fell,
                                        which the violations do not count */
};

/* Keep the trace that drive quality is judged on, from the start: call it
 * before the first step.  A batch evaluation that reports no quality (the
 * design option's trials, a benchmark) leaves it out and keeps no trace. */
void sim_judge(struct sim *s);

/* Drive quality of the run so far, of a sim judged from its start;
 * SIM_ENOMEM if the trace could not be kept. */
enum sim_status sim_get_quality(const struct sim *s, struct sim_quality *out);

/* SAE J2951 of a driven trace against a target, both sampled at the same
 * times t[0..n) (s, increasing), speeds km/h, for a vehicle of test_mass_kg
 * whose road-load force at a speed comes from road(ctx, v_ms) (N). */
enum sim_status sim_j2951(const double *t, const double *driven_kmh, const double *target_kmh,
                          size_t n, double test_mass_kg, double (*road)(const void *ctx, double v_ms),
                          const void *ctx, struct sim_quality *out);

/* The tolerance band (docs/design.md §14) over a trace of n samples at times t (the
 * sample standing for the dt before it): 3.2 km/h above the highest and below
 * the lowest target within 1 s; count and seconds of excursions of 2 s or
 * more, running slow at full power (full[i] nonzero) not counting; the time
 * it excused so to *excused_s and the most km/h below the band then to
 * *excused_kmh (either may be NULL). */
void sim_tolerance(const double *t, const double *driven_kmh, const double *target_kmh,
                   const unsigned char *full, size_t n, int *violations, double *violation_s,
                   double *excused_s, double *excused_kmh);

/* The band at every sample of a trace in turn, its lower and upper limits
 * (km/h) to each(ctx, i, lo, hi), in time that grows with n alone.  False
 * if memory is short (then sim_tolerance_band, a sample at a time). */
bool sim_tolerance_bands(const double *t, const double *target_kmh, size_t n,
                         void (*each)(void *ctx, size_t i, double lo, double hi), void *ctx);

/* The band at sample i of a trace: the lower and upper limits, km/h. */
void sim_tolerance_band(const double *t, const double *target_kmh, size_t n, size_t i,
                        double *lower, double *upper);

#define SIM_TOLERANCE_KMH 3.2            /* 2 mph */
#define SIM_TOLERANCE_WINDOW_S 1.0       /* s, the band looks either side */

/* ---- The optimal set-point regulator (report ch. V, Eq 60-68). ---- */

/* One regulator: its weights, the report's gains and its closed loop. */
struct sim_lqr {
    int case_no;                     /* 1-8 for Table V's cases, 0 for weights of one's own */
    double q11, q22, r;              /* Eq 63's weights; NaN for case 8, which has none */
    double k1, k2, k3;               /* Table VI's K1*, K2*, K3* (case 8: the operator's gain is K1*) */
    double kx1, kx2;                 /* the state feedback on motor voltage (V/V) and speed (V per km/h) */
    double eig_re[2], eig_im[2];     /* closed-loop eigenvalues, most negative first */
    double residual;                 /* largest |entry| of Eq 66 at the answer */
};

/* Table V's case 1-7, or 8 (an operator as a pure gain of 1 on the velocity
 * error).  SIM_EDECK for another number, SIM_ENUMERIC if GSL fails. */
enum sim_status sim_lqr_case(int case_no, struct sim_lqr *out);

/* A regulator for weights of one's own: q11, q22 >= 0, r > 0. */
enum sim_status sim_lqr_weights(double q11, double q22, double r, struct sim_lqr *out);

/* The reduced-order plant alone under a regulator (Eq 60-64): a set-point
 * step from rest to 40 km/h (Fig 23), or at 40 km/h a 3 % hill from 2 s to
 * 12 s (Fig 24); sampled every dt to t_end. */
enum sim_lqr_test { SIM_LQR_STEP, SIM_LQR_HILL };

struct sim_lqr_sample {
    double t_s;
    double motor_v;                  /* x1 */
    double speed_kmh;                /* x2 */
    double control_v;                /* u = V_c */
    double disturbance;              /* d of Eq 60 */
};

typedef void (*sim_lqr_fn)(void *ctx, const struct sim_lqr_sample *sample);

#define SIM_LQR_TEST_KMH 40.0
#define SIM_LQR_HILL_PCT 3.0

enum sim_status sim_lqr_response(const struct sim_lqr *g, enum sim_lqr_test test, double dt,
                                 double t_end, sim_lqr_fn fn, void *ctx);

/* Table VII on the reduced-order plant: Eq 60 under Eq 64 from rest (x = 0),
 * the set point the schedule's speed (linear between its points) over its
 * first t_end seconds, u unclamped (Eq 60 is linear).  Integrated exactly
 * between points (the matrix exponential); the integrals by Simpson's rule
 * on steps of at most 1 / steps_per_s (SIM_LQR_SEGMENT_STEPS_PER_S
 * converges them far inside 0.1 %). */
struct sim_lqr_figures {
    double seconds;                  /* the segment's length */
    double rms_kmh;                  /* RMS of x2 - v_as over it */
    double effort_v2s;               /* integral of (u - V_cs)^2 dt, V_cs = v_as / 7.56 (Eq 68) */
    double abs_u_vs;                 /* integral of |u| dt */
    double peak_control_v;           /* largest |u| */
    double peak_motor_v;             /* largest |x1| */
};

#define SIM_LQR_SEGMENT_STEPS_PER_S 1000.0
#define SIM_LQR_SEGMENT_S 300.0          /* Table VII's five minutes */
#define SIM_LQR_CRUISE_KMH 88.0

enum sim_status sim_lqr_segment(const struct sim_lqr *g, const struct sim_schedule *sched,
                                double t_end, double steps_per_s, struct sim_lqr_figures *out);

/* Table VII's segments: urban, the FUDS's first SIM_LQR_SEGMENT_S seconds;
 * cruise, the set point held at SIM_LQR_CRUISE_KMH for as long (a step at
 * t = 0, the car at rest). */
enum sim_lqr_segment_kind { SIM_LQR_URBAN, SIM_LQR_CRUISE };

enum sim_status sim_lqr_table7(const struct sim_lqr *g, enum sim_lqr_segment_kind which,
                               struct sim_lqr_figures *out);

/* ---- Original 1983 card decks (docs/design.md §13). ---- */

/* Does text look like a card deck (numbers only) rather than an INI deck? */
bool sim_text_is_card_deck(const char *text, size_t len);

/* Read an EVSIM card deck: its FORTRAN READs, list-directed or in the
 * fixed-column 10F5.1 and 18F4.1 fields with their implied decimals, into
 * *cfg (from sim_config_default()) and its speed schedule (mph converted by
 * sim_mile_km(compat)).  SIM_EDECK with every problem in *diags, each naming
 * its line and READ item. */
enum sim_status sim_card_parse(const char *text, size_t len, enum sim_compat compat,
                               struct sim_config *cfg, struct sim_schedule **schedule,
                               struct sim_diags *diags);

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
