/* test_motor.c - DC series and shunt motors (report Eq 27-43) on the reference constants. */
#include "ensure.h"

#include "fixtures.h"
#include "motor.h"

/* Reference series motor (docs/design.md §11): k* = 2.2240e-4 ohm/rpm, R_a + R_f = 0.040 ohm. */
static struct model ref;
/* The shunt motor of shunt-chopper-cvt.deck: k* = 6.338e-3, R_a 0.03, R_f 20 ohm. */
static struct model shunt;

static int setup(void **state)
{
    (void)state;
    fixture_model("testbed.deck", SIM_COMPAT_DEFAULT, &ref);
    fixture_model("shunt-chopper-cvt.deck", SIM_COMPAT_DEFAULT, &shunt);
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    model_free(&ref);
    model_free(&shunt);
    return 0;
}

/* Eq 32-33 at the rating point, 72 V and 3200 rpm: C = 3200 * 2.2240e-4 =
 * 0.71168 ohm; I_a = 72 / 0.75168 = 95.7854 A, the rated current docs/design.md §11
 * chose k* for (V I = 6896.55 W, 6 kW at the shaft through 87 %); E_a I_a =
 * 0.71168 * 95.7854^2 = 6529.56 W. */
static void series_rating_point(void **state)
{
    struct motor_point pt;

    (void)state;
    motor_at_voltage(&ref.motor, 3200.0, 72.0, &pt);
    ENSURE_NEAR(pt.i_a, 95.785441, 1e-5);
    ENSURE_NEAR(pt.i_f, pt.i_a, 0.0);
    ENSURE_NEAR(pt.ea_ia_w, 6529.5577, 1e-3);
    ENSURE_NEAR(pt.p_in_w, 6896.5517, 1e-3);
    /* Eq 28: E_a I_a = V I - I^2 (R_a + R_f). */
    ENSURE_NEAR(pt.ea_ia_w, pt.p_in_w - pt.i_a * pt.i_a * 0.040, 1e-6);
}

/* Eq 40 at the rating point: the map is entered at E_a I_a = 108.826 % of
 * rated power, between the 100 % column's 87.0 and the 110 % column's 86.8
 * (rows 3000 and 3500 rpm hold the same values): 87.0 - 0.2 * 0.88260 =
 * 86.8235 %, and P_out = 0.868235 * 6896.55 = 5987.83 W, the rated 6 kW at
 * the shaft to 0.2 % (the 87 % of docs/design.md §11 is the map's at 100 %). */
static void series_output(void **state)
{
    struct motor_point pt;

    (void)state;
    motor_at_voltage(&ref.motor, 3200.0, 72.0, &pt);
    motor_output(&ref.motor, &pt);
    ENSURE_NEAR(pt.eff_pct, 86.823481, 1e-5);
    ENSURE_NEAR(pt.p_out_w, 5987.8263, 1e-2);
}

/* The current limit: 400 A on 72 V means C = 72/400 - 0.04 = 0.14 ohm, i.e.
 * n = 0.14 / 2.2240e-4 = 629.5 rpm, where E_a I_a = 0.14 * 400^2 = 22.4 kW,
 * docs/design.md §11's "about 22.4 kW" and nearly the 24 kW PMAX. */
static void series_current_limit(void **state)
{
    struct motor_point pt;
    double n = 0.14 / 2.2240e-4;

    (void)state;
    motor_at_voltage(&ref.motor, n, 72.0, &pt);
    ENSURE_NEAR(pt.i_a, 400.0, 1e-9);
    ENSURE_NEAR(pt.ea_ia_w, 22400.0, 1e-6);
    ENSURE_NEAR(motor_voltage_for_current(&ref.motor, n, 400.0), 72.0, 1e-9);
}

/* Zero speed: no back-EMF, I = V / R = 72 / 0.04 = 1800 A, and no power
 * converted; zero voltage, no current. */
static void series_edges(void **state)
{
    struct motor_point pt;

    (void)state;
    motor_at_voltage(&ref.motor, 0.0, 72.0, &pt);
    ENSURE_NEAR(pt.i_a, 1800.0, 1e-9);
    ENSURE_NEAR(pt.ea_ia_w, 0.0, 0.0);
    motor_output(&ref.motor, &pt);
    ENSURE_NEAR(pt.p_out_w, 0.0, 0.0);
    motor_at_voltage(&ref.motor, 3000.0, 0.0, &pt);
    ENSURE_NEAR(pt.i_a, 0.0, 0.0);
}

/* The cap of Eq 40: at 100 rpm and 72 V, C = 0.02224, I_a = 72 / 0.06224 =
 * 1156.81 A, E_a I_a = 29761.9 W but P_in = 83290.5 W; the map (clamped to
 * its 500 rpm, 300 % corner) gives 77.6 %, 64.6 kW > E_a I_a, so the output is
 * E_a I_a. */
static void series_output_cap(void **state)
{
    struct motor_point pt;

    (void)state;
    motor_at_voltage(&ref.motor, 100.0, 72.0, &pt);
    motor_output(&ref.motor, &pt);
    ENSURE_NEAR(pt.eff_pct, 77.6, 1e-9);
    ENSURE_NEAR(pt.p_out_w, pt.ea_ia_w, 0.0);
    ENSURE_NEAR(pt.ea_ia_w, 29761.90, 1e-1);
}

