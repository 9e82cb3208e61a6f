/*
 * theme.c - styles as colour pairs plus attributes (theme.h).
 */
#include <stdlib.h>

#include "theme.h"

static bool use_color;

/* Pair numbers: one per style, and per trace layer outside and inside the
 * band's corridor. */
enum {
    PAIR_STYLE = 1,
    PAIR_LAYER = PAIR_STYLE + STYLE_COUNT,
    PAIR_CORRIDOR = PAIR_LAYER + LAYER_COUNT
};

/* The corridor's shade: a deep blue that light and dark lines both read on. */
#define CORRIDOR_256 24

static const struct {
    short fg, bg;
    attr_t mono;                     /* the attribute without colour */
    attr_t extra;                    /* added with colour too */
} styles[STYLE_COUNT] = {
    [STYLE_NORMAL] = { -1, -1, A_NORMAL, A_NORMAL },
    [STYLE_TITLE] = { COLOR_BLACK, COLOR_CYAN, A_REVERSE, A_NORMAL },
    [STYLE_LABEL] = { COLOR_CYAN, -1, A_NORMAL, A_NORMAL },
    [STYLE_VALUE] = { -1, -1, A_BOLD, A_BOLD },
    [STYLE_BAR] = { COLOR_GREEN, -1, A_NORMAL, A_NORMAL },
    [STYLE_BAR_WARN] = { COLOR_YELLOW, -1, A_BOLD, A_BOLD },
    [STYLE_BAR_ALARM] = { COLOR_RED, -1, A_BOLD, A_BOLD },
    [STYLE_ANN_OFF] = { -1, -1, A_DIM, A_DIM },
    [STYLE_ANN_ON] = { COLOR_BLACK, COLOR_YELLOW, A_REVERSE | A_BOLD, A_BOLD },
    [STYLE_ANN_ALARM] = { COLOR_WHITE, COLOR_RED, A_REVERSE | A_BOLD, A_BOLD },
    [STYLE_DIM] = { -1, -1, A_DIM, A_DIM },
};

static const struct {
    short fg;
    attr_t mono, extra;
} layers[LAYER_COUNT] = {
    /* Without colour: the band's edges dim dots, the schedule a plain line,
     * the ghost a dim dashed one, your speed a heavy (bold) line, and
     * outside the band underlined as well. */
    [LAYER_NONE] = { -1, A_NORMAL, A_NORMAL },
    [LAYER_BAND] = { COLOR_BLUE, A_DIM, A_NORMAL },
    [LAYER_SCHEDULE] = { COLOR_YELLOW, A_NORMAL, A_NORMAL },
    [LAYER_GHOST] = { COLOR_MAGENTA, A_DIM, A_NORMAL },
    [LAYER_ACTUAL] = { COLOR_GREEN, A_BOLD, A_BOLD },
    [LAYER_ACTUAL_OUT] = { COLOR_RED, A_BOLD | A_UNDERLINE, A_BOLD | A_UNDERLINE },
};

bool theme_color_wanted(bool no_color_option)
{
    const char *nc = getenv("NO_COLOR");

    return !no_color_option && (nc == NULL || nc[0] == '\0');
}

static short or_default(short c, short fallback, bool have_default)
{
    return c >= 0 || have_default ? c : fallback;
}

void theme_init(bool want_color)
{
    bool dflt;

    use_color = want_color && has_colors() && start_color() == OK;
    if (!use_color)
        return;
    /* The terminal's own colours where it can keep them, else white on black. */
    dflt = use_default_colors() == OK;
    for (int i = 0; i < STYLE_COUNT; i++)
        init_pair((short)(PAIR_STYLE + i), or_default(styles[i].fg, COLOR_WHITE, dflt),
                  or_default(styles[i].bg, COLOR_BLACK, dflt));
    for (int i = 0; i < LAYER_COUNT; i++) {
        init_pair((short)(PAIR_LAYER + i), or_default(layers[i].fg, COLOR_WHITE, dflt),
                  or_default(-1, COLOR_BLACK, dflt));
        init_pair((short)(PAIR_CORRIDOR + i),
                  i == LAYER_NONE ? COLOR_WHITE : layers[i].fg,
                  COLORS >= 256 ? CORRIDOR_256 : COLOR_BLUE);
    }
}

/* A shaded corridor needs a shade that red and green both read on: with
 * only 8 colours (blue the nearest) red on it is hard to read, and the band
 * is drawn as its edges instead. */
bool theme_corridor(void)
{
    return use_color && COLORS >= 256;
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
    return COLOR_PAIR(PAIR_STYLE + (int)s) | styles[s].extra;
}

attr_t theme_layer_attr(enum canvas_layer layer, bool corridor)
{
    attr_t a;
    short pair;

    theme_layer(layer, corridor, &a, &pair);
    return a | (pair != 0 ? COLOR_PAIR(pair) : 0);
}
