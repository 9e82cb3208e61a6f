/*
 * theme.h - how each kind of thing on the dashboard looks: a colour where
 * the terminal has colours and the user has not said NO_COLOR or
 * --no-color, and always an attribute that reads in monochrome too.  On a
 * terminal of 256 colours every colour is one of xterm's fixed entries
 * (16-255, which terminals do not re-theme) that stands at least 3:1
 * against both a white and a black background (WCAG's contrast of relative
 * luminance), so it reads on a light terminal as on a dark one; the lines
 * drawn over the band's shade take lighter colours that stand 3:1 against
 * the shade.  theme_swatches lists them for the test that holds them to it.
 */
#ifndef EVSIM_UI_THEME_H
#define EVSIM_UI_THEME_H

#include <stdbool.h>

#include <curses.h>

#include "canvas.h"

enum style {
    STYLE_NORMAL,
    STYLE_TITLE,
    STYLE_LABEL,                     /* a gauge's name, axis labels */
    STYLE_VALUE,
    STYLE_BAR,                       /* a gauge's filled part */
    STYLE_BAR_WARN,
    STYLE_BAR_ALARM,
    STYLE_ANN_OFF,                   /* an annunciator not lit */
    STYLE_ANN_ON,
    STYLE_ANN_ALARM,
    STYLE_DIM,
    STYLE_WHO_0,                     /* the whole drive's stretches, a look each driver */
    STYLE_WHO_1,
    STYLE_WHO_2,
    STYLE_WHO_3,
    STYLE_WHO_4,
    STYLE_COUNT
};

#define THEME_WHO_LOOKS 5            /* STYLE_WHO_0 .. STYLE_WHO_4 */

/* Set the styles up once curses is started; colour if wanted and possible. */
void theme_init(bool want_color);
/* The look of a style. */
attr_t theme_attr(enum style s);

/* The look of a trace cell of a layer, inside the band's corridor or not:
 * its attributes (without colour) and its colour pair (0: none). */
void theme_layer(enum canvas_layer layer, bool corridor, attr_t *attr, short *pair);

/* A trace layer's look for text (the legend), colour in the attribute. */
attr_t theme_layer_attr(enum canvas_layer layer, bool corridor);

/* Is the band drawn as a shaded corridor (a background colour)?  Without
 * colour its edges are drawn as dim dots instead. */
bool theme_corridor(void);

/* Should colour be used: not if NO_COLOR is set to anything non-empty. */
bool theme_color_wanted(bool no_color_option);

/* A look on a terminal of 256 colours: what is drawn so, and its colours,
 * xterm palette entries (-1: the terminal's own default). */
struct theme_swatch {
    const char *what;
    short fg, bg;
};

/* Every look the theme draws with on 256 colours into out (room for
 * max), the lines over the band's shade among them; how many. */
int theme_swatches(struct theme_swatch *out, int max);

#endif
