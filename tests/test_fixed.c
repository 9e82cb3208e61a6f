/* test_fixed.c - the report's fixed-point text is printf's, character for
 * character: at the halves printf rounds to even, at negative values that
 * round to zero, at every width and number of decimals the report uses, and
 * over a few million values of the kinds a run prints. */
#include "ensure.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fixed.h"

static void same_as_printf(double v, int w, int d)
{
    char ours[400], theirs[400];
    int n = fixed_put(ours, sizeof ours, v, w, d);

    snprintf(theirs, sizeof theirs, "%*.*f", w, d, v);
    if (strcmp(ours, theirs) != 0 || n != (int)strlen(theirs))
        fail_msg("%.17g as %%%d.%df: \"%s\", printf \"%s\"", v, w, d, ours, theirs);
}

/* Exact halves (0.125 at 2 decimals is a tie printf rounds to even), values
 * a hair either side of a half, -0.0 and negatives that round to zero, and
 * what the fast way leaves to printf: infinities, NaN, the very large. */
static void edges(void **state)
{
    static const double v[] = {
        0.0,    -0.0,   0.5,    1.5,    2.5,     -0.5,   -2.5,      0.125, 0.375,
        -0.04,  -0.004, 0.05,   0.15,   0.25,    0.35,   999999.5,  1e14,  -1e14,
        1e17,   1e300,  0.0049999999999999, 0.0050000000000001, 9.9999999, 1234.5678,
        HUGE_VAL, -HUGE_VAL, (double)NAN,
    };

    (void)state;
    for (int d = 0; d <= 9; d++)
        for (int w = 0; w <= 12; w++)
            for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
                same_as_printf(v[i], w, d);
}

/* Random values over fifteen decades, a third of them on a thousandth and a
 * fifth on an eighth (where the ties are), at 0 to 4 decimals. */
static void random_values(void **state)
{
    unsigned long x = 88172645463325252UL;

    (void)state;
    for (long k = 0; k < 3000000; k++) {
        double u, v;

        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        u = (double)(x >> 11) / 9007199254740992.0;
        v = (u - 0.5) * pow(10.0, (double)(k % 15) - 4.0);
        if (k % 3 == 0)
            v = round(v * 1000.0) / 1000.0;
        if (k % 5 == 0)
            v = round(v * 8.0) / 8.0;
        same_as_printf(v, (int)(x % 11), (int)(k % 5));
    }
}

/* A buffer too small is filled and cut as snprintf cuts. */
static void cut(void **state)
{
    char p[6];

    (void)state;
    assert_int_equal(fixed_put(p, sizeof p, 1234.5678, 8, 2), 5);
    assert_string_equal(p, " 1234");
    assert_int_equal(fixed_put(p, sizeof p, 1e300, 0, 0), 5);
    assert_string_equal(p, "10000");
    assert_int_equal(fixed_put(p, 1, 7.0, 3, 0), 0);
    assert_string_equal(p, "");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(edges),
        cmocka_unit_test(random_values),
        cmocka_unit_test(cut),
    };

    return cmocka_run_group_tests(tests, NULL, NULL);
}
