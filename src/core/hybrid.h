/*
 * hybrid.h - the parallel hybrid engine (report ch. II, Eq 59): a 7.5 kW
 * two-stroke engine coupled to the motor shaft, and its fuel.
 */
#ifndef EVSIM_HYBRID_H
#define EVSIM_HYBRID_H

/* Eq 59: maximum power (W) at the motor shaft, P_H = (8.7e-4 n_H + 0.99) eta_H
 * kW, with engine speed n_H = n HR from motor speed n (rpm), speed ratio HR
 * and coupling efficiency eta_H (%). */
double hybrid_max_power_w(double motor_rpm, double speed_ratio, double coupling_pct);

/* Engine speed n_H = n HR (rpm). */
double hybrid_engine_rpm(double motor_rpm, double speed_ratio);

/* Fuel (litres) for an engine energy (kWh) at a constant brake-specific
 * consumption (litre/kWh; the report's engine 0.56). */
double hybrid_fuel_l(double engine_kwh, double l_per_kwh);

#endif
