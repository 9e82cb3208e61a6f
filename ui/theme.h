/*
 * theme.h - how each kind of thing on the dashboard looks: a colour where
 * the terminal has colours and the user has not said NO_COLOR or
 * --no-color, and always an attribute that reads in monochrome too.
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
    STYLE_COUNT
};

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

#endif
