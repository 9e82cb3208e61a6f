/*
 * kind_table.h - the look-ups every table of component kinds offers
 * (sim.h): a row by its index until NULL, by its deck word (any case) and by
 * its card code.  A table's file defines its rows and says
 * KIND_TABLE_LOOKUPS(sim_X_kind, rows).
 */
#ifndef EVSIM_KIND_TABLE_H
#define EVSIM_KIND_TABLE_H

#include <stddef.h>
#include <strings.h>

#define KIND_TABLE_LOOKUPS(kind, rows)                                                         \
    const struct kind *kind##_at(size_t i)                                                     \
    {                                                                                          \
        return i < sizeof rows / sizeof rows[0] ? rows[i] : NULL;                              \
    }                                                                                          \
    const struct kind *kind##_find(const char *word)                                           \
    {                                                                                          \
        for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {                            \
            if (strcasecmp(rows[i]->word, word) == 0)                                          \
                return rows[i];                                                                \
        }                                                                                      \
        return NULL;                                                                           \
    }                                                                                          \
    const struct kind *kind##_card(int card_code)                                              \
    {                                                                                          \
        for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {                            \
            if (rows[i]->card_code >= 0 && rows[i]->card_code == card_code)                    \
                return rows[i];                                                                \
        }                                                                                      \
        return NULL;                                                                           \
    }

#endif
