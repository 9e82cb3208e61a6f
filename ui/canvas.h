/*
 * canvas.h - a grid of pixels drawn in layers and read back as terminal
 * cells: Braille patterns (2 x 4 pixels a cell) where the locale has them,
 * one pixel a cell in plain ASCII otherwise.  Each cell takes the highest
 * layer drawn in it, so the views can colour it.  No curses here.
 */
#ifndef EVSIM_UI_CANVAS_H
#define EVSIM_UI_CANVAS_H

#include <stdbool.h>
#include <wchar.h>

enum canvas_mode { CANVAS_BRAILLE, CANVAS_ASCII };

/* Layers in rising priority; 0 is empty. */
enum canvas_layer {
    LAYER_NONE,
    LAYER_BAND,                      /* the tolerance band's edges */
    LAYER_SCHEDULE,
    LAYER_GHOST,                     /* another drive's speed, to race */
    LAYER_ACTUAL,                    /* the car's speed within the band */
    LAYER_ACTUAL_OUT,                /* and outside it */
    LAYER_COUNT
};

struct canvas {
    enum canvas_mode mode;
    int cols, rows;                  /* cells */
    int width, height;               /* pixels */
    unsigned char *px;               /* a layer per pixel, row-major from the top */
};

/* A canvas of cols x rows cells; false on no memory (or a size below 1). */
bool canvas_init(struct canvas *c, enum canvas_mode mode, int cols, int rows);
void canvas_free(struct canvas *c);
void canvas_clear(struct canvas *c);

/* Pixels per cell across and down in a mode. */
int canvas_px_per_col(enum canvas_mode mode);
int canvas_px_per_row(enum canvas_mode mode);

/* Draw a pixel (clipped; a lower layer never covers a higher one), or a
 * line between two pixels. */
void canvas_set(struct canvas *c, int x, int y, enum canvas_layer layer);
void canvas_line(struct canvas *c, int x0, int y0, int x1, int y1, enum canvas_layer layer);

/* A dashed line: pixels in runs of `dash`, with gaps as long, counted along
 * the line from *phase (carried from one segment to the next). */
void canvas_dashed(struct canvas *c, int x0, int y0, int x1, int y1, int dash, int *phase,
                   enum canvas_layer layer);

/* A cell's glyph (L' ' if empty) and the highest layer drawn in it. */
wchar_t canvas_cell(const struct canvas *c, int col, int row, enum canvas_layer *layer);

/* The same, the glyph of the highest layer's pixels alone: where lines
 * cross, the one on top is drawn whole and the one beneath gives way. */
wchar_t canvas_cell_top(const struct canvas *c, int col, int row, enum canvas_layer *layer);

/* The highest layer's pixels and those of `under` with them (the band's
 * edge seen through the line that crosses it). */
wchar_t canvas_cell_over(const struct canvas *c, int col, int row, enum canvas_layer under,
                         enum canvas_layer *layer);

#endif
