/*
 * session.c - one drive as the dashboard runs it (see session.h).  Every command goes
 * through the core's forward-facing sim_step(), whoever gives it: the pedal's
 * notches become a step or a chopper voltage of the power stage in use, a
 * controller's command is its own.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "session.h"

#define BAND_SAMPLES 8               /* schedule samples each side: the drive's 8 Hz */

#define HIST_FIRST 16384              /* samples: a FUDS at 1/8 s, with room */

/* A sample onto the history, which begin() has given room. */
static enum sim_status hist_push(struct session *s, double t, double kmh)
{
    if (s->hist_n == s->hist_cap) {
        size_t cap = 2 * s->hist_cap;
        double *nt = realloc(s->hist_t, cap * sizeof *nt);
        double *nv;

        if (nt == NULL)
            return SIM_ENOMEM;
        s->hist_t = nt;
        nv = realloc(s->hist_kmh, cap * sizeof *nv);
        if (nv == NULL)
            return SIM_ENOMEM;
        s->hist_kmh = nv;
        s->hist_cap = cap;
    }
    s->hist_t[s->hist_n] = t;
    s->hist_kmh[s->hist_n] = kmh;
    s->hist_n++;
    return SIM_OK;
}

/* The hand-over about to be logged, indexed; and no command since it. */
static bool note_handover(struct session *s)
{
    if (s->n_handovers == s->handovers_cap) {
        size_t cap = s->handovers_cap ? 2 * s->handovers_cap : 16;
        size_t *h = realloc(s->handovers, cap * sizeof *h);

        if (h == NULL) {
            s->events_failed = true;
            return false;
        }
        s->handovers = h;
        s->handovers_cap = cap;
    }
    s->handovers[s->n_handovers++] = s->n_events;
    s->last_command = -1;
    return true;
}

static struct session_event *log_event(struct session *s, enum session_event_kind kind, int a,
                                       const struct sim_driver_class *driver)
{
    struct session_event *e;

    if (s->events_failed)
        return NULL;
    if (s->n_events == s->events_cap) {
        size_t cap = s->events_cap ? 2 * s->events_cap : 256;

        e = realloc(s->events, cap * sizeof *e);
        if (e == NULL) {
            s->events_failed = true;
            return NULL;
        }
        s->events = e;
        s->events_cap = cap;
    }
    if (kind == EVENT_DRIVER && !note_handover(s))
        return NULL;
    e = &s->events[s->n_events++];
    memset(e, 0, sizeof *e);
    e->k = s->k;
    e->kind = kind;
    e->a = a;
    e->driver = driver;
    return e;
}

unsigned long long session_hash_record(unsigned long long h, const struct sim_record *r)
{
    const double v[] = { r->t_s, r->speed_kmh, r->motor_kw, r->engine_kw, r->motor_v,
                         r->armature_a, r->battery_a, r->battery_kw, r->discharge_pct };
    const unsigned char *p = (const unsigned char *)v;

    for (size_t i = 0; i < sizeof v; i++) {
        h ^= p[i];
        h *= 1099511628211ULL;
    }
    return h;
}

/* A fresh sim of the deck, made before anything of the old drive goes: a
 * failure leaves the session as it was. */
static enum sim_status begin(struct session *s)
{
    struct sim *sim;
    enum sim_status st = sim_create(s->deck, s->schedule, &sim);

