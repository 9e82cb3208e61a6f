/* test_quality.c - drive quality (docs/design.md §14): the band and SAE J2951 on short traces. */
#include "ensure.h"

#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "sim.h"

#define N 21

static double times[N];

static void fill_times(void)
{
    for (int i = 0; i < N; i++)
        times[i] = (double)i;
}

/* A road load of a constant 100 N makes every energy hand-computable. */
static double flat_100n(const void *ctx, double v_ms)
{
    (void)ctx;
    (void)v_ms;
    return 100.0;
}

/* The same trace driven: every rating 0. */
static void identical(void **state)
{
    double v[N];
    struct sim_quality q;

    (void)state;
    fill_times();
    for (int i = 0; i < N; i++)
        v[i] = i < 10 ? 3.6 * i : 36.0;
    assert_int_equal(sim_j2951(times, v, v, N, 1000.0, flat_100n, NULL, &q), SIM_OK);
    ENSURE_NEAR(q.er, 0.0, 1e-12);
    ENSURE_NEAR(q.dr, 0.0, 1e-12);
    ENSURE_NEAR(q.eer, 0.0, 1e-12);
    ENSURE_NEAR(q.ascr, 0.0, 1e-12);
    ENSURE_NEAR(q.iwr, 0.0, 1e-12);
    ENSURE_NEAR(q.rmsse_kmh, 0.0, 1e-12);
}

/* 11 m/s driven against a steady 10 m/s target for 20 s: at 10 Hz both are
 * 201 samples, no acceleration, so CE = sum 100 N * 0.1 s * V: CE_d / CE_t =
 * 1.1, ER = DR = 10 %, EER = (1 - 1.1/1.1) 100 = 0; RMSSE = 1 m/s = 3.6 km/h. */
static void faster_steady(void **state)
{
    double vt[N], vd[N];
    struct sim_quality q;

    (void)state;
    fill_times();
    for (int i = 0; i < N; i++) {
        vt[i] = 36.0;
        vd[i] = 39.6;
    }
    assert_int_equal(sim_j2951(times, vd, vt, N, 1000.0, flat_100n, NULL, &q), SIM_OK);
    ENSURE_NEAR(q.er, 10.0, 1e-9);
    ENSURE_NEAR(q.dr, 10.0, 1e-9);
    ENSURE_NEAR(q.eer, 0.0, 1e-9);
    ENSURE_NEAR(q.rmsse_kmh, 3.6, 1e-9);
}

/* A target climbing at 1 m/s^2 to 10 m/s by 10 s, then steady to 20 s; the
 * car climbs at 2 m/s^2 and is there by 5 s.  Distance: target 50 + 100 =
 * 150 m, driven 25 + 150 = 175 m, DR = 16.67 %.  Both change speed by 10
 * m/s monotonically, so ASC = 0.1 sum |a| telescopes to 10 m/s for each:
 * ASCR = 0.  The inertial work sum F_I d = Me sum v dv = 1015 * 10^2 / 2 =
 * 50750 J for each: IWR = 0.  (The smoothing of the first samples moves
 * these a little: the quicker climb is rounded off more.) */
static void quicker_climb(void **state)
{
    double vt[N], vd[N];
    struct sim_quality q;

    (void)state;
    fill_times();
    for (int i = 0; i < N; i++) {
        vt[i] = 3.6 * fmin((double)i, 10.0);
        vd[i] = 3.6 * fmin(2.0 * i, 10.0);
    }
    assert_int_equal(sim_j2951(times, vd, vt, N, 1000.0, flat_100n, NULL, &q), SIM_OK);
    ENSURE_NEAR(q.dr, 100.0 / 6.0, 0.3);
    ENSURE_NEAR(q.ascr, 0.0, 2.5);   /* the smoothing at the start takes under 2 % */
    ENSURE_NEAR(q.iwr, 0.0, 0.5);
    /* More distance and the same inertia: more energy, ER between 0 and DR. */
    assert_true(q.er > 0.0 && q.er < q.dr);
    assert_true(q.eer < 0.0);
}

/* Speeds at or below 0.03 m/s count as rest: a crawl of 0.02 m/s is no
 * distance at all. */
