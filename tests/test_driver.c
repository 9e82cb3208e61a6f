/* test_driver.c - who decides the command (report ch. IV-V): power stages,
 * the operator, the microcomputer types and the LQR in the full vehicle, and
 * the disturbances they meet. */
#include "ensure.h"

#include <stdlib.h>
#include <string.h>

#include "fixtures.h"
#include "sim.h"

#define OPERATOR sim_driver_class_find("operator")
#define MICRO sim_driver_class_find("micro")
#define LQR sim_driver_class_find("lqr")

static struct sim_schedule *udds(const struct sim_config *c)
{
    struct sim_diags d = { .file = "t" };
    struct sim_schedule *s;
    struct sim_schedule_ref ref = c->schedule;

    ref.cycle = SIM_CYCLE_UDDS;
    assert_int_equal(sim_schedule_make(&ref, SIM_COMPAT_DEFAULT, &s, &d), SIM_OK);
    return s;
}

/* Table IV's stages on the reference car: three states are off, the half
 * step (0.009 ohm) and the full pack (0.036 ohm); six are its own five steps
 * and off; 256 a chopper through the whole pack. */
static void power_stages(void **state)
{
    struct sim_config c, o;

    (void)state;
    fixture_config("testbed.deck", &c);
    assert_int_equal(sim_config_power_stage(&c, 3, &o), SIM_OK);
    assert_string_equal(o.ctl.kind->word, "step");
    assert_int_equal(o.ctl.steps, 2);
    ENSURE_NEAR(o.ctl.fractions[0], 0.5, 0.0);
    ENSURE_NEAR(o.ctl.resistances_ohm[0], 0.009, 0.0);
    ENSURE_NEAR(o.ctl.resistances_ohm[1], 0.036, 0.0);
    assert_int_equal(sim_config_power_stage(&c, 6, &o), SIM_OK);
    assert_memory_equal(&o.ctl, &c.ctl, sizeof c.ctl);
    assert_int_equal(sim_config_power_stage(&c, 256, &o), SIM_OK);
    assert_string_equal(o.ctl.kind->word, "chopper");
    ENSURE_NEAR(o.ctl.chopper_resistance_ohm, 0.036, 0.0);
    assert_int_equal(sim_config_power_stage(&c, 7, &o), SIM_EDECK);
    /* From a chopper deck the steps' networks are built: R f^2. */
    fixture_config("testbed-chopper.deck", &c);
    assert_int_equal(sim_config_power_stage(&c, 6, &o), SIM_OK);
    assert_int_equal(o.ctl.steps, 5);
    ENSURE_NEAR(o.ctl.resistances_ohm[0], 0.036 / 36.0, 1e-15);
    ENSURE_NEAR(o.ctl.resistances_ohm[2], 0.009, 1e-15);
    assert_int_equal(sim_driver_states(&(struct sim_driver_spec){ .cls = MICRO, .variant = 2 }, 3), 6);
    assert_int_equal(sim_driver_states(&(struct sim_driver_spec){ .cls = LQR, .variant = 1 }, 0), 256);
    assert_int_equal(sim_driver_states(&(struct sim_driver_spec){ .cls = OPERATOR, .variant = 0 }, 3), 3);
}

/* The table of driver classes: one row each, looked up by name; the words
 * --controller takes, their names for showing, and the stages they bring. */
