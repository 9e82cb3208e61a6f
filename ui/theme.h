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
/* The look of a style, and of a trace layer's cells. */
attr_t theme_attr(enum style s);
attr_t theme_layer_attr(enum canvas_layer layer);

/* Should colour be used: not if NO_COLOR is set to anything non-empty. */
bool theme_color_wanted(bool no_color_option);

#endif