    if (st != SIM_OK)
        return st;
    if (s->hist_cap == 0) {
        s->hist_t = malloc(HIST_FIRST * sizeof *s->hist_t);
        s->hist_kmh = malloc(HIST_FIRST * sizeof *s->hist_kmh);
        if (s->hist_t == NULL || s->hist_kmh == NULL) {
            sim_free(sim);
            return SIM_ENOMEM;
        }
        s->hist_cap = HIST_FIRST;
    }
    sim_driver_free(s->driver);
    s->driver = NULL;
    memset(&s->who, 0, sizeof s->who);
    memset(&s->fault, 0, sizeof s->fault);
    sim_free(s->sim);
    s->sim = sim;
    sim_judge(s->sim);
    s->states = SIM_STAGE_DECK;
    s->pedal = 0;
    s->clutch = -1;
    memset(&s->cmd, 0, sizeof s->cmd);
    s->cmd.clutch = -1;
    memset(&s->last, 0, sizeof s->last);
    memset(&s->quality, 0, sizeof s->quality);
    s->quality_t = 0.0;
    s->stepped = false;
    s->ended = false;
    s->stopped = false;
    s->failed = SIM_OK;
    s->hist_n = 0;
    s->k = 0;
    s->n_events = 0;
    s->events_failed = false;
    s->n_handovers = 0;
    s->last_command = -1;
    s->trace_hash = SESSION_HASH_START;
    sim_get_totals(s->sim, &s->totals);
    /* At rest at t = 0, judged from the start; the history has room. */
    return hist_push(s, 0.0, 0.0);
}

/* A recording's events due before the next increment, applied; false if
 * one failed (the drive ends). */
static bool apply_due(struct session *s)
{
    while (s->script != NULL && s->script_next < s->script_n
           && s->script[s->script_next].k <= s->k) {
        enum sim_status st = session_apply(s, &s->script[s->script_next++]);

        if (st != SIM_OK) {
            s->failed = st;
            s->ended = true;
            return false;
        }
    }
    return true;
}

enum sim_status session_start(struct session *s, const struct sim_config *deck,
                              const struct sim_schedule *schedule, double dt)
{
    memset(s, 0, sizeof *s);
    s->deck = deck;
    s->schedule = schedule;
    s->dt = dt;
    s->stage_asked = SIM_STAGE_DECK;
    return begin(s);
}

void session_stop(struct session *s)
{
    sim_driver_free(s->driver);
    sim_free(s->sim);
    free(s->hist_t);
    free(s->hist_kmh);
    free(s->events);
    free(s->handovers);
    memset(s, 0, sizeof *s);
}

enum sim_status session_new_drive(struct session *s)
{
    s->stage_asked = SIM_STAGE_DECK;
    s->schedule_drives = false;
    s->script = NULL;
    s->script_n = s->script_next = 0;
    s->script_stop = 0;
    return begin(s);
}

enum sim_status session_restart(struct session *s)
{
    struct sim_driver_spec who = s->who;
    enum sim_status st = begin(s);

    if (st != SIM_OK)
        return st;
    /* A recording starts again as it began, who drives it at once at the
     * wheel; a drive with its driver. */
    s->script_next = 0;
    if (s->script != NULL)
        return apply_due(s) ? SIM_OK : s->failed;
    if (who.cls == NULL)
        return st;
    return session_set_driver(s, &who);
}

/* You take the wheel back; if even the deck's own stage cannot be had
 * again, the drive cannot go on.  False then. */
static bool take_the_wheel(struct session *s)
{
    enum sim_status st = session_set_driver(s, &(struct sim_driver_spec){ .cls = NULL });

    if (st != SIM_OK) {
        s->failed = st;
        s->ended = true;
        return false;
    }
    return true;
}

void session_play(struct session *s, const struct session_event *events, size_t n)
{
    s->script = events;
    s->script_n = events != NULL ? n : 0;
    s->script_next = 0;
    s->script_stop = 0;
    if (events == NULL && s->who.cls != NULL && s->driver == NULL)
        take_the_wheel(s);
    /* Who drives from the start shows at once, not one increment late. */
    if (events != NULL && s->k == 0)
        apply_due(s);
}

int session_pedal_notches(const struct session *s)
{
    return sim_stage_pedal_notches(sim_get_config(s->sim));
}

