/* setup.c - decks, card decks, overrides and schedules for the front ends. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#include "cli.h"
#include "deckfile.h"
#include "fail.h"
#include "options.h"
#include "scenario.h"
#include "setup.h"

#define SCHEDULE_MAX_BYTES (64u << 20)

/* "A:B" or "A:B:C" numbers. */
static int parse_tuple(const char *val, double *out, int most)
{
    char buf[128], *tok, *save = NULL;
    int n = 0;

    snprintf(buf, sizeof buf, "%s", val);
    for (tok = strtok_r(buf, ":", &save); tok != NULL; tok = strtok_r(NULL, ":", &save)) {
        if (n >= most || !cli_number(tok, &out[n]))
            return -1;
        n++;
    }
    return n;
}

/* The ids of the run options. */
enum run_opt {
    OPT_CARD, OPT_COMPAT, OPT_SCHEDULE, OPT_REPEAT, OPT_STEP, OPT_CONTROLLER, OPT_STATES,
    OPT_TIMEOUT, OPT_GRADE, OPT_WIND, OPT_GUST, OPT_HILL, OPT_SET, OPT_MOTOR_KW, OPT_BATTERY_KG
};

#define CONTROLLER_MAX_BYTES (1u << 20)   /* a script is a page or two; refuse a disk image */

const struct option_def setup_deck_options[] = {
    { "card", NULL, "read DECK as an original 1983 card deck (found by its content anyway)",
      OPT_CARD, NULL },
    { "compat", "1983|default", "follow the 1983 listing's arithmetic, or the report's physics",
      OPT_COMPAT, NULL },
    { NULL, NULL, NULL, 0, NULL },
};

const struct option_def setup_driver_options[] = {
    { "controller", "DRIVER", "who drives:", OPT_CONTROLLER, sim_driver_choices },
    { "controller-timeout", "SECONDS", "how long an exec: controller may take to answer (2)",
      OPT_TIMEOUT, NULL },
    { NULL, NULL, NULL, 0, NULL },
};

const struct option_def setup_run_options[] = {
    { "schedule", "NAME|FILE",
      "udds (fuds), hwfet, us06, j227a-b/c/d, wltc[-low|-medium|-high|-extra-high], cruise:KMH, "
      "or a file",
      OPT_SCHEDULE, NULL },
    { "repeat", "N|until-empty", "passes of the schedule, or until the battery is empty",
      OPT_REPEAT, NULL },
    { "step", "SECONDS", "the increment, 0.001 to 10 s", OPT_STEP, NULL },
    { "states", "3|6|256", "the driver's power stage (Table IV)", OPT_STATES, NULL },
    { "grade", "PCT", "a constant road grade, -30 to 30 %", OPT_GRADE, NULL },
    { "wind", "KMH", "a constant head wind (negative: tail wind)", OPT_WIND, NULL },
    { "gust", "KMH:PERIOD", "gusts of up to KMH every PERIOD seconds", OPT_GUST, NULL },
    { "hill", "START:LENGTH:PCT", "one hill: where it starts and how long, km, and its grade",
      OPT_HILL, NULL },
    { "set", "SECTION.KEY=VALUE", "a deck key's value instead of the deck's (repeatable)",
      OPT_SET, NULL },
    { NULL, NULL, NULL, 0, NULL },
};

const struct option_def setup_size_options[] = {
    { "motor-kw", "KW", "the motor rated KW, rescaled by Eq 38-39 as the design option does",
      OPT_MOTOR_KW, NULL },
    { "battery-kg", "KG", "a pack of KG, its resistances by Eq 58 as the design option does",
      OPT_BATTERY_KG, NULL },
    { NULL, NULL, NULL, 0, NULL },
};

bool setup_split_key(const char *arg, char *sec, size_t nsec, char *key, size_t nkey,
                     const char **value)
{
    const char *dot = strchr(arg, '.'), *eq = strchr(arg, '=');

    if (dot == NULL || eq == NULL || dot > eq || dot == arg || eq == dot + 1
        || (size_t)(dot - arg) >= nsec || (size_t)(eq - dot - 1) >= nkey)
        return false;
    snprintf(sec, nsec, "%.*s", (int)(dot - arg), arg);
    snprintf(key, nkey, "%.*s", (int)(eq - dot - 1), dot + 1);
    *value = eq + 1;
    return true;
}

