/* test_ui.c - the dashboard's parts that need no terminal: the canvas's
 * Braille and ASCII cells, the layout at the sizes users have, the keys,
 * the rates and the status line's words, and the state as keys change it
 * and the frame shows it. */
#include "ensure.h"

#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "canvas.h"
#include "dash.h"
#include "fit.h"
#include "fixtures.h"
#include "frame.h"
#include "keys.h"
#include "layout.h"
#include "plot.h"
#include "rate.h"
#include "session.h"
#include "sim.h"
#include "status.h"
#include "theme.h"

/* Unicode Braille: dots 1-8 are bits 0-7 of U+2800 + n; dot 1 top left,
 * dot 4 top right, dots 7 and 8 the bottom row. */
static void braille_cells(void **state)
{
    struct canvas c;
    enum canvas_layer layer;

    (void)state;
    assert_true(canvas_init(&c, CANVAS_BRAILLE, 3, 2));
    assert_int_equal(c.width, 6);
    assert_int_equal(c.height, 8);
    assert_int_equal(canvas_cell(&c, 0, 0, &layer), L' ');
    assert_int_equal(layer, LAYER_NONE);
    canvas_set(&c, 0, 0, LAYER_SCHEDULE);
    assert_int_equal(canvas_cell(&c, 0, 0, &layer), 0x2801);
    assert_int_equal(layer, LAYER_SCHEDULE);
    canvas_set(&c, 1, 3, LAYER_BAND);   /* dot 8 */
    assert_int_equal(canvas_cell(&c, 0, 0, &layer), 0x2881);
    assert_int_equal(layer, LAYER_SCHEDULE);   /* the higher layer colours the cell */
    for (int y = 4; y < 8; y++)
        for (int x = 2; x < 4; x++)
            canvas_set(&c, x, y, LAYER_ACTUAL);
    assert_int_equal(canvas_cell(&c, 1, 1, &layer), 0x28ff);
    assert_int_equal(layer, LAYER_ACTUAL);
    /* A lower layer never covers a higher one. */
    canvas_set(&c, 2, 4, LAYER_BAND);
    assert_int_equal(c.px[4 * c.width + 2], LAYER_ACTUAL);
    canvas_clear(&c);
    assert_int_equal(canvas_cell(&c, 1, 1, &layer), L' ');
    canvas_free(&c);
}

/* A line has both its ends and no gaps; off the canvas it is clipped. */
static void lines(void **state)
{
    struct canvas c;
    int set = 0;

    (void)state;
    assert_true(canvas_init(&c, CANVAS_ASCII, 10, 5));
    canvas_line(&c, 0, 4, 9, 0, LAYER_ACTUAL);
    assert_int_equal(c.px[4 * c.width + 0], LAYER_ACTUAL);
    assert_int_equal(c.px[0 * c.width + 9], LAYER_ACTUAL);
    for (int x = 0; x < 10; x++) {
        int in_col = 0;

        for (int y = 0; y < 5; y++)
            in_col += c.px[y * c.width + x] != LAYER_NONE;
        assert_true(in_col >= 1);
        set += in_col;
    }
    assert_int_equal(set, 10);   /* a shallow line: one pixel a column */
    canvas_line(&c, -50, -50, 60, 60, LAYER_SCHEDULE);   /* clipped, no crash */
    canvas_free(&c);
    assert_false(canvas_init(&c, CANVAS_ASCII, 0, 5));
}

/* Every line between two pixels reaches its end, one pixel a step along
 * its longer axis, 8-connected: a line of 2 across and 1 up once stepped
 * past its end for ever (the alarm ends a test that hangs so). */
static void lines_reach_their_ends(void **state)
{
    struct canvas c;

    (void)state;
    assert_true(canvas_init(&c, CANVAS_ASCII, 8, 8));
    alarm(10);
    for (int from = 0; from < 64; from++) {
        for (int to = 0; to < 64; to++) {
            int x0 = from % 8, y0 = from / 8, x1 = to % 8, y1 = to / 8, set = 0;
            int dx = abs(x1 - x0), dy = abs(y1 - y0);

            canvas_clear(&c);
            canvas_line(&c, x0, y0, x1, y1, LAYER_ACTUAL);
            for (int i = 0; i < 64; i++)
                set += c.px[i] != LAYER_NONE;
            assert_int_equal(c.px[y0 * c.width + x0], LAYER_ACTUAL);
            assert_int_equal(c.px[y1 * c.width + x1], LAYER_ACTUAL);
            assert_int_equal(set, (dx > dy ? dx : dy) + 1);
        }
    }
    alarm(0);
    /* The line that hung: (41, 26) to (43, 25). */
    canvas_free(&c);
    assert_true(canvas_init(&c, CANVAS_ASCII, 50, 30));
    alarm(10);
    canvas_line(&c, 41, 26, 43, 25, LAYER_ACTUAL);
    alarm(0);
    assert_int_equal(c.px[25 * c.width + 43], LAYER_ACTUAL);
    canvas_free(&c);
}

