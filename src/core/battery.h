/*
 * battery.h - what every kind of battery does (battery_lead_acid.c; the table
 * is battery_kinds.c's), and the lead-acid battery's fits (report ch. II,
 * Eq 48-58): capacity with current and temperature, discharge with load
 * history, resistance and voltage, all scaled from the report's six-volt,
 * 29 kg golf-cart module.
 */
#ifndef EVSIM_BATTERY_H
#define EVSIM_BATTERY_H

#include <stdbool.h>

#include "deck_keys.h"
#include "sim.h"

struct model;

/* What a kind of battery does.  The run keeps its charge drawn (Ah of the
 * current the kind reckons in) and the discharge fraction (0 full, 1
 * empty) that the kind makes of it.  Every operation is set. */
struct sim_battery_ops {
    /* Its own deck keys are read when this holds (deck_keys.c). */
    enum deck_when keys;
    /* A run says the energy from the wall (docs/design.md §17.6); the
     * report's pack keeps its cost basis of §8 alone. */
    bool reports_wall;
    /* Problems of its keys together (the ranges are the key table's). */
    void (*check)(const struct sim_battery *b, deck_report_fn report, void *ctx);
    /* Its part of the model: the pack's derived constants (cells, capacity,
     * resistances, mass) into m and m->cfg.battery. */
    void (*build)(struct model *m);
    /* The charge already drawn when a run starts, reckoned Ah (0: full). */
    double (*initial_ah)(const struct model *m);
    /* No-load pack voltage at discharge fraction df, V. */
    double (*open_circuit_v)(const struct model *m, double df);
    /* The current the kind reckons its charge in for pack current i_b, A. */
    double (*reckoned_a)(const struct model *m, double i_b);
    /* The discharge fraction after ah (reckoned Ah) in t_s s, now drawing
     * rate_a (reckoned A); 0 before any time has passed. */
    double (*discharge)(const struct model *m, double ah, double t_s, double rate_a);
    /* The factor on the deck's source resistances at the run's temperature
     * (1 at the 25 C they are given at). */
    double (*resistance_factor)(const struct model *m);
    /* `check`'s figures of the pack (sim_summary's pack_*, modules). */
    void (*summary)(const struct model *m, struct sim_summary *out);
    /* The pack's own series resistance and its RC pair's (ohm) and time
     * constant (s) at the run's temperature; 0 for a pair it has not. */
    void (*resistances)(const struct model *m, double *r0_ohm, double *r1_ohm, double *tau_s);
    /* The most it gives and takes at discharge fraction df, W (terminal
     * power); 0 to take for a pack that takes no charge. */
    void (*power_limits)(const struct model *m, double df, double *discharge_w,
                         double *charge_w);
};

/* docs/design.md §17.3: the lithium-ion cell.  Its open-circuit voltage is
 * given at 0 %, 10 %, ... 100 % charge; 96 cells of 3.7 V make a pack unless
 * the deck gives another nominal voltage; charging tapers to nothing over
 * the window's top tenth. */
#define LI_ION_OCV_POINTS 11
#define LI_ION_CELL_NOMINAL_V 3.7
#define LI_ION_DEFAULT_CELLS 96.0
#define LI_ION_TAPER_DF 0.1

/* The cell's open-circuit voltage at soc_pct % charge (held at the ends), V. */
double li_ion_cell_ocv_v(double soc_pct);

/* Its mean over the window soc_min_pct to soc_max_pct, V: the voltage the
 * window's charge gives its energy at. */
double li_ion_window_mean_v(double soc_min_pct, double soc_max_pct);

/* docs/design.md §17.3: the pack's current for terminal power p_w (W, negative
 * charging) from open-circuit voltage voc_v less the RC pair's v1_v through
 * series resistance r0_ohm, the smaller root of (voc - v1) I - r0 I^2 = p in
 * closed form; the current at the most power the pack can give (the vertex)
 * when p is past it, with *at_most set (at_most may be NULL). */
double pack_current_for_power(double voc_v, double v1_v, double r0_ohm, double p_w, bool *at_most);

/* The RC pair's voltage after dt_s at a constant current i_a from v1_v:
 * exact for the pair's linear equation, v1 e^(-dt/tau) + r1 i (1 - e^(-dt/tau)). */
double pack_rc_after(double v1_v, double i_a, double r1_ohm, double tau_s, double dt_s);

/* Eq 48's quadratic has its minimum here (0.633 / (2 * 9.13e-4) A); above it
 * the fit would give capacity back, so the current is held at this value. */
#define BATTERY_CAPACITY_MIN_CURRENT_A 346.66

#define BATTERY_NOMINAL_MASS_KG 350.0   /* the pack Eq 53 is written for */
#define BATTERY_NOMINAL_V 72.0          /* twelve six-volt modules */
#define BATTERY_MODULE_OHM 0.003        /* Eq 55 at 25 C */
#define BATTERY_MODULE_KG 29.0

/* Eq 48-50: capacity (Ah) at a steady current (A) and temperature (deg C). */
double battery_capacity_ah(double current_a, double temp_c);

/* Eq 49: the temperature factor c* = 0.014 T + 0.65 (1.0 at 25 C). */
double battery_capacity_factor(double temp_c);

/* Eq 53 with the listing's voltage term: the pack current referred to the
 * report's module, I' = I_B (350 / BM) (VNOM / 72). */
double battery_module_current_a(double pack_current_a, double mass_kg, double nominal_v);

/* Eq 51-52 (listing's BATDIS): discharge fraction after ah (Ah, module
 * current integrated) in elapsed time t_s (s), now drawing current_a
 * (module-referred).  0 before any time has passed. */
double battery_discharge_fraction(double ah, double t_s, double current_a, double temp_c);

/* Eq 54: relative resistance R_B* = 0.00087 T^2 - 0.047 T + 1.63 (1.0 at 25 C). */
double battery_resistance_factor(double temp_c);

/* Eq 55 and 58: one module's resistance at temperature T in a pack of mass
 * mass_kg whose modules were nominal_mass_kg: R_B = 0.003 R_B* (BM / BM'). */
double battery_module_ohm(double temp_c, double nominal_mass_kg, double mass_kg);

/* Eq 56: no-load cell voltage at discharge fraction df. */
double battery_cell_v(double df);

/* Eq 57: terminal voltage of one six-volt module at df drawing current_a. */
double battery_module_v(double df, double current_a, double temp_c);

/* No-load pack voltage (the listing's VBAT, twelve modules of Eq 57 at zero
 * current scaled to VNOM): (73.1 + 0.0288 DIS - 0.00101 DIS^2) VNOM / 72. */
double battery_pack_noload_v(double df, double nominal_v);

#endif
