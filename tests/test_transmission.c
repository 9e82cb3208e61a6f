/* test_transmission.c - axle, gearbox and CVT efficiency and gear choice (report Eq 22-26). */
#include "ensure.h"

#include "transmission.h"

/* Eq 23 at PSPD 50 %, PP 50 %: 0.01217*2500 + 0.8879*50 + 4.261 = 30.425 + 44.395
 * + 4.261 = 79.081; / 50 = 1.58162; 95.8 - 1.58162 = 94.21838 %. */
static void axle_ordinary(void **state)
{
    (void)state;
    ENSURE_NEAR(trans_axle_eff_pct(50.0, 50.0), 94.21838, 1e-9);
    /* PSPD 10 %, PP 1 %: 1.217 + 8.879 + 4.261 = 14.357; 95.8 - 14.357 = 81.443 %. */
    ENSURE_NEAR(trans_axle_eff_pct(10.0, 1.0), 81.443, 1e-9);
    /* At rest, full power: 95.8 - 4.261/100 = 95.75739 %. */
    ENSURE_NEAR(trans_axle_eff_pct(0.0, 100.0), 95.75739, 1e-9);
}

/* The fit's 1/PP term: at PP 0.5 % it would give 95.8 - 158.16 < 0, so the
 * floor holds; zero power gives the floor too, and a negative (regenerative)
 * power uses |PP|. */
static void axle_floor_and_sign(void **state)
{
    (void)state;
    ENSURE_NEAR(trans_axle_eff_pct(50.0, 0.5), TRANS_EFF_FLOOR_PCT, 0.0);
    ENSURE_NEAR(trans_axle_eff_pct(50.0, 0.0), TRANS_EFF_FLOOR_PCT, 0.0);
    ENSURE_NEAR(trans_axle_eff_pct(50.0, -50.0), 94.21838, 1e-9);
    /* Efficiency rises with power at fixed speed. */
    assert_true(trans_axle_eff_pct(50.0, 20.0) < trans_axle_eff_pct(50.0, 80.0));
}

/* Eq 24-25: first gear 3.80 gives e^(-0.084) = 0.919431; 1:1 is 1; the
 * overdrive 0.88 gives e^(-0.0036) = 0.996406, and the listing's
 * e^(0.03 (1 - 1/0.88)) = e^(-0.0040909) = 0.995917. */
static void gear_factor(void **state)
{
    (void)state;
    ENSURE_NEAR(trans_gear_factor(3.80, false), 0.9194312561, 1e-9);
    ENSURE_NEAR(trans_gear_factor(1.00, false), 1.0, 0.0);
    ENSURE_NEAR(trans_gear_factor(0.88, false), 0.9964064722, 1e-9);
    ENSURE_NEAR(trans_gear_factor(0.88, true), 0.9959174473, 1e-9);
    /* The listing's form only differs for overdrive. */
    ENSURE_NEAR(trans_gear_factor(2.06, true), trans_gear_factor(2.06, false), 0.0);
    /* Ch. II: "94.5 percent at 2.55:1" is 99 e^(-0.0465) = 94.50 %. */
    ENSURE_NEAR(99.0 * trans_gear_factor(2.55, false), 94.502, 1e-3);
}

/* Eq 26, first gear at PSPD_T 50 %, PP 50 %: 0.00405*2500 - 0.1849*50 + 1.565 =
 * 10.125 - 9.245 + 1.565 = 2.445; / 50 = 0.0489; 0.919431 * 98.9511 = 90.97873 %. */
static void gearbox_ordinary(void **state)
{
    double f = trans_gear_factor(3.80, false);

    (void)state;
    ENSURE_NEAR(trans_gearbox_eff_pct(f, 50.0, 50.0), 90.97873416, 1e-7);
    /* PSPD_T 100 %, PP 30 %: 40.5 - 18.49 + 1.565 = 23.575; / 30 = 0.785833;
     * 0.919431 * 98.214167 = 90.30117 %. */
    ENSURE_NEAR(trans_gearbox_eff_pct(f, 100.0, 30.0), 90.30117462, 1e-7);
}

