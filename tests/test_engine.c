/*
 * test_engine.c - the simulation engine (report ch. III, docs/design.md §8, §12) by its
 * invariants: distance and speed, energy balance, discharge, the time step,
 * the 1983 listing's stepping, forward-facing commands, determinism.
 */
#include "ensure.h"

#include <math.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fixtures.h"
#include "sim.h"

static struct sim_schedule *schedule_of(const struct sim_config *cfg)
{
    struct sim_diags d = { .file = "t" };
    struct sim_schedule *s = NULL;

    assert_int_equal(sim_schedule_make(&cfg->schedule, cfg->program.compat, &s, &d), SIM_OK);
    return s;
}

/* Run cfg over sched at dt; every record to each(), the totals to *t. */
typedef void (*record_fn)(void *ctx, const struct sim_record *r);

static void run(const struct sim_config *cfg, const struct sim_schedule *sched, double dt,
                const struct sim_command *cmd, record_fn each, void *ctx, struct sim_totals *t)
{
    struct sim *s;
    struct sim_record r;

    assert_int_equal(sim_create(cfg, sched, &s), SIM_OK);
    while (!sim_finished(s)) {
        assert_int_equal(sim_step(s, dt, cmd, &r), SIM_OK);
        if (each != NULL)
            each(ctx, &r);
    }
    sim_get_totals(s, t);
    assert_int_equal(sim_step(s, dt, cmd, &r), SIM_EFINISHED);
    sim_free(s);
}

/* A car with power to spare: the reference car with a chopper, a 30 kW motor
 * (Eq 38-39) and a 144 V pack of lower resistance, which follows the FUDS
 * without falling behind. */
static void strong_car(struct sim_config *c)
{
    double r = 30.0 / 6.0;

    fixture_config("testbed-chopper.deck", c);
    c->battery.nominal_v = 144.0;
    c->ctl.chopper_resistance_ohm = 0.01;
    c->motor.rated_kw = 30.0;
    c->motor.k_star /= r;
    c->motor.armature_ohm /= r;
    c->motor.field_ohm /= r;
    c->motor.max_current_a *= r;
    c->hybrid.present = false;
}

struct integral {
    double last_kmh, km, last_t;
};

static void integrate(void *ctx, const struct sim_record *r)
{
    struct integral *in = ctx;

    in->km += 0.5 * (in->last_kmh + r->speed_kmh) / 3600.0 * (r->t_s - in->last_t);
    in->last_kmh = r->speed_kmh;
    in->last_t = r->t_s;
}

/* The distance is the integral of the speed (trapezoids, speed linear within
 * each increment), to rounding. */
static void distance_is_integral(void **state)
{
    struct sim_config c;
    struct sim_schedule *s;
    struct sim_totals t;
    struct integral in = { 0.0, 0.0, 0.0 };

    (void)state;
    fixture_config("testbed.deck", &c);
    s = schedule_of(&c);
    run(&c, s, 1.0, NULL, integrate, &in, &t);
    ENSURE_NEAR(t.distance_km, in.km, 1e-9);
    ENSURE_NEAR(t.time_s, 1369.0, 1e-9);
    sim_schedule_free(s);
}

/* With the schedule met, the FUDS is its own 11.99 km (docs/design.md §9). */
static void fuds_met(void **state)
{
    struct sim_config c;
    struct sim_schedule *s;
    struct sim_totals t;

    (void)state;
    strong_car(&c);
    s = schedule_of(&c);
    run(&c, s, 1.0, NULL, NULL, NULL, &t);
    assert_true(t.max_deviation_kmh < 0.01);
    ENSURE_NEAR(t.distance_km, 11.990, 0.0005);
    ENSURE_NEAR(t.distance_km, sim_schedule_distance_km(s), 1e-4);
    sim_schedule_free(s);
}

/* Judged, a drive that meets the schedule never leaves the band and rates as
 * the schedule itself in every SAE J2951 measure. */