/* The diags of a --set (file: the option as given), each evsim's own. */
static int set_diags(const char *opt, struct sim_diags *diags, struct fail *why)
{
    char line[SIM_PATH_MAX + 400];

    snprintf(diags->file, sizeof diags->file, "%s", opt);
    for (int i = 0; i < diags->count; i++) {
        sim_diag_format(diags, i, line, sizeof line);
        fail_add(why, EXIT_BAD_INPUT, "", "%s", line);
    }
    return EXIT_BAD_INPUT;
}

int setup_set_key(struct sim_config *cfg, const char *opt, const char *sec, const char *key,
                  const char *value, struct fail *why)
{
    struct sim_diags diags;

    if (sim_deck_set(cfg, sec, key, value, &diags) == SIM_OK)
        return 0;
    return set_diags(opt, &diags, why);
}

/* --motor-kw or --battery-kg: a number the deck's key would take. */
static int take_size(const char *opt, const char *sec, const char *key, const char *val,
                     double *out, struct fail *why)
{
    struct sim_config scratch;
    char name[160];

    snprintf(name, sizeof name, "--%s %s", opt, val);
    sim_config_default(&scratch);
    if (setup_set_key(&scratch, name, sec, key, val, why) != 0)
        return EXIT_BAD_INPUT;
    *out = strcmp(sec, "motor") == 0 ? scratch.motor.rated_kw : scratch.battery.mass_kg;
    return 0;
}

/* The disturbance options: --grade PCT, --wind KMH, --gust KMH:PERIOD_S,
 * --hill START_KM:LENGTH_KM:PCT. */
static int take_disturbance(int id, const char *val, struct run_options *o, struct fail *why)
{
    double v[3];

    if (id == OPT_GRADE) {
        if (!cli_number(val, &v[0]) || fabs(v[0]) > 30.0) {
            return fail_add(why, EXIT_BAD_INPUT, "", "--grade %s: expected a grade from -30 to 30 %%",
                            val);
        }
        o->grade_given = true;
        o->grade_pct = v[0];
    } else if (id == OPT_WIND) {
        if (!cli_number(val, &v[0]) || fabs(v[0]) > 200.0) {
            return fail_add(why, EXIT_BAD_INPUT, "",
                            "--wind %s: expected a head wind from -200 to 200 km/h", val);
        }
        o->wind_given = true;
        o->wind_kmh = v[0];
    } else if (id == OPT_GUST) {
        if (parse_tuple(val, v, 2) != 2 || v[0] < 0.0 || v[0] > 200.0 || v[1] < 1.0) {
            return fail_add(why, EXIT_BAD_INPUT, "",
                            "--gust %s: expected KMH:PERIOD_S, gusts of up to 200 km/h every 1 s "
                            "or more",
                            val);
        }
        o->gust_given = true;
        o->gust_kmh = v[0];
        o->gust_period_s = v[1];
    } else {
        if (parse_tuple(val, v, 3) != 3 || v[0] < 0.0 || v[1] <= 0.0 || fabs(v[2]) > 30.0) {
            return fail_add(why, EXIT_BAD_INPUT, "",
                            "--hill %s: expected START_KM:LENGTH_KM:PCT, a grade from -30 to 30 %%",
                            val);
        }
        o->hill_given = true;
        o->hill_start_km = v[0];
        o->hill_length_km = v[1];
        o->hill_pct = v[2];
    }
    return 0;
}

