/*
 * transmission.h - rear axle and transmission efficiency and the gear choice
 * (report ch. II, Eq 22-26; the listing's PTRSPD and TRASEFF), and what every
 * kind of transmission does (gearbox.c, cvt.c; the table is
 * transmission_kinds.c's).
 *
 * The fits are the report's, in percent.  Their 1/PP term runs to minus
 * infinity as the power goes to zero, and Eq 26's numerator turns negative
 * between 11 % and 34 % of rated shaft speed, so every efficiency is held
 * between a named floor and a named ceiling.
 */
#ifndef EVSIM_TRANSMISSION_H
#define EVSIM_TRANSMISSION_H

#include <stdbool.h>
#include <stddef.h>

#include "deck_keys.h"
#include "interp.h"
#include "sim.h"

/* No drivetrain efficiency is taken below this (%).  The fits hold above
 * about 15 % of rated power (Fig 2); at 50 % the fixed seal and bearing drag
 * of the fit is already about the whole power passed, so lower values are
 * extrapolation of the 1/PP term and not measured behaviour. */
#define TRANS_EFF_FLOOR_PCT 50.0

/* No efficiency exceeds this (%): a CVT map may not create energy. */
#define TRANS_EFF_CEILING_PCT 100.0

/* rpm per (m/s / m): the listing's 9.549, i.e. 60 / (2 pi). */
#define TRANS_RPM_PER_RAD_S 9.549

/* Eq 22-23: rear-axle efficiency (%) at PSPD % of the maximum design speed and
 * PP % of rated input power, floored at TRANS_EFF_FLOOR_PCT. */
double trans_axle_eff_pct(double pspd, double pp);

/* Eq 24-25: the maximum-efficiency factor of a gear ratio, e^(-0.03 (GR - 1))
 * for GR >= 1 and e^(-0.03 (1 - GR)) for an overdrive; listing_overdrive takes
 * the listing's e^(0.03 (1 - 1/GR)) for GR < 1 instead. */
double trans_gear_factor(double gear_ratio, bool listing_overdrive);

/* Eq 26: gearbox efficiency (%) from the factor of Eq 24-25, PSPD_T % of rated
 * shaft speed (PSPD * GR / GR_top) and PP %; held between the floor and the
 * gear's maximum efficiency 99 * factor. */
double trans_gearbox_eff_pct(double factor, double pspd_t, double pp);

/* CVT efficiency (%) from its map at a speed ratio (output / input) and PP %
 * of rated CVT input power, held between the floor and the ceiling. */
double trans_cvt_eff_pct(struct interp_table *map, double speed_ratio, double pp,
                         enum interp_edges edges);

/* Motor (gearbox input) speed in rpm: n = v 9.549 / r * AR * GR (PTRSPD). */
double trans_motor_rpm(double v_ms, double radius_m, double axle_ratio, double gear_ratio);

/* The gear for this increment (PTRSPD), 0-based: from gear `current`, shift up
 * while the motor would turn faster than upshift_rpm and a higher gear up to
 * `top` exists; otherwise shift down while it turns slower than
 * downshift_rpm.  Shifting in one direction per call means ratios closer
 * together than the shift band cannot hunt, where the listing would loop. */
int trans_select_gear(const double *ratios, int top, int current, double v_ms,
                      double radius_m, double axle_ratio, double upshift_rpm,
                      double downshift_rpm);

struct model;
struct pt_increment;
struct pt_trial;

/* What a kind of transmission does.  Every operation is set. */
struct sim_transmission_ops {
    /* Its own deck keys are read when this holds (deck_keys.c). */
    enum deck_when keys;
    /* sim_transmission_gears: the forward gears, 0 for none. */
    int (*gears)(const struct sim_transmission *t);
    /* Problems of its keys together (the ranges are the key table's). */
    void (*check)(const struct sim_transmission *t, deck_report_fn report, void *ctx);
    /* Its part of the model: SIM_OK, SIM_ENOMEM or SIM_ENUMERIC (a map). */
    enum sim_status (*build)(struct model *m);
    /* The gear the shift rule takes from gear `from` at speed v_ms, 0-based;
     * -1 for a kind without gears. */
    int (*gear_for)(const struct pt_increment *inc, int from, double v_ms);
    /* The motor's speed at road speed v_ms in gear (0-based), rpm. */
    double (*motor_rpm)(const struct model *m, double v_ms, int gear);
    /* A trial at terminal speed v1_kmh up to the motor: its gear, the
     * motor's speed and Eq 19's rotating-mass factor (the kind's), the road
     * load there, the axle's efficiency and the kind's, and the shaft power
     * required (drivetrain.h's drivetrain_trial with the kind's shaft and
     * efficiency). */
    void (*drivetrain)(struct pt_increment *inc, double v1_kmh, struct pt_trial *t);
    /* The gear a driver sees for the sim's 0-based gear: 1-based, 0 for none. */
    int (*gear_shown)(int gear);
};

#endif
