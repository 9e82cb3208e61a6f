/*
 * label.c - the window sticker of an electric car the EPA's way (docs/design.md
 * §17.8): the UDDS and the HWFET from the wall, their unadjusted MPGe and the
 * label's kWh/100 mi, the combined figure, the range from the usable energy,
 * and 0-60 mph from rest.
 */
#include <math.h>
#include <string.h>

#include "sim.h"

#define LABEL_METRES_PER_MILE 1609.344
#define LABEL_60_MPH_KMH (60.0 * 1.609344)
#define LABEL_ACCEL_MAX_S 60.0            /* a car that takes longer has no figure */

/* One cycle run whole, backward-facing: its totals. */
static enum sim_status cycle_totals(const struct sim_config *cfg, enum sim_cycle cycle,
                                    struct sim_totals *out)
{
    struct sim_config c = *cfg;
    struct sim_diags d = { .file = "label" };
    struct sim_schedule *sched = NULL;
    struct sim *s = NULL;
    enum sim_status st;

    c.schedule.cycle = cycle;
    c.schedule.repeat = 1;
    c.battery.initial_charge_pct = SIM_LABEL_START_CHARGE_PCT;
    st = sim_schedule_make(&c.schedule, c.program.compat, &sched, &d);
    if (st == SIM_OK)
        st = sim_create(&c, sched, &s);
    if (st == SIM_OK)
        st = sim_drive(s, NULL, 1.0, NULL, NULL);
    if (st == SIM_OK)
        sim_get_totals(s, out);
    sim_free(s);
    sim_schedule_free(sched);
    return st;
}

/* The time at which a full-pedal run passes 60 mph, between the increments
 * that straddle it (NaN until it has). */
struct accel_watch {
    double t0, v0, seconds;
};

static bool past_60_mph(void *ctx, const struct sim_record *r)
{
    struct accel_watch *w = ctx;

    if (r->speed_kmh >= LABEL_60_MPH_KMH) {
        w->seconds = w->t0 + (r->t_s - w->t0) * (LABEL_60_MPH_KMH - w->v0) / (r->speed_kmh - w->v0);
        return true;
    }
    w->t0 = r->t_s;
    w->v0 = r->speed_kmh;
    return false;
}

/* From rest at full pedal on the level (a cruise far above 60 mph gives the
 * run its length): the time at which the speed passes 60 mph. */
static enum sim_status accel_0_60(const struct sim_config *cfg, double *seconds)
{
    struct sim_config c = *cfg;
    struct sim_diags d = { .file = "label" };
    struct sim_schedule *sched = NULL;
    struct sim *s = NULL;
    const struct sim_command full = { 0, HUGE_VAL, 0.0, -1 };
    struct accel_watch w = { 0.0, 0.0, (double)NAN };
    enum sim_status st;

    c.schedule.cycle = SIM_CYCLE_CRUISE;
    c.schedule.cruise_kmh = 2.0 * LABEL_60_MPH_KMH;
    c.schedule.cruise_s = LABEL_ACCEL_MAX_S;
    c.schedule.cruise_ramp_kmh_s = 0.0;
    c.schedule.repeat = 1;
    c.battery.initial_charge_pct = SIM_LABEL_START_CHARGE_PCT;
    st = sim_schedule_make(&c.schedule, c.program.compat, &sched, &d);
    if (st == SIM_OK)
        st = sim_create(&c, sched, &s);
    if (st == SIM_OK)
        st = sim_hold(s, &full, SIM_LABEL_STEP_S, past_60_mph, &w);
    sim_free(s);
    sim_schedule_free(sched);
    *seconds = w.seconds;
    return st;
}

static double per_100mi(double kwh, double km)
{
    return kwh / (km * 1000.0 / LABEL_METRES_PER_MILE) * 100.0;
}

enum sim_status sim_label(const struct sim_config *cfg, struct sim_label *out)
{
    struct sim_totals u, h;
    struct sim_summary sum;
    double u_wall, h_wall, u_pack, h_pack, combined;
    enum sim_status st = sim_config_summary(cfg, &sum);

    if (st == SIM_OK)
        st = cycle_totals(cfg, SIM_CYCLE_UDDS, &u);
    if (st == SIM_OK)
        st = cycle_totals(cfg, SIM_CYCLE_HWFET, &h);
    if (st == SIM_OK)
        st = accel_0_60(cfg, &out->accel_0_60_mph_s);
    if (st != SIM_OK)
        return st;
    /* docs/design.md §17.8: the unadjusted figures from the wall; the
     * label's are the consumption over 0.7, combined 55/45 by consumption. */
    u_wall = per_100mi(u.wall_kwh, u.distance_km);
    h_wall = per_100mi(h.wall_kwh, h.distance_km);
    out->udds_unadjusted_mpge = SIM_LABEL_KWH_PER_GALLON * 100.0 / u_wall;
    out->hwfet_unadjusted_mpge = SIM_LABEL_KWH_PER_GALLON * 100.0 / h_wall;
    out->city_kwh_per_100mi = u_wall / SIM_LABEL_ADJUSTMENT;
    out->highway_kwh_per_100mi = h_wall / SIM_LABEL_ADJUSTMENT;
    combined = SIM_LABEL_CITY_SHARE * out->city_kwh_per_100mi
               + (1.0 - SIM_LABEL_CITY_SHARE) * out->highway_kwh_per_100mi;
    out->combined_mpge = SIM_LABEL_KWH_PER_GALLON * 100.0 / combined;
    /* The range: the usable energy over what the cells give a mile on the
     * label's cycles (their energy, adjusted and combined alike). */
    u_pack = per_100mi(u.battery_chemical_kwh, u.distance_km) / SIM_LABEL_ADJUSTMENT;
    h_pack = per_100mi(h.battery_chemical_kwh, h.distance_km) / SIM_LABEL_ADJUSTMENT;
    out->range_mi = sum.pack_energy_kwh * 100.0
                    / (SIM_LABEL_CITY_SHARE * u_pack + (1.0 - SIM_LABEL_CITY_SHARE) * h_pack);
    return SIM_OK;
}