static int take_one(struct run_options *o, int id, const char *val, struct fail *why)
{
    double d;
    long n;

    /* Each option by its name, and no default: an option without its case
     * is a warning (-Wswitch). */
    switch ((enum run_opt)id) {
    case OPT_CARD:
        o->card = true;
        return 0;
    case OPT_CONTROLLER:
        if (!sim_driver_parse(val, &o->driver)) {
            char choices[300];

            sim_driver_choices(choices, sizeof choices);
            return fail_add(why, EXIT_BAD_INPUT, "", "--controller %s: expected %s", val, choices);
        }
        return 0;
    case OPT_STATES:
        if (!cli_number(val, &d) || (d != 3.0 && d != 6.0 && d != 256.0)) {
            return fail_add(why, EXIT_BAD_INPUT, "",
                            "--states %s: expected 3, 6 or 256 (Table IV's power stages)", val);
        }
        o->states = (int)d;
        return 0;
    case OPT_COMPAT:
        o->compat_given = true;
        if (strcmp(val, "1983") == 0) {
            o->compat = SIM_COMPAT_1983;
        } else if (strcmp(val, "default") == 0) {
            o->compat = SIM_COMPAT_DEFAULT;
        } else {
            return fail_add(why, EXIT_BAD_INPUT, "", "--compat %s: expected 1983 or default", val);
        }
        return 0;
    case OPT_SCHEDULE:
        o->schedule = val;
        return 0;
    case OPT_REPEAT:
        o->repeat_given = true;
        if (strcmp(val, "until-empty") == 0) {
            o->repeat = 0;
        } else if (cli_whole(val, 1, 100000, &n)) {
            o->repeat = (int)n;
        } else {
            return fail_add(why, EXIT_BAD_INPUT, "",
                            "--repeat %s: expected a whole number of passes from 1 to 100000, or "
                            "until-empty",
                            val);
        }
        return 0;
    case OPT_TIMEOUT:
        if (!cli_number(val, &d) || !(d > 0.0) || d > 3600.0) {
            return fail_add(why, EXIT_BAD_INPUT, "",
                            "--controller-timeout %s: expected seconds above 0, up to 3600", val);
        }
        o->controller_timeout_s = d;
        return 0;
    case OPT_SET: {
        char sec[64], key[64];
        const char *v;

        if (!setup_split_key(val, sec, sizeof sec, key, sizeof key, &v)) {
            return fail_add(why, EXIT_BAD_INPUT, "",
                            "--set %s: expected SECTION.KEY=VALUE, a deck key and its value "
                            "(motor.rated_power_kw=20; evsim-deck(5) lists them)",
                            val);
        }
        if (o->nsets >= SETUP_MAX_SETS) {
            return fail_add(why, EXIT_BAD_INPUT, "", "--set %s: at most %d --set options", val,
                            SETUP_MAX_SETS);
        }
        o->sets[o->nsets++] = val;
        return 0;
    }
    case OPT_MOTOR_KW:
        return take_size("motor-kw", "motor", "rated_power_kw", val, &o->motor_kw, why);
    case OPT_BATTERY_KG:
        return take_size("battery-kg", "battery", "mass_kg", val, &o->battery_kg, why);
    case OPT_STEP:
        if (!cli_number(val, &d) || d < SIM_STEP_MIN_S || d > SIM_STEP_MAX_S) {
            return fail_add(why, EXIT_BAD_INPUT, "",
                            "--step %s: expected an increment from %g to %g seconds", val,
                            SIM_STEP_MIN_S, SIM_STEP_MAX_S);
        }
        o->step_s = d;
        return 0;
    case OPT_GRADE:
    case OPT_WIND:
    case OPT_GUST:
    case OPT_HILL:
        return take_disturbance(id, val, o, why);
    }
    return fail_add(why, 1, "", "option %d has no meaning here", id);
}

/* The option's name as the tables give it, for a recording. */
static const char *option_name(int id)
{
    for (const struct option_def *d = setup_run_options; d->name != NULL; d++)
        if (d->id == id)
            return d->name;
    for (const struct option_def *d = setup_deck_options; d->name != NULL; d++)
        if (d->id == id)
            return d->name;
    for (const struct option_def *d = setup_driver_options; d->name != NULL; d++)
        if (d->id == id)
            return d->name;
    for (const struct option_def *d = setup_size_options; d->name != NULL; d++)
        if (d->id == id)
            return d->name;
    return "";
}

