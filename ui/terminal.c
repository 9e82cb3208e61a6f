/*
 * terminal.c - starting curses and always putting the terminal back (terminal.h).
 */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <termios.h>
#include <unistd.h>

#include <curses.h>
#include <term.h>

#include "terminal.h"

static volatile sig_atomic_t stop_signal;
static struct termios saved_tios;
static bool have_tios;
/* What a crash writes to put the screen back: leave the alternate screen,
 * show the cursor, plain attributes.  Made ready before anything can crash. */
static char reset_seq[256];
static size_t reset_len;
static SCREEN *screen;

/* A SIGPIPE from outside stops the drive as a SIGTERM does (the pipes to a
 * controller of the user's own take theirs without it, program.c). */
static const int stop_signals[] = { SIGINT, SIGTERM, SIGHUP, SIGPIPE };
static const int crash_signals[] = { SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGQUIT };
/* A stack of its own for the crash handler, so that even a stack overflow
 * puts the terminal back. */
static char crash_stack[64 * 1024];

bool term_is_tty(void)
{
    return isatty(STDIN_FILENO) && isatty(STDOUT_FILENO);
}

const char *term_cannot_draw(void)
{
    static char why[200];
    const char *term = getenv("TERM");
    TERMINAL *saved = cur_term, *probe;
    int err = 0;
    char *cup;

    if (term == NULL || term[0] == '\0')
        return "TERM is not set";
    if (setupterm(NULL, STDOUT_FILENO, &err) != OK || err <= 0) {
        snprintf(why, sizeof why, "the terminal type '%s' is not one this system describes", term);
        set_curterm(saved);
        return why;
    }
    probe = cur_term;
    cup = tigetstr("cup");
    if (cup == NULL || cup == (char *)-1) {
        snprintf(why, sizeof why, "the terminal type '%s' cannot move the cursor", term);
        del_curterm(probe);
        set_curterm(saved);
        return why;
    }
    del_curterm(probe);
    set_curterm(saved);
    return NULL;
}

static void on_stop(int sig)
{
    stop_signal = sig;
}

/* Only async-signal-safe calls: the saved modes and the prepared bytes. */
static void on_crash(int sig)
{
    if (have_tios)
        tcsetattr(STDIN_FILENO, TCSANOW, &saved_tios);
    if (reset_len > 0 && write(STDOUT_FILENO, reset_seq, reset_len) < 0)
        reset_len = 0;
    signal(sig, SIG_DFL);
    raise(sig);
}

static void add_cap(const char *name)
{
    char *s = tigetstr(name);
    size_t n;

    if (s == NULL || s == (char *)-1)
        return;
    n = strlen(s);
    if (reset_len + n < sizeof reset_seq) {
        memcpy(reset_seq + reset_len, s, n);
        reset_len += n;
    }
}

static void handle(const int *sigs, size_t n, void (*fn)(int), int flags)
{
    struct sigaction sa;

    memset(&sa, 0, sizeof sa);
    sa.sa_handler = fn;
    sa.sa_flags = flags;
    sigemptyset(&sa.sa_mask);
    /* No SA_RESTART: the wait for input returns, and the loop sees it. */
    for (size_t i = 0; i < n; i++)
        sigaction(sigs[i], &sa, NULL);
}

bool term_open(void)
{
    const char *term = getenv("TERM");

    have_tios = tcgetattr(STDIN_FILENO, &saved_tios) == 0;
    /* Ours before curses starts, so curses leaves them to us. */
    handle(stop_signals, sizeof stop_signals / sizeof stop_signals[0], on_stop, 0);
    screen = newterm(NULL, stdout, stdin);
    if (screen == NULL) {
        fprintf(stderr, "evsim: cannot drive the terminal type '%s'; set TERM, or use 'evsim run'\n",
                term != NULL ? term : "");
        return false;
    }
    set_term(screen);
    add_cap("sgr0");
    add_cap("op");
    add_cap("cnorm");
    add_cap("rmkx");
    add_cap("rmcup");
    {
        stack_t ss = { .ss_sp = crash_stack, .ss_size = sizeof crash_stack, .ss_flags = 0 };
        /* Without a stack of its own the handler still runs, but not after a
         * stack overflow. */
        int on_stack = sigaltstack(&ss, NULL) == 0 ? SA_ONSTACK : 0;

        handle(crash_signals, sizeof crash_signals / sizeof crash_signals[0], on_crash,
               on_stack | SA_RESETHAND);
    }
    cbreak();
    noecho();
    nonl();
    keypad(stdscr, TRUE);
    nodelay(stdscr, TRUE);
    set_escdelay(25);
    curs_set(0);
    return true;
}

void term_close(void)
{
    if (screen == NULL)
        return;
    endwin();
    delscreen(screen);
    screen = NULL;
    for (size_t i = 0; i < sizeof crash_signals / sizeof crash_signals[0]; i++)
        signal(crash_signals[i], SIG_DFL);
}

int term_stop_signal(void)
{
    return stop_signal;
}

void term_die_of(int sig)
{
    for (size_t i = 0; i < sizeof stop_signals / sizeof stop_signals[0]; i++)
        signal(stop_signals[i], SIG_DFL);
    raise(sig);
    exit(128 + sig);
}
