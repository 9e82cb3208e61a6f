/*
 * deck_keys.h - every key of an evsim deck: its section (the report's
 * Table II grouping), type, field, unit, range and when it applies.  The
 * parser, the validation and the tests all read this one table.
 */
#ifndef EVSIM_DECK_KEYS_H
#define EVSIM_DECK_KEYS_H

#include <stdbool.h>
#include <stddef.h>

enum deck_kind {
    DECK_NUMBER,     /* double */
    DECK_INTEGER,    /* int */
    DECK_CHOICE,     /* int set from one of the key's words */
    DECK_KIND,       /* a component kind: its table's row, named by the row's word */
    DECK_LIST,       /* double[], count in an int field */
    DECK_TABLE,      /* double[rows][cols], one row per continuation line */
    DECK_PATH,       /* char[SIM_PATH_MAX] */
    DECK_REPEAT      /* int passes, or the word until-empty for 0 */
};

/* When a key is read: it is an error to give it otherwise. */
enum deck_when {
    WHEN_ALWAYS,
    WHEN_GEARS,      /* [transmission] type = gears */
    WHEN_CVT,        /* [transmission] type = cvt */
    WHEN_STEP,       /* [controller] type = step */
    WHEN_CHOPPER,    /* [controller] type = chopper */
    WHEN_HYBRID,     /* a [hybrid] section is present */
    WHEN_HYBRID_GEARS, /* a [hybrid] section with a gearbox */
    WHEN_DESIGN,     /* [program] option = design */
    WHEN_CRUISE,     /* [schedule] cycle = cruise */
    WHEN_FILE,       /* [schedule] cycle = file */
    WHEN_SINGLE,     /* [transmission] type = single */
    WHEN_REPORT_ROAD,    /* [vehicle] road_load = report (the default) */
    WHEN_COASTDOWN,  /* [vehicle] road_load = coastdown */
    WHEN_LI_ION,     /* [battery] type = li-ion */
    WHEN_DC,         /* [motor] type = series or shunt */
    WHEN_PM,         /* [motor] type = pm */
    WHEN_INVERTER    /* [controller] type = inverter */
};

struct deck_choice {
    const char *word;
    int value;
};

struct sim_config;

/* A component kind's checks tell each problem of its own keys to this: the
 * key's name in the kind's section, and why. */
typedef void (*deck_report_fn)(void *ctx, const char *key, const char *text);

/* A key that names a component kind: the words of its table's rows, and
 * the row a configuration names (sim.h's sim_X_kind_at tables). */
struct deck_kinds {
    const char *(*word_at)(size_t i);                      /* row i's word; NULL past the last */
    bool (*set)(struct sim_config *cfg, const char *word); /* names that row; false if none */
    const char *(*word_of)(const struct sim_config *cfg);  /* its row's word; NULL for none */
};

struct deck_key {
    const char *section;
    const char *name;
    enum deck_kind kind;
    size_t offset;           /* of the field in struct sim_config */
    size_t count_offset;     /* DECK_LIST: of its int count */
    double min, max;         /* allowed range of each number */
    bool min_open, max_open; /* exclusive bounds */
    int max_count;           /* DECK_LIST: most values; DECK_TABLE: most rows */
    int cols;                /* DECK_TABLE: values per row */
    const char *unit;        /* printed after numbers: "kW", "" for none */
    const struct deck_choice *choices;   /* DECK_CHOICE, NULL-terminated */
    enum deck_when when;
    bool required;           /* must be given whenever `when` holds */
    const char *what;        /* what the value is, for messages */
    const struct deck_kinds *kinds;      /* DECK_KIND */
};

extern const struct deck_key deck_keys[];
extern const size_t deck_key_count;

/* Sections in the order of the report's Table II; required ones first. */
struct deck_section {
    const char *name;
    bool required;
};

extern const struct deck_section deck_sections[];
extern const size_t deck_section_count;

/* The key in section, or NULL. */
const struct deck_key *deck_key_find(const char *section, const char *name);

/* The section's index, or -1. */
int deck_section_find(const char *name);

#endif