/* In ASCII a cell is a pixel and each layer has its character. */
static void ascii_cells(void **state)
{
    struct canvas c;
    enum canvas_layer layer;

    (void)state;
    assert_true(canvas_init(&c, CANVAS_ASCII, 4, 1));
    canvas_set(&c, 0, 0, LAYER_BAND);
    canvas_set(&c, 1, 0, LAYER_SCHEDULE);
    canvas_set(&c, 2, 0, LAYER_ACTUAL);
    canvas_set(&c, 3, 0, LAYER_ACTUAL_OUT);
    assert_int_equal(canvas_cell(&c, 0, 0, &layer), L'.');
    assert_int_equal(canvas_cell(&c, 1, 0, &layer), L'-');
    assert_int_equal(canvas_cell(&c, 2, 0, &layer), L'#');
    assert_int_equal(canvas_cell(&c, 3, 0, &layer), L'@');
    assert_int_equal(layer, LAYER_ACTUAL_OUT);
    canvas_free(&c);
}

static bool inside(const struct rect *r, int cols, int rows)
{
    return r->x >= 0 && r->y >= 0 && r->w > 0 && r->h > 0 && r->x + r->w <= cols
           && r->y + r->h <= rows;
}

/* From 80 x 24 up everything has its place, the gauges keep their height
 * and the trace takes the rest; below, the too-small screen. */
static void layouts(void **state)
{
    static const int sizes[][2] = { { 80, 24 }, { 100, 30 }, { 120, 40 }, { 200, 60 }, { 81, 25 } };
    struct layout l;

    (void)state;
    for (size_t i = 0; i < sizeof sizes / sizeof sizes[0]; i++) {
        int cols = sizes[i][0], rows = sizes[i][1];

        layout_compute(cols, rows, &l);
        assert_false(l.too_small);
        assert_true(inside(&l.title, cols, rows));
        assert_true(inside(&l.trace, cols, rows));
        assert_true(inside(&l.annunciators, cols, rows));
        assert_true(inside(&l.status, cols, rows));
        assert_int_equal(l.trace.h, rows - 11);
        assert_int_equal(l.trace.y, l.title.y + 1);
        /* The gauges' columns side by side under the trace and its rule. */
        assert_int_equal(l.gauges[0].y, l.trace.y + l.trace.h + 1);
        assert_int_equal(l.gauges[0].x, 0);
        for (int g = 0; g < 3; g++) {
            assert_true(inside(&l.gauges[g], cols, rows));
            assert_int_equal(l.gauges[g].h, LAYOUT_GAUGE_ROWS);
            assert_true(l.gauges[g].w >= 26);
            if (g > 0)
                assert_int_equal(l.gauges[g].x, l.gauges[g - 1].x + l.gauges[g - 1].w);
        }
        assert_int_equal(l.gauges[2].x + l.gauges[2].w, cols);
        assert_int_equal(l.annunciators.y, l.gauges[0].y + LAYOUT_GAUGE_ROWS);
        assert_int_equal(l.status.y, rows - 1);
    }
    layout_compute(79, 24, &l);
    assert_true(l.too_small);
    layout_compute(80, 23, &l);
    assert_true(l.too_small);
    layout_compute(60, 20, &l);
    assert_true(l.too_small);
}

