/*
 * test_kinds.c - the tables of component kinds (docs/style.md "A new
 * component kind"): each table's rows and look-ups, the man page's lists,
 * and each kind's operations against values worked by hand from the
 * report's equations.
 */
#include "ensure.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "battery.h"
#include "deck_keys.h"
#include "fixtures.h"
#include "motor.h"
#include "powertrain.h"
#include "stage.h"
#include "transmission.h"

/* What every table's rows share, whatever their struct. */
struct row {
    const char *word, *title, *description;
    int card_code;
    const void *ops;
};

#define MAX_ROWS 16

/* A table's rows read through its sim_X_kind_at. */
static int motor_rows(struct row *r)
{
    int n = 0;

    for (const struct sim_motor_kind *k; (k = sim_motor_kind_at((size_t)n)) != NULL; n++)
        r[n] = (struct row){ k->word, k->title, k->description, k->card_code, k->ops };
    return n;
}

static int stage_rows(struct row *r)
{
    int n = 0;

    for (const struct sim_stage_kind *k; (k = sim_stage_kind_at((size_t)n)) != NULL; n++)
        r[n] = (struct row){ k->word, k->title, k->description, k->card_code, k->ops };
    return n;
}

static int transmission_rows(struct row *r)
{
    int n = 0;

    for (const struct sim_transmission_kind *k; (k = sim_transmission_kind_at((size_t)n)) != NULL;
         n++)
        r[n] = (struct row){ k->word, k->title, k->description, k->card_code, k->ops };
    return n;
}

static int battery_rows(struct row *r)
{
    int n = 0;

    for (const struct sim_battery_kind *k; (k = sim_battery_kind_at((size_t)n)) != NULL; n++)
        r[n] = (struct row){ k->word, k->title, k->description, k->card_code, k->ops };
    return n;
}

/* Words unique in any case, and every description there. */
static void rows_sound(const struct row *r, int n)
{
    assert_true(n >= 1 && n <= MAX_ROWS);
    for (int i = 0; i < n; i++) {
        assert_non_null(r[i].ops);
        assert_true(r[i].word[0] != '\0' && r[i].title[0] != '\0');
        assert_true(strlen(r[i].description) > 10);
        for (int j = 0; j < i; j++) {
            assert_true(strcasecmp(r[i].word, r[j].word) != 0);
            assert_true(r[i].card_code < 0 || r[i].card_code != r[j].card_code);
        }
    }
}

/* The word in capitals, as a deck may write it. */
static const char *capitals(const char *word, char *buf, size_t n)
{
    size_t i;

    for (i = 0; word[i] != '\0' && i + 1 < n; i++)
        buf[i] = (char)(word[i] >= 'a' && word[i] <= 'z' ? word[i] - 'a' + 'A' : word[i]);
    buf[i] = '\0';
    return buf;
}

static void motor_table(void **state)
{
    struct row r[MAX_ROWS];
    int n = motor_rows(r);
    char up[64];

    (void)state;
    rows_sound(r, n);
    assert_null(sim_motor_kind_at((size_t)n));
    assert_null(sim_motor_kind_find("no-such-motor"));
    for (int i = 0; i < n; i++) {
        const struct sim_motor_kind *k = sim_motor_kind_at((size_t)i);
        const struct motor_dc_ops *o = k->ops->dc;
        const struct motor_pm_ops *pm = k->ops->pm;

        assert_ptr_equal(sim_motor_kind_find(k->word), k);
        assert_ptr_equal(sim_motor_kind_find(capitals(k->word, up, sizeof up)), k);
        if (k->card_code >= 0)
            assert_ptr_equal(sim_motor_kind_card(k->card_code), k);
        assert_true(k->ops->check && k->ops->build && k->ops->mass_kg && k->summary && k->report);
        /* A kind is one machine: a DC one (the step switch and the chopper
         * drive it) or a synchronous one (an inverter drives it), each
         * group of its operations whole. */
        assert_true((o != NULL) != (pm != NULL));
        if (pm != NULL) {
            assert_true(pm->torque_max_nm && pm->loss_w);
            assert_int_equal(k->ops->keys, WHEN_PM);
            continue;
        }
        assert_int_equal(k->ops->keys, WHEN_DC);
        assert_true(o->at_voltage && o->voltage_for_current && o->supply_conductance
                    && o->vchop_demand && o->vchop_at && o->vchop_point);
        assert_true(o->step_point && o->step_bound_w && o->step_select
                    && o->chopper_at_voltage && o->chopper_for_power && o->chopper_listing);
        assert_true(o->step_min_rpm >= 0.0);
    }
    /* The card deck's MTYP: 0 shunt, 1 series. */
    assert_string_equal(sim_motor_kind_card(0)->word, "shunt");
    assert_string_equal(sim_motor_kind_card(1)->word, "series");
    assert_null(sim_motor_kind_card(7));
}

static void stage_table(void **state)
{
    struct row r[MAX_ROWS];
    int n = stage_rows(r);
    char up[64];

    (void)state;
    rows_sound(r, n);
    assert_null(sim_stage_kind_at((size_t)n));
    assert_null(sim_stage_kind_find("no-such-stage"));
    for (int i = 0; i < n; i++) {
        const struct sim_stage_kind *k = sim_stage_kind_at((size_t)i);
        const struct sim_stage_ops *o = k->ops;

        assert_ptr_equal(sim_stage_kind_find(capitals(k->word, up, sizeof up)), k);
        if (k->card_code >= 0)
            assert_ptr_equal(sim_stage_kind_card(k->card_code), k);
        assert_true(k->summary && k->report && k->brief && k->gauge && k->dwell_s >= 0.0);
        /* A continuous stage's pedal has notches, at most the dashboard's 20. */
        assert_true(k->pedal_notches >= 0 && k->pedal_notches <= 20);
        assert_true(o->steps && o->pack_ohm && o->pack_ohm_now && o->max_motor_v && o->backward
                    && o->forward && o->at_most && o->command_within && o->hold_stands
                    && o->listing_pack_a && o->losses_w);
        /* Each kind's own keys are read under a condition of its own. */
        for (int j = 0; j < i; j++)
            assert_int_not_equal(sim_stage_kind_at((size_t)j)->ops->keys, o->keys);
    }
    /* The chopper's pedal in 5 % of its voltage, the inverter's in 10 % of the torque. */
    assert_int_equal(stage_chopper_kind.pedal_notches, 20);
    assert_int_equal(sim_stage_kind_find("inverter")->pedal_notches, 10);
    /* The card deck's CTYP: 1 step, 2 chopper. */
    assert_ptr_equal(sim_stage_kind_card(1), &stage_step_kind);
    assert_ptr_equal(sim_stage_kind_card(2), &stage_chopper_kind);
}

