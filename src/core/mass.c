/* mass.c - vehicle masses, frontal area (report ch. II, Eq 13-21) and motor mass (Eq 42-43). */
#include <math.h>

#include "mass.h"

/* Eq 13, 15, 17: the chassis is 0.26 of the gross mass, so the rest is 0.74. */
double mass_gross_kg(double fixed_kg, double payload_kg, double battery_kg, double motor_kg)
{
    return (fixed_kg + payload_kg + battery_kg + motor_kg) / 0.74;
}

/* Eq 15: 0.26 rather than the 0.23 of Eq 14, to include a fixed-ratio transmission. */
double mass_chassis_kg(double gross_kg)
{
    return 0.26 * gross_kg;
}

/* Eq 16-18: VM = GVM - PM/2 = (FM + BM + MM)/0.74 + PM/0.74 - PM/2, and
 * 1/0.74 - 1/2 = 0.851, which the report rounds to 0.85. */
double mass_test_kg(double fixed_kg, double payload_kg, double battery_kg, double motor_kg)
{
    return (fixed_kg + battery_kg + motor_kg) / 0.74 + 0.85 * payload_kg;
}

/* Eq 42 (3200 rpm motors) and Eq 43 (other rated speeds).  The OCR of Eq 43
 * is garbled; the factor 0.162^log10(n_r/3200) is evsim's reading (docs/design.md §2): it is 1 at
 * 3200 rpm and makes faster motors of the same power lighter. */
double mass_motor_kg(double rated_kw, double rated_rpm, bool speed_factor)
{
    double mass = 21.5 * pow(5.75, log10(rated_kw));

    if (speed_factor)
        mass *= pow(0.162, log10(rated_rpm / 3200.0));
    return mass;
}

/* Eq 21: frontal area grows with the square root of the mass, less than the
 * 2/3 power of geometric scaling because heavier cars are denser (ch. II). */
double mass_frontal_area_m2(double area_m2, double new_mass_kg, double old_mass_kg)
{
    return area_m2 * sqrt(new_mass_kg / old_mass_kg);
}
