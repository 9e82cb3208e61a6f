/*
 * recorder.c - recordings for the front ends (recorder.h).
 */
#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "build-config.h"
#include "cli.h"
#include "deckfile.h"
#include "fail.h"
#include "recorder.h"
#include "savefile.h"
#include "scenario.h"
#include "setup.h"

#define RECORDING_MAX_BYTES (64u << 20)

int recorder_begin(struct recording *r, enum recording_kind kind, const struct run_setup *setup,
                   int argc, const char *const *argv, struct fail *why)
{
    const struct sim_schedule *sc = setup->schedule;

    memset(r, 0, sizeof *r);
    r->format = 1;
    r->kind = kind;
    r->dt = setup->dt;
    snprintf(r->deck_name, sizeof r->deck_name, "%s", setup->deck.name);
    r->deck_text = malloc(setup->deck.len + 1);
    if (r->deck_text == NULL)
        goto nomem;
    memcpy(r->deck_text, setup->deck.text, setup->deck.len);
    r->deck_text[setup->deck.len] = '\0';
    r->deck_len = setup->deck.len;
    for (int i = 0; i < argc && r->argc < RECORDING_MAX_OPTIONS; i++) {
        r->argv[r->argc] = strdup(argv[i]);
        if (r->argv[r->argc] == NULL)
            goto nomem;
        r->argc++;
    }
    /* A Lua controller's script goes in for reference: a replay plays its
     * commands back. */
    if (setup->driver.cls != NULL && setup->driver.cls->arg != NULL) {
        r->format = 2;
        if (setup->driver.text != NULL) {
            r->script_text = malloc(setup->driver.len + 1);
            if (r->script_text == NULL)
                goto nomem;
            memcpy(r->script_text, setup->driver.text, setup->driver.len);
            r->script_text[setup->driver.len] = '\0';
            r->script_len = setup->driver.len;
            snprintf(r->script_name, sizeof r->script_name, "%s", setup->driver.source);
        }
    }
    /* A schedule read from a file goes in whole, so that the recording
     * stands alone; the others the deck and options name. */
    if (setup->deck.cfg.schedule.cycle == SIM_CYCLE_FILE && !setup->from_card) {
        size_t n = sim_schedule_count(sc);

        r->point_t = malloc(n * sizeof *r->point_t);
        r->point_kmh = malloc(n * sizeof *r->point_kmh);
        if (r->point_t == NULL || r->point_kmh == NULL)
            goto nomem;
        for (size_t i = 0; i < n; i++) {
            r->point_t[i] = sim_schedule_time(sc, i);
            r->point_kmh[i] = sim_schedule_point_kmh(sc, i);
        }
        r->points = n;
        snprintf(r->schedule_name, sizeof r->schedule_name, "%s", sim_schedule_name(sc));
    }
    return 0;
nomem:
    recording_free(r);
    return fail_add(why, 1, "", "out of memory making the recording");
}

int recorder_take_events(struct recording *r, const struct session_event *events, size_t n,
                         struct fail *why)
{
    struct session_event *ev = malloc((n ? n : 1) * sizeof *ev);

    if (ev == NULL)
        return fail_add(why, 1, "", "out of memory making the recording");
    memcpy(ev, events, n * sizeof *ev);
    free(r->events);
    r->events = ev;
    r->n_events = n;
    return 0;
}

int recorder_take_script(struct recording *r, const struct recording *from, struct fail *why)
{
    if (r->script_text != NULL || from == NULL || from->script_text == NULL)
        return 0;
    r->script_text = malloc(from->script_len + 1);
    if (r->script_text == NULL)
        return fail_add(why, 1, "", "out of memory making the recording");
    memcpy(r->script_text, from->script_text, from->script_len + 1);
    r->script_len = from->script_len;
    snprintf(r->script_name, sizeof r->script_name, "%s", from->script_name);
    r->format = 2;
    return 0;
}

int recorder_take_session(struct recording *r, const struct session *s, struct fail *why)
{
    if (s->events_failed)
        return fail_add(why, 1, "", "out of memory: the drive's commands were not all kept");
    if (recorder_take_events(r, s->events, s->n_events, why) != 0)
        return 1;
    r->has_result = false;
    r->stopped = false;
    /* A drive saved before its end says where it stopped: a replay ends
     * there, not driving on with its last pedal. */
    if (s->failed == SIM_OK && (s->ended || s->k > 0)) {
        recording_set_result(r, s->k, &s->totals, s->trace_hash);
        r->stopped = !s->ended || s->stopped;
    }
    return 0;
}

/* Is r played from its commands (a drive's, or those a controller of the
 * user's own gave in a run), rather than driven again by its driver? */
static bool played_from_commands(const struct recording *r)
{
    return r->kind == RECORDING_DRIVE || r->n_events > 0;
}