static void transmission_table(void **state)
{
    struct row r[MAX_ROWS];
    int n = transmission_rows(r);
    char up[64];

    (void)state;
    rows_sound(r, n);
    assert_null(sim_transmission_kind_at((size_t)n));
    assert_null(sim_transmission_kind_find("no-such-gearbox"));
    for (int i = 0; i < n; i++) {
        const struct sim_transmission_kind *k = sim_transmission_kind_at((size_t)i);
        const struct sim_transmission_ops *o = k->ops;

        assert_ptr_equal(sim_transmission_kind_find(capitals(k->word, up, sizeof up)), k);
        if (k->card_code >= 0)
            assert_ptr_equal(sim_transmission_kind_card(k->card_code), k);
        assert_true(k->summary && k->report && k->gear_text);
        assert_true(o->gears && o->check && o->build && o->gear_for && o->motor_rpm
                    && o->drivetrain && o->gear_shown);
        for (int j = 0; j < i; j++)
            assert_int_not_equal(sim_transmission_kind_at((size_t)j)->ops->keys, o->keys);
    }
    /* The card deck's IS: 0 a CVT, more a gearbox. */
    assert_string_equal(sim_transmission_kind_card(0)->word, "cvt");
    assert_string_equal(sim_transmission_kind_card(1)->word, "gears");
}

static void battery_table(void **state)
{
    struct row r[MAX_ROWS];
    int n = battery_rows(r);

    (void)state;
    rows_sound(r, n);
    assert_null(sim_battery_kind_at((size_t)n));
    assert_null(sim_battery_kind_find("no-such-cell"));
    for (int i = 0; i < n; i++) {
        const struct sim_battery_kind *k = sim_battery_kind_at((size_t)i);
        const struct sim_battery_ops *o = k->ops;

        assert_ptr_equal(sim_battery_kind_find(k->word), k);
        assert_true(o->open_circuit_v && o->reckoned_a && o->discharge && o->resistance_factor
                    && o->summary);
    }
}

/* A new configuration names each table's first row; a deck may name
 * another in any case, and a word of none is refused with the table's list. */
static void decks_name_rows(void **state)
{
    struct sim_config c;
    struct sim_diags d = { .file = "t" };

    (void)state;
    sim_config_default(&c);
    assert_ptr_equal(c.motor.kind, sim_motor_kind_at(0));
    assert_ptr_equal(c.ctl.kind, sim_stage_kind_at(0));
    assert_ptr_equal(c.trans.kind, sim_transmission_kind_at(0));
    assert_ptr_equal(c.battery.kind, sim_battery_kind_at(0));
    assert_int_equal(sim_deck_set(&c, "motor", "type", "SHUNT", &d), SIM_OK);
    assert_string_equal(c.motor.kind->word, "shunt");
    assert_int_equal(sim_deck_set(&c, "controller", "type", "pm", &d), SIM_EDECK);
    assert_non_null(strstr(d.d[0].text, "expected one of: step, chopper, inverter; got 'pm'"));
    assert_int_equal(sim_deck_set(&c, "battery", "type", "lead-acid", &d), SIM_OK);
    assert_ptr_equal(c.battery.kind, sim_battery_kind_find("lead-acid"));
}

/* The man page's line as plain text: roff's dashes as the C's. */
static void plain(const char *line, size_t len, char *out, size_t n)
{
    size_t k = 0;

    for (size_t i = 0; i < len && k + 1 < n; i++) {
        if (strncmp(line + i, "\\(en", 4) == 0) {
            out[k++] = '-';
            i += 3;
        } else {
            out[k++] = line[i];
        }
    }
    out[k] = '\0';
}

static void man_lists(const char *text, const char *section, const struct row *r, int n)
{
    char heading[64], expect[400], got[400];
    const char *sec, *p, *end;
    int i = 0;

    snprintf(heading, sizeof heading, ".SH \"[%s]\"", section);
    sec = strstr(text, heading);
    assert_non_null(sec);
    p = strstr(sec, "\n.B type\n");
    assert_non_null(p);
    p = strstr(p, "\n.RS\n");
    end = p != NULL ? strstr(p, "\n.RE\n") : NULL;
    assert_non_null(end);
    while ((p = strstr(p, "\n.TP\n.B ")) != NULL && p < end) {
        const char *word = p + 8, *eol = strchr(word, '\n'), *desc = eol + 1;
        const char *deol = strchr(desc, '\n');

        if (i >= n)
            fail_msg("[%s] type lists %.*s, which no kind is", section, (int)(eol - word), word);
        if ((size_t)(eol - word) != strlen(r[i].word) || strncmp(word, r[i].word, strlen(r[i].word)))
            fail_msg("[%s] type lists %.*s where the table has %s", section, (int)(eol - word),
                     word, r[i].word);
        snprintf(expect, sizeof expect, "%c%s.", r[i].description[0] - 'a' + 'A',
                 r[i].description + 1);
        plain(desc, (size_t)(deol - desc), got, sizeof got);
        if (strcmp(got, expect) != 0)
            fail_msg("[%s] type %s: the man page says \"%s\", the table \"%s\"", section,
                     r[i].word, got, expect);
        p = deol;
        i++;
    }
    if (i != n)
        fail_msg("[%s] type lists %d kinds, the table has %d", section, i, n);
}

/* A condition on a kind's keys is the kind's to answer, whatever its keys
 * hold: a gearbox whose ratios are refused still takes the engine's gear. */
static void conditions_answered_by_kinds(void **state)
{
    const struct sim_builtin *b = sim_builtin_find("testbed.deck");
    const char *ratios = "gear_ratios = 3.80 2.06 1.26 0.88";
    char text[8192];
    const char *at;
    struct sim_config c;
    struct sim_diags d = { .file = "t" };

    (void)state;
    assert_non_null(b);
    at = strstr(b->text, ratios);
    assert_non_null(at);
    /* Nine ratios, one more than a gearbox may have. */
    snprintf(text, sizeof text, "%.*sgear_ratios = 5 4 3 2 1 0.9 0.8 0.7 0.6%s",
             (int)(at - b->text), b->text, at + strlen(ratios));
    sim_config_default(&c);
    assert_int_equal(sim_deck_parse(text, strlen(text), &c, &d), SIM_EDECK);
    assert_int_equal(d.count, 1);
    assert_string_equal(d.d[0].key, "gear_ratios");
}

