/*
 * rate.h - the rates the dashboard runs a drive at, simulated time to wall
 * time: a quarter of the wall clock's pace up to 64 times it, then as fast
 * as it goes; their labels, and the names the command line gives them.
 */
#ifndef EVSIM_UI_RATE_H
#define EVSIM_UI_RATE_H

#include <stdbool.h>

#define RATE_COUNT 10
#define RATE_ONE 2                   /* the index of 1x, the wall clock's pace */
#define RATE_MAX (RATE_COUNT - 1)    /* as fast as it goes */

/* The rate's factor (infinite for as fast as it goes) and its label ("2x",
 * with a multiplication sign in Unicode). */
double rate_factor(int rate);
const char *rate_label(int rate, bool unicode);

/* The rate a name gives (1/4, 1/2, 0.25, 0.5, 1, 2, ... 64, max): true and
 * *rate set, or false. */
bool rate_parse(const char *name, int *rate);

#endif
