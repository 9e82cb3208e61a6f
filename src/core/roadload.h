/*
 * roadload.h - road loads for one increment (report ch. II, Eq 1-12) and the
 * mass correction factor for rotating parts (Eq 19).  SI units throughout.
 */
#ifndef EVSIM_ROADLOAD_H
#define EVSIM_ROADLOAD_H

#define ROADLOAD_G 9.81   /* m/s^2, as the listing */

/* The vehicle's constants the road loads depend on besides speed. */
struct roadload_params {
    double mass_kg;             /* VM, test mass (Eq 18) */
    double rolling_coefficient; /* C_R* (Eq 2) */
    double area_m2;             /* FA */
    double drag_coefficient;    /* C_D */
    double temperature_c;       /* T, for the air density of Eq 5 */
};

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

/* Eq 1-3: rolling resistance at speed v (m/s). */
double roadload_rolling_n(const struct roadload_params *p, const struct roadload_way *w,
                          double v_ms);

/* Eq 4-5: aerodynamic drag at speed v (m/s); a head wind adds to the air speed. */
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
