/* test_scenario.c - the one run every front end makes: it is the core's
 * own run (the same totals, increment for increment), it fits the power
 * stage a driver asks for, a session's run and a recording played back
 * come to the same drive, and a failure says what and exits as it should. */
#include "ensure.h"
#include "cli.h"
#include "fail.h"
#include "fixtures.h"
#include "scenario.h"
#include "session.h"
#include "sim.h"

#include <stdlib.h>
#include <string.h>

struct fixture {
    struct sim_config cfg;
    struct sim_schedule *sched;
};

static void open_deck(const char *deck, struct fixture *f)
{
    struct sim_diags d = { .file = "t" };

    fixture_config(deck, &f->cfg);
    assert_int_equal(sim_schedule_make(&f->cfg.schedule, SIM_COMPAT_DEFAULT, &f->sched, &d),
                     SIM_OK);
}

static struct scenario scenario_of(const struct fixture *f)
{
    struct scenario sc = {
        .name = "t.deck", .cfg = &f->cfg, .schedule = f->sched, .dt = 1.0,
        .states = SIM_STAGE_DECK, .judge = true,
    };

    return sc;
}

/* Records counted, to hold against the run's own count. */
static void count(void *ctx, const struct sim_record *r)
{
    long *n = ctx;

    (void)r;
    (*n)++;
}

/* Following the schedule, it is the core's run: the same totals. */
static void the_cores_own_run(void **state)
{
    struct fixture f;
    struct scenario sc;
    struct scenario_result res;
    struct sim_totals direct;
    struct fail why;
    struct sim *s;
    long seen = 0;

    (void)state;
    open_deck("testbed.deck", &f);
    sc = scenario_of(&f);
    sc.hash = true;
    sc.each = count;
    sc.ctx = &seen;
    fail_clear(&why);
    assert_int_equal(scenario_run(&sc, &res, &why), 0);
    assert_int_equal(why.n, 0);
    assert_int_equal(sim_create(&f.cfg, f.sched, &s), SIM_OK);
    assert_int_equal(sim_drive(s, NULL, 1.0, NULL, NULL), SIM_OK);
    sim_get_totals(s, &direct);
    assert_true(res.tot.distance_km == direct.distance_km);
    assert_true(res.tot.battery_kwh == direct.battery_kwh);
    assert_int_equal(res.tot.end, SIM_END_SCHEDULE);
    assert_int_equal(res.increments, direct.increments);
    assert_int_equal(seen, direct.increments);
    assert_string_equal(res.driver, "schedule");
    ENSURE_NEAR(res.end_s, direct.time_s, 1e-9);
    sim_free(s);
    scenario_result_free(&res);
    sim_schedule_free(f.sched);
}

/* A driver on the stage it asks for: micro type 3 works 256 states. */
static void the_stage_is_fitted(void **state)
{
    struct fixture f;
    struct scenario sc;
    struct scenario_result res;
    struct sim_config staged;
    struct sim_driver *drv;
    struct sim_totals direct;
    struct fail why;
    struct sim *s;

    (void)state;
    open_deck("testbed.deck", &f);
    sc = scenario_of(&f);
    sc.dt = 1.0 / SIM_SAMPLE_HZ;
    sc.driver = (struct sim_driver_spec){ .cls = sim_driver_class_find("micro"), .variant = 3 };
    sc.fit_stage = true;
    fail_clear(&why);
    assert_int_equal(scenario_run(&sc, &res, &why), 0);
    assert_int_equal(sim_driver_states(&sc.driver, SIM_STAGE_DECK), 256);
    assert_int_equal(sim_config_power_stage(&f.cfg, 256, &staged), SIM_OK);
    assert_int_equal(sim_create(&staged, f.sched, &s), SIM_OK);
    assert_int_equal(sim_driver_create(&sc.driver, s, 256, &drv, NULL), SIM_OK);
    assert_int_equal(sim_drive(s, drv, sc.dt, NULL, NULL), SIM_OK);
    sim_get_totals(s, &direct);
    assert_true(res.tot.distance_km == direct.distance_km);
    assert_true(res.tot.rms_deviation_kmh == direct.rms_deviation_kmh);
    assert_string_equal(res.driver, "micro 3");
    sim_driver_free(drv);
    sim_free(s);
    scenario_result_free(&res);
    sim_schedule_free(f.sched);
}

/* A drive with the pedal, played back from its events, is the same drive
 * increment for increment, and the whole drive can be kept. */
static void a_recording_plays_the_same_drive(void **state)
{
    struct fixture f;
    struct scenario sc;
    struct scenario_result res;
    struct session s;
    struct fail why;

    (void)state;
    open_deck("testbed-chopper.deck", &f);
    assert_int_equal(session_start(&s, &f.cfg, f.sched, 1.0 / SIM_SAMPLE_HZ), SIM_OK);
    for (int i = 0; i < 400 && !s.ended; i++) {
        if (i == 10)
            assert_true(session_pedal_move(&s, 8));
        if (i == 250)
            assert_true(session_brake(&s, false));
        session_step(&s);
    }
    sc = scenario_of(&f);
    sc.dt = s.dt;
    sc.replay = true;
    sc.play = s.events;
    sc.n_play = s.n_events;
    sc.play_stop = s.k;
    sc.keep_session = true;
    fail_clear(&why);
    assert_int_equal(scenario_run(&sc, &res, &why), 0);
    assert_int_equal(res.increments, s.k);
    assert_true(res.trace_hash == s.trace_hash);
    assert_non_null(res.session);
    assert_true(res.session->stopped);
    assert_int_equal(res.session->hist_n, s.hist_n);
    assert_true(res.tot.distance_km == s.totals.distance_km);
    assert_string_equal(res.driver, "you");
    session_stop(&s);
    scenario_result_free(&res);
    assert_null(res.session);
    sim_schedule_free(f.sched);
}

