/* test_session.c - the dashboard's drive without a terminal: the pedal's
 * notches as commands, handing the wheel over and back, the band, a whole
 * drive by a controller. */
#include "ensure.h"
#include "fixtures.h"
#include "session.h"
#include "sim.h"

#include <stdlib.h>
#include <string.h>


#define MICRO sim_driver_class_find("micro")
#define LQR sim_driver_class_find("lqr")

struct fixture {
    struct sim_config cfg;
    struct sim_schedule *sched;
    struct session s;
};

static struct fixture *open_drive(const char *deck)
{
    struct fixture *f = calloc(1, sizeof *f);
    struct sim_diags d = { .file = "t" };

    assert_non_null(f);
    fixture_config(deck, &f->cfg);
    assert_int_equal(sim_schedule_make(&f->cfg.schedule, SIM_COMPAT_DEFAULT, &f->sched, &d),
                     SIM_OK);
    assert_int_equal(session_start(&f->s, &f->cfg, f->sched, 1.0 / SIM_SAMPLE_HZ), SIM_OK);
    return f;
}

static void close_drive(struct fixture *f)
{
    session_stop(&f->s);
    sim_schedule_free(f->sched);
    free(f);
}

static void run_for(struct session *s, double seconds)
{
    int n = (int)lround(seconds / s->dt);

    for (int i = 0; i < n && !s->ended; i++)
        session_step(s);
}

/* At the start: at rest, you at the pedal, nothing to lose yet. */
static void starts_at_rest(void **state)
{
    struct fixture *f = open_drive("testbed.deck");

    (void)state;
    assert_null(f->s.who.cls);
    assert_false(f->s.stepped);
    assert_int_equal(f->s.hist_n, 1);
    ENSURE_NEAR(f->s.hist_t[0], 0.0, 0.0);
    assert_string_equal(session_driver_name(&f->s), "you");
    /* The reference car's five battery-switching steps are the notches. */
    assert_int_equal(session_pedal_notches(&f->s), 5);
    close_drive(f);
}

/* The pedal's notch is the step the controller uses; full pedal moves the
 * car, the history grows an increment at a time. */
static void pedal_is_the_step(void **state)
{
    struct fixture *f = open_drive("testbed.deck");
    double t0;
    int n0;

    (void)state;
    assert_true(session_pedal_move(&f->s, 3));
    session_step(&f->s);
    assert_int_equal(f->s.cmd.step, 3);
    /* From rest half the pack would draw more than the motor's 400 A: the
     * stage starts on its first step and says so. */
    assert_int_equal(f->s.last.step, 1);
    assert_true(f->s.last.current_limited);
    for (int i = 0; i < 8 && f->s.last.step < 3; i++)
        session_step(&f->s);
    assert_int_equal(f->s.last.step, 3);
    assert_false(f->s.last.current_limited);
    ENSURE_NEAR(f->s.cmd.brake, 0.0, 0.0);
    assert_true(f->s.stepped);
    assert_true(session_pedal_set(&f->s, 1.0));
    n0 = f->s.hist_n;
    t0 = f->s.hist_t[n0 - 1];
    run_for(&f->s, 5.0);
    assert_true(f->s.last.speed_kmh > 15.0);
    /* The history keeps every increment. */
    assert_int_equal(f->s.hist_n, n0 + 40);
    ENSURE_NEAR(f->s.hist_t[f->s.hist_n - 1], t0 + 5.0, 1e-9);
    close_drive(f);
}

/* One axis: up to the top step, down through off onto the brake's four
 * notches; the brake key moves the foot from the accelerator; the pedal
 * stays inside its ends. */
static void pedal_axis(void **state)
{
    struct fixture *f = open_drive("testbed.deck");
    struct session *s = &f->s;

    (void)state;
    session_pedal_move(s, 99);
    assert_int_equal(s->pedal, 5);
    session_brake(s, false);
    assert_int_equal(s->pedal, -1);
    session_brake(s, false);
    assert_int_equal(s->pedal, -2);
    session_step(s);
    ENSURE_NEAR(s->cmd.brake, 0.5, 1e-12);
    assert_int_equal(s->cmd.step, 0);
    session_pedal_move(s, -99);
    assert_int_equal(s->pedal, -PEDAL_BRAKE_NOTCHES);
    session_pedal_move(s, 1);
    assert_int_equal(s->pedal, -3);
    session_pedal_set(s, 4.0 / 9.0);   /* the digit 4: 4/9 of 5 notches, 2.2 -> 2 */
    assert_int_equal(s->pedal, 2);
    session_brake(s, true);
    assert_int_equal(s->pedal, -4);
    close_drive(f);
}

