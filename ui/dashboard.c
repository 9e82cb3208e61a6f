/*
 * dashboard.c - the dashboard's loop: read every key that is waiting (the
 * input turns each into an action), run the simulation for the wall time
 * that has passed at the chosen rate, draw a frame, and wait for the next
 * frame or a key, whichever comes first.  A key is drawn at once; the
 * simulation never holds a frame up (at the fastest rate it gets a fixed
 * share of each frame).  And dashboard_run: the drive set up, the loop
 * run, and everything put back as it was.
 */
#include <errno.h>
#include <langinfo.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

#include <curses.h>

#include "dash.h"
#include "dashboard.h"
#include "frame.h"
#include "journal.h"
#include "layout.h"
#include "recorder.h"
#include "session.h"
#include "sim.h"
#include "status.h"
#include "terminal.h"
#include "theme.h"
#include "views.h"

#define FRAME_S 0.04                 /* 25 frames a second */
#define QUALITY_EVERY_S 1.0          /* drive quality brought up to date this often */
#define HELD_WAIT_MS 250             /* waiting for a key while held: still see signals */

/* The help scrolls within what does not fit of it. */
static void fit_help(struct dash *d)
{
    int over = view_help_overflow(d->rows);

    d->help_more = over > 0;
    if (!d->help_more)
        d->help_top = 0;
    else if (d->help_top > over)
        d->help_top = over;
}

/* The layout for the screen as it is now; a q pressed on a small screen is
 * not owed to a later one. */
static void fit_screen(struct dash *d)
{
    int rows, cols;

    getmaxyx(stdscr, rows, cols);
    if (rows != d->rows || cols != d->cols) {
        d->rows = rows;
        d->cols = cols;
        layout_compute(cols, rows, &d->layout);
    }
    if (d->layout.too_small)
        return;
    d->quit_armed = false;
    if (d->overlay == OVERLAY_HELP)
        fit_help(d);
}

/* A frame: the state made ready for it (the screen measured, a replay's
 * whole recording played if the picture needs it), then drawn from it. */
static void draw(struct dash *d, struct views *v)
{
    struct dash_frame f;

    fit_screen(d);
    dash_whole_ready(d);
    frame_fill(&f, d);
    views_draw(&f, v);
}

/* How long to wait for a key: until the next frame while the car runs or a
 * message is up, else until something happens. */
static int wait_ms(const struct dash *d, double next_frame)
{
    double until = next_frame;

    if (dash_pace_held(d)) {
        if (status_showing(&d->status, d->now) == NULL)
            return HELD_WAIT_MS;
        until = fmin(d->status.until, d->now + HELD_WAIT_MS / 1000.0);
    }
    return (int)fmax(0.0, ceil((until - dash_pace_clock()) * 1000.0));
}

/* What --stats reports on the way out: the budget's figures. */
struct loop_stats {
    double start;
    long frames;
    double key_to_screen_max;        /* from reading a key to the frame showing it, s */
    double ended_after;              /* wall time to the drive's end, or 0 */
};

