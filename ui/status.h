/*
 * status.h - the words of the status and title lines: a message that stays
 * up for a few seconds, the name the dashboard gives a schedule, and why a
 * drive ended.  A leaf: it calls nothing else of the dashboard's, so every
 * part of it may say things.
 */
#ifndef EVSIM_UI_STATUS_H
#define EVSIM_UI_STATUS_H

#include <stdarg.h>

#include "session.h"

#define STATUS_SHOW_S 4.0            /* how long a message stays up, s */

/* The status line's message and the wall time it goes at. */
struct status {
    char text[320];                  /* two status lines of 80 columns, and more */
    double until;                    /* wall clock, s */
};

/* A message, up from now (wall clock, s) for STATUS_SHOW_S. */
void status_say(struct status *st, double now, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
void status_vsay(struct status *st, double now, const char *fmt, va_list ap)
    __attribute__((format(printf, 3, 0)));
/* The message kept up for seconds from now instead (what needs reading). */
void status_hold(struct status *st, double now, double seconds);
/* No message (what was up is taken down). */
void status_clear(struct status *st);
/* The message up at now, or NULL. */
const char *status_showing(const struct status *st, double now);

/* The schedule's name as the dashboard shows it: the report calls the
 * EPA's urban schedule (udds) the FUDS. */
const char *status_schedule_label(const char *name);

/* Why the drive ended, as its whole picture is titled: "The schedule is
 * done", "The battery is exhausted", ... */
const char *status_end_reason(const struct session *s);

#endif