static void class_table(void **state)
{
    const struct sim_driver_class *c;
    struct sim_driver_spec spec;
    char buf[300];
    size_t n = 0;

    (void)state;
    for (; (c = sim_driver_class_at(n)) != NULL; n++) {
        assert_ptr_equal(sim_driver_class_find(c->name), c);
        assert_non_null(c->ops);
        assert_non_null(c->title);
        /* One key a class, but for the user's own: one key hands the wheel
         * to whichever was given. */
        for (size_t j = 0; j < n; j++) {
            const struct sim_driver_class *o = sim_driver_class_at(j);

            assert_string_not_equal(o->name, c->name);
            assert_false(c->key != 0 && o->key == c->key && (c->arg == NULL || o->arg == NULL));
        }
        /* Every shown variant is one it takes; the first is its default. */
        for (int k = 0; k < SIM_DRIVER_SHOWN_MAX && c->shown[k] != 0; k++)
            assert_true(c->shown[k] >= c->variant_min && c->shown[k] <= c->variant_max);
    }
    assert_true(n >= 3);
    assert_null(sim_driver_class_find("pilot"));
    assert_true(sim_driver_parse("micro:3", &spec));
    assert_ptr_equal(spec.cls, MICRO);
    assert_int_equal(spec.variant, 3);
    assert_true(sim_driver_parse("lqr:8", &spec));
    assert_ptr_equal(spec.cls, LQR);
    assert_true(sim_driver_parse("operator", &spec));
    assert_ptr_equal(spec.cls, OPERATOR);
    assert_int_equal(spec.variant, 0);
    assert_false(sim_driver_parse("micro", &spec));
    assert_false(sim_driver_parse("micro:4", &spec));
    assert_false(sim_driver_parse("micro:1x", &spec));
    assert_false(sim_driver_parse("lqr:0", &spec));
    assert_false(sim_driver_parse("operator:1", &spec));
    assert_false(sim_driver_parse("microscope:1", &spec));
    sim_driver_choices(buf, sizeof buf);
    assert_string_equal(buf, "operator, micro:1, micro:2, micro:3, lqr:1 to lqr:8, lua:FILE or "
                             "exec:COMMAND");
    assert_true(sim_driver_parse("lua:pi.lua", &spec));
    assert_string_equal(spec.cls->name, "lua");
    assert_string_equal(spec.source, "pi.lua");
    assert_true(sim_driver_parse("exec:python3 pi.py --gain 2", &spec));
    assert_string_equal(spec.source, "python3 pi.py --gain 2");
    assert_false(sim_driver_parse("lua:", &spec));
    assert_false(sim_driver_parse("lua", &spec));
    sim_driver_describe(&(struct sim_driver_spec){ .cls = LQR, .variant = 3 }, buf, sizeof buf);
    assert_string_equal(buf, "LQR case 3");
    sim_driver_describe(&(struct sim_driver_spec){ .cls = MICRO, .variant = 2 }, buf, sizeof buf);
    assert_string_equal(buf, "micro 2");
    /* Table IV puts each class on a stage by the variant that brings it. */
    assert_int_equal(sim_driver_variant_for(MICRO, 3), 1);
    assert_int_equal(sim_driver_variant_for(MICRO, 6), 2);
    assert_int_equal(sim_driver_variant_for(MICRO, 256), 3);
    assert_int_equal(sim_driver_variant_for(OPERATOR, 6), 0);
    assert_true(OPERATOR->compare & SIM_COMPARE_STAGES);
    assert_true(LQR->compare & SIM_COMPARE_REGULATORS);
    assert_false(LQR->compare & SIM_COMPARE_STAGES);
}

struct drive {
    double sum, sum2, t, energy_kwh, distance_km;
    double last_change[2];           /* time of the last change of step and of the command */
    double min_step_gap, min_cmd_gap;
    struct sim_command last;
    bool off_grid;                   /* a command changed between 8 Hz samples */
    int max_step;
    double stall_s, longest_stall_s; /* at rest while the schedule is above 3 km/h */
};

