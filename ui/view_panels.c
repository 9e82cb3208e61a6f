/*
 * view_panels.c - the title and status rows (a replay's with its place, the
 * end's with the keys that work there), and what is laid over the
 * dashboard: the help, a question, a time to go to, a drive to recover, and
 * the screen a terminal too small for the dashboard gets instead.
 */
#include <stdio.h>
#include <string.h>

#include "deckfile.h"
#include "fit.h"
#include "frame.h"
#include "keys.h"
#include "session.h"
#include "sim.h"
#include "theme.h"
#include "views.h"
#include "widgets.h"

/* The title's left part, said as fully as room columns allow. */
static const char *title_left(const struct dash_frame *f, int room)
{
    static char text[SIM_PATH_MAX + 128];
    const char *deck = f->deck_name, *schedule = f->schedule;
    const char *replay = f->replay ? "replay of " : "";
    int bare = (int)deckfile_bare_len(deck);

    snprintf(text, sizeof text, "evsim  %s%s  %s", replay, deck, schedule);
    if (fit_columns(text) <= room)
        return text;
    snprintf(text, sizeof text, "evsim  %s%.*s  %s", replay, bare, deck, schedule);
    if (fit_columns(text) <= room)
        return text;
    snprintf(text, sizeof text, "evsim  %.*s  %s", bare, deck, schedule);
    if (fit_columns(text) <= room)
        return text;
    snprintf(text, sizeof text, "evsim  %s", schedule);
    return text;
}

#define TITLE_LEFT_MIN 16            /* "evsim  FUDS" and room */

void view_title(const struct dash_frame *f)
{
    const struct session *s = f->drive;
    const struct rect *r = &f->layout->title;
    char right[420], rest[96], name[300];
    int rc;

    snprintf(rest, sizeof rest, "   %s%s%s   t %.1f s ", f->rate, f->paused ? " PAUSED" : "",
             f->lagging && !f->paused ? " LAGGING" : "", sim_time(s->sim));
    /* The driver's name said shorter where it would leave the title no
     * room for the schedule ("exec python3 pi-speed.py", "exec pi-speed.py"). */
    fit_name(session_driver_name(s), r->w - TITLE_LEFT_MIN - fit_columns(rest) - 8, name,
             sizeof name);
    snprintf(right, sizeof right, "driver: %s%s", name, rest);
    rc = fit_columns(right);
    attrset(theme_attr(STYLE_TITLE));
    widget_blank(r->y, 0, r->w);
    /* The deck's name gives way to who drives, the rate and the time, and
     * to the schedule's: its "(built in)", then its "replay of", then itself. */
    widget_text(r->y, 1, r->w - rc - 2, theme_attr(STYLE_TITLE), "%s",
                title_left(f, r->w - rc - 2));
    attrset(theme_attr(STYLE_TITLE));
    if (rc < r->w)
        mvaddstr(r->y, r->w - rc, right);
    attrset(A_NORMAL);
}

/* The drivers' keys the status line names: "c micro  l LQR", and "u yours"
 * when you brought a controller of your own. */
static void driver_keys(const struct dash_frame *f, char *out, size_t n)
{
    const struct sim_driver_class *c;
    size_t used = 0;

    out[0] = '\0';
    for (size_t i = 0; (c = sim_driver_class_at(i)) != NULL && used < n; i++) {
        if (c->key == 0 || c->key_label == NULL || (c->arg != NULL && f->yours != c))
            continue;
        used += (size_t)snprintf(out + used, n - used, "%c %s  ", c->key, c->key_label);
    }
}

/* The seeking keys, said as fully as the room allows. */
static const char *const seek_keys[] = {
    "Left/Right 10 s  PgUp/PgDn 1 min  Home/End  t go to  w whole  p pause  ? help  q quit",
    "Left/Right 10 s  PgUp/PgDn 1 min  Home/End  t time  w whole  ? help",
    "Left/Right PgUp/PgDn Home/End t w  p ? q",
    "seek: Left/Right PgUp/PgDn Home/End t",
};

/* With the whole drive's picture up, Left/Right and Home are its. */
static const char *const picture_keys[] = {
    "+/- zoom  Left/Right pan  Home all  w trace  PgUp/PgDn 1 min  t go to  p pause  q quit",
    "+/- zoom  Left/Right pan  Home all  w trace  t go to  q quit",
    "+/- Left/Right Home  w t q",
};

#define COUNT(a) (sizeof (a) / sizeof (a)[0])

