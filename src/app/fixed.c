/* fixed.c - fixed-point text as printf makes it, by integer arithmetic. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "fixed.h"

#define FIXED_MAX_DIGITS 9
/* Scaled values up to this are integers a double holds exactly, with room
 * for the rounding test below. */
#define FIXED_MAX_SCALED 1e15
/* How near a half the scaled value's fraction may come before the exact
 * decimal expansion is needed to round it (a double's error in v * 10^d is
 * under 1e-15 of it, far inside this). */
#define FIXED_TIE_MARGIN 1e-6

static const double pow10_of[FIXED_MAX_DIGITS + 1] = {
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9,
};

/* printf's own text: for what the fast way cannot round with certainty. */
static int slow_put(char *p, size_t size, double v, int w, int d)
{
    int n = snprintf(p, size, "%*.*f", w, d, v);

    return n < 0 ? 0 : (size_t)n < size ? n : (int)size - 1;
}

int fixed_put(char *p, size_t size, double v, int w, int d)
{
    double a = fabs(v), s, whole, frac;
    uint64_t n;
    char digits[24];
    int len = 0, neg = signbit(v) != 0, out = 0;

    if (d < 0 || d > FIXED_MAX_DIGITS || !isfinite(v))
        return slow_put(p, size, v, w, d);
    s = a * pow10_of[d];
    if (!(s < FIXED_MAX_SCALED))
        return slow_put(p, size, v, w, d);
    frac = modf(s, &whole);
    /* printf rounds the exact binary value; s is v * 10^d to within an ulp,
     * so unless the fraction is all but a half the nearest integer is the
     * same either way. */
    if (fabs(frac - 0.5) < FIXED_TIE_MARGIN)
        return slow_put(p, size, v, w, d);
    n = (uint64_t)whole + (frac > 0.5);
    /* The digits, last first; at least one before the point. */
    do {
        digits[len++] = (char)('0' + n % 10);
        n /= 10;
    } while (n > 0 || len <= d);
    if ((size_t)(len + neg + 1 + w) >= size)
        return slow_put(p, size, v, w, d);   /* it may not fit: cut as snprintf cuts */
    for (int chars = len + neg + (d > 0); out < w - chars; out++)
        p[out] = ' ';
    if (neg)
        p[out++] = '-';
    while (len > d)
        p[out++] = digits[--len];
    if (d > 0) {
        p[out++] = '.';
        while (len > 0)
            p[out++] = digits[--len];
    }
    p[out] = '\0';
    return out;
}