static void fuds_met_judged(void **state)
{
    struct sim_config c;
    struct sim_schedule *sc;
    struct sim *s;
    struct sim_record r;
    struct sim_quality q;

    (void)state;
    strong_car(&c);
    sc = schedule_of(&c);
    assert_int_equal(sim_create(&c, sc, &s), SIM_OK);
    sim_judge(s);
    while (!sim_finished(s))
        assert_int_equal(sim_step(s, 1.0, NULL, &r), SIM_OK);
    assert_int_equal(sim_get_quality(s, &q), SIM_OK);
    assert_int_equal(q.violations, 0);
    ENSURE_NEAR(q.violation_s, 0.0, 1e-12);
    ENSURE_NEAR(q.er, 0.0, 0.05);
    ENSURE_NEAR(q.dr, 0.0, 0.05);
    ENSURE_NEAR(q.ascr, 0.0, 0.05);
    ENSURE_NEAR(q.iwr, 0.0, 0.05);
    assert_true(q.rmsse_kmh < 0.01);
    sim_free(s);
    sim_schedule_free(sc);
}

/* Energy balance, each side computed its own way: the cells' V_B0 I_B equals
 * the terminal output plus the I^2 R inside the pack and its network; the
 * terminal output equals the motor's input plus the chopper's loss (Eq 44-45);
 * the motor's output is below its input. */
static void energy_balance(void **state)
{
    static const char *const decks[] = { "testbed.deck", "testbed-chopper.deck",
                                         "shunt-chopper-cvt.deck" };

    (void)state;
    for (size_t i = 0; i < 3; i++) {
        struct sim_config c;
        struct sim_schedule *s;
        struct sim_totals t;

        fixture_config(decks[i], &c);
        s = schedule_of(&c);
        run(&c, s, 1.0, NULL, NULL, NULL, &t);
        ENSURE_REL(t.battery_chemical_kwh, t.battery_kwh + t.battery_loss_kwh, 1e-6);
        ENSURE_REL(t.battery_kwh, t.motor_input_kwh + t.controller_loss_kwh, 1e-9);
        assert_true(t.motor_kwh < t.motor_input_kwh);
        assert_true(t.motor_kwh > 0.5 * t.motor_input_kwh);
        if (sim_stage_steps(&c) > 0)
            ENSURE_NEAR(t.controller_loss_kwh, 0.0, 0.0);
        else
            assert_true(t.controller_loss_kwh > 0.0);
        sim_schedule_free(s);
    }
}

struct monotone {
    double last_ah, last_pct;
    bool ah_ok, pct_ok;
    double from_s;               /* judge the discharge from here on */
};

static void watch_discharge(void *ctx, const struct sim_record *r)
{
    struct monotone *m = ctx;

    if (r->charge_ah < m->last_ah)
        m->ah_ok = false;
    if (r->t_s > m->from_s && r->discharge_pct < m->last_pct - 1e-12)
        m->pct_ok = false;
    m->last_ah = r->charge_ah;
    m->last_pct = r->discharge_pct;
}

/* The charge drawn never decreases.  Under a steady load (the 88 km/h
 * cruise, once the climb and its gear changes are over) neither does the
 * discharge; over the FUDS it falls back a little when the current drops,
 * the recovery of Eq 51-52 ("idle time actually provides a recuperative
 * effect"). */
static void discharge_monotone(void **state)
{
    struct sim_config c;
    struct sim_schedule *s;
    struct sim_totals t;
    struct monotone m = { 0.0, 0.0, true, true, 120.0 };

    (void)state;
    fixture_config("testbed.deck", &c);
    c.schedule.cycle = SIM_CYCLE_CRUISE;
    c.schedule.cruise_kmh = 88.0;
    c.schedule.repeat = 0;
    s = schedule_of(&c);
    run(&c, s, 1.0, NULL, watch_discharge, &m, &t);
    assert_true(m.ah_ok);
    assert_true(m.pct_ok);
    assert_int_equal(t.end, SIM_END_BATTERY);
    ENSURE_NEAR(t.discharge_pct, 100.0, 1e-9);
    sim_schedule_free(s);

    fixture_config("testbed.deck", &c);
    s = schedule_of(&c);
    m = (struct monotone){ 0.0, 0.0, true, true, 0.0 };
    run(&c, s, 1.0, NULL, watch_discharge, &m, &t);
    assert_true(m.ah_ok);
    assert_false(m.pct_ok);   /* the recovery of Eq 51-52 while idling */
    sim_schedule_free(s);
}

