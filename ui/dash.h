/*
 * dash.h - the dashboard's state, shared by its loop (dashboard.c) and its
 * views (view_*.c): the drive, how fast it runs, what is overlaid, and how
 * the terminal can show it.
 */
#ifndef EVSIM_UI_DASH_H
#define EVSIM_UI_DASH_H

#include <stdarg.h>
#include <stdbool.h>

#include "canvas.h"
#include "dashboard.h"
#include "history.h"
#include "journal.h"
#include "layout.h"
#include "options.h"
#include "plot.h"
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

enum overlay {
    OVERLAY_NONE,
    OVERLAY_HELP,
    OVERLAY_CONFIRM_QUIT,
    OVERLAY_CONFIRM_RESTART,
    OVERLAY_RECOVER,                 /* an interrupted drive's journal: recover it? */
    OVERLAY_HISTORY,                 /* your drives beside the controllers', Table IV's shape */
    OVERLAY_END,                     /* the drive is over: totals, restart or quit */
    OVERLAY_GOTO                     /* a replay: the time to go to, typed */
};

/* Driver classes the dashboard keeps a variant for. */
#define DASH_DRIVER_CLASSES 16

/* The history view: each driver's best over this deck and schedule. */
#define DASH_HISTORY_ROWS 11

struct dash_history_best {
    char driver[64];
    char kind[8];                    /* "drive" (the dashboard's), "run" (a batch run's), or
                                        "now" (run as the view opened: none kept yet) */
    int runs;
    double range_km, rms_kmh;
    int violations;
};

struct dash_history_table {
    struct dash_history_best rows[DASH_HISTORY_ROWS];
    int n;
    double base_km;                  /* the range changes are against: yours, or the operator's */
    const char *base;                /* whose it is: "yours", "the operator's" or NULL */
    char err[600];                   /* why there is none to show, or "" */
};

/* What the whole drive's picture was drawn of: the session, as far as its
 * samples went, in which rectangle, in Braille or not. */
struct dash_picture {
    const struct session *s;
    size_t hist_n;
    struct rect r;
    bool unicode;
};

struct dash {
    struct session drive;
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
    struct canvas canvas;
    struct plot plot;                /* the trace's, drawn on canvas */
    struct canvas whole_canvas;      /* the whole drive's picture */
    struct plot whole_plot;
    struct dash_picture picture;     /* what it was drawn of (s NULL: nothing yet) */
    bool whole;                      /* a replay shows the whole drive (w) */
    struct session recorded;         /* a replay's whole drive once w asks for it (sim NULL
                                        until then) */
    bool recorded_failed;            /* it could not be played (said once) */
    unsigned char *judged;           /* each sample of the drive outside its band? */
    size_t judged_n, judged_cap;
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
    /* The trace's speed axis, for the schedule it was found for. */
    const struct sim_schedule *top_for;
    double top_kmh;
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
void view_history(const struct dash *d);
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

/* The views: each draws its part of the layout on stdscr. */
void view_title(const struct dash *d);
void view_trace(struct dash *d);
/* The speed axis's top, found once for each schedule the dashboard drives. */
double dash_top_kmh(struct dash *d);
void view_gauges(const struct dash *d);
void view_annunciators(const struct dash *d);
void view_status(const struct dash *d);
void view_help(struct dash *d);
void view_confirm(const struct dash *d, const char *question);
void view_overview(struct dash *d, const char *title);
void view_recover(const struct dash *d);
void view_goto(const struct dash *d);
void view_too_small(const struct dash *d);

/* A new drive in d->drive (restarted, recovered): what the whole drive's
 * picture knew of the last one is forgotten. */
void dash_forget_drive(struct dash *d);

/* A replay (dash_replay.c): its length, s (its result's time, or the
 * schedule's passes); its whole recorded drive (the replay itself at its
 * end, else played to the end once asked; NULL if not a replay, or out of
 * memory, said once); and that freed. */
double dash_replay_length(const struct dash *d);
const struct session *dash_replay_whole(struct dash *d);
void dash_replay_free(struct dash *d);

#endif
