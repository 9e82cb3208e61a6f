/* test_deck.c - reading decks: the reference deck's values, the format's
 * conveniences, problems with their places, and robustness to cut and
 * corrupted text.  The corpus of bad decks is tests/bad_decks.sh. */
#include "ensure.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "deck_keys.h"
#include "fixtures.h"
#include "sim.h"

static struct sim_diags diags;

static enum sim_status parse(const char *text, struct sim_config *cfg)
{
    snprintf(diags.file, sizeof diags.file, "t.deck");
    sim_config_default(cfg);
    return sim_deck_parse(text, strlen(text), cfg, &diags);
}

static const char *message(int i)
{
    static char buf[600];

    sim_diag_format(&diags, i, buf, sizeof buf);
    return buf;
}

static const char *reference_text(void)
{
    const struct sim_builtin *b = sim_builtin_find("testbed.deck");

    assert_non_null(b);
    return b->text;
}

/* The shipped reference deck holds Fig 12's values (docs/design.md §11). */
static void reference_values(void **state)
{
    struct sim_config c;

    (void)state;
    assert_int_equal(parse(reference_text(), &c), SIM_OK);
    ENSURE_NEAR(c.vehicle.drag_coefficient, 0.42, 0.0);
    ENSURE_NEAR(c.vehicle.frontal_area_m2, 1.80, 0.0);
    ENSURE_NEAR(c.vehicle.payload_kg, 270.0, 0.0);
    ENSURE_NEAR(c.vehicle.fixed_mass_kg, 325.0, 0.0);
    ENSURE_NEAR(c.env.temperature_c, 27.0, 0.0);
    ENSURE_NEAR(c.env.electricity_cost_per_kwh, 0.050, 0.0);
    ENSURE_NEAR(c.env.fuel_cost_per_litre, 0.35, 0.0);
    ENSURE_NEAR(c.vehicle.rolling_radius_m, 0.343, 0.0);
    ENSURE_NEAR(c.vehicle.rolling_coefficient, 0.0105, 0.0);
    ENSURE_NEAR(c.vehicle.axle_ratio, 4.13, 0.0);
    ENSURE_NEAR(c.vehicle.max_speed_kmh, 112.0, 0.0);
    assert_string_equal(c.trans.kind->word, "gears");
    assert_int_equal(c.trans.gears, 4);
    ENSURE_NEAR(c.trans.ratios[3], 0.88, 0.0);
    ENSURE_NEAR(c.trans.upshift_rpm, 1500.0, 0.0);
    ENSURE_NEAR(c.trans.downshift_rpm, 500.0, 0.0);
    assert_string_equal(c.motor.kind->word, "series");
    ENSURE_NEAR(c.motor.rated_kw, 6.0, 0.0);
    ENSURE_NEAR(c.motor.base_rpm, 3200.0, 0.0);
    ENSURE_NEAR(c.motor.max_current_a, 400.0, 0.0);
    assert_int_equal(c.motor.eff_rows, 10);
    ENSURE_NEAR(c.motor.eff_pct[0][0], 75.0, 0.0);
    ENSURE_NEAR(c.motor.eff_pct[9][29], 82.1, 0.0);
    assert_string_equal(c.ctl.kind->word, "step");
    assert_int_equal(c.ctl.steps, 5);
    ENSURE_NEAR(c.ctl.fractions[0], 0.167, 0.0);
    ENSURE_NEAR(c.ctl.resistances_ohm[4], 0.036, 0.0);
    ENSURE_NEAR(c.battery.nominal_v, 72.0, 0.0);
    ENSURE_NEAR(c.battery.mass_kg, 350.0, 0.0);
    assert_true(c.hybrid.present);
    ENSURE_NEAR(c.hybrid.speed_ratio, 1.95, 0.0);
    ENSURE_NEAR(c.hybrid.coupling_pct, 96.5, 0.0);
    ENSURE_NEAR(c.hybrid.engage_kmh, 45.0, 0.0);
    assert_int_equal(c.hybrid.gear, 3);
    assert_int_equal(c.schedule.cycle, SIM_CYCLE_UDDS);
    assert_int_equal(c.program.option, SIM_PROGRAM_EVALUATE);
    assert_int_equal(sim_config_validate(&c, &diags), SIM_OK);
}

