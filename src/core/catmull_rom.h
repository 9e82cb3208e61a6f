/*
 * catmull_rom.h - cubic interpolation through evenly spaced nodes (the
 * Catmull-Rom spline): exact on a quadratic, and needing no solve, so a
 * table of a smooth function is read in a dozen operations.  The road-load
 * tables use it: Eq 3's v^2.8 (roadload.c) and J2951's road load (quality.c).
 */
#ifndef EVSIM_CATMULL_ROM_H
#define EVSIM_CATMULL_ROM_H

/* The value a share u (0 <= u < 1) of the way from node p[1] to node p[2],
 * with p[0] and p[3] the nodes either side of them. */
static inline double catmull_rom(const double *p, double u)
{
    return p[1]
           + 0.5 * u
                 * (p[2] - p[0]
                    + u * (2.0 * p[0] - 5.0 * p[1] + 4.0 * p[2] - p[3]
                           + u * (3.0 * (p[1] - p[2]) + p[3] - p[0])));
}

#endif
