/*
 * status.c - the status and title lines' words (status.h).
 */
#include <stdio.h>
#include <string.h>

#include "session.h"
#include "sim.h"
#include "status.h"

void status_vsay(struct status *st, double now, const char *fmt, va_list ap)
{
    vsnprintf(st->text, sizeof st->text, fmt, ap);
    st->until = now + STATUS_SHOW_S;
}

void status_say(struct status *st, double now, const char *fmt, ...)
{
    va_list ap;

    va_start(ap, fmt);
    status_vsay(st, now, fmt, ap);
    va_end(ap);
}

void status_hold(struct status *st, double now, double seconds)
{
    st->until = now + seconds;
}

void status_clear(struct status *st)
{
    st->text[0] = '\0';
}

const char *status_showing(const struct status *st, double now)
{
    return st->text[0] != '\0' && now < st->until ? st->text : NULL;
}

const char *status_schedule_label(const char *name)
{
    return strcmp(name, "udds") == 0 ? "FUDS" : name;
}

/* Each end the core names, and no default: a new one without its words is
 * a warning (-Wswitch). */
const char *status_end_reason(const struct session *s)
{
    if (s->failed != SIM_OK)
        return "Stopped: the simulation failed";
    if (s->stopped)
        return "The recording stops here, where the drive was saved";
    switch (s->totals.end) {
    case SIM_END_BATTERY:
        return "The battery is exhausted";
    case SIM_END_NO_DRAIN:
        return "Stopped: a pass drew no charge";
    case SIM_END_PASS_LIMIT:
        return "Stopped at the pass limit";
    case SIM_RUNNING:
    case SIM_END_SCHEDULE:
        break;
    }
    return "The schedule is done";
}
