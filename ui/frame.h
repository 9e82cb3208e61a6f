/*
 * frame.h - what the views draw from: the drive as it is, the layout of
 * the screen, the status line's text and what is laid over the dashboard.
 * The loop fills a frame before each draw (frame_fill); the views read it
 * and draw, and change nothing of the drive's (htop's meters are handed
 * their data the same way and only draw it).
 */
#ifndef EVSIM_UI_FRAME_H
#define EVSIM_UI_FRAME_H

#include <stdbool.h>
#include <stddef.h>

#include "layout.h"
#include "session.h"
#include "sim.h"

struct dash;

/* What is laid over the dashboard, at most one thing at a time. */
enum overlay {
    OVERLAY_NONE,
    OVERLAY_HELP,
    OVERLAY_CONFIRM_QUIT,
    OVERLAY_CONFIRM_RESTART,
    OVERLAY_RECOVER,                 /* an interrupted drive's journal: recover it? */
    OVERLAY_HISTORY,                 /* your drives beside the controllers', Table IV's shape */
    OVERLAY_END,                     /* the drive is over: totals, restart or quit */
    OVERLAY_GOTO,                    /* a replay: the time to go to, typed */
    OVERLAY_FAULT                    /* a controller of yours failed: its whole message */
};

/* The history view's rows: each driver's best over this deck and schedule. */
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

/* A drive a crash or a kill cut short, as the question of its recovery
 * names it. */
struct frame_recover {
    const char *deck_name;
    const char *schedule;            /* as the dashboard names it */
    const char *path;                /* its journal */
    double stopped_s;                /* where it stopped, drive time */
};

struct dash_frame {
    /* The drive. */
    const struct session *drive;
    unsigned long drive_no;          /* a new drive (restarted, recovered), a new number */
    const char *deck_name;
    const char *schedule;            /* as the dashboard names it ("FUDS") */
    const struct sim_driver_class *yours;   /* your controller's class, or NULL */
    bool replay;                     /* a recording plays */
    double replay_s;                 /* how long it runs, s */
    /* Another drive's speed to race (ghost_n 0: none). */
    const double *ghost_t, *ghost_kmh;
    size_t ghost_n;
    /* The whole drive in one picture instead of the trace (at the end, and
     * in a replay when asked), or NULL; its title; is it the whole
     * recording with the replay's place marked on it? */
    const struct session *picture;
    const char *picture_title;
    bool picture_marks_now;
    /* The time it shows: all of it, or what it is zoomed to, s. */
    double picture_from_s, picture_span_s, picture_all_s;
    /* Its pace. */
    const char *rate;                /* the rate's label */
    bool paused, lagging;
    /* The screen. */
    const struct layout *layout;
    int cols, rows;
    bool unicode;                    /* Braille and block cells, not plain ASCII */
    bool quit_armed;                 /* too small a screen: q pressed once */
    /* The status line's message, or NULL. */
    const char *message;
    /* What is laid over it, and what that shows. */
    enum overlay overlay;
    int help_top;                    /* the help's first line shown */
    bool help_more;                  /* the help is taller than the screen */
    const char *goto_text;           /* the time typed to go to */
    const struct dash_history_table *history;
    struct frame_recover recover;    /* (overlay OVERLAY_RECOVER) */
    /* (overlay OVERLAY_FAULT) The controller's message; did it fail as it
     * took the wheel (you keep it), or as it drove (it is yours now)? */
    const char *fault_text;
    bool fault_taking;
};

/* The frame of the dashboard's state as it is now. */
void frame_fill(struct dash_frame *f, const struct dash *d);

#endif