/* Your command: the pedal's notch as the stage in use realises it. */
static void pedal_command(const struct session *s, struct sim_command *cmd)
{
    int notch = s->pedal > 0 ? s->pedal : 0;

    memset(cmd, 0, sizeof *cmd);
    if (sim_stage_steps(sim_get_config(s->sim)) > 0) {
        cmd->step = notch;
    } else {
        struct sim_state st;

        sim_get_state(s->sim, &st);
        cmd->motor_v = (double)notch / session_pedal_notches(s) * st.motor_v_max;
    }
    cmd->brake = s->pedal < 0 ? (double)-s->pedal / PEDAL_BRAKE_NOTCHES : 0.0;
    cmd->clutch = s->clutch;
}

/* A controller of the user's own is not run again in a replay: what it
 * asks is kept whenever it changes. */
static void log_command(struct session *s, const struct sim_command *cmd)
{
    const struct sim_command *last = s->last_command >= 0 ? &s->events[s->last_command].cmd : NULL;
    struct session_event *e;

    if (last != NULL && last->step == cmd->step && last->motor_v == cmd->motor_v
        && last->brake == cmd->brake && last->clutch == cmd->clutch)
        return;
    e = log_event(s, EVENT_COMMAND, 0, NULL);
    if (e != NULL) {
        e->cmd = *cmd;
        s->last_command = (long)(e - s->events);
    }
}

/* The pedal to a notch, logged if it moved. */
static void pedal_to(struct session *s, int notch)
{
    if (notch == s->pedal)
        return;
    s->pedal = notch;
    log_event(s, EVENT_PEDAL, notch, NULL);
}

/* The controller's command into *cmd.  A controller that fails hands the
 * wheel back to you in a forgiving session (the dashboard: you then drive
 * this increment, the accelerator off, so that the car does not run on at
 * the controller's last step), or ends the drive: false. */
static bool controller_command(struct session *s, struct sim_command *cmd)
{
    if (sim_driver_command(s->driver, s->sim, cmd) == SIM_OK) {
        if (s->who.cls->arg != NULL)
            log_command(s, cmd);
        return true;
    }
    s->fault = *sim_driver_fault(s->driver);
    if (!s->forgiving) {
        s->failed = SIM_EDRIVER;
        s->ended = true;
        return false;
    }
    if (!take_the_wheel(s))
        return false;
    pedal_to(s, 0);
    return true;
}

void session_step(struct session *s)
{
    struct sim_command cmd;
    bool follow = s->who.cls == NULL && s->schedule_drives;
    enum sim_status st;

    if (s->ended || !apply_due(s))
        return;
    if (s->driver != NULL && !controller_command(s, &cmd))
        return;
    if (s->driver == NULL && s->who.cls != NULL)
        cmd = s->played;             /* a recording plays the controller back */
    if (s->who.cls != NULL) {
        if (s->clutch >= 0)
            cmd.clutch = s->clutch;
    } else if (follow) {
        cmd = (struct sim_command){ 0, 0.0, 0.0, -1 };
    } else {
        pedal_command(s, &cmd);
    }
    /* The schedule followed is the core's backward-facing increment, as
     * `evsim run` makes it without a controller. */
    st = sim_step(s->sim, s->dt, follow ? NULL : &cmd, &s->last);
    s->cmd = cmd;
    s->stepped = true;
    s->k++;
    if (st == SIM_OK) {
        s->trace_hash = session_hash_record(s->trace_hash, &s->last);
        st = hist_push(s, s->last.t_s, s->last.speed_kmh);
    }
    sim_get_totals(s->sim, &s->totals);
    if (st != SIM_OK) {
        s->failed = st;
        s->ended = true;
    } else if (sim_finished(s->sim)) {
        s->ended = true;
    } else if (s->script != NULL && s->script_stop > 0 && s->k >= s->script_stop) {
        s->ended = true;   /* the recording was saved here, before its end */
        s->stopped = true;
    }
    if (s->ended)
        session_update_quality(s);
}

/* How far down the accelerator the last command was, 0-1 of the stage's most. */
static double command_fraction(const struct session *s)
{
    const struct sim_config *c = sim_get_config(s->sim);

    if (sim_stage_steps(c) > 0)
        return s->cmd.step > 0 ? c->ctl.fractions[s->cmd.step - 1] : 0.0;
    {
        struct sim_state st;

        sim_get_state(s->sim, &st);
        return st.motor_v_max > 0.0 ? fmin(s->cmd.motor_v / st.motor_v_max, 1.0) : 0.0;
    }
}