/* Eq 26's numerator is negative between 11.2 % and 34.4 % of shaft speed, so
 * at low power it would pass the gear's maximum: at PSPD_T 20 %, PP 1 %,
 * 1.62 - 3.698 + 1.565 = -0.513 gives 0.919431 * 99.513 = 91.4954 %, above
 * 99 * 0.919431 = 91.0237 %: the ceiling holds.  At PSPD_T 100 %, PP 0.05 %
 * the fit is far below zero and the floor holds. */
static void gearbox_ceiling_and_floor(void **state)
{
    double f = trans_gear_factor(3.80, false);

    (void)state;
    ENSURE_NEAR(trans_gearbox_eff_pct(f, 20.0, 1.0), 99.0 * f, 1e-9);
    ENSURE_NEAR(trans_gearbox_eff_pct(f, 100.0, 0.05), TRANS_EFF_FLOOR_PCT, 0.0);
    ENSURE_NEAR(trans_gearbox_eff_pct(f, 100.0, 0.0), TRANS_EFF_FLOOR_PCT, 0.0);
    /* Overdrive: the maximum is 99 * 0.996406 = 98.644 %. */
    ENSURE_NEAR(trans_gearbox_eff_pct(trans_gear_factor(0.88, false), 20.0, 1.0),
                98.64424, 1e-4);
}

/* PTRSPD: n = v 9.549 / r * AR * GR; 25 m/s in third: 25 * 9.549 / 0.343 *
 * 4.13 * 1.26 = 3621.80 rpm. */
static void motor_speed(void **state)
{
    (void)state;
    ENSURE_NEAR(trans_motor_rpm(25.0, 0.343, 4.13, 1.26), 3621.7993, 1e-3);
    ENSURE_NEAR(trans_motor_rpm(0.0, 0.343, 4.13, 1.26), 0.0, 0.0);
}

static const double gears[] = { 3.80, 2.06, 1.26, 0.88 };

/* Shifting up: at 5 m/s first gear turns 5 * 9.549 / 0.343 * 4.13 * 3.80 =
 * 2184.8 rpm > 1500, second 1184.4 rpm: second gear (index 1).  At 20 m/s the
 * car runs up to top gear (2023 rpm, no higher gear). */
static void gear_shift_up(void **state)
{
    (void)state;
    assert_int_equal(trans_select_gear(gears, 3, 0, 5.0, 0.343, 4.13, 1500, 500), 1);
    assert_int_equal(trans_select_gear(gears, 3, 0, 20.0, 0.343, 4.13, 1500, 500), 3);
    /* Between the shift speeds nothing changes: 8 m/s in second is 1895 rpm > 1500,
     * in third 1159 rpm: from third it stays. */
    assert_int_equal(trans_select_gear(gears, 3, 2, 8.0, 0.343, 4.13, 1500, 500), 2);
}

/* Shifting down: at 1 m/s top gear turns 101.2 rpm < 500, and every gear down to
 * first (436.9 rpm) is still below: first gear.  At rest, first. */
static void gear_shift_down(void **state)
{
    (void)state;
    assert_int_equal(trans_select_gear(gears, 3, 3, 1.0, 0.343, 4.13, 1500, 500), 0);
    assert_int_equal(trans_select_gear(gears, 3, 3, 0.0, 0.343, 4.13, 1500, 500), 0);
    /* 3 m/s from top: 303.6 rpm; third 434.7; second 710.7 rpm: second. */
    assert_int_equal(trans_select_gear(gears, 3, 3, 3.0, 0.343, 4.13, 1500, 500), 1);
}

/* With the hybrid engaged the gearbox is held to its hybrid gear (third). */
static void gear_hybrid_limit(void **state)
{
    (void)state;
    assert_int_equal(trans_select_gear(gears, 2, 3, 25.0, 0.343, 4.13, 1500, 500), 2);
    assert_int_equal(trans_select_gear(gears, 2, 0, 25.0, 0.343, 4.13, 1500, 500), 2);
}

