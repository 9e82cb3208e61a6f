/* config.c - defaults and validity of a configuration (deck_keys.c's ranges and relations). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "config.h"
#include "battery.h"
#include "diag.h"
#include "motor.h"
#include "stage.h"
#include "transmission.h"

void sim_config_default(struct sim_config *cfg)
{
    memset(cfg, 0, sizeof *cfg);
    /* Required numbers start unset, so that a deck must give them. */
    for (size_t i = 0; i < deck_key_count; i++) {
        if (deck_keys[i].kind == DECK_NUMBER)
            *(double *)((char *)cfg + deck_keys[i].offset) = (double)NAN;
    }
    cfg->env.grade_pct = 0.0;                 /* the report's cycles are on the level */
    cfg->env.hill_start_km = 0.0;
    cfg->env.hill_length_km = 0.0;
    cfg->env.hill_grade_pct = 0.0;
    cfg->env.headwind_kmh = 0.0;
    cfg->env.gust_kmh = 0.0;
    cfg->env.gust_period_s = 30.0;
    cfg->hybrid.engine_mass_kg = 10.0;        /* the listing's HM */
    cfg->hybrid.fuel_l_per_kwh = 0.56;        /* ch. II, Ref 23 */
    cfg->motor.kind = sim_motor_kind_at(0);   /* a deck must name them; the first until then */
    cfg->ctl.kind = sim_stage_kind_at(0);
    cfg->trans.kind = sim_transmission_kind_at(0);
    cfg->battery.kind = sim_battery_kind_at(0);   /* the report's, unless a deck names another */
    cfg->vehicle.road_load = SIM_ROAD_REPORT; /* Eq 1-5, unless a deck gives a coastdown */
    cfg->trans.single_eff_pct = 97.0;         /* a helical reducer's, docs/design.md §17.2 */
    cfg->trans.single_mass_factor = 1.02;     /* Eq 19's wheels and axles, §17.2 */
    /* A lithium-ion pack's generic NMC defaults, docs/design.md §17.3. */
    cfg->battery.soc_min_pct = 5.0;
    cfg->battery.soc_max_pct = 97.0;
    cfg->battery.r0_ohm_ah = 0.06;
    cfg->battery.r1_ohm_ah = 0.03;
    cfg->battery.rc_tau_s = 30.0;
    cfg->battery.discharge_c = 4.0;
    cfg->battery.charge_c = 1.5;
    cfg->battery.specific_energy_wh_kg = 160.0;
    cfg->battery.initial_charge_pct = 100.0;
    cfg->battery.charger_eff_pct = 89.0;      /* a Level 2 charger's, docs/design.md §17.6 */
    cfg->vehicle.aux_kw = 0.0;                /* the report's car has none */
    /* A permanent-magnet motor's and its inverter's, docs/design.md §17.4. */
    cfg->motor.max_speed_rpm = 16000.0;
    cfg->motor.constant_power_ratio = 4.0;
    cfg->motor.copper_loss_pct = 4.0;
    cfg->motor.iron_loss_pct = 0.08;
    cfg->motor.windage_loss_pct = 0.04;
    cfg->ctl.inverter_loss_pct = 2.0;
    cfg->schedule.cycle = SIM_CYCLE_UDDS;     /* the report's FUDS */
    cfg->schedule.cruise_s = 3600.0;
    cfg->schedule.cruise_ramp_kmh_s = 3.0;
    cfg->schedule.unit = SIM_UNIT_UNSTATED;
    cfg->schedule.time_step_s = 1.0;          /* the report's increment */
    cfg->schedule.repeat = 1;
    cfg->program.option = SIM_PROGRAM_EVALUATE;
    cfg->program.compat = SIM_COMPAT_DEFAULT;
}

bool config_in_range(const struct deck_key *k, double v)
{
    if (!isfinite(v))
        return false;
    if (k->min_open ? v <= k->min : v < k->min)
        return false;
    return k->max_open ? v < k->max : v <= k->max;
}

void config_range_text(const struct deck_key *k, char *buf, size_t size)
{
    const char *sp = k->unit[0] ? " " : "";

    if (k->kind == DECK_INTEGER)
        snprintf(buf, size, "a whole number from %g to %g", k->min, k->max);
    else if (!k->min_open && !k->max_open)
        snprintf(buf, size, "%g to %g%s%s", k->min, k->max, sp, k->unit);
    else if (k->min_open && !k->max_open)
        snprintf(buf, size, "more than %g and at most %g%s%s", k->min, k->max, sp, k->unit);
    else if (!k->min_open)
        snprintf(buf, size, "at least %g and less than %g%s%s", k->min, k->max, sp, k->unit);
    else
        snprintf(buf, size, "more than %g and less than %g%s%s", k->min, k->max, sp, k->unit);
}

