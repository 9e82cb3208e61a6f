/*
 * view_gauges.c - the instruments under the trace, in three columns: the
 * motor and its power stage, the battery and the trip, who drives and how
 * well; and under them the annunciators, lit as on the test bed's
 * microcomputer monitor.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "fit.h"
#include "frame.h"
#include "theme.h"
#include "views.h"
#include "widgets.h"

#define LABEL_W 9                    /* "armature " */
#define BAR_MAX_W 20                 /* a bar no longer: on a wide screen it reads as one */
#define BATTERY_LOW_PCT 80.0         /* discharge at which the battery is low */

/* A labelled line: the label, then the value text, clipped to the column
 * (16 characters at 80 columns: every value is written to fit). */
static void line(const struct rect *c, int row, const char *label, const char *value)
{
    widget_text(c->y + row, c->x + 1, LABEL_W, theme_attr(STYLE_LABEL), "%s", label);
    widget_text(c->y + row, c->x + 1 + LABEL_W, c->w - LABEL_W - 1, theme_attr(STYLE_VALUE), "%s",
                value);
}

/* A labelled bar with its value after it. */
static void bar_line(const struct dash_frame *f, const struct rect *c, int row, const char *label,
                     double fraction, enum style fill, const char *value)
{
    int value_w = 10;
    int bar_w = c->w - LABEL_W - value_w - 2;

    if (bar_w > BAR_MAX_W)
        bar_w = BAR_MAX_W;

    widget_text(c->y + row, c->x + 1, LABEL_W, theme_attr(STYLE_LABEL), "%s", label);
    widget_bar(c->y + row, c->x + 1 + LABEL_W, bar_w, fraction, theme_attr(fill), f->unicode);
    widget_text(c->y + row, c->x + 2 + LABEL_W + bar_w, value_w, theme_attr(STYLE_VALUE), "%s",
                value);
}

static void motor_column(const struct dash_frame *f, const struct rect *c)
{
    const struct session *s = f->drive;
    const struct sim_record *r = &s->last;
    const struct sim_config *cfg = sim_get_config(s->sim);
    struct sim_state st;
    struct sim_gauge load, stage;
    char v[64];

    /* The motor's load as its kind gauges it (armature current, torque). */
    cfg->motor.kind->gauge(cfg, r, &load);
    bar_line(f, c, 0, load.label, load.fraction, r->current_limited ? STYLE_BAR_ALARM
                                                 : load.fraction > 0.8 ? STYLE_BAR_WARN
                                                                       : STYLE_BAR,
             load.value);
    sim_get_state(s->sim, &st);
    cfg->ctl.kind->gauge(cfg, r, st.motor_v_max, &stage);
    bar_line(f, c, 1, stage.label, stage.fraction, STYLE_BAR, stage.value);
    cfg->trans.kind->gear_text(cfg, r, v, sizeof v);
    line(c, 2, "gear", v);
    snprintf(v, sizeof v, "%4.1f V %5.2f kW", r->motor_v, r->motor_kw);
    line(c, 3, "motor", v);
    if (!cfg->hybrid.present)
        snprintf(v, sizeof v, "none");
    else if (r->engine_engaged)
        snprintf(v, sizeof v, "in, %.2f kW", r->engine_kw);
    else if (s->clutch == 0)
        snprintf(v, sizeof v, "out (by hand)");
    else
        snprintf(v, sizeof v, "out till %.0f km/h", cfg->hybrid.engage_kmh);
    line(c, 4, "engine", v);
    if (cfg->hybrid.present) {
        snprintf(v, sizeof v, "%s", s->clutch < 0 ? "automatic" : s->clutch ? "by hand: in"
                                                                           : "by hand: out");
        line(c, 5, "clutch", v);
    }
    if (s->states == SIM_STAGE_DECK) {
        char size[32];

        cfg->ctl.kind->brief(cfg, size, sizeof size);
        snprintf(v, sizeof v, "deck, %s", size);
    } else {
        snprintf(v, sizeof v, "%d states", s->states);
    }
    line(c, 6, "stage", v);
}

static void battery_column(const struct dash_frame *f, const struct rect *c)
{
    const struct session *s = f->drive;
    const struct sim_record *r = &s->last;
    const struct sim_totals *t = &s->totals;
    struct sim_state st;
    double left = 100.0 - t->discharge_pct;
    char v[64];

    sim_get_state(s->sim, &st);
    snprintf(v, sizeof v, "%.0f %% left", fmax(left, 0.0));
    bar_line(f, c, 0, "battery", left / 100.0,
             t->discharge_pct >= BATTERY_LOW_PCT ? STYLE_BAR_ALARM
             : t->discharge_pct >= 0.5 * BATTERY_LOW_PCT ? STYLE_BAR_WARN : STYLE_BAR, v);
    snprintf(v, sizeof v, "%.1f V %5.1f A", s->stepped ? r->battery_v : st.pack_v, r->battery_a);
    line(c, 1, "pack", v);
    snprintf(v, sizeof v, "%.3f km", t->distance_km);
    line(c, 2, "distance", v);
    snprintf(v, sizeof v, "%.3f kWh pack", t->battery_kwh);
    line(c, 3, "energy", v);
    snprintf(v, sizeof v, "%.3f kWh motor", t->motor_kwh);
    line(c, 4, "", v);
    snprintf(v, sizeof v, "$%.3f/km", t->electric_cost_per_km + t->fuel_cost_per_km);
    line(c, 5, "cost", v);
    if (sim_get_config(s->sim)->hybrid.present) {
        snprintf(v, sizeof v, "%.3f L", t->fuel_l);
        line(c, 6, "fuel", v);
    } else if (sim_get_config(s->sim)->ctl.kind->regenerates) {
        snprintf(v, sizeof v, "%.1f kW in", r->regen_pack_kw);
        line(c, 6, "regen", v);
    }
}

