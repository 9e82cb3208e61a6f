/*
 * widgets.h - the few things the views draw with: text clipped to a width,
 * a horizontal bar gauge (eighth blocks in Unicode, # in ASCII) and a framed
 * box for overlays.
 */
#ifndef EVSIM_UI_WIDGETS_H
#define EVSIM_UI_WIDGETS_H

#include <stdbool.h>

#include <curses.h>

#include "layout.h"

/* printf-style text at (y, x), clipped to width columns. */
void widget_text(int y, int x, int width, attr_t attr, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));

/* width blank cells from (y, x), in the attributes set. */
void widget_blank(int y, int x, int width);

/* A bar of width cells filled to fraction (0-1). */
void widget_bar(int y, int x, int width, double fraction, attr_t fill, bool unicode);

/* A cleared, framed box; returns its inside. */
struct rect widget_box(int y, int x, int h, int w, const char *title, bool unicode);

/* A box of h x w centred on the screen. */
struct rect widget_box_centred(int h, int w, const char *title, bool unicode);

#endif
