/* test_roadload.c - road loads (report Eq 1-12) and the mass correction factor (Eq 19). */
#include "ensure.h"

#include "mass.h"
#include "roadload.h"
#include "transmission.h"

/* The reference car of docs/design.md §11: VM = 1268.5 kg, FA 1.80 m^2, C_D 0.42, 27 C. */
static const struct roadload_params reference = {
    .mass_kg = 1268.5,
    .rolling_coefficient = 0.0105,
    .area_m2 = 1.80,
    .drag_coefficient = 0.42,
    .temperature_c = 27.0,
};

#define LEVEL (&roadload_level)

/* Eq 1-3 at rest: F_R = C_R* VM g = 0.0105 * 1268.5 * 9.81 = 0.0105 * 12443.985
 * = 130.662 N. */
static void rolling_at_rest(void **state)
{
    (void)state;
    ENSURE_NEAR(roadload_rolling_n(&reference, LEVEL, 0.0), 130.6618, 1e-3);
}

/* Eq 3 at 25 m/s (90 km/h): 25^2.8 = e^(2.8 ln 25) = e^9.01285 = 8207.90;
 * 2.09e-7 * 8207.90 = 0.0017155; (0.0105 + 0.0017155) * 12443.985 = 152.009 N. */
static void rolling_at_speed(void **state)
{
    (void)state;
    ENSURE_NEAR(roadload_rolling_n(&reference, LEVEL, 25.0), 152.0089, 1e-3);
}

/* Eq 3's v^2.8 is read from a table (roadload.c): against pow() it is
 * within 2e-6 of itself above 1 m/s, 5e-6 (m/s)^2.8 below, exact at the
 * nodes and pow() itself below 1/32 m/s and from 64 m/s up; and it rises
 * with speed (here at steps of 0.73 mm/s: within an ulp of a node it may
 * not, by its last bit). */
static void speed_term_table(void **state)
{
    double last = -1.0;

    (void)state;
    for (double v = 0.0; v < 90.0; v += 0.000731) {
        double got = roadload_v_2_8(v), want = pow(v, 2.8);

        if (v > 1.0)
            ENSURE_REL(got, want, 2e-6);
        else
            ENSURE_NEAR(got, want, 5e-6);
        assert_true(got > last);
        last = got;
    }
    for (int j = 0; j < 64 * 32; j += 37)
        ENSURE_REL(roadload_v_2_8(j / 32.0), pow(j / 32.0, 2.8), 1e-12);
    assert_true(roadload_v_2_8(0.03) == pow(0.03, 2.8));
    assert_true(roadload_v_2_8(64.0) == pow(64.0, 2.8));
    assert_true(roadload_v_2_8(70.5) == pow(70.5, 2.8));
}

/* Ch. II: a 2 % grade adds sin(atan 0.02) = 0.019996 to C_R*:
 * (0.0105 + 0.019996) * 12443.985 = 379.49 N at rest. */
static void rolling_on_grade(void **state)
{
    struct roadload_way w = { sin(atan(0.02)), 0.0 };

    (void)state;
    ENSURE_NEAR(roadload_rolling_n(&reference, &w, 0.0), (0.0105 + 0.0199960) * 12443.985, 1e-2);
}

/* Eq 5 at 25 m/s: 176.4 / (273 + 27) = 0.588; 0.588 * 625 * 1.80 * 0.42 = 277.83 N. */
static void drag_at_speed(void **state)
{
    (void)state;
    ENSURE_NEAR(roadload_drag_n(&reference, LEVEL, 25.0), 277.83, 1e-6);
    ENSURE_NEAR(roadload_drag_n(&reference, LEVEL, 0.0), 0.0, 0.0);
}

/* Eq 5 with wind: 20 m/s into a 5 m/s head wind is the air speed of 25 m/s
 * in still air; a 5 m/s tail wind on a car at 2 m/s pushes it:
 * 0.588 * (-3)|-3| * 0.756 = -4.0008 N. */
static void drag_with_wind(void **state)
{
    struct roadload_way w = { 0.0, 5.0 };

    (void)state;
    ENSURE_NEAR(roadload_drag_n(&reference, &w, 20.0), 277.83, 1e-6);
    w.headwind_ms = -5.0;
    ENSURE_NEAR(roadload_drag_n(&reference, &w, 2.0), -4.000752, 1e-6);
}

/* Eq 5: colder air is denser; at 0 C, 176.4/273 = 0.64615 against 0.588. */
static void drag_with_temperature(void **state)
{
    struct roadload_params p = reference;

    (void)state;
    p.temperature_c = 0.0;
    ENSURE_NEAR(roadload_drag_n(&p, LEVEL, 25.0), 176.4 / 273.0 * 625.0 * 0.756, 1e-9);
    assert_true(roadload_drag_n(&p, LEVEL, 25.0) > roadload_drag_n(&reference, LEVEL, 25.0));
}

