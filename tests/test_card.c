/* test_card.c - original 1983 card decks (docs/design.md §13): the reference car as
 * cards, fixed columns and implied decimals, and bad cards by line and READ. */
#include "ensure.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fixtures.h"
#include "schedule.h"
#include "sim.h"

static const struct sim_builtin *card_text(void)
{
    const struct sim_builtin *b = sim_builtin_find("testbed.card");

    assert_non_null(b);
    return b;
}

/* testbed.card is testbed.deck: the same vehicle, field for field. */
static void reference_card(void **state)
{
    const struct sim_builtin *b = card_text();
    struct sim_config card, ini;
    struct sim_schedule *s = NULL;
    struct sim_diags d = { .file = "testbed.card" };

    (void)state;
    assert_true(sim_text_is_card_deck(b->text, b->len));
    assert_false(sim_text_is_card_deck(sim_builtin_find("testbed.deck")->text,
                                       sim_builtin_find("testbed.deck")->len));
    sim_config_default(&card);
    assert_int_equal(sim_card_parse(b->text, b->len, SIM_COMPAT_DEFAULT, &card, &s, &d), SIM_OK);
    fixture_config("testbed.deck", &ini);
    assert_memory_equal(&card.vehicle, &ini.vehicle, sizeof ini.vehicle);
    assert_memory_equal(&card.env, &ini.env, sizeof ini.env);
    assert_memory_equal(&card.trans, &ini.trans, sizeof ini.trans);
    assert_memory_equal(&card.motor, &ini.motor, sizeof ini.motor);
    assert_memory_equal(&card.ctl, &ini.ctl, sizeof ini.ctl);
    assert_memory_equal(&card.battery, &ini.battery, sizeof ini.battery);
    assert_memory_equal(&card.hybrid, &ini.hybrid, sizeof ini.hybrid);
    /* The inserted 0 and the 1369 card speeds: the FUDS's 1370 points. */
    assert_int_equal(sim_schedule_count(s), 1370);
    ENSURE_NEAR(sim_schedule_distance_km(s), 11.990, 0.0005);
    sim_schedule_free(s);
}

static void totals_of(const struct sim_config *c, const struct sim_schedule *s,
                      struct sim_totals *t)
{
    struct sim *sim;
    struct sim_record r;

    assert_int_equal(sim_create(c, s, &sim), SIM_OK);
    while (!sim_finished(sim))
        assert_int_equal(sim_step(sim, c->schedule.time_step_s, NULL, &r), SIM_OK);
    sim_get_totals(sim, t);
    sim_free(sim);
}

/* The card and INI forms give the same results in the same mode, bit for bit. */
static void card_equals_ini(void **state)
{
    const struct sim_builtin *b = card_text();

    (void)state;
    for (int mode = 0; mode < 2; mode++) {
        enum sim_compat compat = mode ? SIM_COMPAT_1983 : SIM_COMPAT_DEFAULT;
        struct sim_config card, ini;
        struct sim_schedule *cs, *is;
        struct sim_diags d = { .file = "t" };
        struct sim_totals tc, ti;

        sim_config_default(&card);
        assert_int_equal(sim_card_parse(b->text, b->len, compat, &card, &cs, &d), SIM_OK);
        fixture_config("testbed.deck", &ini);
        ini.program.compat = compat;
        assert_int_equal(sim_schedule_make(&ini.schedule, compat, &is, &d), SIM_OK);
        totals_of(&card, cs, &tc);
        totals_of(&ini, is, &ti);
        assert_memory_equal(&tc, &ti, sizeof tc);
        sim_schedule_free(cs);
        sim_schedule_free(is);
    }
}

/* A minimal card deck, CVT and shunt motor and chopper, in the columns. */
static const char small_card[] =
    "0.38, 1.85, 270, 380\n"                  /* 1 */
    "25 0.08 0.90\n"                          /* 2 */
    "0.29 0.009 4.5 0 110\n"                  /* 3: IS = 0, a CVT */
    "20 2\n"                                  /* 4: PRATT ITSTP */
    "0.5 1.5\n"                               /* 5: TSTP */
    "  800 810 820 830 840 850 860 870 880 890\n"   /* 6: implied decimals */
    " 90.0 90.0 90.0 90.0 90.0 90.0 90.0 90.0 90.0 90.0\n"
    "  850 850 850 850 850 850 850 850 850 850\n"
    "  850 850 850 850 850 850 850 850 850 850\n"
    "0 6.338E-3 .03 20 10 1.5 300 3000 1\n"  /* 7: a shunt motor, one row */
    "3000\n"                                  /* 8 */
    "30*85.0\n"                               /* 9: a repeat count is list-directed only */
    "2\n"                                     /* 10: chopper */
    ".048\n"                                  /* 12 */
    "96 464\n"                                /* 13 */
    "0\n"                                     /* 14 */
    "1 3\n"                                   /* 16: T NDATA */
    "10.020.030.099.9\n"                      /* 17 */
    "1\n"                                     /* 18: km/h */
    "0\n";                                    /* 19 */