int setup_take(void *ctx, int id, const char *value, struct fail *why)
{
    struct run_options *o = ctx;
    int rc = take_one(o, id, value, why);

    /* What the run runs with, for a recording of it, by the option's whole
     * name: --card only says how to read the deck, whose text the recording
     * holds. */
    if (rc == 0 && id != OPT_CARD && o->nargs + 2 <= SETUP_MAX_ARGS) {
        snprintf(o->names[o->nargs], sizeof o->names[0], "--%s", option_name(id));
        o->args[o->nargs] = o->names[o->nargs];
        o->nargs++;
        if (value != NULL)
            o->args[o->nargs++] = value;
    }
    return rc;
}

/* The schedules evsim carries, by the names the command line takes. */
static const struct {
    const char *name;
    enum sim_cycle cycle;
} schedule_names[] = {
    { "udds", SIM_CYCLE_UDDS },       { "fuds", SIM_CYCLE_UDDS },
    { "hwfet", SIM_CYCLE_HWFET },     { "us06", SIM_CYCLE_US06 },
    { "j227a-b", SIM_CYCLE_J227A_B }, { "j227a-c", SIM_CYCLE_J227A_C },
    { "j227a-d", SIM_CYCLE_J227A_D }, { "wltc", SIM_CYCLE_WLTC },
    { "wltc-low", SIM_CYCLE_WLTC_LOW }, { "wltc-medium", SIM_CYCLE_WLTC_MEDIUM },
    { "wltc-high", SIM_CYCLE_WLTC_HIGH }, { "wltc-extra-high", SIM_CYCLE_WLTC_EXTRA_HIGH },
};

#define SCHEDULE_FORMS "udds (or fuds), hwfet, us06, j227a-b, j227a-c, j227a-d, wltc, " \
                       "wltc-low, wltc-medium, wltc-high, wltc-extra-high, cruise:KMH " \
                       "(above 0, up to 300), or a file of seconds and speeds"

bool setup_schedule_name(const char *arg, struct sim_schedule_ref *ref)
{
    double kmh;

    /* Names in any case: UDDS, FUDS, Cruise:88. */
    for (size_t i = 0; i < sizeof schedule_names / sizeof schedule_names[0]; i++) {
        if (strcasecmp(arg, schedule_names[i].name) == 0) {
            ref->cycle = schedule_names[i].cycle;
            return true;
        }
    }
    if (strncasecmp(arg, "cruise:", 7) == 0 && cli_number(arg + 7, &kmh) && kmh > 0.0
        && kmh <= 300.0) {
        ref->cycle = SIM_CYCLE_CRUISE;
        ref->cruise_kmh = kmh;
        return true;
    }
    return false;
}

/* A --schedule that is no name and no file: what it could have been. */
static bool schedule_misnamed(const char *arg, struct fail *why)
{
    struct stat st;

    if (strncasecmp(arg, "cruise:", 7) == 0) {
        fail_add(why, EXIT_BAD_INPUT, "",
                 "--schedule %s: expected cruise:KMH, a speed above 0 and up to 300 km/h", arg);
        return true;
    }
    if (stat(arg, &st) == 0 || strchr(arg, '/') != NULL || strchr(arg, '.') != NULL)
        return false;   /* a file, or a path that names one: its own message */
    fail_add(why, EXIT_BAD_INPUT, "",
             "--schedule %s: no such schedule or file; expected " SCHEDULE_FORMS, arg);
    return true;
}

/* A schedule file: relative paths from the deck's directory when the deck
 * named it, from the working directory when the command line did. */
static int load_schedule_file(const char *path, const char *dir, enum sim_speed_unit unit,
                              enum sim_compat compat, struct sim_schedule **out,
                              struct fail *why)
{
    char full[SIM_PATH_MAX];
    struct sim_diags diags;
    const char *err;
    size_t len;
    char *text;
    int n;