/* A replay's status line: where it is, as a bar, and its keys. */
static void replay_status(const struct dash_frame *f, const struct rect *r)
{
    double len = f->replay_s, now = sim_time(f->drive->sim);
    int bar = r->w >= 140 ? 24 : 12, room = r->w - bar - 17;
    char where[48];

    widget_bar(r->y, 1, bar, len > 0.0 ? now / len : 0.0, theme_attr(STYLE_BAR), f->unicode);
    snprintf(where, sizeof where, "%.0f/%.0f s", now, len);
    widget_text(r->y, bar + 2, 14, theme_attr(STYLE_VALUE), "%s", where);
    widget_text(r->y, bar + 16, room, theme_attr(STYLE_DIM), "%s",
                f->picture != NULL ? fit_first(room, picture_keys, COUNT(picture_keys))
                                   : fit_first(room, seek_keys, COUNT(seek_keys)));
}

void view_goto(const struct dash_frame *f)
{
    struct rect in = widget_box_centred(5, 48, "go to", f->unicode);

    widget_text(in.y, in.x, in.w, theme_attr(STYLE_VALUE), "time, s: %s%s", f->goto_text,
                f->unicode ? "\u2581" : "_");
    widget_text(in.y + 2, in.x, in.w, theme_attr(STYLE_DIM), "%s",
                "Enter goes there; any other key goes back");
}

/* The keys of a drive, as fully as the status line has room for. */
static void drive_hints(const struct dash_frame *f, const struct rect *r, const char *keys)
{
    const char *pedal = !session_controlled(f->drive) ? "Up/Down pedal  space brake"
                                                        : "m take the wheel";
    char say[4][200];
    const char *const forms[4] = { say[0], say[1], say[2], say[3] };

    snprintf(say[0], sizeof say[0], "%s  %sp pause  +/- rate  s save  ? help  q quit", pedal,
             keys);
    snprintf(say[1], sizeof say[1], "%s  %sp pause  s save  ? help  q quit", pedal, keys);
    snprintf(say[2], sizeof say[2], "%s  p pause  s save  ? every key  q quit", pedal);
    snprintf(say[3], sizeof say[3], "? every key  q quit");
    widget_text(r->y, 1, r->w - 2, theme_attr(STYLE_DIM), "%s", fit_first(r->w - 2, forms, 4));
}

/* The keys that work once the drive is over, under its whole picture,
 * as fully as the status line has room for. */
static const char *const end_replay_keys[] = {
    ("r play again  +/- zoom  Left/Right pan  Home all  PgUp, t seek back  h history  ? help  "
     "q quit"),
    "r play again  +/- zoom  Left/Right pan  Home all  t seek back  ? help  q quit",
    "r again  +/- zoom  Left/Right pan  Home all  t seek  q quit",
};
static const char *const end_drive_keys[] = {
    ("r drive again  s save the drive  +/- zoom  Left/Right pan  Home all  h history  ? help  "
     "q quit"),
    "r drive again  s save  +/- zoom  Left/Right pan  Home all  h history  q quit",
    "r again  s save  +/- zoom  Left/Right pan  Home all  q quit",
};

static const char *end_keys(const struct dash_frame *f, int room)
{
    if (f->replay)
        return fit_first(room, end_replay_keys, COUNT(end_replay_keys));
    return fit_first(room, end_drive_keys, COUNT(end_drive_keys));
}

/* A message too long for the status line takes the row above it too,
 * wrapped at its spaces; one longer still ends its second line with a
 * mark that it goes on. */
static void message(const struct dash_frame *f, const struct rect *r)
{
    struct fit_line lines[3];
    int w = r->w - 2, n;

    if (fit_columns(f->message) <= w) {
        widget_text(r->y, 1, w, theme_attr(STYLE_VALUE), "%s", f->message);
        return;
    }
    n = fit_wrap(f->message, w - 2, lines, 3);
    move(r->y - 1, 0);
    clrtoeol();
    widget_text(r->y - 1, 1, w, theme_attr(STYLE_VALUE), "%.*s", lines[0].len,
                f->message + lines[0].from);
    widget_text(r->y, 1, w, theme_attr(STYLE_VALUE), "%.*s%s", lines[1].len,
                f->message + lines[1].from, n > 2 ? (f->unicode ? " \u2026" : " ...") : "");
}

void view_status(const struct dash_frame *f)
{
    const struct rect *r = &f->layout->status;
    char keys[80];

    move(r->y, 0);
    clrtoeol();
    driver_keys(f, keys, sizeof keys);
    if (f->message != NULL)
        message(f, r);
    else if (f->drive->ended)
        widget_text(r->y, 1, r->w - 2, theme_attr(STYLE_LABEL), "%s", end_keys(f, r->w - 2));
    else if (f->replay)
        replay_status(f, r);
    else
        drive_hints(f, r, keys);
}

