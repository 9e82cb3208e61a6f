/* test_hybrid.c - the parallel hybrid engine (report Eq 59). */
#include "ensure.h"

#include "hybrid.h"

/* Eq 59 for the reference engine (HR 1.950, 96.5 % coupling) at 3621.8 rpm of
 * motor (90 km/h in third): n_H = 7062.51 rpm; (8.7e-4 * 7062.51 + 0.99) *
 * 0.965 = (6.144384 + 0.99) * 0.965 = 6.88468 kW, under the engine's 7.5 kW. */
static void max_power(void **state)
{
    (void)state;
    ENSURE_NEAR(hybrid_engine_rpm(3621.8, 1.95), 7062.51, 1e-9);
    ENSURE_NEAR(hybrid_max_power_w(3621.8, 1.95, 96.5), 6884.6803, 1e-3);
    /* The engine's 7.5 kW: 8.7e-4 n + 0.99 = 7.5 at n = 7482.8 rpm, full coupling. */
    ENSURE_NEAR(hybrid_max_power_w(7482.7586 / 1.95, 1.95, 100.0), 7500.0, 1e-2);
    /* Power rises with speed. */
    assert_true(hybrid_max_power_w(3000.0, 1.95, 96.5) < hybrid_max_power_w(3500.0, 1.95, 96.5));
}

/* 0.56 litre/kWh: 2 kWh of engine work burns 1.12 litres. */
static void fuel(void **state)
{
    (void)state;
    ENSURE_NEAR(hybrid_fuel_l(2.0, 0.56), 1.12, 1e-12);
    ENSURE_NEAR(hybrid_fuel_l(0.0, 0.56), 0.0, 0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(max_power),
        cmocka_unit_test(fuel),
    };

    return RUN_TESTS(tests);
}
