/* test_figure.c - the SVG writer and the drive's figure: escaped text,
 * axis ticks worked by hand, a planted excursion from the band found and
 * marked once, who drove in its stretches, and a line that never has
 * more than two points a pixel column however long the drive; and the
 * colour map: viridis' ends, its lightness rising all the way, its
 * nearest terminal colours and the text that reads on it. */
#include "ensure.h"
#include "colormap.h"
#include "drive_figure.h"
#include "sim.h"
#include "svg.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* What was written to f, NUL-ended (the caller frees it). */
static char *contents(FILE *f)
{
    long n = ftell(f);
    char *text = malloc((size_t)n + 1);

    assert_non_null(text);
    rewind(f);
    assert_int_equal(fread(text, 1, (size_t)n, f), (size_t)n);
    text[n] = '\0';
    return text;
}

static size_t count_of(const char *text, const char *what)
{
    size_t n = 0;

    for (const char *p = strstr(text, what); p != NULL; p = strstr(p + 1, what))
        n++;
    return n;
}

static void text_is_escaped(void **state)
{
    FILE *f = tmpfile();
    char *text;

    (void)state;
    assert_non_null(f);
    svg_escaped(f, "a<b & \"c\" 'd'>\x01\te");
    text = contents(f);
    assert_string_equal(text, "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;\te");
    free(text);
    fclose(f);
}

static void ticks_are_round(void **state)
{
    double t[32];
    size_t n;

    (void)state;
    /* 0..1369 s in about 10: 136.9 a step, which rounds to 1 x 100. */
    n = svg_ticks(0.0, 1369.0, 10, t, 32);
    assert_int_equal(n, 14);
    ENSURE_NEAR(t[0], 0.0, 1e-9);
    ENSURE_NEAR(t[1], 100.0, 1e-9);
    ENSURE_NEAR(t[13], 1300.0, 1e-9);
    /* -35..112 km/h in about 6: raw 24.5, a step of 20 from -20. */
    n = svg_ticks(-35.0, 112.0, 6, t, 32);
    assert_int_equal(n, 7);
    ENSURE_NEAR(t[0], -20.0, 1e-9);
    ENSURE_NEAR(t[6], 100.0, 1e-9);
    /* An empty or reversed span has none. */
    assert_int_equal(svg_ticks(5.0, 5.0, 6, t, 32), 0);
    assert_int_equal(svg_ticks(1.0, 0.0, 6, t, 32), 0);
    /* Never more than asked room for. */
    assert_int_equal(svg_ticks(0.0, 1000.0, 10, t, 4), 4);
}

/* A drive of n records at dt: the schedule a ramp to 50 km/h and a hold,
 * the speed on it but for 10 km/h too slow between 100 and 110 s. */
static void plant(struct drive_figure *fig, size_t n, double dt)
{
    for (size_t i = 1; i <= n; i++) {
        struct sim_record r;
        double t = (double)i * dt;

        memset(&r, 0, sizeof r);
        r.t_s = t;
        r.sched_kmh = t < 50.0 ? t : 50.0;
        r.speed_kmh = r.sched_kmh - (t > 100.0 && t < 110.0 ? 10.0 : 0.0);
        r.armature_a = 100.0 + 50.0 * (double)(i % 7);
        r.discharge_pct = 20.0 * t / ((double)n * dt);
        assert_int_equal(drive_figure_add(fig, &r), 0);
    }
}

static void an_excursion_is_marked_once(void **state)
{
    struct drive_figure *fig = drive_figure_new();
    struct drive_figure_counts c;
    FILE *f = tmpfile();
    char *text;

    (void)state;
    assert_non_null(fig);
    assert_non_null(f);
    plant(fig, 300, 1.0);
    assert_int_equal(drive_figure_driver(fig, 0.0, "micro 3"), 0);
    assert_int_equal(drive_figure_driver(fig, 0.0, "micro 3"), 0);     /* the same: one stretch */
    assert_int_equal(drive_figure_driver(fig, 200.0, "you"), 0);
    drive_figure_title(fig, "deck <a&b>", "FUDS");
    assert_int_equal(drive_figure_write(fig, f, &c), 0);
    text = contents(f);
    assert_int_equal(c.samples, 300);
    assert_int_equal(c.outside, 1);
    assert_int_equal(c.stretches, 2);
    assert_int_equal(count_of(text, "class=\"outside\" points="), 1);
    assert_int_equal(count_of(text, "class=\"who\""), 2);
    assert_non_null(strstr(text, "deck &lt;a&amp;b&gt; \xe2\x80\x94 FUDS \xe2\x80\x94 micro 3, then you"));
    assert_non_null(strstr(text, ">micro 3</text>"));
    assert_non_null(strstr(text, ">speed, km/h</text>"));
    assert_non_null(strstr(text, ">armature, A</text>"));
    assert_non_null(strstr(text, ">battery, % left</text>"));
    assert_non_null(strstr(text, ">time, s</text>"));
    assert_true(strncmp(text, "<?xml", 5) == 0);
    assert_non_null(strstr(text, "</svg>\n"));
    free(text);
    fclose(f);
    drive_figure_free(fig);
}