/* Series characteristic: at fixed voltage, current and power fall with speed. */
static void series_falls_with_speed(void **state)
{
    struct motor_point a, b;

    (void)state;
    for (double n = 600.0; n < 6000.0; n += 100.0) {
        motor_at_voltage(&ref.motor, n, 72.0, &a);
        motor_at_voltage(&ref.motor, n + 100.0, 72.0, &b);
        assert_true(b.i_a < a.i_a);
        assert_true(b.ea_ia_w < a.ea_ia_w);
    }
}

/* The map: at 2750 rpm and 3000 W (50 %), rows 2500 and 3000 both hold 86.0;
 * at 1250 rpm it is halfway between 83.2 (1000 rpm) and 84.8 (1500 rpm):
 * 84.0 %.  Past 6000 rpm the last two rows are equal, so clamping and the
 * listing's extrapolation agree (85.5 %). */
static void efficiency_map(void **state)
{
    struct model listing;

    (void)state;
    ENSURE_NEAR(motor_eff_pct(&ref.motor, 2750.0, 3000.0), 86.0, 1e-9);
    ENSURE_NEAR(motor_eff_pct(&ref.motor, 1250.0, 3000.0), 84.0, 1e-9);
    ENSURE_NEAR(motor_eff_pct(&ref.motor, 7000.0, 3000.0), 85.5, 1e-9);
    fixture_model("testbed.deck", SIM_COMPAT_1983, &listing);
    ENSURE_NEAR(motor_eff_pct(&listing.motor, 7000.0, 3000.0), 85.5, 1e-9);
    model_free(&listing);
}

/* Eq 35-37 at 80 V and 3000 rpm: C = 19.014 ohm, I_f = 80/20 = 4 A,
 * I_a = 80 (1 - 19.014/20) / 0.03 = 131.467 A, E_a = C I_f = 76.056 V,
 * E_a I_a = 9998.83 W: the shunt deck's 10 kW rating. */
static void shunt_rating_point(void **state)
{
    struct motor_point pt;

    (void)state;
    motor_at_voltage(&shunt.motor, 3000.0, 80.0, &pt);
    ENSURE_NEAR(pt.i_f, 4.0, 1e-12);
    ENSURE_NEAR(pt.i_a, 131.46667, 1e-4);
    ENSURE_NEAR(pt.ea_ia_w, 9998.8288, 1e-3);
    /* Eq 41's bracket is the input V (I_a + I_f). */
    ENSURE_NEAR(pt.p_in_w, 80.0 * (131.46667 + 4.0), 1e-2);
    /* Eq 34: V_a = E_a + I_a R_a. */
    ENSURE_NEAR(76.056 + pt.i_a * 0.03, 80.0, 1e-9);
}

/* Shunt versus series: the shunt motor's speed is nearly fixed by its field;
 * past n0 = R_f / k* = 3155.6 rpm it would generate, and the controller
 * blocks the reverse current: no armature current, no power, the field still
 * drawing V^2 / R_f = 320 W. */
static void shunt_no_load_speed(void **state)
{
    struct motor_point pt;

    (void)state;
    motor_at_voltage(&shunt.motor, 3200.0, 80.0, &pt);
    ENSURE_NEAR(pt.i_a, 0.0, 0.0);
    ENSURE_NEAR(pt.ea_ia_w, 0.0, 0.0);
    ENSURE_NEAR(pt.p_in_w, 320.0, 1e-9);
    motor_output(&shunt.motor, &pt);
    ENSURE_NEAR(pt.p_out_w, 0.0, 0.0);
    assert_true(isinf(motor_voltage_for_current(&shunt.motor, 3200.0, 100.0)));
    /* Below no-load speed, a little slower means much more current: at 2900
     * rpm, C = 18.3802, I_a = 80 (1 - 0.919010) / 0.03 = 215.97 A. */
    motor_at_voltage(&shunt.motor, 2900.0, 80.0, &pt);
    ENSURE_NEAR(pt.i_a, 215.9733, 1e-3);
}

/* Eq 38-39: 6 kW to 12 kW halves k*, R_a and R_f and doubles the current
 * limit; at the same voltage and speed the current and power double. */
static void rating_scale(void **state)
{
    struct motor_model m = ref.motor;
    struct motor_point a, b;

    (void)state;
    motor_at_voltage(&ref.motor, 3200.0, 72.0, &a);
    motor_scale_rating(&m, 12000.0);
    ENSURE_NEAR(m.k_star, 2.2240e-4 / 2.0, 1e-15);
    ENSURE_NEAR(m.r_a, 0.0125, 1e-15);
    ENSURE_NEAR(m.r_f, 0.0075, 1e-15);
    ENSURE_NEAR(m.max_current_a, 800.0, 1e-9);
    motor_at_voltage(&m, 3200.0, 72.0, &b);
    ENSURE_NEAR(b.i_a, 2.0 * a.i_a, 1e-9);
    ENSURE_NEAR(b.ea_ia_w, 2.0 * a.ea_ia_w, 1e-6);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(series_rating_point),
        cmocka_unit_test(series_output),
        cmocka_unit_test(series_current_limit),
        cmocka_unit_test(series_edges),
        cmocka_unit_test(series_output_cap),
        cmocka_unit_test(series_falls_with_speed),
        cmocka_unit_test(efficiency_map),
        cmocka_unit_test(shunt_rating_point),
        cmocka_unit_test(shunt_no_load_speed),
        cmocka_unit_test(rating_scale),
    };

    ensure_main();
    return cmocka_run_group_tests_name(__FILE__, tests, setup, teardown);
}
