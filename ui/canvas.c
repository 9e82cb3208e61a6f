/*
 * canvas.c - layered pixels read back as Braille or ASCII cells (canvas.h).
 */
#include <stdlib.h>
#include <string.h>

#include "canvas.h"

#define BRAILLE_BLANK 0x2800

/* Unicode's Braille dot numbering: bit of the pixel (x, y) within a cell. */
static const unsigned char braille_bit[4][2] = {
    { 0x01, 0x08 }, { 0x02, 0x10 }, { 0x04, 0x20 }, { 0x40, 0x80 }
};

/* In ASCII a cell is a pixel, shown by the character of its layer. */
static const char ascii_glyph[LAYER_COUNT] = { ' ', '.', '-', '+', '#', '@' };

int canvas_px_per_col(enum canvas_mode mode)
{
    return mode == CANVAS_BRAILLE ? 2 : 1;
}

int canvas_px_per_row(enum canvas_mode mode)
{
    return mode == CANVAS_BRAILLE ? 4 : 1;
}

bool canvas_init(struct canvas *c, enum canvas_mode mode, int cols, int rows)
{
    memset(c, 0, sizeof *c);
    if (cols < 1 || rows < 1)
        return false;
    c->mode = mode;
    c->cols = cols;
    c->rows = rows;
    c->width = cols * canvas_px_per_col(mode);
    c->height = rows * canvas_px_per_row(mode);
    c->px = calloc((size_t)c->width * (size_t)c->height, 1);
    return c->px != NULL;
}

void canvas_free(struct canvas *c)
{
    free(c->px);
    memset(c, 0, sizeof *c);
}

void canvas_clear(struct canvas *c)
{
    memset(c->px, 0, (size_t)c->width * (size_t)c->height);
}

void canvas_set(struct canvas *c, int x, int y, enum canvas_layer layer)
{
    unsigned char *p;

    if (x < 0 || y < 0 || x >= c->width || y >= c->height)
        return;
    p = &c->px[(size_t)y * (size_t)c->width + (size_t)x];
    if (*p < layer)
        *p = (unsigned char)layer;
}

/* Bresenham's line, both ends drawn; with dash > 0 only the pixels in the
 * dashes. */
static void line(struct canvas *c, int x0, int y0, int x1, int y1, int dash, int *phase,
                 enum canvas_layer layer)
{
    int dx = abs(x1 - x0), dy = -abs(y1 - y0);
    int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    int err = dx + dy;

    for (;;) {
        /* Both steps are judged on the error as it was: judged again after
         * the first, the line can step past its end and never reach it. */
        int e2 = 2 * err;

        if (dash <= 0 || (*phase)++ % (2 * dash) < dash)
            canvas_set(c, x0, y0, layer);
        if (x0 == x1 && y0 == y1)
            return;
        if (e2 >= dy) {
            err += dy;
            x0 += sx;
        }
        if (e2 <= dx) {
            err += dx;
            y0 += sy;
        }
    }
}

void canvas_line(struct canvas *c, int x0, int y0, int x1, int y1, enum canvas_layer layer)
{
    line(c, x0, y0, x1, y1, 0, NULL, layer);
}

void canvas_dashed(struct canvas *c, int x0, int y0, int x1, int y1, int dash, int *phase,
                   enum canvas_layer layer)
{
    line(c, x0, y0, x1, y1, dash, phase, layer);
}

/* The cell's glyph from the pixels of layer `only` and of `also` (or of
 * every layer, for only LAYER_NONE), and its highest layer. */
static wchar_t cell(const struct canvas *c, int col, int row, unsigned char only,
                    unsigned char also, enum canvas_layer *layer)
{
    int pw = canvas_px_per_col(c->mode), ph = canvas_px_per_row(c->mode);
    unsigned bits = 0;
    unsigned char top = LAYER_NONE;

    for (int y = 0; y < ph; y++) {
        const unsigned char *p = &c->px[(size_t)(row * ph + y) * (size_t)c->width + (size_t)(col * pw)];

        for (int x = 0; x < pw; x++) {
            if (p[x] == LAYER_NONE || (only != LAYER_NONE && p[x] != only && p[x] != also))
                continue;
            if (p[x] > top)
                top = p[x];
            if (c->mode == CANVAS_BRAILLE)
                bits |= braille_bit[y][x];
        }
    }
    *layer = (enum canvas_layer)top;
    if (top == LAYER_NONE)
        return L' ';
    if (c->mode == CANVAS_ASCII)
        return (wchar_t)ascii_glyph[top];
    return (wchar_t)(BRAILLE_BLANK + bits);
}

wchar_t canvas_cell(const struct canvas *c, int col, int row, enum canvas_layer *layer)
{
    return cell(c, col, row, LAYER_NONE, LAYER_NONE, layer);
}

wchar_t canvas_cell_top(const struct canvas *c, int col, int row, enum canvas_layer *layer)
{
    enum canvas_layer top;

    cell(c, col, row, LAYER_NONE, LAYER_NONE, &top);
    return cell(c, col, row, (unsigned char)top, LAYER_NONE, layer);
}

wchar_t canvas_cell_over(const struct canvas *c, int col, int row, enum canvas_layer under,
                         enum canvas_layer *layer)
{
    enum canvas_layer top;

    cell(c, col, row, LAYER_NONE, LAYER_NONE, &top);
    return cell(c, col, row, (unsigned char)top, (unsigned char)under, layer);
}
