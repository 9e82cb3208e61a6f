/*
 * layout.h - where each part of the dashboard goes on a terminal of a given
 * size: the title row, the trace, the gauges (three columns: motor, battery,
 * driver) with the annunciators under them, and the status row.
 */
#ifndef EVSIM_UI_LAYOUT_H
#define EVSIM_UI_LAYOUT_H

#include <stdbool.h>

#define LAYOUT_MIN_COLS 80
#define LAYOUT_MIN_ROWS 24
#define LAYOUT_GAUGE_ROWS 7          /* gauge lines in each column */

struct rect {
    int x, y, w, h;
};

struct layout {
    bool too_small;                  /* below LAYOUT_MIN_COLS x LAYOUT_MIN_ROWS */
    struct rect title, trace, gauges[3], annunciators, status;
};

/* The layout of a cols x rows terminal. */
void layout_compute(int cols, int rows, struct layout *out);

#endif