const struct deck_key *config_when_key(enum deck_when when)
{
    switch (when) {
    case WHEN_GEARS:
    case WHEN_CVT:
    case WHEN_SINGLE:
    case WHEN_HYBRID_GEARS:
        return deck_key_find("transmission", "type");
    case WHEN_REPORT_ROAD:
    case WHEN_COASTDOWN:
        return deck_key_find("vehicle", "road_load");
    case WHEN_LI_ION:
        return deck_key_find("battery", "type");
    case WHEN_DC:
    case WHEN_PM:
        return deck_key_find("motor", "type");
    case WHEN_INVERTER:
        return deck_key_find("controller", "type");
    case WHEN_STEP:
    case WHEN_CHOPPER:
        return deck_key_find("controller", "type");
    case WHEN_DESIGN:
        return deck_key_find("program", "option");
    case WHEN_CRUISE:
    case WHEN_FILE:
        return deck_key_find("schedule", "cycle");
    case WHEN_ALWAYS:
    case WHEN_HYBRID:
        break;
    }
    return NULL;
}

bool config_when_holds(const struct sim_config *cfg, enum deck_when when)
{
    switch (when) {
    case WHEN_ALWAYS:
        return true;
    case WHEN_GEARS:
    case WHEN_CVT:
    case WHEN_SINGLE:
        return cfg->trans.kind->ops->keys == when;
    case WHEN_REPORT_ROAD:
        return cfg->vehicle.road_load == SIM_ROAD_REPORT;
    case WHEN_COASTDOWN:
        return cfg->vehicle.road_load == SIM_ROAD_COASTDOWN;
    case WHEN_LI_ION:
        return cfg->battery.kind->ops->keys == when;
    case WHEN_DC:
    case WHEN_PM:
        return cfg->motor.kind->ops->keys == when;
    case WHEN_INVERTER:
        return cfg->ctl.kind->ops->keys == when;
    case WHEN_STEP:
    case WHEN_CHOPPER:
        return cfg->ctl.kind->ops->keys == when;
    case WHEN_HYBRID:
        return cfg->hybrid.present;
    case WHEN_HYBRID_GEARS:
        /* The engine's gear is the gearbox's to name, however many it has. */
        return cfg->hybrid.present && cfg->trans.kind->ops->keys == WHEN_GEARS;
    case WHEN_DESIGN:
        return cfg->program.option == SIM_PROGRAM_DESIGN;
    case WHEN_CRUISE:
        return cfg->schedule.cycle == SIM_CYCLE_CRUISE;
    case WHEN_FILE:
        return cfg->schedule.cycle == SIM_CYCLE_FILE;
    }
    return false;
}

/* The word a choice key holds. */
static const char *choice_word(const struct sim_config *cfg, const struct deck_key *k)
{
    int v;

    if (k->kind == DECK_KIND)
        return k->kinds->word_of(cfg);
    v = *(const int *)((const char *)cfg + k->offset);
    for (const struct deck_choice *c = k->choices; c->word != NULL; c++) {
        if (c->value == v)
            return c->word;
    }
    return "?";
}

/* The word a condition wants its key to hold: the word of the kind whose
 * own keys it reads (a gearbox's for the engine's gear too), or a choice's. */
static const char *wanted_word(enum deck_when when)
{
    static const char *const choices[] = {
        [WHEN_DESIGN] = "design", [WHEN_CRUISE] = "cruise", [WHEN_FILE] = "file",
        [WHEN_REPORT_ROAD] = "report", [WHEN_COASTDOWN] = "coastdown",
        [WHEN_DC] = "series or shunt",
    };
    enum deck_when own = when == WHEN_HYBRID_GEARS ? WHEN_GEARS : when;
    const struct sim_transmission_kind *t;
    const struct sim_stage_kind *s;
    const struct sim_battery_kind *b;
    const struct sim_motor_kind *mk;

    if (when == WHEN_DC)
        return choices[when];   /* two kinds read them */
    for (size_t i = 0; (mk = sim_motor_kind_at(i)) != NULL; i++) {
        if (mk->ops->keys == own)
            return mk->word;
    }
    for (size_t i = 0; (t = sim_transmission_kind_at(i)) != NULL; i++) {
        if (t->ops->keys == own)
            return t->word;
    }
    for (size_t i = 0; (s = sim_stage_kind_at(i)) != NULL; i++) {
        if (s->ops->keys == own)
            return s->word;
    }
    for (size_t i = 0; (b = sim_battery_kind_at(i)) != NULL; i++) {
        if (b->ops->keys == own && own != WHEN_ALWAYS)
            return b->word;
    }
    return (size_t)when < sizeof choices / sizeof choices[0] && choices[when] != NULL
               ? choices[when]
               : "?";
}