/* A chopper's accelerator has 20 notches of its maximum voltage. */
static void chopper_pedal(void **state)
{
    struct fixture *f = open_drive("testbed-chopper.deck");
    struct sim_state st;

    (void)state;
    assert_int_equal(session_pedal_notches(&f->s), 20);
    assert_true(session_pedal_notches(&f->s) <= PEDAL_MOST_NOTCHES);
    session_pedal_move(&f->s, 10);
    sim_get_state(f->s.sim, &st);
    session_step(&f->s);
    ENSURE_NEAR(f->s.cmd.motor_v, 0.5 * st.motor_v_max, 1e-9);
    close_drive(f);
}

/* An inverter's accelerator has 10 notches, each 10 % of the motor's torque. */
static void inverter_pedal(void **state)
{
    struct fixture *f = open_drive("tesla-model3-rwd-2022.deck");
    struct sim_state st;

    (void)state;
    assert_int_equal(session_pedal_notches(&f->s), 10);
    session_pedal_move(&f->s, 3);
    sim_get_state(f->s.sim, &st);
    session_step(&f->s);
    ENSURE_NEAR(f->s.cmd.motor_v, 0.3 * st.motor_v_max, 1e-9);
    close_drive(f);
}

/* Handing over keeps the car where it is: the same speed, time and charge;
 * the microcomputer brings its stage, and giving the wheel back sets the
 * pedal near what the controller asked. */
static void hand_over_and_back(void **state)
{
    struct fixture *f = open_drive("testbed.deck");
    struct session *s = &f->s;
    double v, t, dis;

    (void)state;
    session_pedal_set(s, 1.0);
    run_for(s, 30.0);
    v = sim_speed_kmh(s->sim);
    t = sim_time(s->sim);
    dis = s->totals.discharge_pct;
    assert_true(v > 20.0);
    assert_int_equal(session_set_driver(s, &(struct sim_driver_spec){ .cls = MICRO, .variant = 3 }), SIM_OK);
    assert_ptr_equal(s->who.cls, MICRO);
    assert_int_equal(s->states, 256);
    assert_string_equal(sim_get_config(s->sim)->ctl.kind->word, "chopper");
    ENSURE_NEAR(sim_speed_kmh(s->sim), v, 0.0);
    ENSURE_NEAR(sim_time(s->sim), t, 0.0);
    ENSURE_NEAR(s->totals.discharge_pct, dis, 0.0);
    assert_string_equal(session_driver_name(s), "micro 3");
    assert_false(session_pedal_move(s, 1));
    assert_false(session_brake(s, false));
    run_for(s, 5.0);
    v = sim_speed_kmh(s->sim);
    assert_int_equal(session_set_driver(s, &(struct sim_driver_spec){ .cls = NULL }), SIM_OK);
    assert_null(s->who.cls);
    assert_int_equal(s->states, SIM_STAGE_DECK);
    assert_string_equal(sim_get_config(s->sim)->ctl.kind->word, "step");
    ENSURE_NEAR(sim_speed_kmh(s->sim), v, 0.0);
    /* The pedal is the notch nearest the controller's last command: a
     * brake of less than half a notch (12.5 %) rounds to off. */
    if (s->cmd.brake >= 0.5 / PEDAL_BRAKE_NOTCHES)
        assert_true(s->pedal < 0);
    else
        assert_true(s->pedal >= 0 && s->pedal <= 5);
    /* The first increment under your pedal does not jerk the car. */
    session_step(s);
    assert_true(fabs(s->last.speed_kmh - v) < 1.5);
    close_drive(f);
}

/* The microcomputer and the LQR drive the whole FUDS within a few km/h of
 * it; the drive ends, judged. */