/* Where a drive saved before its end stops: its increments, or 0. */
static long stop_of(const struct recording *r)
{
    return r->stopped && r->has_result ? r->result.increments : 0;
}

enum sim_status recorder_play(struct session *s, const struct recording *r,
                              const struct run_setup *setup)
{
    /* A run drives on the stage it asked for, whoever the commands are
     * from; a drive's drivers fit their own as they take the wheel. */
    if (r->kind == RECORDING_RUN)
        s->stage_asked = setup->states;
    if (!played_from_commands(r))
        return session_drive_as_run(s, &setup->driver, setup->states);
    session_play(s, r->events, r->n_events);
    s->script_stop = stop_of(r);
    return SIM_OK;
}

void recorder_scenario(const struct recording *r, const struct run_setup *setup,
                       struct scenario *sc)
{
    setup_scenario(setup, sc);
    if (played_from_commands(r)) {
        sc->replay = true;
        sc->play = r->events;
        sc->n_play = r->n_events;
        sc->play_stop = stop_of(r);
    }
}

int recorder_save(const struct recording *r, const char *path, const char **why)
{
    struct savefile sf;

    if (savefile_open(&sf, path, why) != 0)
        return -1;
    /* The write's own reason (a full disk: "No space left on device"), as
     * the commit gives it for the last of the buffer. */
    errno = 0;
    if (recording_write(sf.f, r) != 0) {
        *why = errno != 0 ? strerror(errno) : "a write failed";
        savefile_abort(&sf);
        return -1;
    }
    return savefile_commit(&sf, why);
}

int recorder_load(const char *path, struct recording *r, struct fail *why)
{
    const char *err;
    size_t len;
    char *text = deckfile_read(path, RECORDING_MAX_BYTES, &len, &err);

    if (text == NULL)
        return fail_add(why, EXIT_BAD_INPUT, path, "cannot read the recording: %s", err);
    if (recording_parse(text, len, path, r, why) != 0) {
        free(text);
        return EXIT_BAD_INPUT;
    }
    free(text);
    return 0;
}

int recorder_setup(const struct recording *r, struct run_setup *out, struct fail *why)
{
    const char *file = r->file[0] != '\0' ? r->file : r->deck_name;
    struct run_options o;
    struct sim_schedule *sc = NULL;
    const struct option_group groups[] = {
        { setup_deck_options, setup_take, &o },
        { setup_driver_options, setup_take, &o },
        { setup_run_options, setup_take, &o },
        { setup_size_options, setup_take, &o },
    };
    char *argv[RECORDING_MAX_OPTIONS + 1];
    char what[] = "the recording's options";
    int rc, first;

    memset(&o, 0, sizeof o);
    argv[0] = what;
    memcpy(argv + 1, r->argv, (size_t)r->argc * sizeof argv[0]);
    rc = options_parse(what, NULL, r->argc + 1, argv, groups, sizeof groups / sizeof groups[0],
                       &first, why);
    if (rc == 0 && first < r->argc + 1)
        rc = fail_add(why, EXIT_BAD_INPUT, "",
                      "%s: the recording's option '%s' is not one this evsim knows", file,
                      argv[first]);
    if (rc != 0)
        return fail_add(why, rc == OPTIONS_HELP ? EXIT_BAD_INPUT : rc, "",
                        "%s: its options (above) are refused by this evsim (%s; the recording was "
                        "made by evsim %s)",
                        file, PACKAGE_VERSION, r->version);
    /* A recording plays from what it holds: never a file or program it names. */
    if (o.driver.cls != NULL && o.driver.cls->arg != NULL)
        return fail_add(why, EXIT_BAD_INPUT, "",
                        "%s: the recording's options name a controller of the user's own "
                        "(--controller %s:%s); a recording holds what it asked instead",
                        file, o.driver.cls->name, o.driver.source);
    if (r->points > 0
        && sim_schedule_from_points(r->point_t, r->point_kmh, r->points, r->schedule_name, &sc)
               != SIM_OK)
        return fail_add(why, EXIT_BAD_INPUT, "",
                        "%s: the recording's schedule is not one (times from 0 rising to at "
                        "most %g s, speeds from 0 to %g km/h, at most %d points)",
                        file, SIM_SCHEDULE_MAX_S, SIM_SCHEDULE_MAX_KMH, SIM_SCHEDULE_MAX_POINTS);
    o.recording = file;
    o.recording_version = r->version;
    o.deck_line = r->deck_line;
    o.deck = r->deck_name;
    o.deck_text = r->deck_text;
    o.deck_len = r->deck_len;
    o.schedule_given = sc;
    /* The step is the recording's, whatever the deck says. */
    o.step_s = r->dt;
    rc = setup_load(&o, out, why);
    sim_schedule_free(sc);
    return rc;
}
