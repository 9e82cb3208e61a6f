/* test_controller.c - step-voltage and chopper controllers (report Eq 44-47; VSTEP, VCHOP). */
#include "ensure.h"

#include "battery.h"
#include "controller.h"
#include "fixtures.h"

/* The reference car at 27 C: R_B* = 0.00087*729 - 0.047*27 + 1.63 = 0.99523,
 * so the top step's 0.036 ohm is 0.0358283 ohm in the default mode and stays
 * 0.036 ohm in 1983 mode (mass scaling only).  A full pack: V_B0 = 73.1 V. */
static struct model ref, ref83;

static int setup(void **state)
{
    (void)state;
    fixture_model("testbed.deck", SIM_COMPAT_DEFAULT, &ref);
    fixture_model("testbed.deck", SIM_COMPAT_1983, &ref83);
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    model_free(&ref);
    model_free(&ref83);
    return 0;
}

static void resistances_scaled(void **state)
{
    (void)state;
    ENSURE_NEAR(ref.steps.r_src[4], 0.036 * 0.99523, 1e-12);
    ENSURE_NEAR(ref.steps.r_src[0], 0.001 * 0.99523, 1e-12);
    ENSURE_NEAR(ref83.steps.r_src[4], 0.036, 0.0);
}

/* Top step at 3200 rpm (C = 3200 * 2.2240e-4 = 0.71168 ohm), I*R drop solved
 * exactly: I = 73.1 / (0.04 + 0.71168 + 0.0358283) = 92.8244 A, V_M = 92.8244
 * * 0.75168 = 69.7743 V, E_a I_a = 0.71168 * 92.8244^2 = 6132.10 W; the
 * battery carries the whole current. */
static void step_top_exact(void **state)
{
    struct ctl_point pt;

    (void)state;
    ctl_step_point(&ref.steps, &ref.motor, 4, 3200.0, 73.1, 0.0, true, &pt);
    ENSURE_NEAR(pt.motor.i_a, 92.824421, 1e-5);
    ENSURE_NEAR(pt.motor.v, 69.774261, 1e-5);
    ENSURE_NEAR(pt.motor.ea_ia_w, 6132.1004, 1e-3);
    ENSURE_NEAR(pt.battery_a, pt.motor.i_a, 1e-12);
    /* The network delivers V_M I_a: the drop is inside the battery. */
    ENSURE_NEAR(pt.battery_w, pt.motor.v * pt.motor.i_a, 1e-9);
}

/* First step at 1000 rpm: I = 0.167 * 73.1 / (0.04 + 0.2224 + 0.00099523) =
 * 12.2077 / 0.263395 = 46.3475 A; the battery current is f I = 7.74003 A
 * (power balance through the series-parallel network). */
static void step_first(void **state)
{
    struct ctl_point pt;

    (void)state;
    ctl_step_point(&ref.steps, &ref.motor, 0, 1000.0, 73.1, 0.0, true, &pt);
    ENSURE_NEAR(pt.motor.i_a, 46.347460, 1e-5);
    ENSURE_NEAR(pt.battery_a, 7.7400259, 1e-6);
}

/* The listing's iteration, top step at 3200 rpm from zero current:
 * V = 73.1, I = 73.1 / 0.75168 = 97.2488, drop 3.50096 V (> 0.3 V from 0);
 * V = 69.5990, I = 92.5913, drop 3.33329 V (0.17 V change): stop at
 * I = 92.5913 A, short of the fixed point 73.1 / 0.78768 = 92.8042 A. */
static void step_listing_iteration(void **state)
{
    struct ctl_point pt;

    (void)state;
    ctl_step_point(&ref83.steps, &ref83.motor, 4, 3200.0, 73.1, 0.0, false, &pt);
    ENSURE_NEAR(pt.motor.i_a, 92.591318, 1e-5);
    ENSURE_NEAR(pt.motor.v, 69.599042, 1e-5);
    ctl_step_point(&ref83.steps, &ref83.motor, 4, 3200.0, 73.1, 0.0, true, &pt);
    ENSURE_NEAR(pt.motor.i_a, 92.804184, 1e-5);
}

/* VSTEP takes the first step that reaches 80 % of the requirement, so the one
 * below it falls short.  At 2000 rpm: step 1 (12.2 V) gives under 0.5 kW. */
static void step_select_share(void **state)
{
    (void)state;
    for (double req = 200.0; req <= 6000.0; req += 200.0) {
        struct ctl_point pt, below;

        ctl_step_select(&ref.steps, &ref.motor, 2000.0, 73.1, req, true, &pt);
        assert_false(pt.current_limited);
        if (pt.step < 4)
            assert_true(pt.motor.p_out_w >= CTL_STEP_ACCEPT_SHARE * req);
        if (pt.step > 0) {
            ctl_step_point(&ref.steps, &ref.motor, pt.step - 1, 2000.0, 73.1, 0.0, true, &below);
            assert_true(below.motor.p_out_w < CTL_STEP_ACCEPT_SHARE * req);
        }
    }
}