/* evsim-deck(5) lists under each section's `type` exactly its table's
 * words, in the table's order, each with the table's description. */
static void man_page_lists_the_tables(void **state)
{
    struct row r[MAX_ROWS];
    char *text = fixture_source_text("man/evsim-deck.5");

    (void)state;
    man_lists(text, "transmission", r, transmission_rows(r));
    man_lists(text, "motor", r, motor_rows(r));
    man_lists(text, "controller", r, stage_rows(r));
    man_lists(text, "battery", r, battery_rows(r));
    free(text);
}

/* A motor of round constants, its kind's. */
static struct motor_model hand_motor(const char *word, double k_star, double r_a, double r_f)
{
    struct motor_model m = { 0 };

    m.dc = sim_motor_kind_find(word)->ops->dc;
    m.k_star = k_star;
    m.r_a = r_a;
    m.r_f = r_f;
    m.rated_w = 10000.0;
    m.max_current_a = 400.0;
    return m;
}

/* Eq 32-33 at C = n k* = 1000 * 1e-4 = 0.1 ohm, R_a + R_f = 0.03 ohm: 65 V
 * drives 65 / 0.13 = 500 A through both windings, E_a I_a = 0.1 * 500^2 =
 * 25 kW of 65 * 500 = 32.5 kW in. */
static void series_ops(void **state)
{
    struct motor_model m = hand_motor("series", 1e-4, 0.01, 0.02);
    struct motor_point pt;
    struct motor_vchop q;

    (void)state;
    m.dc->at_voltage(&m, 1000.0, 65.0, &pt);
    ENSURE_NEAR(pt.i_a, 500.0, 1e-9);
    ENSURE_NEAR(pt.i_f, 500.0, 1e-9);
    ENSURE_NEAR(pt.i_supply, 500.0, 1e-9);
    ENSURE_NEAR(pt.ea_ia_w, 25000.0, 1e-6);
    ENSURE_NEAR(pt.p_in_w, 32500.0, 1e-6);
    ENSURE_NEAR(m.dc->voltage_for_current(&m, 1000.0, 500.0), 65.0, 1e-9);
    ENSURE_NEAR(m.dc->supply_conductance(&m, 1000.0), 1.0 / 0.13, 1e-9);
    ENSURE_NEAR(m.dc->step_min_rpm, 0.0, 0.0);
    /* VCHOP at rest: no root, and not for the voltage. */
    assert_false(m.dc->vchop_demand(&m, 0.0, 0.01, 20000.0, 0.8, &q));
    assert_false(q.voltage_bound);
    /* 20 kW at 80 %: E_a I_a = max(20000, 20000 * 0.1 / (0.8 * 0.13)) = 20 kW,
     * I_a = sqrt(20000 / 0.1) = 447.214 A, V = I (0.01 + 1.03 * 0.13) + 1.5 =
     * 65.854 V, and 400 A needs 400 * 0.1439 + 1.5 = 59.06 V. */
    assert_true(m.dc->vchop_demand(&m, 1000.0, 0.01, 20000.0, 0.8, &q));
    ENSURE_NEAR(q.e, 20000.0, 1e-9);
    ENSURE_NEAR(q.i, 447.2135955, 1e-6);
    ENSURE_NEAR(q.v, 65.85403639, 1e-6);
    ENSURE_NEAR(q.vmax, 59.06, 1e-9);
    /* Its point: V_M = I (R + C) = 58.138 V, P_in = E + I^2 R = 20000 + 200000 * 0.03. */
    m.dc->vchop_point(&m, 1000.0, &q, &pt);
    ENSURE_NEAR(pt.v, 58.13776741, 1e-6);
    ENSURE_NEAR(pt.p_in_w, 26000.0, 1e-6);
    /* Held to 59.06 V: I = 57.56 / 0.1439 = 400 A. */
    q.v = q.vmax;
    m.dc->vchop_at(&m, 1000.0, 0.01, &q);
    ENSURE_NEAR(q.i, 400.0, 1e-9);
    ENSURE_NEAR(q.e, 16000.0, 1e-6);
}

/* Problems a kind's check tells, gathered. */
struct told {
    int n;
    char key[4][40];
};

static void tell(void *ctx, const char *key, const char *text)
{
    struct told *t = ctx;

    assert_true(text[0] != '\0');
    if (t->n < 4)
        snprintf(t->key[t->n++], sizeof t->key[0], "%s", key);
}

/* Eq 35-37 at C = 1000 * 0.005 = 5 ohm, R_a 0.05, R_f 10 ohm: 100 V puts
 * 10 A through the field and 100 (1 - 0.5) / 0.05 = 1000 A through the
 * armature, E_a I_a = 5 * 10 * 1000 = 50 kW; past no-load (C >= R_f) none. */