/* The minimal deck the tests below edit. */
static const char minimal[] =
    "[vehicle]\n"
    "drag_coefficient = 0.42\nfrontal_area_m2 = 1.8\npayload_kg = 270\nfixed_mass_kg = 325\n"
    "rolling_radius_m = 0.343\nrolling_coefficient = 0.0105\naxle_ratio = 4.13\n"
    "max_design_speed_kmh = 112\n"
    "[environment]\nambient_temperature_c = 25\nelectricity_cost_per_kwh = 0.05\n"
    "fuel_cost_per_litre = 0.35\n"
    "[transmission]\ntype = gears\ngear_ratios = 3.8 2.06\n  1.26, 0.88 ; the top two\n"
    "upshift_rpm = 1500\ndownshift_rpm = 500\n"
    "[motor]\ntype = SERIES\nrated_power_kw = 6\nbase_speed_rpm = 3200\n"
    "k_star_ohm_per_rpm = 2.4436e-4\narmature_resistance_ohm = 0.025\n"
    "field_resistance_ohm = 0.015\nmax_power_ratio = 4\nmax_armature_current_a = 400\n"
    "efficiency_speeds_rpm = 3000\nefficiency_pct = 80 80 80 80 80 80 80 80 80 80 80 80 80 80 "
    "80 80 80 80 80 80 80 80 80 80 80 80 80 80 80 80\n"
    "[controller]\ntype = step\nvoltage_fractions = 0.5 1\nsource_resistances_ohm = 0.01 0.036\n"
    "[battery]\nnominal_voltage_v = 72\nmass_kg = 350\n";

/* Optional keys take their documented defaults; lists continue on indented
 * lines; choices ignore case; a one-row map is allowed. */
static void defaults_and_conveniences(void **state)
{
    struct sim_config c;

    (void)state;
    assert_int_equal(parse(minimal, &c), SIM_OK);
    assert_int_equal(c.trans.gears, 4);
    ENSURE_NEAR(c.trans.ratios[2], 1.26, 0.0);
    assert_string_equal(c.motor.kind->word, "series");
    assert_false(c.hybrid.present);
    assert_int_equal(c.schedule.cycle, SIM_CYCLE_UDDS);
    ENSURE_NEAR(c.schedule.time_step_s, 1.0, 0.0);
    assert_int_equal(c.schedule.repeat, 1);
    assert_int_equal(c.program.compat, SIM_COMPAT_DEFAULT);
    assert_int_equal(c.motor.eff_rows, 1);
}

/* Windows line ends, a UTF-8 byte-order mark, inline comments. */
static void line_ends_and_comments(void **state)
{
    struct sim_config c;
    size_t n = strlen(minimal);
    char *crlf = malloc(2 * n + 8), *p = crlf;

    (void)state;
    memcpy(p, "\xef\xbb\xbf", 3);
    p += 3;
    for (size_t i = 0; i < n; i++) {
        if (minimal[i] == '\n')
            *p++ = '\r';
        *p++ = minimal[i];
    }
    *p = '\0';
    assert_int_equal(parse(crlf, &c), SIM_OK);
    free(crlf);
    assert_int_equal(parse("[vehicle]\npayload_kg = 270 ; four people\n", &c), SIM_EDECK);
    ENSURE_NEAR(c.vehicle.payload_kg, 270.0, 0.0);
}

/* Each problem names its line, section and key. */
static void problem_places(void **state)
{
    struct sim_config c;
    char text[4096];

    (void)state;
    snprintf(text, sizeof text, "%s[hybrid]\nspeed_ratio = 1.95\ncoupling_efficiency_pct = 180\n",
             minimal);
    assert_int_equal(parse(text, &c), SIM_EDECK);
    assert_int_equal(diags.count, 3);
    /* The section's header is line 38; its keys are on 39 and 40. */
    assert_string_equal(message(0),
                        "t.deck:38: [hybrid] engagement_speed_kmh: missing; expected engagement "
                        "speed VH (km/h)");
    assert_string_equal(message(1),
                        "t.deck:38: [hybrid] gear: missing; expected highest gear used with the "
                        "engine ISH");
    assert_string_equal(message(2),
                        "t.deck:40: [hybrid] coupling_efficiency_pct: 180 is out of range: "
                        "expected more than 0 and at most 100 %");
}

/* Past SIM_MAX_DIAGS problems are counted, not stored; they come in line order. */
static void many_problems(void **state)
{
    struct sim_config c;
    char text[8192];
    size_t used = (size_t)snprintf(text, sizeof text, "%s", minimal);

    (void)state;
    for (int i = 0; i < 30; i++)
        used += (size_t)snprintf(text + used, sizeof text - used, "wrong_key_%d = 1\n", i);
    assert_int_equal(parse(text, &c), SIM_EDECK);
    assert_int_equal(diags.count, SIM_MAX_DIAGS);
    assert_int_equal(diags.dropped, 10);
    for (int i = 1; i < diags.count; i++)
        assert_true(diags.d[i].line >= diags.d[i - 1].line);
}