struct last_record {
    struct sim_record r;
    long n;
    double max_pct;
};

static void keep_last(void *ctx, const struct sim_record *r)
{
    struct last_record *l = ctx;

    l->r = *r;
    l->n++;
    if (r->discharge_pct > l->max_pct)
        l->max_pct = r->discharge_pct;
}

/* Driven until empty, the last increment ends where the pack does: the
 * discharge is 100 %, never past it, and that increment is cut short (its
 * time, distance and energy only for the charge the pack had), for the
 * reference car over the FUDS and for a 1.1 kg pack that empties in its
 * first seconds.  The 1983 listing ran its last increment whole. */
static void ends_where_the_pack_does(void **state)
{
    static const double mass_kg[2] = { 350.0, 1.1 };

    (void)state;
    for (int i = 0; i < 2; i++) {
        struct sim_config c;
        struct sim_schedule *s;
        struct sim_totals t;
        struct last_record l = { .n = 0 };

        fixture_config("testbed.deck", &c);
        c.battery.mass_kg = mass_kg[i];
        c.schedule.repeat = 0;
        s = schedule_of(&c);
        run(&c, s, 1.0, NULL, keep_last, &l, &t);
        assert_int_equal(t.end, SIM_END_BATTERY);
        ENSURE_NEAR(t.discharge_pct, 100.0, 0.0);
        ENSURE_NEAR(l.max_pct, 100.0, 0.0);
        /* The last of n 1 s increments is cut short: to nothing, where the
         * pack is empty at its load from the start (Eq 51-52 judge the
         * charge drawn against the current now). */
        assert_true(t.time_s < (double)l.n - 1e-9);
        assert_true(t.time_s >= (double)l.n - 1.0 - 1e-9);
        assert_true(t.distance_km > 0.0);
        ENSURE_NEAR(l.r.t_s, t.time_s, 1e-12);

        c.program.compat = SIM_COMPAT_1983;
        sim_schedule_free(s);
        s = schedule_of(&c);
        run(&c, s, 1.0, NULL, NULL, NULL, &t);
        assert_int_equal(t.end, SIM_END_BATTERY);
        assert_true(t.discharge_pct > 100.0);
        sim_schedule_free(s);
    }
}

/* A schedule that never moves uses nothing, and repeated until empty it
 * stops, saying it draws no charge. */
static void all_zero_schedule(void **state)
{
    static const double t_s[2] = { 0.0, 600.0 }, v[2] = { 0.0, 0.0 };
    struct sim_config c;
    struct sim_schedule *s;
    struct sim_totals t;

    (void)state;
    fixture_config("testbed.deck", &c);
    assert_int_equal(sim_schedule_from_points(t_s, v, 2, "idle", &s), SIM_OK);
    run(&c, s, 1.0, NULL, NULL, NULL, &t);
    ENSURE_NEAR(t.distance_km, 0.0, 0.0);
    ENSURE_NEAR(t.motor_kwh + t.engine_kwh + t.battery_kwh + t.regen_kwh, 0.0, 0.0);
    ENSURE_NEAR(t.discharge_pct, 0.0, 0.0);
    ENSURE_NEAR(t.electric_cost_per_km, 0.0, 0.0);
    c.schedule.repeat = 0;
    run(&c, s, 1.0, NULL, NULL, NULL, &t);
    assert_int_equal(t.end, SIM_END_NO_DRAIN);
    sim_schedule_free(s);
}

/* A programming error goes to the front end's hook, what failed and where,
 * and the core says nothing itself: judging a run already under way is one. */
static jmp_buf assert_back;
static char assert_cond[200];

static void catch_assert(const char *cond, const char *file, int line)
{
    snprintf(assert_cond, sizeof assert_cond, "%s at %s:%d", cond, file, line);
    longjmp(assert_back, 1);
}

