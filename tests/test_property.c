/* test_property.c - random valid decks: the shipped decks with their numeric
 * keys drawn across the ranges evsim-deck(5) documents (deck_keys.c), over a
 * short schedule, in both modes, by every driver of the report.  Whatever
 * the deck, the reader refuses it naming the file and line, or the run keeps
 * the model's invariants: no NaN or infinity in any record, speeds not below
 * zero, the discharge within 0-100 % (but for the 1983 listing's last
 * increment, which runs whole past an empty pack), the charge drawn never
 * falling (the physics) but as regeneration gives it back, and
 * (the physics) the pack's energy balance.  Seeded: a failure names its
 * seed, and EVSIM_PROPERTY_SEED=N repeats it. */
#include "ensure.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "builtin.h"
#include "deck_keys.h"
#include "sim.h"

#define DECKS 300                    /* random decks a run of the test */

static uint64_t rng;
static long runs, increments;        /* driven, for the summary */

/* xorshift64*: the same numbers from the same seed on every machine. */
static uint64_t next_u64(void)
{
    rng ^= rng >> 12;
    rng ^= rng << 25;
    rng ^= rng >> 27;
    return rng * 2685821657736338717ULL;
}

static double uniform(void)
{
    return (double)(next_u64() >> 11) / 9007199254740992.0;
}

/* A value across a key's range: uniform where it is narrow, spread over its
 * decades where it spans many (a mass from 0 to 50000 kg), its ends too. */
static double draw(const struct deck_key *k)
{
    double lo = k->min, hi = k->max, u = uniform(), v;

    if (u < 0.05)
        v = lo;
    else if (u < 0.10)
        v = hi;
    else if (lo >= 0.0 && hi > 1000.0 * (lo > 0.0 ? lo : 1e-3))
        v = exp(log(lo > 0.0 ? lo : 1e-3) + uniform() * (log(hi) - log(lo > 0.0 ? lo : 1e-3)));
    else
        v = lo + uniform() * (hi - lo);
    /* An open end is not in the range: just inside it. */
    if (k->min_open && v <= lo)
        v = lo + fabs(lo) * 1e-6 + 1e-9;
    if (k->max_open && v >= hi)
        v = hi - fabs(hi) * 1e-6 - 1e-9;
    if (k->kind == DECK_INTEGER)
        v = floor(v);
    return v;
}

/* A shipped deck with some of its numeric keys drawn anew, into out. */
static void random_deck(const char *name, char *out, size_t size)
{
    const struct sim_builtin *b = sim_builtin_find(name);
    const char *p, *end;
    char section[40] = "";
    size_t used = 0;

    assert_non_null(b);
    p = b->text;
    end = b->text + b->len;
    while (p < end && used + 1 < size) {
        const char *nl = memchr(p, '\n', (size_t)(end - p));
        size_t n = nl != NULL ? (size_t)(nl - p) : (size_t)(end - p);
        char line[512], key[64];
        const struct deck_key *k = NULL;

        snprintf(line, sizeof line, "%.*s", (int)n, p);
        p += n + (nl != NULL);
        if (sscanf(line, " [%39[^]]]", section) == 1) {
            used += (size_t)snprintf(out + used, size - used, "%s\n", line);
            continue;
        }
        if (sscanf(line, " %63[a-z0-9_] =", key) == 1)
            k = deck_key_find(section, key);
        if (k != NULL && (k->kind == DECK_NUMBER || k->kind == DECK_INTEGER)
            && uniform() < 0.35)
            used += (size_t)snprintf(out + used, size - used, "%s = %.9g\n", key, draw(k));
        else
            used += (size_t)snprintf(out + used, size - used, "%s\n", line);
    }
    out[used < size ? used : size - 1] = '\0';
}

struct watch {
    const struct sim *s;
    bool listing;                    /* the 1983 mode's arithmetic */
    bool ok;
    double last_ah;
    char why[200];
};

static bool finite_record(const struct sim_record *r)
{
    const double v[] = { r->t_s, r->sched_kmh, r->speed_kmh, r->deviation_kmh, r->f_roll_n,
                         r->f_air_n, r->f_accel_n, r->wheel_kw, r->motor_kw, r->engine_kw,
                         r->regen_kw, r->motor_rpm, r->engine_rpm, r->motor_v, r->armature_a,
                         r->battery_a, r->battery_kw, r->battery_v, r->discharge_pct,
                         r->charge_ah };

    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        if (!isfinite(v[i]))
            return false;
    return true;
}