/* The help: every key, and how the pedal feels.  Taller than the screen
 * (80 x 24), it scrolls with Up and Down; any other key closes it. */
static const char *const pedal_help[] = {
    "The pedal stays where you leave it, as a hand throttle does: a terminal",
    "cannot tell when a key is let go.  Down past off brakes harder, Up eases",
    "the brake; PgUp or a digit lifts the foot off it.",
};

#define PEDAL_HELP_LINES ((int)(sizeof pedal_help / sizeof pedal_help[0]))

/* The help's lines: the keys', a blank, the pedal's. */
static int help_lines(int keys)
{
    return keys + 1 + PEDAL_HELP_LINES;
}

/* The rows it has: the screen less the title and the status line, the
 * box's frame and its footer. */
static int help_room(int rows)
{
    return rows - 2 - 2 - 1;
}

int view_help_overflow(int rows)
{
    struct key_help keys_help[KEYS_HELP_MAX];

    return help_lines(keys_help_lines(keys_help)) - help_room(rows);
}

void view_help(const struct dash_frame *f)
{
    struct key_help keys_help[KEYS_HELP_MAX];
    int n = keys_help_lines(keys_help), lines = help_lines(n), w = 78;
    int rows = help_room(f->rows), top = f->help_top;
    int h = (f->help_more ? rows : lines) + 2 + 1;
    struct rect in = widget_box_centred(h, w, "keys", f->unicode);

    for (int i = 0; i < in.h - 1; i++) {
        int k = top + i;

        if (k < n) {
            widget_text(in.y + i, in.x, 16, theme_attr(STYLE_VALUE), "%s", keys_help[k].keys);
            widget_text(in.y + i, in.x + 16, in.w - 16, A_NORMAL, "%s", keys_help[k].what);
        } else if (k > n && k - n - 1 < PEDAL_HELP_LINES) {
            widget_text(in.y + i, in.x, in.w, theme_attr(STYLE_DIM), "%s", pedal_help[k - n - 1]);
        }
    }
    widget_text(in.y + in.h - 1, in.x, in.w, theme_attr(STYLE_LABEL), "%s",
                !f->help_more         ? "Any key closes this."
                : top + rows >= lines ? "Up scrolls back; any other key closes this."
                                      : "Down for more, Up back; any other key closes this.");
}

void view_confirm(const struct dash_frame *f, const char *question)
{
    int w = (int)strlen(question) + 8;
    struct rect in = widget_box_centred(5, w < 40 ? 40 : w, "", f->unicode);

    widget_text(in.y + 1, in.x, in.w, theme_attr(STYLE_VALUE), "%s", question);
}

void view_recover(const struct dash_frame *f)
{
    const struct frame_recover *o = &f->recover;
    struct rect in = widget_box_centred(8, 72, "a drive was cut short", f->unicode);
    char path[4096];

    widget_text(in.y, in.x, in.w, A_NORMAL, "%s over %s, stopped at %.1f s.", o->deck_name,
                o->schedule, o->stopped_s);
    fit_path(o->path, in.w, path, sizeof path);
    widget_text(in.y + 1, in.x, in.w, theme_attr(STYLE_DIM), "%s", path);
    widget_text(in.y + 3, in.x, in.w, theme_attr(STYLE_VALUE), "%s",
                "r  recovers it      d  discards it      any other key: later");
}

/* text centred on row y of a screen cols wide (cut at its edge). */
static void centred(int y, const char *text, int cols)
{
    int len = fit_columns(text);

    mvaddnstr(y, len < cols ? (cols - len) / 2 : 0, text, cols);
}

void view_too_small(const struct dash_frame *f)
{
    char msg[120];
    int rows = f->rows, cols = f->cols;
    const char *by = f->unicode ? "\u00d7" : "x";

    snprintf(msg, sizeof msg, "terminal too small (have %d%s%d, need %d%s%d): paused", cols, by,
             rows, LAYOUT_MIN_COLS, by, LAYOUT_MIN_ROWS);
    erase();
    attrset(A_BOLD);
    centred(rows / 2 - 1 > 0 ? rows / 2 - 1 : 0, msg, cols);
    attrset(A_NORMAL);
    centred(rows / 2 + 1 < rows ? rows / 2 + 1 : rows - 1,
            f->quit_armed ? "q again quits without saving the drive" : "q quits", cols);
}
