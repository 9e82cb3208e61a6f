/*
 * dashboard.h - the dashboard as the commands call it: what it is given
 * (the deck, the schedule, and the dash_options the command line and the
 * command made), and dashboard_run, which runs it until you quit.
 */
#ifndef EVSIM_UI_DASHBOARD_H
#define EVSIM_UI_DASHBOARD_H

#include <stdbool.h>

#include "sim.h"

struct recording;
struct run_setup;

/* What the dashboard is given: its options from the command line (rate an
 * index of rate.h's), and what the command found to drive, play or recover. */
struct dash_options {
    bool no_color;
    bool ascii;                      /* plain ASCII even where Unicode would do */
    bool paused;                     /* start paused (step with . and >) */
    bool stats;                      /* on the way out, the frame rate and CPU used */
    int rate;                        /* starting rate index */
    struct sim_driver_spec driver;   /* who starts at the wheel (cls NULL: you) */
    const struct recording *play;    /* a recording to play back, or NULL */
    const struct run_setup *play_setup;   /* the setup it plays on (recorder_setup's) */
    const char *play_file;
    /* What a save needs: the run's setup and the options it ran with. */
    const struct run_setup *setup;
    int argc;
    const char *const *argv;
    /* A drive cut short, to offer to recover: its journal, read back. */
    const char *recover_path;
    const struct recording *recover;
    const struct run_setup *recover_setup;
    long recover_k;                  /* increments it had run */
    const char *ghost;               /* --ghost FILE: a recording to race */
};

/* Run the dashboard on a deck and schedule; returns the exit status. */
int dashboard_run(const struct sim_config *deck, const struct sim_schedule *schedule,
                  double dt, const char *deck_name, const struct dash_options *o);

#endif