/* The keys the issue names, and the help lists every one of them. */
static void keys(void **state)
{
    static const struct {
        int ch;
        enum action act;
        int arg;
    } k[] = {
        { KEY_UP, ACT_PEDAL, 1 }, { 'k', ACT_PEDAL, 1 }, { KEY_DOWN, ACT_PEDAL, -1 },
        { 'j', ACT_PEDAL, -1 }, { KEY_PPAGE, ACT_PEDAL_BIG, 1 }, { KEY_NPAGE, ACT_PEDAL_BIG, -1 },
        { '0', ACT_PEDAL_SET, 0 }, { '7', ACT_PEDAL_SET, 7 }, { ' ', ACT_BRAKE, 0 },
        { 'b', ACT_BRAKE, 0 }, { 'B', ACT_BRAKE_FULL, 0 }, { 'm', ACT_MANUAL, 0 },
        { 'c', ACT_HAND_OVER, 1 }, { 'l', ACT_HAND_OVER, 2 }, { 'o', ACT_HAND_OVER, 0 },
        { 'C', ACT_HAND_OVER, 1 },
        { 'e', ACT_CLUTCH, 0 }, { 'E', ACT_CLUTCH_AUTO, 0 }, { '?', ACT_HELP, 0 },
        { KEY_F(1), ACT_HELP, 0 }, { 'q', ACT_QUIT, 0 }, { 'p', ACT_PAUSE, 0 },
        { '+', ACT_FASTER, 0 }, { '-', ACT_SLOWER, 0 }, { 'r', ACT_RESTART, 0 },
        { 12, ACT_REDRAW, 0 }, { '.', ACT_STEP, 0 }, { '>', ACT_STEP_SECOND, 0 },
        { 'y', ACT_YES, 0 }, { 'n', ACT_NO, 0 }, { KEY_RESIZE, ACT_RESIZE, 0 },
        { 'x', ACT_NONE, 0 },
    };
    static const char *const listed[] = { "Up k", "PgUp", "0-9", "space b", "e / E", "m", "c",
                                          "l", "o", "p", ". / >", "+ / -", "r", "Ctrl-L", "? F1",
                                          "q" };

    struct key_help help[KEYS_HELP_MAX];
    int n = keys_help_lines(help);

    (void)state;
    /* The hand-over keys are the table's: the operator, micro and LQR rows. */
    assert_string_equal(sim_driver_class_at(0)->name, "operator");
    assert_string_equal(sim_driver_class_at(1)->name, "micro");
    assert_string_equal(sim_driver_class_at(2)->name, "lqr");
    for (size_t i = 0; i < sizeof k / sizeof k[0]; i++) {
        struct key_action a = keys_decode(k[i].ch);

        assert_int_equal(a.act, k[i].act);
        assert_int_equal(a.arg, k[i].arg);
    }
    /* Every line fits the help's box at 80 columns: 16 for the keys, 58
     * for what they do. */
    for (int h = 0; h < n; h++)
        if (fit_columns(help[h].keys) > 15 || fit_columns(help[h].what) > 58)
            fail_msg("the help's '%s' does not fit: %s", help[h].keys, help[h].what);
    for (size_t i = 0; i < sizeof listed / sizeof listed[0]; i++) {
        bool found = false;

        for (int h = 0; h < n; h++)
            found = found || strncmp(help[h].keys, listed[i], strlen(listed[i])) == 0;
        if (!found)
            fail_msg("the help does not list '%s'", listed[i]);
    }
}

/* The rates by the command line's names, their labels and factors. */
static void rates(void **state)
{
    int r = -1;

    (void)state;
    assert_true(rate_parse("1", &r));
    assert_int_equal(r, RATE_ONE);
    ENSURE_NEAR(rate_factor(r), 1.0, 0.0);
    assert_string_equal(rate_label(r, false), "1x");
    assert_string_equal(rate_label(r, true), "1\u00d7");
    assert_true(rate_parse("0.25", &r));
    assert_int_equal(r, 0);
    assert_string_equal(rate_label(r, false), "1/4x");
    assert_true(rate_parse("1/2", &r));
    assert_int_equal(r, 1);
    assert_true(rate_parse("max", &r));
    assert_int_equal(r, RATE_MAX);
    assert_true(isinf(rate_factor(r)));
    r = 5;
    assert_false(rate_parse("3", &r));
    assert_false(rate_parse("2x", &r));
    assert_int_equal(r, 5);   /* untouched by a name that is not a rate */
}

/* A message is up for its seconds, longer once held, gone once cleared;
 * the schedule's and the end's words. */
static void status_words(void **state)
{
    struct status st = { "", 0.0 };
    struct session s;

    (void)state;
    assert_null(status_showing(&st, 0.0));
    status_say(&st, 10.0, "rate %s", "2x");
    assert_string_equal(status_showing(&st, 10.0), "rate 2x");
    assert_non_null(status_showing(&st, 10.0 + STATUS_SHOW_S - 0.01));
    assert_null(status_showing(&st, 10.0 + STATUS_SHOW_S));
    status_hold(&st, 10.0, 3.0 * STATUS_SHOW_S);
    assert_non_null(status_showing(&st, 10.0 + 2.0 * STATUS_SHOW_S));
    status_clear(&st);
    assert_null(status_showing(&st, 10.0));
    assert_string_equal(status_schedule_label("udds"), "FUDS");
    assert_string_equal(status_schedule_label("hwfet"), "hwfet");
    memset(&s, 0, sizeof s);
    s.totals.end = SIM_END_BATTERY;
    assert_string_equal(status_end_reason(&s), "The battery is exhausted");
    s.totals.end = SIM_END_SCHEDULE;
    assert_string_equal(status_end_reason(&s), "The schedule is done");
    s.stopped = true;
    assert_string_equal(status_end_reason(&s),
                        "The recording stops here, where the drive was saved");
    s.failed = SIM_ENUMERIC;
    assert_string_equal(status_end_reason(&s), "Stopped: the simulation failed");
}

