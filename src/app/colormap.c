/* colormap.c - viridis and its nearest terminal colours (colormap.h). */
#include <math.h>
#include <stdio.h>

#include "colormap.h"

/* Viridis at nine even steps of t, 0 to 1, as the map's published table
 * gives them (matplotlib's _cm_listed.py, CC0; viridisLite's viridis(9)),
 * interpolated in sRGB between: within a few units of 255 of the table's
 * 256 entries, and its lightness still rising all the way. */
static const unsigned char VIRIDIS[9][3] = {
    { 0x44, 0x01, 0x54 }, { 0x47, 0x2d, 0x7b }, { 0x3b, 0x52, 0x8b },
    { 0x2c, 0x72, 0x8e }, { 0x21, 0x90, 0x8c }, { 0x27, 0xad, 0x81 },
    { 0x5d, 0xc8, 0x63 }, { 0xaa, 0xdc, 0x32 }, { 0xfd, 0xe7, 0x25 },
};

void colormap_viridis(double t, double rgb[3])
{
    double x = (t != t ? 0.0 : t < 0.0 ? 0.0 : t > 1.0 ? 1.0 : t) * 8.0;
    int i = x >= 8.0 ? 7 : (int)x;
    double u = x - i;

    for (int c = 0; c < 3; c++)
        rgb[c] = ((1.0 - u) * VIRIDIS[i][c] + u * VIRIDIS[i + 1][c]) / 255.0;
}

void colormap_hex(const double rgb[3], char *buf)
{
    int v[3];

    for (int c = 0; c < 3; c++) {
        double x = rgb[c] < 0.0 ? 0.0 : rgb[c] > 1.0 ? 1.0 : rgb[c];

        v[c] = (int)lround(x * 255.0);
    }
    snprintf(buf, 8, "#%02x%02x%02x", v[0], v[1], v[2]);
}

/* An sRGB channel made linear (WCAG 2, IEC 61966-2-1). */
static double linear(double c)
{
    return c <= 0.03928 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
}

/* An sRGB colour (channels 0..1) in CIELAB (D65), where distance is
 * nearer to what an eye sees than in RGB, lightness above all. */
static void to_lab(const double rgb[3], double lab[3])
{
    double r = linear(rgb[0]), g = linear(rgb[1]), b = linear(rgb[2]);
    double xyz[3] = { (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047,
                      0.2126 * r + 0.7152 * g + 0.0722 * b,
                      (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883 };

    for (int i = 0; i < 3; i++)
        xyz[i] = xyz[i] > 216.0 / 24389.0 ? cbrt(xyz[i]) : (24389.0 / 27.0 * xyz[i] + 16.0) / 116.0;
    lab[0] = 116.0 * xyz[1] - 16.0;
    lab[1] = 500.0 * (xyz[0] - xyz[1]);
    lab[2] = 200.0 * (xyz[1] - xyz[2]);
}

/* xterm's colour cube levels; its greys are 8 + 10 k (k = 0..23). */
static const int CUBE[6] = { 0, 95, 135, 175, 215, 255 };

/* Entry n of xterm's 16-255 as sRGB 0..1. */
static void xterm_rgb(int n, double rgb[3])
{
    if (n >= 232) {
        rgb[0] = rgb[1] = rgb[2] = (8 + 10 * (n - 232)) / 255.0;
        return;
    }
    rgb[0] = CUBE[(n - 16) / 36] / 255.0;
    rgb[1] = CUBE[(n - 16) / 6 % 6] / 255.0;
    rgb[2] = CUBE[(n - 16) % 6] / 255.0;
}

/* The entry nearest rgb (CIELAB) of those lighter than `above` (relative
 * luminance; -1 for any). */
static int nearest_lighter(const double rgb[3], double above)
{
    double want[3], lab[3], e[3], best_d = HUGE_VAL;
    int best = -1;

    to_lab(rgb, want);
    for (int n = 16; n < 256; n++) {
        double d = 0.0;

        xterm_rgb(n, e);
        if (colormap_luminance(e) <= above)
            continue;
        to_lab(e, lab);
        for (int i = 0; i < 3; i++)
            d += (lab[i] - want[i]) * (lab[i] - want[i]);
        if (d < best_d) {
            best_d = d;
            best = n;
        }
    }
    return best;
}

int colormap_xterm256(const double rgb[3])
{
    return nearest_lighter(rgb, -1.0);
}

void colormap_xterm256_ramp(int n, int *entries)
{
    double above = -1.0, e[3], rgb[3];

    for (int k = 0; k < n; k++) {
        colormap_viridis(n > 1 ? (k + 0.5) / n : 0.5, rgb);
        entries[k] = nearest_lighter(rgb, above);
        if (entries[k] < 0)                  /* none lighter is left: the nearest */
            entries[k] = colormap_xterm256(rgb);
        xterm_rgb(entries[k], e);
        above = colormap_luminance(e);
    }
}

void colormap_xterm_rgb(int entry, double rgb[3])
{
    xterm_rgb(entry < 16 ? 16 : entry > 255 ? 255 : entry, rgb);
}

double colormap_luminance(const double rgb[3])
{
    return 0.2126 * linear(rgb[0]) + 0.7152 * linear(rgb[1]) + 0.0722 * linear(rgb[2]);
}

int colormap_white_text(const double rgb[3])
{
    double l = colormap_luminance(rgb);

    /* Contrast (L1 + 0.05) / (L2 + 0.05) with white (1) and with black (0). */
    return (1.05 / (l + 0.05)) > ((l + 0.05) / 0.05);
}