/* One record against the invariants; false with why set.  listing: the
 * 1983 listing's arithmetic, whose last increment runs whole past an empty
 * pack (past_empty) and whose current can come out negative (a step of 0
 * with the engine turning the motor), so that its charge may fall. */
static bool record_holds(struct watch *w, const struct sim_record *r, bool listing,
                         bool past_empty)
{
    if (!finite_record(r))
        snprintf(w->why, sizeof w->why, "a value not finite at %.3f s", r->t_s);
    else if (r->speed_kmh < 0.0)
        snprintf(w->why, sizeof w->why, "speed %g km/h at %.3f s", r->speed_kmh, r->t_s);
    else if (r->discharge_pct < 0.0 || (r->discharge_pct > 100.0 + 1e-9 && !past_empty))
        snprintf(w->why, sizeof w->why, "discharge %g %% at %.3f s", r->discharge_pct, r->t_s);
    else if (!listing && r->charge_ah < w->last_ah - 1e-12 && !(r->regen_pack_kw > 0.0))
        snprintf(w->why, sizeof w->why, "the charge drawn fell at %.3f s", r->t_s);
    else {
        w->last_ah = r->charge_ah;
        return true;
    }
    return false;
}

/* A failing deck, written where it can be run again: its path. */
static const char *keep_deck(uint64_t seed, const char *text)
{
    static char path[512];
    const char *dir = getenv("TMPDIR");
    FILE *f;

    snprintf(path, sizeof path, "%s/evsim-property-%llu.deck", dir != NULL ? dir : "/tmp",
             (unsigned long long)seed);
    f = fopen(path, "w");
    if (f == NULL)
        return "not kept (cannot write it)";
    fputs(text, f);
    fclose(f);
    return path;
}

/* Each record against the invariants, until one breaks. */
static void watch_record(void *ctx, const struct sim_record *r)
{
    struct watch *w = ctx;
    struct sim_totals t;

    if (!w->ok)
        return;
    sim_get_totals(w->s, &t);
    w->ok = record_holds(w, r, w->listing, w->listing && t.end == SIM_END_BATTERY);
    increments++;
}

/* The deck cfg driven by spec (cls NULL: following the schedule) over a
 * short schedule; fails the test with the seed if an invariant breaks.  A
 * driver that cannot be made for the deck (a stage it cannot fit) is no
 * failure. */
static void drive(const struct sim_config *deck, const struct sim_driver_spec *spec,
                  const char *who, uint64_t seed, const char *text)
{
    int states = spec->cls != NULL ? sim_driver_states(spec, SIM_STAGE_DECK) : SIM_STAGE_DECK;
    struct sim_config cfg;
    struct sim_diags d = { .file = "prop.deck" };
    struct sim_schedule *sched = NULL;
    struct sim_driver *drv = NULL;
    struct sim *s = NULL;
    struct watch w = { .ok = true };
    struct sim_totals t;
    enum sim_status st;
    bool ok;

    if (sim_config_power_stage(deck, states, &cfg) != SIM_OK)
        return;
    cfg.schedule.cycle = SIM_CYCLE_J227A_B;
    cfg.schedule.repeat = 1;
    assert_int_equal(sim_schedule_make(&cfg.schedule, cfg.program.compat, &sched, &d), SIM_OK);
    if (sim_create(&cfg, sched, &s) != SIM_OK) {
        sim_schedule_free(sched);
        return;
    }
    sim_judge(s);
    if (spec->cls != NULL && sim_driver_create(spec, s, states, &drv, NULL) != SIM_OK) {
        sim_free(s);
        sim_schedule_free(sched);
        return;
    }
    w.s = s;
    w.listing = cfg.program.compat == SIM_COMPAT_1983;
    st = sim_drive(s, drv, drv != NULL ? 1.0 / SIM_SAMPLE_HZ : 1.0, watch_record, &w);
    /* A driver that fails, or a power balance that cannot be solved, is said
     * as a failure of the run, with its cause: not a wrong number. */
    if (st != SIM_EDRIVER && st != SIM_ENUMERIC)
        assert_int_equal(st, SIM_OK);
    ok = w.ok;
    sim_get_totals(s, &t);
    runs++;
    if (ok && cfg.program.compat == SIM_COMPAT_DEFAULT && t.battery_chemical_kwh > 1e-9) {
        /* The physics: the cells' V_B0 I_B is the terminal output plus the
         * I^2 R inside; the terminal's, the motor's input, the chopper's (or
         * the inverter's) loss and the auxiliaries'. */
        double chem = t.battery_chemical_kwh, sides = t.battery_kwh + t.battery_loss_kwh;
        double term = t.motor_input_kwh + t.controller_loss_kwh + t.aux_kwh;

        if (fabs(chem - sides) > 1e-6 * fmax(chem, 1e-3)
            || fabs(t.battery_kwh - term) > 1e-9 * fmax(t.battery_kwh, 1e-3)) {
            snprintf(w.why, sizeof w.why, "energy balance: cells %.9g, out and lost %.9g; "
                     "terminal %.9g, motor in and controller %.9g",
                     chem, sides, t.battery_kwh, term);
            ok = false;
        }
    }
    sim_driver_free(drv);
    sim_free(s);
    sim_schedule_free(sched);
    if (!ok)
        fail_msg("seed %llu, %s, %s: %s; the deck is %s", (unsigned long long)seed, who,
                 cfg.program.compat == SIM_COMPAT_1983 ? "1983" : "default", w.why,
                 keep_deck(seed, text));
}

