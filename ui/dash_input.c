/*
 * dash_input.c - keys to actions.  A key means what keys.c decodes it to,
 * as the overlay on the screen takes it: the help scrolls or closes, a
 * question takes its answers, the time to go to takes digits; with nothing
 * laid over the drive (or at its end, for the keys that work there) it is
 * one of the actions (dash.h).
 */
#include <math.h>
#include <stdbool.h>
#include <string.h>

#include <curses.h>

#include "dash.h"
#include "keys.h"
#include "session.h"
#include "sim.h"

/* A box or a question closes: back to the drive, or to its end. */
static void close_overlay(struct dash *d)
{
    d->overlay = d->drive.ended ? OVERLAY_END : OVERLAY_NONE;
}

/* Any key closes the help, but its scrolling keys where it is taller than
 * the screen. */
static void key_help(struct dash *d, int ch)
{
    if (d->help_more
        && (ch == KEY_DOWN || ch == KEY_UP || ch == KEY_NPAGE || ch == KEY_PPAGE || ch == 'j'
            || ch == 'k')) {
        int step = ch == KEY_NPAGE || ch == KEY_PPAGE ? 8 : 1;

        d->help_top += ch == KEY_DOWN || ch == KEY_NPAGE || ch == 'j' ? step : -step;
        d->help_top = d->help_top < 0 ? 0 : d->help_top;
        return;
    }
    close_overlay(d);
}

/* The question of recovery: r recovers, d discards, any other key leaves
 * it for next time. */
static void key_recover(struct dash *d, const struct key_action *a, int ch)
{
    d->overlay = OVERLAY_NONE;
    if (a->act == ACT_RESTART)
        dash_recover(d);
    else if (ch == 'd' || ch == 'D')
        dash_recover_discard(d);
    else
        dash_say(d, "the cut-short drive is kept: evsim offers it again next time");
}

/* A time typed to go to: digits and a point, Backspace, Enter goes; any
 * other key goes back. */
static void key_goto(struct dash *d, int ch)
{
    size_t n = strlen(d->goto_text);

    if (((ch >= '0' && ch <= '9') || ch == '.') && n + 1 < sizeof d->goto_text) {
        d->goto_text[n] = (char)ch;
        d->goto_text[n + 1] = '\0';
    } else if ((ch == KEY_BACKSPACE || ch == 127 || ch == 8) && n > 0) {
        d->goto_text[n - 1] = '\0';
    } else if (ch == '\r' || ch == '\n' || ch == KEY_ENTER) {
        close_overlay(d);
        dash_seek_typed(d);
    } else {
        close_overlay(d);
    }
}

/* Any key closes the box of a controller of yours that failed: it drove
 * and you have the wheel now, or it could not take it and you keep it. */
static void key_fault(struct dash *d)
{
    d->overlay = OVERLAY_NONE;
    if (d->fault.taking)
        dash_say(d, "you keep the wheel");
    else
        dash_say(d, "you have the wheel, the accelerator off: Up/k a notch, ? every key");
    /* The drive may have ended as it failed: its end comes now. */
    dash_pace_notice(d);
}

/* A question, quit or start again: y, or s to save first; any other key
 * goes back.  True to quit. */
static bool key_confirm(struct dash *d, const struct key_action *a)
{
    bool yes = a->act == ACT_YES || (a->act == ACT_SAVE && dash_save_drive(d));
    bool quit = yes && d->overlay == OVERLAY_CONFIRM_QUIT;

    close_overlay(d);
    if (yes && !quit)
        dash_restart(d);
    return quit;
}

/* Too small a screen to ask properly: q, and q again if a drive would be
 * lost.  True to quit. */
static bool key_small(struct dash *d, const struct key_action *a)
{
    if (a->act == ACT_QUIT && (!dash_save_unsaved(d) || d->quit_armed))
        return true;
    d->quit_armed = a->act == ACT_QUIT;
    return false;
}

/* Where an action is taken: at the car's controls (which a replay's
 * recording has), also once the drive is over (under its picture), or
 * only while the drive runs. */
enum reach { REACH_CONTROLS, REACH_END, REACH_RUNNING };

static enum reach reach_of(enum action act)
{
    switch (act) {
    case ACT_PEDAL:
    case ACT_PEDAL_SET:
    case ACT_BRAKE:
    case ACT_BRAKE_FULL:
    case ACT_MANUAL:
    case ACT_HAND_OVER:
    case ACT_CLUTCH:
    case ACT_CLUTCH_AUTO:
        return REACH_CONTROLS;
    case ACT_RESTART:
    case ACT_QUIT:
    case ACT_SAVE:
    case ACT_SEEK:
    case ACT_SEEK_START:
    case ACT_SEEK_END:
    case ACT_GOTO:
    case ACT_PEDAL_BIG:              /* in a replay, a seek by a minute */
    case ACT_HISTORY:
    case ACT_HELP:
    case ACT_PAUSE:
    case ACT_WHOLE:
        return REACH_END;
    case ACT_NONE:
    case ACT_FASTER:
    case ACT_SLOWER:
    case ACT_REDRAW:
    case ACT_STEP:
    case ACT_STEP_SECOND:
    case ACT_GHOST:
    case ACT_YES:
    case ACT_NO:
    case ACT_RESIZE:
        return REACH_RUNNING;
    }
    return REACH_RUNNING;
}