/* A configuration made in code is checked the same way, without lines. */
static void validate_in_code(void **state)
{
    struct sim_config c;

    (void)state;
    sim_config_default(&c);
    assert_int_equal(sim_config_validate(&c, &diags), SIM_EDECK);
    assert_string_equal(message(0),
                        "t.deck: [vehicle] drag_coefficient: missing; expected aerodynamic drag "
                        "coefficient C_D");
    assert_int_equal(parse(reference_text(), &c), SIM_OK);
    c.motor.rated_kw = -1.0;
    assert_int_equal(sim_config_validate(&c, &diags), SIM_EDECK);
    assert_int_equal(diags.count, 1);
    assert_string_equal(diags.d[0].key, "rated_power_kw");
    c.motor.rated_kw = 6.0;
    c.trans.ratios[1] = 4.0;
    assert_int_equal(sim_config_validate(&c, &diags), SIM_EDECK);
    assert_string_equal(diags.d[0].key, "gear_ratios");
}

/* Every cut of the reference deck, at every byte of its first and last
 * lines and at every line end, parses or fails with a message: no crash. */
static void cut_decks(void **state)
{
    const char *ref = reference_text();
    size_t n = strlen(ref);
    char *buf = malloc(n + 1);
    struct sim_config c;

    (void)state;
    for (size_t cut = 0; cut <= n; cut++) {
        enum sim_status st;

        if (cut > 400 && cut < n - 400 && ref[cut] != '\n')
            continue;
        memcpy(buf, ref, cut);
        buf[cut] = '\0';
        st = parse(buf, &c);
        assert_true(st == SIM_OK || st == SIM_EDECK);
        if (st == SIM_EDECK)
            assert_true(diags.count > 0);
    }
    free(buf);
}

/* Deterministic corruption: one byte at a time replaced by a printable or
 * control character throughout the deck. */
static void corrupted_decks(void **state)
{
    const char *ref = reference_text();
    size_t n = strlen(ref);
    char *buf = malloc(n + 1);
    unsigned seed = 12345u;
    struct sim_config c;

    (void)state;
    for (int trial = 0; trial < 3000; trial++) {
        enum sim_status st;
        size_t at;

        seed = seed * 1103515245u + 12345u;
        at = (seed >> 8) % n;
        memcpy(buf, ref, n + 1);
        buf[at] = (char)(seed % 3 == 0 ? (seed >> 4) % 32 : 32 + (seed >> 4) % 95);
        st = parse(buf, &c);
        assert_true(st == SIM_OK || st == SIM_EDECK);
        for (int i = 0; i < diags.count; i++)
            assert_true(diags.d[i].line >= 0 && diags.d[i].text[0] != '\0');
    }
    free(buf);
}

/* evsim-deck(5) documents every key under its section's heading. */
static void every_key_documented(void **state)
{
    char *text = fixture_source_text("man/evsim-deck.5");

    (void)state;
    for (size_t i = 0; i < deck_key_count; i++) {
        char heading[64], item[96];
        const char *sec, *next, *key;

        snprintf(heading, sizeof heading, ".SH \"[%s]\"", deck_keys[i].section);
        snprintf(item, sizeof item, "\n.B %s\n", deck_keys[i].name);
        sec = strstr(text, heading);
        if (sec == NULL)
            fail_msg("evsim-deck.5 has no section %s", heading);
        next = strstr(sec + 1, "\n.SH ");
        key = strstr(sec, item);
        if (key == NULL || (next != NULL && key > next))
            fail_msg("evsim-deck.5 does not document [%s] %s", deck_keys[i].section,
                     deck_keys[i].name);
    }
    free(text);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(reference_values),
        cmocka_unit_test(defaults_and_conveniences),
        cmocka_unit_test(line_ends_and_comments),
        cmocka_unit_test(problem_places),
        cmocka_unit_test(many_problems),
        cmocka_unit_test(validate_in_code),
        cmocka_unit_test(cut_decks),
        cmocka_unit_test(corrupted_decks),
        cmocka_unit_test(every_key_documented),
    };

    gsl_set_error_handler_off();
    return RUN_TESTS(tests);
}