/* At 300 rpm (C = 0.06672 ohm) and 20 kW asked: steps 1 to 4 give at most
 * E_a I_a = 10.2 kW; the top step would draw 73.1 / (0.04 + 0.06672 +
 * 0.0358283) = 512.8 A > 400 A, so VSTEP falls back to step 4:
 * 0.667 * 73.1 / (0.04 + 0.06672 + 0.0179141) = 391.2 A. */
static void step_select_current_limit(void **state)
{
    struct ctl_point pt;

    (void)state;
    ctl_step_select(&ref.steps, &ref.motor, 300.0, 73.1, 20000.0, true, &pt);
    assert_int_equal(pt.step, 3);
    assert_true(pt.current_limited);
    ENSURE_NEAR(pt.motor.i_a, 391.2066, 1e-3);
}

/* More than the top step can give at speed: the top step, marked voltage limited. */
static void step_select_top(void **state)
{
    struct ctl_point pt;

    (void)state;
    ctl_step_select(&ref.steps, &ref.motor, 3200.0, 73.1, 20000.0, true, &pt);
    assert_int_equal(pt.step, 4);
    assert_true(pt.voltage_limited);
    assert_true(pt.motor.p_out_w < 20000.0);
}

/* A shunt motor on a step controller is evaluated at no less than 1000 rpm. */
static void step_shunt_floor(void **state)
{
    struct model shunt;
    struct step_stage st = { 2, { 0.5, 1.0 }, { 0.01, 0.02 } };
    struct ctl_point a, b;

    (void)state;
    fixture_model("shunt-chopper-cvt.deck", SIM_COMPAT_DEFAULT, &shunt);
    ctl_step_point(&st, &shunt.motor, 0, 500.0, 97.5, 0.0, true, &a);
    ctl_step_point(&st, &shunt.motor, 0, CTL_SHUNT_MIN_RPM, 97.5, 0.0, true, &b);
    ENSURE_NEAR(a.motor.rpm, CTL_SHUNT_MIN_RPM, 0.0);
    ENSURE_NEAR(a.motor.i_a, b.motor.i_a, 0.0);
    /* V = f V_B0 / (1 + g R) with the field in g: g = (1 - 6.338/20)/0.03 + 1/20. */
    ENSURE_NEAR(a.motor.v, 48.75 / (1.0 + ((1.0 - 6.338 / 20.0) / 0.03 + 0.05) * 0.01), 1e-9);
    model_free(&shunt);
}

/* Eq 47 at 3200 rpm through 0.0358283 ohm: V_M = (73.1 - 1.5) / (1.03 +
 * 0.0358283 / 0.75168) = 71.6 / 1.077665 = 66.4400 V, I = 88.3887 A, well
 * under the current limit's 400 * 0.75168 = 300.7 V: voltage limited. */
static void chopper_maximum(void **state)
{
    bool current;

    (void)state;
    ENSURE_NEAR(ctl_chopper_max_v(&ref.motor, 3200.0, 73.1, ref.steps.r_src[4], &current),
                66.439987, 1e-5);
    assert_false(current);
    /* 600 rpm: 57.902 V by voltage, 400 * 0.17344 = 69.376 V at 400 A: still
     * voltage limited.  300 rpm: 52.426 V by voltage, 42.688 V at 400 A:
     * current limited. */
    ENSURE_NEAR(ctl_chopper_max_v(&ref.motor, 600.0, 73.1, ref.steps.r_src[4], &current),
                57.901890, 1e-5);
    assert_false(current);
    ENSURE_NEAR(ctl_chopper_max_v(&ref.motor, 300.0, 73.1, ref.steps.r_src[4], &current),
                42.688, 1e-9);
    assert_true(current);
}

/* Power balance: at full conduction the battery current is the motor current
 * ((1.03 * 66.4400 + 1.5) * 88.3887 = 6181.30 W both ways); at half the
 * voltage, 33.2200 V and 44.1943 A, the battery delivers (1.03 V + 1.5) I =
 * 1578.47 W, i.e. I_B = 2P / (73.1 + sqrt(73.1^2 - 4 R P)) = 21.8268 A, about
 * half the motor current. */
static void chopper_power_balance(void **state)
{
    double r = ref.steps.r_src[4];
    struct ctl_point full, half;

    (void)state;
    ctl_chopper_at_voltage(&ref.motor, 3200.0, 73.1, r, 1000.0, &full);
    ENSURE_NEAR(full.motor.v, 66.439987, 1e-5);
    assert_true(full.voltage_limited);
    ENSURE_NEAR(full.battery_a, full.motor.i_a, 1e-9);
    ENSURE_NEAR(full.battery_w, 6181.3005, 1e-3);
    ctl_chopper_at_voltage(&ref.motor, 3200.0, 73.1, r, 66.439987 / 2.0, &half);
    ENSURE_NEAR(half.motor.i_a, 44.194329, 1e-5);
    ENSURE_NEAR(half.battery_w, 1578.4709, 1e-3);
    ENSURE_NEAR(half.battery_a, 21.826810, 1e-5);
    /* The battery's output covers the motor input and the chopper's loss. */
    assert_true(half.battery_w > half.motor.p_in_w);
}