static void driver_column(const struct dash_frame *f, const struct rect *c)
{
    const struct session *s = f->drive;
    const struct sim_record *r = &s->last;
    double now = sim_time(s->sim), sched = session_schedule_kmh(s, now);
    char v[64];

    fit_name(session_driver_name(s), c->w - LABEL_W - 1, v, sizeof v);
    line(c, 0, "driver", v);
    if (session_controlled(s)) {
        snprintf(v, sizeof v, "%s", s->cmd.brake > 0.0 ? "braking" : "the controller's");
        line(c, 1, "pedal", v);
    } else if (s->pedal < 0) {
        snprintf(v, sizeof v, "%3d %%", -s->pedal * 100 / PEDAL_BRAKE_NOTCHES);
        bar_line(f, c, 1, "brake", (double)-s->pedal / PEDAL_BRAKE_NOTCHES, STYLE_BAR_WARN, v);
    } else {
        snprintf(v, sizeof v, "%d of %d", s->pedal, session_pedal_notches(s));
        bar_line(f, c, 1, "pedal", (double)s->pedal / session_pedal_notches(s), STYLE_BAR, v);
    }
    snprintf(v, sizeof v, "%5.1f km/h", r->speed_kmh);
    line(c, 2, "speed", v);
    snprintf(v, sizeof v, "%5.1f km/h", sched);
    line(c, 3, "schedule", v);
    snprintf(v, sizeof v, "%+.1f, rms %.1f", r->speed_kmh - sched,
             s->totals.rms_deviation_kmh);
    line(c, 4, "off by", v);
    snprintf(v, sizeof v, "%d out, %.1f s", s->quality.violations, s->quality.violation_s);
    line(c, 5, "band", v);
    if (s->deck->schedule.repeat == 1)
        snprintf(v, sizeof v, "%.1f of %.0f s", now, sim_schedule_duration(s->schedule));
    else
        snprintf(v, sizeof v, "%.0f s, pass %d", now, s->last.pass > 0 ? s->last.pass : 1);
    line(c, 6, "time", v);
}

void view_gauges(const struct dash_frame *f)
{
    const struct layout *l = f->layout;
    int rule = l->gauges[0].y - 1;

    attrset(theme_attr(STYLE_DIM));
    if (f->unicode) {
        for (int x = 0; x < l->trace.w; x++)
            mvaddstr(rule, x, "\u2500");
    } else {
        mvhline(rule, 0, '-', l->trace.w);
    }
    attrset(A_NORMAL);
    motor_column(f, &l->gauges[0]);
    battery_column(f, &l->gauges[1]);
    driver_column(f, &l->gauges[2]);
}

void view_annunciators(const struct dash_frame *f)
{
    const struct session *s = f->drive;
    const struct sim_record *r = &s->last;
    double now = sim_time(s->sim), lo, hi;
    int x = f->layout->annunciators.x + 1, y = f->layout->annunciators.y;

    /* Before the first increment the record is all zero: nothing lit. */
    session_band(s, now, &lo, &hi);
    const struct {
        const char *name;
        bool on, alarm;
    } ann[7] = {
        { "CURRENT LIMIT", r->current_limited, false },
        { "VOLT LIMIT", r->voltage_limited && !r->current_limited, false },
        { "BATTERY LOW", s->totals.discharge_pct >= BATTERY_LOW_PCT, true },
        { "HYBRID", r->engine_engaged, false },
        { "OUT OF BAND", r->speed_kmh > hi || r->speed_kmh < lo, true },
        { "BRAKE", s->cmd.brake > 0.0, false },
        { "REGEN", r->regen_pack_kw > 0.0, false },
    };
    /* A stage that brakes with its motor shows when it does. */
    int shown = sim_get_config(s->sim)->ctl.kind->regenerates ? 7 : 6;

    move(y, 0);
    clrtoeol();
    for (int i = 0; i < shown; i++) {
        int w = (int)strlen(ann[i].name) + 2;

        if (x + w > f->cols)
            break;
        attrset(theme_attr(!ann[i].on ? STYLE_ANN_OFF : ann[i].alarm ? STYLE_ANN_ALARM
                                                                     : STYLE_ANN_ON));
        mvprintw(y, x, " %s ", ann[i].name);
        x += w + 1;
    }
    attrset(A_NORMAL);
}
