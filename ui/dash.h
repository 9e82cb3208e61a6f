/*
 * dash.h - the dashboard's state and the actions that change it.  The loop
 * (dashboard.c) reads keys, which the input (dash_input.c) turns into
 * actions, one idea a file (dash_NAME.c, in sections below); the views
 * never see this state, only the frame filled from it (frame.h).
 */
#ifndef EVSIM_UI_DASH_H
#define EVSIM_UI_DASH_H

#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>

#include "dashboard.h"
#include "frame.h"
#include "layout.h"
#include "program.h"
#include "session.h"
#include "sim.h"
#include "status.h"

struct fail;
struct journal;
struct recording;
struct run_setup;
struct scenario_result;

/* Driver classes the dashboard keeps a variant for. */
#define DASH_DRIVER_CLASSES 16

struct dash {
    /* The drive, and what it is given. */
    struct session drive;
    unsigned long drive_no;          /* counts the drives: a restart or a recovery is another */
    const char *deck_name;
    const char *schedule_name;
    const struct dash_options *opts;
    /* Its pace (dash_pace.c). */
    int rate;                        /* index of rate.h's */
    bool paused;
    bool lagging;                    /* the simulation could not keep up with the rate */
    double owed;                     /* simulated time owed to the wall clock, s */
    double now;                      /* wall clock, s */
    /* The screen. */
    bool unicode;                    /* the locale can show Braille and block cells */
    struct layout layout;
    int cols, rows;
    bool quit_armed;                 /* too small a screen: q pressed once */
    struct status status;            /* the status line's message */
    /* What is laid over the dashboard (dash_input.c). */
    enum overlay overlay;
    int help_top;                    /* the help's first line shown, when it scrolls */
    bool help_more;                  /* the help is taller than the screen */
    char goto_text[16];              /* the time typed to go to */
    /* A replay's whole drive in one picture (dash_whole.c). */
    struct dash_whole {
        bool shown;                  /* w asked for it */
        struct session *recorded;    /* the whole recording, once played (NULL until then) */
        bool failed;                 /* it could not be played (said once) */
    } whole;
    /* What of it the picture shows (dash_zoom.c): span_s 0 the whole drive. */
    struct dash_zoom {
        double from_s, span_s;
    } zoom;
    /* The drive's recording and its journal (dash_save.c, dash_journal.c). */
    long saved_events;               /* events in the drive when it was last saved, or -1 */
    char saved_path[4096];
    const struct run_setup *setup;   /* what a save needs: the options', or once recovered, */
    int argc;                        /* the journal's */
    const char *const *argv;
    const struct recording *script_of;   /* a recovered drive's: its controller's script */
    struct journal *journal;         /* the drive as it goes, or NULL */
    /* The history (dash_keep.c, dash_history.c). */
    long long history_id;            /* the finished drive in the history, BATCH_PENDING, or 0 */
    struct dash_history_table history;    /* read when the history view opens */
    /* The report's drivers run on this deck and schedule for that view, once
     * each while the dashboard is open (a recovery brings another deck). */
    struct dash_ran {
        char name[64];
        bool ok;                     /* it finished the schedule: row is its */
        struct dash_history_best row;
    } ran[DASH_HISTORY_ROWS];
    int n_ran;
    /* A ghost: another drive's speed to race, or none (n 0) (dash_ghost.c). */
    struct dash_ghost {
        double *t, *kmh;
        size_t n;
    } ghost;
    /* Who has the wheel (dash_wheel.c): your own controller (--controller
     * lua:FILE or exec:COMMAND; cls NULL if none), served by the dashboard,
     * what it prints going to the status line; and each driver class's
     * variant last handed the wheel (by its place in the core's table), for
     * its key to go on from. */
    struct sim_driver_spec yours;
    struct sim_driver_host host;
    struct program_service service;
    int last_variant[DASH_DRIVER_CLASSES];
    /* A controller of yours that failed, its whole message for the box
     * that holds the drive (dash_wheel.c); as it took the wheel, or as it
     * drove. */
    struct dash_fault {
        char text[sizeof ((struct sim_driver_fault *)0)->text];
        bool taking;
    } fault;
};

/* Put a message on the status line for a few seconds. */
static inline __attribute__((format(printf, 2, 3))) void dash_say(struct dash *d,
                                                                  const char *fmt, ...)
{
    va_list ap;

    va_start(ap, fmt);
    status_vsay(&d->status, d->now, fmt, ap);
    va_end(ap);
}

/* dash_input.c: a key, as the overlay on the screen takes it; true if the
 * dashboard is to quit. */
bool dash_input_key(struct dash *d, int ch);

/* dash_pace.c: the wall clock (s); does the drive wait (paused, over, a
 * question or the help up, the screen too small); run it for `wall`
 * seconds of wall time at its rate; notice what increments brought (a
 * controller of yours that failed, the drive's end); p; + and - (by +1 or
 * -1); and, paused, a number of increments. */
double dash_pace_clock(void);
bool dash_pace_held(const struct dash *d);
void dash_pace_advance(struct dash *d, double wall);
void dash_pace_notice(struct dash *d);
void dash_pace_pause(struct dash *d);
void dash_pace_change(struct dash *d, int by);
void dash_pace_step(struct dash *d, int increments);

