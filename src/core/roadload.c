/* roadload.c - road loads for one increment (report ch. II, Eq 1-12, 19). */
#include <math.h>
#include <pthread.h>

#include "catmull_rom.h"
#include "roadload.h"

const struct roadload_way roadload_level = { 0.0, 0.0 };

/* Eq 3's v^2.8, read from a table by cubic (Catmull-Rom) interpolation from
 * 1/32 m/s to 64 m/s (230 km/h), and by pow() outside.  Every trial of every
 * increment takes the rolling force, and pow() was a fifth of a trial's
 * time; through nodes 1/32 m/s apart the term is within 2e-6 of itself above
 * 1 m/s and 5e-6 (m/s)^2.8 below (the speed term within 3e-10 of the rolling
 * force), far inside the 0.1 % to which a terminal speed's power balance is
 * solved, and it never falls with speed but by its last bit (at two nodes
 * the value an ulp below the node is an ulp above it).  The first interval
 * is left to pow(): no cubic through the nodes stays at or above zero from
 * rest.  The table is the same for every car, so it is made once, by
 * whichever thread asks first. */
#define SPEED_NODES_PER_MS 32
#define SPEED_TABLE_TOP_MS 64.0
#define SPEED_TABLE_N (64 * SPEED_NODES_PER_MS + 2)

static double speed_table[SPEED_TABLE_N];   /* [k] = (k / 32 m/s)^2.8 */
static pthread_once_t speed_table_once = PTHREAD_ONCE_INIT;

static void speed_table_make(void)
{
    for (int k = 0; k < SPEED_TABLE_N; k++)
        speed_table[k] = pow((double)k / SPEED_NODES_PER_MS, 2.8);
}

double roadload_v_2_8(double v_ms)
{
    double x = v_ms * SPEED_NODES_PER_MS, u;
    const double *p;
    int j;

    if (!(x >= 1.0 && v_ms < SPEED_TABLE_TOP_MS))
        return pow(v_ms, 2.8);
    pthread_once(&speed_table_once, speed_table_make);
    j = (int)x;
    u = x - (double)j;
    p = speed_table + j - 1;   /* p[0..3]: the nodes j-1 .. j+2 */
    return catmull_rom(p, u);
}

/* docs/design.md §17.1: the EPA publishes A in lbf, B in lbf/mph, C in
 * lbf/mph^2; one mph is 0.44704 m/s, so B's newtons per m/s are
 * 4.448 / 0.44704 and C's 4.448 / 0.44704^2. */
void roadload_coastdown_from(struct roadload_params *p, const struct sim_vehicle *v)
{
    p->coast_a_n = v->target_a_lbf * ROADLOAD_N_PER_LBF;
    p->coast_b_n_per_ms = v->target_b_lbf_per_mph * ROADLOAD_N_PER_LBF / ROADLOAD_MS_PER_MPH;
    p->coast_c_n_per_ms2 = v->target_c_lbf_per_mph2 * ROADLOAD_N_PER_LBF
                           / (ROADLOAD_MS_PER_MPH * ROADLOAD_MS_PER_MPH);
}

/* Eq 1-3: F_R = (C_R* + 2.09e-7 v^2.8) VM g.  The report adds the sine of the
 * slope to C_R* (ch. II), so a grade acts through the same term.  A
 * coastdown's A + B v is its tyres' and drivetrain's drag at the wheels
 * (docs/design.md §17.1); a grade adds its VM g sin as in the report. */
double roadload_rolling_n(const struct roadload_params *p, const struct roadload_way *w,
                          double v_ms)
{
    double speed_term;

    switch (p->law) {
    case SIM_ROAD_REPORT:
        speed_term = v_ms > 0.0 ? 2.09e-7 * roadload_v_2_8(v_ms) : 0.0;
        return (p->rolling_coefficient + w->sin_slope + speed_term) * p->mass_kg * ROADLOAD_G;
    case SIM_ROAD_COASTDOWN:
        return p->coast_a_n + p->coast_b_n_per_ms * v_ms + w->sin_slope * p->mass_kg * ROADLOAD_G;
    }
    return (double)NAN;
}

/* Eq 4-5: F_D = 176.4/(273 + T) v^2 A C_D, air density at standard pressure.
 * A head wind w makes the air speed v + w; the sign is kept so that a tail
 * wind stronger than the car pushes it.  A coastdown's C v^2 is its air drag
 * (docs/design.md §17.1), taken at the air speed likewise. */
double roadload_drag_n(const struct roadload_params *p, const struct roadload_way *w,
                       double v_ms)
{
    double air = v_ms + w->headwind_ms;

    switch (p->law) {
    case SIM_ROAD_REPORT:
        return 176.4 / (273.0 + p->temperature_c) * air * fabs(air) * p->area_m2
               * p->drag_coefficient;
    case SIM_ROAD_COASTDOWN:
        return p->coast_c_n_per_ms2 * air * fabs(air);
    }
    return (double)NAN;
}

/* Eq 19: MCF = 1.02 + 0.000294 (AR GR / r)^2.  The 2 % is the wheels and
 * axles; the quadratic term the parts turning at motor speed. */
double roadload_mcf(double axle_ratio, double gear_ratio, double radius_m)
{
    double reduction = axle_ratio * gear_ratio / radius_m;

    return 1.02 + 0.000294 * reduction * reduction;
}

/* Eq 6-7: F_AC = VM MCF dv/dt, the increment taken at constant acceleration. */
double roadload_accel_n(double mass_kg, double mcf, double v0_ms, double v1_ms, double dt_s)
{
    return mass_kg * mcf * (v1_ms - v0_ms) / dt_s;
}

/* Eq 8-12: with constant acceleration over the increment the forces are taken
 * at the average speed, and W = F v-bar dt exactly (Eq 11). */
void roadload_increment(const struct roadload_params *p, const struct roadload_way *w,
                        double mcf, double v0_ms, double v1_ms, double dt_s,
                        struct roadload *out)
{
    double vbar = 0.5 * (v0_ms + v1_ms);

    out->rolling_n = roadload_rolling_n(p, w, vbar);
    out->drag_n = roadload_drag_n(p, w, vbar);
    out->accel_n = roadload_accel_n(p->mass_kg, mcf, v0_ms, v1_ms, dt_s);
    out->total_n = out->rolling_n + out->drag_n + out->accel_n;
    out->power_w = out->total_n * vbar;
}