static int loop(struct dash *d, struct views *v, struct loop_stats *st)
{
    double last = dash_pace_clock(), next_frame = last, quality_at = last;
    bool quit = false;
    struct pollfd in = { STDIN_FILENO, POLLIN, 0 };

    st->start = last;
    while (!quit && term_stop_signal() == 0) {
        int ch;
        bool keyed = false;
        double woke = dash_pace_clock();

        d->now = woke;
        while (!quit && (ch = getch()) != ERR) {
            quit = dash_input_key(d, ch);
            keyed = true;
        }
        if (quit)
            break;
        d->now = dash_pace_clock();
        if (!dash_pace_held(d))
            dash_pace_advance(d, d->now - last);
        last = d->now;
        if (d->drive.ended && st->ended_after == 0.0)
            st->ended_after = d->now - st->start;
        dash_journal_note(d);
        if (d->now - quality_at >= QUALITY_EVERY_S && !d->drive.ended) {
            session_update_quality(&d->drive);
            quality_at = d->now;
        }
        if (keyed || d->now >= next_frame || dash_pace_held(d)) {
            draw(d, v);
            st->frames++;
            next_frame = d->now + FRAME_S;
            if (keyed)
                st->key_to_screen_max = fmax(st->key_to_screen_max, dash_pace_clock() - woke);
        }
        if (poll(&in, 1, wait_ms(d, next_frame)) < 0 && errno != EINTR)
            break;
        /* The terminal has gone: as good as a hang-up. */
        if ((in.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0)
            return SIGHUP;
    }
    return term_stop_signal();
}

static void print_stats(const struct loop_stats *st)
{
    struct rusage ru;
    double wall = dash_pace_clock() - st->start, cpu;

    getrusage(RUSAGE_SELF, &ru);
    cpu = (double)ru.ru_utime.tv_sec + (double)ru.ru_utime.tv_usec * 1e-6
          + (double)ru.ru_stime.tv_sec + (double)ru.ru_stime.tv_usec * 1e-6;
    fprintf(stderr, "evsim: dashboard: %.1f s, %ld frames (%.1f a second), CPU %.2f s "
                    "(%.2f %% of a core), key to screen at most %.1f ms",
            wall, st->frames, wall > 0.0 ? (double)st->frames / wall : 0.0, cpu,
            wall > 0.0 ? 100.0 * cpu / wall : 0.0, st->key_to_screen_max * 1e3);
    if (st->ended_after > 0.0)
        fprintf(stderr, ", the drive ended after %.2f s", st->ended_after);
    fputc('\n', stderr);
}

static bool locale_is_utf8(void)
{
    const char *cs = nl_langinfo(CODESET);

    return cs != NULL && (strcmp(cs, "UTF-8") == 0 || strcmp(cs, "utf8") == 0);
}

/* Can the dashboard run here?  If not, says why and what to use instead:
 * a replay's report, or a run's. */
static bool can_run_here(const struct dash_options *o)
{
    const char *instead = o->play != NULL ? "'evsim replay --batch FILE'" : "'evsim run'";
    const char *cannot;

    if (!term_is_tty()) {
        fprintf(stderr, "evsim: the dashboard needs a terminal; for a batch run use %s "
                        "(evsim --help lists the commands)\n",
                instead);
        return false;
    }
    if ((cannot = term_cannot_draw()) != NULL) {
        fprintf(stderr, "evsim: the dashboard cannot draw here: %s; run it in a terminal that "
                        "can (TERM=xterm-256color, say), or use %s\n",
                cannot, instead);
        return false;
    }
    return true;
}

/* The drive as the options start it: the deck over the schedule, whoever
 * they put at the wheel (a replay: the recording).  False (said) if it
 * cannot start. */
static bool begin_drive(struct dash *d, const struct sim_config *deck,
                        const struct sim_schedule *schedule, double dt, const char *deck_name,
                        const struct dash_options *o)
{
    enum sim_status st = session_start(&d->drive, deck, schedule, dt);

    /* A controller of yours fails into your hands, not out of the drive. */
    d->drive.forgiving = true;
    dash_wheel_begin(d, o);
    /* A replay: the recording drives, a run's own driver from its start. */
    if (st == SIM_OK && o->play != NULL)
        st = recorder_play(&d->drive, o->play, o->play_setup);
    if (st == SIM_OK && o->driver.cls != NULL)
        st = session_set_driver(&d->drive, d->yours.cls != NULL ? &d->yours : &o->driver);
    if (st == SIM_EDRIVER)
        st = SIM_OK;   /* said on the status line once the screen is up */
    if (st != SIM_OK) {
        fprintf(stderr, "evsim: %s: cannot start the drive (%s)\n", deck_name,
                st == SIM_ENOMEM ? "out of memory" : "a model failed");
        session_stop(&d->drive);
        return false;
    }
    d->opts = o;
    d->saved_events = -1;
    d->setup = o->setup;
    d->argc = o->argc;
    d->argv = o->argv;
    d->deck_name = deck_name;
    d->schedule_name = sim_schedule_name(schedule);
    d->rate = o->rate;
    d->paused = o->paused;
    d->unicode = !o->ascii && locale_is_utf8();
    return true;
}

/* The screen's first words: whose drive it is and the key to start with;
 * then a controller that failed as it took the wheel, a ghost, a drive to
 * recover. */
static void greet(struct dash *d, const struct dash_options *o)
{
    if (o->play != NULL)
        dash_say(d, "replaying %s", o->play_file);
    else if (!session_controlled(&d->drive))
        dash_say(d, "you drive: Up/k a notch of accelerator, space brakes, ? every key");
    else
        dash_say(d, "%s drives: m takes the wheel, ? shows every key",
                 session_driver_name(&d->drive));
    dash_pace_notice(d);
    if (o->ghost != NULL)
        dash_ghost_load(d, o->ghost);
    if (o->recover != NULL && o->play == NULL)
        d->overlay = OVERLAY_RECOVER;
}

/* The terminal given back: where the drive was saved said again (its
 * screen is gone), the journal put away, the figures if asked for. */
static void finish(struct dash *d, int sig, const struct loop_stats *stats)
{
    if (d->saved_path[0] != '\0')
        printf("evsim: the drive %s in %s ('evsim replay %s' plays it back)\n",
               dash_save_current(d) ? "is saved" : "as it was last saved is", d->saved_path,
               d->saved_path);
    /* Quit as asked, the journal has served; ended by a signal (a closed
     * terminal, a kill), it stays to be recovered next time. */
    dash_journal_close(d, sig == 0 || !d->drive.stepped);
    if (d->opts->stats)
        print_stats(stats);
}

int dashboard_run(const struct sim_config *deck, const struct sim_schedule *schedule,
                  double dt, const char *deck_name, const struct dash_options *o)
{
    struct dash d;
    struct views views;
    struct loop_stats stats = { 0.0, 0, 0.0, 0.0 };
    struct journal journal;
    int sig;

    if (!can_run_here(o))
        return 2;
    memset(&d, 0, sizeof d);
    memset(&views, 0, sizeof views);
    if (!begin_drive(&d, deck, schedule, dt, deck_name, o))
        return 1;
    if (!term_open()) {
        session_stop(&d.drive);
        return 2;
    }
    theme_init(theme_color_wanted(o->no_color));
    d.now = dash_pace_clock();
    memset(&journal, 0, sizeof journal);
    d.journal = &journal;
    dash_journal_begin(&d);
    greet(&d, o);
    sig = loop(&d, &views, &stats);
    term_close();
    finish(&d, sig, &stats);
    views_free(&views);
    dash_whole_free(&d);
    dash_ghost_free(&d);
    session_stop(&d.drive);
    if (sig != 0)
        term_die_of(sig);
    return 0;
}