/* Eq 19, first gear: 4.13 * 3.80 / 0.343 = 45.7551; squared 2093.53;
 * 0.000294 * 2093.53 = 0.61550; MCF = 1.63550.  Overdrive 0.88:
 * 4.13 * 0.88 / 0.343 = 10.5959; squared 112.273; MCF = 1.02 + 0.033008 = 1.05301. */
static void mass_correction_factor(void **state)
{
    (void)state;
    ENSURE_NEAR(roadload_mcf(4.13, 3.80, 0.343), 1.6354976, 1e-6);
    ENSURE_NEAR(roadload_mcf(4.13, 0.88, 0.343), 1.0530084, 1e-6);
    /* The wheels alone (no reduction) are the 2 %. */
    ENSURE_NEAR(roadload_mcf(0.0, 1.0, 0.343), 1.02, 0.0);
}

/* Eq 6-7: 0 to 2 m/s in 1 s in first gear: 1268.5 * 1.6354976 * 2 = 4149.26 N;
 * braking gives the same force negative. */
static void acceleration_force(void **state)
{
    double mcf = roadload_mcf(4.13, 3.80, 0.343);

    (void)state;
    ENSURE_NEAR(roadload_accel_n(1268.5, mcf, 0.0, 2.0, 1.0), 4149.2575, 1e-3);
    ENSURE_NEAR(roadload_accel_n(1268.5, mcf, 2.0, 0.0, 1.0), -4149.2575, 1e-3);
    ENSURE_NEAR(roadload_accel_n(1268.5, mcf, 5.0, 5.0, 1.0), 0.0, 0.0);
}

/* Eq 8-12, 10 -> 12 m/s in 1 s in third gear (MCF 1.0876706): v-bar = 11;
 * 11^2.8 = 823.947, F_R = (0.0105 + 1.72205e-4) * 12443.985 = 132.805 N;
 * F_D = 0.588 * 121 * 0.756 = 53.788 N; F_AC = 1268.5 * 1.0876706 * 2 = 2759.420 N;
 * F = 2946.013 N; P = 2946.013 * 11 = 32406.14 W; W = P dt. */
static void increment_power(void **state)
{
    struct roadload out;

    (void)state;
    roadload_increment(&reference, LEVEL, roadload_mcf(4.13, 1.26, 0.343), 10.0, 12.0, 1.0, &out);
    ENSURE_NEAR(out.rolling_n, 132.80476, 1e-3);
    ENSURE_NEAR(out.drag_n, 53.787888, 1e-5);
    ENSURE_NEAR(out.accel_n, 2759.4204, 1e-3);
    ENSURE_NEAR(out.total_n, 2946.0131, 1e-3);
    ENSURE_NEAR(out.power_w, 32406.144, 1e-2);
}

/* Eq 11: the energy of an increment is F v-bar dt, so halving dt with the
 * same speeds doubles the acceleration force but leaves the other forces. */
static void increment_time_step(void **state)
{
    struct roadload one, half;
    double mcf = roadload_mcf(4.13, 1.26, 0.343);

    (void)state;
    roadload_increment(&reference, LEVEL, mcf, 10.0, 12.0, 1.0, &one);
    roadload_increment(&reference, LEVEL, mcf, 10.0, 12.0, 0.5, &half);
    ENSURE_NEAR(half.accel_n, 2.0 * one.accel_n, 1e-9);
    ENSURE_NEAR(half.rolling_n + half.drag_n, one.rolling_n + one.drag_n, 1e-9);
}

/* Zero speed: no power whatever the forces. */
static void increment_at_rest(void **state)
{
    struct roadload out;

    (void)state;
    roadload_increment(&reference, LEVEL, 1.6, 0.0, 0.0, 1.0, &out);
    ENSURE_NEAR(out.power_w, 0.0, 0.0);
    ENSURE_NEAR(out.accel_n, 0.0, 0.0);
    ENSURE_NEAR(out.rolling_n, 130.6618, 1e-3);
}

/* Monotonicity: the steady road load rises with speed. */
static void steady_load_rises_with_speed(void **state)
{
    double last = -1.0;

    (void)state;
    for (double v = 0.0; v <= 45.0; v += 0.5) {
        struct roadload out;

        roadload_increment(&reference, LEVEL, 1.05, v, v, 1.0, &out);
        assert_true(out.power_w > last || (v == 0.0 && out.power_w == 0.0));
        last = out.power_w;
    }
}

/* The report's sanity figures (ch. I, docs/design.md §11) for a 1200 kg, 1.9 m^2 car
 * with C_D 0.42 at 25 C, through the reference drivetrain's axle and top-gear
 * fits (PMAX 24 kW, VMAX 112 km/h, overdrive 0.88).
 *
 * 90 km/h = 25 m/s: F_R = 0.0122155 * 1200 * 9.81 = 143.80 N;
 * F_D = 176.4/298 * 625 * 1.9 * 0.42 = 295.23 N; P = 439.03 * 25 = 10.976 kW.
 * PSPD = 80.36 %, PP = 45.73 %: eta_A = 95.8 - 154.20/45.73 = 92.43 %;
 * eta_T = 0.99641 (99 - 12.86/45.73) = 98.36 %.  Motor power 10.976 / 0.9243 /
 * 0.9836 = 12.07 kW: the report's "about 12 kW", with the drivetrain at 90.9 %.
 *
 * 80 km/h: P = 8.253 kW at the wheels, eta_A 92.03 %, eta_T 98.38 %, so 9.12 kW
 * at the motor.  The report's "about 10.5 kW" is its estimate from published
 * data before the model existed (docs/design.md §11); the model gives 9.1 kW, and the
 * test holds the model to its own equations, not to the estimate. */
