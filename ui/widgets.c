/*
 * widgets.c - text, bars and boxes (widgets.h).
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "widgets.h"

/* The bytes of the first `width` columns of UTF-8 text (addnstr counts
 * bytes, and would cut a character of several short). */
static int bytes_of_columns(const char *s, int width)
{
    int i = 0, cols = 0;

    while (s[i] != '\0') {
        if (((unsigned char)s[i] & 0xc0) != 0x80 && cols++ == width)
            break;
        i++;
    }
    return i;
}

void widget_text(int y, int x, int width, attr_t attr, const char *fmt, ...)
{
    char buf[512];
    va_list ap;

    if (width <= 0)
        return;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    attrset(attr);
    mvaddnstr(y, x, buf, bytes_of_columns(buf, width));
    attrset(A_NORMAL);
}

void widget_bar(int y, int x, int width, double fraction, attr_t fill, bool unicode)
{
    static const char *const eighths[8] = {
        "", "\u258f", "\u258e", "\u258d", "\u258c", "\u258b", "\u258a", "\u2589"
    };
    int units, full;

    if (width <= 0)
        return;
    fraction = isfinite(fraction) ? fmax(0.0, fmin(fraction, 1.0)) : 0.0;
    units = (int)lround(fraction * width * (unicode ? 8 : 1));
    full = unicode ? units / 8 : units;
    move(y, x);
    attrset(fill);
    for (int i = 0; i < full; i++)
        addstr(unicode ? "\u2588" : "#");
    if (unicode && units % 8 != 0 && full < width) {
        addstr(eighths[units % 8]);
        full++;
    }
    attrset(A_DIM);
    for (int i = full; i < width; i++)
        addstr(unicode ? "\u2591" : "-");
    attrset(A_NORMAL);
}

void widget_blank(int y, int x, int width)
{
    move(y, x);
    for (int i = 0; i < width; i++)
        addch(' ');
}

struct rect widget_box(int y, int x, int h, int w, const char *title, bool unicode)
{
    struct rect in = { x + 2, y + 1, w - 4, h - 2 };

    for (int row = y; row < y + h; row++)
        widget_blank(row, x, w);
    if (unicode) {
        cchar_t cc[6];
        const wchar_t parts[6] = { L'\u250c', L'\u2510', L'\u2514', L'\u2518', L'\u2500', L'\u2502' };

        for (int i = 0; i < 6; i++) {
            wchar_t s[2] = { parts[i], L'\0' };

            setcchar(&cc[i], s, A_NORMAL, 0, NULL);
        }
        mvadd_wch(y, x, &cc[0]);
        mvadd_wch(y, x + w - 1, &cc[1]);
        mvadd_wch(y + h - 1, x, &cc[2]);
        mvadd_wch(y + h - 1, x + w - 1, &cc[3]);
        mvhline_set(y, x + 1, &cc[4], w - 2);
        mvhline_set(y + h - 1, x + 1, &cc[4], w - 2);
        mvvline_set(y + 1, x, &cc[5], h - 2);
        mvvline_set(y + 1, x + w - 1, &cc[5], h - 2);
    } else {
        mvaddch(y, x, '+');
        mvaddch(y, x + w - 1, '+');
        mvaddch(y + h - 1, x, '+');
        mvaddch(y + h - 1, x + w - 1, '+');
        mvhline(y, x + 1, '-', w - 2);
        mvhline(y + h - 1, x + 1, '-', w - 2);
        mvvline(y + 1, x, '|', h - 2);
        mvvline(y + 1, x + w - 1, '|', h - 2);
    }
    if (title != NULL && title[0] != '\0') {
        attrset(A_BOLD);
        mvprintw(y, x + 2, " %.*s ", w - 6, title);
        attrset(A_NORMAL);
    }
    return in;
}

struct rect widget_box_centred(int h, int w, const char *title, bool unicode)
{
    int rows = getmaxy(stdscr), cols = getmaxx(stdscr);

    if (w > cols)
        w = cols;
    if (h > rows)
        h = rows;
    return widget_box((rows - h) / 2, (cols - w) / 2, h, w, title, unicode);
}