/* The notch of the stage in use nearest a fraction of its most. */
static int notch_for(const struct session *s, double fraction)
{
    const struct sim_config *c = sim_get_config(s->sim);
    int best = 0;

    if (sim_stage_steps(c) == 0)
        return (int)lround(fraction * session_pedal_notches(s));
    for (int k = 1; k <= sim_stage_steps(c); k++) {
        double fb = best > 0 ? c->ctl.fractions[best - 1] : 0.0;

        if (fabs(c->ctl.fractions[k - 1] - fraction) < fabs(fb - fraction))
            best = k;
    }
    return best;
}

/* The name of who drives, kept while it drives. */
static void describe_driver(struct session *s)
{
    sim_driver_describe(&s->who, s->who_name, sizeof s->who_name);
}

enum sim_status session_set_driver(struct session *s, const struct sim_driver_spec *who)
{
    struct session_event *e;
    struct sim_driver *d = NULL;
    int states;
    enum sim_status st;

    if (who->cls == NULL) {
        double fraction = command_fraction(s);
        int brake = (int)lround(s->cmd.brake * PEDAL_BRAKE_NOTCHES);

        if (s->who.cls == NULL)
            return SIM_OK;
        sim_driver_free(s->driver);
        s->driver = NULL;
        memset(&s->who, 0, sizeof s->who);
        st = sim_set_power_stage(s->sim, SIM_STAGE_DECK);
        s->states = SIM_STAGE_DECK;
        s->pedal = brake > 0 ? -brake : notch_for(s, fraction);
        log_event(s, EVENT_DRIVER, 0, NULL);
        return st;
    }
    states = sim_driver_states(who, s->stage_asked);
    st = sim_set_power_stage(s->sim, states);
    /* A recording plays a controller of the user's own back from what it
     * asked; the built-in ones drive again, as they drove. */
    if (st == SIM_OK && (who->cls->arg == NULL || s->script == NULL)) {
        st = sim_driver_create(who, s->sim, states, &d, &s->fault);
    }
    if (st != SIM_OK) {
        /* Leave the wheel where it was, on its own stage; if even that
         * cannot be, the drive cannot go on. */
        if (sim_set_power_stage(s->sim, s->states) != SIM_OK) {
            s->failed = SIM_ENOMEM;
            s->ended = true;
        }
        return st;
    }
    sim_driver_free(s->driver);
    s->driver = d;
    s->who = *who;
    s->states = states;
    s->played = (struct sim_command){ 0, 0.0, 0.0, -1 };
    e = log_event(s, EVENT_DRIVER, who->variant, who->cls);
    if (e != NULL)
        e->source = who->source;
    describe_driver(s);
    return SIM_OK;
}

enum sim_status session_drive_as_run(struct session *s, const struct sim_driver_spec *who,
                                     int states)
{
    s->stage_asked = states;
    if (who->cls != NULL)
        return session_set_driver(s, who);
    s->schedule_drives = true;
    return SIM_OK;
}

/* Nobody's name: the schedule's, or yours. */
static const char *nobody(const struct session *s)
{
    return s->schedule_drives ? "schedule" : "you";
}

const char *session_driver_name(const struct session *s)
{
    return s->who.cls != NULL ? s->who_name : nobody(s);
}

bool session_controlled(const struct session *s)
{
    return s->who.cls != NULL || s->schedule_drives;
}

/* Is the pedal yours to move: you drive, nothing plays back, the drive
 * goes on (a pedal moved after its end would be an event past it)? */
static bool at_the_pedal(const struct session *s)
{
    return s->who.cls == NULL && !s->schedule_drives && s->script == NULL && !s->ended;
}

