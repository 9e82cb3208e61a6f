/* test_schedule.c - schedules: EPA tables, SAE J227a, cruise, user files (docs/design.md §9). */
#include "ensure.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "schedule.h"
#include "sim.h"

static struct sim_schedule *make(enum sim_cycle cycle, enum sim_compat compat)
{
    struct sim_schedule_ref ref = { .cycle = cycle, .cruise_kmh = 88.0, .cruise_s = 3600.0,
                                    .cruise_ramp_kmh_s = 3.0 };
    struct sim_diags d = { .file = "t" };
    struct sim_schedule *s = NULL;

    assert_int_equal(sim_schedule_make(&ref, compat, &s, &d), SIM_OK);
    return s;
}

/* docs/design.md §9: the FUDS is 1370 one-second points, 0-1369 s, 11.99 km, top speed
 * 91.2 km/h (56.7 mph * 1.609344 = 91.2498). */
static void udds(void **state)
{
    struct sim_schedule *s = make(SIM_CYCLE_UDDS, SIM_COMPAT_DEFAULT);
    double top = 0.0;

    (void)state;
    assert_int_equal(sim_schedule_count(s), 1370);
    ENSURE_NEAR(sim_schedule_duration(s), 1369.0, 0.0);
    ENSURE_NEAR(sim_schedule_distance_km(s), 11.990, 0.0005);
    for (size_t i = 0; i < sim_schedule_count(s); i++)
        top = fmax(top, sim_schedule_point_kmh(s, i));
    ENSURE_NEAR(top, 91.2498, 1e-3);
    assert_string_equal(sim_schedule_name(s), "udds");
    sim_schedule_free(s);
}

/* In 1983 mode mph go through the listing's 1.609: 11.990239 * 1.609/1.609344. */
static void udds_1983_mile(void **state)
{
    struct sim_schedule *s = make(SIM_CYCLE_UDDS, SIM_COMPAT_1983);

    (void)state;
    ENSURE_NEAR(sim_schedule_distance_km(s), 11.990239 * 1.609 / 1.609344, 1e-5);
    sim_schedule_free(s);
}

/* The other EPA schedules: HWFET 765 s and 16.51 km, US06 600 s and 12.89 km. */
static void hwfet_us06(void **state)
{
    struct sim_schedule *h = make(SIM_CYCLE_HWFET, SIM_COMPAT_DEFAULT);
    struct sim_schedule *u = make(SIM_CYCLE_US06, SIM_COMPAT_DEFAULT);

    (void)state;
    ENSURE_NEAR(sim_schedule_duration(h), 765.0, 0.0);
    ENSURE_NEAR(sim_schedule_distance_km(h), 16.507, 0.001);
    ENSURE_NEAR(sim_schedule_duration(u), 600.0, 0.0);
    ENSURE_NEAR(sim_schedule_distance_km(u), 12.888, 0.001);
    sim_schedule_free(h);
    sim_schedule_free(u);
}

/* docs/design.md §17.7: WLTC class 3b is 1800 s and 23.27 km with a top speed
 * of 131.3 km/h; its phases 589, 432, 454 and 322 s, each from its own zero
 * and named by its word; their distances (3.095, 4.756, 7.162 and 8.254 km)
 * add up to the whole's within the seconds the joins share. */
static void wltc(void **state)
{
    static const enum sim_cycle phase[] = { SIM_CYCLE_WLTC_LOW, SIM_CYCLE_WLTC_MEDIUM,
                                            SIM_CYCLE_WLTC_HIGH, SIM_CYCLE_WLTC_EXTRA_HIGH };
    static const double secs[] = { 589.0, 432.0, 454.0, 322.0 };
    struct sim_schedule *w = make(SIM_CYCLE_WLTC, SIM_COMPAT_DEFAULT);
    double top = 0.0, km = 0.0;

    (void)state;
    ENSURE_NEAR(sim_schedule_duration(w), 1800.0, 0.0);
    ENSURE_NEAR(sim_schedule_distance_km(w), 23.266, 0.001);
    for (size_t i = 0; i < sim_schedule_count(w); i++)
        top = fmax(top, sim_schedule_point_kmh(w, i));
    ENSURE_NEAR(top, 131.3, 1e-9);
    assert_string_equal(sim_schedule_name(w), "wltc");
    for (int k = 0; k < 4; k++) {
        struct sim_schedule *p = make(phase[k], SIM_COMPAT_DEFAULT);

        ENSURE_NEAR(sim_schedule_duration(p), secs[k], 0.0);
        ENSURE_NEAR(sim_schedule_speed_kmh(p, 0.0), 0.0, 0.0);
        assert_string_equal(sim_schedule_name(p), sim_cycle_name(phase[k]));
        km += sim_schedule_distance_km(p);
        sim_schedule_free(p);
    }
    ENSURE_NEAR(km, sim_schedule_distance_km(w), 0.01);
    sim_schedule_free(w);
}

/* SAE J227a: B is 19 s to 32 km/h, 19 s cruise, 4 s coast, 5 s brake, 25 s idle
 * (72 s); C 80 s; D 122 s.  D's acceleration ends at 28 s, its cruise at 78 s;
 * the coast and brake segments are marked. */
