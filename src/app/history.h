/*
 * history.h - every finished run kept in an SQLite database
 * ($XDG_DATA_HOME/evsim/history.sqlite, made on first use): when, the deck
 * (name and a hash of its text), the schedule, who drove, the totals, the
 * drive quality and the recording, if one was saved.  The schema carries its
 * version and is migrated forward on open; several evsim processes may use
 * it at once (write-ahead log: readers never wait for a writer, a writer
 * waits for another).
 */
#ifndef EVSIM_HISTORY_H
#define EVSIM_HISTORY_H

#include <stdbool.h>
#include <stddef.h>

#include "history_run.h"
#include "sim.h"

struct fail;

#define HISTORY_SCHEMA 5
#define HISTORY_PENDING 1            /* a run waits in pending/ for the history to be free */

struct history;

enum history_mode {
    HISTORY_READ,                    /* to list runs: waits for no writer, writes nothing */
    HISTORY_WRITE                    /* to keep runs */
};

/* Open the database at path, or the default one if path is NULL: made if
 * it is not there yet, migrated if its schema is behind; to write, with the
 * runs pending folded in.  NULL with the problem in *why ("... is
 * read-only" for a writer that may not write it). */
struct history *history_open(const char *path, enum history_mode mode, struct fail *why);
void history_close(struct history *h);

/* The schema version a database at path has now (0: none yet). */
int history_schema(struct history *h);

/* Keep a finished run in the history at path (NULL: evsim's own).  0, its
 * id to *id, and in *why (status 0) what folding in the runs pending
 * before it left to say, if anything.  HISTORY_PENDING if another evsim
 * held the history past a moment's wait: the run waits in a file of its
 * own under pending/ beside it, for the next evsim that opens the history
 * to write to fold in, and *why (status 0) says where.  Or -1 with why it
 * is not kept in *why. */
int history_keep(const char *path, const struct history_run *run, long long *id,
                 struct fail *why);

/* Keep a finished run in a history opened to write, as history_keep does. */
int history_add(struct history *h, const struct history_run *run, long long *id,
                struct fail *why);

/* What opening a history to write left to say (a pending file that is not
 * a run, say), or "". */
const char *history_note(const struct history *h);

/* How many runs wait in pending/ for the history; -1 with *why. */
int history_pending(struct history *h, struct fail *why);

/* A saved recording for a run kept before it was saved: 0, or -1 with *why. */
int history_set_recording(struct history *h, long long id, const char *path, struct fail *why);

/* Runs matching the filters (NULL or "" for any), newest first, at most
 * limit, each to fn.  0, or -1 with the problem in *why. */
struct history_filter {
    const char *deck_hash;
    const char *deck;                /* a substring of the name */
    const char *schedule;
    const char *driver;              /* a prefix: "micro" matches every type */
    int limit;
};

typedef void (*history_fn)(void *ctx, const struct history_run *run);

int history_list(struct history *h, const struct history_filter *f, history_fn fn, void *ctx,
                 struct fail *why);

/* Fill a history_run from a run's outcome. */
void history_fill(struct history_run *run, const char *kind, const char *deck,
                  const char *deck_text, size_t deck_len, const char *schedule,
                  const char *driver, int states, const struct sim_totals *t,
                  const struct sim_quality *q);

/* The hash that names a deck's text (FNV-1a, 16 hex digits). */
void history_deck_hash(const char *text, size_t len, char out[17]);

/* For the tests: a function given each connection to the database as it is
 * opened, where a test can set a limit SQLite will meet (max_page_count). */
struct sqlite3;
void history_set_open_hook(void (*hook)(struct sqlite3 *db));

#endif