/* A wrapped line as text. */
static void line_text(const char *text, const struct fit_line *l, char *out, size_t n)
{
    snprintf(out, n, "%.*s", l->len, text + l->from);
}

/* Text made to fit: the first form that fits, a message wrapped at its
 * spaces (never within a word that fits a line), a long path broken after
 * a slash; and a driver's name said shorter by rule, never cut. */
static void fitting_text(void **state)
{
    static const char msg[] = "fails.lua:4: the speed estimator lost its lock on the "
                              "wheel-speed sensor (at t = 100.125 s)";
    const char *const forms[] = { "r  drive again  q  quit", "r again  q quit", "q" };
    static const struct {
        const char *name;
        int width;
        const char *said;
    } names[] = {
        { "LQR case 8", 20, "LQR case 8" }, { "LQR case 8", 6, "LQR 8" },
        { "LQR case 8", 3, "L8" },          { "micro 1", 4, "m1" },
        { "micro 1", 1, "m" },              { "lua /home/someone/pi.lua", 12, "lua pi.lua" },
        { "exec python3 decks/pi-speed.py", 20, "exec pi-speed.py" },
        { "you (70 %)", 8, "you" },         { "operator", 5, "o" },
        { "operator", 0, "" },
    };
    struct fit_line lines[8];
    char line[128], name[64];
    int n;

    (void)state;
    assert_int_equal(fit_columns("1\u00d7 \u2588\u2591"), 5);
    assert_string_equal(fit_first(80, forms, 3), forms[0]);
    assert_string_equal(fit_first(16, forms, 3), forms[1]);
    assert_string_equal(fit_first(2, forms, 3), "q");
    n = fit_wrap(msg, 30, lines, 8);
    assert_int_equal(n, 4);
    line_text(msg, &lines[0], line, sizeof line);
    assert_string_equal(line, "fails.lua:4: the speed");
    line_text(msg, &lines[1], line, sizeof line);
    assert_string_equal(line, "estimator lost its lock on the");
    line_text(msg, &lines[2], line, sizeof line);
    assert_string_equal(line, "wheel-speed sensor (at t =");
    line_text(msg, &lines[3], line, sizeof line);
    assert_string_equal(line, "100.125 s)");
    for (int i = 0; i < n; i++)
        assert_true(lines[i].len <= 30);
    /* A newline ends a line; a word longer than a line breaks after a '/'. */
    n = fit_wrap("a\nb", 10, lines, 8);
    assert_int_equal(n, 2);
    n = fit_wrap("/home/someone/controllers/pi.lua: no", 20, lines, 8);
    line_text("/home/someone/controllers/pi.lua: no", &lines[0], line, sizeof line);
    assert_string_equal(line, "/home/someone/");
    assert_int_equal(fit_wrap("", 10, lines, 8), 0);
    /* Names: whole, then by rule. */
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
        fit_name(names[i].name, names[i].width, name, sizeof name);
        assert_string_equal(name, names[i].said);
    }
}

/* xterm's 256-colour palette past its 16 themeable entries: the 6 x 6 x 6
 * cube, then 24 greys. */
static void xterm_rgb(int i, double rgb[3])
{
    static const int level[6] = { 0, 95, 135, 175, 215, 255 };

    if (i >= 232) {
        rgb[0] = rgb[1] = rgb[2] = 8 + 10 * (i - 232);
        return;
    }
    i -= 16;
    rgb[0] = level[i / 36];
    rgb[1] = level[(i / 6) % 6];
    rgb[2] = level[i % 6];
}

/* WCAG 2's relative luminance of an sRGB colour (0-255 a channel). */
static double luminance(const double rgb[3])
{
    static const double weight[3] = { 0.2126, 0.7152, 0.0722 };
    double y = 0.0;

    for (int k = 0; k < 3; k++) {
        double c = rgb[k] / 255.0;

        y += weight[k] * (c <= 0.03928 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4));
    }
    return y;
}

static double contrast(double a, double b)
{
    return (fmax(a, b) + 0.05) / (fmin(a, b) + 0.05);
}

static double entry_luminance(int i)
{
    double rgb[3];

    xterm_rgb(i, rgb);
    return luminance(rgb);
}

/* Every look on 256 colours reads on a white terminal and a black one: a
 * colour on the terminal's background at least 3:1 against both, a colour
 * with its own background (the title, a lit annunciator, the band's shade)
 * that background 3:1 against both and its text 3:1 against it.  All are
 * entries 16-255, which terminals do not re-theme. */