static double sanity_motor_kw(double kmh)
{
    struct roadload_params p = { 1200.0, 0.0105, 1.9, 0.42, 25.0, SIM_ROAD_REPORT, 0, 0, 0 };
    struct roadload out;
    double v = kmh / 3.6, pspd = kmh / 112.0 * 100.0, pp;
    double eta_a, eta_t;

    roadload_increment(&p, LEVEL, 1.05, v, v, 1.0, &out);
    pp = out.power_w / 24000.0 * 100.0;
    eta_a = trans_axle_eff_pct(pspd, pp);
    eta_t = trans_gearbox_eff_pct(trans_gear_factor(0.88, false), pspd, pp);
    return out.power_w / (eta_a / 100.0) / (eta_t / 100.0) / 1000.0;
}

/* docs/design.md §17.1: the Model 3 RWD's targets, A 37.17 lbf, B 0.0470
 * lbf/mph, C 0.01440 lbf/mph^2, at 60 mph: 37.17 + 2.82 + 51.84 = 91.83 lbf,
 * 91.83 * 4.4482216 = 408.480 N, split as A + B v (39.99 lbf, 177.884 N) and
 * C v^2 (51.84 lbf, 230.596 N).  A 2 % grade adds VM g sin(atan 0.02) =
 * 1928 * 9.81 * 0.0199960 N; a 10 mph head wind makes C's speed 70 mph. */
static void coastdown_by_hand(void **state)
{
    struct sim_vehicle v = { .road_load = SIM_ROAD_COASTDOWN,
                             .target_a_lbf = 37.17,
                             .target_b_lbf_per_mph = 0.0470,
                             .target_c_lbf_per_mph2 = 0.01440,
                             .test_mass_kg = 1928.0 };
    struct roadload_params p = { .mass_kg = 1928.0, .law = SIM_ROAD_COASTDOWN };
    struct roadload_way hill = { sin(atan(0.02)), 0.0 }, wind = { 0.0, 10.0 * 0.44704 };
    struct roadload rl;
    double v60 = 60.0 * 0.44704;

    (void)state;
    roadload_coastdown_from(&p, &v);
    ENSURE_NEAR(p.coast_a_n, 165.3404, 1e-3);
    ENSURE_NEAR(roadload_rolling_n(&p, LEVEL, v60), 39.99 * 4.4482216152605, 1e-9);
    ENSURE_NEAR(roadload_drag_n(&p, LEVEL, v60), 51.84 * 4.4482216152605, 1e-9);
    ENSURE_NEAR(roadload_rolling_n(&p, LEVEL, v60) + roadload_drag_n(&p, LEVEL, v60), 408.480,
                1e-3);
    ENSURE_NEAR(roadload_rolling_n(&p, &hill, v60) - roadload_rolling_n(&p, LEVEL, v60),
                1928.0 * 9.81 * 0.0199960, 1e-2);
    ENSURE_NEAR(roadload_drag_n(&p, &wind, v60), 0.01440 * 4900.0 * 4.4482216152605, 1e-9);
    /* The increment at a steady 60 mph: no inertial force, P = F v. */
    roadload_increment(&p, LEVEL, 1.02, v60, v60, 1.0, &rl);
    ENSURE_NEAR(rl.accel_n, 0.0, 0.0);
    ENSURE_NEAR(rl.power_w, 408.480 * v60, 0.05);
}

static void report_sanity_figures(void **state)
{
    (void)state;
    ENSURE_NEAR(sanity_motor_kw(90.0), 12.07, 0.02);
    ENSURE_NEAR(sanity_motor_kw(80.0), 9.12, 0.02);
    /* "about 12 kW at 90 km/h" holds within 2 %. */
    ENSURE_REL(sanity_motor_kw(90.0), 12.0, 0.02);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(rolling_at_rest),
        cmocka_unit_test(rolling_at_speed),
        cmocka_unit_test(speed_term_table),
        cmocka_unit_test(rolling_on_grade),
        cmocka_unit_test(drag_at_speed),
        cmocka_unit_test(drag_with_wind),
        cmocka_unit_test(drag_with_temperature),
        cmocka_unit_test(mass_correction_factor),
        cmocka_unit_test(acceleration_force),
        cmocka_unit_test(increment_power),
        cmocka_unit_test(increment_time_step),
        cmocka_unit_test(increment_at_rest),
        cmocka_unit_test(steady_load_rises_with_speed),
        cmocka_unit_test(coastdown_by_hand),
        cmocka_unit_test(report_sanity_figures),
    };

    return RUN_TESTS(tests);
}
