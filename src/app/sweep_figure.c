/*
 * sweep_figure.c - a sweep's carpet as an SVG figure (sweep_figure.h):
 * each panel a grid of cells, the motor's ratings across and the pack's
 * masses up, coloured on one scale for every panel, a colour bar beside.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "colormap.h"
#include "heatmap.h"
#include "svg.h"
#include "sweep_figure.h"

#define FIG_W 900.0
#define LEFT 90.0
#define TOP 60.0
#define PLOT_W 620.0
#define PLOT_H 340.0
#define PANEL_H 430.0                /* a panel, its axes and its title */
#define BAR_X 750.0
#define BAR_W 22.0
#define BAR_STEPS 64

static const char STYLE[] =
    "text { font-family: sans-serif; font-size: 12px; fill: #222222; }\n"
    ".page { fill: #ffffff; }\n"
    ".title { font-size: 16px; font-weight: bold; }\n"
    ".panel-title { font-size: 13px; }\n"
    ".frame { fill: none; stroke: #444444; stroke-width: 1; }\n"
    ".tick { stroke: #444444; stroke-width: 1; }\n"
    ".cell { stroke: none; }\n"
    ".fails { stroke: none; }\n"
    ".nofigure { fill: #eeeeee; stroke: none; }\n"
    ".pareto { fill: none; stroke: #000000; stroke-width: 1.5; }\n"
    ".best { fill: none; stroke: #d70000; stroke-width: 3; }\n"
    ".bar { stroke: none; }\n"
    ".legend { font-size: 11px; }\n";

/* Every k-th value labelled, so that at most about `most` are. */
static int label_every(int n, int most)
{
    return n <= most ? 1 : (n + most - 1) / most;
}

/* The axes of one panel: its values under and beside the cells. */
static void panel_axes(FILE *f, const struct sweep_carpet *c, double top, double cw, double ch)
{
    char label[40];
    int kx = label_every(c->nx, 10), ky = label_every(c->ny, 12);

    for (int i = 0; i < c->nx; i += kx) {
        double x = LEFT + (i + 0.5) * cw;

        svg_line(f, "tick", x, top + PLOT_H, x, top + PLOT_H + 5.0);
        snprintf(label, sizeof label, "%.6g", c->x[i]);
        svg_text(f, NULL, x, top + PLOT_H + 18.0, SVG_MIDDLE, 0.0, label);
    }
    for (int i = 0; i < c->ny; i += ky) {
        double y = top + PLOT_H - (i + 0.5) * ch;

        svg_line(f, "tick", LEFT - 5.0, y, LEFT, y);
        snprintf(label, sizeof label, "%.6g", c->y[i]);
        svg_text(f, NULL, LEFT - 8.0, y + 4.0, SVG_END, 0.0, label);
    }
    svg_rect(f, "frame", LEFT, top, PLOT_W, PLOT_H);
    svg_text(f, NULL, LEFT + PLOT_W / 2.0, top + PLOT_H + 36.0, SVG_MIDDLE, 0.0,
             "motor rating, kW");
    svg_text(f, NULL, 24.0, top + PLOT_H / 2.0, SVG_MIDDLE, -90.0, "battery mass, kg");
}

/* One panel's cells and marks; the counts added to *n. */
static void panel_cells(FILE *f, const struct sweep_carpet *c, int p, double top, double lo,
                        double hi, struct sweep_figure_counts *n)
{
    double cw = PLOT_W / c->nx, ch = PLOT_H / c->ny, r = fmin(cw, ch) * 0.32;

    svg_group(f, NULL, "cells");
    for (int ix = 0; ix < c->nx; ix++) {
        for (int iy = 0; iy < c->ny; iy++) {
            size_t at = ((size_t)p * (size_t)c->nx + (size_t)ix) * (size_t)c->ny + (size_t)iy;
            double v = c->z[at], x = LEFT + ix * cw, y = top + PLOT_H - (iy + 1) * ch, rgb[3];
            unsigned char mark = c->mark != NULL ? c->mark[at] : 0;
            char fill[8], what[96];

            if (!isfinite(v)) {
                svg_rect(f, "nofigure", x, y, cw, ch);
                continue;
            }
            snprintf(what, sizeof what, "%.6g kW, %.6g kg: %.6g%s", c->x[ix], c->y[iy], v,
                     (mark & HEATMAP_FAILS) ? ", fails a requirement" : "");
            if (mark & HEATMAP_FAILS) {
                svg_rect_fill(f, "fails", x, y, cw, ch, "url(#hatch)", what);
                n->hatched++;
                continue;
            }
            colormap_viridis(hi > lo ? (v - lo) / (hi - lo) : 0.5, rgb);
            colormap_hex(rgb, fill);
            svg_rect_fill(f, "cell", x, y, cw + 0.3, ch + 0.3, fill, what);
            n->cells++;
            if (mark & HEATMAP_PARETO) {
                svg_circle(f, "pareto", x + cw / 2.0, y + ch / 2.0, r);
                n->pareto++;
            }
            if (mark & HEATMAP_BEST) {
                svg_circle(f, "best", x + cw / 2.0, y + ch / 2.0, r * 1.45);
                n->best++;
            }
        }
    }
    svg_group_end(f);
    panel_axes(f, c, top, cw, ch);
}