static void shunt_ops(void **state)
{
    struct motor_model m = hand_motor("shunt", 0.005, 0.05, 10.0);
    const struct motor_dc_ops *o = m.dc;
    struct motor_point pt;
    struct motor_vchop q;
    struct sim_motor mc = { .kind = sim_motor_kind_find("shunt"), .k_star = 0.005,
                            .field_ohm = 10.0, .base_rpm = 2000.0 };
    struct told t = { 0 };

    (void)state;
    o->at_voltage(&m, 1000.0, 100.0, &pt);
    ENSURE_NEAR(pt.i_f, 10.0, 1e-9);
    ENSURE_NEAR(pt.i_a, 1000.0, 1e-9);
    ENSURE_NEAR(pt.i_supply, 1010.0, 1e-9);
    ENSURE_NEAR(pt.ea_ia_w, 50000.0, 1e-6);
    ENSURE_NEAR(pt.p_in_w, 101000.0, 1e-6);
    o->at_voltage(&m, 3000.0, 100.0, &pt);
    ENSURE_NEAR(pt.i_a, 0.0, 0.0);
    ENSURE_NEAR(o->voltage_for_current(&m, 1000.0, 1000.0), 100.0, 1e-9);
    assert_true(o->voltage_for_current(&m, 3000.0, 1.0) == HUGE_VAL);
    ENSURE_NEAR(o->supply_conductance(&m, 1000.0), 10.1, 1e-9);
    ENSURE_NEAR(o->supply_conductance(&m, 3000.0), 0.1, 1e-12);
    ENSURE_NEAR(o->step_min_rpm, CTL_SHUNT_MIN_RPM, 0.0);
    /* VCHOP: none past no-load, for the voltage; 10 kW at 1000 rpm needs
     * V = sqrt(10000 * 0.05 * 100 / (5 * 5)) = sqrt(2000) V. */
    assert_false(o->vchop_demand(&m, 3000.0, 0.0, 10000.0, 0.9, &q));
    assert_true(q.voltage_bound);
    assert_true(o->vchop_demand(&m, 1000.0, 0.0, 10000.0, 0.9, &q));
    ENSURE_NEAR(q.v, sqrt(2000.0), 1e-9);
    ENSURE_NEAR(q.vmax, 40.0, 1e-9);
    ENSURE_NEAR(q.i, 100000.0 / (sqrt(2000.0) * 5.0), 1e-9);
    /* At its base speed n k* = 10 ohm is not below R_f: told on k*. */
    mc.kind->ops->check(&mc, tell, &t);
    assert_int_equal(t.n, 1);
    assert_string_equal(t.key[0], "k_star_ohm_per_rpm");
    mc.base_rpm = 1000.0;
    t.n = 0;
    mc.kind->ops->check(&mc, tell, &t);
    assert_int_equal(t.n, 0);
}

/* The reference car's five steps (testbed.deck): 0.167 ... 1.0 of the pack,
 * 0.001 ... 0.036 ohm. */
static void step_ops(void **state)
{
    struct model m;
    const struct sim_stage_ops *o = stage_step_kind.ops;
    struct ctl_point pt = { 0 };
    struct pt_increment inc = { 0 };
    struct sim_command asked = { 0 }, out;
    double pack_w, stage_w;

    (void)state;
    fixture_model("testbed.deck", SIM_COMPAT_DEFAULT, &m);
    assert_ptr_equal(m.stage, o);
    assert_int_equal(o->steps(&m.cfg.ctl), 5);
    ENSURE_NEAR(o->pack_ohm(&m.cfg.ctl), 0.036, 1e-12);
    ENSURE_NEAR(o->max_motor_v(&m, 72.0), 72.0, 1e-12);
    pt.step = 1;
    pt.motor.i_a = 100.0;
    pt.motor.i_supply = 100.0;
    ENSURE_NEAR(o->listing_pack_a(&m, &pt), 33.3, 1e-9);
    o->losses_w(&m, &pt, 33.3, &pack_w, &stage_w);
    ENSURE_NEAR(pack_w, 1e4 * m.steps.r_src[1], 1e-9);
    ENSURE_NEAR(stage_w, 0.0, 0.0);
    assert_false(o->at_most(&m, &pt));
    pt.step = 4;
    assert_true(o->at_most(&m, &pt));
    /* A command is held to off ... the top, and at 80 km/h in top gear no
     * step passes the current limit. */
    inc.m = &m;
    inc.vb0 = 72.0;
    inc.v0_ms = 80.0 / 3.6;
    inc.hold_gear = 3;
    asked.step = -2;
    assert_false(o->command_within(&inc, &asked, &out));
    assert_int_equal(out.step, 0);
    asked.step = 9;
    assert_false(o->command_within(&inc, &asked, &out));
    assert_int_equal(out.step, 5);
    /* From rest the top steps would draw far past its 400 A: held back. */
    inc.v0_ms = 0.0;
    inc.hold_gear = 0;
    assert_true(o->command_within(&inc, &asked, &out));
    assert_true(out.step >= 1 && out.step < 5);
    model_free(&m);
}

/* The chopper of testbed-chopper.deck: Eq 47 at rest, (72 - 1.5) / 1.03 V;
 * Eq 44-45's loss (1.5 + 0.03 V_M) I_M. */
static void chopper_ops(void **state)
{
    struct model m;
    const struct sim_stage_ops *o = stage_chopper_kind.ops;
    struct ctl_point pt = { 0 };
    struct sim_command asked = { 3, 40.0, 0.5, 1 }, out;
    struct pt_trial t = { 0 };
    struct pt_increment inc = { 0 };
    double pack_w, stage_w;

    (void)state;
    fixture_model("testbed-chopper.deck", SIM_COMPAT_DEFAULT, &m);
    assert_ptr_equal(m.stage, o);
    assert_int_equal(o->steps(&m.cfg.ctl), 0);
    ENSURE_NEAR(o->max_motor_v(&m, 72.0), 70.5 / 1.03, 1e-12);
    pt.step = -1;
    pt.motor.v = 50.0;
    pt.motor.i_a = 100.0;
    pt.motor.i_supply = 120.0;
    ENSURE_NEAR(o->listing_pack_a(&m, &pt), 100.0, 0.0);
    o->losses_w(&m, &pt, 90.0, &pack_w, &stage_w);
    ENSURE_NEAR(pack_w, 8100.0 * m.chopper_r_ohm, 1e-9);
    ENSURE_NEAR(stage_w, 3.0 * 120.0, 1e-9);
    assert_false(o->at_most(&m, &pt));
    pt.voltage_limited = true;
    assert_true(o->at_most(&m, &pt));
    inc.m = &m;
    assert_false(o->command_within(&inc, &asked, &out));
    ENSURE_NEAR(out.motor_v, 40.0, 0.0);
    assert_true(o->hold_stands(&inc, &t, true));
    model_free(&m);
}

/* A 1 s increment from v0_ms on a level road in still air, from first gear,
 * nothing held. */
static struct pt_increment steady_from(struct model *m, double v0_ms)
{
    struct pt_increment inc = { 0 };

    inc.m = m;
    inc.v0_ms = v0_ms;
    inc.dt_s = 1.0;
    inc.way = roadload_level;
    inc.hold_gear = -1;
    inc.hold_step = -1;
    return inc;
}

/* The reference gearbox: 3.80 2.06 1.26 0.88, axle 4.13 (testbed.deck); PTRSPD
 * n = v 9.549 / r AR GR, 1149.8 rpm per unit of ratio at 10 m/s on r = 0.343 m:
 * 4369 and 2369 rpm in first and second are past the 1500 rpm upshift, 1449 in
 * third is not.  Eq 26 there at PSPD_T = PSPD 1.26 / 0.88 (top gear). */