/* dash_controls.c: the pedal a number of notches (Up, Down), a quarter of
 * the accelerator (PgUp, PgDn: way +1 or -1), to a digit's step; the brake
 * (space, B); the hybrid clutch by hand (e) and automatic again (E). */
void dash_controls_pedal(struct dash *d, int notches);
void dash_controls_quarter(struct dash *d, int way);
void dash_controls_digit(struct dash *d, int digit);
void dash_controls_brake(struct dash *d, bool full);
void dash_controls_clutch(struct dash *d);
void dash_controls_clutch_auto(struct dash *d);

/* dash_wheel.c: the wheel as the options give it (your controller served,
 * each class's key at its first variant or the one asked for); taken back
 * (m); handed to the driver class at index in the core's table (its key);
 * and a controller of yours that failed (as it took the wheel, or as it
 * drove and handed it back), its message in a box that holds the drive. */
void dash_wheel_begin(struct dash *d, const struct dash_options *o);
void dash_wheel_take(struct dash *d);
void dash_wheel_key(struct dash *d, size_t index);
void dash_wheel_fault(struct dash *d, bool taking);

/* dash_save.c: the drive saved as a recording (s), true if it was; is it
 * saved as it is now (every event in its recording); would quitting or
 * starting again lose it? */
bool dash_save_drive(struct dash *d);
bool dash_save_current(const struct dash *d);
bool dash_save_unsaved(const struct dash *d);

/* dash_journal.c: the drive's journal, which a crash leaves to recover:
 * begun (not for a replay); brought up to now (the loop, each turn);
 * begun again for a new drive; the old one put away for a drive of its
 * own (a recovery); closed, removed if it has served. */
void dash_journal_begin(struct dash *d);
void dash_journal_note(struct dash *d);
void dash_journal_restart(struct dash *d);
void dash_journal_anew(struct dash *d);
void dash_journal_close(struct dash *d, bool served);

/* dash_restart.c: the drive again from the start (r): a replay as
 * recorded, a drive anew with you at the wheel. */
void dash_restart(struct dash *d);

/* dash_seek.c: a replay to t seconds; by seconds from where it is; to the
 * time typed in (Enter). */
void dash_seek_to(struct dash *d, double t);
void dash_seek_by(struct dash *d, double seconds);
void dash_seek_typed(struct dash *d);

/* dash_recover.c: the drive a crash cut short, recovered (r at the
 * question) or discarded (d). */
void dash_recover(struct dash *d);
void dash_recover_discard(struct dash *d);

/* dash_keep.c: the finished drive kept in the history, with its recording
 * (an absolute path) if it has one that is whole, else ""; the recording
 * saved since noted in its row. */
void dash_keep_drive(struct dash *d, const char *recording);
void dash_keep_note_saved(struct dash *d);

/* dash_history.c: the history view's table, read as it opens (h), with the
 * report's drivers it has no run of run now; the deck's hash, which the
 * history knows it by; those runs forgotten (another deck). */
void dash_history_open(struct dash *d);
void dash_history_deck_hash(const struct dash *d, char out[17]);
void dash_history_forget(struct dash *d);

/* dash_ghost.c: race the recording at path; g (your best saved drive over
 * this deck and schedule, or no ghost if one races); and none. */
bool dash_ghost_load(struct dash *d, const char *path);
void dash_ghost_toggle(struct dash *d);
void dash_ghost_free(struct dash *d);

/* dash_play.c: a recording played through to its end on its setup
 * (recorder_setup's) by the app layer's run, the finished drive kept in res
 * (res->session); scenario_run's status, why in *why.  The caller frees res. */
int dash_play_recording(const struct run_setup *setup, const struct recording *rec,
                        struct scenario_result *res, struct fail *why);

/* dash_whole.c: a replay's length, s (its result's time, or the
 * schedule's passes); the time the whole drive's picture spans (the
 * cycle's passes, or as far as the drive went if further), s; w (the whole drive's picture, or the trace); the
 * whole recording played once the picture needs it (said once if it cannot
 * be); a replay at its end held against its recording's result (said either
 * way); the session the whole drive's picture shows, or NULL while the
 * trace is shown; and that freed. */
double dash_whole_length(const struct dash *d);
double dash_whole_span(const struct dash *d);
void dash_whole_toggle(struct dash *d);
void dash_whole_ready(struct dash *d);
void dash_whole_verify(struct dash *d);
const struct session *dash_whole_picture(const struct dash *d);
void dash_whole_free(struct dash *d);

/* dash_zoom.c: the whole drive's picture, up: + (way 1) halves the time
 * it shows, - (way -1) doubles it; Left and Right (way -1, 1) move it a
 * quarter of itself; Home shows the whole drive.  The window it shows, s. */
void dash_zoom_by(struct dash *d, int way);
void dash_zoom_pan(struct dash *d, int way);
void dash_zoom_all(struct dash *d);
void dash_zoom_window(const struct dash *d, double *from_s, double *span_s);

#endif