static void creep_is_rest(void **state)
{
    double vt[N], vd[N];
    struct sim_quality q;

    (void)state;
    fill_times();
    for (int i = 0; i < N; i++) {
        vt[i] = 36.0;
        vd[i] = i < 10 ? 0.02 * 3.6 : 36.0;
    }
    assert_int_equal(sim_j2951(times, vd, vt, N, 1000.0, flat_100n, NULL, &q), SIM_OK);
    assert_true(q.dr < -40.0);
}

/* The band (docs/design.md §14): 3.2 km/h about the target's extremes within 1 s. */
static void band(void **state)
{
    double vt[N], lo, hi;

    (void)state;
    fill_times();
    for (int i = 0; i < N; i++)
        vt[i] = i < 10 ? 50.0 : 60.0;
    sim_tolerance_band(times, vt, N, 5, &lo, &hi);
    ENSURE_NEAR(lo, 46.8, 1e-12);
    ENSURE_NEAR(hi, 53.2, 1e-12);
    /* At 9 s the 60 km/h of 10 s is within a second: the band widens. */
    sim_tolerance_band(times, vt, N, 9, &lo, &hi);
    ENSURE_NEAR(hi, 63.2, 1e-12);
    ENSURE_NEAR(lo, 46.8, 1e-12);
    sim_tolerance_band(times, vt, N, 10, &lo, &hi);
    ENSURE_NEAR(lo, 46.8, 1e-12);
}

/* Excursions: 1 s over is tolerated; 3 s over is one violation of 3 s;
 * 5 s slow is one of 5 s, unless at full power. */
static void excursions(void **state)
{
    double vt[N], vd[N];
    unsigned char full[N];
    int n;
    double sec;

    (void)state;
    fill_times();
    for (int i = 0; i < N; i++) {
        vt[i] = 50.0;
        vd[i] = 50.0;
        full[i] = 0;
    }
    vd[4] = 54.0;
    sim_tolerance(times, vd, vt, full, N, &n, &sec, NULL, NULL);
    assert_int_equal(n, 0);
    vd[5] = vd[6] = 54.0;
    sim_tolerance(times, vd, vt, full, N, &n, &sec, NULL, NULL);
    assert_int_equal(n, 1);
    ENSURE_NEAR(sec, 3.0, 1e-12);
    for (int i = 4; i < 7; i++)
        vd[i] = 50.0;
    for (int i = 12; i < 17; i++) {
        vd[i] = 40.0;
        full[i] = 1;
    }
    vd[14] = 35.0;
    {
        double excused, behind;

        sim_tolerance(times, vd, vt, full, N, &n, &sec, &excused, &behind);
        assert_int_equal(n, 0);
        ENSURE_NEAR(excused, 5.0, 1e-12);   /* five samples slow at full power, excused */
        ENSURE_NEAR(behind, 46.8 - 35.0, 1e-12);   /* the most below the band then */
    }
    vd[14] = 40.0;
    memset(full, 0, sizeof full);
    sim_tolerance(times, vd, vt, full, N, &n, &sec, NULL, NULL);
    assert_int_equal(n, 1);
    ENSURE_NEAR(sec, 5.0, 1e-12);
    /* An excursion running to the end of the trace counts too. */
    vd[18] = vd[19] = vd[20] = 70.0;
    sim_tolerance(times, vd, vt, full, N, &n, &sec, NULL, NULL);
    assert_int_equal(n, 2);
    ENSURE_NEAR(sec, 8.0, 1e-12);
}

/* The band found sample by sample, as docs/design.md §14 words it: the reference the
 * trace-wide scan must agree with exactly. */
static void tolerance_by_hand(const double *t, const double *vd, const double *vt,
                              const unsigned char *full, size_t n, int *count, double *sec,
                              double *excused, double *behind)
{
    double run = 0.0;

    *count = 0;
    *sec = 0.0;
    *excused = 0.0;
    *behind = 0.0;
    for (size_t i = 0; i <= n; i++) {
        bool out = false;

        if (i < n) {
            double lo, hi;
            bool slow_full;

            sim_tolerance_band(t, vt, n, i, &lo, &hi);
            slow_full = vd[i] < lo && full[i];
            out = vd[i] > hi || (vd[i] < lo && !slow_full);
            if (slow_full && i > 0)
                *excused += t[i] - t[i - 1];
            if (slow_full && lo - vd[i] > *behind)
                *behind = lo - vd[i];
        }
        if (out) {
            run += i > 0 ? t[i] - t[i - 1] : 0.0;
            continue;
        }
        if (run >= 2.0 - 1e-9) {
            (*count)++;
            *sec += run;
        }
        run = 0.0;
    }
}

