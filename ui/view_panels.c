/*
 * view_panels.c - the title and status rows, and what is laid over the
 * dashboard: the help, a question, the end-of-run panel, and the screen a
 * terminal too small for the dashboard gets instead.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "app.h"
#include "dash.h"
#include "keys.h"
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

void view_title(const struct dash *d)
{
    const struct session *s = &d->drive;
    const struct rect *r = &d->layout.title;
    char right[128];
    int rc;

    snprintf(right, sizeof right, "driver: %s   %s%s%s   t %.1f s ", session_driver_name(s),
             dash_rate_label(d->rate, d->unicode), d->paused ? " PAUSED" : "",
             d->lagging && !d->paused ? " LAGGING" : "", sim_time(s->sim));
    rc = columns(right);
    attrset(theme_attr(STYLE_TITLE));
    move(r->y, 0);
    for (int x = 0; x < r->w; x++)
        addch(' ');
    /* The deck's name gives way to who drives, the rate and the time. */
    widget_text(r->y, 1, r->w - rc - 2, theme_attr(STYLE_TITLE), "evsim  %s%s  %s",
                d->opts->play != NULL ? "replay of " : "", d->deck_name,
                strcmp(d->schedule_name, "udds") == 0 ? "FUDS" : d->schedule_name);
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

void view_status(const struct dash *d)
{
    const struct rect *r = &d->layout.status;
    bool say = d->message[0] != '\0' && d->now < d->message_until;
    char keys[80];

    move(r->y, 0);
    clrtoeol();
    driver_keys(d, keys, sizeof keys);
    if (say)
        widget_text(r->y, 1, r->w - 2, theme_attr(STYLE_VALUE), "%s", d->message);
    else if (d->opts->play != NULL)
        widget_text(r->y, 1, r->w - 2, theme_attr(STYLE_DIM), "%s",
                    "Left/Right seek 10 s  Home start  p pause  +/- rate  r again  ? help  q quit");
    else
        widget_text(r->y, 1, r->w - 2, theme_attr(STYLE_DIM),
                    "%s  %sp pause  +/- rate  s save  ? help  q quit",
                    !session_controlled(&d->drive) ? "Up/Down pedal  space brake"
                                                   : "m take the wheel",
                    keys);
}

void view_help(const struct dash *d)
{
    struct key_help keys_help[KEYS_HELP_MAX];
    int n = keys_help_lines(keys_help), h, w = 78;
    struct rect in;

    h = n + 7;
    in = widget_box_centred(h, w, "keys", d->unicode);
    for (int i = 0; i < n && i < in.h; i++) {
        widget_text(in.y + i, in.x, 16, theme_attr(STYLE_VALUE), "%s", keys_help[i].keys);
        widget_text(in.y + i, in.x + 16, in.w - 16, A_NORMAL, "%s", keys_help[i].what);
    }
    /* A terminal reports no key releases: how the pedal feels. */
    widget_text(in.y + n + 1, in.x, in.w, theme_attr(STYLE_DIM), "%s",
                "The pedal stays where you leave it, as a hand throttle does: a terminal");
    widget_text(in.y + n + 2, in.x, in.w, theme_attr(STYLE_DIM), "%s",
                "cannot tell when a key is let go.  Down past off brakes harder, Up eases");
    widget_text(in.y + n + 3, in.x, in.w, theme_attr(STYLE_DIM), "%s",
                "the brake; PgUp or a digit lifts the foot off it.  Any key closes this.");
}

void view_confirm(const struct dash *d, const char *question)
{
    int w = (int)strlen(question) + 8;
    struct rect in = widget_box_centred(5, w < 40 ? 40 : w, "", d->unicode);

    widget_text(in.y + 1, in.x, in.w, theme_attr(STYLE_VALUE), "%s", question);
}

static const char *end_reason(const struct session *s)
{
    if (s->failed != SIM_OK)
        return "Stopped: the simulation failed";
    switch (s->totals.end) {
    case SIM_END_BATTERY:
        return "The battery is exhausted";
    case SIM_END_NO_DRAIN:
        return "Stopped: a pass drew no charge";
    case SIM_END_PASS_LIMIT:
        return "Stopped at the pass limit";
    default:
        return "The schedule is done";
    }
}

