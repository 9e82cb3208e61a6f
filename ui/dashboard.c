/*
 * dashboard.c - the dashboard's loop: read every key that is waiting, run
 * the simulation for the wall time that has passed at the chosen rate, draw
 * a frame, and wait for the next frame or a key, whichever comes first.  A
 * key is drawn at once; the simulation never holds a frame up (at the
 * fastest rate it gets a fixed share of each frame).
 */
#include <errno.h>
#include <langinfo.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include <curses.h>

#include "cli.h"
#include "dashboard.h"
#include "dash.h"
#include "fail.h"
#include "frame.h"
#include "history.h"
#include "journal.h"
#include "keys.h"
#include "program.h"
#include "rate.h"
#include "recorder.h"
#include "recording.h"
#include "session.h"
#include "setup.h"
#include "sim.h"
#include "status.h"
#include "terminal.h"
#include "theme.h"
#include "views.h"

#define FRAME_S 0.04                 /* 25 frames a second */
#define MAX_CATCHUP_S 0.25           /* wall time a frame can owe: a stopped process does not race */
#define FAST_SHARE_S 0.03            /* simulation per frame at the fastest rate, */
#define FAST_SIM_S 40.0              /* and no more than this much simulated time (1000x): the
                                        trace is still seen to go by */
#define QUALITY_EVERY_S 1.0          /* drive quality brought up to date this often */
#define HELD_WAIT_MS 250             /* waiting for a key while held: still see signals */

