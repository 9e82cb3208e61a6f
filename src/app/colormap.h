/*
 * colormap.h - the colours a figure's values are drawn in: viridis
 * (van der Walt and Smith's map for matplotlib, 2015: perceptually uniform,
 * its lightness rising from end to end, readable in grey and to the common
 * colour-blindnesses), as RGB for an SVG and as the nearest xterm-256
 * entry for the terminal's heat map; and which text reads on a colour.
 */
#ifndef EVSIM_COLORMAP_H
#define EVSIM_COLORMAP_H

/* The map's colour at t in 0..1 (clamped), channels 0..1. */
void colormap_viridis(double t, double rgb[3]);

/* The colour as "#rrggbb" into buf (8 bytes at least). */
void colormap_hex(const double rgb[3], char *buf);

/* The nearest of xterm's fixed entries 16-255 (its colour cube and greys),
 * nearest as CIELAB measures it. */
int colormap_xterm256(const double rgb[3]);

/* n steps of viridis (at each step's middle) as xterm entries, each the
 * nearest of those lighter than the step before's: xterm's palette is
 * coarse, and the nearest entry alone can be darker than the step before
 * it, which would break the map's order. */
void colormap_xterm256_ramp(int n, int *entries);

/* Entry 16-255 of xterm's palette as sRGB 0..1. */
void colormap_xterm_rgb(int entry, double rgb[3]);

/* WCAG 2's relative luminance of an sRGB colour, 0 (black) to 1 (white). */
double colormap_luminance(const double rgb[3]);

/* Black or white text on the colour, whichever contrasts more: 1 for white. */
int colormap_white_text(const double rgb[3]);

#endif
