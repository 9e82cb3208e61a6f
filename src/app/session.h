/*
 * session.h - one drive as the dashboard runs it: the simulation, who drives
 * it (you at the pedal, or one of the core's controllers), the pedal itself,
 * and the run's history the trace is drawn from.  No curses and no I/O: the
 * dashboard's views read a session and its keys change it, a replay plays
 * one back, the tests drive it directly.
 */
#ifndef EVSIM_SESSION_H
#define EVSIM_SESSION_H

#include <stdbool.h>
#include <stddef.h>

#include "sim.h"

/* The pedal is one axis of notches: above zero the accelerator, below it the
 * brake.  It stays where it is left, since a terminal reports no releases. */
#define PEDAL_BRAKE_NOTCHES 4        /* 25, 50, 75, 100 % brake */
#define PEDAL_MOST_NOTCHES 20     /* the most notches a continuous stage's accelerator has
                                        (a chopper's, 5 % each; sim_stage_pedal_notches) */

/* What the driver did, logged at the increment before which it took effect:
 * all a recording needs to play the drive back exactly. */
enum session_event_kind {
    EVENT_PEDAL,                     /* a: the pedal's notch */
    EVENT_CLUTCH,                    /* a: -1 automatic, 0 out, 1 in */
    EVENT_DRIVER,                    /* driver: who takes the wheel (NULL: you), a: the variant,
                                        source: a controller of the user's own's file or command */
    EVENT_COMMAND                    /* cmd: what a controller of the user's own asked, which a
                                        replay plays back instead of running it */
};

struct session_event {
    long k;                          /* increments run before it */
    enum session_event_kind kind;
    int a;
    const struct sim_driver_class *driver;
    const char *source;              /* the spec's, or the recording's own copy */
    struct sim_command cmd;
};

struct session {
    const struct sim_config *deck;   /* the vehicle as the deck gives it */
    const struct sim_schedule *schedule;
    double dt;                       /* the increment, s */
    struct sim *sim;
    struct sim_driver *driver;       /* the controller driving, NULL while you drive or a
                                        recording plays a controller of the user's own back */
    struct sim_driver_spec who;      /* who drives: cls NULL while you do */
    char who_name[300];              /* its name for showing */
    struct sim_command played;       /* that controller's command, from the recording */
    bool forgiving;                  /* a controller that fails hands the wheel back, the
                                        accelerator off (the dashboard); otherwise the drive
                                        ends (s->failed) */
    struct sim_driver_fault fault;   /* the last controller's failure, kind NONE if none */
    int states;                      /* the power stage in use (SIM_STAGE_DECK: the deck's) */
    int stage_asked;                 /* the stage a driver is asked for as it takes the wheel:
                                        SIM_STAGE_DECK (each fits its own, Table IV), or the
                                        --states of a run played back */
    bool schedule_drives;            /* nobody at the wheel: the schedule itself drives,
                                        followed backward-facing, as in a run played back that
                                        had no controller */
    int pedal;                       /* notches: > 0 accelerator, < 0 brake */
    int clutch;                      /* -1 automatic, 0 out, 1 in (by hand) */
    struct sim_command cmd;          /* the command of the last increment */
    struct sim_record last;          /* and its record */
    bool stepped;                    /* any increment run: a drive to lose */
    /* The actual speed so far, one sample per increment (and t = 0). */
    double *hist_t, *hist_kmh;
    size_t hist_n, hist_cap;
    struct sim_totals totals;
    struct sim_quality quality;      /* as of quality_t */
    double quality_t;
    bool ended;
    enum sim_status failed;          /* a step's failure, SIM_OK if none */
    long k;                          /* increments run */
    /* Every event of the drive so far, in order. */
    struct session_event *events;
    size_t n_events, events_cap;
    bool events_failed;              /* out of memory logging them: no recording */
    /* Where in events the hand-overs are (who drove which stretch, without
     * reading every pedal and command), and the controller's command logged
     * since the last of them, or -1. */
    size_t *handovers;
    size_t n_handovers, handovers_cap;
    long last_command;
    unsigned long long trace_hash;   /* of every increment's record, to check a replay */
    /* A recording played back: its events, each applied before the increment
     * it came before; the pedal is then the recording's, not yours. */
    const struct session_event *script;
    size_t script_n, script_next;
    long script_stop;                /* a recording of a drive saved before its end: the
                                        increments it holds, where it ends; 0 if none */
    bool stopped;                    /* it ended so: where the recording stops */
};

/* A new drive of deck over schedule at increments of dt, you at the pedal.
 * SIM_OK, SIM_ENOMEM or SIM_ENUMERIC. */
enum sim_status session_start(struct session *s, const struct sim_config *deck,
                              const struct sim_schedule *schedule, double dt);
void session_stop(struct session *s);

/* The same drive from the start, with the same driver (a recording: as it
 * was recorded). */
enum sim_status session_restart(struct session *s);

/* A new drive from the start, you at the wheel on the deck's own stage:
 * no controller is made again only to be put away. */
enum sim_status session_new_drive(struct session *s);

/* One increment under the current driver; ends the drive at the schedule's
 * end or an empty battery.  A failure ends it too (s->failed). */
void session_step(struct session *s);

/* Hand the wheel to a driver of the core's table, or take it (cls NULL).
 * The car carries on at its speed; a controller bringing its own power stage
 * (Table IV) fits it; taking back the wheel sets the pedal to the notch
 * nearest the controller's command. */
enum sim_status session_set_driver(struct session *s, const struct sim_driver_spec *who);

/* A run's driver from its start, as `evsim run` had it: one of the
 * core's controllers or one of the user's own on the stage the run asked
 * for (its --states, or SIM_STAGE_DECK), or (cls NULL) the schedule itself,
 * followed backward-facing.  The session must be at its start; a restart
 * keeps it.  As session_set_driver returns. */
enum sim_status session_drive_as_run(struct session *s, const struct sim_driver_spec *who,
                                     int states);

/* The driver's name for showing: "you", "operator", "micro 2", "LQR case 3",
 * "lua pi.lua", "schedule". */
const char *session_driver_name(const struct session *s);

/* Does a controller (or the schedule) drive, live or played back from a
 * recording? */
bool session_controlled(const struct session *s);

/* Who drove which stretch of the drive so far: each hand-over's time and
 * who took the wheel ("you" first), in order; how many (at most max). */
struct session_stretch {
    double from_s;
    char who[64];
};

int session_stretches(const struct session *s, struct session_stretch *out, int max);

/* Each driver's share of the drive so far, most first: how many (at most
 * max).  A drive is the driver's who drove most of it; it is yours if you
 * drove at least SESSION_YOURS of it. */
#define SESSION_YOURS 0.95

struct session_share {
    char who[64];
    double share;                    /* 0-1 of the increments run */
};

int session_shares(const struct session *s, struct session_share *out, int max);

/* The shares as text into out[0..n), most first, as many as fit in width
 * columns and how many more there were: "you 72 %, micro 3 28 %",
 * "operator 92 %, +3 more".  How many drivers there were. */
int session_shares_text(const struct session *s, char *out, size_t n, size_t width);

/* The name the history keeps a drive by: the driver who drove most of it,
 * "you" only if you drove (almost) all of it, "you (NN %)" if most but not
 * all of it. */
void session_owner(const struct session *s, char *out, size_t n);

/* The pedal: move by notches, set the accelerator to a fraction (0-1), or
 * the brake to its next notch.  While a controller drives or a recording
 * plays, or once the drive has ended, this changes nothing and returns
 * false. */
bool session_pedal_move(struct session *s, int notches);
bool session_pedal_set(struct session *s, double fraction);
bool session_brake(struct session *s, bool full);

/* The accelerator's notches on the stage in use (its steps, or its kind's). */
int session_pedal_notches(const struct session *s);

/* A digit key: on a stage of up to nine steps, step `digit` (0 off; past
 * the top, the top); on a chopper, digit tenths of its most.  False (and
 * nothing done) while a controller drives or a recording plays. */
bool session_pedal_digit(struct session *s, int digit);

/* A running hash of increment records (FNV-1a over the numbers that
 * matter), so that two runs can be told apart without keeping either. */
#define SESSION_HASH_START 14695981039346656037ULL
unsigned long long session_hash_record(unsigned long long h, const struct sim_record *r);

/* Play an event back (from a recording) as it was done. */
enum sim_status session_apply(struct session *s, const struct session_event *e);

/* Play a recording's events back from the start (the session must be at
 * its start); they stay the caller's.  NULL stops playing: a controller of
 * the user's own that the recording was playing back hands the wheel to
 * you (its own state is not in the recording). */
void session_play(struct session *s, const struct session_event *events, size_t n);

/* The hybrid clutch: toggle it by hand, or give it back to the engagement
 * speed.  False (and nothing done) for a car without a hybrid engine. */
bool session_clutch_toggle(struct session *s);
bool session_clutch_auto(struct session *s);

/* The scheduled speed at drive time t, pass after pass; 0 after the last. */
double session_schedule_kmh(const struct session *s, double t);

/* The tolerance band (docs/design.md §14) at time t, from the schedule itself:
 * 3.2 km/h outside its highest and lowest speed within 1 s. */
void session_band(const struct session *s, double t, double *lower, double *upper);

/* Bring the drive-quality figures up to now (they cost a pass over the run,
 * so the dashboard asks about once a second). */
void session_update_quality(struct session *s);

#endif
