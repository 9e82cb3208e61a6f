/*
 * dash_wheel.c - who has the wheel: you, one of the core's drivers (each
 * class's key hands it the wheel, again for its next variant), or a
 * controller of your own, which the dashboard serves and whose printing it
 * puts on the status line.
 */
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "dash.h"
#include "program.h"
#include "session.h"
#include "setup.h"
#include "sim.h"
#include "status.h"

/* What your controller prints goes to the status line, after its file's
 * name (not its whole path, which would leave the line no room). */
static void say_yours(void *ctx, const char *line)
{
    struct dash *d = ctx;
    const char *slash = strrchr(d->service.name, '/');

    dash_say(d, "%s: %s", slash != NULL ? slash + 1 : d->service.name, line);
}

/* Your controller, served by the dashboard. */
static void serve_yours(struct dash *d, const struct dash_options *o)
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

void dash_wheel_begin(struct dash *d, const struct dash_options *o)
{
    serve_yours(d, o);
    /* Each class's key goes on from its first variant, or from the one the
     * command line gave. */
    for (size_t i = 0; i < DASH_DRIVER_CLASSES && sim_driver_class_at(i) != NULL; i++) {
        const struct sim_driver_class *c = sim_driver_class_at(i);

        d->last_variant[i] = c == o->driver.cls ? o->driver.variant : c->shown[0];
    }
}

static void hand_over(struct dash *d, const struct sim_driver_spec *who)
{
    struct session *s = &d->drive;
    enum sim_status st = session_set_driver(s, who);
    const struct sim_driver_class *c = who->cls;

    if (st == SIM_EDRIVER) {
        dash_wheel_fault(d, true);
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

void dash_wheel_fault(struct dash *d, bool taking)
{
    struct session *s = &d->drive;

    if (s->fault.kind == SIM_FAULT_NONE)
        return;
    snprintf(d->fault.text, sizeof d->fault.text, "%s", s->fault.text);
    d->fault.taking = taking;
    s->fault.kind = SIM_FAULT_NONE;
    status_clear(&d->status);
    d->overlay = OVERLAY_FAULT;
}

void dash_wheel_take(struct dash *d)
{
    if (session_controlled(&d->drive))
        hand_over(d, &(struct sim_driver_spec){ .cls = NULL });
    else
        dash_say(d, "you have the wheel already");
}

/* A driver's key: its last variant if another drives, the next shown one
 * if it drives already. */
void dash_wheel_key(struct dash *d, size_t index)
{
    const struct sim_driver_class *c;
    struct sim_driver_spec who;
    int k = 0;

    /* The classes the dashboard keeps a variant for. */
    if (index >= DASH_DRIVER_CLASSES)
        return;
    c = sim_driver_class_at(index);
    who = (struct sim_driver_spec){ .cls = c, .variant = c->shown[0] };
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
