/* setup.c - decks, card decks, overrides and schedules for the front ends. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "setup.h"

#define SCHEDULE_MAX_BYTES (64u << 20)

static void print_diags(const struct sim_diags *diags)
{
    char line[SIM_PATH_MAX + 400];

    for (int i = 0; i < diags->count; i++) {
        sim_diag_format(diags, i, line, sizeof line);
        fprintf(stderr, "%s\n", line);
    }
    if (diags->dropped > 0)
        fprintf(stderr, "%s: and %d more problems\n", diags->file, diags->dropped);
}

static bool parse_double(const char *s, double *out)
{
    char *end;

    *out = strtod(s, &end);
    return end != s && *end == '\0' && isfinite(*out);
}

int setup_parse_option(int argc, char **argv, int *i, struct run_options *o)
{
    const char *opt = argv[*i];
    const char *val = *i + 1 < argc ? argv[*i + 1] : NULL;
    double d;

    if (strcmp(opt, "--card") == 0) {
        o->card = true;
        return 1;
    }
    if (strcmp(opt, "--compat") != 0 && strcmp(opt, "--schedule") != 0
        && strcmp(opt, "--repeat") != 0 && strcmp(opt, "--step") != 0)
        return 0;
    if (val == NULL) {
        cli_error("%s needs a value", opt);
        return EXIT_BAD_INPUT;
    }
    (*i)++;
    if (strcmp(opt, "--compat") == 0) {
        o->compat_given = true;
        if (strcmp(val, "1983") == 0) {
            o->compat = SIM_COMPAT_1983;
        } else if (strcmp(val, "default") == 0) {
            o->compat = SIM_COMPAT_DEFAULT;
        } else {
            cli_error("--compat %s: expected 1983 or default", val);
            return EXIT_BAD_INPUT;
        }
    } else if (strcmp(opt, "--schedule") == 0) {
        o->schedule = val;
    } else if (strcmp(opt, "--repeat") == 0) {
        o->repeat_given = true;
        if (strcmp(val, "until-empty") == 0) {
            o->repeat = 0;
        } else if (parse_double(val, &d) && d >= 1.0 && d <= 100000.0 && d == floor(d)) {
            o->repeat = (int)d;
        } else {
            cli_error("--repeat %s: expected a whole number of passes from 1 to 100000, or "
                      "until-empty",
                      val);
            return EXIT_BAD_INPUT;
        }
    } else {
        if (!parse_double(val, &d) || d < 0.001 || d > 10.0) {
            cli_error("--step %s: expected an increment from 0.001 to 10 seconds", val);
            return EXIT_BAD_INPUT;
        }
        o->step_s = d;
    }
    return 1;
}

bool setup_schedule_name(const char *arg, struct sim_schedule_ref *ref)
{
    static const struct {
        const char *name;
        enum sim_cycle cycle;
    } names[] = {
        { "udds", SIM_CYCLE_UDDS },       { "fuds", SIM_CYCLE_UDDS },
        { "hwfet", SIM_CYCLE_HWFET },     { "us06", SIM_CYCLE_US06 },
        { "j227a-b", SIM_CYCLE_J227A_B }, { "j227a-c", SIM_CYCLE_J227A_C },
        { "j227a-d", SIM_CYCLE_J227A_D },
    };
    double kmh;

    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
        if (strcmp(arg, names[i].name) == 0) {
            ref->cycle = names[i].cycle;
            return true;
        }
    }
    if (strncmp(arg, "cruise:", 7) == 0 && parse_double(arg + 7, &kmh) && kmh > 0.0
        && kmh <= 300.0) {
        ref->cycle = SIM_CYCLE_CRUISE;
        ref->cruise_kmh = kmh;
        return true;
    }
    return false;
}

/* A schedule file: relative paths from the deck's directory when the deck
 * named it, from the working directory when the command line did. */
static int load_schedule_file(const char *path, const char *dir, enum sim_speed_unit unit,
                              enum sim_compat compat, struct sim_schedule **out)
{
    char full[SIM_PATH_MAX];
    struct sim_diags diags;
    const char *why;
    size_t len;
    char *text;
    int n;

