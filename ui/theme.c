/*
 * theme.c - styles as colour pairs plus attributes (theme.h).
 *
 * The 256-colour entries and their contrast against white and black
 * (WCAG 2 relative luminance of xterm's palette: the cube's levels 0, 95,
 * 135, 175, 215, 255, the greys 8 + 10 k); tests/test_ui.c computes them
 * again and holds every look to 3:1.
 *
 *   entry          used for                       white   black
 *    25 #005faf    the band's shade                6.45    3.26
 *    28 #008700    speed, bars, a stretch          4.70    4.47
 *    30 #008787    labels                          4.36    4.82
 *    31 #0087af    the title, a stretch            4.13    5.08
 *    97 #875faf    a stretch                       4.90    4.29
 *   133 #af5faf    a ghost, a stretch              4.13    5.08
 *   136 #af8700    the schedule, lit, warnings     3.34    6.29
 *   160 #d70000    outside the band, alarms        5.40    3.89
 *   244 #808080    dim text, unlit annunciators    3.95    5.32
 *
 * Over the shade (25) the lines are lighter: the schedule 222 (4.71:1
 * against the shade), the speed 120 (5.12), outside the band 217 (3.69), a
 * ghost 219 (3.94).  Text on a colour is a true black (16), never bold
 * black, which xterm shows as its bright black, a grey; or white (231).
 */
#include <stdlib.h>

#include "theme.h"

static bool use_color;
static bool have_256;

/* Pair numbers: one per style, and per trace layer outside and inside the
 * band's corridor. */
enum {
    PAIR_STYLE = 1,
    PAIR_LAYER = PAIR_STYLE + STYLE_COUNT,
    PAIR_CORRIDOR = PAIR_LAYER + LAYER_COUNT
};

#define DEFAULT (-1)                 /* the terminal's own colour */
#define SHADE_256 25                 /* the band's corridor */
#define BLACK_256 16                 /* a true black, whatever the terminal's colour 0 */
#define WHITE_256 231

static const struct {
    const char *what;
    short fg256, bg256;              /* on 256 colours */
    short fg8, bg8;                  /* on 8 */
    attr_t mono;                     /* the attribute without colour */
    attr_t extra256, extra8;         /* added with colour: 256 colours, 8 */
} styles[STYLE_COUNT] = {
    [STYLE_NORMAL] = { "text", DEFAULT, DEFAULT, DEFAULT, DEFAULT, A_NORMAL, A_NORMAL, A_NORMAL },
    [STYLE_TITLE] = { "the title", BLACK_256, 31, COLOR_BLACK, COLOR_CYAN, A_REVERSE, A_NORMAL,
                      A_NORMAL },
    [STYLE_LABEL] = { "labels", 30, DEFAULT, COLOR_CYAN, DEFAULT, A_NORMAL, A_NORMAL, A_NORMAL },
    [STYLE_VALUE] = { "values", DEFAULT, DEFAULT, DEFAULT, DEFAULT, A_BOLD, A_BOLD, A_BOLD },
    [STYLE_BAR] = { "a bar", 28, DEFAULT, COLOR_GREEN, DEFAULT, A_NORMAL, A_NORMAL, A_NORMAL },
    [STYLE_BAR_WARN] = { "a bar, warning", 136, DEFAULT, COLOR_YELLOW, DEFAULT, A_BOLD, A_BOLD,
                         A_BOLD },
    [STYLE_BAR_ALARM] = { "a bar, alarm", 160, DEFAULT, COLOR_RED, DEFAULT, A_BOLD, A_BOLD,
                          A_BOLD },
    [STYLE_ANN_OFF] = { "an annunciator, unlit", 244, DEFAULT, DEFAULT, DEFAULT, A_DIM,
                        A_NORMAL, A_DIM },
    /* Lit: black on amber, never bold (bold black is a grey in xterm). */
    [STYLE_ANN_ON] = { "an annunciator, lit", BLACK_256, 136, COLOR_BLACK, COLOR_YELLOW,
                       A_REVERSE | A_BOLD, A_NORMAL, A_NORMAL },
    [STYLE_ANN_ALARM] = { "an annunciator, alarm", WHITE_256, 160, COLOR_WHITE, COLOR_RED,
                          A_REVERSE | A_BOLD, A_BOLD, A_BOLD },
    [STYLE_DIM] = { "dim text", 244, DEFAULT, DEFAULT, DEFAULT, A_DIM, A_NORMAL, A_DIM },
    /* Who drove a stretch: black on a colour a driver; without colour,
     * reversed and in turn bold. */
    [STYLE_WHO_0] = { "a stretch", BLACK_256, 28, COLOR_BLACK, COLOR_GREEN, A_REVERSE,
                      A_NORMAL, A_NORMAL },
    [STYLE_WHO_1] = { "a stretch", BLACK_256, 133, COLOR_BLACK, COLOR_MAGENTA,
                      A_REVERSE | A_BOLD, A_NORMAL, A_NORMAL },
    [STYLE_WHO_2] = { "a stretch", BLACK_256, 31, COLOR_BLACK, COLOR_CYAN, A_REVERSE, A_NORMAL,
                      A_NORMAL },
    [STYLE_WHO_3] = { "a stretch", BLACK_256, 136, COLOR_BLACK, COLOR_YELLOW,
                      A_REVERSE | A_BOLD, A_NORMAL, A_NORMAL },
    [STYLE_WHO_4] = { "a stretch", BLACK_256, 97, COLOR_BLACK, COLOR_WHITE, A_REVERSE,
                      A_NORMAL, A_NORMAL },
};

