/*
 * say.h - what the commands print on stderr: a fail record of the app
 * layer's, line by line, and their own errors, each "evsim: ..." unless it
 * belongs to a file ("deck.ini:12: [motor] type: ...").
 */
#ifndef EVSIM_SAY_H
#define EVSIM_SAY_H

struct fail;

/* Every line of f to stderr; f's status (1 if f failed without saying). */
int say_fail(const struct fail *f);

/* "evsim: " and the message to stderr. */
void say_error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

/* A line a controller of the user's own printed ("pi.lua: ..."), to stderr:
 * a run_options' say. */
void say_line(void *ctx, const char *text);

#endif