static void assert_hook(void **state)
{
    struct sim_config c;
    struct sim_schedule *s;
    struct sim *sim;
    struct sim_record r;
    volatile int tripped = 0;

    (void)state;
    fixture_config("testbed.deck", &c);
    s = schedule_of(&c);
    assert_int_equal(sim_create(&c, s, &sim), SIM_OK);
    assert_int_equal(sim_step(sim, 1.0, NULL, &r), SIM_OK);
    sim_set_assert_hook(catch_assert);
    if (setjmp(assert_back) == 0)
        sim_judge(sim);
    else
        tripped = 1;
    sim_set_assert_hook(NULL);
    assert_true(tripped);
    assert_non_null(strstr(assert_cond, "s->t == 0.0"));
    assert_non_null(strstr(assert_cond, "engine.c:"));
    sim_free(sim);
    sim_schedule_free(s);
}

/* The time step: the FUDS at 1/8 s against 1 s.  Both integrate the same
 * schedule; the finer one follows its corners more closely, so the totals
 * agree within 1 % of distance and 3 % of energy and discharge. */
static void time_step(void **state)
{
    struct sim_config c;
    struct sim_schedule *s;
    struct sim_totals one, eighth;

    (void)state;
    fixture_config("testbed.deck", &c);
    s = schedule_of(&c);
    run(&c, s, 1.0, NULL, NULL, NULL, &one);
    run(&c, s, 0.125, NULL, NULL, NULL, &eighth);
    ENSURE_NEAR(eighth.time_s, one.time_s, 1e-6);
    assert_int_equal(eighth.increments, 8 * one.increments);
    ENSURE_REL(eighth.distance_km, one.distance_km, 0.01);
    ENSURE_REL(eighth.battery_kwh, one.battery_kwh, 0.03);
    ENSURE_REL(eighth.discharge_pct, one.discharge_pct, 0.03);
    /* A car that meets the schedule covers the same distance at any step. */
    strong_car(&c);
    run(&c, s, 1.0, NULL, NULL, NULL, &one);
    run(&c, s, 0.125, NULL, NULL, NULL, &eighth);
    ENSURE_NEAR(eighth.distance_km, one.distance_km, 1e-4);
    ENSURE_REL(eighth.battery_kwh, one.battery_kwh, 0.01);
    sim_schedule_free(s);
}

struct stepping {
    bool ok;
    double worst;
};

static void on_listing_grid(void *ctx, const struct sim_record *r)
{
    struct stepping *st = ctx;
    double k = r->deviation_kmh / 0.05, off = fabs(k - round(k));

    /* The listing moves the terminal speed only in 0.5 and 0.05 km/h steps. */
    if (off > 1e-6) {
        st->ok = false;
        st->worst = fmax(st->worst, off);
    }
}

/* 1983 mode steps the terminal speed as the listing does (docs/design.md §12.3), so
 * every deviation is a multiple of 0.05 km/h; the default mode's root finder
 * lands between. */
static void listing_stepping(void **state)
{
    struct sim_config c;
    struct sim_schedule *s;
    struct sim_totals t;
    struct stepping st = { true, 0.0 };

    (void)state;
    fixture_config("testbed.deck", &c);
    c.program.compat = SIM_COMPAT_1983;
    s = schedule_of(&c);
    run(&c, s, 1.0, NULL, on_listing_grid, &st, &t);
    if (!st.ok)
        fail_msg("a 1983 deviation is off the 0.05 km/h grid by %g steps", st.worst);
    sim_schedule_free(s);
    c.program.compat = SIM_COMPAT_DEFAULT;
    s = schedule_of(&c);
    st = (struct stepping){ true, 0.0 };
    run(&c, s, 1.0, NULL, on_listing_grid, &st, &t);
    assert_false(st.ok);
    sim_schedule_free(s);
}

/* The 1983 mode charges the cost to the motor's output, the default to the
 * battery's; the two bases are each what docs/design.md §8 says. */
