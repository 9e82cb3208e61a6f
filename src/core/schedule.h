/*
 * schedule.h - driving schedules inside the core (report ch. III, docs/design.md §9):
 * speed against time with linear interpolation between points, and the
 * J227a phases a speed table cannot say (coast, brake to rest).
 */
#ifndef EVSIM_SCHEDULE_H
#define EVSIM_SCHEDULE_H

#include <stddef.h>

#include "sim.h"

/* How the segment ending at a point is driven. */
enum sched_phase {
    SCHED_FOLLOW = 0,   /* follow the speed (the EPA schedules, cruise) */
    SCHED_COAST,        /* J227a: no tractive power; the speed is what the car does */
    SCHED_BRAKE         /* J227a: brake to rest at a constant rate by the segment's end */
};

struct sim_schedule {
    size_t n;                 /* points */
    double *t;                /* s, t[0] = 0, strictly increasing */
    double *v;                /* km/h */
    unsigned char *phase;     /* enum sched_phase of the segment ending at point i */
    double repeat_from_s;     /* passes after the first run from here: a cruise's climb from
                                 rest is driven once */
    char name[SIM_NAME_MAX];
};

/* The segment (i - 1, i] holding time t of one pass (0 < t <= duration), found
 * from *hint (the last answer, for O(1) stepping); 1 for t <= 0. */
size_t sched_segment(const struct sim_schedule *s, double t, size_t *hint);

/* Speed (km/h) at time t of one pass, linear between points; clamped to the
 * pass.  hint as for sched_segment (may be NULL). */
double sched_speed_at(const struct sim_schedule *s, double t, size_t *hint);

#endif