static double wall_now(void)
{
    struct timespec ts;

    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* Does the drive wait: paused, over, or a question or help on the screen. */
static bool held(const struct dash *d)
{
    return d->paused || d->drive.ended || d->overlay != OVERLAY_NONE || d->layout.too_small;
}

/* A controller of yours failed: the wheel came back to you; say why. */
static void say_fault(struct dash *d)
{
    struct session *s = &d->drive;

    if (s->fault.kind == SIM_FAULT_NONE)
        return;
    dash_say(d, "you have the wheel: %s", s->fault.text);
    status_hold(&d->status, d->now, 3.0 * STATUS_SHOW_S);
    s->fault.kind = SIM_FAULT_NONE;
}

static void after_steps(struct dash *d)
{
    say_fault(d);
    if (d->drive.ended && d->overlay == OVERLAY_NONE) {
        d->overlay = OVERLAY_END;
        dash_keep_drive(d);
    }
}

/* Run the simulation for `wall` seconds of wall time at the rate. */
static void advance(struct dash *d, double wall, double *owed)
{
    struct session *s = &d->drive;
    double rate = rate_factor(d->rate);

    if (isinf(rate)) {
        double until = wall_now() + FAST_SHARE_S, sim_until = sim_time(s->sim) + FAST_SIM_S;

        do {
            for (int i = 0; i < 16 && !s->ended; i++)
                session_step(s);
        } while (!s->ended && wall_now() < until && sim_time(s->sim) < sim_until);
        *owed = 0.0;
    } else {
        /* The simulation gets its share of the frame at any rate; what it
         * cannot do in it is dropped, and the title says it lags. */
        double until = wall_now() + FAST_SHARE_S;
        int n = 0;

        *owed += fmin(wall, MAX_CATCHUP_S) * rate;
        d->lagging = false;
        while (*owed >= s->dt - 1e-9 && !s->ended) {
            session_step(s);
            *owed -= s->dt;
            if (++n % 16 == 0 && wall_now() >= until) {
                d->lagging = *owed >= s->dt;
                *owed = 0.0;
                break;
            }
        }
    }
    after_steps(d);
}

static void hand_over(struct dash *d, const struct sim_driver_spec *who)
{
    struct session *s = &d->drive;
    enum sim_status st = session_set_driver(s, who);
    const struct sim_driver_class *c = who->cls;

    if (st == SIM_EDRIVER) {
        dash_say(d, "cannot hand over: %s", s->fault.text);
        status_hold(&d->status, d->now, 3.0 * STATUS_SHOW_S);
        s->fault.kind = SIM_FAULT_NONE;
        return;
    }
    if (st != SIM_OK) {
        dash_say(d, "cannot hand over: %s",
                 st == SIM_ENOMEM ? "out of memory"
                 : st == SIM_ENUMERIC ? sim_cause(s->sim) : "no such driver");
        return;
    }
    if (c == NULL)
        dash_say(d, "you have the wheel: the pedal is where the controller left it");
    else if (c->arg != NULL)
        dash_say(d, "%s drives, sampling at %g Hz (m takes the wheel back)",
                 session_driver_name(s), sim_driver_sample_hz(s->driver));
    else if (c->shown[1] != 0)
        dash_say(d, "%s drives, on %d states (%c for the next %s)", session_driver_name(s),
                 s->states, c->key, c->variant_word);
    else
        dash_say(d, "%s drives (m takes the wheel back)", c->title);
}

/* A driver's key: its last variant if another drives, the next shown one
 * if it drives already. */
static void hand_over_key(struct dash *d, size_t index)
{
    const struct sim_driver_class *c = sim_driver_class_at(index);
    struct sim_driver_spec who = { .cls = c, .variant = c->shown[0] };
    int k = 0;

    /* Your own controller's key is one for every such class. */
    if (c->arg != NULL) {
        if (d->yours.cls == NULL)
            dash_say(d, "no controller of yours: start evsim with --controller lua:FILE or "
                        "exec:COMMAND");
        else
            hand_over(d, &d->yours);
        return;
    }
    while (k < SIM_DRIVER_SHOWN_MAX && c->shown[k] != 0 && c->shown[k] != d->last_variant[index])
        k++;
    if (k < SIM_DRIVER_SHOWN_MAX && c->shown[k] != 0)
        who.variant = d->drive.who.cls != c ? c->shown[k]
                      : k + 1 < SIM_DRIVER_SHOWN_MAX && c->shown[k + 1] != 0 ? c->shown[k + 1]
                                                                             : c->shown[0];
    hand_over(d, &who);
    if (d->drive.who.cls == c)
        d->last_variant[index] = who.variant;
}

/* The journal cannot be written: the drive goes on without it, and says so. */
static void journal_failed(struct dash *d, const char *why)
{
    dash_say(d, "the journal stopped (%s): a crash would lose this drive; s saves it", why);
    journal_close(d->journal, true);
    d->journal = NULL;
}

static void restart(struct dash *d, double *owed)
{
    char saved[sizeof d->saved_path + 16] = "";
    const char *why;

    /* The drive just saved is named before the new one's message. */
    if (d->saved_path[0] != '\0' && dash_saved_whole(d))
        snprintf(saved, sizeof saved, "saved to %s; ", d->saved_path);
    /* A replay plays again as recorded; a drive starts anew, yours. */
    if ((d->opts->play != NULL ? session_restart(&d->drive) : session_new_drive(&d->drive))
        != SIM_OK) {
        dash_say(d, "cannot restart: out of memory");
        return;
    }
    d->drive_no++;
    if (d->journal != NULL && journal_restart(d->journal, &why) != 0)
        journal_failed(d, why);
    *owed = 0.0;
    d->overlay = OVERLAY_NONE;
    if (d->opts->play != NULL) {
        dash_say(d, "from the start");
        return;
    }
    /* A new drive: its own recording and its own row in the history, not
     * the last one's. */
    d->saved_path[0] = '\0';
    d->saved_events = -1;
    d->history_id = 0;
    /* At the wall clock's pace, running. */
    d->rate = RATE_ONE;
    d->paused = false;
    dash_say(d, "%sa new drive: you drive, at %s (? lists who can take the wheel)", saved,
             rate_label(d->rate, d->unicode));
}

static void step_paused(struct dash *d, int increments)
{
    if (!d->paused) {
        dash_say(d, "pause first (p), then . steps an increment and > a second");
        return;
    }
    for (int i = 0; i < increments && !d->drive.ended; i++)
        session_step(&d->drive);
    session_update_quality(&d->drive);
    after_steps(d);
}

static void pedal_key(struct dash *d, const struct key_action *a)
{
    struct session *s = &d->drive;
    int quarter = (session_pedal_notches(s) + 3) / 4;
    bool done = false;

    switch (a->act) {
    case ACT_PEDAL:
        done = session_pedal_move(s, a->arg);
        break;
    case ACT_PEDAL_BIG: {
        /* A quarter of the accelerator (rounded up to whole steps), off the
         * brake first; never onto it. */
        int from = s->pedal, to;

        if (a->arg > 0)
            to = from < 0 ? 0 : from + quarter;
        else
            to = from > quarter ? from - quarter : from > 0 ? 0 : from;
        done = session_pedal_move(s, to - from);
        break;
    }
    case ACT_PEDAL_SET:
        done = session_pedal_digit(s, a->arg);
        break;
    case ACT_BRAKE:
    case ACT_BRAKE_FULL:
        done = session_brake(s, a->act == ACT_BRAKE_FULL);
        break;
    default:
        return;
    }
    if (!done)
        dash_say(d, "%s has the wheel: m takes it back", session_driver_name(s));
}

/* Would quitting or starting again lose a drive? */
static bool unsaved(const struct dash *d)
{
    return d->opts->play == NULL && d->drive.stepped && !dash_saved_whole(d);
}

/* s: the drive as a recording, in the current directory unless saved
 * before; written whole or not at all. */
static bool save_drive(struct dash *d)
{
    struct recording rec;
    struct fail fail;
    const char *why;

    if (d->opts->play != NULL) {
        dash_say(d, "this is a recording already: %s", d->opts->play_file);
        return false;
    }
    if (d->setup == NULL) {
        dash_say(d, "this drive cannot be saved");
        return false;
    }
    if (d->saved_path[0] == '\0') {
        time_t now = time(NULL);
        struct tm tm;

        localtime_r(&now, &tm);
        strftime(d->saved_path, sizeof d->saved_path, "evsim-drive-%Y%m%d-%H%M%S.evrec", &tm);
    }
    fail_clear(&fail);
    if (recorder_begin(&rec, RECORDING_DRIVE, d->setup, d->argc, d->argv, &fail) != 0
        || recorder_take_script(&rec, d->script_of, &fail) != 0
        || recorder_take_session(&rec, &d->drive, &fail) != 0) {
        recording_free(&rec);
        dash_say(d, "cannot save: out of memory");
        return false;
    }
    if (recorder_save(&rec, d->saved_path, &why) != 0) {
        dash_say(d, "cannot save %s: %s", d->saved_path, why);
        recording_free(&rec);
        return false;
    }
    recording_free(&rec);
    d->saved_events = (long)d->drive.n_events + (d->drive.ended ? 1 : 0);
    dash_say(d, "saved to %s (evsim replay plays it back)", d->saved_path);
    dash_note_saved(d);
    return true;
}

/* A replay: to t seconds (from the start if that is behind), at once.
 * Back from its end it waits there, paused, to be looked at (at the
 * fastest rate it would be at the end again at once). */
static void seek(struct dash *d, double t, double *owed)
{
    struct session *s = &d->drive;
    bool was_over = s->ended;

    if (t < sim_time(s->sim) - 1e-9) {
        if (session_restart(s) != SIM_OK) {
            dash_say(d, "cannot seek: out of memory");
            return;
        }
    }
    while (!s->ended && sim_time(s->sim) < t - 1e-9)
        session_step(s);
    session_update_quality(s);
    *owed = 0.0;
    d->overlay = OVERLAY_NONE;
    after_steps(d);
    if (was_over && !s->ended) {
        d->paused = true;
        dash_say(d, "at %.1f s, paused: p plays on", sim_time(s->sim));
        return;
    }
    dash_say(d, "at %.1f s", sim_time(s->sim));
}

/* Begin this drive's journal (not for replays: they are recordings already). */
static void journal_begin(struct dash *d)
{
    struct recording rec;
    struct fail fail;
    const char *why = "out of memory";   /* the recorder's failures; the journal says its own */

    if (d->journal == NULL || d->opts->play != NULL || d->setup == NULL)
        return;
    fail_clear(&fail);
    if (recorder_begin(&rec, RECORDING_DRIVE, d->setup, d->argc, d->argv, &fail) != 0
        || recorder_take_script(&rec, d->script_of, &fail) != 0
        || journal_open(d->journal, &rec, &why) != 0) {
        dash_say(d, "no journal for this drive (a crash would lose it): %s", why);
        d->journal = NULL;
    }
    recording_free(&rec);
}

static void discard_orphan(struct dash *d)
{
    if (unlink(d->opts->recover_path) == 0)
        dash_say(d, "the cut-short drive is discarded");
    else
        dash_say(d, "cannot discard %s: %s", d->opts->recover_path, strerror(errno));
}

/* r at the question: the journal's drive, replayed to where it stopped,
 * paused there for you to drive on. */
static void recover(struct dash *d, double *owed)
{
    const struct dash_options *o = d->opts;
    const struct run_setup *rs = o->recover_setup;
    struct session *s = &d->drive;

    session_stop(s);
    d->drive_no++;
    d->n_ran = 0;   /* its deck and schedule may be others */
    if (session_start(s, &rs->deck.cfg, rs->schedule, rs->dt) != SIM_OK) {
        dash_say(d, "cannot recover the drive: its vehicle does not build");
        return;
    }
    /* As the drive it takes over: a controller that fails hands back. */
    s->forgiving = true;
    session_play(s, o->recover->events, o->recover->n_events);
    while (!s->ended && s->k < o->recover_k)
        session_step(s);
    session_play(s, NULL, 0);
    session_update_quality(s);
    d->setup = rs;
    d->script_of = o->recover;
    d->argc = o->recover->argc;
    d->argv = (const char *const *)o->recover->argv;
    d->deck_name = rs->deck.name;
    d->schedule_name = sim_schedule_name(rs->schedule);
    d->paused = true;
    *owed = 0.0;
    /* The drive goes on in this process's journal; the old one has served. */
    if (d->journal != NULL) {
        journal_close(d->journal, true);
        journal_begin(d);
    }
    unlink(o->recover_path);
    after_steps(d);
    dash_say(d, "recovered at %.1f s, paused: p drives on", sim_time(s->sim));
}

/* A key in the dashboard itself (no overlay). */
static void drive_key(struct dash *d, const struct key_action *a, bool *quit, double *owed)
{
    struct session *s = &d->drive;

    if (d->opts->play != NULL && a->act == ACT_PEDAL_BIG) {
        seek(d, fmax(0.0, sim_time(s->sim) - 60.0 * a->arg), owed);
        return;
    }
    if (d->opts->play != NULL) {
        switch (a->act) {
        case ACT_PEDAL: case ACT_PEDAL_SET: case ACT_BRAKE: case ACT_BRAKE_FULL:
        case ACT_MANUAL: case ACT_HAND_OVER: case ACT_CLUTCH:
        case ACT_CLUTCH_AUTO:
            dash_say(d, "a replay: the recording drives; Left/Right, PgUp/PgDn, Home/End and t "
                        "seek");
            return;
        default:
            break;
        }
    }
    switch (a->act) {
    case ACT_QUIT:
        if (unsaved(d))
            d->overlay = OVERLAY_CONFIRM_QUIT;
        else
            *quit = true;
        break;
    case ACT_SAVE:
        save_drive(d);
        break;
    case ACT_HISTORY:
        dash_open_history(d);
        break;
    case ACT_GHOST:
        if (d->ghost_n > 0) {
            dash_ghost_free(d);
            dash_say(d, "no ghost");
        } else {
            dash_ghost_best(d);
        }
        break;
    case ACT_SEEK:
    case ACT_SEEK_START:
    case ACT_SEEK_END:
    case ACT_GOTO:
    case ACT_WHOLE:
        if (d->opts->play == NULL)
            dash_say(d, "%s is for replays (evsim replay FILE)",
                     a->act == ACT_WHOLE ? "the whole drive's picture, while it runs," : "seeking");
        else if (a->act == ACT_WHOLE)
            d->whole = !d->whole;
        else if (a->act == ACT_GOTO) {
            d->goto_text[0] = '\0';
            d->overlay = OVERLAY_GOTO;
        } else
            seek(d, a->act == ACT_SEEK_START ? 0.0
                    : a->act == ACT_SEEK_END  ? dash_replay_length(d)
                                              : fmax(0.0, sim_time(s->sim) + a->arg),
                 owed);
        break;
    case ACT_HELP:
        d->overlay = OVERLAY_HELP;
        d->help_top = 0;
        break;
    case ACT_PAUSE:
        d->paused = !d->paused;
        dash_say(d, d->paused ? "paused: p resumes, . steps an increment, > a second" : "running");
        break;
    case ACT_FASTER:
    case ACT_SLOWER:
        d->rate += a->act == ACT_FASTER ? 1 : -1;
        d->rate = d->rate < 0 ? 0 : d->rate > RATE_MAX ? RATE_MAX : d->rate;
        dash_say(d, "rate %s", rate_label(d->rate, d->unicode));
        break;
    case ACT_RESTART:
        if (unsaved(d))
            d->overlay = OVERLAY_CONFIRM_RESTART;
        else
            restart(d, owed);
        break;
    case ACT_STEP:
        step_paused(d, 1);
        break;
    case ACT_STEP_SECOND:
        step_paused(d, (int)lround(1.0 / s->dt));
        break;
    case ACT_PEDAL:
    case ACT_PEDAL_BIG:
    case ACT_PEDAL_SET:
    case ACT_BRAKE:
    case ACT_BRAKE_FULL:
        pedal_key(d, a);
        break;
    case ACT_MANUAL:
        if (session_controlled(s))
            hand_over(d, &(struct sim_driver_spec){ .cls = NULL });
        else
            dash_say(d, "you have the wheel already");
        break;
    case ACT_HAND_OVER:
        /* The classes the dashboard keeps a variant for. */
        if ((size_t)a->arg < DASH_DRIVER_CLASSES)
            hand_over_key(d, (size_t)a->arg);
        break;
    case ACT_CLUTCH:
        if (!session_clutch_toggle(s))
            dash_say(d, "this car has no hybrid engine");
        else
            dash_say(d, "clutch %s by hand (E gives it back to the engagement speed)",
                     s->clutch ? "in" : "out");
        break;
    case ACT_CLUTCH_AUTO:
        if (!session_clutch_auto(s))
            dash_say(d, "this car has no hybrid engine");
        else
            dash_say(d, "the clutch engages at %.0f km/h again", s->deck->hybrid.engage_kmh);
        break;
    default:
        break;
    }
}

/* A box or a question closes: back to the drive, or to its end. */
static void close_overlay(struct dash *d)
{
    d->overlay = d->drive.ended ? OVERLAY_END : OVERLAY_NONE;
}

static void handle_key(struct dash *d, int ch, bool *quit, double *owed)
{
    struct key_action a = keys_decode(ch);

    if (a.act == ACT_RESIZE)
        return;
    if (a.act == ACT_REDRAW) {
        clearok(curscr, TRUE);
        return;
    }
    /* Any key at all closes the help or the history (but the help's
     * scrolling keys, where it is taller than the screen), or answers the
     * question of recovery. */
    if (d->overlay == OVERLAY_HELP && !d->layout.too_small && d->help_more
        && (ch == KEY_DOWN || ch == KEY_UP || ch == KEY_NPAGE || ch == KEY_PPAGE || ch == 'j'
            || ch == 'k')) {
        int step = ch == KEY_NPAGE || ch == KEY_PPAGE ? 8 : 1;

        d->help_top += ch == KEY_DOWN || ch == KEY_NPAGE || ch == 'j' ? step : -step;
        d->help_top = d->help_top < 0 ? 0 : d->help_top;
        return;
    }
    if ((d->overlay == OVERLAY_HELP || d->overlay == OVERLAY_HISTORY) && !d->layout.too_small) {
        close_overlay(d);
        return;
    }
    if (d->overlay == OVERLAY_RECOVER && !d->layout.too_small) {
        d->overlay = OVERLAY_NONE;
        if (a.act == ACT_RESTART)
            recover(d, owed);
        else if (ch == 'd' || ch == 'D')
            discard_orphan(d);
        else
            dash_say(d, "the cut-short drive is kept: evsim offers it again next time");
        return;
    }
    /* A time typed to go to: digits and a point, Backspace, Enter goes;
     * any other key goes back. */
    if (d->overlay == OVERLAY_GOTO && !d->layout.too_small) {
        size_t n = strlen(d->goto_text);
        double t;

        if (((ch >= '0' && ch <= '9') || ch == '.') && n + 1 < sizeof d->goto_text) {
            d->goto_text[n] = (char)ch;
            d->goto_text[n + 1] = '\0';
        } else if ((ch == KEY_BACKSPACE || ch == 127 || ch == 8) && n > 0) {
            d->goto_text[n - 1] = '\0';
        } else if (ch == '\r' || ch == '\n' || ch == KEY_ENTER) {
            close_overlay(d);
            if (cli_number(d->goto_text, &t) && t >= 0.0)
                seek(d, t, owed);
            else
                dash_say(d, "go to: '%s' is not a time in seconds", d->goto_text);
        } else {
            close_overlay(d);
        }
        return;
    }
    /* A question: its answers, and any other key goes back. */
    if ((d->overlay == OVERLAY_CONFIRM_QUIT || d->overlay == OVERLAY_CONFIRM_RESTART)
        && !d->layout.too_small) {
        bool yes = a.act == ACT_YES || (a.act == ACT_SAVE && save_drive(d));

        if (d->overlay == OVERLAY_CONFIRM_QUIT)
            *quit = yes;
        close_overlay(d);
        if (yes && !*quit)
            restart(d, owed);
        return;
    }
    if (a.act == ACT_NONE)
        return;
    /* Too small to ask properly: q, and q again if a drive would be lost. */
    if (d->layout.too_small) {
        if (a.act == ACT_QUIT && (!unsaved(d) || d->quit_armed))
            *quit = true;
        else
            d->quit_armed = a.act == ACT_QUIT;
        return;
    }
    switch (d->overlay) {
    case OVERLAY_HELP:
    case OVERLAY_HISTORY:
        return;
    case OVERLAY_CONFIRM_QUIT:
    case OVERLAY_CONFIRM_RESTART:
    case OVERLAY_RECOVER:
    case OVERLAY_GOTO:
        return;
    case OVERLAY_END:
        if (a.act == ACT_RESTART && unsaved(d))
            d->overlay = OVERLAY_CONFIRM_RESTART;
        else if (a.act == ACT_RESTART)
            restart(d, owed);
        else if (a.act == ACT_QUIT && unsaved(d))
            d->overlay = OVERLAY_CONFIRM_QUIT;
        else if (a.act == ACT_QUIT)
            *quit = true;
        else if (a.act == ACT_SAVE)
            save_drive(d);
        else if (a.act == ACT_SEEK || a.act == ACT_SEEK_START || a.act == ACT_SEEK_END
                 || a.act == ACT_GOTO || a.act == ACT_PEDAL_BIG || a.act == ACT_HISTORY
                 || a.act == ACT_HELP || a.act == ACT_PAUSE || a.act == ACT_WHOLE)
            drive_key(d, &a, quit, owed);
        return;
    case OVERLAY_NONE:
        drive_key(d, &a, quit, owed);
        return;
    }
}

/* The help scrolls within what does not fit of it. */
static void fit_help(struct dash *d)
{
    int over = view_help_overflow(d->rows);

    d->help_more = over > 0;
    if (!d->help_more)
        d->help_top = 0;
    else if (d->help_top > over)
        d->help_top = over;
}

/* The layout for the screen as it is now; a q pressed on a small screen is
 * not owed to a later one. */
static void fit_screen(struct dash *d)
{
    int rows, cols;

    getmaxyx(stdscr, rows, cols);
    if (rows != d->rows || cols != d->cols) {
        d->rows = rows;
        d->cols = cols;
        layout_compute(cols, rows, &d->layout);
    }
    if (d->layout.too_small)
        return;
    d->quit_armed = false;
    if (d->overlay == OVERLAY_HELP)
        fit_help(d);
}

/* A frame: the state made ready for it (the screen measured, a replay's
 * whole recording played if the picture needs it), then drawn from it. */
static void draw(struct dash *d, struct views *v)
{
    struct dash_frame f;

    fit_screen(d);
    dash_replay_ready(d);
    frame_fill(&f, d);
    views_draw(&f, v);
}

/* How long to wait for a key: until the next frame while the car runs or a
 * message is up, else until something happens. */
static int wait_ms(const struct dash *d, double next_frame)
{
    double until = next_frame;

    if (held(d)) {
        if (status_showing(&d->status, d->now) == NULL)
            return HELD_WAIT_MS;
        until = fmin(d->status.until, d->now + HELD_WAIT_MS / 1000.0);
    }
    return (int)fmax(0.0, ceil((until - wall_now()) * 1000.0));
}

static bool locale_is_utf8(void)
{
    const char *cs = nl_langinfo(CODESET);

    return cs != NULL && (strcmp(cs, "UTF-8") == 0 || strcmp(cs, "utf8") == 0);
}

/* What --stats reports on the way out: the budget's figures. */
struct loop_stats {
    double start;
    long frames;
    double key_to_screen_max;        /* from reading a key to the frame showing it, s */
    double ended_after;              /* wall time to the drive's end, or 0 */
};

static int loop(struct dash *d, struct views *v, struct loop_stats *st)
{
    double last = wall_now(), next_frame = last, owed = 0.0, quality_at = last;
    bool quit = false;
    struct pollfd in = { STDIN_FILENO, POLLIN, 0 };
    const char *why;

    st->start = last;
    while (!quit && term_stop_signal() == 0) {
        int ch;
        bool keyed = false;
        double woke = wall_now();

        d->now = woke;
        while (!quit && (ch = getch()) != ERR) {
            handle_key(d, ch, &quit, &owed);
            keyed = true;
        }
        if (quit)
            break;
        d->now = wall_now();
        if (!held(d))
            advance(d, d->now - last, &owed);
        last = d->now;
        if (d->drive.ended && st->ended_after == 0.0)
            st->ended_after = d->now - st->start;
        if (d->journal != NULL && journal_note(d->journal, &d->drive, d->now, held(d), &why) != 0)
            journal_failed(d, why);
        if (d->now - quality_at >= QUALITY_EVERY_S && !d->drive.ended) {
            session_update_quality(&d->drive);
            quality_at = d->now;
        }
        if (keyed || d->now >= next_frame || held(d)) {
            draw(d, v);
            st->frames++;
            next_frame = d->now + FRAME_S;
            if (keyed)
                st->key_to_screen_max = fmax(st->key_to_screen_max, wall_now() - woke);
        }
        if (poll(&in, 1, wait_ms(d, next_frame)) < 0 && errno != EINTR)
            break;
        /* The terminal has gone: as good as a hang-up. */
        if ((in.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0)
            return SIGHUP;
    }
    return term_stop_signal();
}

static void print_stats(const struct loop_stats *st)
{
    struct rusage ru;
    double wall = wall_now() - st->start, cpu;

    getrusage(RUSAGE_SELF, &ru);
    cpu = (double)ru.ru_utime.tv_sec + (double)ru.ru_utime.tv_usec * 1e-6
          + (double)ru.ru_stime.tv_sec + (double)ru.ru_stime.tv_usec * 1e-6;
    fprintf(stderr, "evsim: dashboard: %.1f s, %ld frames (%.1f a second), CPU %.2f s (%.2f %% of a core), "
                    "key to screen at most %.1f ms",
            wall, st->frames, wall > 0.0 ? (double)st->frames / wall : 0.0, cpu,
            wall > 0.0 ? 100.0 * cpu / wall : 0.0, st->key_to_screen_max * 1e3);
    if (st->ended_after > 0.0)
        fprintf(stderr, ", the drive ended after %.2f s", st->ended_after);
    fputc('\n', stderr);
}

/* What your controller prints goes to the status line. */
static void say_yours(void *ctx, const char *line)
{
    struct dash *d = ctx;

    dash_say(d, "%s: %s", d->service.name, line);
}

/* Your controller, served by the dashboard. */
static void take_yours(struct dash *d, const struct dash_options *o)
{
    if (o->driver.cls == NULL || o->driver.cls->arg == NULL)
        return;
    d->yours = o->driver;
    if (o->setup != NULL)
        d->service = o->setup->service;
    if (!(d->service.timeout_s > 0.0))
        d->service.timeout_s = PROGRAM_TIMEOUT_S;
    d->service.name = o->driver.source;
    d->service.say = say_yours;
    d->service.say_ctx = d;
    program_host(&d->host, &d->service);
    d->yours.host = &d->host;
}

int dashboard_run(const struct sim_config *deck, const struct sim_schedule *schedule,
                  double dt, const char *deck_name, const struct dash_options *o)
{
    struct dash d;
    struct views views;
    enum sim_status st;
    struct loop_stats stats = { 0.0, 0, 0.0, 0.0 };
    struct journal journal;
    const char *cannot;
    int sig;

    if (!term_is_tty()) {
        fprintf(stderr, "evsim: the dashboard needs a terminal; for a batch run use 'evsim run' "
                        "(evsim --help lists the commands)\n");
        return 2;
    }
    if ((cannot = term_cannot_draw()) != NULL) {
        fprintf(stderr, "evsim: the dashboard cannot draw here: %s; run it in a terminal that "
                        "can (TERM=xterm-256color, say), or use 'evsim run'\n",
                cannot);
        return 2;
    }
    memset(&d, 0, sizeof d);
    memset(&views, 0, sizeof views);
    st = session_start(&d.drive, deck, schedule, dt);
    /* A controller of yours fails into your hands, not out of the drive. */
    d.drive.forgiving = true;
    take_yours(&d, o);
    if (st == SIM_OK && o->driver.cls != NULL)
        st = session_set_driver(&d.drive, d.yours.cls != NULL ? &d.yours : &o->driver);
    if (st == SIM_EDRIVER)
        st = SIM_OK;   /* said on the status line once the screen is up */
    if (st != SIM_OK) {
        fprintf(stderr, "evsim: %s: cannot start the drive (%s)\n", deck_name,
                st == SIM_ENOMEM ? "out of memory" : "a model failed");
        session_stop(&d.drive);
        return 1;
    }
    d.opts = o;
    d.saved_events = -1;
    /* Each class's key goes on from its first variant, or from the one the
     * command line gave. */
    for (size_t i = 0; i < DASH_DRIVER_CLASSES && sim_driver_class_at(i) != NULL; i++) {
        const struct sim_driver_class *c = sim_driver_class_at(i);

        d.last_variant[i] = c == o->driver.cls ? o->driver.variant : c->shown[0];
    }
    d.setup = o->setup;
    d.argc = o->argc;
    d.argv = o->argv;
    d.journal = &journal;
    if (o->play != NULL)
        recorder_play(&d.drive, o->play);
    d.deck_name = deck_name;
    d.schedule_name = sim_schedule_name(schedule);
    d.rate = o->rate;
    d.paused = o->paused;
    d.unicode = !o->ascii && locale_is_utf8();
    if (!term_open()) {
        session_stop(&d.drive);
        return 2;
    }
    theme_init(theme_color_wanted(o->no_color));
    d.now = wall_now();
    memset(&journal, 0, sizeof journal);
    journal_begin(&d);
    if (o->play != NULL)
        dash_say(&d, "replaying %s", o->play_file);
    else if (!session_controlled(&d.drive))
        dash_say(&d, "you drive: Up/k a notch of accelerator, space brakes, ? every key");
    else
        dash_say(&d, "%s drives: m takes the wheel, ? shows every key", session_driver_name(&d.drive));
    say_fault(&d);
    if (o->ghost != NULL)
        dash_load_ghost(&d, o->ghost);
    if (o->recover != NULL && o->play == NULL)
        d.overlay = OVERLAY_RECOVER;
    sig = loop(&d, &views, &stats);
    term_close();
    /* The screen that said where the drive was saved is gone: say it again. */
    if (d.saved_path[0] != '\0')
        printf("evsim: the drive %s in %s ('evsim replay %s' plays it back)\n",
               dash_saved_whole(&d) ? "is saved" : "as it was last saved is",
               d.saved_path, d.saved_path);
    /* Quit as asked, the journal has served; ended by a signal (a closed
     * terminal, a kill), it stays to be recovered next time. */
    if (d.journal != NULL)
        journal_close(d.journal, sig == 0 || !d.drive.stepped);
    if (o->stats)
        print_stats(&stats);
    views_free(&views);
    dash_replay_free(&d);
    dash_ghost_free(&d);
    session_stop(&d.drive);
    if (sig != 0)
        term_die_of(sig);
    return 0;
}
