/*
 * app.h - evsim's application layer, between the simulation core (sim.h)
 * and its two front ends (the batch commands in src/, the dashboard in ui/):
 * decks and schedules from files, the command line's overrides, a drive as
 * the dashboard runs it, recordings and journals, the history of runs, and
 * a batch run's whole output.  It prints and reads files; the core does not.
 * The front ends and the tests include this header alone.
 */
#ifndef EVSIM_APP_H
#define EVSIM_APP_H

#include "sim.h"

/* Exit statuses, errors on stderr, command-line numbers; the commands. */
#include "cli.h"
/* Each command's options as tables, read with getopt_long. */
#include "options.h"
/* A deck from a file or built in, with its text. */
#include "deckfile.h"
/* A run's configuration: the deck, the overrides, the schedule. */
#include "setup.h"
/* The EVSIM report, the CSV trace, JSON. */
#include "report.h"
/* Files saved whole or not at all. */
#include "savefile.h"
/* A drive as the dashboard runs it: the sim, who drives, the pedal. */
#include "session.h"
/* Saved drives (evsim-recording(5)) and journals of drives under way. */
#include "recording.h"
#include "recorder.h"
#include "journal.h"
/* evsim's data directory and the history of runs kept in it. */
#include "datadir.h"
#include "history.h"
/* A batch run's whole output, and keeping it in the history. */
#include "batch.h"

#endif
