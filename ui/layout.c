/*
 * layout.c - the dashboard's regions (layout.h).  The gauges keep their
 * height; the trace takes whatever the terminal has left, so a taller
 * terminal shows the speeds finer and a wider one more time.
 */
#include <string.h>

#include "layout.h"

void layout_compute(int cols, int rows, struct layout *out)
{
    int gy, gw;

    memset(out, 0, sizeof *out);
    if (cols < LAYOUT_MIN_COLS || rows < LAYOUT_MIN_ROWS) {
        out->too_small = true;
        return;
    }
    out->title = (struct rect){ 0, 0, cols, 1 };
    out->status = (struct rect){ 0, rows - 1, cols, 1 };
    out->annunciators = (struct rect){ 0, rows - 2, cols, 1 };
    /* A rule above the gauges, then their lines. */
    gy = rows - 2 - LAYOUT_GAUGE_ROWS;
    out->trace = (struct rect){ 0, 1, cols, gy - 2 };
    gw = cols / 3;
    for (int i = 0; i < 3; i++) {
        int x = i * gw;

        out->gauges[i] = (struct rect){ x, gy, i == 2 ? cols - x : gw, LAYOUT_GAUGE_ROWS };
    }
}
