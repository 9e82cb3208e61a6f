/* test_interp.c - the efficiency maps as tables (the listing's PTREFF and TRASEFF, through GSL). */
#include "ensure.h"

#include <gsl/gsl_errno.h>

#include "interp.h"

/* A 3 x 3 map: rows at 1000, 2000, 4000 rpm, columns at 10, 20, 30 %;
 * z = row/100 + col, so bilinear interpolation is exact on it. */
static struct interp_table *plane(void)
{
    static const double rows[3] = { 1000.0, 2000.0, 4000.0 }, cols[3] = { 10.0, 20.0, 30.0 };
    double z[9];

    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            z[i * 3 + j] = rows[i] / 100.0 + cols[j];
    return interp_table_new(3, rows, 3, cols, z);
}

/* Inside: (3000 rpm, 25 %) = 30 + 25 = 55; at a node, exact. */
static void inside(void **state)
{
    struct interp_table *t = plane();

    (void)state;
    assert_non_null(t);
    ENSURE_NEAR(interp_table_eval(t, 3000.0, 25.0, INTERP_CLAMP), 55.0, 1e-12);
    ENSURE_NEAR(interp_table_eval(t, 2000.0, 20.0, INTERP_CLAMP), 40.0, 1e-12);
    ENSURE_NEAR(interp_table_eval(t, 4000.0, 30.0, INTERP_LISTING), 70.0, 1e-12);
    interp_table_free(t);
}

/* Outside, clamped: (500, 5) is the (1000, 10) corner, 20; (8000, 50) the
 * (4000, 30) corner, 70.  The listing holds below (500 rpm, 5 % -> 20) and
 * extrapolates above: (8000, 50) = 80 + 50 = 130. */
static void edges(void **state)
{
    struct interp_table *t = plane();

    (void)state;
    ENSURE_NEAR(interp_table_eval(t, 500.0, 5.0, INTERP_CLAMP), 20.0, 1e-12);
    ENSURE_NEAR(interp_table_eval(t, 8000.0, 50.0, INTERP_CLAMP), 70.0, 1e-12);
    ENSURE_NEAR(interp_table_eval(t, 500.0, 5.0, INTERP_LISTING), 20.0, 1e-12);
    ENSURE_NEAR(interp_table_eval(t, 8000.0, 50.0, INTERP_LISTING), 130.0, 1e-12);
    /* Mixed: below in rows, above in columns. */
    ENSURE_NEAR(interp_table_eval(t, 500.0, 40.0, INTERP_LISTING), 50.0, 1e-12);
    interp_table_free(t);
}

/* One row: linear in the columns only, at any row coordinate. */
static void single_row(void **state)
{
    static const double rows[1] = { 3000.0 }, cols[3] = { 10.0, 20.0, 30.0 };
    static const double z[3] = { 80.0, 84.0, 86.0 };
    struct interp_table *t = interp_table_new(1, rows, 3, cols, z);

    (void)state;
    assert_non_null(t);
    ENSURE_NEAR(interp_table_eval(t, 100.0, 15.0, INTERP_CLAMP), 82.0, 1e-12);
    ENSURE_NEAR(interp_table_eval(t, 9000.0, 25.0, INTERP_CLAMP), 85.0, 1e-12);
    ENSURE_NEAR(interp_table_eval(t, 9000.0, 25.0, INTERP_LISTING), 85.0, 1e-12);
    ENSURE_NEAR(interp_table_eval(t, 9000.0, 40.0, INTERP_LISTING), 88.0, 1e-12);
    interp_table_free(t);
}

/* Axes that do not increase, or too few columns, make no table. */
static void bad_axes(void **state)
{
    static const double rows[2] = { 2000.0, 1000.0 }, ok_rows[2] = { 1000.0, 2000.0 };
    static const double cols[2] = { 10.0, 20.0 }, z[4] = { 1, 2, 3, 4 };

    (void)state;
    assert_null(interp_table_new(2, rows, 2, cols, z));
    assert_null(interp_table_new(2, ok_rows, 1, cols, z));
    assert_null(interp_table_new(0, ok_rows, 2, cols, z));
}

/* A NaN in gives NaN out, never a clamped number. */
static void nan_in(void **state)
{
    struct interp_table *t = plane();

    (void)state;
    assert_true(isnan(interp_table_eval(t, (double)NAN, 20.0, INTERP_CLAMP)));
    assert_true(isnan(interp_table_eval(t, 2000.0, (double)NAN, INTERP_LISTING)));
    interp_table_free(t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(inside),
        cmocka_unit_test(edges),
        cmocka_unit_test(single_row),
        cmocka_unit_test(bad_axes),
        cmocka_unit_test(nan_in),
    };

    gsl_set_error_handler_off();
    return RUN_TESTS(tests);
}
