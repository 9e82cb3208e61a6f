/* hybrid.c - parallel hybrid engine power and fuel (report ch. II, Eq 59). */
#include "hybrid.h"

double hybrid_engine_rpm(double motor_rpm, double speed_ratio)
{
    return motor_rpm * speed_ratio;
}

/* Eq 59, from the engine's published curves (Ref 45). */
double hybrid_max_power_w(double motor_rpm, double speed_ratio, double coupling_pct)
{
    double n_h = hybrid_engine_rpm(motor_rpm, speed_ratio);

    return (8.7e-4 * n_h + 0.99) * coupling_pct / 100.0 * 1000.0;
}

/* Ch. II: a constant brake-specific fuel consumption (Ref 23). */
double hybrid_fuel_l(double engine_kwh, double l_per_kwh)
{
    return engine_kwh * l_per_kwh;
}