static void gearbox_ops(void **state)
{
    struct model m;
    const struct sim_transmission_ops *o;
    const struct sim_vehicle *v;
    struct sim_transmission bad;
    struct told t = { 0 };
    struct pt_increment inc;
    struct pt_trial tr = { 0 };
    double pspd, pp;

    (void)state;
    fixture_model("testbed.deck", SIM_COMPAT_DEFAULT, &m);
    o = m.trans;
    v = &m.cfg.vehicle;
    assert_int_equal(o->gears(&m.cfg.trans), 4);
    assert_int_equal(sim_transmission_gears(&m.cfg), 4);
    assert_int_equal(o->gear_shown(2), 3);
    ENSURE_NEAR(o->motor_rpm(&m, 10.0, 0), 10.0 * 9.549 / v->rolling_radius_m * v->axle_ratio * 3.80,
                1e-9);
    bad = m.cfg.trans;
    o->check(&bad, tell, &t);
    assert_int_equal(t.n, 0);
    bad.ratios[2] = 2.5;   /* above second gear's */
    bad.upshift_rpm = bad.downshift_rpm;
    o->check(&bad, tell, &t);
    assert_int_equal(t.n, 2);
    assert_string_equal(t.key[0], "gear_ratios");
    assert_string_equal(t.key[1], "upshift_rpm");
    /* A trial at a steady 10 m/s from first gear, free to shift. */
    inc = steady_from(&m, 10.0);
    o->drivetrain(&inc, 36.0, &tr);
    assert_int_equal(tr.gear, 2);
    ENSURE_NEAR(tr.vbar_ms, 10.0, 1e-12);
    ENSURE_NEAR(tr.rpm, 10.0 * 9.549 / 0.343 * 4.13 * 1.26, 1e-9);
    ENSURE_NEAR(tr.mcf, roadload_mcf(4.13, 1.26, 0.343), 1e-12);
    pspd = 36.0 / 112.0 * 100.0;
    pp = tr.demand_w / m.pmax_w * 100.0;
    assert_true(tr.demand_w > 0.0);
    ENSURE_NEAR(tr.eta_a, trans_axle_eff_pct(pspd, pp), 1e-9);
    ENSURE_NEAR(tr.eta_t,
                trans_gearbox_eff_pct(trans_gear_factor(1.26, false), pspd * 1.26 / 0.88, pp),
                1e-9);
    ENSURE_NEAR(tr.p_req_w, tr.demand_w / (tr.eta_a / 100.0) / (tr.eta_t / 100.0), 1e-9);
    model_free(&m);
}

/* The reference car with a single-speed reducer of 9.0 in place of its
 * gearbox and axle (axle_ratio 1): n = 10 * 9.549 / 0.343 * 9.0 = 2505.5
 * rpm at 10 m/s; no axle fit (100 %), the reducer's 97 %, and the
 * rotating-mass factor 1.02 unless given.  At a steady 10 m/s the shaft
 * power is the road load's over 0.97, and the torque at the motor is the
 * wheels' torque F r over the ratio and the efficiency. */
static void reducer_ops(void **state)
{
    struct sim_config c;
    struct model m;
    const struct sim_transmission_ops *o;
    struct pt_increment inc;
    struct pt_trial tr = { 0 };
    double wheel_nm, motor_nm;

    (void)state;
    fixture_config("testbed.deck", &c);
    c.hybrid.present = false;
    c.trans.kind = sim_transmission_kind_find("single");
    assert_non_null(c.trans.kind);
    c.trans.single_ratio = 9.0;
    c.vehicle.axle_ratio = 1.0;
    assert_int_equal(model_build(&m, &c), SIM_OK);
    o = m.trans;
    assert_int_equal(o->gears(&m.cfg.trans), 1);
    assert_int_equal(sim_transmission_gears(&m.cfg), 1);
    assert_int_equal(o->gear_shown(0), 1);
    ENSURE_NEAR(o->motor_rpm(&m, 10.0, 0), 10.0 * 9.549 / 0.343 * 9.0, 1e-9);
    inc = steady_from(&m, 10.0);
    assert_int_equal(o->gear_for(&inc, 0, 10.0), 0);
    o->drivetrain(&inc, 36.0, &tr);
    assert_int_equal(tr.gear, 0);
    ENSURE_NEAR(tr.mcf, 1.02, 0.0);
    ENSURE_NEAR(tr.rpm, 2505.5, 0.1);
    ENSURE_NEAR(tr.eta_a, 100.0, 0.0);
    ENSURE_NEAR(tr.eta_t, 97.0, 0.0);
    assert_true(tr.demand_w > 0.0);
    ENSURE_NEAR(tr.p_req_w, tr.demand_w / 0.97, 1e-9);
    /* The reducer's torque: P / omega at the motor is F r / (ratio eta). */
    wheel_nm = tr.rl.total_n * 0.343;
    motor_nm = tr.p_req_w / (tr.rpm / 9.549);
    ENSURE_REL(motor_nm, wheel_nm / 9.0 / 0.97, 1e-9);
    /* Decelerating, what reaches the motor is the wheels' power through 97 %. */
    o->drivetrain(&inc, 30.0, &tr);
    assert_true(tr.demand_w < 0.0);
    ENSURE_NEAR(tr.regen_w, -tr.demand_w * 0.97, 1e-9);
    model_free(&m);
    /* A rotating-mass factor given is the inertia's. */
    c.trans.single_mass_factor = 1.05;
    assert_int_equal(model_build(&m, &c), SIM_OK);
    inc = steady_from(&m, 10.0);
    m.trans->drivetrain(&inc, 36.0, &tr);
    ENSURE_NEAR(tr.mcf, 1.05, 0.0);
    model_free(&m);
}

/* The CVT of shunt-chopper-cvt.deck holds the motor at its base speed, 3000
 * rpm, and accelerates only the wheels: Eq 19's 1.02. */
