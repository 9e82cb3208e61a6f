/* test_mass.c - vehicle masses and frontal area (report Eq 13-21) and motor mass (Eq 42-43). */
#include "ensure.h"

#include "mass.h"

/* Eq 42 at 3200 rpm: log10 6 = 0.778151; 5.75^0.778151 = e^(0.778151 * 1.749200)
 * = e^1.361142 = 3.900646; * 21.5 = 83.864 kg.  1 kW: log10 1 = 0, so 21.5 kg. */
static void motor_mass_rated_speed(void **state)
{
    (void)state;
    ENSURE_NEAR(mass_motor_kg(6.0, 3200.0, true), 83.8639, 1e-3);
    ENSURE_NEAR(mass_motor_kg(1.0, 3200.0, true), 21.5, 1e-12);
    /* The design option's 15 kW motor: e^(1.176091 * 1.749200) * 21.5 = 168.22 kg. */
    ENSURE_NEAR(mass_motor_kg(15.0, 3200.0, true), 168.220, 1e-2);
}

/* Eq 43 away from 3200 rpm: 0.162^log10(6400/3200) = e^(0.301030 * -1.820159)
 * = 0.578138, so a 6400 rpm motor of 6 kW is 48.486 kg; at 1600 rpm the factor
 * is 1/0.578138 and the motor 145.056 kg.  The listing drops the factor. */
static void motor_mass_other_speeds(void **state)
{
    (void)state;
    ENSURE_NEAR(mass_motor_kg(6.0, 6400.0, true), 48.4859, 1e-3);
    ENSURE_NEAR(mass_motor_kg(6.0, 1600.0, true), 145.0556, 1e-3);
    ENSURE_NEAR(mass_motor_kg(6.0, 6400.0, false), 83.8639, 1e-3);
    assert_true(mass_motor_kg(6.0, 4000.0, true) < mass_motor_kg(6.0, 3000.0, true));
}

/* Eq 18, the reference car: MM = 83.865 + 10 (hybrid engine) = 93.865;
 * (325 + 350 + 93.865) / 0.74 = 1039.007; + 0.85 * 270 = 229.5: VM = 1268.507 kg. */
static void test_mass_reference(void **state)
{
    (void)state;
    ENSURE_NEAR(mass_test_kg(325.0, 270.0, 350.0, 93.865), 1268.507, 1e-3);
    /* No payload: the powered masses alone over 0.74. */
    ENSURE_NEAR(mass_test_kg(325.0, 0.0, 350.0, 93.865), 768.865 / 0.74, 1e-9);
}

/* Eq 13-17: GVM = (325 + 270 + 350 + 93.865) / 0.74 = 1403.872 kg; the chassis
 * is 0.26 of it, 365.007 kg, and GVM = CM + FM + PM + BM + MM (Eq 13) holds. */
static void gross_and_chassis(void **state)
{
    double gvm = mass_gross_kg(325.0, 270.0, 350.0, 93.865);

    (void)state;
    ENSURE_NEAR(gvm, 1403.8716, 1e-3);
    ENSURE_NEAR(mass_chassis_kg(gvm), 365.0066, 1e-3);
    ENSURE_NEAR(mass_chassis_kg(gvm) + 325.0 + 270.0 + 350.0 + 93.865, gvm, 1e-9);
}

/* Eq 16 vs 18: VM = GVM - PM/2 exactly, and Eq 18 rounds 1/0.74 - 1/2 =
 * 0.851351 to 0.85, so it is lower by 0.001351 * 270 = 0.3649 kg. */
static void test_mass_rounding(void **state)
{
    double gvm = mass_gross_kg(325.0, 270.0, 350.0, 93.865);
    double vm = mass_test_kg(325.0, 270.0, 350.0, 93.865);

    (void)state;
    ENSURE_NEAR((gvm - 270.0 / 2.0) - vm, (1.0 / 0.74 - 0.5 - 0.85) * 270.0, 1e-9);
}

/* Eq 21: doubling the mass widens the car by sqrt 2; no change, no widening. */
static void frontal_area_scaling(void **state)
{
    (void)state;
    ENSURE_NEAR(mass_frontal_area_m2(1.80, 2537.0, 1268.5), 1.80 * sqrt(2.0), 1e-12);
    ENSURE_NEAR(mass_frontal_area_m2(1.80, 1268.5, 1268.5), 1.80, 0.0);
    ENSURE_NEAR(mass_frontal_area_m2(1.80, 1268.5 / 4.0, 1268.5), 0.90, 1e-12);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(motor_mass_rated_speed),
        cmocka_unit_test(motor_mass_other_speeds),
        cmocka_unit_test(test_mass_reference),
        cmocka_unit_test(gross_and_chassis),
        cmocka_unit_test(test_mass_rounding),
        cmocka_unit_test(frontal_area_scaling),
    };

    return RUN_TESTS(tests);
}