static enum sim_status parse(const char *text, struct sim_config *c, struct sim_schedule **s,
                             struct sim_diags *d)
{
    snprintf(d->file, sizeof d->file, "c.card");
    sim_config_default(c);
    return sim_card_parse(text, strlen(text), SIM_COMPAT_DEFAULT, c, s, d);
}

static const char *first(struct sim_diags *d)
{
    static char buf[600];

    sim_diag_format(d, 0, buf, sizeof buf);
    return buf;
}

/* READ 9 is fixed-column ETAM: a list-directed 30*85.0 there is no F5.1 field. */
static void columns_not_lists(void **state)
{
    struct sim_config c;
    struct sim_schedule *s;
    struct sim_diags d;

    (void)state;
    assert_int_equal(parse(small_card, &c, &s, &d), SIM_EDECK);
    assert_string_equal(first(&d), "c.card:12: READ 9 (ETAM, 10F5.1): columns 1-5 hold '30*85', "
                                   "not an F5.1 number");
}

/* A small card deck from READ 2 on: the CVT, the shunt motor, the chopper,
 * a three-speed schedule in km/h. */
static const char small_after_read1[] =
    "25 0.08 0.90\n0.29 0.009 4.5 0 110\n20 2\n"
    "0.5 1.5\n"
    "  800  810  820  830  840  850  860  870  880  890\n"
    " 90.0 90.0 90.0 90.0 90.0 90.0 90.0 90.0 90.0 90.0\n"
    "  850  850  850  850  850  850  850  850  850  850\n"
    "  850  850  850  850  850  850  850  850  850  850\n"
    "0 6.338E-3 .03 20 10 1.5 300 3000 1\n3000\n"
    " 85.0 85.0 85.0 85.0 85.0 85.0 85.0 85.0 85.0 85.0\n"
    " 85.0 85.0 85.0 85.0 85.0 85.0 85.0 85.0 85.0 85.0\n"
    " 85.0 85.0 85.0 85.0 85.0 85.0 85.0 85.0 85.0 85.0\n"
    "2\n.048\n96 464\n0\n1 3\n10.020.030.099.9\n1\n0\n";

/* The small deck with READ 1 (CD FA PM FM) as given. */
static const char *small_with(const char *read1)
{
    static char text[2048];

    snprintf(text, sizeof text, "%s\n%s", read1, small_after_read1);
    return text;
}

/* A well-formed small card: implied decimals, the CVT, the schedule with its
 * inserted 0, km/h; and a repeat count in its READ 1. */
static void small_card_reads(void **state)
{
    const char *text = small_with("0.38, 1.85, 270, 380");
    struct sim_config c;
    struct sim_schedule *s;
    struct sim_diags d;

    (void)state;
    if (parse(text, &c, &s, &d) != SIM_OK)
        fail_msg("%s", first(&d));
    assert_string_equal(c.trans.kind->word, "cvt");
    ENSURE_NEAR(c.trans.cvt_eff_pct[0][0], 80.0, 0.0);
    ENSURE_NEAR(c.trans.cvt_eff_pct[0][9], 89.0, 0.0);
    ENSURE_NEAR(c.trans.cvt_eff_pct[1][19], 85.0, 0.0);
    assert_string_equal(c.motor.kind->word, "shunt");
    assert_string_equal(c.ctl.kind->word, "chopper");
    assert_false(c.hybrid.present);
    assert_int_equal(sim_schedule_count(s), 4);
    ENSURE_NEAR(sim_schedule_point_kmh(s, 0), 0.0, 0.0);
    ENSURE_NEAR(sim_schedule_point_kmh(s, 3), 30.0, 1e-12);
    sim_schedule_free(s);
    /* r*v is v r times, as FORTRAN's list-directed READ has it: 2*0.38 is
     * the drag coefficient and the frontal area both. */
    if (parse(small_with("2*0.38, 270, 380"), &c, &s, &d) != SIM_OK)
        fail_msg("%s", first(&d));
    ENSURE_NEAR(c.vehicle.drag_coefficient, 0.38, 0.0);
    ENSURE_NEAR(c.vehicle.frontal_area_m2, 0.38, 0.0);
    sim_schedule_free(s);
}

