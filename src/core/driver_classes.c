/*
 * driver_classes.c - the table of driver classes and the look-ups by name
 * that the command line, recordings, the history and the dashboard use.  It
 * is the only file that names every class; the classes call driver.c's
 * helpers and never this table, so the table, the classes and the helpers
 * form no cycle.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "driver.h"

/* Every driver there is, in the order the front ends list them: a new one
 * is its own file (driver_NAME.c, defining driver_NAME_class) and a line in
 * each of these two lists. */
extern const struct sim_driver_class driver_operator_class, driver_micro_class,
    driver_lqr_class, driver_lua_class, driver_exec_class;

static const struct sim_driver_class *const classes[] = {
    &driver_operator_class,
    &driver_micro_class,
    &driver_lqr_class,
    &driver_lua_class,
    &driver_exec_class,
};

#define N_CLASSES (sizeof classes / sizeof classes[0])

const struct sim_driver_class *sim_driver_class_at(size_t i)
{
    return i < N_CLASSES ? classes[i] : NULL;
}

const struct sim_driver_class *sim_driver_class_find(const char *name)
{
    for (size_t i = 0; i < N_CLASSES; i++) {
        if (strcmp(classes[i]->name, name) == 0)
            return classes[i];
    }
    return NULL;
}

/* A whole number from min to max, all of s. */
static bool whole_in(const char *s, int min, int max, int *out)
{
    char *end;
    long v;

    if (*s < '0' || *s > '9')
        return false;
    v = strtol(s, &end, 10);
    if (*end != '\0' || v < min || v > max)
        return false;
    *out = (int)v;
    return true;
}

bool sim_driver_parse(const char *word, struct sim_driver_spec *out)
{
    const char *colon = strchr(word, ':');
    size_t n = colon != NULL ? (size_t)(colon - word) : strlen(word);

    memset(out, 0, sizeof *out);
    for (size_t i = 0; i < N_CLASSES; i++) {
        const struct sim_driver_class *c = classes[i];

        if (strlen(c->name) != n || strncmp(c->name, word, n) != 0)
            continue;
        if (c->arg != NULL) {
            /* A controller of the user's own: its file or command follows. */
            if (colon == NULL || colon[1] == '\0')
                return false;
            out->source = colon + 1;
        } else if (c->variant_max == 0) {
            /* A class without variants: its name alone. */
            if (colon != NULL)
                return false;
        } else if (colon == NULL
                   || !whole_in(colon + 1, c->variant_min, c->variant_max, &out->variant)) {
            return false;
        }
        out->cls = c;
        return true;
    }
    return false;
}

void sim_driver_choices(char *out, size_t n)
{
    char items[3 * N_CLASSES + 3][48];
    size_t k = 0, used = 0;

    /* A few variants are each named; more are a range. */
    for (size_t i = 0; i < N_CLASSES; i++) {
        const struct sim_driver_class *c = classes[i];

        if (c->arg != NULL)
            snprintf(items[k++], sizeof items[0], "%s:%s", c->name, c->arg);
        else if (c->variant_max == 0)
            snprintf(items[k++], sizeof items[0], "%s", c->name);
        else if (c->variant_max - c->variant_min < 3)
            for (int v = c->variant_min; v <= c->variant_max; v++)
                snprintf(items[k++], sizeof items[0], "%s:%d", c->name, v);
        else
            snprintf(items[k++], sizeof items[0], "%s:%d to %s:%d", c->name, c->variant_min,
                     c->name, c->variant_max);
    }
    out[0] = '\0';
    for (size_t i = 0; i < k && used < n; i++) {
        int w = snprintf(out + used, n - used, "%s%s", i == 0 ? "" : i + 1 == k ? " or " : ", ",
                         items[i]);

        if (w < 0)
            return;
        used += (size_t)w;
    }
}
