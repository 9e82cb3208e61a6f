/*
 * recording.h - a saved drive (evsim-recording(5)): a versioned text file
 * that stands alone.  It holds the deck the drive ran (its text, embedded),
 * the options it ran with, the schedule when it came from a file, every
 * command at the increment it took effect, and the result, so that a replay
 * can say whether it still reproduces the drive bit for bit.
 */
#ifndef EVSIM_RECORDING_H
#define EVSIM_RECORDING_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "session.h"
#include "sim.h"

struct fail;

/* Format 1; 2 for a recording that holds a controller of the user's own
 * (its script, and the commands it gave); 3 for one with a string that must
 * be escaped to stay on its line.  A recording is written in the lowest
 * format that holds it, a journal in the latest (this evsim reads it back). */
#define RECORDING_FORMAT 3
#define RECORDING_MAX_OPTIONS 32
/* The format's limits, checked before anything is allocated: every count
 * also against the lines the rest of the file has. */
#define RECORDING_MAX_EVENTS (1L << 24)
#define RECORDING_MAX_LINES (1L << 22)   /* a deck's or a script's */

enum recording_kind {
    RECORDING_DRIVE,                 /* a dashboard drive: the session's events */
    RECORDING_RUN                    /* an `evsim run`: its options say who drove */
};

struct recording_result {
    long increments;
    double time_s, distance_km, battery_kwh, discharge_pct;
    unsigned long long trace_hash;   /* of every increment's record */
};

struct recording {
    int format;
    char file[SIM_PATH_MAX];         /* read from (its messages name it), or "" */
    int deck_line;                   /* the file's line before the deck's first */
    char version[32];                /* of the evsim that recorded it */
    enum recording_kind kind;
    char deck_name[SIM_PATH_MAX];
    char *deck_text;                 /* owned */
    size_t deck_len;
    int argc;                        /* the run options, as given */
    char *argv[RECORDING_MAX_OPTIONS];
    double dt;
    /* The schedule, when it came from a file (else the deck and options name it). */
    size_t points;
    double *point_t, *point_kmh;
    char schedule_name[SIM_PATH_MAX];
    /* A Lua controller's script, kept for reference (a replay plays its
     * commands back, it does not run it); NULL if none. */
    char *script_text;               /* owned */
    size_t script_len;
    char script_name[SIM_PATH_MAX];
    struct session_event *events;    /* owned; their sources are the recording's strings */
    size_t n_events;
    char **strings;                  /* owned: the driver events' sources, read back */
    size_t n_strings;
    bool has_result;
    struct recording_result result;
    bool stopped;                    /* format 3: saved before its end, stopping where its
                                        result says (without: played to its end) */
};

/* The format r must be written in: 2 if it holds a controller of the
 * user's own, else 1. */
int recording_format_of(const struct recording *r);

/* Write r; 0, or -1 on a write error. */
int recording_write(FILE *f, const struct recording *r);

/* Read a recording from text; 0, or -1 with the problem in *why at
 * FILE:LINE, what was expected. */
int recording_parse(const char *text, size_t len, const char *file, struct recording *out,
                    struct fail *why);

void recording_free(struct recording *r);

/* A journal (recording.c's top comment): the head of a recording, then the
 * events appended one line each as they come, "at K" as the drive goes on
 * and "restart" when it begins again.  The parts, for the journal's writer: */
int recording_write_head(FILE *f, const struct recording *r, const char *magic, int format);
int recording_write_event(FILE *f, const struct session_event *e, double dt, int format);

/* Read a journal back: its head and events into out, how far the drive had
 * got (increments) to *at_k.  0, or -1 with the problem in *why. */
int recording_parse_journal(const char *text, size_t len, const char *file,
                            struct recording *out, long *at_k, struct fail *why);

/* The result of a run of `increments` increments with totals t. */
void recording_result_of(long increments, const struct sim_totals *t,
                         unsigned long long trace_hash, struct recording_result *out);

/* Fill in the result of a run. */
void recording_set_result(struct recording *r, long increments, const struct sim_totals *t,
                          unsigned long long trace_hash);

/* Do two results agree exactly? */
bool recording_same_result(const struct recording_result *a, const struct recording_result *b);

#endif