bool session_pedal_move(struct session *s, int notches)
{
    int top = session_pedal_notches(s), p;

    if (!at_the_pedal(s))
        return false;
    p = s->pedal + notches;
    pedal_to(s, p > top ? top : p < -PEDAL_BRAKE_NOTCHES ? -PEDAL_BRAKE_NOTCHES : p);
    return true;
}

bool session_pedal_set(struct session *s, double fraction)
{
    int top = session_pedal_notches(s);

    if (!at_the_pedal(s))
        return false;
    pedal_to(s, (int)lround(fmax(0.0, fmin(fraction, 1.0)) * top));
    return true;
}

bool session_pedal_digit(struct session *s, int digit)
{
    bool stepped = sim_stage_steps(sim_get_config(s->sim)) > 0;
    int top = session_pedal_notches(s);

    if (!at_the_pedal(s))
        return false;
    if (stepped && top <= 9)
        pedal_to(s, digit < top ? digit : top);
    else if (stepped)
        pedal_to(s, (int)lround(digit / 9.0 * top));
    else
        pedal_to(s, (int)lround(digit / 10.0 * top));
    return true;
}

bool session_brake(struct session *s, bool full)
{
    if (!at_the_pedal(s))
        return false;
    if (full)
        pedal_to(s, -PEDAL_BRAKE_NOTCHES);
    else if (s->pedal >= 0)
        pedal_to(s, -1);   /* the foot goes from the accelerator to the brake */
    else if (s->pedal > -PEDAL_BRAKE_NOTCHES)
        pedal_to(s, s->pedal - 1);
    return true;
}

static void clutch_to(struct session *s, int clutch)
{
    s->clutch = clutch;
    log_event(s, EVENT_CLUTCH, clutch, NULL);
}

bool session_clutch_toggle(struct session *s)
{
    if (!s->deck->hybrid.present || s->script != NULL || s->ended)
        return false;
    clutch_to(s, s->clutch < 0 ? !s->last.engine_engaged : !s->clutch);
    return true;
}

bool session_clutch_auto(struct session *s)
{
    if (!s->deck->hybrid.present || s->script != NULL || s->ended)
        return false;
    clutch_to(s, -1);
    return true;
}

enum sim_status session_apply(struct session *s, const struct session_event *e)
{
    switch (e->kind) {
    case EVENT_PEDAL:
        if (s->who.cls == NULL)
            pedal_to(s, e->a);
        return SIM_OK;
    case EVENT_COMMAND: {
        /* Kept again, so that a drive played back and carried on (a
         * journal recovered) still holds what the controller asked. */
        struct session_event *kept = log_event(s, EVENT_COMMAND, 0, NULL);

        if (kept != NULL)
            kept->cmd = e->cmd;
        s->played = e->cmd;
        return SIM_OK;
    }
    case EVENT_CLUTCH:
        if (s->deck->hybrid.present)
            clutch_to(s, e->a < 0 ? -1 : e->a != 0);
        return SIM_OK;
    case EVENT_DRIVER: {
        struct sim_driver_spec who = { .cls = e->driver, .variant = e->a, .source = e->source };

        return session_set_driver(s, &who);
    }
    }
    return SIM_EDECK;
}

double session_schedule_kmh(const struct session *s, double t)
{
    int passes = s->deck->schedule.repeat;

    /* Pass after pass the schedule starts again; after the last, rest. */
    if (passes > 0 && t > sim_schedule_duration(s->schedule) * passes)
        return 0.0;
    return sim_schedule_speed_kmh(s->schedule, fmax(t, 0.0));
}

void session_band(const struct session *s, double t, double *lower, double *upper)
{
    /* The schedule sampled across the window, judged as a trace is. */
    enum { N = 2 * BAND_SAMPLES + 1 };
    double ts[N], kmh[N];

    for (int k = 0; k < N; k++) {
        ts[k] = t + (k - BAND_SAMPLES) / (double)BAND_SAMPLES * SIM_TOLERANCE_WINDOW_S;
        kmh[k] = session_schedule_kmh(s, ts[k]);
    }
    sim_tolerance_band(ts, kmh, N, BAND_SAMPLES, lower, upper);
}

