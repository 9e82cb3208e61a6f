/* builtin.c - finding the decks and schedules built into the binary. */
#include <string.h>

#include "builtin.h"

const struct sim_builtin *sim_builtin_find(const char *name)
{
    for (const struct sim_builtin *b = builtin_files; b->name != NULL; b++) {
        if (strcmp(b->name, name) == 0)
            return b;
    }
    return NULL;
}

const struct sim_builtin *sim_builtin_at(size_t index)
{
    for (size_t i = 0; builtin_files[i].name != NULL; i++) {
        if (i == index)
            return &builtin_files[i];
    }
    return NULL;
}