static const struct {
    const char *what, *what_shaded;
    short fg256, shaded256;          /* on the background, and over the shade */
    short fg8;
    attr_t mono, extra;
} layers[LAYER_COUNT] = {
    /* Without colour: the band's edges dim dots, the schedule a plain line,
     * the ghost a dim dashed one, your speed a heavy (bold) line, and
     * outside the band underlined as well. */
    [LAYER_NONE] = { NULL, NULL, DEFAULT, WHITE_256, DEFAULT, A_NORMAL, A_NORMAL },
    [LAYER_BAND] = { "the band's edge", NULL, SHADE_256, WHITE_256, COLOR_BLUE, A_DIM,
                     A_NORMAL },
    [LAYER_SCHEDULE] = { "the schedule", "the schedule over the shade", 136, 222,
                         COLOR_YELLOW, A_NORMAL, A_NORMAL },
    [LAYER_GHOST] = { "a ghost", "a ghost over the shade", 133, 219, COLOR_MAGENTA, A_DIM,
                      A_NORMAL },
    [LAYER_ACTUAL] = { "your speed", "your speed over the shade", 28, 120, COLOR_GREEN,
                       A_BOLD, A_BOLD },
    [LAYER_ACTUAL_OUT] = { "outside the band", "outside the band over the shade", 160, 217,
                           COLOR_RED, A_BOLD | A_UNDERLINE, A_BOLD | A_UNDERLINE },
};

bool theme_color_wanted(bool no_color_option)
{
    const char *nc = getenv("NO_COLOR");

    return !no_color_option && (nc == NULL || nc[0] == '\0');
}

/* A colour as the terminal can have it: its own default where it keeps
 * one, else white on black. */
static short colour(short c, short fallback, bool have_default)
{
    return c >= 0 || have_default ? c : fallback;
}

void theme_init(bool want_color)
{
    bool dflt;

    use_color = want_color && has_colors() && start_color() == OK;
    if (!use_color)
        return;
    have_256 = COLORS >= 256;
    dflt = use_default_colors() == OK;
    for (int i = 0; i < STYLE_COUNT; i++)
        init_pair((short)(PAIR_STYLE + i),
                  colour(have_256 ? styles[i].fg256 : styles[i].fg8, COLOR_WHITE, dflt),
                  colour(have_256 ? styles[i].bg256 : styles[i].bg8, COLOR_BLACK, dflt));
    for (int i = 0; i < LAYER_COUNT; i++) {
        init_pair((short)(PAIR_LAYER + i),
                  colour(have_256 ? layers[i].fg256 : layers[i].fg8, COLOR_WHITE, dflt),
                  colour(DEFAULT, COLOR_BLACK, dflt));
        init_pair((short)(PAIR_CORRIDOR + i), have_256 ? layers[i].shaded256 : COLOR_WHITE,
                  have_256 ? SHADE_256 : COLOR_BLUE);
    }
}

/* A shaded corridor needs a shade that red and green both read on: with
 * only 8 colours (blue the nearest) red on it is hard to read, and the band
 * is drawn as its edges instead. */
bool theme_corridor(void)
{
    return use_color && have_256;
}

void theme_layer(enum canvas_layer layer, bool corridor, attr_t *attr, short *pair)
{
    if (!use_color) {
        *attr = layers[layer].mono;
        *pair = 0;
        return;
    }
    *attr = layers[layer].extra;
    *pair = (short)((corridor ? PAIR_CORRIDOR : PAIR_LAYER) + (int)layer);
}

attr_t theme_attr(enum style s)
{
    if (!use_color)
        return styles[s].mono;
    return COLOR_PAIR(PAIR_STYLE + (int)s) | (have_256 ? styles[s].extra256 : styles[s].extra8);
}

attr_t theme_layer_attr(enum canvas_layer layer, bool corridor)
{
    attr_t a;
    short pair;

    theme_layer(layer, corridor, &a, &pair);
    return a | (pair != 0 ? COLOR_PAIR(pair) : 0);
}

int theme_swatches(struct theme_swatch *out, int max)
{
    int n = 0;

    for (int i = 0; i < STYLE_COUNT && n < max; i++)
        if (styles[i].fg256 != DEFAULT || styles[i].bg256 != DEFAULT)
            out[n++] = (struct theme_swatch){ styles[i].what, styles[i].fg256, styles[i].bg256 };
    if (n < max)
        out[n++] = (struct theme_swatch){ "the band's shade", SHADE_256, DEFAULT };
    for (int i = 0; i < LAYER_COUNT && n < max; i++) {
        if (layers[i].what != NULL)
            out[n++] = (struct theme_swatch){ layers[i].what, layers[i].fg256, DEFAULT };
        if (layers[i].what_shaded != NULL && n < max)
            out[n++] = (struct theme_swatch){ layers[i].what_shaded, layers[i].shaded256,
                                              SHADE_256 };
    }
    return n;
}