void session_update_quality(struct session *s)
{
    if (sim_get_quality(s->sim, &s->quality) == SIM_OK)
        s->quality_t = sim_time(s->sim);
}

/* The increments each stretch ran: the hand-overs' own, merged where the
 * same driver took the wheel again at once. */
int session_stretches(const struct session *s, struct session_stretch *out, int max)
{
    int n = 0;

    if (max < 1)
        return 0;
    out[n].from_s = 0.0;
    snprintf(out[n++].who, sizeof out[0].who, "%s", nobody(s));
    for (size_t i = 0; i < s->n_handovers; i++) {
        const struct session_event *e = &s->events[s->handovers[i]];
        struct session_stretch *st;
        struct sim_driver_spec who = { .cls = e->driver, .variant = e->a, .source = e->source };

        /* A hand-over at the same increment replaces the stretch before. */
        st = n > 0 && (long)lround(out[n - 1].from_s / s->dt) == e->k ? &out[n - 1]
             : n < max                                                ? &out[n++]
                                                                      : NULL;
        if (st == NULL)
            break;
        st->from_s = (double)e->k * s->dt;
        if (who.cls == NULL)
            snprintf(st->who, sizeof st->who, "%s", nobody(s));
        else
            sim_driver_describe(&who, st->who, sizeof st->who);
        if (st > out && strcmp(st[-1].who, st->who) == 0)
            n--;   /* the same driver again: one stretch */
    }
    return n;
}

int session_shares(const struct session *s, struct session_share *out, int max)
{
    struct session_stretch st[64];
    int ns = session_stretches(s, st, 64), n = 0;
    double total = (double)s->k * s->dt;

    for (int i = 0; i < ns; i++) {
        double to = i + 1 < ns ? st[i + 1].from_s : total, len = to - st[i].from_s;
        int k = 0;

        while (k < n && strcmp(out[k].who, st[i].who) != 0)
            k++;
        if (k == n) {
            if (n == max)
                continue;
            snprintf(out[n].who, sizeof out[n].who, "%s", st[i].who);
            out[n++].share = 0.0;
        }
        out[k].share += total > 0.0 ? len / total : (i == 0 ? 1.0 : 0.0);
    }
    /* Most first. */
    for (int i = 1; i < n; i++) {
        for (int j = i; j > 0 && out[j].share > out[j - 1].share; j--) {
            struct session_share t = out[j];

            out[j] = out[j - 1];
            out[j - 1] = t;
        }
    }
    return n;
}

int session_shares_text(const struct session *s, char *out, size_t n, size_t width)
{
    struct session_share sh[8];
    int k = session_shares(s, sh, 8);
    size_t used = 0;

    out[0] = '\0';
    for (int i = 0; i < k; i++) {
        char one[96];
        size_t len = (size_t)snprintf(one, sizeof one, "%s%s %.0f %%", i > 0 ? ", " : "",
                                      sh[i].who, 100.0 * sh[i].share);
        /* Room for this one, and for the "+N more" after it if others follow. */
        size_t more = i + 1 < k ? (size_t)snprintf(NULL, 0, ", +%d more", k - i - 1) : 0;

        if (i > 0 && used + len + more > width) {
            snprintf(out + used, n - used, ", +%d more", k - i);
            break;
        }
        used += (size_t)snprintf(out + used, n - used, "%s", one);
        if (used >= n)
            break;
    }
    return k;
}

void session_owner(const struct session *s, char *out, size_t n)
{
    struct session_share sh[16];
    int k = session_shares(s, sh, 16);

    if (k == 0 || (strcmp(sh[0].who, "you") == 0 && sh[0].share >= SESSION_YOURS))
        snprintf(out, n, "you");
    else if (strcmp(sh[0].who, "you") == 0)
        snprintf(out, n, "you (%.0f %%)", 100.0 * sh[0].share);
    else
        snprintf(out, n, "%s", sh[0].who);
}
