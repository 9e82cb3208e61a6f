/* test_app_records.c - what the application layer hands the front ends:
 * fail records (every line at its place, the status the failure calls
 * for) and JSON as every command writes it. */
#include "ensure.h"
#include "cli.h"
#include "fail.h"
#include "json.h"
#include "sim.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A line as a command prints it. */
static const char *line_of(const struct fail *f, int i)
{
    static char buf[FAIL_WHERE_MAX + FAIL_TEXT_MAX];

    fail_line_text(f, i, "evsim", buf, sizeof buf);
    return buf;
}

static void lines_keep_their_place(void **state)
{
    struct fail f;

    (void)state;
    fail_clear(&f);
    assert_int_equal(f.status, 0);
    assert_int_equal(fail_add(&f, EXIT_BAD_INPUT, "deck.ini:12", "no such key"), EXIT_BAD_INPUT);
    assert_int_equal(fail_add(&f, 0, "", "a note"), EXIT_BAD_INPUT);
    assert_int_equal(f.n, 2);
    assert_string_equal(line_of(&f, 0), "deck.ini:12: no such key");
    assert_string_equal(line_of(&f, 1), "evsim: a note");
    /* A screen shows a line that is no file's as it is. */
    {
        char buf[64];

        fail_line_text(&f, 1, NULL, buf, sizeof buf);
        assert_string_equal(buf, "a note");
    }
}

static void a_note_is_no_failure(void **state)
{
    struct fail f;

    (void)state;
    fail_clear(&f);
    fail_add(&f, 0, "", "the history is busy: the run is pending");
    assert_int_equal(f.status, 0);
    assert_int_equal(f.n, 1);
    fail_add(&f, 1, "", "then it failed");
    assert_int_equal(f.status, 1);
}

static void lines_past_the_most_are_dropped(void **state)
{
    struct fail f;

    (void)state;
    fail_clear(&f);
    for (int i = 0; i < FAIL_MAX_LINES + 5; i++)
        fail_add(&f, 1, "", "line %d", i);
    assert_int_equal(f.n, FAIL_MAX_LINES);
    assert_string_equal(f.line[FAIL_MAX_LINES - 1].text, "line 23");
}

static void a_decks_problems_at_their_lines(void **state)
{
    struct sim_diags d = { .file = "car.deck", .count = 3, .dropped = 4 };
    struct fail f;

    (void)state;
    d.d[0] = (struct sim_diag){ .line = 7, .section = "motor", .key = "type", .text = "expected "
                                                                                      "series" };
    d.d[1] = (struct sim_diag){ .line = 0, .section = "battery", .text = "missing" };
    d.d[2] = (struct sim_diag){ .line = 3, .item = "READ 5 (motor) KMOT", .text = "too big" };
    fail_clear(&f);
    assert_int_equal(fail_diags(&f, &d), EXIT_BAD_INPUT);
    assert_int_equal(f.n, 4);
    assert_string_equal(line_of(&f, 0), "car.deck:7: [motor] type: expected series");
    /* At a line the place leads, as a compiler's; of the whole file, the
     * program does, the file after it. */
    assert_string_equal(line_of(&f, 1), "evsim: car.deck: [battery]: missing");
    assert_string_equal(line_of(&f, 2), "car.deck:3: READ 5 (motor) KMOT: too big");
    assert_string_equal(line_of(&f, 3), "evsim: car.deck: and 4 more problems");
    /* A colon in a file's name is no line. */
    fail_clear(&f);
    fail_add(&f, 2, "a:b.deck", "cannot read deck: gone");
    fail_add(&f, 2, "a:12:b.deck", "gone");
    fail_add(&f, 2, "a:b.deck:12", "bad");
    assert_string_equal(line_of(&f, 0), "evsim: a:b.deck: cannot read deck: gone");
    assert_string_equal(line_of(&f, 1), "evsim: a:12:b.deck: gone");
    assert_string_equal(line_of(&f, 2), "a:b.deck:12: bad");
    /* The core's one-line form is the same text. */
    {
        char buf[600];

        sim_diag_format(&d, 0, buf, sizeof buf);
        assert_string_equal(buf, "car.deck:7: [motor] type: expected series");
    }
}

static void a_preface_goes_before_the_first_line(void **state)
{
    struct fail f;

    (void)state;
    fail_clear(&f);
    fail_add(&f, 1, "", "cannot open");
    fail_add(&f, 1, "", "second");
    fail_preface(&f, "compare: ");
    assert_string_equal(line_of(&f, 0), "evsim: compare: cannot open");
    assert_string_equal(line_of(&f, 1), "evsim: second");
    /* With nothing said yet, the preface is the line. */
    fail_clear(&f);
    fail_preface(&f, "alone");
    assert_int_equal(f.n, 1);
    assert_string_equal(f.line[0].text, "alone");
    /* A line already full keeps the preface whole and loses its own end. */
    fail_clear(&f);
    {
        char full[FAIL_TEXT_MAX];

        memset(full, 'x', sizeof full - 1);
        full[sizeof full - 1] = '\0';
        fail_add(&f, 1, "", "%s", full);
    }
    fail_preface(&f, "pre: ");
    assert_int_equal(strlen(f.line[0].text), FAIL_TEXT_MAX - 1);
    assert_memory_equal(f.line[0].text, "pre: xxx", 8);
}

/* What a writer made, as a string. */
static char *written(void (*write)(struct json *j))
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    struct json j;

    assert_non_null(f);
    json_start(&j, f);
    write(&j);
    fclose(f);
    return buf;
}

static void nested(struct json *j)
{
    json_object(j, NULL);
    json_integer(j, "id", 3);
    json_array(j, "rows");
    json_object(j, NULL);
    json_number(j, "x", 0.1);
    json_number(j, "y", (double)NAN);
    json_end_object(j);
    json_object(j, NULL);
    json_end_object(j);
    json_number(j, NULL, -HUGE_VAL);
    json_end_array(j);
    json_string(j, "say", "a \"quote\"\\\n");
    json_null(j, "none");
    json_number_digits(j, "r", 1.23456e-7, 3);
    json_end_object(j);
}

static void json_as_evsim_writes_it(void **state)
{
    char *s = written(nested);

    (void)state;
    assert_string_equal(s, "{\"id\": 3, \"rows\": [{\"x\": 0.1, \"y\": null}, {}, null], "
                           "\"say\": \"a \\\"quote\\\"\\\\\\u000a\", \"none\": null, "
                           "\"r\": 1.23e-07}");
    free(s);
}

static void empty_containers(struct json *j)
{
    json_array(j, NULL);
    json_array(j, NULL);
    json_end_array(j);
    json_object(j, NULL);
    json_end_object(j);
    json_end_array(j);
}

static void json_empty_containers(void **state)
{
    char *s = written(empty_containers);

    (void)state;
    assert_string_equal(s, "[[], {}]");
    free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(lines_keep_their_place),
        cmocka_unit_test(a_note_is_no_failure),
        cmocka_unit_test(lines_past_the_most_are_dropped),
        cmocka_unit_test(a_decks_problems_at_their_lines),
        cmocka_unit_test(a_preface_goes_before_the_first_line),
        cmocka_unit_test(json_as_evsim_writes_it),
        cmocka_unit_test(json_empty_containers),
    };

    return RUN_TESTS(tests);
}