/* Drive the FUDS with a driver at dt, watching its commands. */
static void drive(const struct sim_config *base, const struct sim_driver_spec *spec, int states,
                  double dt, struct drive *out)
{
    struct sim_config c;
    struct sim_schedule *s;
    struct sim *sim;
    struct sim_driver *d;
    struct sim_record r;
    struct sim_totals t;
    int st = sim_driver_states(spec, states);

    memset(out, 0, sizeof *out);
    out->min_step_gap = out->min_cmd_gap = 1e9;
    out->last_change[0] = out->last_change[1] = -1e9;
    assert_int_equal(sim_config_power_stage(base, st, &c), SIM_OK);
    s = udds(&c);
    assert_int_equal(sim_create(&c, s, &sim), SIM_OK);
    assert_int_equal(sim_driver_create(spec, sim, st, &d, NULL), SIM_OK);
    while (!sim_finished(sim)) {
        struct sim_command cmd;
        double now = sim_time(sim);

        assert_int_equal(sim_driver_command(d, sim, &cmd), SIM_OK);
        /* No driver brakes against its own motor. */
        assert_false(cmd.brake > 0.0 && (cmd.step > 0 || cmd.motor_v > 0.0));
        if (cmd.step != out->last.step) {
            out->min_step_gap = fmin(out->min_step_gap, now - out->last_change[0]);
            out->last_change[0] = now;
        }
        if (cmd.step != out->last.step || cmd.motor_v != out->last.motor_v
            || cmd.brake != out->last.brake) {
            double k = now * SIM_SAMPLE_HZ;

            out->min_cmd_gap = fmin(out->min_cmd_gap, now - out->last_change[1]);
            out->last_change[1] = now;
            if (fabs(k - round(k)) > 1e-6)
                out->off_grid = true;
        }
        if (cmd.step > out->max_step)
            out->max_step = cmd.step;
        out->last = cmd;
        assert_int_equal(sim_step(sim, dt, &cmd, &r), SIM_OK);
        out->stall_s = r.speed_kmh < 0.05 && r.sched_kmh > 3.0 ? out->stall_s + dt : 0.0;
        out->longest_stall_s = fmax(out->longest_stall_s, out->stall_s);
        out->sum += r.deviation_kmh * dt;
        out->sum2 += r.deviation_kmh * r.deviation_kmh * dt;
        out->t += dt;
    }
    sim_get_totals(sim, &t);
    out->energy_kwh = t.battery_kwh;
    out->distance_km = t.distance_km;
    sim_driver_free(d);
    sim_free(sim);
    sim_schedule_free(s);
}

static double sigma(const struct drive *d)
{
    double mean = d->sum / d->t;

    return sqrt(d->sum2 / d->t - mean * mean);
}

/* The microcomputer, types 1-3, samples at 8 Hz (commands change only on
 * its grid, here stepped at 1/16 s), works only its stage's states, and
 * follows the FUDS as closely as the car allows; the contactor stages hold
 * a state for at least half a second. */
static void micro_types(void **state)
{
    struct sim_config c;
    const int steps[4] = { 0, 2, 5, 0 };

    (void)state;
    fixture_config("testbed.deck", &c);
    for (int type = 1; type <= 3; type++) {
        struct sim_driver_spec spec = { .cls = MICRO, .variant = type };
        struct drive d;

        drive(&c, &spec, SIM_STAGE_DECK, 1.0 / 16.0, &d);
        assert_false(d.off_grid);
        assert_true(d.min_cmd_gap >= 1.0 / SIM_SAMPLE_HZ - 1e-9);
        assert_true(d.max_step <= steps[type]);
        if (type < 3)
            assert_true(d.min_step_gap >= 0.5 - 1e-9);
        /* It leaves rest with the set point: never a second at rest while
         * the schedule is above 3 km/h. */
        assert_true(d.longest_stall_s < 1.0);
        assert_true(sigma(&d) < 4.5);
        ENSURE_NEAR(d.distance_km, 11.99, 0.5);
    }
}

/* The operator acts at most once a second and tracks worse than the
 * microcomputer on the same stage. */
static void operator_driver(void **state)
{
    struct sim_config c;
    struct sim_driver_spec op = { .cls = OPERATOR, .variant = 0 }, mc = { .cls = MICRO, .variant = 2 };
    struct drive a, b;

    (void)state;
    fixture_config("testbed.deck", &c);
    drive(&c, &op, 6, 1.0 / 8.0, &a);
    drive(&c, &mc, 6, 1.0 / 8.0, &b);
    assert_true(a.min_cmd_gap >= 1.0 - 1e-9);
    assert_true(sigma(&a) > sigma(&b));
    ENSURE_NEAR(a.distance_km, 11.99, 1.5);
}

/* The LQR in the vehicle (Table VII's finding on the FUDS): case 1 uses the
 * least energy and tracks worst; case 3 tracks best. */