/* Random traces at steps from 1 ms to 2 s (some times repeated, as a last
 * increment cut to nothing leaves them): the scan over the whole trace,
 * whose cost grows with the samples alone, counts exactly what the
 * sample-by-sample band does.  Seeded, so a failure reproduces. */
static void band_scan_agrees(void **state)
{
    enum { MAX = 6000 };
    static double t[MAX], vd[MAX], vt[MAX];
    static unsigned char full[MAX];
    unsigned int seed = 20261215;

    (void)state;
    for (int trial = 0; trial < 60; trial++) {
        double step = trial % 3 == 0 ? 0.001 : trial % 3 == 1 ? 0.125 : 2.0;
        size_t n = 50 + (size_t)(rand_r(&seed) % (MAX - 50));
        int c1, c2;
        double s1, s2, e1, e2, b1, b2;

        for (size_t i = 0; i < n; i++) {
            t[i] = i == 0 ? 0.0 : t[i - 1] + (rand_r(&seed) % 50 == 0 ? 0.0 : step);
            vt[i] = 40.0 + 30.0 * sin(t[i] / 7.0) + (rand_r(&seed) % 7);
            vd[i] = vt[i] + (double)(rand_r(&seed) % 90) / 10.0 - 4.5;
            full[i] = rand_r(&seed) % 4 == 0;
        }
        sim_tolerance(t, vd, vt, full, n, &c1, &s1, &e1, &b1);
        tolerance_by_hand(t, vd, vt, full, n, &c2, &s2, &e2, &b2);
        assert_int_equal(c1, c2);
        ENSURE_NEAR(s1, s2, 0.0);
        ENSURE_NEAR(e1, e2, 0.0);
        ENSURE_NEAR(b1, b2, 0.0);
    }
}

/* Disturbances: grade by constant, profile and hill; gusts. */
static void disturbances(void **state)
{
    struct sim_environment e;

    (void)state;
    memset(&e, 0, sizeof e);
    e.gust_period_s = 30.0;
    ENSURE_NEAR(sim_grade_pct(&e, 3.0), 0.0, 0.0);
    e.grade_pct = 1.0;
    e.grade_points = 4;
    e.grade_profile[0] = 1.0;
    e.grade_profile[1] = 0.0;
    e.grade_profile[2] = 2.0;
    e.grade_profile[3] = 4.0;
    ENSURE_NEAR(sim_grade_pct(&e, 0.5), 1.0, 1e-12);
    ENSURE_NEAR(sim_grade_pct(&e, 1.5), 3.0, 1e-12);   /* halfway up the profile: 1 + 2 */
    ENSURE_NEAR(sim_grade_pct(&e, 9.0), 5.0, 1e-12);
    e.hill_start_km = 4.0;
    e.hill_length_km = 0.5;
    e.hill_grade_pct = -6.0;
    ENSURE_NEAR(sim_grade_pct(&e, 4.2), -1.0, 1e-12);
    ENSURE_NEAR(sim_grade_pct(&e, 4.6), 5.0, 1e-12);
    e.headwind_kmh = 10.0;
    ENSURE_NEAR(sim_headwind_kmh(&e, 5.0), 10.0, 0.0);
    e.gust_kmh = 20.0;
    /* A gust peaks halfway through the first quarter of its period. */
    ENSURE_NEAR(sim_headwind_kmh(&e, 3.75), 30.0, 1e-9);
    ENSURE_NEAR(sim_headwind_kmh(&e, 30.0 + 3.75), 30.0, 1e-9);
    ENSURE_NEAR(sim_headwind_kmh(&e, 20.0), 10.0, 0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(identical),
        cmocka_unit_test(faster_steady),
        cmocka_unit_test(quicker_climb),
        cmocka_unit_test(creep_is_rest),
        cmocka_unit_test(band),
        cmocka_unit_test(excursions),
        cmocka_unit_test(band_scan_agrees),
        cmocka_unit_test(disturbances),
    };

    return RUN_TESTS(tests);
}