void view_end(const struct dash *d)
{
    const struct session *s = &d->drive;
    const struct sim_totals *t = &s->totals;
    const struct sim_quality *q = &s->quality;
    struct rect in = widget_box_centred(14, 76, end_reason(s), d->unicode);
    int y = in.y, lw = 24;
    attr_t l = theme_attr(STYLE_LABEL), v = theme_attr(STYLE_VALUE);

    widget_text(y, in.x, lw, l, "driven by");
    widget_text(y++, in.x + lw, in.w - lw, v, "%s", session_driver_name(s));
    widget_text(y, in.x, lw, l, "time, distance");
    widget_text(y++, in.x + lw, in.w - lw, v, "%.1f s, %.3f km", t->time_s, t->distance_km);
    widget_text(y, in.x, lw, l, "battery energy");
    widget_text(y++, in.x + lw, in.w - lw, v, "%.3f kWh (motor %.3f, engine %.3f)", t->battery_kwh,
                t->motor_kwh, t->engine_kwh);
    widget_text(y, in.x, lw, l, "discharge");
    widget_text(y++, in.x + lw, in.w - lw, v, "%.1f %%", t->discharge_pct);
    widget_text(y, in.x, lw, l, "cost");
    widget_text(y++, in.x + lw, in.w - lw, v, "$%.4f/km electric, $%.4f/km fuel (%.3f L)",
                t->electric_cost_per_km, t->fuel_cost_per_km, t->fuel_l);
    widget_text(y, in.x, lw, l, "speed deviation");
    widget_text(y++, in.x + lw, in.w - lw, v, "rms %.2f, max %.2f km/h", t->rms_deviation_kmh,
                t->max_deviation_kmh);
    widget_text(y, in.x, lw, l, "tolerance band");
    widget_text(y++, in.x + lw, in.w - lw, v, "%d violations, %.1f s", q->violations, q->violation_s);
    widget_text(y, in.x, lw, l, "SAE J2951 ER, DR, EER");
    if (isfinite(q->eer))
        widget_text(y++, in.x + lw, in.w - lw, v, "%+.2f %%, %+.2f %%, %+.2f %%", q->er, q->dr,
                    q->eer);
    else   /* no cycle energy driven: no energy economy rating */
        widget_text(y++, in.x + lw, in.w - lw, v, "%+.2f %%, %+.2f %%, none", q->er, q->dr);
    widget_text(y, in.x, lw, l, "ASCR, IWR, RMSSE");
    widget_text(y++, in.x + lw, in.w - lw, v, "%+.2f %%, %+.2f %%, %.2f km/h", q->ascr, q->iwr,
                q->rmsse_kmh);
    if (s->failed != SIM_OK)
        widget_text(y++, in.x, in.w, theme_attr(STYLE_BAR_ALARM), "%s", sim_cause(s->sim));
    y++;
    widget_text(in.y + in.h - 1, in.x, in.w, theme_attr(STYLE_VALUE), "%s",
                d->opts->play != NULL ? "r  play it again     h  history     q  quit"
                                      : "r  drive again     s  save the drive     h  history     q  quit");
}

void view_recover(const struct dash *d)
{
    const struct dash_options *o = d->opts;
    struct rect in = widget_box_centred(8, 72, "a drive was cut short", d->unicode);

    widget_text(in.y, in.x, in.w, A_NORMAL, "%s over %s, stopped at %.1f s.",
                o->recover->deck_name, sim_schedule_name(o->recover_setup->schedule),
                (double)o->recover_k * o->recover->dt);
    widget_text(in.y + 1, in.x, in.w, theme_attr(STYLE_DIM), "%s", o->recover_path);
    widget_text(in.y + 3, in.x, in.w, theme_attr(STYLE_VALUE), "%s",
                "r  recovers it      d  discards it      any other key: later");
}

void view_too_small(const struct dash *d)
{
    char msg[96];
    int rows = d->rows, cols = d->cols, len;
    const char *by = d->unicode ? "\u00d7" : "x";

    len = snprintf(msg, sizeof msg, "terminal too small (have %d%s%d, need %d%s%d)", cols, by, rows,
                   LAYOUT_MIN_COLS, by, LAYOUT_MIN_ROWS);
    if (d->unicode)
        len -= 2;   /* each x is two bytes but one column */
    erase();
    attrset(A_BOLD);
    mvaddnstr(rows / 2 - 1 > 0 ? rows / 2 - 1 : 0, len < cols ? (cols - len) / 2 : 0, msg, cols);
    attrset(A_NORMAL);
    mvaddnstr(rows / 2 + 1 < rows ? rows / 2 + 1 : rows - 1, cols > 44 ? (cols - 44) / 2 : 0,
              d->quit_armed ? "q again quits without saving the drive" : "q quits", cols);
}