static void random_decks(void **state)
{
    static const char *const shipped[] = { "testbed.deck", "testbed-chopper.deck",
                                           "testbed-electric.deck", "shunt-chopper-cvt.deck",
                                           "tesla-model3-rwd-2022.deck" };
    const char *given = getenv("EVSIM_PROPERTY_SEED");
    uint64_t first = given != NULL ? strtoull(given, NULL, 10) : 19831215;
    int accepted = 0, refused = 0;
    static char text[1 << 16];

    (void)state;
    for (int n = 0; n < (given != NULL ? 1 : DECKS); n++) {
        uint64_t seed = first + (uint64_t)n;
        struct sim_config base;
        struct sim_diags d = { .file = "prop.deck" };

        rng = seed * 0x9E3779B97F4A7C15ULL + 1;
        random_deck(shipped[seed % 5], text, sizeof text);
        sim_config_default(&base);
        if (sim_deck_parse(text, strlen(text), &base, &d) != SIM_OK) {
            char msg[600];

            /* Refused: where, by file and line, or the file and the keys. */
            assert_true(d.count > 0);
            for (int i = 0; i < d.count; i++) {
                sim_diag_format(&d, i, msg, sizeof msg);
                if (strncmp(msg, "prop.deck:", 10) != 0)
                    fail_msg("seed %llu: a refusal not naming the deck: %s",
                             (unsigned long long)seed, msg);
            }
            refused++;
            continue;
        }
        accepted++;
        for (int mode = 0; mode < 2; mode++) {
            base.program.compat = mode ? SIM_COMPAT_1983 : SIM_COMPAT_DEFAULT;
            drive(&base, &(struct sim_driver_spec){ .cls = NULL }, "the schedule", seed, text);
            for (size_t c = 0; sim_driver_class_at(c) != NULL; c++) {
                const struct sim_driver_class *cls = sim_driver_class_at(c);

                if (cls->arg != NULL)
                    continue;   /* a controller of the user's own: a program, not a table's */
                for (int v = cls->variant_min; v <= cls->variant_max; v++) {
                    struct sim_driver_spec spec = { .cls = cls, .variant = v };
                    char who[64];

                    sim_driver_describe(&spec, who, sizeof who);
                    drive(&base, &spec, who, seed, text);
                }
            }
        }
    }
    /* Both kinds were met: the ranges are wide enough to refuse some. */
    print_message("random decks: %d accepted and driven (%ld runs, %ld increments), %d refused at "
                  "their lines\n",
                  accepted, runs, increments, refused);
    if (given == NULL)
        assert_true(accepted > DECKS / 4);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(random_decks),
    };

    return RUN_TESTS(tests);
}
