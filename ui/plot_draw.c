/*
 * plot_draw.c - a plot (plot.h) on the screen: each cell as plot_cell_at
 * says, its colour pair given apart from its attributes as setcchar takes
 * it; the speed labels the same number of rows apart; the seconds along the
 * bottom and the present marked; the legend, each line's sample drawn as it
 * is in the plot.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <curses.h>

#include "plot.h"
#include "theme.h"
#include "widgets.h"

static void put_cell(int y, int x, wchar_t ch, attr_t attr, short pair)
{
    cchar_t cc;
    wchar_t s[2] = { ch, L'\0' };

    setcchar(&cc, s, attr, pair, NULL);
    mvadd_wch(y, x, &cc);
}

/* A cell's look: a line's (over the shade or not), or the shade's own
 * colour as the ink of an eighths block, reversed where the band is the
 * upper part (the block's ink then the terminal's background). */
static void draw_cell(const struct plot *p, int col, int row)
{
    struct plot_cell c;
    attr_t attr;
    short pair;

    plot_cell_at(p, col, row, &c);
    switch (c.shade) {
    case PLOT_SHADE_NONE:
    case PLOT_SHADE_FULL:
        theme_layer(c.layer, c.shade == PLOT_SHADE_FULL, &attr, &pair);
        break;
    case PLOT_SHADE_LOWER:
    case PLOT_SHADE_UPPER:
        theme_layer(LAYER_BAND, false, &attr, &pair);
        if (c.shade == PLOT_SHADE_UPPER)
            attr |= A_REVERSE;
        break;
    }
    put_cell(p->r.y + 1 + row, p->r.x + PLOT_LABEL_COLS + col, c.ch, attr, pair);
}

/* Ticks at least 8 columns apart, in round seconds. */
static double tick_s(const struct plot *p)
{
    static const double ticks[] = { 10, 20, 30, 60, 120, 300, 600, 1200, 1800, 3600 };
    double want = (p->cols >= 100 ? 10.0 : 20.0) * fmax(p->s_per_col, 1e-9);

    if (p->s_per_col <= 1.0 + 1e-9)
        return p->cols >= 100 ? 10.0 : 20.0;
    for (size_t i = 0; i < sizeof ticks / sizeof ticks[0]; i++)
        if (ticks[i] >= want)
            return ticks[i];
    return 3600.0 * ceil(want / 3600.0);
}

static void draw_axes(const struct plot *p)
{
    attr_t label = theme_attr(STYLE_LABEL);
    int base = p->r.y + 1, bottom = p->r.y + 1 + p->rows, x0 = p->r.x;
    double tick = tick_s(p);

    attrset(label);
    for (int row = 0; row < p->rows; row++)
        mvaddstr(base + row, x0 + PLOT_LABEL_COLS - 1, p->unicode ? "\u2502" : "|");
    /* The speeds up the side, each label tick_rows above the last. */
    for (int k = 0, row = p->rows - 1; row >= 0; k++, row -= p->tick_rows) {
        mvprintw(base + row, x0, "%3.0f", k * p->tick_kmh);
        mvaddstr(base + row, x0 + PLOT_LABEL_COLS - 1, p->unicode ? "\u2524" : "+");
    }
    /* Seconds along the bottom, and the present moment. */
    widget_blank(bottom, x0, p->r.w);
    mvaddstr(bottom, x0 + PLOT_LABEL_COLS - 1, p->unicode ? "\u2514" : "+");
    for (double t = ceil(fmax(p->t0, 0.0) / tick) * tick;; t += tick) {
        int col = (int)floor((t - p->t0) / p->s_per_col);
        char num[16];
        int len = snprintf(num, sizeof num, "%.0f", t);

        if (col + len / 2 >= p->cols - 2)
            break;
        if (col - len / 2 >= 0 && (p->present < 0 || abs(col - p->present) > len / 2 + 1))
            mvaddstr(bottom, x0 + PLOT_LABEL_COLS + col - len / 2, num);
    }
    mvaddstr(bottom, x0 + PLOT_LABEL_COLS + p->cols - 1, "s");
    if (p->present >= 0) {
        attrset(theme_attr(STYLE_VALUE));
        mvaddstr(bottom, x0 + PLOT_LABEL_COLS + p->present, p->unicode ? "\u25b2" : "^");
    }
    attrset(A_NORMAL);
}

/* The legend: each line's sample as the plot draws it (over the shade
 * where the band is shaded, but outside the band, which never is). */
static void draw_legend(const struct plot *p, bool ghost)
{
    static const struct {
        enum canvas_layer layer;
        const char *uni, *ascii, *what;
    } keys[] = {
        { LAYER_GHOST, "\u2504\u2504", "++", "ghost" },
        { LAYER_SCHEDULE, "\u2500\u2500", "--", "schedule" },
        { LAYER_BAND, "\u00b7\u00b7", "..", "band +-3.2 km/h" },
        { LAYER_ACTUAL, "\u2501\u2501", "##", "speed" },
        { LAYER_ACTUAL_OUT, "\u2501\u2501", "@@", "outside the band" },
    };
    int x = p->r.x + p->r.w, y = p->r.y;

    widget_blank(y, p->r.x, p->r.w);
    attrset(theme_attr(STYLE_LABEL));
    mvaddstr(y, p->r.x, "km/h");
    for (int i = (int)(sizeof keys / sizeof keys[0]) - 1; i >= (ghost ? 0 : 1); i--) {
        bool band = keys[i].layer == LAYER_BAND;
        bool over = p->shaded && keys[i].layer != LAYER_ACTUAL_OUT;

        x -= 4 + (int)strlen(keys[i].what) + 1;
        /* The band is its shade where it is shaded, its dots where not. */
        attrset(theme_layer_attr(band && p->shaded ? LAYER_NONE : keys[i].layer, over));
        mvaddstr(y, x, band && p->shaded ? "  " : p->unicode ? keys[i].uni : keys[i].ascii);
        attrset(theme_attr(STYLE_LABEL));
        mvaddstr(y, x + 3, keys[i].what);
    }
    attrset(A_NORMAL);
}

void plot_draw(const struct plot *p, bool ghost)
{
    for (int row = 0; row < p->rows; row++)
        for (int col = 0; col < p->cols; col++)
            draw_cell(p, col, row);
    draw_legend(p, ghost);
    draw_axes(p);
}
