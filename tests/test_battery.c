/* test_battery.c - the lead-acid battery (report Eq 48-58). */
#include "ensure.h"

#include <math.h>
#include <stdbool.h>

#include "battery.h"

/* Eq 48-50: at rest c = 195 Ah at 25 C (c* = 0.014*25 + 0.65 = 1).  At 80 A:
 * 195 - 50.64 + 9.13e-4 * 6400 = 150.2032 Ah; at 27 C times 1.028 = 154.4089;
 * at 0 C times 0.65 = 97.6321; at 40 C times 1.21 = 181.7459 Ah. */
static void capacity(void **state)
{
    (void)state;
    ENSURE_NEAR(battery_capacity_ah(0.0, 25.0), 195.0, 1e-9);
    ENSURE_NEAR(battery_capacity_ah(80.0, 25.0), 150.2032, 1e-9);
    ENSURE_NEAR(battery_capacity_ah(80.0, 27.0), 154.40889, 1e-5);
    ENSURE_NEAR(battery_capacity_ah(80.0, 0.0), 97.63208, 1e-5);
    ENSURE_NEAR(battery_capacity_ah(80.0, 40.0), 181.74587, 1e-5);
    ENSURE_NEAR(battery_capacity_factor(25.0), 1.0, 1e-12);
}

/* Eq 48's minimum: 195 - 0.633 * 346.66 + 9.13e-4 * 346.66^2 = 85.2823 Ah at
 * 346.66 A; above it the quadratic would rise again, so the current is held:
 * 400 A and 1000 A have the capacity of 346.66 A.  Below it capacity falls
 * as current rises. */
static void capacity_clamp(void **state)
{
    double floor_ah = battery_capacity_ah(BATTERY_CAPACITY_MIN_CURRENT_A, 25.0);

    (void)state;
    ENSURE_NEAR(floor_ah, 85.28231, 1e-4);
    ENSURE_NEAR(battery_capacity_ah(400.0, 25.0), floor_ah, 0.0);
    ENSURE_NEAR(battery_capacity_ah(1000.0, 25.0), floor_ah, 0.0);
    for (double i = 0.0; i < 340.0; i += 10.0)
        assert_true(battery_capacity_ah(i + 10.0, 25.0) < battery_capacity_ah(i, 25.0));
}

/* Eq 53: 100 A from a 700 kg pack loads each plate like 50 A from 350 kg; a
 * 144 V pack of 350 kg refers 100 A to 200 A of the 72 V pack. */
static void module_current(void **state)
{
    (void)state;
    ENSURE_NEAR(battery_module_current_a(100.0, 700.0, 72.0), 50.0, 1e-12);
    ENSURE_NEAR(battery_module_current_a(100.0, 350.0, 144.0), 200.0, 1e-12);
}

/* Eq 51-52, one hour at a steady 80 A (25 C): Ah = 80, average 80 A, R = 1,
 * DF = 80 / 150.2032 = 0.532612. */
static void discharge_steady(void **state)
{
    (void)state;
    ENSURE_NEAR(battery_discharge_fraction(80.0, 3600.0, 80.0, 25.0), 0.53261188, 1e-7);
    ENSURE_NEAR(battery_discharge_fraction(0.0, 3600.0, 80.0, 25.0), 0.0, 0.0);
    ENSURE_NEAR(battery_discharge_fraction(1.0, 0.0, 80.0, 25.0), 0.0, 0.0);
}

/* Load history after that hour: drawing 160 A now, R = 80/160 = 0.5 and
 * c(160) = 195 - 101.28 + 23.3728 = 117.0928 Ah, so DF = 0.5 * 80/117.0928 +
 * 0.5 * 0.532612 = 0.607915; drawing 40 A, R = 40/80 and c(40) = 171.1408,
 * DF = 0.500032; idling, R = 0 and DF = 80 / c(80) = 0.532612, the
 * electrolyte's recovery the report models. */
