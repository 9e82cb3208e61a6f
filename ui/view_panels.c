/*
 * view_panels.c - the title and status rows (a replay's with its place, the
 * end's with the keys that work there), and what is laid over the
 * dashboard: the help, a question, a time to go to, a drive to recover, and
 * the screen a terminal too small for the dashboard gets instead.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "dash.h"
#include "deckfile.h"
#include "keys.h"
#include "session.h"
#include "rate.h"
#include "sim.h"
#include "status.h"
#include "theme.h"
#include "widgets.h"

/* Columns a UTF-8 string takes (every character here is one column wide). */
static int columns(const char *s)
{
    int n = 0;

    for (; *s != '\0'; s++)
        n += ((unsigned char)*s & 0xc0) != 0x80;
    return n;
}

/* The title's left part, said as fully as room columns allow. */
static const char *title_left(const struct dash *d, int room)
{
    static char text[SIM_PATH_MAX + 128];
    const char *deck = d->deck_name, *schedule = status_schedule_label(d->schedule_name);
    const char *replay = d->opts->play != NULL ? "replay of " : "";
    int bare = (int)deckfile_bare_len(deck);

    snprintf(text, sizeof text, "evsim  %s%s  %s", replay, deck, schedule);
    if (columns(text) <= room)
        return text;
    snprintf(text, sizeof text, "evsim  %s%.*s  %s", replay, bare, deck, schedule);
    if (columns(text) <= room)
        return text;
    snprintf(text, sizeof text, "evsim  %.*s  %s", bare, deck, schedule);
    if (columns(text) <= room)
        return text;
    snprintf(text, sizeof text, "evsim  %s", schedule);
    return text;
}

void view_title(const struct dash *d)
{
    const struct session *s = &d->drive;
    const struct rect *r = &d->layout.title;
    char right[128];
    int rc;

    snprintf(right, sizeof right, "driver: %s   %s%s%s   t %.1f s ", session_driver_name(s),
             rate_label(d->rate, d->unicode), d->paused ? " PAUSED" : "",
             d->lagging && !d->paused ? " LAGGING" : "", sim_time(s->sim));
    rc = columns(right);
    attrset(theme_attr(STYLE_TITLE));
    widget_blank(r->y, 0, r->w);
    /* The deck's name gives way to who drives, the rate and the time, and
     * to the schedule's: its "(built in)", then its "replay of", then itself. */
    widget_text(r->y, 1, r->w - rc - 2, theme_attr(STYLE_TITLE), "%s",
                title_left(d, r->w - rc - 2));
    attrset(theme_attr(STYLE_TITLE));
    if (rc < r->w)
        mvaddstr(r->y, r->w - rc, right);
    attrset(A_NORMAL);
}

/* The drivers' keys the status line names: "c micro  l LQR", and "u yours"
 * when you brought a controller of your own. */