static void cvt_ops(void **state)
{
    struct model m;
    const struct sim_transmission_ops *o;
    struct pt_increment inc;
    struct pt_trial t = { 0 };
    struct sim_transmission bad;
    struct told told = { 0 };

    (void)state;
    fixture_model("shunt-chopper-cvt.deck", SIM_COMPAT_DEFAULT, &m);
    o = m.trans;
    assert_non_null(m.cvt_map);
    assert_int_equal(o->gears(&m.cfg.trans), 0);
    assert_int_equal(o->gear_shown(0), 0);
    ENSURE_NEAR(o->motor_rpm(&m, 25.0, 0), 3000.0, 0.0);
    inc = steady_from(&m, 25.0);
    assert_int_equal(o->gear_for(&inc, 0, 25.0), -1);
    o->drivetrain(&inc, 90.0, &t);
    assert_int_equal(t.gear, -1);
    ENSURE_NEAR(t.mcf, 1.02, 0.0);
    ENSURE_NEAR(t.rpm, 3000.0, 0.0);
    /* TRASEFF: its map at the drive shaft's share of base speed, entered with
     * the CVT's output (P / eta_A) as a share of its rating. */
    assert_true(t.demand_w > 0.0);
    ENSURE_NEAR(t.eta_t,
                trans_cvt_eff_pct(m.cvt_map,
                                  25.0 * 9.549 / m.cfg.vehicle.rolling_radius_m
                                      * m.cfg.vehicle.axle_ratio / 3000.0,
                                  t.demand_w / 1000.0 / (t.eta_a / 100.0)
                                      / m.cfg.trans.cvt_rated_kw * 100.0,
                                  m.motor.edges),
                1e-9);
    ENSURE_NEAR(t.p_req_w, t.demand_w / (t.eta_a / 100.0) / (t.eta_t / 100.0), 1e-9);
    bad = m.cfg.trans;
    bad.cvt_speed_ratios[1] = bad.cvt_speed_ratios[0];
    o->check(&bad, tell, &told);
    assert_int_equal(told.n, 1);
    assert_string_equal(told.key[0], "speed_ratios");
    model_free(&m);
}

/* The reference pack, 72 V and 350 kg at 27 C (testbed.deck): VBAT 73.1 V
 * full and 73.1 + 1.44 - 2.525 = 72.015 V half discharged; Eq 53's module
 * current is the pack's; Eq 54 at 27 C is 0.00087 * 729 - 1.269 + 1.63. */
static void lead_acid_ops(void **state)
{
    struct model m;
    const struct sim_battery_ops *o;
    struct sim_summary s;

    (void)state;
    fixture_model("testbed.deck", SIM_COMPAT_DEFAULT, &m);
    o = m.battery;
    assert_ptr_equal(m.cfg.battery.kind, sim_battery_kind_find("lead-acid"));
    ENSURE_NEAR(o->open_circuit_v(&m, 0.0), 73.1, 1e-12);
    ENSURE_NEAR(o->open_circuit_v(&m, 0.5), 72.015, 1e-12);
    ENSURE_NEAR(o->reckoned_a(&m, 100.0), 100.0, 1e-12);
    ENSURE_NEAR(o->resistance_factor(&m), 0.00087 * 729.0 - 1.269 + 1.63, 1e-12);
    ENSURE_NEAR(o->discharge(&m, 0.0, 0.0, 50.0), 0.0, 0.0);
    /* 100 Ah drawn at a steady 100 A: R = 1, 100 / c(100 A) at 27 C. */
    ENSURE_NEAR(o->discharge(&m, 100.0, 3600.0, 100.0),
                100.0 / ((195.0 - 63.3 + 9.13) * (0.014 * 27.0 + 0.65)), 1e-12);
    o->summary(&m, &s);
    ENSURE_NEAR(s.pack_voltage_v, 73.1, 1e-12);
    ENSURE_NEAR(s.modules, 12.0, 1e-12);
    ENSURE_NEAR(s.pack_energy_kwh, s.pack_capacity_ah * 72.0 / 1000.0, 1e-12);
    model_free(&m);
}

/* The reference car's 72 V on 15 kWh of lithium-ion cells: 72 / 3.7 = 19.46,
 * 19 cells; the window 5-97 % at the curve's mean 3.751647 V holds 15000 /
 * (19 * 3.751647) = 210.434 Ah, a cell's whole 210.434 / 0.92 = 228.733 Ah;
 * 19 * 4.144 = 78.736 V at the window's top, 19 * 3.225 = 61.275 V at its
 * bottom; R0 19 * 0.06 / 228.733 = 4.9840 milliohm; 60 kW out, 22.5 kW in,
 * half that 5 % from the top and none at it; the mass 15000 / 160 kg. */
static void li_ion_ops(void **state)
{
    struct sim_config c;
    struct model m;
    const struct sim_battery_ops *o;
    struct sim_summary s;
    struct sim_battery bad;
    struct told t = { 0 };
    double r0, r1, tau, out_w, in_w;

    (void)state;
    fixture_config("testbed.deck", &c);
    c.battery.kind = sim_battery_kind_find("li-ion");
    assert_non_null(c.battery.kind);
    c.battery.energy_kwh = 15.0;
    c.battery.mass_kg = (double)NAN;
    assert_int_equal(model_build(&m, &c), SIM_OK);
    o = m.battery;
    ENSURE_NEAR(m.pack_cells, 19.0, 0.0);
    ENSURE_NEAR(m.pack_ah, 210.434, 1e-3);
    ENSURE_NEAR(m.cell_ah, 228.733, 1e-3);
    ENSURE_NEAR(m.battery_mass_kg, 93.75, 1e-12);
    ENSURE_NEAR(o->open_circuit_v(&m, 0.0), 78.736, 1e-9);
    ENSURE_NEAR(o->open_circuit_v(&m, 1.0), 61.275, 1e-9);
    ENSURE_NEAR(o->reckoned_a(&m, -42.0), -42.0, 0.0);
    ENSURE_NEAR(o->discharge(&m, 0.0, 0.0, 10.0), 0.0, 0.0);
    ENSURE_NEAR(o->discharge(&m, 105.217, 3600.0, 10.0), 0.5, 1e-5);
    ENSURE_NEAR(o->resistance_factor(&m), 1.0, 0.0);
    o->resistances(&m, &r0, &r1, &tau);
    ENSURE_NEAR(r0, 4.9840e-3, 1e-7);
    ENSURE_NEAR(r1, r0 / 2.0, 1e-12);
    ENSURE_NEAR(tau, 30.0, 0.0);
    o->power_limits(&m, 0.5, &out_w, &in_w);
    ENSURE_NEAR(out_w, 60000.0, 1e-9);
    ENSURE_NEAR(in_w, 22500.0, 1e-9);
    o->power_limits(&m, 0.05, &out_w, &in_w);
    ENSURE_NEAR(in_w, 11250.0, 1e-9);
    o->power_limits(&m, 0.0, &out_w, &in_w);
    ENSURE_NEAR(in_w, 0.0, 0.0);
    o->summary(&m, &s);
    ENSURE_NEAR(s.pack_energy_kwh, 15.0, 0.0);
    ENSURE_NEAR(s.modules, 19.0, 0.0);
    model_free(&m);
    /* The deck's given voltage and mass stand; an empty window is refused. */
    c.battery.nominal_v = 355.2;
    c.battery.mass_kg = 120.0;
    assert_int_equal(model_build(&m, &c), SIM_OK);
    ENSURE_NEAR(m.pack_cells, 96.0, 0.0);
    ENSURE_NEAR(m.battery_mass_kg, 120.0, 0.0);
    model_free(&m);
    bad = c.battery;
    o->check(&bad, tell, &t);
    assert_int_equal(t.n, 0);
    bad.soc_min_pct = 60.0;
    bad.soc_max_pct = 60.0;
    o->check(&bad, tell, &t);
    assert_int_equal(t.n, 1);
    assert_string_equal(t.key[0], "soc_max_pct");
}

