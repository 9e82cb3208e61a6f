/*
 * bench.c - evsim's speed and memory figures (`make bench`; not a test):
 * the median time of one FUDS evaluation of the reference deck (backward-
 * facing, no output) over many runs, the same for the chopper deck, a range
 * run (88 km/h until empty), a design run, a dashboard-rate drive (1/8 s
 * increments, forward-facing), a car of today's FUDS (the Model 3 deck),
 * and the peak resident memory.
 * `tests/bench --json [RUNS]` prints the headline figures as one JSON
 * object (medians, microseconds) on the standard output, alone, so that a
 * JSON reader can take it; the table then goes to the standard error.  The sweep's rate is of
 * the whole `evsim sweep` process (./evsim, or $EVSIM), on every core.
 */
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include <gsl/gsl_errno.h>

#include "sim.h"

/* Where the table goes: the standard output, or with --json the standard error. */
static FILE *table;

static double now_s(void)
{
    struct timespec ts;

    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;

    return x < y ? -1 : x > y;
}

static void load(const char *name, struct sim_config *cfg, struct sim_schedule **sched)
{
    const struct sim_builtin *b = sim_builtin_find(name);
    struct sim_diags d = { .file = "bench" };

    sim_config_default(cfg);
    if (b == NULL || sim_deck_parse(b->text, b->len, cfg, &d) != SIM_OK
        || sim_schedule_make(&cfg->schedule, cfg->program.compat, sched, &d) != SIM_OK) {
        fprintf(stderr, "bench: cannot load %s\n", name);
        exit(1);
    }
}

/* One run to the end: backward-facing if cmd is NULL; judged, with the
 * drive quality evsim run reports. */
static double run_once(const struct sim_config *cfg, const struct sim_schedule *sched, double dt,
                       const struct sim_command *cmd, bool judged)
{
    struct sim *s;
    struct sim_record r;
    struct sim_totals t;
    double t0 = now_s();

    struct sim_quality q;

    if (sim_create(cfg, sched, &s) != SIM_OK)
        exit(1);
    if (judged)
        sim_judge(s);
    while (!sim_finished(s)) {
        if (sim_step(s, dt, cmd, &r) != SIM_OK) {
            fprintf(stderr, "bench: %s\n", sim_cause(s));
            exit(1);
        }
    }
    sim_get_totals(s, &t);
    if (judged && sim_get_quality(s, &q) != SIM_OK)
        exit(1);
    sim_free(s);
    return now_s() - t0;
}

/* The median of n times (sorted in place), and its line in the table. */
static double show(const char *what, double *t, int n)
{
    qsort(t, (size_t)n, sizeof *t, cmp_double);
    fprintf(table, "%-46s median %9.1f us   p10 %9.1f   p90 %9.1f   (%d runs)\n", what, t[n / 2] * 1e6,
           t[n / 10] * 1e6, t[n * 9 / 10] * 1e6, n);
    return t[n / 2] * 1e6;
}

/* Median (and spread) of n timed runs after a warm-up, microseconds. */
static double report(const char *what, const struct sim_config *cfg,
                     const struct sim_schedule *sched, double dt, const struct sim_command *cmd,
                     bool judged, int n)
{
    double *t = malloc((size_t)n * sizeof *t), med;

    run_once(cfg, sched, dt, cmd, judged);
    for (int i = 0; i < n; i++)
        t[i] = run_once(cfg, sched, dt, cmd, judged);
    med = show(what, t, n);
    free(t);
    return med;
}

/* A run by a driver of the report's at 1/8 s: the time of the drive alone,
 * its table (the microcomputer's) built before the clock starts. */