static void controllers_drive_the_fuds(void **state)
{
    const struct sim_driver_spec drivers[] = { { .cls = MICRO, .variant = 2 },
                                               { .cls = LQR, .variant = 8 } };

    (void)state;
    for (size_t i = 0; i < sizeof drivers / sizeof drivers[0]; i++) {
        struct fixture *f = open_drive("testbed.deck");

        assert_int_equal(session_set_driver(&f->s, &drivers[i]), SIM_OK);
        run_for(&f->s, 2000.0);
        assert_true(f->s.ended);
        assert_int_equal(f->s.failed, SIM_OK);
        assert_int_equal(f->s.totals.end, SIM_END_SCHEDULE);
        assert_true(f->s.totals.rms_deviation_kmh < 6.0);
        ENSURE_NEAR(f->s.quality_t, 1369.0, 1e-6);
        assert_true(f->s.quality.rmsse_kmh > 0.0 && f->s.quality.rmsse_kmh < 6.0);
        close_drive(f);
    }
}

/* Restart: from rest, the same driver at the wheel. */
static void restart_keeps_driver(void **state)
{
    struct fixture *f = open_drive("testbed.deck");

    (void)state;
    assert_int_equal(session_set_driver(&f->s, &(struct sim_driver_spec){ .cls = LQR, .variant = 3 }), SIM_OK);
    run_for(&f->s, 40.0);
    assert_int_equal(session_restart(&f->s), SIM_OK);
    ENSURE_NEAR(sim_time(f->s.sim), 0.0, 0.0);
    assert_false(f->s.stepped);
    assert_int_equal(f->s.hist_n, 1);
    assert_ptr_equal(f->s.who.cls, LQR);
    assert_int_equal(f->s.who.variant, 3);
    assert_string_equal(session_driver_name(&f->s), "LQR case 3");
    close_drive(f);
}

/* The clutch by hand on the hybrid; nothing to work on the electric car. */
static void clutch(void **state)
{
    struct fixture *f = open_drive("testbed.deck");
    struct fixture *e = open_drive("testbed-electric.deck");

    (void)state;
    assert_true(session_clutch_toggle(&f->s));
    assert_int_equal(f->s.clutch, 1);   /* out (at rest), so in */
    session_step(&f->s);
    assert_int_equal(f->s.cmd.clutch, 1);
    assert_true(session_clutch_toggle(&f->s));
    assert_int_equal(f->s.clutch, 0);
    assert_true(session_clutch_auto(&f->s));
    assert_int_equal(f->s.clutch, -1);
    assert_false(session_clutch_toggle(&e->s));
    assert_false(session_clutch_auto(&e->s));
    close_drive(f);
    close_drive(e);
}

/* docs/design.md §14's band from the schedule: at rest for the FUDS's first 20 s it is
 * 0 to 3.2 km/h; on a steady cruise 3.2 either side; after the last pass the
 * schedule is at rest. */
static void band(void **state)
{
    struct fixture *f = open_drive("testbed.deck");
    double lo, hi;

    (void)state;
    session_band(&f->s, 5.0, &lo, &hi);
    ENSURE_NEAR(lo, 0.0, 0.0);
    ENSURE_NEAR(hi, SIM_TOLERANCE_KMH, 1e-12);
    /* 1 s either side: at 19.5 s the schedule's first rise (20 s on) counts. */
    session_band(&f->s, 19.5, &lo, &hi);
    assert_true(hi > SIM_TOLERANCE_KMH);
    ENSURE_NEAR(session_schedule_kmh(&f->s, 1369.0 * f->cfg.schedule.repeat + 10.0), 0.0, 0.0);
    close_drive(f);
    f = open_drive("testbed.deck");
    f->cfg.schedule.cycle = SIM_CYCLE_CRUISE;
    f->cfg.schedule.cruise_kmh = 50.0;
    {
        struct sim_diags d = { .file = "t" };
        struct sim_schedule *c;

        assert_int_equal(sim_schedule_make(&f->cfg.schedule, SIM_COMPAT_DEFAULT, &c, &d), SIM_OK);
        session_stop(&f->s);
        sim_schedule_free(f->sched);
        f->sched = c;
        assert_int_equal(session_start(&f->s, &f->cfg, f->sched, 0.125), SIM_OK);
        session_band(&f->s, 200.0, &lo, &hi);
        ENSURE_NEAR(lo, 50.0 - SIM_TOLERANCE_KMH, 1e-9);
        ENSURE_NEAR(hi, 50.0 + SIM_TOLERANCE_KMH, 1e-9);
    }
    close_drive(f);
}