/* The Model 3 deck's motor: 191.6 kW to 16300 rpm over a ratio of 4, so
 * base speed 4075 rpm = 426.746 rad/s and peak torque 191600 / 426.746 =
 * 448.98 N m; half that at twice base speed, none at the most.  Its losses
 * at base speed and peak torque: 4 % + 0.08 % + 0.04 % of 191.6 kW = 7664 +
 * 153.28 + 76.64 W; spinning at twice base speed with no torque, 153.28 *
 * 2^1.5 + 76.64 * 4 = 740.10 W; the same generating as motoring. */
static void pm_ops(void **state)
{
    struct model m;
    const struct motor_pm_ops *o;

    (void)state;
    fixture_model("tesla-model3-rwd-2022.deck", SIM_COMPAT_DEFAULT, &m);
    o = m.motor.pm;
    assert_non_null(o);
    assert_null(m.motor.dc);
    ENSURE_NEAR(m.motor.base_rad_s, 4075.0 / 9.549, 1e-9);
    ENSURE_NEAR(m.motor.peak_nm, 448.98, 0.01);
    ENSURE_NEAR(m.pmax_w, 191600.0, 1e-9);
    ENSURE_NEAR(o->torque_max_nm(&m.motor, 2000.0), m.motor.peak_nm, 1e-9);
    ENSURE_NEAR(o->torque_max_nm(&m.motor, 8150.0), m.motor.peak_nm / 2.0, 1e-9);
    ENSURE_NEAR(o->torque_max_nm(&m.motor, 16300.0), 0.0, 0.0);
    ENSURE_NEAR(o->loss_w(&m.motor, 4075.0, m.motor.peak_nm), 7664.0 + 153.28 + 76.64, 1e-6);
    ENSURE_NEAR(o->loss_w(&m.motor, 8150.0, 0.0), 153.28 * pow(2.0, 1.5) + 76.64 * 4.0, 1e-6);
    ENSURE_NEAR(o->loss_w(&m.motor, 3000.0, -200.0), o->loss_w(&m.motor, 3000.0, 200.0), 0.0);
    /* The efficiency falls at light load: at 7000 rpm (733 rad/s) it is 98.6 %
     * of 58.6 kW at 80 N m but 86.5 % of 3.7 kW at 5 N m. */
    assert_true(5.0 * 733.0 / (5.0 * 733.0 + o->loss_w(&m.motor, 7000.0, 5.0)) < 0.87);
    assert_true(80.0 * 733.0 / (80.0 * 733.0 + o->loss_w(&m.motor, 7000.0, 80.0)) > 0.97);
    model_free(&m);
}

/* A steady 100 km/h on the Model 3: its A + B v + C v^2 at 62.137 mph is
 * 37.17 + 2.920 + 55.600 = 95.690 lbf = 425.65 N, 11.824 kW at the wheels,
 * 12.190 kW at the motor through the reducer's 97 %; at 7180.9 rpm that is
 * 16.211 N m, with the map's loss and the inverter's (2 % of the peak power
 * at full current, the current at this speed the power's share of the
 * peak); the pack's current by the closed form from its 397.82 V at the top
 * of the window.  At low speed the inverter's share of the power is larger:
 * its current is the torque's share. */
static void inverter_ops(void **state)
{
    struct model m;
    struct pt_increment inc;
    struct pt_trial t = { 0 };
    double v = 100.0 / 3.6, omega, torque, dc, i;

    (void)state;
    fixture_model("tesla-model3-rwd-2022.deck", SIM_COMPAT_DEFAULT, &m);
    assert_int_equal(m.stage->steps(&m.cfg.ctl), 0);
    inc = steady_from(&m, v);
    inc.vb0 = m.battery->open_circuit_v(&m, 0.0);
    ENSURE_NEAR(inc.vb0, 96.0 * 4.144, 1e-9);
    ENSURE_NEAR(m.stage->max_motor_v(&m, inc.vb0), inc.vb0, 0.0);
    m.trans->drivetrain(&inc, 100.0, &t);
    ENSURE_NEAR(t.demand_w, 425.65 * v, 1.0);
    assert_false(m.stage->backward(&inc, &t));
    omega = t.rpm / 9.549;
    ENSURE_NEAR(t.rpm, v * 9.549 / 0.334 * 9.04, 1e-6);
    torque = t.demand_w / 0.97 / omega;
    ENSURE_NEAR(t.p_motor_w, t.demand_w / 0.97, 1e-6);
    /* The inverter's 2 % of peak power at full current: above base speed
     * the current is the power's share of the peak. */
    dc = torque * omega + m.motor.pm->loss_w(&m.motor, t.rpm, torque)
         + 0.02 * 191600.0 * torque * omega / 191600.0;
    ENSURE_NEAR(t.ctl.battery_w, dc, 1e-6);
    i = (inc.vb0 - sqrt(inc.vb0 * inc.vb0 - 4.0 * m.pack_r0_ohm * dc)) / (2.0 * m.pack_r0_ohm);
    ENSURE_NEAR(t.ctl.battery_a, i, 1e-9);
    assert_false(t.ctl.current_limited || t.ctl.voltage_limited);
    {
        struct pt_trial slow = { 0 };
        struct pt_increment low = steady_from(&m, 10.0 / 3.6);
        double w, p_mech;

        low.vb0 = inc.vb0;
        low.v0_ms = 0.0;
        m.trans->drivetrain(&low, 20.0, &slow);
        assert_false(m.stage->backward(&low, &slow) && !slow.ctl.current_limited);
        w = slow.rpm / 9.549;
        p_mech = slow.p_motor_w;
        ENSURE_NEAR(slow.ctl.battery_w - slow.ctl.motor.p_in_w,
                    0.02 * 191600.0 * (p_mech / w) / m.motor.peak_nm, 1e-6);
        assert_true((slow.ctl.battery_w - slow.ctl.motor.p_in_w) / p_mech
                    > (t.ctl.battery_w - t.ctl.motor.p_in_w) / t.p_motor_w);
    }
    /* Forward: half the pack's voltage is half the envelope's torque. */
    inc.cmd = &(struct sim_command){ .motor_v = inc.vb0 / 2.0 };
    m.trans->drivetrain(&inc, 100.0, &t);
    assert_true(m.stage->forward(&inc, &t));
    ENSURE_NEAR(t.p_motor_w, 0.5 * m.motor.pm->torque_max_nm(&m.motor, t.rpm) * omega, 1e-6);
    /* Past the envelope, held to it, and short of the request. */
    inc.cmd = NULL;
    inc.v0_ms = 0.5;
    m.trans->drivetrain(&inc, 40.0, &t);
    assert_true(m.stage->backward(&inc, &t));
    assert_true(t.ctl.current_limited);
    ENSURE_NEAR(t.p_motor_w, m.motor.peak_nm * t.rpm / 9.549, 1e-6);
    model_free(&m);
}