static void colours_read_on_any_background(void **state)
{
    struct theme_swatch sw[64];
    int n = theme_swatches(sw, 64);
    bool shaded = false, lit = false;

    (void)state;
    ENSURE_NEAR(contrast(entry_luminance(231), entry_luminance(16)), 21.0, 1e-9);
    ENSURE_NEAR(contrast(entry_luminance(136), 1.0), 3.34, 0.005);   /* the schedule */
    assert_true(n >= 20);
    for (int i = 0; i < n; i++) {
        double fg, bg;

        if (sw[i].fg < 16 || sw[i].fg > 255 || (sw[i].bg != -1 && sw[i].bg < 16))
            fail_msg("%s: entry %d on %d is not one of the fixed 16-255", sw[i].what, sw[i].fg,
                     sw[i].bg);
        fg = entry_luminance(sw[i].fg);
        if (sw[i].bg == -1) {
            if (contrast(fg, 1.0) < 3.0 || contrast(fg, 0.0) < 3.0)
                fail_msg("%s (%d): %.2f:1 on white, %.2f:1 on black", sw[i].what, sw[i].fg,
                         contrast(fg, 1.0), contrast(fg, 0.0));
            continue;
        }
        bg = entry_luminance(sw[i].bg);
        if (contrast(bg, 1.0) < 3.0 || contrast(bg, 0.0) < 3.0 || contrast(fg, bg) < 3.0)
            fail_msg("%s (%d on %d): its background %.2f:1 on white, %.2f:1 on black, "
                     "itself %.2f:1 on it",
                     sw[i].what, sw[i].fg, sw[i].bg, contrast(bg, 1.0), contrast(bg, 0.0),
                     contrast(fg, bg));
        shaded = shaded || strstr(sw[i].what, "over the shade") != NULL;
        lit = lit || (strcmp(sw[i].what, "an annunciator, lit") == 0 && sw[i].fg == 16);
    }
    assert_true(shaded);
    assert_true(lit);   /* a true black on its colour */
}

/* The speed axis's labels, 0 on the bottom row, are the same number of
 * rows apart (at least two) at every height from 80 x 24 up, each on its
 * row's bottom pixel, and the axis reaches the schedule's top. */
static void speed_labels_evenly_spaced(void **state)
{
    struct canvas c = { 0 };
    struct plot p = { 0 };

    (void)state;
    for (int h = 5; h <= 62; h++) {
        struct rect r = { 0, 1, 80, h };

        assert_true(plot_begin(&p, &c, &r, true, true, 0.0, 1.0, 100.0, -1));
        assert_true(p.tick_rows >= 2 || h < 8);
        assert_true(p.top_kmh >= 100.0);
        for (int k = 0, row = p.rows - 1; row >= 0; k++, row -= p.tick_rows) {
            int px = plot_px_of_kmh(&p, k * p.tick_kmh);

            assert_int_equal(px / p.ph, row);
            assert_int_equal(px % p.ph, p.ph - 1);
        }
    }
    plot_free(&p);
    canvas_free(&c);
}

/* Your speed is heavier than the schedule: three pixels deep in Braille
 * where the schedule's line is one, so that it reads by weight without
 * colour. */
static void speed_heavier_than_schedule(void **state)
{
    double ts[40], kmh[40];
    struct canvas c = { 0 };
    struct plot p = { 0 };
    struct rect r = { 0, 1, 40, 20 };

    (void)state;
    for (int i = 0; i < 40; i++) {
        ts[i] = i * 0.5;
        kmh[i] = 40.0;
    }
    assert_true(plot_begin(&p, &c, &r, true, true, 0.0, 1.0, 100.0, -1));
    for (int x = 0; x < c.width; x++) {
        p.band_lo[x] = 36.0;
        p.band_hi[x] = 44.0;
    }
    plot_series(&p, ts, kmh, NULL, 40, LAYER_ACTUAL, PLOT_HEAVY);
    canvas_line(&c, 0, plot_px_of_kmh(&p, 20.0), c.width - 1, plot_px_of_kmh(&p, 20.0),
                LAYER_SCHEDULE);
    for (int x = 2; x < 30; x++) {
        int speed = 0, sched = 0;

        for (int y = 0; y < c.height; y++) {
            speed += c.px[y * c.width + x] == LAYER_ACTUAL;
            sched += c.px[y * c.width + x] == LAYER_SCHEDULE;
        }
        assert_int_equal(speed, 3);
        assert_int_equal(sched, 1);
    }
    plot_free(&p);
    canvas_free(&c);
}