/* The longest line's points. */
static size_t most_points(const char *text)
{
    size_t most = 0;

    for (const char *p = strstr(text, "points=\""); p != NULL; p = strstr(p + 1, "points=\"")) {
        size_t n = 1;

        for (const char *q = p + 8; *q != '"'; q++)
            n += *q == ' ';
        if (n > most)
            most = n;
    }
    return most;
}

static void a_long_drive_stays_small(void **state)
{
    struct drive_figure *fig = drive_figure_new();
    FILE *f = tmpfile();
    char *text;

    (void)state;
    plant(fig, 100000, 0.125);
    drive_figure_title(fig, "d", "s");
    assert_int_equal(drive_figure_write(fig, f, NULL), 0);
    text = contents(f);
    /* 890 columns: at most two points each, and the band's two edges a point a column. */
    assert_true(most_points(text) <= 2 * 890 + 4);
    assert_true(most_points(text) > 890);
    assert_true(strlen(text) < 200000);
    assert_non_null(strstr(text, "d \xe2\x80\x94 s \xe2\x80\x94 the schedule"));
    free(text);
    fclose(f);
    drive_figure_free(fig);
}

static void an_empty_drive_is_a_figure(void **state)
{
    struct drive_figure *fig = drive_figure_new();
    struct drive_figure_counts c;
    FILE *f = tmpfile();
    char *text;

    (void)state;
    assert_int_equal(drive_figure_write(fig, f, &c), 0);
    text = contents(f);
    assert_int_equal(c.samples, 0);
    assert_int_equal(c.outside, 0);
    assert_non_null(strstr(text, "</svg>"));
    free(text);
    fclose(f);
    drive_figure_free(fig);
}

static void viridis_rises_in_lightness(void **state)
{
    double rgb[3], prev = -1.0;
    char hex[8];

    (void)state;
    colormap_viridis(0.0, rgb);
    colormap_hex(rgb, hex);
    assert_string_equal(hex, "#440154");
    colormap_viridis(1.0, rgb);
    colormap_hex(rgb, hex);
    assert_string_equal(hex, "#fde725");
    colormap_viridis(2.0, rgb);          /* clamped */
    colormap_hex(rgb, hex);
    assert_string_equal(hex, "#fde725");
    colormap_viridis(0.5, rgb);
    colormap_hex(rgb, hex);
    assert_string_equal(hex, "#21908c");
    /* Perceptually ordered: each step lighter than the one before, as a
     * rainbow's are not (its yellow is lighter than its red). */
    for (int i = 0; i <= 100; i++) {
        double l;

        colormap_viridis(i / 100.0, rgb);
        l = colormap_luminance(rgb);
        assert_true(l > prev);
        prev = l;
    }
}

static void terminal_colours_and_text(void **state)
{
    const double black[3] = { 0, 0, 0 }, white[3] = { 1, 1, 1 };
    const double cube[3] = { 95 / 255.0, 135 / 255.0, 1.0 };   /* 16 + 36*1 + 6*2 + 5 */
    const double grey[3] = { 0.5, 0.5, 0.5 };                     /* 128: grey 232 + 12 */
    double rgb[3];

    (void)state;
    assert_int_equal(colormap_xterm256(black), 16);
    assert_int_equal(colormap_xterm256(white), 231);
    assert_int_equal(colormap_xterm256(cube), 16 + 36 + 12 + 5);
    assert_int_equal(colormap_xterm256(grey), 244);
    ENSURE_NEAR(colormap_luminance(white), 1.0, 1e-12);
    ENSURE_NEAR(colormap_luminance(black), 0.0, 1e-12);
    /* The terminal's ramp keeps the map's order, step by step. */
    {
        int entries[10];
        double prev = -1.0, e[3];

        colormap_xterm256_ramp(10, entries);
        for (int k = 0; k < 10; k++) {
            colormap_xterm_rgb(entries[k], e);
            assert_true(colormap_luminance(e) > prev);
            prev = colormap_luminance(e);
        }
    }
    /* White on viridis' dark purple, black on its yellow. */
    colormap_viridis(0.0, rgb);
    assert_true(colormap_white_text(rgb));
    colormap_viridis(1.0, rgb);
    assert_false(colormap_white_text(rgb));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(text_is_escaped),
        cmocka_unit_test(ticks_are_round),
        cmocka_unit_test(an_excursion_is_marked_once),
        cmocka_unit_test(a_long_drive_stays_small),
        cmocka_unit_test(an_empty_drive_is_a_figure),
        cmocka_unit_test(viridis_rises_in_lightness),
        cmocka_unit_test(terminal_colours_and_text),
    };

    return RUN_TESTS(tests);
}