static void discharge_history(void **state)
{
    double steady = battery_discharge_fraction(80.0, 3600.0, 80.0, 25.0);

    (void)state;
    ENSURE_NEAR(battery_discharge_fraction(80.0, 3600.0, 160.0, 25.0), 0.6079153, 1e-6);
    ENSURE_NEAR(battery_discharge_fraction(80.0, 3600.0, 40.0, 25.0), 0.5000316, 1e-6);
    ENSURE_NEAR(battery_discharge_fraction(80.0, 3600.0, 0.0, 25.0), steady, 1e-12);
    /* Drawing harder discharges more; more charge drawn discharges more. */
    assert_true(battery_discharge_fraction(80.0, 3600.0, 160.0, 25.0) > steady);
    assert_true(battery_discharge_fraction(90.0, 3600.0, 80.0, 25.0) > steady);
    /* Cold discharges sooner: at 0 C the same draw is 0.532612 / 0.65. */
    ENSURE_NEAR(battery_discharge_fraction(80.0, 3600.0, 80.0, 0.0), steady / 0.65, 1e-9);
}

/* Eq 54: R_B* is 0.99875 at 25 C, 1.63 at 0 C and 1.142 at 40 C; Eq 55, 58: a
 * module is 0.003 R_B* ohm, halved when the pack's mass doubles. */
static void resistance(void **state)
{
    (void)state;
    ENSURE_NEAR(battery_resistance_factor(25.0), 0.99875, 1e-12);
    ENSURE_NEAR(battery_resistance_factor(0.0), 1.63, 1e-12);
    ENSURE_NEAR(battery_resistance_factor(40.0), 1.142, 1e-12);
    ENSURE_NEAR(battery_module_ohm(0.0, 350.0, 350.0), 0.00489, 1e-12);
    ENSURE_NEAR(battery_module_ohm(25.0, 350.0, 700.0), 0.003 * 0.99875 / 2.0, 1e-15);
}

/* Eq 56-57: a cell is 2.03 V full and 1.83 V empty at no load; the definition
 * of 100 % discharge, 1.75 V a cell at a steady 80 A, follows: at DF = 1 and
 * 80 A a module gives 6.09 - 0.003 * 0.99875 * 80 + 0.24 - 0.84 = 5.25030 V,
 * 1.75010 V in each of its three cells. */
static void voltage(void **state)
{
    (void)state;
    ENSURE_NEAR(battery_cell_v(0.0), 2.03, 1e-12);
    ENSURE_NEAR(battery_cell_v(1.0), 1.83, 1e-12);
    ENSURE_NEAR(battery_module_v(1.0, 80.0, 25.0) / 3.0, 1.75, 1e-3);
    ENSURE_NEAR(battery_module_v(0.0, 0.0, 25.0), 6.09, 1e-12);
    /* Voltage falls with discharge (from DF 0.143 on) and with current. */
    assert_true(battery_module_v(0.8, 0.0, 25.0) < battery_module_v(0.4, 0.0, 25.0));
    assert_true(battery_module_v(0.4, 200.0, 25.0) < battery_module_v(0.4, 0.0, 25.0));
}

/* The listing's pack voltage: full 73.1 V; at DIS = 50, 73.1 + 1.44 - 2.525 =
 * 72.015 V; empty 65.88 V; a 144 V pack twice that. */
static void pack_voltage(void **state)
{
    (void)state;
    ENSURE_NEAR(battery_pack_noload_v(0.0, 72.0), 73.1, 1e-12);
    ENSURE_NEAR(battery_pack_noload_v(0.5, 72.0), 72.015, 1e-9);
    ENSURE_NEAR(battery_pack_noload_v(1.0, 72.0), 65.88, 1e-9);
    ENSURE_NEAR(battery_pack_noload_v(0.5, 144.0), 144.03, 1e-9);
    /* Twelve modules of Eq 57 at no load, to the listing's rounding. */
    ENSURE_NEAR(battery_pack_noload_v(0.5, 72.0), 12.0 * battery_module_v(0.5, 0.0, 25.0), 0.05);
}

/* docs/design.md §17.3's closed form.  400 V open circuit, 0.1 ohm: 40 kW
 * is the smaller root of 0.1 I^2 - 400 I + 40000 = 0, (400 - sqrt(144000)) /
 * 0.2 = 102.634 A, at 389.737 V; charging 20 kW, (400 - sqrt(168000)) / 0.2 =
 * -49.390 A; past the vertex e^2 / 4 r0 = 400 kW, its 2000 A; no
 * resistance, P / e; the RC pair's 10 V taken off e first. */
