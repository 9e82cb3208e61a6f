/*
 * rate.c - the dashboard's rates (rate.h).
 */
#include <math.h>
#include <string.h>

#include "rate.h"

static const double factors[RATE_COUNT] = { 0.25, 0.5, 1, 2, 4, 8, 16, 32, 64, HUGE_VAL };
static const char *const labels_utf8[RATE_COUNT] = {
    "\u00bc\u00d7", "\u00bd\u00d7", "1\u00d7", "2\u00d7", "4\u00d7", "8\u00d7",
    "16\u00d7", "32\u00d7", "64\u00d7", "max"
};
static const char *const labels_ascii[RATE_COUNT] = {
    "1/4x", "1/2x", "1x", "2x", "4x", "8x", "16x", "32x", "64x", "max"
};
static const char *const names[RATE_COUNT] = { "1/4", "1/2", "1", "2", "4", "8", "16", "32",
                                               "64", "max" };

double rate_factor(int rate)
{
    return factors[rate];
}

const char *rate_label(int rate, bool unicode)
{
    return unicode ? labels_utf8[rate] : labels_ascii[rate];
}

bool rate_parse(const char *name, int *rate)
{
    for (int r = 0; r < RATE_COUNT; r++) {
        if (strcmp(name, names[r]) == 0 || (r == 0 && strcmp(name, "0.25") == 0)
            || (r == 1 && strcmp(name, "0.5") == 0)) {
            *rate = r;
            return true;
        }
    }
    return false;
}
