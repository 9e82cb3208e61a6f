/*
 * keys.c - the dashboard's keys (keys.h).
 */
#include <ctype.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include <curses.h>

#include "keys.h"
#include "sim.h"

#define CTRL(c) ((c) & 0x1f)

struct key_action keys_decode(int ch)
{
    struct key_action a = { ACT_NONE, 0 };

    switch (ch) {
    case 'q': case 'Q': a.act = ACT_QUIT; break;
    case '?': case KEY_F(1): a.act = ACT_HELP; break;
    case 'p': case 'P': a.act = ACT_PAUSE; break;
    case '+': case '=': a.act = ACT_FASTER; break;
    case '-': case '_': a.act = ACT_SLOWER; break;
    case 'r': case 'R': a.act = ACT_RESTART; break;
    case CTRL('L'): a.act = ACT_REDRAW; break;
    case '.': a.act = ACT_STEP; break;
    case '>': a.act = ACT_STEP_SECOND; break;
    case KEY_UP: case 'k': a.act = ACT_PEDAL; a.arg = 1; break;
    case KEY_DOWN: case 'j': a.act = ACT_PEDAL; a.arg = -1; break;
    case KEY_PPAGE: a.act = ACT_PEDAL_BIG; a.arg = 1; break;
    case KEY_NPAGE: a.act = ACT_PEDAL_BIG; a.arg = -1; break;
    case ' ': case 'b': a.act = ACT_BRAKE; break;
    case 'B': a.act = ACT_BRAKE_FULL; break;
    case 'm': case 'M': a.act = ACT_MANUAL; break;
    case 'e': a.act = ACT_CLUTCH; break;
    case 'E': a.act = ACT_CLUTCH_AUTO; break;
    case 's': case 'S': a.act = ACT_SAVE; break;
    case 'h': case 'H': a.act = ACT_HISTORY; break;
    case 'g': case 'G': a.act = ACT_GHOST; break;
    case KEY_RIGHT: a.act = ACT_SEEK; a.arg = 10; break;
    case KEY_LEFT: a.act = ACT_SEEK; a.arg = -10; break;
    case KEY_HOME: a.act = ACT_SEEK_START; break;
    case KEY_END: a.act = ACT_SEEK_END; break;
    case 't': case 'T': a.act = ACT_GOTO; break;
    case 'w': case 'W': a.act = ACT_WHOLE; break;
    case 'y': case 'Y': a.act = ACT_YES; break;
    case 'n': case 'N': case 27: a.act = ACT_NO; break;
    case KEY_RESIZE: a.act = ACT_RESIZE; break;
    default:
        if (ch >= '0' && ch <= '9') {
            a.act = ACT_PEDAL_SET;
            a.arg = ch - '0';
        }
        /* A driver's key, in either case, hands it the wheel. */
        for (size_t i = 0; sim_driver_class_at(i) != NULL && ch > 0 && ch < 128; i++) {
            if (sim_driver_class_at(i)->key != 0 && sim_driver_class_at(i)->key == tolower(ch)) {
                a.act = ACT_HAND_OVER;
                a.arg = (int)i;
            }
        }
        break;
    }
    return a;
}

/* The help's lines before the drivers' keys, and after. */
static const char *const help_before[][2] = {
    { "Up k / Down j", "accelerator a notch on / off; past off, Down brakes" },
    { "PgUp / PgDn", "accelerator a quarter on / off; off the brake first" },
    { "0-9", "accelerator to that step, 0 off (a chopper: tenths)" },
    { "space b / B", "brake a notch firmer (25 % each) / full brake" },
    { "e / E", "hybrid clutch in/out by hand / automatic again" },
    { "m", "you drive (take the wheel back)" },
};
static const char *const help_after[][2] = {
    { "p", "pause / resume" },
    { ". / >", "when paused: one increment / one second" },
    { "+ / -", "faster / slower: 1/4x .. 64x, flat out; the picture: zoom" },
    { "r", "restart the drive" },
    { "s", "save the drive (a recording evsim replay plays back)" },
    { "Left / Right", "a replay: seek 10 s back / ahead; the picture: pan" },
    { "PgUp / PgDn", "a replay: seek a minute back / ahead" },
    { "Home / End", "a replay: to the start / the end; the picture: Home all" },
    { "t", "a replay: go to a time you type" },
    { "w", "a replay: the whole drive in one picture, and back" },
    { "h", "history: your drives beside the controllers' (Table IV)" },
    { "g", "race a ghost: your best saved drive; again to drop it" },
    { "Ctrl-L", "redraw the screen" },
    { "? F1", "this help (any key closes it)" },
    { "q", "quit" },
};

#define COUNT(a) (sizeof (a) / sizeof (a)[0])

static void help_line(struct key_help *h, const char *keys, const char *what)
{
    snprintf(h->keys, sizeof h->keys, "%s", keys);
    snprintf(h->what, sizeof h->what, "%s", what);
}

/* "the microcomputer drives; again for type 1 -> 2 -> 3"; your own
 * controller's key, one for every class of the user's own. */
static void driver_line(struct key_help *h, const struct sim_driver_class *c)
{
    size_t used;

    snprintf(h->keys, sizeof h->keys, "%c", c->key);
    if (c->arg != NULL) {
        snprintf(h->what, sizeof h->what,
                 "your controller drives (--controller lua:FILE, exec:CMD)");
        return;
    }
    snprintf(h->what, sizeof h->what, "%s drives", c->title);
    if (c->shown[1] == 0)
        return;
    used = strlen(h->what);
    snprintf(h->what + used, sizeof h->what - used, "; again for %s %d", c->variant_word,
             c->shown[0]);
    for (int k = 1; k < SIM_DRIVER_SHOWN_MAX && c->shown[k] != 0; k++) {
        used = strlen(h->what);
        snprintf(h->what + used, sizeof h->what - used, " -> %d", c->shown[k]);
    }
}

int keys_help_lines(struct key_help *out)
{
    int n = 0;

    for (size_t i = 0; i < COUNT(help_before); i++)
        help_line(&out[n++], help_before[i][0], help_before[i][1]);
    for (size_t i = 0; sim_driver_class_at(i) != NULL && n < KEYS_HELP_MAX - (int)COUNT(help_after);
         i++) {
        const struct sim_driver_class *c = sim_driver_class_at(i);
        bool listed = false;

        for (size_t j = 0; j < i; j++)
            listed = listed || sim_driver_class_at(j)->key == c->key;
        if (c->key != 0 && !listed)
            driver_line(&out[n++], c);
    }
    for (size_t i = 0; i < COUNT(help_after); i++)
        help_line(&out[n++], help_after[i][0], help_after[i][1]);
    return n;
}