static void lqr_in_vehicle(void **state)
{
    struct sim_config c;
    struct drive d[3];
    const int cases[3] = { 1, 3, 8 };

    (void)state;
    fixture_config("testbed.deck", &c);
    for (int i = 0; i < 3; i++) {
        struct sim_driver_spec spec = { .cls = LQR, .variant = cases[i] };

        drive(&c, &spec, SIM_STAGE_DECK, 1.0 / 8.0, &d[i]);
    }
    assert_true(d[0].energy_kwh < d[1].energy_kwh);
    assert_true(d[0].energy_kwh < d[2].energy_kwh);
    assert_true(sigma(&d[1]) < sigma(&d[0]));
    assert_true(sigma(&d[2]) < sigma(&d[0]));
}

static double fuds_energy(const struct sim_config *c)
{
    struct sim_schedule *s = udds(c);
    struct sim *sim;
    struct sim_record r;
    struct sim_totals t;

    assert_int_equal(sim_create(c, s, &sim), SIM_OK);
    while (!sim_finished(sim))
        assert_int_equal(sim_step(sim, 1.0, NULL, &r), SIM_OK);
    sim_get_totals(sim, &t);
    sim_free(sim);
    sim_schedule_free(s);
    return t.motor_kwh + t.engine_kwh;
}

/* Disturbances in a run: uphill and into the wind cost energy, downhill
 * saves it. */
static void disturbed_runs(void **state)
{
    struct sim_config c;
    double level, up, down, wind;

    (void)state;
    fixture_config("testbed-electric.deck", &c);
    level = fuds_energy(&c);
    c.env.grade_pct = 1.0;
    up = fuds_energy(&c);
    c.env.grade_pct = -1.0;
    down = fuds_energy(&c);
    c.env.grade_pct = 0.0;
    c.env.headwind_kmh = 20.0;
    wind = fuds_energy(&c);
    assert_true(up > 1.1 * level);
    assert_true(down < 0.9 * level);
    assert_true(wind > level);
}

/* A running sim takes another power stage and carries on where it is; a
 * stage that is none of Table IV's is refused and changes nothing. */
static void stage_mid_run(void **state)
{
    struct sim_config c;
    struct sim_schedule *s;
    struct sim *sim;
    struct sim_record r;
    struct sim_command cmd = { 5, 0.0, 0.0, -1 };
    double v, t;

    (void)state;
    fixture_config("testbed.deck", &c);
    s = udds(&c);
    assert_int_equal(sim_create(&c, s, &sim), SIM_OK);
    for (int i = 0; i < 80; i++)
        assert_int_equal(sim_step(sim, 0.125, &cmd, &r), SIM_OK);
    v = sim_speed_kmh(sim);
    t = sim_time(sim);
    assert_int_equal(sim_set_power_stage(sim, 7), SIM_EDECK);
    assert_int_equal(sim_get_config(sim)->ctl.steps, 5);
    assert_int_equal(sim_set_power_stage(sim, 256), SIM_OK);
    assert_string_equal(sim_get_config(sim)->ctl.kind->word, "chopper");
    ENSURE_NEAR(sim_speed_kmh(sim), v, 0.0);
    ENSURE_NEAR(sim_time(sim), t, 0.0);
    cmd.motor_v = 40.0;
    assert_int_equal(sim_step(sim, 0.125, &cmd, &r), SIM_OK);
    assert_true(fabs(r.speed_kmh - v) < 1.0);
    assert_int_equal(sim_set_power_stage(sim, SIM_STAGE_DECK), SIM_OK);
    assert_string_equal(sim_get_config(sim)->ctl.kind->word, "step");
    assert_int_equal(sim_get_config(sim)->ctl.steps, 5);
    sim_free(sim);
    sim_schedule_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(class_table),
        cmocka_unit_test(power_stages),
        cmocka_unit_test(stage_mid_run),
        cmocka_unit_test(micro_types),
        cmocka_unit_test(operator_driver),
        cmocka_unit_test(lqr_in_vehicle),
        cmocka_unit_test(disturbed_runs),
    };

    return RUN_TESTS(tests);
}