static void cost_basis(void **state)
{
    struct sim_config c;
    struct sim_schedule *s;
    struct sim_totals t;

    (void)state;
    fixture_config("testbed.deck", &c);
    s = schedule_of(&c);
    run(&c, s, 1.0, NULL, NULL, NULL, &t);
    assert_false(t.cost_from_motor);
    ENSURE_REL(t.electric_cost_per_km, t.battery_kwh / 0.6 * 0.05 / t.distance_km, 1e-12);
    ENSURE_REL(t.fuel_cost_per_km, t.engine_kwh * 0.56 * 0.35 / t.distance_km, 1e-12);
    sim_schedule_free(s);
    c.program.compat = SIM_COMPAT_1983;
    s = schedule_of(&c);
    run(&c, s, 1.0, NULL, NULL, NULL, &t);
    assert_true(t.cost_from_motor);
    ENSURE_REL(t.electric_cost_per_km, t.motor_kwh / 0.6 * 0.05 / t.distance_km, 1e-12);
    sim_schedule_free(s);
}

struct capture {
    struct sim_record *r;
    size_t n, cap;
};

static void keep(void *ctx, const struct sim_record *r)
{
    struct capture *c = ctx;

    if (c->n == c->cap) {
        c->cap = c->cap ? 2 * c->cap : 2048;
        c->r = realloc(c->r, c->cap * sizeof *c->r);
        assert_non_null(c->r);
    }
    c->r[c->n++] = *r;
}

/* The same deck run twice gives the same records, bit for bit, in both modes. */
static void deterministic(void **state)
{
    (void)state;
    for (int mode = 0; mode < 2; mode++) {
        struct sim_config c;
        struct sim_schedule *s;
        struct sim_totals t1, t2;
        struct capture a = { 0 }, b = { 0 };

        fixture_config("testbed.deck", &c);
        c.program.compat = mode ? SIM_COMPAT_1983 : SIM_COMPAT_DEFAULT;
        s = schedule_of(&c);
        run(&c, s, 1.0, NULL, keep, &a, &t1);
        run(&c, s, 1.0, NULL, keep, &b, &t2);
        assert_int_equal(a.n, b.n);
        for (size_t i = 0; i < a.n; i++) {
            if (memcmp(&a.r[i], &b.r[i], sizeof a.r[i]) != 0)
                fail_msg("mode %d: record %zu differs", mode, i);
        }
        assert_memory_equal(&t1, &t2, sizeof t1);
        free(a.r);
        free(b.r);
        sim_schedule_free(s);
    }
}

/* Forward-facing: with nothing asked the car stays at rest; a step moves it
 * and the speed rises; off again it coasts down; the brake stops it sooner. */
static void forward_commands(void **state)
{
    struct sim_config c;
    struct sim_schedule *s;
    struct sim *sim;
    struct sim_record r;
    struct sim_command off = { 0, 0.0, 0.0, -1 }, go = { 3, 0.0, 0.0, -1 };
    struct sim_command brake = { 0, 0.0, 1.0, -1 };
    double v, coast_v;
    int step = 1;

    (void)state;
    fixture_config("testbed.deck", &c);
    s = schedule_of(&c);
    assert_int_equal(sim_create(&c, s, &sim), SIM_OK);
    for (int i = 0; i < 8; i++)
        assert_int_equal(sim_step(sim, 0.125, &off, &r), SIM_OK);
    ENSURE_NEAR(r.speed_kmh, 0.0, 0.0);
    ENSURE_NEAR(r.battery_a, 0.0, 0.0);
    v = 0.0;
    for (int i = 0; i < 40; i++) {
        assert_int_equal(sim_step(sim, 0.125, &go, &r), SIM_OK);
        assert_true(r.speed_kmh > v);
        /* At rest every step above the first would pass the motor's 400 A
         * (36 V over 0.049 ohm is 735 A): the stage holds the command back
         * (VSTEP's rule) until the back-EMF allows it. */
        if (i == 0)
            assert_int_equal(r.step, 1);
        assert_true(r.step >= step && r.step <= 3);
        assert_true(r.current_limited == (r.step < 3));
        if (i >= 8)
            assert_int_equal(r.step, 3);   /* within the first second */
        step = r.step;
        v = r.speed_kmh;
    }
    assert_true(v > 10.0);   /* 36 V in first and second gear: 13.5 km/h after 5 s */
    assert_true(r.battery_a > 0.0);
    for (int i = 0; i < 8; i++)
        assert_int_equal(sim_step(sim, 0.125, &off, &r), SIM_OK);
    coast_v = r.speed_kmh;
    assert_true(coast_v < v && coast_v > v - 2.0);   /* road load alone: a gentle slowing */
    for (int i = 0; i < 8; i++)
        assert_int_equal(sim_step(sim, 0.125, &brake, &r), SIM_OK);
    assert_true(r.speed_kmh < coast_v - 10.0 || r.speed_kmh == 0.0);
    for (int i = 0; i < 80; i++)
        assert_int_equal(sim_step(sim, 0.125, &brake, &r), SIM_OK);
    ENSURE_NEAR(r.speed_kmh, 0.0, 0.0);   /* the brake never reverses the car */
    sim_free(sim);
    sim_schedule_free(s);
}

