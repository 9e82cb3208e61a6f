/*
 * ensure.h - what every evsim unit test includes: cmocka, and ENSURE_NEAR for
 * the hand-computed values of the report's equations.
 */
#ifndef EVSIM_ENSURE_H
#define EVSIM_ENSURE_H

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <gsl/gsl_errno.h>

/* What a test program does first, as evsim's main does: GSL's aborting
 * handler off, since the core checks every status itself. */
static inline void ensure_main(void)
{
    gsl_set_error_handler_off();
}

/* |actual - expected| <= tol, with both values printed when it fails. */
#define ENSURE_NEAR(actual, expected, tol)                                                \
    do {                                                                                  \
        double ensure_a_ = (actual), ensure_e_ = (expected), ensure_t_ = (tol);          \
        if (!(fabs(ensure_a_ - ensure_e_) <= ensure_t_))                                  \
            fail_msg("%s = %.10g, expected %.10g within %g", #actual, ensure_a_,           \
                     ensure_e_, ensure_t_);                                               \
    } while (0)

/* Relative tolerance: |actual - expected| <= rel * |expected|. */
#define ENSURE_REL(actual, expected, rel)                                                 \
    do {                                                                                  \
        double ensure_e2_ = (expected);                                                   \
        ENSURE_NEAR(actual, ensure_e2_, (rel) * fabs(ensure_e2_));                        \
    } while (0)

#define RUN_TESTS(tests) (ensure_main(), cmocka_run_group_tests_name(__FILE__, tests, NULL, NULL))

#endif