static void j227a(void **state)
{
    struct sim_schedule *b = make(SIM_CYCLE_J227A_B, SIM_COMPAT_DEFAULT);
    struct sim_schedule *c = make(SIM_CYCLE_J227A_C, SIM_COMPAT_DEFAULT);
    struct sim_schedule *d = make(SIM_CYCLE_J227A_D, SIM_COMPAT_DEFAULT);
    size_t hint = 1;

    (void)state;
    ENSURE_NEAR(sim_schedule_duration(b), 72.0, 0.0);
    ENSURE_NEAR(sim_schedule_duration(c), 80.0, 0.0);
    ENSURE_NEAR(sim_schedule_duration(d), 122.0, 0.0);
    ENSURE_NEAR(sim_schedule_speed_kmh(d, 14.0), 36.0, 1e-12);   /* halfway up */
    ENSURE_NEAR(sim_schedule_speed_kmh(d, 50.0), 72.0, 1e-12);
    assert_int_equal(d->phase[sched_segment(d, 83.0, &hint)], SCHED_COAST);
    assert_int_equal(d->phase[sched_segment(d, 93.0, &hint)], SCHED_BRAKE);
    assert_int_equal(d->phase[sched_segment(d, 100.0, &hint)], SCHED_FOLLOW);
    ENSURE_NEAR(sim_schedule_speed_kmh(d, 110.0), 0.0, 0.0);
    sim_schedule_free(b);
    sim_schedule_free(c);
    sim_schedule_free(d);
}

/* A cruise climbs from rest at 3 km/h per s (88 km/h at 29.33 s) and holds;
 * its later passes hold the speed throughout. */
static void cruise(void **state)
{
    struct sim_schedule *s = make(SIM_CYCLE_CRUISE, SIM_COMPAT_DEFAULT);

    (void)state;
    ENSURE_NEAR(sim_schedule_speed_kmh(s, 0.0), 0.0, 0.0);
    ENSURE_NEAR(sim_schedule_speed_kmh(s, 10.0), 30.0, 1e-9);
    ENSURE_NEAR(sim_schedule_speed_kmh(s, 100.0), 88.0, 1e-9);
    ENSURE_NEAR(sim_schedule_speed_kmh(s, 3600.0 + 10.0), 88.0, 1e-9);
    ENSURE_NEAR(sim_schedule_speed_kmh(s, 7200.0 + 1.0), 88.0, 1e-9);
    assert_string_equal(sim_schedule_name(s), "cruise:88");
    sim_schedule_free(s);
}

/* A schedule repeats pass after pass: the FUDS at 1369 + 300 s is at 300 s. */
static void repeats(void **state)
{
    struct sim_schedule *s = make(SIM_CYCLE_UDDS, SIM_COMPAT_DEFAULT);

    (void)state;
    ENSURE_NEAR(sim_schedule_speed_kmh(s, 1369.0 + 300.0), sim_schedule_speed_kmh(s, 300.0), 0.0);
    ENSURE_NEAR(sim_schedule_speed_kmh(s, 2 * 1369.0), sim_schedule_speed_kmh(s, 1369.0), 0.0);
    /* Between points the speed is linear: 20.5 s is halfway 20 s to 21 s. */
    ENSURE_NEAR(sim_schedule_speed_kmh(s, 20.5),
                0.5 * (sim_schedule_speed_kmh(s, 20.0) + sim_schedule_speed_kmh(s, 21.0)), 1e-12);
    sim_schedule_free(s);
}

static enum sim_status parse(const char *text, enum sim_speed_unit unit, struct sim_schedule **s,
                             struct sim_diags *d)
{
    snprintf(d->file, sizeof d->file, "f.csv");
    return sim_schedule_parse(text, strlen(text), unit, SIM_COMPAT_DEFAULT, s, d);
}

/* User files: the header states the unit, or the deck does; 10 mph is
 * 16.09344 km/h. */
static void user_files(void **state)
{
    struct sim_schedule *s;
    struct sim_diags d;

    (void)state;
    assert_int_equal(parse("time_s,speed_kmh\n0,0\n10,36\n", SIM_UNIT_UNSTATED, &s, &d), SIM_OK);
    ENSURE_NEAR(sim_schedule_speed_kmh(s, 5.0), 18.0, 1e-12);
    sim_schedule_free(s);
    assert_int_equal(parse("# comment\n0 0\n10 10\n", SIM_UNIT_MPH, &s, &d), SIM_OK);
    ENSURE_NEAR(sim_schedule_speed_kmh(s, 10.0), 16.09344, 1e-12);
    sim_schedule_free(s);
}