void config_when_text(const struct sim_config *cfg, enum deck_when when, char *buf, size_t size)
{
    const struct deck_key *k = config_when_key(when);

    if (when == WHEN_HYBRID) {
        snprintf(buf, size, "the deck has a [hybrid] section");
    } else if (when == WHEN_HYBRID_GEARS && cfg->trans.kind->ops->keys == WHEN_GEARS) {
        snprintf(buf, size, "the deck has a [hybrid] section");
    } else if (k != NULL) {
        snprintf(buf, size, "[%s] %s = %s (it is %s)", k->section, k->name, wanted_word(when),
                 choice_word(cfg, k));
    } else {
        snprintf(buf, size, "never");
    }
}

static void reportf(config_report_fn report, void *ctx, const char *section, const char *name,
                    const char *fmt, ...) __attribute__((format(printf, 5, 6)));

static void reportf(config_report_fn report, void *ctx, const char *section, const char *name,
                    const char *fmt, ...)
{
    char text[200];
    va_list ap;

    va_start(ap, fmt);
    vsnprintf(text, sizeof text, fmt, ap);
    va_end(ap);
    report(ctx, deck_key_find(section, name), text);
}

/* The first place where a[] stops strictly increasing (direction +1) or
 * decreasing (-1), or 0. */
static int first_out_of_order(const double *a, int n, int direction)
{
    for (int i = 1; i < n; i++) {
        if (direction > 0 ? a[i] <= a[i - 1] : a[i] >= a[i - 1])
            return i;
    }
    return 0;
}

/* A kind's problem, told as a key of its section. */
struct kind_report_ctx {
    config_report_fn report;
    void *ctx;
    const char *section;
};

static void kind_report(void *ctx, const char *key, const char *text)
{
    const struct kind_report_ctx *k = ctx;

    k->report(k->ctx, deck_key_find(k->section, key), text);
}

void config_check(const struct sim_config *cfg, config_report_fn report, void *ctx)
{
    const struct sim_transmission *t = &cfg->trans;
    const struct sim_motor *m = &cfg->motor;
    struct kind_report_ctx kr_trans = { report, ctx, "transmission" };
    struct kind_report_ctx kr_motor = { report, ctx, "motor" };
    struct kind_report_ctx kr_battery = { report, ctx, "battery" };
    int i, gears = sim_transmission_gears(cfg);

    t->kind->ops->check(t, kind_report, &kr_trans);
    if ((cfg->motor.kind->ops->pm != NULL) != (cfg->ctl.kind->ops->keys == WHEN_INVERTER))
        reportf(report, ctx, "controller", "type",
                "%s cannot drive a %s motor: an inverter drives a permanent-magnet motor, a step "
                "switch or a chopper a DC one",
                cfg->ctl.kind->word, cfg->motor.kind->word);
    i = first_out_of_order(m->eff_rpm, m->eff_rows, 1);
    if (i > 0)
        reportf(report, ctx, "motor", "efficiency_speeds_rpm",
                "speeds must increase: %g after %g", m->eff_rpm[i], m->eff_rpm[i - 1]);
    m->kind->ops->check(m, kind_report, &kr_motor);
    i = first_out_of_order(cfg->ctl.fractions, sim_stage_steps(cfg), 1);
    if (i > 0)
        reportf(report, ctx, "controller", "voltage_fractions",
                "fractions must increase from the first step: %g after %g",
                cfg->ctl.fractions[i], cfg->ctl.fractions[i - 1]);
    if (cfg->env.grade_points % 2 != 0)
        reportf(report, ctx, "environment", "grade_profile_km_pct",
                "%d values; expected pairs of distance (km) and grade (%%)",
                cfg->env.grade_points);
    for (i = 2; i < cfg->env.grade_points; i += 2) {
        if (cfg->env.grade_profile[i] <= cfg->env.grade_profile[i - 2]) {
            reportf(report, ctx, "environment", "grade_profile_km_pct",
                    "distances must increase: %g km after %g km", cfg->env.grade_profile[i],
                    cfg->env.grade_profile[i - 2]);
            break;
        }
    }
    for (i = 1; i < cfg->env.grade_points; i += 2) {
        if (fabs(cfg->env.grade_profile[i]) > 30.0) {
            reportf(report, ctx, "environment", "grade_profile_km_pct",
                    "grade %g %% is out of range: expected -30 to 30 %%",
                    cfg->env.grade_profile[i]);
            break;
        }
    }
    cfg->battery.kind->ops->check(&cfg->battery, kind_report, &kr_battery);
    if (cfg->hybrid.present && gears > 0 && cfg->hybrid.gear > gears)
        reportf(report, ctx, "hybrid", "gear", "gear %d, but the gearbox has %d gears",
                cfg->hybrid.gear, gears);
}

