/*
 * dash.h - the dashboard's state, shared by its loop (dashboard.c) and its
 * views (view_*.c): the drive, how fast it runs, what is overlaid, and how
 * the terminal can show it.
 */
#ifndef EVSIM_UI_DASH_H
#define EVSIM_UI_DASH_H

#include <stdarg.h>
#include <stdbool.h>

#include "dashboard.h"
#include "frame.h"
#include "history.h"
#include "journal.h"
#include "layout.h"
#include "options.h"
#include "program.h"
#include "rate.h"
#include "recording.h"
#include "session.h"
#include "setup.h"
#include "sim.h"
#include "status.h"

struct journal;
struct recording;
struct run_setup;

/* Driver classes the dashboard keeps a variant for. */
#define DASH_DRIVER_CLASSES 16

struct dash {
    struct session drive;
    unsigned long drive_no;          /* counts the drives: a restart or a recovery is another */
    const char *deck_name;
    const char *schedule_name;
    int rate;                        /* index into the rates */
    bool paused;
    enum overlay overlay;
    int help_top;                    /* the help's first line shown, when it scrolls */
    char goto_text[16];              /* the time typed to go to */
    bool help_more;                  /* the help is taller than the screen */
    bool unicode;                    /* the locale can show Braille and block cells */
    struct layout layout;
    int cols, rows;
    bool whole;                      /* a replay shows the whole drive (w) */
    struct session recorded;         /* a replay's whole drive once w asks for it (sim NULL
                                        until then) */
    bool recorded_failed;            /* it could not be played (said once) */
    struct status status;            /* the status line's message */
    double now;                      /* wall clock, s */
    const struct dash_options *opts;
    long saved_events;               /* events in the drive when it was last saved, or -1 */
    char saved_path[4096];
    /* What a save needs (the options' or, once recovered, the journal's). */
    const struct run_setup *setup;
    int argc;
    const char *const *argv;
    const struct recording *script_of;   /* a recovered drive's: its controller's script */
    struct journal *journal;         /* the drive as it goes, or NULL */
    bool lagging;                    /* the simulation could not keep up with the rate */
    bool quit_armed;                 /* too small a screen: q pressed once */
    long long history_id;            /* the finished drive in the history, BATCH_PENDING, or 0 */
    /* A ghost: another drive's speed to race, or none (ghost_n 0). */
    double *ghost_t, *ghost_kmh;
    size_t ghost_n;
    struct dash_history_table history;    /* read when the history view opens */
    /* The report's drivers run on this deck and schedule for that view, once
     * each while the dashboard is open (a recovery brings another deck). */
    struct dash_ran {
        char name[64];
        bool ok;                     /* it finished the schedule: row is its */
        struct dash_history_best row;
    } ran[DASH_HISTORY_ROWS];
    int n_ran;
    /* Your own controller (--controller lua:FILE or exec:COMMAND), cls NULL
     * if none, served by the dashboard: what it prints goes to the status
     * line. */
    struct sim_driver_spec yours;
    struct sim_driver_host host;
    struct program_service service;
    /* Each driver class's variant last handed the wheel (by its place in
     * the core's table), for its key to go on from. */
    int last_variant[DASH_DRIVER_CLASSES];
};

/* The history (dash_history.c): keep the finished drive; note its
 * recording once saved; read the history view's table as it opens, and
 * draw it; load a ghost from a recording or your best drive.  Messages go
 * to the status line. */
void dash_keep_drive(struct dash *d);
/* Is the drive saved as it is now (every event in its recording)? */
bool dash_saved_whole(const struct dash *d);
void dash_note_saved(struct dash *d);
void dash_open_history(struct dash *d);
bool dash_load_ghost(struct dash *d, const char *path);
bool dash_ghost_best(struct dash *d);
void dash_ghost_free(struct dash *d);

/* Put a message on the status line for a few seconds. */
static inline __attribute__((format(printf, 2, 3))) void dash_say(struct dash *d,
                                                                  const char *fmt, ...)
{
    va_list ap;

    va_start(ap, fmt);
    status_vsay(&d->status, d->now, fmt, ap);
    va_end(ap);
}

/* A replay (dash_replay.c): its length, s (its result's time, or the
 * schedule's passes); its whole recorded drive, played to its end once the
 * picture needs it (said once if it cannot be); the session the whole
 * drive's picture shows, or NULL while the trace is shown; and that freed. */
double dash_replay_length(const struct dash *d);
void dash_replay_ready(struct dash *d);
const struct session *dash_replay_picture(const struct dash *d);
void dash_replay_free(struct dash *d);

#endif