/* Bad files name their line. */
static void bad_files(void **state)
{
    static const struct {
        const char *text;
        enum sim_speed_unit unit;
        const char *message;
    } cases[] = {
        { "0,0\n10,5\n", SIM_UNIT_UNSTATED,
          "f.csv:1: speed unit not stated: give a header such as 'seconds,mph' or "
          "'time_s,speed_kmh', or [schedule] speed_unit in the deck" },
        { "seconds,mph\n0,0\n10,5\n", SIM_UNIT_KMH,
          "f.csv:1: the header says mph but the deck's speed_unit says km/h" },
        { "s,kmh\n1,0\n2,5\n", SIM_UNIT_UNSTATED,
          "f.csv:2: the first time is 1 s; a schedule starts at 0 s" },
        { "s,kmh\n0,0\n5,5\n5,6\n", SIM_UNIT_UNSTATED,
          "f.csv:4: time 5 s does not increase (after 5 s)" },
        { "s,kmh\n0,0\n5,-1\n", SIM_UNIT_UNSTATED, "f.csv:3: speed -1 is negative" },
        { "s,kmh\n0,0\n5,fast\n", SIM_UNIT_UNSTATED,
          "f.csv:3: expected two numbers, time (s) and speed, got '5 fast'" },
        { "s,kmh\n0,0\n5,1,2\n", SIM_UNIT_UNSTATED,
          "f.csv:3: expected two columns, time (s) and speed; got more" },
        { "s,kmh\n0,0\n", SIM_UNIT_UNSTATED,
          "f.csv:2: a schedule needs at least two points, has 1" },
        { "s,kmh\n0,0\n5\n", SIM_UNIT_UNSTATED, "f.csv:3: expected a speed after the time 5" },
        /* Past the longest schedule, costs per km would be noise (4e302 $/km). */
        { "s,kmh\n0,0\n1e308,5\n", SIM_UNIT_UNSTATED,
          "f.csv:3: time 1e+308 s is past the longest schedule, 1e+06 s" },
        { "s,kmh\n0,0\n1000000.5,5\n", SIM_UNIT_UNSTATED,
          "f.csv:3: time 1e+06 s is past the longest schedule, 1e+06 s" },
    };

    (void)state;
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        struct sim_schedule *s = NULL;
        struct sim_diags d;
        char msg[600];

        assert_int_equal(parse(cases[i].text, cases[i].unit, &s, &d), SIM_EDECK);
        assert_null(s);
        sim_diag_format(&d, 0, msg, sizeof msg);
        assert_string_equal(msg, cases[i].message);
    }
}

/* n points at a quarter second each ("s,kmh" header), in a buffer of ours. */
static char *many_points(size_t n, size_t *len)
{
    char *text = malloc(n * 24 + 16), *p = text;

    assert_non_null(text);
    p += sprintf(p, "s,kmh\n");
    for (size_t i = 0; i < n; i++)
        p += sprintf(p, "%.2f %d\n", 0.25 * (double)i, (int)(i % 50));
    *len = (size_t)(p - text);
    return text;
}

/* The limit is the stated one, whatever the arrays' growth: 2,000,000
 * points read (not 1,048,576), one more is refused on its line. */
static void point_limit(void **state)
{
    struct sim_schedule *s = NULL;
    struct sim_diags d = { .file = "big.csv" };
    size_t len;
    char *text = many_points(SIM_SCHEDULE_MAX_POINTS + 1, &len);
    char msg[600];
    const char *last = text + len - 1;

    (void)state;
    while (last > text && last[-1] != '\n')
        last--;
    /* All but the last line: exactly the most a schedule holds. */
    assert_int_equal(sim_schedule_parse(text, (size_t)(last - text), SIM_UNIT_UNSTATED,
                                        SIM_COMPAT_DEFAULT, &s, &d),
                     SIM_OK);
    assert_int_equal(sim_schedule_count(s), SIM_SCHEDULE_MAX_POINTS);
    sim_schedule_free(s);
    s = NULL;
    assert_int_equal(sim_schedule_parse(text, len, SIM_UNIT_UNSTATED, SIM_COMPAT_DEFAULT, &s, &d),
                     SIM_EDECK);
    assert_null(s);
    sim_diag_format(&d, 0, msg, sizeof msg);
    assert_string_equal(msg, "big.csv:2000002: more than 2000000 points");
    free(text);
}

/* Points given directly (a recording's) are held to the same limits. */
static void points_limits(void **state)
{
    double t[3] = { 0.0, 10.0, 2e6 }, v[3] = { 0.0, 10.0, 0.0 };
    struct sim_schedule *s = NULL;

    (void)state;
    assert_int_equal(sim_schedule_from_points(t, v, 3, "r", &s), SIM_EDECK);
    t[2] = 20.0;
    v[1] = 1e9;
    assert_int_equal(sim_schedule_from_points(t, v, 3, "r", &s), SIM_EDECK);
    v[1] = 10.0;
    assert_int_equal(sim_schedule_from_points(t, v, 3, "r", &s), SIM_OK);
    sim_schedule_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(udds),
        cmocka_unit_test(udds_1983_mile),
        cmocka_unit_test(hwfet_us06),
        cmocka_unit_test(wltc),
        cmocka_unit_test(j227a),
        cmocka_unit_test(cruise),
        cmocka_unit_test(repeats),
        cmocka_unit_test(user_files),
        cmocka_unit_test(bad_files),
        cmocka_unit_test(point_limit),
        cmocka_unit_test(points_limits),
    };

    gsl_set_error_handler_off();
    return RUN_TESTS(tests);
}