/* A dashboard's state without a terminal: the reference deck over the
 * FUDS at 1 s increments, you at the pedal, nothing to save it with. */
struct bench {
    struct sim_config cfg;
    struct sim_schedule *sched;
    struct dash_options o;
    struct dash d;
};

static struct bench *bench_open(void)
{
    struct bench *b = calloc(1, sizeof *b);
    struct sim_diags diags = { .file = "t" };

    assert_non_null(b);
    fixture_config("testbed.deck", &b->cfg);
    assert_int_equal(sim_schedule_make(&b->cfg.schedule, SIM_COMPAT_DEFAULT, &b->sched, &diags),
                     SIM_OK);
    b->o.rate = RATE_ONE;
    assert_int_equal(session_start(&b->d.drive, &b->cfg, b->sched, 1.0), SIM_OK);
    b->d.opts = &b->o;
    b->d.rate = RATE_ONE;
    b->d.saved_events = -1;
    b->d.now = 100.0;
    b->d.deck_name = "testbed.deck";
    b->d.schedule_name = sim_schedule_name(b->sched);
    layout_compute(120, 40, &b->d.layout);
    b->d.cols = 120;
    b->d.rows = 40;
    return b;
}

static void bench_close(struct bench *b)
{
    session_stop(&b->d.drive);
    sim_schedule_free(b->sched);
    free(b);
}

/* Where a cell's braille has a dot at pixel (x, y) of it. */
static bool has_dot(wchar_t ch, int x, int y)
{
    static const unsigned char bit[4][2] = { { 0x01, 0x08 }, { 0x02, 0x10 }, { 0x04, 0x20 },
                                             { 0x40, 0x80 } };

    return ch >= 0x2800 && ch <= 0x28ff && ((ch - 0x2800) & bit[y][x]) != 0;
}

/* Where a cell draws an edge of the band, in rows: its eighths' boundary,
 * or its top (shaded) or bottom (not) for the upper edge, the other way
 * for the lower. */
static double drawn_edge(const struct plot_cell *c, int row, bool upper)
{
    switch (c->shade) {
    case PLOT_SHADE_LOWER:
        return row + 1.0 - c->eighths / 8.0;
    case PLOT_SHADE_UPPER:
        return row + c->eighths / 8.0;
    case PLOT_SHADE_FULL:
        return upper ? row : row + 1.0;
    case PLOT_SHADE_NONE:
        break;
    }
    return upper ? row + 1.0 : row;
}

/* The band drawn to its true width: at 120 x 40 over the FUDS as micro 3
 * drives it, each edge of every column is within 1 km/h of the band at the
 * column's middle: an eighths block where the cell has nothing else, the
 * edge's own dot in a line's glyph where one crosses it. */
static void band_edges_true(void **state)
{
    struct bench *b = bench_open();
    struct sim_driver_spec micro = { .cls = sim_driver_class_find("micro"), .variant = 3 };
    struct canvas c = { 0 };
    struct plot p = { 0 };
    struct session *s = &b->d.drive;
    int checked = 0, in_lines = 0, eighths = 0;

    (void)state;
    assert_int_equal(session_set_driver(s, &micro), SIM_OK);
    while (sim_time(s->sim) < 300.0)
        session_step(s);
    assert_true(plot_begin(&p, &c, &b->d.layout.trace, true, true, sim_time(s->sim) - 80.0, 1.0,
                           plot_top_kmh(b->sched), 80));
    plot_schedule(&p, s, false);
    plot_series(&p, s->hist_t, s->hist_kmh, NULL, s->hist_n, LAYER_ACTUAL, PLOT_HEAVY);
    for (int col = 0; col < p.cols; col++) {
        double lo, hi, t = p.t0 + (col + 0.5) * p.s_per_col;

        session_band(s, t, &lo, &hi);
        for (int upper = 0; upper <= 1; upper++) {
            double kmh = upper ? hi : lo, e = plot_row_of_kmh(&p, kmh), off;
            int row = (int)floor(e), y = plot_px_of_kmh(&p, kmh);
            struct plot_cell cell;

            if (kmh <= 0.0 || row < 0 || row >= p.rows)
                continue;
            plot_cell_at(&p, col, row, &cell);
            if (cell.layer > LAYER_BAND) {
                /* A line crosses the edge: the edge's dot is in its glyph. */
                assert_true(has_dot(cell.ch, 0, y % p.ph) || has_dot(cell.ch, 1, y % p.ph));
                off = fabs((y + 0.5) / p.ph - e);
                in_lines++;
            } else {
                off = fabs(drawn_edge(&cell, row, upper) - e);
                eighths += cell.shade == PLOT_SHADE_LOWER || cell.shade == PLOT_SHADE_UPPER;
            }
            if (off * p.kmh_per_px * p.ph > 1.0)
                fail_msg("column %d, %s edge %.1f km/h: drawn %.2f km/h off", col,
                         upper ? "upper" : "lower", kmh, off * p.kmh_per_px * p.ph);
            checked++;
        }
    }
    assert_true(checked > 100);
    assert_true(in_lines > 0 && eighths > 0);
    plot_free(&p);
    canvas_free(&c);
    bench_close(b);
}