static double driven_once(const struct sim_config *cfg, const struct sim_schedule *sched,
                          const char *who)
{
    struct sim_driver_spec spec;
    struct sim_config staged;
    struct sim *s;
    struct sim_driver *d;
    int states;
    double t0;

    if (!sim_driver_parse(who, &spec))
        exit(1);
    states = sim_driver_states(&spec, SIM_STAGE_DECK);
    if (sim_config_power_stage(cfg, states, &staged) != SIM_OK
        || sim_create(&staged, sched, &s) != SIM_OK
        || sim_driver_create(&spec, s, states, &d, NULL) != SIM_OK) {
        fprintf(stderr, "bench: cannot set %s up\n", who);
        exit(1);
    }
    t0 = now_s();
    if (sim_drive(s, d, 0.125, NULL, NULL) != SIM_OK) {
        fprintf(stderr, "bench: %s\n", sim_cause(s));
        exit(1);
    }
    t0 = now_s() - t0;
    sim_driver_free(d);
    sim_free(s);
    return t0;
}

/* The scoring of a judged FUDS alone: its run first, untimed. */
static double judged_once(const struct sim_config *cfg, const struct sim_schedule *sched)
{
    struct sim *s;
    struct sim_quality q;
    double t0;

    if (sim_create(cfg, sched, &s) != SIM_OK)
        exit(1);
    sim_judge(s);
    if (sim_drive(s, NULL, 1.0, NULL, NULL) != SIM_OK)
        exit(1);
    t0 = now_s();
    if (sim_get_quality(s, &q) != SIM_OK)
        exit(1);
    t0 = now_s() - t0;
    sim_free(s);
    return t0;
}

/* n of them after a warm-up, as report() does. */
static double report_each(const char *what, double (*once)(const struct sim_config *,
                                                           const struct sim_schedule *,
                                                           const char *),
                          const struct sim_config *cfg, const struct sim_schedule *sched,
                          const char *who, int n)
{
    double *t = malloc((size_t)n * sizeof *t), med;

    once(cfg, sched, who);
    for (int i = 0; i < n; i++)
        t[i] = once(cfg, sched, who);
    med = show(what, t, n);
    free(t);
    return med;
}

static double judged_of(const struct sim_config *cfg, const struct sim_schedule *sched,
                        const char *who)
{
    (void)who;
    return judged_once(cfg, sched);
}

/* Designs a second of a whole `evsim sweep` of 21 x 11 designs over the
 * FUDS on every core, the best of three; 0 if it cannot be run. */
static double sweep_rate(void)
{
    const char *evsim = getenv("EVSIM") != NULL ? getenv("EVSIM") : "./evsim";
    char cmd[600];
    double best = 0.0;

    snprintf(cmd, sizeof cmd,
             "%s sweep --motor-kw 4:14:0.5 --battery-kg 200:700:50 --csv /dev/null --no-history",
             evsim);
    for (int i = 0; i < 3; i++) {
        double t0 = now_s();

        if (system(cmd) != 0)
            return 0.0;
        t0 = now_s() - t0;
        best = 231.0 / t0 > best ? 231.0 / t0 : best;
    }
    fprintf(table, "%-46s best of 3 %8.0f designs/s (231 designs)\n", "evsim sweep, whole process",
           best);
    return best;
}