/* Delivering a power: 3 kW at 3200 rpm is met exactly with a voltage below the
 * maximum; 10 kW is not, and the chopper gives its maximum. */
static void chopper_for_power(void **state)
{
    double r = ref.steps.r_src[4];
    struct ctl_point pt;

    (void)state;
    assert_int_equal(ctl_chopper_for_power(&ref.motor, 3200.0, 73.1, r, 3000.0, &pt),
                     0);
    ENSURE_NEAR(pt.motor.p_out_w, 3000.0, 1e-2);
    assert_false(pt.voltage_limited || pt.current_limited);
    assert_true(pt.motor.v < 66.43);
    assert_true(pt.battery_a < pt.motor.i_a);
    assert_int_equal(ctl_chopper_for_power(&ref.motor, 3200.0, 73.1, r, 10000.0, &pt),
                     0);
    assert_true(pt.voltage_limited);
    ENSURE_NEAR(pt.motor.v, 66.439987, 1e-5);
    /* Nothing asked, nothing drawn. */
    assert_int_equal(ctl_chopper_for_power(&ref.motor, 3200.0, 73.1, r, 0.0, &pt), 0);
    ENSURE_NEAR(pt.battery_a, 0.0, 0.0);
}

/* VCHOP (docs/design.md §12.6), 3 kW at 3200 rpm through 0.036 ohm: eta = 86.0 % (3000 W
 * is 50 %); E_a I_a = max(3000, 3000 * 0.71168 / (0.86 * 0.75168)) = 3302.74 W;
 * I = sqrt(3302.74 / 0.71168) = 68.1232 A; needed V = 68.1232 * (0.036 + 1.03
 * * 0.75168) + 1.5 = 56.6955 V <= 73.1 and below the 325.59 V that 400 A
 * would need: exact. */
static void chopper_listing_exact(void **state)
{
    struct ctl_point pt;
    bool exact;

    (void)state;
    ctl_chopper_listing(&ref83.motor, 3200.0, 73.1, 0.036, 3000.0, &pt, &exact);
    assert_true(exact);
    ENSURE_NEAR(pt.motor.p_out_w, 3000.0, 0.0);
    ENSURE_NEAR(pt.motor.ea_ia_w, 3302.7414, 1e-3);
    ENSURE_NEAR(pt.battery_a, 68.123179, 1e-5);
}

/* VCHOP short of voltage: 10 kW at 3200 rpm needs more than 73.1 V, so V = 73.1:
 * I = (73.1 - 1.5) / (0.036 + 1.03 * 0.75168) = 88.3699 A, E_a I_a = C I^2. */
static void chopper_listing_voltage(void **state)
{
    struct ctl_point pt;
    bool exact;
    double i = 71.6 / (0.036 + 1.03 * 0.75168);

    (void)state;
    ctl_chopper_listing(&ref83.motor, 3200.0, 73.1, 0.036, 10000.0, &pt, &exact);
    assert_false(exact);
    assert_true(pt.voltage_limited);
    ENSURE_NEAR(pt.motor.i_a, i, 1e-9);
    ENSURE_NEAR(pt.motor.ea_ia_w, 0.71168 * i * i, 1e-6);
    assert_true(pt.motor.p_out_w <= pt.motor.ea_ia_w);
    ENSURE_NEAR(pt.battery_a, pt.motor.i_a, 0.0);
}

/* VCHOP at the current limit: 20 kW at 300 rpm would need more than 400 A. */
static void chopper_listing_current(void **state)
{
    struct ctl_point pt;
    bool exact;

    (void)state;
    ctl_chopper_listing(&ref83.motor, 300.0, 73.1, 0.036, 20000.0, &pt, &exact);
    assert_false(exact);
    assert_true(pt.current_limited);
    ENSURE_NEAR(pt.motor.i_a, 400.0, 1e-9);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(resistances_scaled),
        cmocka_unit_test(step_top_exact),
        cmocka_unit_test(step_first),
        cmocka_unit_test(step_listing_iteration),
        cmocka_unit_test(step_select_share),
        cmocka_unit_test(step_select_current_limit),
        cmocka_unit_test(step_select_top),
        cmocka_unit_test(step_shunt_floor),
        cmocka_unit_test(chopper_maximum),
        cmocka_unit_test(chopper_power_balance),
        cmocka_unit_test(chopper_for_power),
        cmocka_unit_test(chopper_listing_exact),
        cmocka_unit_test(chopper_listing_voltage),
        cmocka_unit_test(chopper_listing_current),
    };

    ensure_main();
    return cmocka_run_group_tests_name(__FILE__, tests, setup, teardown);
}
