/* builtin.h - the files of decks/ compiled into the binary (tools/embed.sh). */
#ifndef EVSIM_BUILTIN_H
#define EVSIM_BUILTIN_H

#include "sim.h"

/* Generated: every shipped deck and schedule, ended by an entry with a NULL name. */
extern const struct sim_builtin builtin_files[];

#endif
