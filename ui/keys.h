/*
 * keys.h - what each key does in the dashboard, and the help that says so.
 * One table serves both, so the help overlay and evsim(1) list the same keys.
 */
#ifndef EVSIM_UI_KEYS_H
#define EVSIM_UI_KEYS_H

enum action {
    ACT_NONE,
    ACT_QUIT,
    ACT_HELP,
    ACT_PAUSE,
    ACT_FASTER,
    ACT_SLOWER,
    ACT_RESTART,
    ACT_REDRAW,
    ACT_STEP,                        /* paused: one increment */
    ACT_STEP_SECOND,                 /* paused: one second */
    ACT_PEDAL,                       /* arg: notches, + accelerator, - toward the brake */
    ACT_PEDAL_BIG,                   /* arg: +1 or -1 quarter of the accelerator */
    ACT_PEDAL_SET,                   /* arg: 0-9, the accelerator in ninths */
    ACT_BRAKE,
    ACT_BRAKE_FULL,
    ACT_MANUAL,
    ACT_HAND_OVER,                   /* arg: the driver class's place in the core's table */
    ACT_CLUTCH,
    ACT_CLUTCH_AUTO,
    ACT_SAVE,
    ACT_HISTORY,
    ACT_GHOST,
    ACT_SEEK,                        /* a replay: arg seconds, + ahead, - back */
    ACT_SEEK_START,
    ACT_SEEK_END,
    ACT_GOTO,                        /* a replay: to a time typed in */
    ACT_WHOLE,                       /* a replay: the whole drive in one picture, or the trace */
    ACT_YES,
    ACT_NO,
    ACT_RESIZE
};

struct key_action {
    enum action act;
    int arg;
};

/* The action of a key as curses reads it (a character or a KEY_ code). */
struct key_action keys_decode(int ch);

/* The help: a key's label and what it does. */
struct key_help {
    char keys[24];
    char what[80];
};

#define KEYS_HELP_MAX 32

/* The help's lines into out (room for KEYS_HELP_MAX); how many.  The
 * hand-over keys are the core's table of drivers'. */
int keys_help_lines(struct key_help *out);

#endif
