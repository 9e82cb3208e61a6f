/*
 * design.c - the design option (report ch. III, docs/design.md §8): run the schedule,
 * and at the first increment that breaks a limit add battery (too much
 * discharge) or motor (too far behind), rescale the vehicle, and run again.
 */
#include <math.h>
#include <string.h>

#include "mass.h"
#include "model.h"

#define DESIGN_BATTERY_STEP_KG 100.0   /* the listing's BM = BM + 100 */
#define DESIGN_MOTOR_STEP_KW 1.0       /* the listing's PRATM = PRATM + 1 */

/* Source resistances are given at the deck's battery mass; a new mass scales
 * them by Eq 58 (the listing's RBAT = RBAT1 BM1 / BM). */
static void set_battery(struct sim_config *c, double mass_kg)
{
    double k = c->battery.mass_kg / mass_kg;

    for (int i = 0; i < c->ctl.steps; i++)
        c->ctl.resistances_ohm[i] *= k;
    c->ctl.chopper_resistance_ohm *= k;
    c->battery.mass_kg = mass_kg;
}

/* Eq 38-39: a motor of the same voltage and speed rated rated_kw; the
 * power ratio R. */
static double set_motor(struct sim_config *c, double rated_kw)
{
    double r = rated_kw / c->motor.rated_kw;

    c->motor.rated_kw = rated_kw;
    c->motor.k_star /= r;
    c->motor.armature_ohm /= r;
    c->motor.field_ohm /= r;
    c->motor.max_current_a *= r;
    return r;
}

/* Eq 38-39 for 1 kW more, and the battery by the square root of the power
 * ratio, as the listing does. */
static void add_motor(struct sim_config *c)
{
    double r = set_motor(c, c->motor.rated_kw + DESIGN_MOTOR_STEP_KW);

    set_battery(c, c->battery.mass_kg * sqrt(r));
}

static enum sim_status test_mass(const struct sim_config *c, double *vm)
{
    struct model m;
    enum sim_status st = model_build(&m, c);

    if (st != SIM_OK)
        return st;
    *vm = m.test_mass_kg;
    model_free(&m);
    return SIM_OK;
}

/* Has the run ended with its pack empty? */
static bool ran_out(const struct sim *s)
{
    struct sim_totals t;

    if (!sim_finished(s))
        return false;
    sim_get_totals(s, &t);
    return t.end == SIM_END_BATTERY;
}

/* One run; stops at the first increment past a limit. */
static enum sim_status run_once(const struct sim_config *c, const struct sim_schedule *schedule,
                                double dt, struct sim_design_step *step, struct sim_totals *tot)
{
    struct sim *s;
    struct sim_record r;
    enum sim_status st = sim_create(c, schedule, &s);

    if (st != SIM_OK)
        return st;
    step->reason = SIM_DESIGN_MET;
    while (!sim_finished(s)) {
        st = sim_step(s, dt, NULL, &r);
        if (st != SIM_OK)
            break;
        /* The listing checks the discharge first, then the deviation; a
         * pack that ran out (the run ends at exactly 100 %) is too small
         * whatever the limit. */
        if (r.discharge_pct > c->program.max_discharge_pct || ran_out(s)) {
            step->reason = SIM_DESIGN_BATTERY;
        } else if (r.deviation_kmh < -c->program.max_deviation_kmh) {
            step->reason = SIM_DESIGN_MOTOR;
        } else {
            continue;
        }
        step->stopped_s = r.t_s;
        step->discharge_pct = r.discharge_pct;
        step->deviation_kmh = r.deviation_kmh;
        break;
    }
    sim_get_totals(s, tot);
    if (step->reason == SIM_DESIGN_MET) {
        step->stopped_s = tot->time_s;
        step->discharge_pct = tot->discharge_pct;
        step->deviation_kmh = -tot->max_behind_kmh;
    }
    sim_free(s);
    return st;
}

enum sim_status sim_design(const struct sim_config *cfg, const struct sim_schedule *schedule,
                           double dt, sim_design_fn fn, void *ctx, struct sim_config *final,
                           struct sim_totals *totals)
{
    struct sim_config c = *cfg;
    enum sim_status st;
    double vm;

    st = test_mass(&c, &vm);
    if (st != SIM_OK)
        return st;
    for (int it = 1; it <= SIM_DESIGN_MAX_ITERATIONS; it++) {
        struct sim_design_step step;
        double vm_new;

        memset(&step, 0, sizeof step);
        step.iteration = it;
        st = run_once(&c, schedule, dt, &step, totals);
        if (st != SIM_OK)
            return st;
        if (step.reason == SIM_DESIGN_BATTERY)
            set_battery(&c, c.battery.mass_kg + DESIGN_BATTERY_STEP_KG);
        else if (step.reason == SIM_DESIGN_MOTOR)
            add_motor(&c);
        /* Eq 18 with the new masses; Eq 21 widens the car with them. */
        st = test_mass(&c, &vm_new);
        if (st != SIM_OK)
            return st;
        c.vehicle.frontal_area_m2 = mass_frontal_area_m2(c.vehicle.frontal_area_m2, vm_new, vm);
        vm = vm_new;
        step.battery_kg = c.battery.mass_kg;
        step.motor_kw = c.motor.rated_kw;
        step.test_mass_kg = vm;
        step.frontal_area_m2 = c.vehicle.frontal_area_m2;
        if (fn != NULL)
            fn(ctx, &step);
        if (step.reason == SIM_DESIGN_MET) {
            *final = c;
            return SIM_OK;
        }
    }
    *final = c;
    return SIM_ENOCONVERGE;
}

enum sim_status sim_config_resize(const struct sim_config *cfg, double motor_kw,
                                  double battery_kg, struct sim_config *out)
{
    struct sim_config c = *cfg;
    enum sim_status st;
    double vm, vm_new;

    st = test_mass(&c, &vm);
    if (st != SIM_OK)
        return st;
    if (motor_kw > 0.0)
        set_motor(&c, motor_kw);
    if (battery_kg > 0.0)
        set_battery(&c, battery_kg);
    /* Eq 18 with the new masses; Eq 21 widens the car with them, as an
     * iteration of the design option does. */
    st = test_mass(&c, &vm_new);
    if (st != SIM_OK)
        return st;
    c.vehicle.frontal_area_m2 = mass_frontal_area_m2(c.vehicle.frontal_area_m2, vm_new, vm);
    *out = c;
    return SIM_OK;
}
