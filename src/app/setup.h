/*
 * setup.h - what `evsim run`, `evsim design` and the dashboard share: reading
 * a deck (INI or 1983 card deck), the overrides of the command line, and the
 * schedule the run is driven over.
 */
#ifndef EVSIM_SETUP_H
#define EVSIM_SETUP_H

#include <stdbool.h>
#include <stddef.h>

#include "deckfile.h"
#include "options.h"
#include "program.h"

struct fail;
struct scenario;

#define SETUP_MAX_ARGS 32
#define SETUP_MAX_SETS 16

/* The command-line overrides every run takes. */
struct run_options {
    const char *deck;            /* path, or NULL for the built-in reference deck */
    bool card;                   /* --card: read an original 1983 card deck */
    bool compat_given;
    enum sim_compat compat;      /* --compat */
    const char *schedule;        /* --schedule NAME|FILE, or NULL */
    bool repeat_given;
    int repeat;                  /* --repeat N|until-empty (0) */
    double step_s;               /* --step SECONDS, or 0 for the deck's */
    struct sim_driver_spec driver;   /* --controller: cls NULL if not given */
    double controller_timeout_s;     /* --controller-timeout, or 0 for PROGRAM_TIMEOUT_S */
    bool session_stages;             /* the dashboard: each driver fits its stage as it takes the
                                        wheel, so the deck keeps its own */
    int states;                  /* --states 3|6|256, or SIM_STAGE_DECK */
    /* Disturbances (report ch. V). */
    bool grade_given, wind_given, gust_given, hill_given;
    double grade_pct, wind_kmh, gust_kmh, gust_period_s;
    double hill_start_km, hill_length_km, hill_pct;
    /* --set SECTION.KEY=VALUE, in order; --motor-kw and --battery-kg (0: the deck's). */
    const char *sets[SETUP_MAX_SETS];
    int nsets;
    double motor_kw, battery_kg;
    /* The options as given, for a recording of the run (--card left out),
     * each by its whole name. */
    const char *args[SETUP_MAX_ARGS];
    char names[SETUP_MAX_ARGS][24];
    int nargs;
    /* A replay's deck and schedule, from the recording rather than files. */
    const char *deck_text;       /* with deck as its name */
    size_t deck_len;
    const struct sim_schedule *schedule_given;
    /* The recording they are from (its path, for messages, and the evsim
     * that made it), or NULL: a replay opens no file and no program that a
     * recording names. */
    const char *recording;
    const char *recording_version;
    int deck_line;               /* the recording's line before the deck's first */
    /* Where the lines a controller of the user's own prints go, each
     * "SOURCE: LINE" (NULL: nowhere): the front end's to print. */
    void (*say)(void *ctx, const char *text);
    void *say_ctx;
};

/* A configuration ready to run. */
struct run_setup {
    struct loaded_deck deck;     /* deck.cfg: with the overrides and the power stage applied */
    struct sim_config read;      /* the deck as read, with its --set keys and nothing else */
    struct sim_schedule *schedule;
    double dt;                   /* the increment to run at */
    bool from_card;
    struct sim_driver_spec driver;   /* who decides the commands (forward-facing); cls NULL:
                                        the schedule itself (backward-facing) */
    int states;                  /* the power stage the driver works */
    /* A controller of the user's own: the script's text (driver.text), and
     * the host that serves it, its lines to stderr. */
    char *controller_text;
    struct sim_driver_host host;
    struct program_service service;
    void (*say)(void *ctx, const char *text);   /* run_options' */
    void *say_ctx;
};

/* The options every run takes: how to read the deck (--card, --compat),
 * who drives (--controller and its timeout), and what to run it with (the
 * schedule, the power stage, the disturbances). */
extern const struct option_def setup_deck_options[];
extern const struct option_def setup_driver_options[];
extern const struct option_def setup_run_options[];
/* --motor-kw and --battery-kg: the vehicle resized as the design option does. */
extern const struct option_def setup_size_options[];

/* Take one of them (an option_group's function; ctx is a run_options):
 * 0, or EXIT_BAD_INPUT with what is wrong with the value in *why. */
int setup_take(void *ctx, int id, const char *value, struct fail *why);

/* Read the deck and the schedule with the overrides applied: 0; or
 * EXIT_BAD_INPUT or 1 with every problem in *why, and nothing to free. */
int setup_load(const struct run_options *o, struct run_setup *out, struct fail *why);
void setup_free(struct run_setup *s);

/* The one run (scenario.h) of a setup: its deck, schedule, increment,
 * driver and stage, its drive quality judged. */
void setup_scenario(const struct run_setup *setup, struct scenario *sc);

/* What setup_load does to the deck as read (cfg, setup->read) with the
 * rest of the options: --compat, --repeat and the disturbances, the sizes,
 * the power stage and the increment; the stage to *states and the
 * increment to *dt.  A sweep makes each of its designs so, in threads.
 * 0, or EXIT_BAD_INPUT with the problem in *why. */
int setup_shape(const struct run_options *o, struct sim_config *cfg, int *states, double *dt,
                struct fail *why);

/* The option of o that setup_shape lets decide a deck key's value v
 * ("--repeat" for schedule.repeat, "--controller" for a time_step_s above
 * a driver's 1/8 s), or NULL when the key keeps v. */
const char *setup_overridden(const struct run_options *o, const char *sec, const char *key,
                             double v);

/* "SECTION.KEY=VALUE" (--set) or "SECTION.KEY=A:B:STEP" (--vary): the
 * section and the key into sec and key, *value after the '='.  False if it
 * is not of that form or a name is too long. */
bool setup_split_key(const char *arg, char *sec, size_t nsec, char *key, size_t nkey,
                     const char **value);

/* Set a key of cfg (setup_split_key's parts) as --set does: 0, or
 * EXIT_BAD_INPUT with the problem, after opt ("--set motor.type=shunt"),
 * in *why. */
int setup_set_key(struct sim_config *cfg, const char *opt, const char *sec, const char *key,
                  const char *value, struct fail *why);

/* A schedule named on the command line: udds, fuds, hwfet, us06, j227a-b/c/d,
 * cruise:KMH; anything else is a file.  Fills ref; false for a file. */
bool setup_schedule_name(const char *arg, struct sim_schedule_ref *ref);

#endif