/* sim_config_validate: each key's presence and range, then config_check. */
struct validate_ctx {
    struct sim_diags *diags;
};

static void report_no_line(void *ctx, const struct deck_key *k, const char *text)
{
    struct validate_ctx *v = ctx;

    diag_add(v->diags, 0, k->section, k->name, "%s", text);
}

static void check_values(const struct deck_key *k, const double *v, int n,
                         struct sim_diags *diags)
{
    char range[120];

    for (int i = 0; i < n; i++) {
        if (isnan(v[i])) {
            diag_add(diags, 0, k->section, k->name, "missing; expected %s", k->what);
            return;
        }
        if (!config_in_range(k, v[i])) {
            config_range_text(k, range, sizeof range);
            diag_add(diags, 0, k->section, k->name, "%g is out of range: expected %s", v[i],
                     range);
            return;
        }
    }
}

enum sim_status sim_config_validate(const struct sim_config *cfg, struct sim_diags *diags)
{
    struct validate_ctx ctx = { diags };

    diags->count = 0;
    diags->dropped = 0;
    for (size_t i = 0; i < deck_key_count; i++) {
        const struct deck_key *k = &deck_keys[i];
        const char *f = (const char *)cfg + k->offset;
        int n;

        if (!config_when_holds(cfg, k->when))
            continue;
        switch (k->kind) {
        case DECK_NUMBER:
            /* An optional number left NaN is one its kind derives (a
             * lithium-ion pack's voltage and mass); a kind that needs it
             * says so in its check. */
            if (!k->required && isnan(*(const double *)f))
                break;
            check_values(k, (const double *)f, 1, diags);
            break;
        case DECK_INTEGER:
            if (!config_in_range(k, *(const int *)f))
                diag_add(diags, 0, k->section, k->name, "%d is out of range",
                         *(const int *)f);
            break;
        case DECK_LIST:
            n = *(const int *)((const char *)cfg + k->count_offset);
            if (n == 0 && !k->required)
                break; /* an optional list left out, such as a grade profile */
            if (n < 1 || n > k->max_count)
                diag_add(diags, 0, k->section, k->name, "%d values; expected 1 to %d", n,
                         k->max_count);
            else
                check_values(k, (const double *)f, n, diags);
            break;
        case DECK_TABLE:
            n = strcmp(k->section, "motor") == 0 ? cfg->motor.eff_rows : cfg->trans.cvt_rows;
            if (n >= 1 && n <= k->max_count)
                check_values(k, (const double *)f, n * k->cols, diags);
            break;
        case DECK_KIND:
            if (k->kinds->word_of(cfg) == NULL)
                diag_add(diags, 0, k->section, k->name, "missing; expected %s", k->what);
            break;
        case DECK_CHOICE:
        case DECK_PATH:
        case DECK_REPEAT:
            break;
        }
    }
    if (diags->count == 0)
        config_check(cfg, report_no_line, &ctx);
    return diags->count > 0 ? SIM_EDECK : SIM_OK;
}

const char *sim_cycle_name(enum sim_cycle cycle)
{
    switch (cycle) {
    case SIM_CYCLE_UDDS:
        return "udds";
    case SIM_CYCLE_HWFET:
        return "hwfet";
    case SIM_CYCLE_US06:
        return "us06";
    case SIM_CYCLE_J227A_B:
        return "j227a-b";
    case SIM_CYCLE_J227A_C:
        return "j227a-c";
    case SIM_CYCLE_J227A_D:
        return "j227a-d";
    case SIM_CYCLE_CRUISE:
        return "cruise";
    case SIM_CYCLE_FILE:
        return "file";
    case SIM_CYCLE_WLTC:
        return "wltc";
    case SIM_CYCLE_WLTC_LOW:
        return "wltc-low";
    case SIM_CYCLE_WLTC_MEDIUM:
        return "wltc-medium";
    case SIM_CYCLE_WLTC_HIGH:
        return "wltc-high";
    case SIM_CYCLE_WLTC_EXTRA_HIGH:
        return "wltc-extra-high";
    }
    return "?";
}

const char *sim_compat_name(enum sim_compat compat)
{
    return compat == SIM_COMPAT_1983 ? "1983" : "default";
}
