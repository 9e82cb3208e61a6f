/*
 * model.h - one vehicle's component models, built from a configuration: the
 * constants the equations need, derived once (test mass, PMAX, scaled source
 * resistances, the efficiency maps as tables), and the design option's two
 * changes to them (battery mass, motor rating).
 */
#ifndef EVSIM_MODEL_H
#define EVSIM_MODEL_H

#include <stdbool.h>

#include "controller.h"
#include "interp.h"
#include "motor.h"
#include "roadload.h"
#include "sim.h"
#include "solve.h"

struct model {
    struct sim_config cfg;           /* the configuration as built (design changes applied) */
    bool listing;                    /* 1983 compatibility: the listing's choices */
    double motor_mass_kg;            /* MM with the hybrid engine, Eq 42-43 */
    double test_mass_kg;             /* VM, Eq 18 */
    double pmax_w;                   /* maximum motor power, the rated power of Eq 23's PP */
    struct roadload_params road;     /* Eq 1-5 constants (an increment brings its grade and wind) */
    struct motor_model motor;        /* Eq 27-43, rating-scaled */
    const struct sim_stage_ops *stage;   /* the power stage's kind's */
    struct step_stage steps;         /* step fractions and resistances at T and BM; 0 steps for
                                        a stage without */
    double chopper_r_ohm;            /* chopper source resistance at T and BM */
    const struct sim_transmission_ops *trans;   /* the transmission's kind's */
    struct interp_table *cvt_map;    /* CVT efficiency, NULL for a gearbox */
    double gear_factor[SIM_MAX_GEARS];   /* Eq 24-25 per gear */
    int top_gear;                    /* 0-based */
    int hybrid_top_gear;             /* 0-based highest gear with the engine */
    const struct sim_battery_ops *battery;   /* the battery's kind's */
    double battery_mass_kg;          /* BM now */
    double nominal_battery_kg;       /* BM of the deck, at which resistances are given */
    double pack_cells;               /* a lithium-ion pack's cells in series (0 for lead-acid) */
    double pack_ah;                  /* ... the charge of its usable window, Ah */
    double cell_ah;                  /* ... a cell's whole capacity (a parallel group's), Ah */
    double pack_r0_ohm;              /* the pack's own series resistance (its kind's), ohm */
    double pack_r1_ohm, pack_tau_s;  /* its RC pair, ohm and s; 0 for none */
    double aux_w;                    /* the auxiliaries' load on the pack, W */
};

/* Build the models of a valid configuration.  Returns SIM_OK, SIM_ENOMEM, or
 * SIM_ENUMERIC if a map cannot be made into a table. */
enum sim_status model_build(struct model *m, const struct sim_config *cfg);
void model_free(struct model *m);

/* The design option's battery change: new mass, source resistances by Eq 58,
 * test mass by Eq 18 and frontal area by Eq 21. */
void model_set_battery_mass(struct model *m, double mass_kg);

/* The design option's motor change: new rated power by Eq 38-39 (k*, R_a, R_f
 * and the current limit), motor mass by Eq 42-43, test mass and frontal area. */
void model_set_motor_rating(struct model *m, double rated_kw);

#endif