/* A recording that plays a controller of the user's own back keeps its
 * commands as it applies them: a drive recovered and carried on still
 * holds what the controller asked. */
static void played_commands_kept(void **state)
{
    struct fixture *f = open_drive("testbed-chopper.deck");
    const struct session_event script[] = {
        { .k = 0, .kind = EVENT_DRIVER, .driver = sim_driver_class_find("lua"), .source = "p.lua" },
        { .k = 0, .kind = EVENT_COMMAND, .cmd = { 0, 20.0, 0.0, -1 } },
        { .k = 8, .kind = EVENT_COMMAND, .cmd = { 0, 0.0, 0.5, -1 } },
    };

    (void)state;
    session_play(&f->s, script, 3);
    for (int i = 0; i < 12; i++)
        session_step(&f->s);
    assert_int_equal(f->s.failed, SIM_OK);
    assert_true(session_controlled(&f->s));
    assert_string_equal(session_driver_name(&f->s), "lua p.lua");
    ENSURE_NEAR(f->s.cmd.brake, 0.5, 0.0);
    assert_int_equal(f->s.n_events, 3);
    assert_int_equal(f->s.events[2].kind, EVENT_COMMAND);
    assert_int_equal(f->s.events[2].k, 8);
    ENSURE_NEAR(f->s.events[1].cmd.motor_v, 20.0, 0.0);
    /* Stopping the playback hands the wheel to you: the script itself is
     * not in the recording to run. */
    session_play(&f->s, NULL, 0);
    assert_false(session_controlled(&f->s));
    close_drive(f);
}

/* A controller that fails mid-drive in a forgiving session (the
 * dashboard's) hands the wheel back with the accelerator off, not on the
 * step it last asked for, and the pedal's move is in the drive's events:
 * played back, the drive is the same increment for increment. */
static void a_failing_controller_leaves_the_accelerator_off(void **state)
{
    struct sim_driver_spec lua = fixture_lua(fixture_lua_failing);
    struct fixture *f = open_drive("testbed.deck");
    struct session again;

    (void)state;
    f->s.forgiving = true;
    assert_int_equal(session_set_driver(&f->s, &lua), SIM_OK);
    run_for(&f->s, 10.0);
    assert_true(session_controlled(&f->s));
    assert_int_equal(f->s.cmd.step, 5);   /* the controller's full accelerator */
    run_for(&f->s, 0.5);
    assert_false(f->s.ended);
    assert_false(session_controlled(&f->s));
    assert_int_equal(f->s.fault.kind, SIM_FAULT_CONTROLLER);
    assert_non_null(strstr(f->s.fault.text, "the estimator is gone"));
    assert_int_equal(f->s.pedal, 0);
    assert_int_equal(f->s.cmd.step, 0);
    assert_int_equal(f->s.events[f->s.n_events - 1].kind, EVENT_PEDAL);
    assert_int_equal(f->s.events[f->s.n_events - 1].a, 0);
    run_for(&f->s, 5.0);
    assert_int_equal(session_start(&again, &f->cfg, f->sched, f->s.dt), SIM_OK);
    session_play(&again, f->s.events, f->s.n_events);
    while (again.k < f->s.k)
        session_step(&again);
    assert_true(again.trace_hash == f->s.trace_hash);
    assert_int_equal(again.pedal, 0);
    session_stop(&again);
    close_drive(f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(starts_at_rest),
        cmocka_unit_test(pedal_is_the_step),
        cmocka_unit_test(pedal_axis),
        cmocka_unit_test(chopper_pedal),
        cmocka_unit_test(inverter_pedal),
        cmocka_unit_test(hand_over_and_back),
        cmocka_unit_test(controllers_drive_the_fuds),
        cmocka_unit_test(restart_keeps_driver),
        cmocka_unit_test(clutch),
        cmocka_unit_test(band),
        cmocka_unit_test(played_commands_kept),
        cmocka_unit_test(a_failing_controller_leaves_the_accelerator_off),
    };

    ensure_main();
    return cmocka_run_group_tests(tests, NULL, NULL);
}
