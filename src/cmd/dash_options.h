/*
 * dash_options.h - the dashboard's options on the command line of `evsim
 * drive` and `evsim replay` (--no-color, --ascii, --paused, --stats, --rate
 * 1/4|1/2|1..64|max), taken into the dashboard's struct dash_options.
 */
#ifndef EVSIM_DASH_OPTIONS_H
#define EVSIM_DASH_OPTIONS_H

#include "options.h"

struct fail;

/* The table, and an option_group's function that takes them into a
 * struct dash_options (ctx). */
extern const struct option_def dash_option_defs[];
int dash_take_option(void *ctx, int id, const char *value, struct fail *why);

#endif