static void driver_keys(const struct dash *d, char *out, size_t n)
{
    const struct sim_driver_class *c;
    size_t used = 0;

    out[0] = '\0';
    for (size_t i = 0; (c = sim_driver_class_at(i)) != NULL && used < n; i++) {
        if (c->key == 0 || c->key_label == NULL || (c->arg != NULL && d->yours.cls != c))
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

static const char *fitting(int room, const char *const *say, size_t n)
{
    for (size_t i = 0; i + 1 < n; i++)
        if (strlen(say[i]) <= (size_t)room)
            return say[i];
    return say[n - 1];
}

/* A replay's status line: where it is, as a bar, and its keys. */
static void replay_status(const struct dash *d, const struct rect *r)
{
    double len = dash_replay_length(d), now = sim_time(d->drive.sim);
    int bar = r->w >= 140 ? 24 : 12;
    char where[48];

    widget_bar(r->y, 1, bar, len > 0.0 ? now / len : 0.0, theme_attr(STYLE_BAR), d->unicode);
    snprintf(where, sizeof where, "%.0f/%.0f s", now, len);
    widget_text(r->y, bar + 2, 14, theme_attr(STYLE_VALUE), "%s", where);
    widget_text(r->y, bar + 16, r->w - bar - 17, theme_attr(STYLE_DIM), "%s",
                fitting(r->w - bar - 17, seek_keys, sizeof seek_keys / sizeof seek_keys[0]));
}

void view_goto(const struct dash *d)
{
    struct rect in = widget_box_centred(5, 48, "go to", d->unicode);

    widget_text(in.y, in.x, in.w, theme_attr(STYLE_VALUE), "time, s: %s%s", d->goto_text,
                d->unicode ? "\u2581" : "_");
    widget_text(in.y + 2, in.x, in.w, theme_attr(STYLE_DIM), "%s",
                "Enter goes there; any other key goes back");
}

/* The keys of a drive, as fully as the status line has room for. */
static void drive_hints(const struct dash *d, const struct rect *r, const char *keys)
{
    const char *pedal = !session_controlled(&d->drive) ? "Up/Down pedal  space brake"
                                                        : "m take the wheel";
    char say[4][200];
    const char *const forms[4] = { say[0], say[1], say[2], say[3] };

    snprintf(say[0], sizeof say[0], "%s  %sp pause  +/- rate  s save  ? help  q quit", pedal,
             keys);
    snprintf(say[1], sizeof say[1], "%s  %sp pause  s save  ? help  q quit", pedal, keys);
    snprintf(say[2], sizeof say[2], "%s  p pause  s save  ? every key  q quit", pedal);
    snprintf(say[3], sizeof say[3], "? every key  q quit");
    widget_text(r->y, 1, r->w - 2, theme_attr(STYLE_DIM), "%s", fitting(r->w - 2, forms, 4));
}

/* The keys that work once the drive is over, under its whole picture. */
static const char *end_keys(const struct dash *d)
{
    if (d->opts->play != NULL)
        return "r  play again   Left, PgUp, Home, t  seek back   h  history   ? help   q  quit";
    return "r  drive again     s  save the drive     h  history     ? help     q  quit";
}

void view_status(const struct dash *d)
{
    const struct rect *r = &d->layout.status;
    const char *say = status_showing(&d->status, d->now);
    char keys[80];

    move(r->y, 0);
    clrtoeol();
    driver_keys(d, keys, sizeof keys);
    if (say)
        widget_text(r->y, 1, r->w - 2, theme_attr(STYLE_VALUE), "%s", say);
    else if (d->drive.ended)
        widget_text(r->y, 1, r->w - 2, theme_attr(STYLE_LABEL), "%s", end_keys(d));
    else if (d->opts->play != NULL)
        replay_status(d, r);
    else
        drive_hints(d, r, keys);
}

/* The help: every key, and how the pedal feels.  Taller than the screen
 * (80 x 24), it scrolls with Up and Down; any other key closes it. */
void view_help(struct dash *d)
{
    static const char *const pedal[] = {
        "The pedal stays where you leave it, as a hand throttle does: a terminal",
        "cannot tell when a key is let go.  Down past off brakes harder, Up eases",
        "the brake; PgUp or a digit lifts the foot off it.",
    };
    struct key_help keys_help[KEYS_HELP_MAX];
    int n = keys_help_lines(keys_help), lines = n + 1 + 3, w = 78, rows, h, top;
    struct rect in;

    /* What fits: the screen less the title and the status line. */
    rows = d->rows - 2 - 2 - 1; /* the box's frame, and its footer */
    d->help_more = lines > rows;
    if (!d->help_more)
        d->help_top = 0;
    else if (d->help_top > lines - rows)
        d->help_top = lines - rows;
    top = d->help_top;
    h = (d->help_more ? rows : lines) + 2 + 1;
    in = widget_box_centred(h, w, "keys", d->unicode);
    for (int i = 0; i < in.h - 1; i++) {
        int k = top + i;

        if (k < n) {
            widget_text(in.y + i, in.x, 16, theme_attr(STYLE_VALUE), "%s", keys_help[k].keys);
            widget_text(in.y + i, in.x + 16, in.w - 16, A_NORMAL, "%s", keys_help[k].what);
        } else if (k > n && k - n - 1 < 3) {
            widget_text(in.y + i, in.x, in.w, theme_attr(STYLE_DIM), "%s", pedal[k - n - 1]);
        }
    }
    widget_text(in.y + in.h - 1, in.x, in.w, theme_attr(STYLE_LABEL), "%s",
                !d->help_more         ? "Any key closes this."
                : top + rows >= lines ? "Up scrolls back; any other key closes this."
                                      : "Down for more, Up back; any other key closes this.");
}

void view_confirm(const struct dash *d, const char *question)
{
    int w = (int)strlen(question) + 8;
    struct rect in = widget_box_centred(5, w < 40 ? 40 : w, "", d->unicode);

    widget_text(in.y + 1, in.x, in.w, theme_attr(STYLE_VALUE), "%s", question);
}

void view_recover(const struct dash *d)
{
    const struct dash_options *o = d->opts;
    struct rect in = widget_box_centred(8, 72, "a drive was cut short", d->unicode);

    widget_text(in.y, in.x, in.w, A_NORMAL, "%s over %s, stopped at %.1f s.", o->recover->deck_name,
                status_schedule_label(sim_schedule_name(o->recover_setup->schedule)),
                (double)o->recover_k * o->recover->dt);
    widget_text(in.y + 1, in.x, in.w, theme_attr(STYLE_DIM), "%s", o->recover_path);
    widget_text(in.y + 3, in.x, in.w, theme_attr(STYLE_VALUE), "%s",
                "r  recovers it      d  discards it      any other key: later");
}

/* text centred on row y of a screen cols wide (cut at its edge). */
static void centred(int y, const char *text, int cols)
{
    int len = columns(text);

    mvaddnstr(y, len < cols ? (cols - len) / 2 : 0, text, cols);
}

void view_too_small(const struct dash *d)
{
    char msg[120];
    int rows = d->rows, cols = d->cols;
    const char *by = d->unicode ? "\u00d7" : "x";

    snprintf(msg, sizeof msg, "terminal too small (have %d%s%d, need %d%s%d): paused", cols, by,
             rows, LAYOUT_MIN_COLS, by, LAYOUT_MIN_ROWS);
    erase();
    attrset(A_BOLD);
    centred(rows / 2 - 1 > 0 ? rows / 2 - 1 : 0, msg, cols);
    attrset(A_NORMAL);
    centred(rows / 2 + 1 < rows ? rows / 2 + 1 : rows - 1,
            d->quit_armed ? "q again quits without saving the drive" : "q quits", cols);
}