/* Regeneration from 100 km/h braking at 10 km/h a second: about 144 kW at
 * the wheels, within the generating envelope (191.6 kW at that speed), so
 * the pack's charge limit holds, 1.5 * 57.5 = 86.25 kW half way down the
 * window, a fifth of it 2 % from the top, none at the top or with nothing
 * drawn; faded to half at 8 km/h, none at 4. */
static void regeneration_limits(void **state)
{
    struct model m;
    struct pt_increment inc;
    struct pt_trial t = { 0 };
    struct sim_config c;
    struct model lead;

    (void)state;
    fixture_model("tesla-model3-rwd-2022.deck", SIM_COMPAT_DEFAULT, &m);
    inc = steady_from(&m, 100.0 / 3.6);
    inc.vb0 = m.battery->open_circuit_v(&m, 0.5);
    inc.df = 0.5;
    inc.ah_drawn = 80.0;
    m.trans->drivetrain(&inc, 90.0, &t);
    assert_true(t.demand_w < -100000.0);
    m.stage->regenerate(&inc, &t, -t.demand_w);
    ENSURE_NEAR(t.regen_pack_w, -86250.0, 1.0);
    assert_true(t.regen_a < 0.0);
    assert_true(t.regen_shaft_w > 86250.0 && t.regen_shaft_w < -t.demand_w);
    ENSURE_NEAR(t.regen_ac_w - 86250.0,
                0.02 * 191600.0 * fmax(t.rpm / 9.549, m.motor.base_rad_s) / m.motor.base_rad_s
                    * (t.regen_shaft_w / (t.rpm / 9.549)) / m.motor.peak_nm,
                1.0);
    inc.df = 0.02;
    m.trans->drivetrain(&inc, 90.0, &t);
    m.stage->regenerate(&inc, &t, -t.demand_w);
    ENSURE_NEAR(t.regen_pack_w, -86250.0 * 0.2, 1.0);
    inc.df = 0.0;
    m.trans->drivetrain(&inc, 90.0, &t);
    m.stage->regenerate(&inc, &t, -t.demand_w);
    ENSURE_NEAR(t.regen_pack_w, 0.0, 0.0);
    inc.df = 0.5;
    inc.ah_drawn = 0.0;
    m.trans->drivetrain(&inc, 90.0, &t);
    m.stage->regenerate(&inc, &t, -t.demand_w);
    ENSURE_NEAR(t.regen_a, 0.0, 0.0);
    /* Gentle braking at 8 km/h: half the shaft's braking, at 3 km/h none. */
    inc.ah_drawn = 80.0;
    inc.v0_ms = 8.0 / 3.6;
    m.trans->drivetrain(&inc, 8.0, &t);
    m.stage->regenerate(&inc, &t, 2000.0);
    ENSURE_NEAR(t.regen_shaft_w, 0.5 * 2000.0 * 0.97, 1e-6);
    inc.v0_ms = 3.0 / 3.6;
    m.trans->drivetrain(&inc, 3.0, &t);
    m.stage->regenerate(&inc, &t, 2000.0);
    ENSURE_NEAR(t.regen_shaft_w, 0.0, 0.0);
    model_free(&m);
    /* A 1983 stage takes nothing back. */
    fixture_config("testbed.deck", &c);
    assert_int_equal(model_build(&lead, &c), SIM_OK);
    inc = steady_from(&lead, 20.0);
    lead.trans->drivetrain(&inc, 50.0, &t);
    assert_true(t.demand_w < 0.0);
    lead.stage->regenerate(&inc, &t, -t.demand_w);
    ENSURE_NEAR(t.regen_a, 0.0, 0.0);
    model_free(&lead);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(motor_table),
        cmocka_unit_test(stage_table),
        cmocka_unit_test(transmission_table),
        cmocka_unit_test(battery_table),
        cmocka_unit_test(decks_name_rows),
        cmocka_unit_test(conditions_answered_by_kinds),
        cmocka_unit_test(man_page_lists_the_tables),
        cmocka_unit_test(series_ops),
        cmocka_unit_test(shunt_ops),
        cmocka_unit_test(step_ops),
        cmocka_unit_test(chopper_ops),
        cmocka_unit_test(gearbox_ops),
        cmocka_unit_test(cvt_ops),
        cmocka_unit_test(reducer_ops),
        cmocka_unit_test(lead_acid_ops),
        cmocka_unit_test(li_ion_ops),
        cmocka_unit_test(pm_ops),
        cmocka_unit_test(inverter_ops),
        cmocka_unit_test(regeneration_limits),
    };

    ensure_main();
    return cmocka_run_group_tests(tests, NULL, NULL);
}
