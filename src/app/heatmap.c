/* heatmap.c - a figure over two axes as characters and ANSI colours (heatmap.h). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "colormap.h"
#include "heatmap.h"

#define LEVELS 10
#define MAX_CELLS 512

/* From low to high; a blank is a cell with no figure.  The characters
 * alone read as a ramp, so that the map reads without colour too. */
static const char ramp[LEVELS + 1] = ".:-=+*#%@$";

/* The grid index shown in cell i of n over an axis of count values: even
 * steps, the first and last values kept. */
static int sample(int i, int n, int count)
{
    return n <= 1 ? 0 : (int)lround((double)i * (count - 1) / (n - 1));
}

static int level(double v, double lo, double hi)
{
    int k = hi > lo ? (int)floor((v - lo) / (hi - lo) * LEVELS) : LEVELS / 2;

    return k < 0 ? 0 : k >= LEVELS ? LEVELS - 1 : k;
}

/* The character a mark is drawn as, or 0. */
static char mark_char(unsigned char mark)
{
    return (mark & HEATMAP_BEST) ? 'B' : (mark & HEATMAP_PARETO) ? 'o'
                                       : (mark & HEATMAP_FAILS) ? '/' : 0;
}

/* The ten steps' colours on a colour terminal: viridis at each step's
 * middle (xterm's entries, each lighter than the step's before) and the
 * text that reads on each, black (30) or white (97); worked out once a map. */
struct step_colours {
    int entry[LEVELS];
    int text[LEVELS];
};

static void step_colours_make(struct step_colours *c)
{
    double rgb[3];

    colormap_xterm256_ramp(LEVELS, c->entry);
    for (int k = 0; k < LEVELS; k++) {
        colormap_xterm_rgb(c->entry[k], rgb);
        c->text[k] = colormap_white_text(rgb) ? 97 : 30;
    }
}

/* Step k's cell (k < 0: no figure), or its mark, in colour when colours is
 * not NULL. */
static void cell(FILE *f, int k, const struct step_colours *colours, unsigned char mark)
{
    char m = mark_char(mark), c = m != 0 ? m : k >= 0 ? ramp[k] : ' ';

    /* A design that fails is hatched, not coloured: it is out of the running. */
    if (k < 0 || (mark & HEATMAP_FAILS) || colours == NULL)
        fputc(c, f);
    else
        fprintf(f, "\033[%d%s;48;5;%dm%c\033[0m", colours->text[k], mark != 0 ? ";1" : "",
                colours->entry[k], c);
}

void heatmap_print(FILE *f, const struct heatmap *h)
{
    char label[32], ylab[MAX_CELLS][16];
    struct step_colours ramp_colours;
    const struct step_colours *colours = h->color ? &ramp_colours : NULL;
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    int lw = (int)strlen(h->y_name), cols, rows, cw;

    for (int i = 0; i < h->nx * h->ny; i++) {
        if (isfinite(h->z[i])) {
            lo = fmin(lo, h->z[i]);
            hi = fmax(hi, h->z[i]);
        }
    }
    if (h->color)
        step_colours_make(&ramp_colours);
    fprintf(f, "%s\n", h->title);
    if (!(lo <= hi)) {
        fprintf(f, "(no design has this figure)\n");
        return;
    }
    rows = h->ny < h->height ? h->ny : h->height;
    rows = rows > MAX_CELLS ? MAX_CELLS : rows < 1 ? 1 : rows;
    for (int r = 0; r < rows; r++) {
        snprintf(ylab[r], sizeof ylab[r], "%.6g", h->y[sample(r, rows, h->ny)]);
        if ((int)strlen(ylab[r]) > lw)
            lw = (int)strlen(ylab[r]);
    }
    cols = h->width - lw - 3;
    cols = h->nx < cols ? h->nx : cols;
    cols = cols > MAX_CELLS ? MAX_CELLS : cols < 1 ? 1 : cols;
    /* A few columns are drawn wider, so that each has room for its value. */
    cw = (h->width - lw - 3) / cols;
    cw = cw > 6 ? 6 : cw < 1 ? 1 : cw;
    /* The rows from the highest value down, as a graph's y axis runs;
     * every row labelled when there are few, every fifth when many. */
    fprintf(f, "%*s\n", lw, h->y_name);
    for (int r = rows - 1; r >= 0; r--) {
        int iy = sample(r, rows, h->ny);
        bool named = rows <= 12 || r % 5 == 0 || r == rows - 1;

        fprintf(f, "%*s |", lw, named ? ylab[r] : "");
        for (int c = 0; c < cols; c++) {
            long at = (long)sample(c, cols, h->nx) * h->ny + iy;
            double v = h->z[at];
            unsigned char m = h->mark != NULL ? h->mark[at] : 0;

            for (int k = 0; k < cw; k++)
                cell(f, isfinite(v) ? level(v, lo, hi) : -1, colours, m);
        }
        fputc('\n', f);
    }
    /* A value under each column where it fits with room to spare, the last
     * column's always, and a tick above each value.  The last value is
     * moved left as far as it must to end where the map does, so that no
     * line is wider than the map; a value that would run into the next one
     * is left out. */
    {
        char line[MAX_CELLS * 6 + 64], ticks[MAX_CELLS * 6 + 64];
        int used = 0, end = cols * cw;
        int last_n = snprintf(label, sizeof label, "%.6g", h->x[sample(cols - 1, cols, h->nx)]);
        int last_at = end - last_n < (cols - 1) * cw ? end - last_n : (cols - 1) * cw;

        if (last_at < 0)
            last_at = 0;   /* a map narrower than its one value */

        memset(line, ' ', sizeof line);
        memset(ticks, '-', sizeof ticks);
        for (int c = 0; c < cols; c++) {
            int n = snprintf(label, sizeof label, "%.6g", h->x[sample(c, cols, h->nx)]);
            int at = c * cw;

            if (c == cols - 1)
                at = last_at;
            else if (at < used || at + n + 3 > last_at)
                continue;
            memcpy(line + at, label, (size_t)n);
            /* The first column's tick is the axes' corner. */
            if (c > 0)
                ticks[c * cw] = '+';
            used = at + n + 3;
        }
        line[used - 3] = '\0';
        ticks[end] = '\0';
        fprintf(f, "%*s +%s\n", lw, "", ticks);
        fprintf(f, "%*s  %s\n", lw, "", line);
    }
    fprintf(f, "%*s  %s\n", lw, "", h->x_name);
    /* The legend: each step, what it stands for. */
    fprintf(f, "\nscale (%d steps of %.6g):\n", LEVELS, (hi - lo) / LEVELS);
    for (int k = 0; k < LEVELS; k++) {
        fputs("  ", f);
        cell(f, k, colours, 0);
        fprintf(f, " %.6g to %.6g\n", lo + (hi - lo) * k / LEVELS,
                lo + (hi - lo) * (k + 1) / LEVELS);
    }
    fputs("  ", f);
    cell(f, -1, NULL, 0);
    fputs(" no figure\n", f);
    if (h->mark != NULL) {
        fprintf(f, "  %c fails a requirement\n  %c one of the Pareto set\n  %c the best\n",
                mark_char(HEATMAP_FAILS), mark_char(HEATMAP_PARETO), mark_char(HEATMAP_BEST));
    }
}