/* Keys as each overlay takes them: the help closes on any key, the pace
 * and the pedal change the drive, a question guards a drive not saved. */
static void input_keys(void **state)
{
    struct bench *b = bench_open();
    struct dash *d = &b->d;

    (void)state;
    assert_false(dash_input_key(d, '?'));
    assert_int_equal(d->overlay, OVERLAY_HELP);
    assert_false(dash_input_key(d, 'k'));   /* closes the help; the pedal stays */
    assert_int_equal(d->overlay, OVERLAY_NONE);
    assert_int_equal(d->drive.pedal, 0);
    assert_false(dash_input_key(d, 'k'));
    assert_int_equal(d->drive.pedal, 1);
    assert_false(dash_input_key(d, '+'));
    assert_int_equal(d->rate, RATE_ONE + 1);
    assert_string_equal(status_showing(&d->status, d->now), "rate 2x");
    assert_false(dash_input_key(d, '.'));   /* not paused: says so, steps nothing */
    assert_int_equal(d->drive.k, 0);
    assert_false(dash_input_key(d, 'p'));
    assert_true(d->paused);
    assert_false(dash_input_key(d, '>'));   /* a second: one increment of 1 s */
    assert_int_equal(d->drive.k, 1);
    /* A drive now to lose: q asks, n goes back, q y quits. */
    assert_false(dash_input_key(d, 'q'));
    assert_int_equal(d->overlay, OVERLAY_CONFIRM_QUIT);
    assert_false(dash_input_key(d, 'n'));
    assert_int_equal(d->overlay, OVERLAY_NONE);
    assert_false(dash_input_key(d, 'q'));
    assert_true(dash_input_key(d, 'y'));
    /* Too small a screen to ask: q, and q again. */
    d->overlay = OVERLAY_NONE;
    layout_compute(60, 20, &d->layout);
    assert_false(dash_input_key(d, 'q'));
    assert_true(d->quit_armed);
    assert_true(dash_input_key(d, 'q'));
    bench_close(b);
}

/* Once the drive is over, the keys that work under its picture do, the
 * car's controls do not, and a question goes back to the end. */
static void input_at_end(void **state)
{
    struct bench *b = bench_open();
    struct dash *d = &b->d;

    (void)state;
    while (!d->drive.ended)
        session_step(&d->drive);
    dash_pace_notice(d);
    assert_int_equal(d->overlay, OVERLAY_END);
    assert_false(dash_input_key(d, 'c'));   /* a hand-over: nothing at the end */
    assert_null(d->drive.who.cls);
    assert_false(dash_input_key(d, '+'));
    assert_int_equal(d->rate, RATE_ONE);
    assert_false(dash_input_key(d, 'p'));
    assert_true(d->paused);
    assert_false(dash_input_key(d, 'r'));
    assert_int_equal(d->overlay, OVERLAY_CONFIRM_RESTART);
    assert_false(dash_input_key(d, 'x'));
    assert_int_equal(d->overlay, OVERLAY_END);
    assert_false(dash_input_key(d, 'w'));   /* the whole picture: for replays */
    assert_false(d->whole.shown);
    assert_non_null(strstr(status_showing(&d->status, d->now), "is for replays"));
    bench_close(b);
}

/* Under the whole drive's picture + and - zoom it, Left and Right pan it
 * and Home shows it all, where they are the rate and seeking elsewhere;
 * the frame says what of it is shown. */