/* Bad cards name the line and the READ. */
static void bad_cards(void **state)
{
    static const struct {
        const char *text, *message;
    } cases[] = {
        { "0.42 1.8 270\n", "c.card:1: READ 1 (CD FA PM FM): the deck ends after 3 of its 4 values" },
        /* Repeat counts: whole numbers, and no more than the READ has left,
         * refused on their own line however large (no spin, no overflow). */
        { "2000000000*.42\n27 .05 .35\n",
          "c.card:1: READ 1 (CD FA PM FM): '2000000000*.42' repeats a value 2000000000 times, but "
          "the READ has 4 values left" },
        { "99999999999999999999999999*.42\n",
          "c.card:1: READ 1 (CD FA PM FM): '99999999999999999999999999*.42' repeats a value "
          "99999999999999999999999999 times, but the READ has 4 values left" },
        { ".42 4*1.8\n", "c.card:1: READ 1 (CD FA PM FM): '4*1.8' repeats a value 4 times, but the "
                         "READ has 3 values left" },
        { "1e51*.42\n", "c.card:1: READ 1 (CD FA PM FM): '1e51*.42' is not a repeat count r*value "
                        "(r a whole number from 1)" },
        { "0*.42 1 2 3 4\n", "c.card:1: READ 1 (CD FA PM FM): '0*.42' is not a repeat count "
                             "r*value (r a whole number from 1)" },
        { "*.42 1 2 3\n", "c.card:1: READ 1 (CD FA PM FM): '*.42' is not a repeat count r*value "
                          "(r a whole number from 1)" },
        { "-2*.42 1 2\n", "c.card:1: READ 1 (CD FA PM FM): '-2*.42' is not a repeat count r*value "
                          "(r a whole number from 1)" },
        { "0.42 1.8 x 325\n", "c.card:1: READ 1 (CD FA PM FM): value 3 is 'x', not a number" },
        { "0.42 1.8 270 325\n27 .05 .35\n.343 .0105 4.13 4.5 112\n",
          "c.card:3: READ 3 (RR CR AR IS VMAX): IS is 4.5; expected a whole number from 0 to 8" },
        { "0.42 1.8 270 325\n27 .05 .35\n.343 .0105 4.13 1 112\n1\n1500 500\n"
          "2 1e-4 .02 .02 6 4 400 3200 1\n",
          "c.card:6: READ 7 (MTYP KMOT RARM RFLD PRATM IPMAX AMAX BSPD IMSTP): MTYP is 2; "
          "expected 0 (shunt) or 1 (series)" },
    };

    (void)state;
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        struct sim_config c;
        struct sim_schedule *s;
        struct sim_diags d;

        assert_int_equal(parse(cases[i].text, &c, &s, &d), SIM_EDECK);
        assert_null(s);
        assert_string_equal(first(&d), cases[i].message);
    }
}

/* A value out of range is found by the deck's validation and named by the
 * card's READ: the reference card with a negative frontal area. */
static void validation_names_read(void **state)
{
    const struct sim_builtin *b = card_text();
    char *text = malloc(b->len + 2);
    struct sim_config c;
    struct sim_schedule *s;
    struct sim_diags d;

    (void)state;
    memcpy(text, b->text, b->len + 1);
    memcpy(text, ".42 -1.8", 8);   /* ".42 1.80" */
    assert_int_equal(parse(text, &c, &s, &d), SIM_EDECK);
    assert_string_equal(first(&d), "c.card:1: READ 1 (CD FA PM FM) FA: -1.8 is out of range: "
                                   "expected more than 0 and at most 20 m^2");
    free(text);
}

/* The schedule's end: a missing 99.9 marker, and text after the last READ. */
static void schedule_end(void **state)
{
    const struct sim_builtin *b = card_text();
    char *text = malloc(b->len + 16);
    struct sim_config c;
    struct sim_schedule *s;
    struct sim_diags d;
    char *marker;

    (void)state;
    memcpy(text, b->text, b->len + 1);
    marker = strstr(text, "99.9");
    memcpy(marker, " 0.0", 4);
    assert_int_equal(parse(text, &c, &s, &d), SIM_EDECK);
    assert_non_null(strstr(first(&d), "READ 17 (speeds, 18F4.1): no 99.9 end marker after the "
                                      "1369 speeds of NDATA"));
    memcpy(text, b->text, b->len + 1);
    strcat(text, "7\n");
    assert_int_equal(parse(text, &c, &s, &d), SIM_EDECK);
    assert_non_null(strstr(first(&d), "text after the last READ"));
    free(text);
}

/* Cut cards and corrupted cards fail with a message, never a crash. */
static void cut_and_corrupted(void **state)
{
    const struct sim_builtin *b = card_text();
    char *text = malloc(b->len + 1);
    unsigned seed = 777u;

    (void)state;
    for (size_t cut = 0; cut < b->len; cut += 7) {
        struct sim_config c;
        struct sim_schedule *s;
        struct sim_diags d;

        memcpy(text, b->text, cut);
        text[cut] = '\0';
        if (parse(text, &c, &s, &d) == SIM_OK)
            sim_schedule_free(s);
        else
            assert_true(d.count > 0);
    }
    for (int trial = 0; trial < 2000; trial++) {
        struct sim_config c;
        struct sim_schedule *s;
        struct sim_diags d;

        seed = seed * 1103515245u + 12345u;
        memcpy(text, b->text, b->len + 1);
        text[(seed >> 8) % b->len] = (char)(33 + (seed >> 3) % 90);
        if (parse(text, &c, &s, &d) == SIM_OK)
            sim_schedule_free(s);
        else
            assert_true(d.count > 0 && d.d[0].text[0] != '\0');
    }
    free(text);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(reference_card),
        cmocka_unit_test(card_equals_ini),
        cmocka_unit_test(columns_not_lists),
        cmocka_unit_test(small_card_reads),
        cmocka_unit_test(bad_cards),
        cmocka_unit_test(validation_names_read),
        cmocka_unit_test(schedule_end),
        cmocka_unit_test(cut_and_corrupted),
    };

    return RUN_TESTS(tests);
}