/* The probe the microcomputer builds its table from: coasting from 50 km/h
 * it gives the road load's deceleration by hand (Eq 1-7 in 4th gear: the
 * motor would turn 1405 rpm there, under the 1500 rpm upshift, and 2012 in
 * 3rd); more steps give more acceleration; and the sim is left as it was,
 * to the bit. */
static void probe_accel(void **state)
{
    struct sim_config c;
    struct sim_schedule *s;
    struct sim *a, *b;
    struct sim_record ra, rb;
    struct sim_command off = { 0, 0.0, 0.0, -1 }, go = { 2, 0.0, 0.0, -1 };
    double acc, last = -1e9, vm, v, mcf, f_r, f_d, want;

    (void)state;
    fixture_config("testbed-electric.deck", &c);
    s = schedule_of(&c);
    assert_int_equal(sim_create(&c, s, &a), SIM_OK);
    assert_int_equal(sim_create(&c, s, &b), SIM_OK);
    vm = sim_test_mass_kg(a);
    v = 50.0 / 3.6;
    mcf = 1.02 + 0.000294 * pow(4.13 * 0.88 / 0.343, 2.0);
    f_r = (0.0105 + 2.09e-7 * pow(v, 2.8)) * vm * 9.81;
    f_d = 176.4 / (273.0 + 27.0) * v * v * 1.80 * 0.42;
    want = -(f_r + f_d) / (vm * mcf) * 3.6;   /* km/h per s, about -0.5 */
    assert_int_equal(sim_probe_accel(a, 50.0, &off, 0.125, &acc), SIM_OK);
    ENSURE_NEAR(acc, want, 0.01 * fabs(want));
    for (int k = 1; k <= 5; k++) {
        struct sim_command step = { k, 0.0, 0.0, -1 };

        assert_int_equal(sim_probe_accel(a, 30.0, &step, 0.125, &acc), SIM_OK);
        assert_true(acc > last);
        last = acc;
    }
    /* A step past the top is the top. */
    assert_int_equal(sim_probe_accel(a, 30.0, &(struct sim_command){ 9, 0.0, 0.0, -1 }, 0.125,
                                     &acc), SIM_OK);
    ENSURE_NEAR(acc, last, 0.0);
    /* From rest the stage starts on its first step whatever is asked. */
    assert_int_equal(sim_probe_accel(a, 0.0, &go, 0.125, &acc), SIM_OK);
    assert_int_equal(sim_probe_accel(a, 0.0, &(struct sim_command){ 1, 0.0, 0.0, -1 }, 0.125,
                                     &last), SIM_OK);
    ENSURE_NEAR(acc, last, 0.0);
    sim_free(a);
    sim_free(b);
    /* On a grade in a wind, probing on the level and in still air leaves the
     * drive as it was. */
    c.env.grade_pct = 2.0;
    c.env.headwind_kmh = 10.0;
    assert_int_equal(sim_create(&c, s, &a), SIM_OK);
    assert_int_equal(sim_create(&c, s, &b), SIM_OK);
    for (int i = 0; i < 80; i++) {
        if (i % 10 == 5)
            assert_int_equal(sim_probe_accel(a, 10.0 * i / 8.0, &off, 0.125, &acc), SIM_OK);
        assert_int_equal(sim_step(a, 0.125, &go, &ra), SIM_OK);
        assert_int_equal(sim_step(b, 0.125, &go, &rb), SIM_OK);
        ENSURE_NEAR(ra.speed_kmh, rb.speed_kmh, 0.0);
        ENSURE_NEAR(ra.armature_a, rb.armature_a, 0.0);
        ENSURE_NEAR(ra.f_roll_n, rb.f_roll_n, 0.0);
        ENSURE_NEAR(ra.f_air_n, rb.f_air_n, 0.0);
        ENSURE_NEAR(ra.discharge_pct, rb.discharge_pct, 0.0);
        assert_int_equal(ra.gear, rb.gear);
        assert_int_equal(ra.step, rb.step);
    }
    assert_true(ra.speed_kmh > 5.0);   /* the comparison was of a car on the move */
    sim_free(a);
    sim_free(b);
    sim_schedule_free(s);
}

