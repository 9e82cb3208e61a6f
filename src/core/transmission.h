/*
 * transmission.h - rear axle and transmission efficiency and the gear choice
 * (report ch. II, Eq 22-26; the listing's PTRSPD and TRASEFF).
 *
 * The fits are the report's, in percent.  Their 1/PP term runs to minus
 * infinity as the power goes to zero, and Eq 26's numerator turns negative
 * between 11 % and 34 % of rated shaft speed, so every efficiency is held
 * between a named floor and a named ceiling.
 */
#ifndef EVSIM_TRANSMISSION_H
#define EVSIM_TRANSMISSION_H

#include <stdbool.h>

#include "interp.h"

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

#endif
