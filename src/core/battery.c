/* battery.c - lead-acid battery capacity, discharge, resistance and voltage (report ch. II,
 * Eq 48-58), and the equivalent circuit every pack's current comes from (docs/design.md §17.3). */
#include <math.h>

#include "battery.h"

/* docs/design.md §17.3: V = voc - v1 - r0 I at the terminals, so P = (voc -
 * v1) I - r0 I^2.  Of its two roots the smaller is the one a pack runs at
 * (the other is past its maximum power, where more current gives less);
 * written as 2 p / (e + sqrt(e^2 - 4 r0 p)) it keeps its digits when r0 p
 * is small beside e^2, and holds at r0 = 0 (I = p / e). */
double pack_current_for_power(double voc_v, double v1_v, double r0_ohm, double p_w, bool *at_most)
{
    double e = voc_v - v1_v, disc = e * e - 4.0 * r0_ohm * p_w;

    if (at_most != NULL)
        *at_most = disc < 0.0;
    if (disc < 0.0)
        return e / (2.0 * r0_ohm);
    return 2.0 * p_w / (e + sqrt(disc));
}

/* The pair's dv1/dt = i / C1 - v1 / (r1 C1) with tau = r1 C1, integrated
 * exactly at constant i; no pair (tau 0) holds none. */
double pack_rc_after(double v1_v, double i_a, double r1_ohm, double tau_s, double dt_s)
{
    double decay;

    if (!(tau_s > 0.0))
        return 0.0;
    decay = exp(-dt_s / tau_s);
    return v1_v * decay + r1_ohm * i_a * (1.0 - decay);
}

/* Eq 49 */
double battery_capacity_factor(double temp_c)
{
    return 0.014 * temp_c + 0.65;
}

/* Eq 48 (Fig 8's constant-load capacity at 25 C) times Eq 49, i.e. Eq 50. */
double battery_capacity_ah(double current_a, double temp_c)
{
    double i = current_a < 0.0 ? 0.0 : current_a;

    if (i > BATTERY_CAPACITY_MIN_CURRENT_A)
        i = BATTERY_CAPACITY_MIN_CURRENT_A;
    return (195.0 - 0.633 * i + 9.13e-4 * i * i) * battery_capacity_factor(temp_c);
}

/* Eq 53: a heavier pack has more plate area, so the same current loads each
 * plate less; the voltage term refers a pack of other voltage to 72 V. */
double battery_module_current_a(double pack_current_a, double mass_kg, double nominal_v)
{
    return pack_current_a * (BATTERY_NOMINAL_MASS_KG / mass_kg) * (nominal_v / BATTERY_NOMINAL_V);
}

/* Eq 51-52: the capacity in use is that of the present current, weighted by
 * R, and that of the average current, weighted by 1 - R, where R compares the
 * two; idling (I = 0) lets the electrolyte recover toward c(average). */
double battery_discharge_fraction(double ah, double t_s, double current_a, double temp_c)
{
    double avg, r;

    if (t_s <= 0.0 || ah <= 0.0)
        return 0.0;
    avg = ah * 3600.0 / t_s;
    if (current_a <= 0.0)
        r = 0.0;
    else if (current_a > avg)
        r = avg / current_a;
    else
        r = current_a / avg;
    return ah / battery_capacity_ah(current_a, temp_c) * r
           + ah / battery_capacity_ah(avg, temp_c) * (1.0 - r);
}

/* Eq 54 */
double battery_resistance_factor(double temp_c)
{
    return 0.00087 * temp_c * temp_c - 0.047 * temp_c + 1.63;
}

/* Eq 55, 58 */
double battery_module_ohm(double temp_c, double nominal_mass_kg, double mass_kg)
{
    return BATTERY_MODULE_OHM * battery_resistance_factor(temp_c) * (nominal_mass_kg / mass_kg);
}

/* Eq 56: 100 % discharge is defined as 1.75 V per cell at a steady 80 A. */
double battery_cell_v(double df)
{
    return 2.03 + 0.08 * df - 0.28 * df * df;
}

/* Eq 57 */
double battery_module_v(double df, double current_a, double temp_c)
{
    return 6.09 - 0.003 * battery_resistance_factor(temp_c) * current_a + 0.24 * df
           - 0.84 * df * df;
}

/* The listing's pack voltage: twelve modules of Eq 57 at no load,
 * 12 * (6.09 + 0.24 DF - 0.84 DF^2) rounded as the listing prints it. */
double battery_pack_noload_v(double df, double nominal_v)
{
    double dis = 100.0 * df;

    return (73.1 + 0.0288 * dis - 0.00101 * dis * dis) * nominal_v / BATTERY_NOMINAL_V;
}