/* The hybrid's clutch: held in, the engine adds its power at the top step. */
static void forward_clutch(void **state)
{
    struct sim_config c;
    struct sim_schedule *s;
    struct sim *a, *b;
    struct sim_record ra, rb;
    struct sim_command top_in = { 5, 0.0, 0.0, 1 }, top_out = { 5, 0.0, 0.0, 0 };

    (void)state;
    fixture_config("testbed.deck", &c);
    s = schedule_of(&c);
    assert_int_equal(sim_create(&c, s, &a), SIM_OK);
    assert_int_equal(sim_create(&c, s, &b), SIM_OK);
    for (int i = 0; i < 120; i++) {
        assert_int_equal(sim_step(a, 0.125, &top_in, &ra), SIM_OK);
        assert_int_equal(sim_step(b, 0.125, &top_out, &rb), SIM_OK);
    }
    assert_true(ra.engine_engaged && ra.engine_kw > 0.0);
    assert_false(rb.engine_engaged);
    ENSURE_NEAR(rb.engine_kw, 0.0, 0.0);
    assert_true(ra.speed_kmh > rb.speed_kmh);
    sim_free(a);
    sim_free(b);
    sim_schedule_free(s);
}

/* J227a: the coast draws nothing and slows the car by road load alone; the
 * brake segment brings it to rest at the segment's end. */
static void j227a_phases(void **state)
{
    struct sim_config c;
    struct sim_schedule *s;
    struct capture cap = { 0 };
    struct sim_totals t;

    (void)state;
    fixture_config("testbed.deck", &c);
    c.schedule.cycle = SIM_CYCLE_J227A_D;
    s = schedule_of(&c);
    run(&c, s, 1.0, NULL, keep, &cap, &t);
    for (size_t i = 0; i < cap.n; i++) {
        const struct sim_record *r = &cap.r[i];

        if (r->phase == SIM_PHASE_COAST) {
            ENSURE_NEAR(r->motor_kw, 0.0, 0.0);
            ENSURE_NEAR(r->deviation_kmh, 0.0, 0.0);
            assert_true(r->speed_kmh < cap.r[i - 1].speed_kmh);
        }
        if (r->t_s == 97.0)
            ENSURE_NEAR(r->speed_kmh, 0.0, 1e-9);
    }
    free(cap.r);
    sim_schedule_free(s);
}

/* The design option (docs/design.md §8) on testbed-design.deck converges, and its
 * final vehicle, evaluated over the same schedule, keeps within both limits. */
static void design_converges(void **state)
{
    struct sim_config c, final;
    struct sim_schedule *s;
    struct sim_totals t, check;

    (void)state;
    fixture_config("testbed-design.deck", &c);
    s = schedule_of(&c);
    assert_int_equal(sim_design(&c, s, 1.0, NULL, NULL, &final, &t), SIM_OK);
    assert_true(final.battery.mass_kg > c.battery.mass_kg);
    assert_true(final.motor.rated_kw > c.motor.rated_kw);
    /* Eq 38-39 held: k* R_a R_f and the current limit kept their products. */
    ENSURE_REL(final.motor.k_star * final.motor.rated_kw, c.motor.k_star * c.motor.rated_kw, 1e-9);
    ENSURE_REL(final.motor.max_current_a / final.motor.rated_kw,
               c.motor.max_current_a / c.motor.rated_kw, 1e-9);
    /* Eq 58: the source resistances scale inversely with the battery mass. */
    ENSURE_REL(final.ctl.resistances_ohm[4] * final.battery.mass_kg,
               c.ctl.resistances_ohm[4] * c.battery.mass_kg, 1e-9);
    final.program.option = SIM_PROGRAM_EVALUATE;
    run(&final, s, 1.0, NULL, NULL, NULL, &check);
    assert_int_equal(check.end, SIM_END_SCHEDULE);
    assert_true(check.discharge_pct <= c.program.max_discharge_pct);
    assert_true(check.max_behind_kmh <= c.program.max_deviation_kmh);
    sim_schedule_free(s);
}