/* The replay's keys: seeking, a time to go to, the whole drive. */
static void key_replay(struct dash *d, const struct key_action *a)
{
    if (d->opts->play == NULL)
        dash_say(d, "%s is for replays (evsim replay FILE)",
                 a->act == ACT_WHOLE ? "the whole drive's picture, while it runs," : "seeking");
    else if (a->act == ACT_WHOLE)
        dash_whole_toggle(d);
    else if (a->act == ACT_GOTO) {
        d->goto_text[0] = '\0';
        d->overlay = OVERLAY_GOTO;
    } else if (a->act == ACT_SEEK_START)
        dash_seek_to(d, 0.0);
    else if (a->act == ACT_SEEK_END)
        dash_seek_to(d, dash_whole_length(d));
    else
        dash_seek_by(d, a->arg);
}

/* The whole drive's picture up (at the end, or w in a replay): + and -
 * zoom it, Left and Right pan it, Home shows all of it, where they are
 * the rate and seeking elsewhere.  True if the key was the picture's. */
static bool key_picture(struct dash *d, const struct key_action *a)
{
    if (dash_whole_picture(d) == NULL)
        return false;
    if (a->act == ACT_FASTER || a->act == ACT_SLOWER)
        dash_zoom_by(d, a->act == ACT_FASTER ? 1 : -1);
    else if (a->act == ACT_SEEK)
        dash_zoom_pan(d, a->arg > 0 ? 1 : -1);
    else if (a->act == ACT_SEEK_START)
        dash_zoom_all(d);
    else
        return false;
    return true;
}

/* Quit, or start again, unless that would lose a drive: then ask. */
static bool key_quit(struct dash *d)
{
    if (!dash_save_unsaved(d))
        return true;
    d->overlay = OVERLAY_CONFIRM_QUIT;
    return false;
}

static void key_restart(struct dash *d)
{
    if (dash_save_unsaved(d))
        d->overlay = OVERLAY_CONFIRM_RESTART;
    else
        dash_restart(d);
}

/* A key in the dashboard itself (no overlay).  True to quit. */
static bool key_drive(struct dash *d, const struct key_action *a)
{
    /* A replay's recording drives; PgUp and PgDn seek a minute instead. */
    if (d->opts->play != NULL && a->act == ACT_PEDAL_BIG) {
        dash_seek_by(d, -60.0 * a->arg);
        return false;
    }
    if (d->opts->play != NULL && reach_of(a->act) == REACH_CONTROLS) {
        dash_say(d, "a replay: the recording drives; Left/Right, PgUp/PgDn, Home/End and t seek");
        return false;
    }
    switch (a->act) {
    case ACT_QUIT:
        return key_quit(d);
    case ACT_SAVE:
        dash_save_drive(d);
        break;
    case ACT_HISTORY:
        dash_history_open(d);
        d->overlay = OVERLAY_HISTORY;
        break;
    case ACT_GHOST:
        dash_ghost_toggle(d);
        break;
    case ACT_SEEK:
    case ACT_SEEK_START:
    case ACT_SEEK_END:
    case ACT_GOTO:
    case ACT_WHOLE:
        key_replay(d, a);
        break;
    case ACT_HELP:
        d->overlay = OVERLAY_HELP;
        d->help_top = 0;
        break;
    case ACT_PAUSE:
        dash_pace_pause(d);
        break;
    case ACT_FASTER:
    case ACT_SLOWER:
        dash_pace_change(d, a->act == ACT_FASTER ? 1 : -1);
        break;
    case ACT_RESTART:
        key_restart(d);
        break;
    case ACT_STEP:
        dash_pace_step(d, 1);
        break;
    case ACT_STEP_SECOND:
        dash_pace_step(d, (int)lround(1.0 / d->drive.dt));
        break;
    case ACT_PEDAL:
        dash_controls_pedal(d, a->arg);
        break;
    case ACT_PEDAL_BIG:
        dash_controls_quarter(d, a->arg);
        break;
    case ACT_PEDAL_SET:
        dash_controls_digit(d, a->arg);
        break;
    case ACT_BRAKE:
    case ACT_BRAKE_FULL:
        dash_controls_brake(d, a->act == ACT_BRAKE_FULL);
        break;
    case ACT_MANUAL:
        dash_wheel_take(d);
        break;
    case ACT_HAND_OVER:
        dash_wheel_key(d, (size_t)a->arg);
        break;
    case ACT_CLUTCH:
        dash_controls_clutch(d);
        break;
    case ACT_CLUTCH_AUTO:
        dash_controls_clutch_auto(d);
        break;
    case ACT_NONE:
    case ACT_REDRAW:
    case ACT_YES:
    case ACT_NO:
    case ACT_RESIZE:
        break;
    }
    return false;
}

bool dash_input_key(struct dash *d, int ch)
{
    struct key_action a = keys_decode(ch);

    if (a.act == ACT_RESIZE)
        return false;
    if (a.act == ACT_REDRAW) {
        clearok(curscr, TRUE);
        return false;
    }
    if (!d->layout.too_small) {
        switch (d->overlay) {
        case OVERLAY_HELP:
            key_help(d, ch);
            return false;
        case OVERLAY_HISTORY:
            close_overlay(d);
            return false;
        case OVERLAY_RECOVER:
            key_recover(d, &a, ch);
            return false;
        case OVERLAY_GOTO:
            key_goto(d, ch);
            return false;
        case OVERLAY_FAULT:
            key_fault(d);
            return false;
        case OVERLAY_CONFIRM_QUIT:
        case OVERLAY_CONFIRM_RESTART:
            return key_confirm(d, &a);
        case OVERLAY_END:
            return !key_picture(d, &a) && reach_of(a.act) == REACH_END && key_drive(d, &a);
        case OVERLAY_NONE:
            return a.act != ACT_NONE && !key_picture(d, &a) && key_drive(d, &a);
        }
    }
    return a.act != ACT_NONE && key_small(d, &a);
}
