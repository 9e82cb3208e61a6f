/*
 * roadload.h - road loads for one increment (report ch. II, Eq 1-12) and the
 * mass correction factor for rotating parts (Eq 19).  SI units throughout.
 */
#ifndef EVSIM_ROADLOAD_H
#define EVSIM_ROADLOAD_H

#include "sim.h"

#define ROADLOAD_G 9.81   /* m/s^2, as the listing */

/* The coastdown coefficients' units in SI: a pound-force in newtons, a mile
 * an hour in m/s (exact by definition). */
#define ROADLOAD_N_PER_LBF 4.4482216152605
#define ROADLOAD_MS_PER_MPH 0.44704

/* The vehicle's constants the road loads depend on besides speed. */
struct roadload_params {
    double mass_kg;             /* VM, test mass (Eq 18) */
    double rolling_coefficient; /* C_R* (Eq 2) */
    double area_m2;             /* FA */
    double drag_coefficient;    /* C_D */
    double temperature_c;       /* T, for the air density of Eq 5 */
    enum sim_road_load law;     /* the report's Eq 1-5, or a coastdown's A + B v + C v^2 */
    double coast_a_n;           /* coastdown A, N */
    double coast_b_n_per_ms;    /* coastdown B, N per m/s */
    double coast_c_n_per_ms2;   /* coastdown C, N per (m/s)^2 */
};

/* The coastdown coefficients of cfg's vehicle into p, in SI (docs/design.md §17.1). */
void roadload_coastdown_from(struct roadload_params *p, const struct sim_vehicle *v);

/* The road and the air one increment meets (report ch. V's disturbances). */
struct roadload_way {
    double sin_slope;           /* grade, added to C_R* (ch. II) */
    double headwind_ms;         /* w, added to the air speed */
};

/* A level road in still air. */
extern const struct roadload_way roadload_level;

/* The forces of one increment and the power at the wheels. */
struct roadload {
    double rolling_n;           /* F_R, Eq 3 */
    double drag_n;              /* F_D, Eq 5 */
    double accel_n;             /* F_AC, Eq 6-7 with Eq 19 */
    double total_n;             /* F */
    double power_w;             /* P = F v-bar, Eq 8-12 */
};

/* Eq 3's v^2.8 for v >= 0 (m/s), to within 2e-6 of itself above 1 m/s and
 * 5e-6 (m/s)^2.8 below: a table, where pow() would cost a fifth of a trial. */
double roadload_v_2_8(double v_ms);

/* Eq 1-3: rolling resistance at speed v (m/s); with a coastdown, its
 * A + B v and the grade's VM g sin(slope) (docs/design.md §17.1). */
double roadload_rolling_n(const struct roadload_params *p, const struct roadload_way *w,
                          double v_ms);

/* Eq 4-5: aerodynamic drag at speed v (m/s); a head wind adds to the air
 * speed.  With a coastdown, its C (v + w)^2. */
double roadload_drag_n(const struct roadload_params *p, const struct roadload_way *w,
                       double v_ms);

/* Eq 19: mass correction factor for an overall reduction AR*GR and radius r. */
double roadload_mcf(double axle_ratio, double gear_ratio, double radius_m);

/* Eq 6-7: inertial force of a constant acceleration from v0 to v1 in dt. */
double roadload_accel_n(double mass_kg, double mcf, double v0_ms, double v1_ms, double dt_s);

/* Eq 8-12: the three forces at the average speed of the increment and the
 * wheel power P = F * (v0 + v1) / 2; the increment's energy is P * dt. */
void roadload_increment(const struct roadload_params *p, const struct roadload_way *w,
                        double mcf, double v0_ms, double v1_ms, double dt_s,
                        struct roadload *out);

#endif