/* Ratios closer than the shift band: 2.0 then 1.8 with 1500/1450 rpm.  At a
 * speed giving 1550 rpm in first, second gives 1395 rpm < 1450; the listing
 * would shift back and forth for ever, the rule shifts once per increment. */
static void gear_no_hunting(void **state)
{
    static const double close[] = { 2.0, 1.8 };
    double v = 1550.0 / (9.549 / 0.343 * 4.13 * 2.0);

    (void)state;
    assert_int_equal(trans_select_gear(close, 1, 0, v, 0.343, 4.13, 1500, 1450), 1);
    assert_int_equal(trans_select_gear(close, 1, 1, v, 0.343, 4.13, 1500, 1450), 0);
}

/* TRASEFF: a 2 x 20 map, rows at speed ratios 0.5 and 1.0, columns 5 % ... 100 %;
 * row 0.5 holds 70 + p/10, row 1.0 holds 80 + p/10 (p in %). */
static struct interp_table *cvt_map(void)
{
    double rows[2] = { 0.5, 1.0 }, cols[20], z[40];

    for (int j = 0; j < 20; j++) {
        cols[j] = 5.0 * (j + 1);
        z[j] = 70.0 + cols[j] / 10.0;
        z[20 + j] = 80.0 + cols[j] / 10.0;
    }
    return interp_table_new(2, rows, 20, cols, z);
}

/* Bilinear inside: ratio 0.75, 42.5 %: halfway between the rows, 75 + 4.25 =
 * 79.25 %.  Outside, clamped: ratio 2.0 at 200 % is row 1.0 at 100 %, 90 %;
 * below, ratio 0.1 at 1 % is 70 + 0.5 = 70.5 %.  The 1983 listing extrapolates
 * past the last row and column: ratio 1.5 at 100 % is 80 + 20 + 10 = 100 % (the
 * ceiling), at 50 % it is 80 + 5 + 10 = 95 %. */
static void cvt_efficiency(void **state)
{
    struct interp_table *map = cvt_map();

    (void)state;
    assert_non_null(map);
    ENSURE_NEAR(trans_cvt_eff_pct(map, 0.75, 42.5, INTERP_CLAMP), 79.25, 1e-9);
    ENSURE_NEAR(trans_cvt_eff_pct(map, 2.0, 200.0, INTERP_CLAMP), 90.0, 1e-9);
    ENSURE_NEAR(trans_cvt_eff_pct(map, 0.1, 1.0, INTERP_CLAMP), 70.5, 1e-9);
    ENSURE_NEAR(trans_cvt_eff_pct(map, 1.5, 50.0, INTERP_LISTING), 95.0, 1e-9);
    ENSURE_NEAR(trans_cvt_eff_pct(map, 1.5, 100.0, INTERP_LISTING), TRANS_EFF_CEILING_PCT, 0.0);
    ENSURE_NEAR(trans_cvt_eff_pct(map, 0.1, 1.0, INTERP_LISTING), 70.5, 1e-9);
    /* Regeneration uses |PP| as the fits do. */
    ENSURE_NEAR(trans_cvt_eff_pct(map, 0.75, -42.5, INTERP_CLAMP), 79.25, 1e-9);
    interp_table_free(map);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(axle_ordinary),
        cmocka_unit_test(axle_floor_and_sign),
        cmocka_unit_test(gear_factor),
        cmocka_unit_test(gearbox_ordinary),
        cmocka_unit_test(gearbox_ceiling_and_floor),
        cmocka_unit_test(motor_speed),
        cmocka_unit_test(gear_shift_up),
        cmocka_unit_test(gear_shift_down),
        cmocka_unit_test(gear_hybrid_limit),
        cmocka_unit_test(gear_no_hunting),
        cmocka_unit_test(cvt_efficiency),
    };

    return RUN_TESTS(tests);
}