    if (path[0] != '/' && dir != NULL && dir[0] != '\0')
        n = snprintf(full, sizeof full, "%s/%s", dir, path);
    else
        n = snprintf(full, sizeof full, "%s", path);
    if (n < 0 || (size_t)n >= sizeof full) {
        fprintf(stderr, "%s: cannot read schedule: path too long\n", path);
        return EXIT_BAD_INPUT;
    }
    text = deckfile_read(full, SCHEDULE_MAX_BYTES, &len, &why);
    if (text == NULL) {
        fprintf(stderr, "%s: cannot read schedule: %s\n", full, why);
        return EXIT_BAD_INPUT;
    }
    memcpy(diags.file, full, sizeof full);
    if (sim_schedule_parse(text, len, unit, compat, out, &diags) != SIM_OK) {
        print_diags(&diags);
        free(text);
        return EXIT_BAD_INPUT;
    }
    free(text);
    return 0;
}

static int load_card(const struct run_options *o, struct run_setup *out)
{
    struct sim_diags diags;
    enum sim_compat compat = o->compat_given ? o->compat : SIM_COMPAT_DEFAULT;
    const char *why;

    snprintf(out->deck.name, sizeof out->deck.name, "%s", o->deck);
    out->deck.text = deckfile_read(o->deck, 4u << 20, &out->deck.len, &why);
    if (out->deck.text == NULL) {
        fprintf(stderr, "%s: cannot read card deck: %s\n", o->deck, why);
        return EXIT_BAD_INPUT;
    }
    sim_config_default(&out->deck.cfg);
    snprintf(diags.file, sizeof diags.file, "%s", o->deck);
    if (sim_card_parse(out->deck.text, out->deck.len, compat, &out->deck.cfg, &out->schedule,
                       &diags) != SIM_OK) {
        print_diags(&diags);
        return EXIT_BAD_INPUT;
    }
    out->from_card = true;
    return 0;
}

/* Is the file at path a card deck by its content? */
static bool looks_like_card(const char *path)
{
    const char *why;
    size_t len;
    char *text = deckfile_read(path, 4u << 20, &len, &why);
    bool card = text != NULL && sim_text_is_card_deck(text, len);

    free(text);
    return card;
}

int setup_load(const struct run_options *o, struct run_setup *out)
{
    struct sim_config *cfg;
    struct sim_schedule_ref ref;
    struct sim_diags diags;
    int rc;

    memset(out, 0, sizeof *out);
    if (o->deck != NULL && (o->card || looks_like_card(o->deck)))
        rc = load_card(o, out);
    else
        rc = deckfile_load(o->deck, &out->deck);
    if (rc != 0) {
        setup_free(out);
        return rc;
    }
    cfg = &out->deck.cfg;
    if (o->compat_given)
        cfg->program.compat = o->compat;
    if (o->repeat_given)
        cfg->schedule.repeat = o->repeat;
    if (o->step_s > 0.0)
        cfg->schedule.time_step_s = o->step_s;
    out->dt = cfg->schedule.time_step_s;
    if (o->schedule != NULL) {
        sim_schedule_free(out->schedule);
        out->schedule = NULL;
        ref = cfg->schedule;
        if (setup_schedule_name(o->schedule, &ref)) {
            cfg->schedule.cycle = ref.cycle;
            cfg->schedule.cruise_kmh = ref.cruise_kmh;
        } else {
            cfg->schedule.cycle = SIM_CYCLE_FILE;
            snprintf(cfg->schedule.file, sizeof cfg->schedule.file, "%s", o->schedule);
            rc = load_schedule_file(o->schedule, NULL, SIM_UNIT_UNSTATED, cfg->program.compat,
                                    &out->schedule);
            if (rc != 0) {
                setup_free(out);
                return rc;
            }
        }
    }
    if (out->schedule == NULL) {
        if (cfg->schedule.cycle == SIM_CYCLE_FILE) {
            rc = load_schedule_file(cfg->schedule.file, out->deck.dir, cfg->schedule.unit,
                                    cfg->program.compat, &out->schedule);
            if (rc != 0) {
                setup_free(out);
                return rc;
            }
        } else {
            snprintf(diags.file, sizeof diags.file, "%s", out->deck.name);
            if (sim_schedule_make(&cfg->schedule, cfg->program.compat, &out->schedule, &diags)
                != SIM_OK) {
                print_diags(&diags);
                setup_free(out);
                return EXIT_BAD_INPUT;
            }
        }
    }
    return 0;
}

void setup_free(struct run_setup *s)
{
    deckfile_free(&s->deck);
    sim_schedule_free(s->schedule);
    s->schedule = NULL;
}
