/* test_solve.c - Brent's method (solve.c): roots to the tolerance asked, the
 * residual test, the ends, and every status a caller must handle. */
#include <float.h>

#include "ensure.h"

#include "solve.h"

/* f(x) = x^2 - a, its evaluations counted: params points at this. */
struct square {
    double a;
    int calls;
};

static double square_minus(double x, void *params)
{
    struct square *s = params;

    s->calls++;
    return x * x - s->a;
}

/* sqrt(2) = 1.41421356237309505 from [0, 2] (f = -2 and 2).  Bisection would
 * need log2(2 / 1e-12) = 41 halvings; Brent's interpolation a handful. */
static void finds_a_root_to_xtol(void **state)
{
    struct square s = { 2.0, 0 };
    const struct solve_tol tol = { 1e-12, 0.0, NULL };
    double root = 0.0;

    (void)state;
    assert_int_equal(solve_bracketed(square_minus, &s, 0.0, -2.0, 2.0, 2.0, &tol, &root),
                     GSL_SUCCESS);
    ENSURE_NEAR(root, 1.41421356237309505, 1e-12);
    assert_true(s.calls > 0 && s.calls <= 12);
}

/* The bracket may be given either way round, and the root is the same. */
static void either_orientation(void **state)
{
    struct square s = { 9.0, 0 };
    const struct solve_tol tol = { 1e-10, 0.0, NULL };
    double up = 0.0, down = 0.0;

    (void)state;
    assert_int_equal(solve_bracketed(square_minus, &s, 1.0, -8.0, 5.0, 16.0, &tol, &up), 0);
    assert_int_equal(solve_bracketed(square_minus, &s, 5.0, 16.0, 1.0, -8.0, &tol, &down), 0);
    ENSURE_NEAR(up, 3.0, 1e-10);
    ENSURE_NEAR(down, 3.0, 1e-10);
}

/* ftol: stop once |f| <= ftol * scale(x).  With scale = 100, ftol = 1e-4
 * accepts |x^2 - 2| <= 0.01, i.e. x within 0.01 / (2 sqrt 2) = 0.0035 of
 * the root, so the search stops sooner than the interval test would. */
static double hundred(double x, void *params)
{
    (void)x;
    (void)params;
    return 100.0;
}

static void residual_test_stops_early(void **state)
{
    struct square loose = { 2.0, 0 }, tight = { 2.0, 0 };
    const struct solve_tol by_f = { 1e-14, 1e-4, hundred }, by_x = { 1e-14, 0.0, NULL };
    double r1 = 0.0, r2 = 0.0;

    (void)state;
    assert_int_equal(solve_bracketed(square_minus, &loose, 0.0, -2.0, 2.0, 2.0, &by_f, &r1), 0);
    assert_int_equal(solve_bracketed(square_minus, &tight, 0.0, -2.0, 2.0, 2.0, &by_x, &r2), 0);
    assert_true(fabs(r1 * r1 - 2.0) <= 1e-4 * 100.0);
    ENSURE_NEAR(r2, 1.41421356237309505, 1e-13);
    assert_true(loose.calls < tight.calls);
}

/* An end whose value is zero is the root, and f is not called at all. */
static void an_end_at_zero_is_the_root(void **state)
{
    struct square s = { 4.0, 0 };
    const struct solve_tol tol = { 1e-12, 0.0, NULL };
    double root = -1.0;

    (void)state;
    assert_int_equal(solve_bracketed(square_minus, &s, 2.0, 0.0, 5.0, 21.0, &tol, &root), 0);
    assert_true(root == 2.0);
    root = -1.0;
    assert_int_equal(solve_bracketed(square_minus, &s, 0.0, -4.0, 2.0, 0.0, &tol, &root), 0);
    assert_true(root == 2.0);
    assert_int_equal(s.calls, 0);
}

/* No sign change (x^2 - 2 is positive at both 2 and 3), or an end's value
 * not finite: refused before any search. */
static void bad_brackets_refused(void **state)
{
    struct square s = { 2.0, 0 };
    const struct solve_tol tol = { 1e-12, 0.0, NULL };
    double root = 7.0;

    (void)state;
    assert_int_equal(solve_bracketed(square_minus, &s, 2.0, 2.0, 3.0, 7.0, &tol, &root),
                     GSL_EINVAL);
    assert_int_equal(solve_bracketed(square_minus, &s, 0.0, (double)NAN, 2.0, 2.0, &tol, &root),
                     GSL_EBADFUNC);
    assert_int_equal(solve_bracketed(square_minus, &s, 0.0, -2.0, 2.0, HUGE_VAL, &tol, &root),
                     GSL_EBADFUNC);
    assert_int_equal(s.calls, 0);
    assert_true(root == 7.0);
}

/* f turning non-finite inside the bracket (a model past its range) stops
 * the search with GSL_EBADFUNC rather than a root. */
static double nan_inside(double x, void *params)
{
    (void)params;
    return x > 0.5 && x < 1.5 ? (double)NAN : x - 1.0;
}

static void non_finite_inside_refused(void **state)
{
    const struct solve_tol tol = { 1e-12, 0.0, NULL };
    double root = 7.0;

    (void)state;
    assert_int_equal(solve_bracketed(nan_inside, NULL, 0.0, -1.0, 2.0, 1.0, &tol, &root),
                     GSL_EBADFUNC);
    assert_true(root == 7.0);
}

/* A step: f = -1 below *params, 1 from it. */
static double step_at(double x, void *params)
{
    return x < *(const double *)params ? -1.0 : 1.0;
}

/* A step at 0 with no tolerance but the rounding's: the bracket shrinks
 * towards 0, where 2 eps |b| shrinks with it, so no interval is ever small
 * enough and the search gives up at its limit. */
static void gives_up_at_the_iteration_limit(void **state)
{
    const struct solve_tol tol = { 0.0, 0.0, NULL };
    double at = 0.0, root = 7.0;

    (void)state;
    assert_int_equal(solve_bracketed(step_at, &at, -1.0, -1.0, 3.0, 1.0, &tol, &root),
                     GSL_EMAXITER);
    assert_true(root == 7.0);
}

/* A step elsewhere, with an xtol: the root is the step, to that tolerance. */
static void finds_a_step_to_xtol(void **state)
{
    const struct solve_tol tol = { 1e-9, 0.0, NULL };
    double at = 1.0, root = 0.0;

    (void)state;
    assert_int_equal(solve_bracketed(step_at, &at, 0.0, -1.0, 3.0, 1.0, &tol, &root), 0);
    ENSURE_NEAR(root, 1.0, 1e-9);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(finds_a_root_to_xtol),
        cmocka_unit_test(either_orientation),
        cmocka_unit_test(residual_test_stops_early),
        cmocka_unit_test(an_end_at_zero_is_the_root),
        cmocka_unit_test(bad_brackets_refused),
        cmocka_unit_test(non_finite_inside_refused),
        cmocka_unit_test(gives_up_at_the_iteration_limit),
        cmocka_unit_test(finds_a_step_to_xtol),
    };

    return RUN_TESTS(tests);
}