/* Kept whole, a run goes through a session and is still the run,
 * increment for increment: the schedule followed backward-facing, the
 * core's controllers on the stage the run asked for (the LQR on six
 * states, not the 8-bit stage it would take by itself), and a controller
 * of the user's own; each named as the run names it. */
static void a_run_kept_whole_is_the_run(void **state)
{
    static const char script[] = "function control(s)\n"
                                 "  local e = s.schedule_at(s.t + 1) - s.speed_kmh\n"
                                 "  return math.max(0, math.min(1, 0.2 * e)), 0\n"
                                 "end\n";
    const struct {
        const char *cls;
        int variant, states;
        double dt;
        const char *name;
    } runs[] = {
        { NULL, 0, SIM_STAGE_DECK, 1.0, "schedule" },
        { "micro", 2, 6, 1.0 / SIM_SAMPLE_HZ, "micro 2" },
        { "lqr", 8, 6, 1.0 / SIM_SAMPLE_HZ, "LQR case 8" },
        { "lua", 0, SIM_STAGE_DECK, 1.0 / SIM_SAMPLE_HZ, "lua t.lua" },
    };
    struct fixture f;

    (void)state;
    open_deck("testbed.deck", &f);
    for (size_t i = 0; i < sizeof runs / sizeof runs[0]; i++) {
        struct sim_config staged;
        struct scenario sc;
        struct scenario_result alone, kept;
        struct session_stretch st[4];
        struct fail why;

        assert_int_equal(sim_config_power_stage(&f.cfg, runs[i].states, &staged), SIM_OK);
        sc = scenario_of(&f);
        sc.cfg = &staged;
        sc.dt = runs[i].dt;
        sc.states = runs[i].states;
        sc.hash = true;
        if (runs[i].cls != NULL)
            sc.driver = (struct sim_driver_spec){ .cls = sim_driver_class_find(runs[i].cls),
                                                  .variant = runs[i].variant,
                                                  .source = "t.lua",
                                                  .text = script,
                                                  .len = sizeof script - 1 };
        fail_clear(&why);
        assert_int_equal(scenario_run(&sc, &alone, &why), 0);
        sc.keep_session = true;
        assert_int_equal(scenario_run(&sc, &kept, &why), 0);
        assert_non_null(kept.session);
        assert_int_equal(kept.increments, alone.increments);
        assert_true(kept.trace_hash == alone.trace_hash);
        assert_true(kept.tot.distance_km == alone.tot.distance_km);
        assert_true(kept.tot.battery_kwh == alone.tot.battery_kwh);
        assert_string_equal(session_driver_name(kept.session), runs[i].name);
        assert_true(session_controlled(kept.session));
        assert_int_equal(session_stretches(kept.session, st, 4), 1);
        assert_string_equal(st[0].who, runs[i].name);
        assert_string_equal(kept.driver, runs[i].name);
        if (runs[i].cls != NULL && strcmp(runs[i].cls, "lua") != 0)
            assert_int_equal(kept.session->states, runs[i].states);
        scenario_result_free(&alone);
        scenario_result_free(&kept);
    }
    sim_schedule_free(f.sched);
}

/* A driver that cannot be made: the deck's name, why, and status 1. */
static void a_failure_says_what(void **state)
{
    struct fixture f;
    struct scenario sc;
    struct scenario_result res;
    struct fail why;

    (void)state;
    open_deck("testbed.deck", &f);
    sc = scenario_of(&f);
    sc.driver = (struct sim_driver_spec){ .cls = sim_driver_class_find("micro"), .variant = 9 };
    fail_clear(&why);
    assert_int_equal(scenario_run(&sc, &res, &why), 1);
    assert_int_equal(why.status, 1);
    assert_int_equal(why.n, 1);
    assert_string_equal(why.line[0].text, "t.deck: cannot create the controller (no such "
                                          "controller)");
    scenario_result_free(&res);
    /* A stage there is none of. */
    sc.driver.cls = NULL;
    sc.fit_stage = true;
    sc.states = 7;
    fail_clear(&why);
    assert_int_equal(scenario_run(&sc, &res, &why), 1);
    assert_string_equal(why.line[0].text, "t.deck: no power stage of 7 states");
    scenario_result_free(&res);
    sim_schedule_free(f.sched);
}

/* A driver's fault: its own making is the input's (2), silence is 1. */
static void a_driver_fault_sets_the_status(void **state)
{
    struct sim_driver_fault own = { SIM_FAULT_CONTROLLER, "pi.lua:3: attempt to call nil" };
    struct sim_driver_fault silent = { SIM_FAULT_SILENT, "the program exited" };
    struct fail why;

    (void)state;
    fail_clear(&why);
    assert_int_equal(scenario_driver_failed("", &own, &why), EXIT_BAD_INPUT);
    assert_string_equal(why.line[0].text, "pi.lua:3: attempt to call nil");
    fail_clear(&why);
    assert_int_equal(scenario_driver_failed("compare: ", &silent, &why), 1);
    assert_string_equal(why.line[0].text, "compare: the program exited");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(the_cores_own_run),
        cmocka_unit_test(the_stage_is_fitted),
        cmocka_unit_test(a_recording_plays_the_same_drive),
        cmocka_unit_test(a_run_kept_whole_is_the_run),
        cmocka_unit_test(a_failure_says_what),
        cmocka_unit_test(a_driver_fault_sets_the_status),
    };

    return RUN_TESTS(tests);
}