/* The colour bar: the scale from lo (bottom) to hi, with its ticks, and
 * what the marks mean under it. */
static void colour_bar(FILE *f, const struct sweep_carpet *c, double lo, double hi)
{
    double ticks[16], rgb[3];
    size_t nt = svg_ticks(lo, hi, 6, ticks, 16);
    char fill[8], label[40];

    svg_group(f, "colour-bar", NULL);
    for (int k = 0; k < BAR_STEPS; k++) {
        double y = TOP + PLOT_H * (1.0 - (k + 1.0) / BAR_STEPS);

        colormap_viridis((k + 0.5) / BAR_STEPS, rgb);
        colormap_hex(rgb, fill);
        svg_rect_fill(f, "bar", BAR_X, y, BAR_W, PLOT_H / BAR_STEPS + 0.3, fill, NULL);
    }
    svg_rect(f, "frame", BAR_X, TOP, BAR_W, PLOT_H);
    for (size_t i = 0; i < nt && hi > lo; i++) {
        double y = TOP + PLOT_H * (1.0 - (ticks[i] - lo) / (hi - lo));

        svg_line(f, "tick", BAR_X + BAR_W, y, BAR_X + BAR_W + 5.0, y);
        snprintf(label, sizeof label, "%g", ticks[i]);
        svg_text(f, NULL, BAR_X + BAR_W + 8.0, y + 4.0, SVG_START, 0.0, label);
    }
    svg_text(f, NULL, BAR_X, TOP - 10.0, SVG_START, 0.0, c->key);
    svg_group_end(f);
    if (c->mark == NULL)
        return;
    svg_group(f, "marks", "legend");
    svg_rect_fill(f, "fails", BAR_X, TOP + PLOT_H + 20.0, 14.0, 14.0, "url(#hatch)", NULL);
    svg_text(f, "legend", BAR_X + 20.0, TOP + PLOT_H + 31.0, SVG_START, 0.0, "fails");
    svg_circle(f, "pareto", BAR_X + 7.0, TOP + PLOT_H + 48.0, 5.0);
    svg_text(f, "legend", BAR_X + 20.0, TOP + PLOT_H + 52.0, SVG_START, 0.0, "Pareto set");
    svg_circle(f, "best", BAR_X + 7.0, TOP + PLOT_H + 68.0, 6.0);
    svg_text(f, "legend", BAR_X + 20.0, TOP + PLOT_H + 72.0, SVG_START, 0.0, "best");
    svg_group_end(f);
}

void sweep_figure_write(const struct sweep_carpet *c, FILE *f, struct sweep_figure_counts *counts)
{
    size_t all = (size_t)c->panels * (size_t)c->nx * (size_t)c->ny;
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    struct sweep_figure_counts n = { 0, 0, 0, 0 };

    /* One scale for every panel, of the designs that are in the running. */
    for (size_t i = 0; i < all; i++) {
        if (isfinite(c->z[i]) && (c->mark == NULL || !(c->mark[i] & HEATMAP_FAILS))) {
            lo = fmin(lo, c->z[i]);
            hi = fmax(hi, c->z[i]);
        }
    }
    if (!(lo <= hi))
        lo = hi = 0.0;
    svg_begin(f, FIG_W, TOP + PANEL_H * c->panels, c->title, STYLE);
    svg_hatch_pattern(f, "hatch", "#808080");
    svg_text(f, "title", LEFT, 30.0, SVG_START, 0.0, c->title);
    for (int p = 0; p < c->panels; p++) {
        double top = TOP + PANEL_H * p;

        svg_group(f, NULL, "panel");
        if (c->panel_titles != NULL && c->panel_titles[p] != NULL)
            svg_text(f, "panel-title", LEFT, top - 8.0, SVG_START, 0.0, c->panel_titles[p]);
        panel_cells(f, c, p, top, lo, hi, &n);
        svg_group_end(f);
    }
    colour_bar(f, c, lo, hi);
    svg_end(f);
    if (counts != NULL)
        *counts = n;
}
