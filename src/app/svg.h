/*
 * svg.h - an SVG document as evsim's figures write it, element by element
 * to a stream: the document with its style sheet, groups, lines,
 * polylines, polygons, rectangles and text (escaped), each with a class
 * the style sheet colours.  Coordinates are the figure's own units, one a
 * pixel at its natural size, written to a tenth.  No dependency: the
 * figures are a few hundred elements of plain SVG 1.1.
 */
#ifndef EVSIM_SVG_H
#define EVSIM_SVG_H

#include <stddef.h>
#include <stdio.h>

/* Where text stands to its point. */
enum svg_anchor { SVG_START, SVG_MIDDLE, SVG_END };

/* The document: its size and its style sheet (CSS, written as it is). */
void svg_begin(FILE *f, double width, double height, const char *title, const char *style);
void svg_end(FILE *f);

/* A group of elements with an id (may be NULL) and a class (may be NULL). */
void svg_group(FILE *f, const char *id, const char *cls);
void svg_group_end(FILE *f);

/* A line from (x1, y1) to (x2, y2), and a rectangle at (x, y) of w by h,
 * each of class cls (NULL for none). */
void svg_line(FILE *f, const char *cls, double x1, double y1, double x2, double y2);
void svg_rect(FILE *f, const char *cls, double x, double y, double w, double h);
/* A rectangle filled with a colour of its own ("#rrggbb"), and a title a
 * viewer shows when it is pointed at (may be NULL). */
void svg_rect_fill(FILE *f, const char *cls, double x, double y, double w, double h,
                   const char *fill, const char *title);

/* A circle about (cx, cy). */
void svg_circle(FILE *f, const char *cls, double cx, double cy, double r);

/* A pattern of diagonal lines `id` (fill="url(#id)"), of the colour given,
 * for what is hatched out. */
void svg_hatch_pattern(FILE *f, const char *id, const char *colour);

/* A polyline or a polygon through n points (x[i], y[i]). */
void svg_polyline(FILE *f, const char *cls, const double *x, const double *y, size_t n);
void svg_polygon(FILE *f, const char *cls, const double *x, const double *y, size_t n);

/* Text at (x, y), its baseline there; rotated by degrees about its point
 * when rotate is not 0. */
void svg_text(FILE *f, const char *cls, double x, double y, enum svg_anchor anchor, double rotate,
              const char *text);

/* s written as XML character data: & < > " ' escaped, and any byte that is
 * not allowed in XML 1.0 (control characters but tab and line ends)
 * dropped. */
void svg_escaped(FILE *f, const char *s);

/* The ticks of an axis from lo to hi: a step of 1, 2 or 5 times a power
 * of ten giving about `want` intervals, the first tick the step's first
 * multiple at or above lo.  The number of ticks (at most max) into
 * ticks[]. */
size_t svg_ticks(double lo, double hi, int want, double *ticks, size_t max);

#endif
