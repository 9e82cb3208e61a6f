/*
 * deckfile.h - the one way a deck is loaded: an INI deck or a 1983 card
 * deck, from a file, built into the binary, or held in a recording; the
 * text kept beside the configuration it parses to (and a card deck's own
 * schedule).  Problems come back in a fail record, each at its place.
 */
#ifndef EVSIM_DECKFILE_H
#define EVSIM_DECKFILE_H

#include <stdbool.h>
#include <stddef.h>

#include "sim.h"

struct fail;

/* Where a deck comes from. */
struct deck_source {
    const char *path;            /* its file; NULL (and no text): the built-in reference deck */
    const char *text;            /* or its text, text[0..len) (a recording's), path its name */
    size_t len;
    bool card;                   /* a card deck whatever its content (--card); otherwise a card
                                    deck is known by its content */
    enum sim_compat compat;      /* how a card deck's mph schedule is read */
    /* A recording's deck: the recording (for messages; NULL if none), its
     * line before the deck's first, and the evsim that made it. */
    const char *recording;
    int recording_line;
    const char *recording_version;
};

/* A deck read into a configuration. */
struct loaded_deck {
    struct sim_config cfg;
    char name[SIM_PATH_MAX];     /* as given, or "testbed.deck (built in)" */
    char dir[SIM_PATH_MAX];      /* directory its relative paths are read from; "" for built in */
    char *text;                  /* the deck's text, owned */
    size_t len;
    bool card;                   /* it is a 1983 card deck */
    struct sim_schedule *schedule;   /* a card deck's own schedule, owned; NULL for an INI deck */
};

/* Read and parse the deck src names.  0; or EXIT_BAD_INPUT (a deck that
 * does not read or parse: every problem in *why, at its place) or 1 (no
 * memory), with nothing to free.  Free with deckfile_free(). */
int deckfile_load(const struct deck_source *src, struct loaded_deck *out, struct fail *why);
void deckfile_free(struct loaded_deck *d);

/* Read a whole file (at most max bytes) into a NUL-terminated buffer.  On
 * failure return NULL with *why set to a message such as "No such file or
 * directory" or "is a directory". */
char *deckfile_read(const char *path, size_t max, size_t *len, const char **why);

/* How the built-in deck's name says so, and a name's length without it
 * (for where room is short). */
#define DECKFILE_BUILT_IN " (built in)"
size_t deckfile_bare_len(const char *name);

#endif