    if (path[0] != '/' && dir != NULL && dir[0] != '\0')
        n = snprintf(full, sizeof full, "%s/%s", dir, path);
    else
        n = snprintf(full, sizeof full, "%s", path);
    if (n < 0 || (size_t)n >= sizeof full)
        return fail_add(why, EXIT_BAD_INPUT, path, "cannot read schedule: path too long");
    text = deckfile_read(full, SCHEDULE_MAX_BYTES, &len, &err);
    if (text == NULL)
        return fail_add(why, EXIT_BAD_INPUT, full, "cannot read schedule: %s", err);
    memcpy(diags.file, full, sizeof full);
    if (sim_schedule_parse(text, len, unit, compat, out, &diags) != SIM_OK) {
        free(text);
        return fail_diags(why, &diags);
    }
    free(text);
    return 0;
}

/* A replay opens nothing a recording names: a schedule file it names is
 * refused (a recording holds the schedule it was driven over). */
static bool refuse_named_file(const struct run_options *o, const char *whose, const char *path,
                              struct fail *why)
{
    if (o->recording == NULL)
        return false;
    fail_add(why, EXIT_BAD_INPUT, "",
             "%s: the recording's %s a schedule file, '%s', and the recording holds no "
             "schedule; a recording plays only from what it holds, and opens no file it names",
             o->recording, whose, path);
    return true;
}

/* The deck, wherever it is: a file (INI or card), built in, or a
 * recording's text. */
static int load_deck(const struct run_options *o, struct run_setup *out, struct fail *why)
{
    struct deck_source src = {
        .path = o->deck,
        .text = o->deck_text,
        .len = o->deck_len,
        .card = o->card && o->deck_text == NULL,
        .compat = o->compat_given ? o->compat : SIM_COMPAT_DEFAULT,
        .recording = o->recording,
        .recording_line = o->deck_line,
        .recording_version = o->recording_version,
    };
    int rc = deckfile_load(&src, &out->deck, why);

    if (rc != 0)
        return rc;
    out->from_card = out->deck.card;
    /* A card deck brings its schedule. */
    out->schedule = out->deck.schedule;
    out->deck.schedule = NULL;
    return 0;
}

/* The lines a controller of the user's own prints, named, to the front
 * end's say (or nowhere). */
static void say_named(void *ctx, const char *line)
{
    const struct run_setup *setup = ctx;
    char text[1200];

    snprintf(text, sizeof text, "%s: %s", setup->service.name, line);
    setup->say(setup->say_ctx, text);
}

/* A controller of the user's own: a Lua script's text, read now; for both,
 * the host that serves it. */
static int load_controller(const struct run_options *o, struct run_setup *out, struct fail *why)
{
    out->service.timeout_s = o->controller_timeout_s > 0.0 ? o->controller_timeout_s
                                                           : PROGRAM_TIMEOUT_S;
    out->say = o->say;
    out->say_ctx = o->say_ctx;
    out->service.say = o->say != NULL ? say_named : NULL;
    out->service.say_ctx = out;
    out->service.name = o->driver.source;
    program_host(&out->host, &out->service);
    out->driver.host = &out->host;
    if (o->driver.cls->wants_text) {
        const char *err;

        out->controller_text = deckfile_read(o->driver.source, CONTROLLER_MAX_BYTES,
                                             &out->driver.len, &err);
        if (out->controller_text == NULL)
            return fail_add(why, EXIT_BAD_INPUT, o->driver.source,
                            "cannot read the controller: %s", err);
        out->driver.text = out->controller_text;
    }
    return 0;
}

/* The --set keys, in order, on the deck as read; then the relations
 * between keys, as a deck's are checked. */