static void current_from_power(void **state)
{
    bool at_most = true;
    double i;

    (void)state;
    i = pack_current_for_power(400.0, 0.0, 0.1, 40000.0, &at_most);
    ENSURE_NEAR(i, 102.6334, 1e-4);
    assert_false(at_most);
    ENSURE_NEAR((400.0 - 0.1 * i) * i, 40000.0, 1e-6);
    ENSURE_NEAR(pack_current_for_power(400.0, 0.0, 0.1, -20000.0, NULL), -49.3901, 1e-4);
    ENSURE_NEAR(pack_current_for_power(400.0, 0.0, 0.1, 500000.0, &at_most), 2000.0, 1e-9);
    assert_true(at_most);
    ENSURE_NEAR(pack_current_for_power(400.0, 0.0, 0.0, 40000.0, NULL), 100.0, 1e-12);
    ENSURE_NEAR(pack_current_for_power(400.0, 10.0, 0.0, 39000.0, NULL), 100.0, 1e-12);
    ENSURE_NEAR(pack_current_for_power(400.0, 0.0, 0.1, 0.0, NULL), 0.0, 0.0);
}

/* The RC pair from rest at 100 A through 0.05 ohm for one time constant:
 * 5 V (1 - 1/e) = 3.1606 V; then at no current it decays by e^(-dt/tau);
 * without a pair it holds none. */
static void rc_pair(void **state)
{
    double v;

    (void)state;
    v = pack_rc_after(0.0, 100.0, 0.05, 30.0, 30.0);
    ENSURE_NEAR(v, 5.0 * (1.0 - exp(-1.0)), 1e-12);
    ENSURE_NEAR(pack_rc_after(v, 0.0, 0.05, 30.0, 15.0), v * exp(-0.5), 1e-12);
    ENSURE_NEAR(pack_rc_after(2.0, 100.0, 0.0, 0.0, 1.0), 0.0, 0.0);
    /* Two half steps are one whole: the update is exact at constant current. */
    ENSURE_NEAR(pack_rc_after(pack_rc_after(1.0, 80.0, 0.05, 30.0, 5.0), 80.0, 0.05, 30.0, 5.0),
                pack_rc_after(1.0, 80.0, 0.05, 30.0, 10.0), 1e-12);
}

/* The generic NMC curve: its points, linear between, held at its ends; its
 * mean over 0-100 % is (1.5 + 33.73 + 2.09) / 10 = 3.732 V (trapezia), and
 * over 5-97 % (360.714 - 15.5625) / 92 = 3.751647 V. */
static void li_ion_curve(void **state)
{
    (void)state;
    ENSURE_NEAR(li_ion_cell_ocv_v(0.0), 3.00, 1e-12);
    ENSURE_NEAR(li_ion_cell_ocv_v(50.0), 3.73, 1e-12);
    ENSURE_NEAR(li_ion_cell_ocv_v(55.0), 3.765, 1e-12);
    ENSURE_NEAR(li_ion_cell_ocv_v(100.0), 4.18, 1e-12);
    ENSURE_NEAR(li_ion_cell_ocv_v(-3.0), 3.00, 0.0);
    ENSURE_NEAR(li_ion_cell_ocv_v(120.0), 4.18, 0.0);
    for (double soc = 1.0; soc <= 100.0; soc += 1.0)
        assert_true(li_ion_cell_ocv_v(soc) > li_ion_cell_ocv_v(soc - 1.0));
    ENSURE_NEAR(li_ion_window_mean_v(0.0, 100.0), 3.732, 1e-12);
    ENSURE_NEAR(li_ion_window_mean_v(5.0, 97.0), 3.751647, 1e-6);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(current_from_power),
        cmocka_unit_test(rc_pair),
        cmocka_unit_test(li_ion_curve),
        cmocka_unit_test(capacity),
        cmocka_unit_test(capacity_clamp),
        cmocka_unit_test(module_current),
        cmocka_unit_test(discharge_steady),
        cmocka_unit_test(discharge_history),
        cmocka_unit_test(resistance),
        cmocka_unit_test(voltage),
        cmocka_unit_test(pack_voltage),
    };

    return RUN_TESTS(tests);
}
