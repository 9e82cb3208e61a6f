/*
 * scenario.h - one run, the one way evsim runs a vehicle to the end of a
 * schedule: the vehicle, its power stage, who drives, the schedule and the
 * increment in; the totals, the drive quality and, if asked, each
 * increment's record and the whole drive out.  `evsim run`, `replay
 * --batch`, the design option's last run, `compare`'s rows, a sweep's
 * designs, the dashboard's history and its pictures of a whole recording
 * all come through here.  Nothing is printed: a failure comes back in a
 * fail record.
 */
#ifndef EVSIM_SCENARIO_H
#define EVSIM_SCENARIO_H

#include <stdbool.h>
#include <stddef.h>

#include "session.h"
#include "sim.h"

struct fail;

struct scenario {
    const char *name;                /* the deck's name, for messages */
    const struct sim_config *cfg;    /* the vehicle (valid) */
    const struct sim_schedule *schedule;
    double dt;                       /* the increment, s */
    struct sim_driver_spec driver;   /* who drives; cls NULL: the schedule itself, followed
                                        backward-facing (or, with play, the recording's drive) */
    int states;                      /* the power stage the driver works, SIM_STAGE_DECK for
                                        cfg's own */
    bool fit_stage;                  /* cfg has the deck's own stage: put the vehicle on the
                                        stage the driver works, asked for `states`
                                        (sim_driver_states), first */
    bool judge;                      /* keep the trace drive quality is judged on */
    bool hash;                       /* count the increments and hash their records */
    /* A recording played back (a dashboard drive, or a controller of the
     * user's own's run): its commands, each before the increment it came,
     * and the increments of a drive saved before its end (0: to the end).
     * Played, whenever a controller of the user's own drives, and to keep
     * the whole drive, the run goes through a session, which keeps every
     * command. */
    bool replay;
    const struct session_event *play;
    size_t n_play;
    long play_stop;
    bool keep_session;               /* hand the finished session (the whole drive, with its
                                        speeds, who drove which stretch and its events) to the
                                        result */
    /* Once the run is made, before its first increment: who drives ("" for
     * the schedule, or a recording that does not say) and whether it is a
     * controller of the user's own or a recording played back (a session);
     * then each increment's record.  Either may be NULL. */
    void (*started)(void *ctx, const char *driver, bool played);
    sim_record_fn each;
    void *ctx;
};

struct scenario_result {
    char driver[64];                 /* who drove it, as the history keeps it: "schedule",
                                        "micro 3", a drive's owner */
    struct sim_totals tot;
    struct sim_quality q;            /* when judged (a session always judges) */
    long increments;                 /* with hash, or through a session */
    double end_s;                    /* the run's time when it ended (or failed), s */
    unsigned long long trace_hash;
    /* Through a session: every command of the run (owned; a recording of
     * the run plays them back), and whether memory ran out keeping them. */
    struct session_event *events;
    size_t n_events;
    bool events_failed;
    struct session *session;         /* keep_session: the finished drive (owned) */
};

/* Run sc to its end into *out.  0; or an exit status with what went wrong
 * in *why: EXIT_BAD_INPUT for a controller of the user's own at fault (a
 * script that does not run, an answer that is not one), else 1.  Free the
 * result with scenario_result_free, whatever was returned. */
int scenario_run(const struct scenario *sc, struct scenario_result *out, struct fail *why);
void scenario_result_free(struct scenario_result *r);

/* A driver that failed: its message into *why (after prefix, "" for
 * none), and the exit status: EXIT_BAD_INPUT for a fault of its own making,
 * 1 for one that went silent (its program exited or did not answer). */
int scenario_driver_failed(const char *prefix, const struct sim_driver_fault *f,
                           struct fail *why);

#endif
