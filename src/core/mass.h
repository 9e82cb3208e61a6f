/*
 * mass.h - vehicle masses and frontal area (report ch. II, Eq 13-21) and the
 * motor mass fit (Eq 42-43).
 */
#ifndef EVSIM_MASS_H
#define EVSIM_MASS_H

#include <stdbool.h>

/* Eq 17: GVM = (FM + PM + BM + MM) / 0.74, the chassis being 0.26 GVM (Eq 15). */
double mass_gross_kg(double fixed_kg, double payload_kg, double battery_kg, double motor_kg);

/* Eq 15: chassis mass CM = 0.26 GVM. */
double mass_chassis_kg(double gross_kg);

/* Eq 18: test mass at half payload, VM = (FM + BM + MM)/0.74 + 0.85 PM. */
double mass_test_kg(double fixed_kg, double payload_kg, double battery_kg, double motor_kg);

/* Eq 42-43: MM = 21.5 * 5.75^log10(P_r) * 0.162^log10(n_r/3200), rated power
 * in kW and rated speed in rpm.  speed_factor false drops the last factor, as
 * the 1983 listing does. */
double mass_motor_kg(double rated_kw, double rated_rpm, bool speed_factor);

/* Eq 20-21: FA' = FA (VM'/VM)^(1/2) when a design change alters the mass. */
double mass_frontal_area_m2(double area_m2, double new_mass_kg, double old_mass_kg);

#endif