int main(int argc, char **argv)
{
    struct sim_config ref, chop, cruise, m3;
    struct sim_schedule *udds, *udds_c, *cruise_s, *udds_m3;
    struct sim_command pedal_m3 = { 0, 100.0, 0.0, -1 };
    struct sim_command pedal = { 3, 0.0, 0.0, -1 };
    struct rusage ru;
    bool json = argc > 1 && strcmp(argv[1], "--json") == 0;
    int n = argc > 1 + json ? atoi(argv[1 + json]) : 400;
    double backward, forward, quality, c1983, sweep, modern;

    gsl_set_error_handler_off();
    load("testbed.deck", &ref, &udds);
    load("testbed-chopper.deck", &chop, &udds_c);
    load("tesla-model3-rwd-2022.deck", &m3, &udds_m3);
    cruise = ref;
    cruise.schedule.cycle = SIM_CYCLE_CRUISE;
    cruise.schedule.cruise_kmh = 88.0;
    cruise.schedule.repeat = 0;
    {
        struct sim_diags d = { .file = "bench" };

        if (sim_schedule_make(&cruise.schedule, SIM_COMPAT_DEFAULT, &cruise_s, &d) != SIM_OK)
            return 1;
    }
    table = json ? stderr : stdout;
    fprintf(table, "evsim benchmark (%s)\n", n == 400 ? "default run counts" : "custom run counts");
    if (n < 1) {
        fprintf(stderr, "usage: bench [--json] [RUNS]\n");
        return 2;
    }
    backward = report("FUDS, testbed.deck (backward, 1 s)", &ref, udds, 1.0, NULL, false, n);
    report("FUDS, testbed.deck, judged (backward, 1 s)", &ref, udds, 1.0, NULL, true, n);
    quality = report_each("  drive-quality scoring of it alone", judged_of, &ref, udds, NULL, n);
    report("FUDS, testbed-chopper.deck (backward, 1 s)", &chop, udds_c, 1.0, NULL, false, n);
    /* A car of today: its FUDS is as many increments as the 1983 car's. */
    modern = report("FUDS, tesla-model3-rwd-2022.deck (backward, 1 s)", &m3, udds_m3, 1.0, NULL,
                    false, n);
    report("FUDS, tesla-model3-rwd-2022.deck (forward, 1/8 s)", &m3, udds_m3, 0.125, &pedal_m3,
           false, n / 8 + 1);
    {
        struct sim_config c83 = ref;

        c83.program.compat = SIM_COMPAT_1983;
        c1983 = report("FUDS, testbed.deck, 1983 mode (backward, 1 s)", &c83, udds, 1.0, NULL,
                       false, n / 4 + 1);
    }
    report("FUDS, testbed.deck (backward, 1/8 s)", &ref, udds, 0.125, NULL, false, n / 8 + 1);
    report("FUDS, testbed.deck (forward, step 3, 1/8 s)", &ref, udds, 0.125, &pedal, false,
           n / 8 + 1);
    forward = report_each("FUDS, testbed.deck, micro 3 (forward, 1/8 s)", driven_once, &ref,
                          udds, "micro:3", n / 8 + 1);
    report("range at 88 km/h until empty (backward, 1 s)", &cruise, cruise_s, 1.0, NULL, false,
           n / 40 + 1);
    {
        struct sim_config d = ref;
        struct sim_config final;
        struct sim_totals tot;
        double t0, best = 1e9;

        d.hybrid.present = false;
        d.program.max_discharge_pct = 100.0;
        d.program.max_deviation_kmh = 25.0;
        for (int i = 0; i < 5; i++) {
            t0 = now_s();
            if (sim_design(&d, cruise_s, 1.0, NULL, NULL, &final, &tot) != SIM_OK)
                return 1;
            if (now_s() - t0 < best)
                best = now_s() - t0;
        }
        fprintf(table, "%-46s best of 5 %8.1f ms   (%.0f kW, %.0f kg)\n",
               "design, electric testbed to 88 km/h range", best * 1e3, final.motor.rated_kw,
               final.battery.mass_kg);
    }
    sweep = sweep_rate();
    getrusage(RUSAGE_SELF, &ru);
    fprintf(table, "%-46s %9ld kB\n", "peak resident memory", ru.ru_maxrss);
    if (json)
        printf("{\"fuds_backward_us\": %.1f, \"fuds_forward_us\": %.1f, \"quality_us\": %.1f, "
               "\"compat1983_us\": %.1f, \"model3_fuds_backward_us\": %.1f, "
               "\"sweep_designs_per_s\": %.0f, \"peak_rss_kb\": %ld}\n",
               backward, forward, quality, c1983, modern, sweep, ru.ru_maxrss);
    sim_schedule_free(udds);
    sim_schedule_free(udds_c);
    sim_schedule_free(udds_m3);
    sim_schedule_free(cruise_s);
    return 0;
}
