/*
 * terminal.h - the terminal the dashboard runs on: curses started, and the
 * terminal always given back as it was - on quit, on SIGINT, SIGTERM and
 * SIGHUP (which end the drive in order), and on a crash (which puts the
 * terminal back before dying of it).  SIGTSTP/SIGCONT and SIGWINCH are
 * curses' own.
 */
#ifndef EVSIM_UI_TERMINAL_H
#define EVSIM_UI_TERMINAL_H

#include <stdbool.h>

/* Are stdin and stdout a terminal? */
bool term_is_tty(void);

/* Why the dashboard cannot draw on this terminal (TERM unset, unknown, or
 * without cursor addressing, as TERM=dumb), or NULL if it can. */
const char *term_cannot_draw(void);

/* Start curses; false (after a message naming the problem) if the terminal
 * cannot be used. */
bool term_open(void);
void term_close(void);

/* A signal that asked the dashboard to stop (SIGINT, SIGTERM, SIGHUP), or 0. */
int term_stop_signal(void);

/* After term_close(): end the process by that signal, as it asked. */
void term_die_of(int sig);

#endif