static void zoom_at_end(void **state)
{
    struct bench *b = bench_open();
    struct dash *d = &b->d;
    struct dash_frame f;
    double all;

    (void)state;
    while (!d->drive.ended)
        session_step(&d->drive);
    dash_pace_notice(d);
    frame_fill(&f, d);
    all = f.picture_all_s;
    ENSURE_NEAR(all, sim_schedule_duration(b->sched), 1e-9);
    ENSURE_NEAR(f.picture_from_s, 0.0, 0.0);
    ENSURE_NEAR(f.picture_span_s, all, 0.0);
    assert_false(dash_input_key(d, '+'));
    frame_fill(&f, d);
    assert_int_equal(d->rate, RATE_ONE);
    ENSURE_NEAR(f.picture_span_s, all / 2.0, 1e-9);
    ENSURE_NEAR(f.picture_from_s, all / 4.0, 1e-9);
    assert_false(dash_input_key(d, KEY_RIGHT));
    frame_fill(&f, d);
    ENSURE_NEAR(f.picture_from_s, all / 4.0 + all / 8.0, 1e-9);
    for (int i = 0; i < 10; i++)
        assert_false(dash_input_key(d, KEY_RIGHT));   /* no further than the end */
    frame_fill(&f, d);
    ENSURE_NEAR(f.picture_from_s + f.picture_span_s, all, 1e-9);
    assert_false(dash_input_key(d, KEY_HOME));
    frame_fill(&f, d);
    ENSURE_NEAR(f.picture_span_s, all, 0.0);
    assert_false(dash_input_key(d, '+'));
    assert_false(dash_input_key(d, '-'));
    frame_fill(&f, d);
    ENSURE_NEAR(f.picture_span_s, all, 0.0);
    assert_int_equal(d->overlay, OVERLAY_END);
    bench_close(b);
}

/* A controller of yours that fails holds the drive where it failed under
 * a box with its whole message (the frame has it); the key that closes
 * the box is not taken as a control, and you drive, the accelerator off. */
static void input_after_a_fault(void **state)
{
    struct sim_driver_spec lua = fixture_lua(fixture_lua_failing);
    struct bench *b = bench_open();
    struct dash *d = &b->d;
    struct dash_frame f;
    long k;

    (void)state;
    d->drive.forgiving = true;
    assert_int_equal(session_set_driver(&d->drive, &lua), SIM_OK);
    d->paused = true;
    dash_pace_step(d, 30);
    assert_int_equal(d->overlay, OVERLAY_FAULT);
    assert_true(dash_pace_held(d));
    k = d->drive.k;
    assert_true(k >= 11 && k <= 12);   /* stopped where it failed, not 30 s on */
    frame_fill(&f, d);
    assert_int_equal(f.overlay, OVERLAY_FAULT);
    assert_non_null(strstr(f.fault_text, "t.lua:2: the estimator is gone"));
    assert_false(f.fault_taking);
    assert_false(session_controlled(&d->drive));
    assert_false(dash_input_key(d, 'k'));   /* closes the box; not a notch */
    assert_int_equal(d->overlay, OVERLAY_NONE);
    assert_int_equal(d->drive.pedal, 0);
    assert_non_null(strstr(status_showing(&d->status, d->now), "the accelerator off"));
    assert_false(dash_input_key(d, 'k'));
    assert_int_equal(d->drive.pedal, 1);
    bench_close(b);
}

/* The frame says what the state is: the status text while it is up, the
 * rate's label, the trace while the drive runs and its picture at the end. */
static void frames(void **state)
{
    struct bench *b = bench_open();
    struct dash *d = &b->d;
    struct dash_frame f;

    (void)state;
    frame_fill(&f, d);
    assert_ptr_equal(f.drive, &d->drive);
    assert_null(f.message);
    assert_string_equal(f.rate, "1x");
    assert_string_equal(f.schedule, "FUDS");
    assert_null(f.picture);
    assert_false(f.replay);
    ENSURE_NEAR(f.replay_s, sim_schedule_duration(b->sched), 1e-9);
    dash_say(d, "hello");
    frame_fill(&f, d);
    assert_string_equal(f.message, "hello");
    d->now += STATUS_SHOW_S;
    frame_fill(&f, d);
    assert_null(f.message);
    while (!d->drive.ended)
        session_step(&d->drive);
    frame_fill(&f, d);
    assert_ptr_equal(f.picture, &d->drive);
    assert_false(f.picture_marks_now);
    assert_string_equal(f.picture_title, "The schedule is done");
    bench_close(b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(braille_cells),
        cmocka_unit_test(lines),
        cmocka_unit_test(lines_reach_their_ends),
        cmocka_unit_test(ascii_cells),
        cmocka_unit_test(layouts),
        cmocka_unit_test(keys),
        cmocka_unit_test(rates),
        cmocka_unit_test(status_words),
        cmocka_unit_test(fitting_text),
        cmocka_unit_test(colours_read_on_any_background),
        cmocka_unit_test(speed_labels_evenly_spaced),
        cmocka_unit_test(speed_heavier_than_schedule),
        cmocka_unit_test(band_edges_true),
        cmocka_unit_test(input_keys),
        cmocka_unit_test(input_at_end),
        cmocka_unit_test(zoom_at_end),
        cmocka_unit_test(input_after_a_fault),
        cmocka_unit_test(frames),
    };

    ensure_main();
    return cmocka_run_group_tests(tests, NULL, NULL);
}
