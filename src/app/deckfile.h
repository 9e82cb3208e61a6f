/*
 * deckfile.h - decks read from disk, or the built-in reference deck, for
 * the front ends: the text kept beside the configuration it parses to.
 */
#ifndef EVSIM_DECKFILE_H
#define EVSIM_DECKFILE_H

#include <stddef.h>

#include "sim.h"

/* A deck read into a configuration. */
struct loaded_deck {
    struct sim_config cfg;
    char name[SIM_PATH_MAX];  /* as given, or "testbed.deck (built in)" */
    char dir[SIM_PATH_MAX];   /* directory its relative paths are read from; "" for built in */
    char *text;               /* the deck's text, owned */
    size_t len;
};

/* Read and parse the deck at path, or the built-in reference deck if path is
 * NULL.  On failure print every problem to stderr and return EXIT_BAD_INPUT;
 * 0 on success.  Free with deckfile_free(). */
int deckfile_load(const char *path, struct loaded_deck *out);
void deckfile_free(struct loaded_deck *d);

/* Print a deck's problems to stderr, one a line, and how many more. */
void deckfile_print_diags(const struct sim_diags *diags);

/* Read a whole file (at most max bytes) into a NUL-terminated buffer.  On
 * failure return NULL with *why set to a message such as "No such file or
 * directory" or "is a directory". */
char *deckfile_read(const char *path, size_t max, size_t *len, const char **why);

/* How the built-in deck's name says so, and a name's length without it
 * (for where room is short). */
#define DECKFILE_BUILT_IN " (built in)"
size_t deckfile_bare_len(const char *name);

#endif