static int apply_sets(const struct run_options *o, struct sim_config *cfg, struct fail *why)
{
    struct sim_diags diags;
    char opt[SIM_PATH_MAX];

    for (int i = 0; i < o->nsets; i++) {
        char sec[64], key[64];
        const char *v;

        snprintf(opt, sizeof opt, "--set %s", o->sets[i]);
        setup_split_key(o->sets[i], sec, sizeof sec, key, sizeof key, &v);
        if (setup_set_key(cfg, opt, sec, key, v, why) != 0)
            return EXIT_BAD_INPUT;
    }
    if (o->nsets > 0 && sim_config_validate(cfg, &diags) != SIM_OK) {
        if (o->nsets == 1)
            snprintf(opt, sizeof opt, "--set %s", o->sets[0]);
        else
            snprintf(opt, sizeof opt, "the deck with its --set keys");
        return set_diags(opt, &diags, why);
    }
    return 0;
}

int setup_shape(const struct run_options *o, struct sim_config *cfg, int *states, double *dt,
                struct fail *why)
{
    if (o->compat_given)
        cfg->program.compat = o->compat;
    if (o->repeat_given)
        cfg->schedule.repeat = o->repeat;
    if (o->grade_given)
        cfg->env.grade_pct = o->grade_pct;
    if (o->wind_given)
        cfg->env.headwind_kmh = o->wind_kmh;
    if (o->gust_given) {
        cfg->env.gust_kmh = o->gust_kmh;
        cfg->env.gust_period_s = o->gust_period_s;
    }
    if (o->hill_given) {
        cfg->env.hill_start_km = o->hill_start_km;
        cfg->env.hill_length_km = o->hill_length_km;
        cfg->env.hill_grade_pct = o->hill_pct;
    }
    /* The sizes after --compat: the test mass that widens the car (Eq 21)
     * is the listing's in 1983 mode. */
    if ((o->motor_kw > 0.0 || o->battery_kg > 0.0)
        && sim_config_resize(cfg, o->motor_kw, o->battery_kg, cfg) != SIM_OK)
        return fail_add(why, EXIT_BAD_INPUT, "", "cannot build the vehicle's models to resize it");
    *states = o->driver.cls != NULL && !o->session_stages ? sim_driver_states(&o->driver,
                                                                              o->states)
                                                          : o->states;
    if (*states != SIM_STAGE_DECK) {
        struct sim_config staged;

        if (sim_config_power_stage(cfg, *states, &staged) != SIM_OK)
            return fail_add(why, EXIT_BAD_INPUT, "", "no power stage of %d states", *states);
        *cfg = staged;
    }
    /* A controller works its power stage, and samples at 8 Hz: the run's
     * increment is 1/8 s unless asked otherwise. */
    if (o->step_s > 0.0)
        cfg->schedule.time_step_s = o->step_s;
    else if (o->driver.cls != NULL && !o->session_stages
             && cfg->schedule.time_step_s > 1.0 / SIM_SAMPLE_HZ)
        cfg->schedule.time_step_s = 1.0 / SIM_SAMPLE_HZ;
    *dt = cfg->schedule.time_step_s;
    return 0;
}

const char *setup_overridden(const struct run_options *o, const char *sec, const char *key,
                             double v)
{
    /* The keys setup_shape sets from the options, each with the option.
     * The power stage is not among them: a stage is built from the deck's
     * controller, so a key of it set still counts. */
    const struct {
        const char *sec, *key, *opt;
        bool given;
    } shaped[] = {
        { "schedule", "repeat", "--repeat", o->repeat_given },
        { "environment", "grade_pct", "--grade", o->grade_given },
        { "environment", "headwind_kmh", "--wind", o->wind_given },
        { "environment", "gust_kmh", "--gust", o->gust_given },
        { "environment", "gust_period_s", "--gust", o->gust_given },
        { "environment", "hill_start_km", "--hill", o->hill_given },
        { "environment", "hill_length_km", "--hill", o->hill_given },
        { "environment", "hill_grade_pct", "--hill", o->hill_given },
        { "program", "compat", "--compat", o->compat_given },
        { "motor", "rated_power_kw", "--motor-kw", o->motor_kw > 0.0 },
        { "battery", "mass_kg", "--battery-kg", o->battery_kg > 0.0 },
        { "schedule", "time_step_s", "--step", o->step_s > 0.0 },
        /* A driver samples at 8 Hz: a longer increment is cut to 1/8 s. */
        { "schedule", "time_step_s", "--controller",
          o->driver.cls != NULL && !o->session_stages && v > 1.0 / SIM_SAMPLE_HZ },
    };

    for (size_t i = 0; i < sizeof shaped / sizeof shaped[0]; i++) {
        if (shaped[i].given && strcasecmp(sec, shaped[i].sec) == 0
            && strcasecmp(key, shaped[i].key) == 0)
            return shaped[i].opt;
    }
    return NULL;
}