/* The energy of a car of today (docs/design.md §17): the Model 3 up to 80
 * km/h and held there, no braking.  What its cells give is the wheels'
 * energy (integrated here from the records) and every loss on the way: the
 * reducer's (3 % of the motor's output), the motor's (its input less its
 * output), the inverter's, the pack's own and the auxiliaries', within
 * 0.1 %; the wall gives the cells' energy through the charger. */
struct wheel_sum {
    double kwh, last_t;
};

static void add_wheels(void *ctx, const struct sim_record *r)
{
    struct wheel_sum *w = ctx;

    w->kwh += r->wheel_kw * (r->t_s - w->last_t) / 3600.0;
    w->last_t = r->t_s;
}

static void modern_energy_conserved(void **state)
{
    struct sim_config c;
    struct sim_schedule *sched;
    struct sim_diags d = { .file = "t" };
    struct sim *s;
    struct sim_totals t;
    struct wheel_sum w = { 0.0, 0.0 };
    double out, parts;

    (void)state;
    fixture_config("tesla-model3-rwd-2022.deck", &c);
    c.schedule.cycle = SIM_CYCLE_CRUISE;
    c.schedule.cruise_kmh = 80.0;
    c.schedule.cruise_s = 600.0;
    assert_int_equal(sim_schedule_make(&c.schedule, c.program.compat, &sched, &d), SIM_OK);
    assert_int_equal(sim_create(&c, sched, &s), SIM_OK);
    assert_int_equal(sim_drive(s, NULL, 1.0, add_wheels, &w), SIM_OK);
    sim_get_totals(s, &t);
    assert_true(t.regen_pack_kwh == 0.0 && t.aux_kwh > 0.0);
    ENSURE_REL(t.aux_kwh, 0.3 * 600.0 / 3600.0, 1e-9);
    ENSURE_REL(w.kwh, t.motor_kwh * 0.97, 1e-3);
    out = t.battery_chemical_kwh;
    parts = w.kwh + 0.03 * t.motor_kwh + (t.motor_input_kwh - t.motor_kwh)
            + t.controller_loss_kwh + t.battery_loss_kwh + t.aux_kwh;
    ENSURE_REL(out, parts, 1e-3);
    assert_true(t.motor_input_kwh > t.motor_kwh && t.controller_loss_kwh > 0.0
                && t.battery_loss_kwh > 0.0);
    assert_true(t.reports_wall);
    ENSURE_REL(t.wall_kwh, out / 0.89, 1e-12);
    sim_free(s);
    sim_schedule_free(sched);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(distance_is_integral),
        cmocka_unit_test(assert_hook),
        cmocka_unit_test(fuds_met),
        cmocka_unit_test(fuds_met_judged),
        cmocka_unit_test(energy_balance),
        cmocka_unit_test(discharge_monotone),
        cmocka_unit_test(ends_where_the_pack_does),
        cmocka_unit_test(all_zero_schedule),
        cmocka_unit_test(time_step),
        cmocka_unit_test(listing_stepping),
        cmocka_unit_test(cost_basis),
        cmocka_unit_test(deterministic),
        cmocka_unit_test(forward_commands),
        cmocka_unit_test(forward_clutch),
        cmocka_unit_test(probe_accel),
        cmocka_unit_test(j227a_phases),
        cmocka_unit_test(design_converges),
        cmocka_unit_test(modern_energy_conserved),
    };

    return RUN_TESTS(tests);
}