/* The schedule the run is driven over: a recording's, the command line's
 * (a name or a file), the card deck's, or the deck's. */
static int load_schedule(const struct run_options *o, struct run_setup *out, struct fail *why)
{
    struct sim_config *cfg = &out->deck.cfg;
    struct sim_schedule_ref ref;
    struct sim_diags diags;

    if (o->schedule_given != NULL) {
        sim_schedule_free(out->schedule);
        out->schedule = sim_schedule_clone(o->schedule_given);
        cfg->schedule.cycle = SIM_CYCLE_FILE;
        if (out->schedule == NULL)
            return fail_add(why, 1, "", "out of memory");
    } else if (o->schedule != NULL) {
        sim_schedule_free(out->schedule);
        out->schedule = NULL;
        ref = cfg->schedule;
        if (setup_schedule_name(o->schedule, &ref)) {
            cfg->schedule.cycle = ref.cycle;
            cfg->schedule.cruise_kmh = ref.cruise_kmh;
        } else if (schedule_misnamed(o->schedule, why)
                   || refuse_named_file(o, "options name", o->schedule, why)) {
            return EXIT_BAD_INPUT;
        } else {
            cfg->schedule.cycle = SIM_CYCLE_FILE;
            snprintf(cfg->schedule.file, sizeof cfg->schedule.file, "%s", o->schedule);
            return load_schedule_file(o->schedule, NULL, SIM_UNIT_UNSTATED, cfg->program.compat,
                                      &out->schedule, why);
        }
    }
    if (out->schedule != NULL)
        return 0;
    if (cfg->schedule.cycle == SIM_CYCLE_FILE) {
        if (refuse_named_file(o, "deck names", cfg->schedule.file, why))
            return EXIT_BAD_INPUT;
        return load_schedule_file(cfg->schedule.file, out->deck.dir, cfg->schedule.unit,
                                  cfg->program.compat, &out->schedule, why);
    }
    snprintf(diags.file, sizeof diags.file, "%s", out->deck.name);
    if (sim_schedule_make(&cfg->schedule, cfg->program.compat, &out->schedule, &diags) != SIM_OK)
        return fail_diags(why, &diags);
    return 0;
}

int setup_load(const struct run_options *o, struct run_setup *out, struct fail *why)
{
    int rc;

    memset(out, 0, sizeof *out);
    rc = load_deck(o, out, why);
    if (rc == 0)
        rc = apply_sets(o, &out->deck.cfg, why);
    if (rc == 0) {
        out->read = out->deck.cfg;
        out->driver = o->driver;
        if (o->driver.cls != NULL && o->driver.cls->arg != NULL)
            rc = load_controller(o, out, why);
    }
    if (rc == 0)
        rc = setup_shape(o, &out->deck.cfg, &out->states, &out->dt, why);
    if (rc == 0)
        rc = load_schedule(o, out, why);
    if (rc != 0)
        setup_free(out);
    return rc;
}

void setup_free(struct run_setup *s)
{
    free(s->controller_text);
    s->controller_text = NULL;
    deckfile_free(&s->deck);
    sim_schedule_free(s->schedule);
    s->schedule = NULL;
}

void setup_scenario(const struct run_setup *setup, struct scenario *sc)
{
    memset(sc, 0, sizeof *sc);
    sc->name = setup->deck.name;
    sc->cfg = &setup->deck.cfg;
    sc->schedule = setup->schedule;
    sc->dt = setup->dt;
    sc->driver = setup->driver;
    sc->states = setup->states;
    sc->judge = true;
}
