/*
 * cmd_sweep.c - `evsim sweep [DECK]`: every design on a grid of motor
 * ratings, pack masses and any deck keys, each run as `evsim run` runs it,
 * one row each (CSV or JSON lines), threads across the cores, a shard of
 * the grid for a cluster, and the carpet as a heat map.
 */
#include <malloc.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/ioctl.h>
#include <time.h>
#include <unistd.h>

#include "batch.h"
#include "cli.h"
#include "cmd.h"
#include "fail.h"
#include "heatmap.h"
#include "json.h"
#include "options.h"
#include "output.h"
#include "parse.h"
#include "report.h"
#include "savefile.h"
#include "say.h"
#include "setup.h"
#include "sim.h"
#include "sweep.h"
#include "sweep_figure.h"
#include "sweep_judge.h"

#define USAGE "[DECK] --motor-kw A:B:STEP --battery-kg A:B:STEP [OPTIONS] | --join FILE..."
#define MAX_VARY (SWEEP_MAX_AXES - 2)
#define MAX_MAPS 16
#define MAX_JOBS 256
#define SWEEP_SVG_MAX 2000                  /* an SVG axis's values: its cells a third of a pixel */

static int usage_error(const char *what)
{
    return parse_usage_error("sweep", USAGE, what);
}

/* sweep's own options. */
struct sweep_own {
    const char *motor, *battery;         /* A:B:STEP, or NULL: the deck's */
    const char *vary[MAX_VARY];
    int nvary;
    const char *csv;
    bool json, keep;
    int jobs;                            /* 0: every online CPU */
    int shard_k, shard_n;
    const char *plot;
    const char *require[JUDGE_MAX_REQUIRE];
    int nreq;
    const char *pareto;
    const char *svg;
};

enum sweep_opt { OPT_MOTOR, OPT_BATTERY, OPT_VARY, OPT_CSV, OPT_JSON, OPT_JOBS, OPT_SHARD,
                 OPT_PLOT, OPT_REQUIRE, OPT_PARETO, OPT_SVG, OPT_NO_HISTORY };

static const struct option_def sweep_options[] = {
    { "motor-kw", "A:B:STEP", "motor ratings from A to B kW, each rescaled by Eq 38-39",
      OPT_MOTOR, NULL },
    { "battery-kg", "A:B:STEP", "pack masses from A to B kg, resistances by Eq 58", OPT_BATTERY,
      NULL },
    { "vary", "SECTION.KEY=A:B:STEP", "a deck key's values as another axis (up to 4)", OPT_VARY,
      NULL },
    { "csv", "FILE|-", "the rows as CSV to a file or the standard output (the default: -)",
      OPT_CSV, NULL },
    { "json", NULL, "the rows as JSON lines, one object a design, to the standard output",
      OPT_JSON, NULL },
    { "jobs", "N", "threads to run designs in (every online CPU)", OPT_JOBS, NULL },
    { "shard", "K/N", "only the K-th of N interleaved parts of the grid (K from 1)", OPT_SHARD,
      NULL },
    { "plot", "KEY", "a heat map of a figure (range_km, endurance_min, ...) over motor x battery",
      OPT_PLOT, NULL },
    { "require", "EXPR", "a design must meet FIGURE<=V, >=, < or > (repeatable: all of them)",
      OPT_REQUIRE, NULL },
    { "pareto", "A,B", "the designs no other beats on two figures ('-B': B made small)",
      OPT_PARETO, NULL },
    { "svg", "FILE", "the --plot figure's carpet as an SVG figure, kept whole", OPT_SVG, NULL },
    { "no-history", NULL, "do not keep the sweep in the history", OPT_NO_HISTORY, NULL },
    { NULL, NULL, NULL, 0, NULL },
};

static int take_own(void *ctx, int id, const char *value, struct fail *why)
{
    struct sweep_own *own = ctx;
    long k, n;

    /* Each option by its name, and no default: a new option without its
     * case is a warning (-Wswitch), not one that turns the history off. */
    switch ((enum sweep_opt)id) {
    case OPT_MOTOR:
        own->motor = value;
        return 0;
    case OPT_BATTERY:
        own->battery = value;
        return 0;
    case OPT_VARY:
        if (own->nvary >= MAX_VARY) {
            return fail_add(why, EXIT_BAD_INPUT, "", "--vary %s: at most %d --vary keys", value,
                            MAX_VARY);
        }
        own->vary[own->nvary++] = value;
        return 0;
    case OPT_CSV:
        own->csv = value;
        return 0;
    case OPT_JSON:
        own->json = true;
        return 0;
    case OPT_JOBS:
        if (!cli_whole(value, 1, MAX_JOBS, &n)) {
            return fail_add(why, EXIT_BAD_INPUT, "",
                            "--jobs %s: expected a number of threads from 1 to %d", value,
                            MAX_JOBS);
        }
        own->jobs = (int)n;
        return 0;
    case OPT_SHARD: {
        char kbuf[32];
        const char *slash = strchr(value, '/');

        if (slash == NULL || (size_t)(slash - value) >= sizeof kbuf)
            goto bad_shard;
        snprintf(kbuf, sizeof kbuf, "%.*s", (int)(slash - value), value);
        if (!cli_whole(slash + 1, 1, 1000000, &n) || !cli_whole(kbuf, -1000000000, 1000000000, &k))
            goto bad_shard;
        if (k < 1 || k > n) {
            return fail_add(why, EXIT_BAD_INPUT, "",
                            "--shard %s: shard %ld is not one of the %ld; expected K from 1 to %ld",
                            value, k, n, n);
        }
        own->shard_k = (int)k;
        own->shard_n = (int)n;
        return 0;
    bad_shard:
        return fail_add(why, EXIT_BAD_INPUT, "",
                        "--shard %s: expected K/N, the K-th of N parts (whole numbers, 1 <= K <= "
                        "N, N at most 1000000)",
                        value);
    }
    case OPT_PLOT:
        own->plot = value;
        return 0;
    case OPT_REQUIRE:
        if (own->nreq >= JUDGE_MAX_REQUIRE) {
            return fail_add(why, EXIT_BAD_INPUT, "", "--require %s: at most %d requirements",
                            value, JUDGE_MAX_REQUIRE);
        }
        own->require[own->nreq++] = value;
        return 0;
    case OPT_PARETO:
        own->pareto = value;
        return 0;
    case OPT_SVG:
        own->svg = value;
        return 0;
    case OPT_NO_HISTORY:
        own->keep = false;
        return 0;
    }
    return fail_add(why, 1, "", "sweep: option %d has no meaning here", id);
}

/* The summary's figures' names, as every row has them (from a run that
 * came to nothing: only the names are wanted). */
static int figure_names(const struct sim_config *cfg, struct report_figure *fig)
{
    struct sim_totals t;
    struct sim_quality q;

    memset(&t, 0, sizeof t);
    memset(&q, 0, sizeof q);
    return report_summary_figures(cfg, &t, &q, fig);
}

/* A size axis: given (checked at both ends as the deck's key would be),
 * or the deck's one value. */
static int size_axis(const char *opt, const char *column, const char *text,
                     const struct sim_config *read, const char *sec, const char *key, double deck,
                     struct sweep_axis *ax)
{
    char name[200], why[200], v[40];
    struct sim_config scratch = *read;
    struct fail fail;

    memset(ax, 0, sizeof *ax);
    fail_clear(&fail);
    snprintf(ax->name, sizeof ax->name, "%s", column);
    if (text == NULL) {
        ax->a = ax->b = deck;
        ax->step = 1.0;
        ax->decimals = -1;
        ax->n = 1;
        return 0;
    }
    snprintf(name, sizeof name, "--%s %s", opt, text);
    if (!sweep_axis_parse(text, ax, why, sizeof why)) {
        say_error("%s: %s", name, why);
        return EXIT_BAD_INPUT;
    }
    for (int end = 0; end < 2; end++) {
        sweep_number_text(sweep_axis_value(ax, end == 0 ? 0 : ax->n - 1), v, sizeof v);
        if (setup_set_key(&scratch, name, sec, key, v, &fail) != 0)
            return say_fail(&fail);
    }
    return 0;
}

/* A --vary axis: a key the deck has, every value of it checked now as
 * --set checks it (a design with a bad value is the command line's
 * mistake, not a design that failed). */
static int vary_axis(const char *arg, const struct run_options *o, const struct sim_config *read,
                     struct sweep_axis *ax)
{
    char name[300], why[200], v[40];
    struct fail fail;
    const char *text;

    memset(ax, 0, sizeof *ax);
    fail_clear(&fail);
    snprintf(name, sizeof name, "--vary %s", arg);
    if (!setup_split_key(arg, ax->sec, sizeof ax->sec, ax->key, sizeof ax->key, &text)) {
        say_error("%s: expected SECTION.KEY=A:B:STEP, a deck key and its values "
                  "(vehicle.drag_coefficient=0.3:0.45:0.05)",
                  name);
        return EXIT_BAD_INPUT;
    }
    {
        char full[sizeof ax->name];

        snprintf(full, sizeof full, "%s.%s", ax->sec, ax->key);
        memcpy(ax->name, full, sizeof full);
    }
    /* The schedule is made once for every design. */
    if (strcasecmp(ax->sec, "schedule") == 0 && strcasecmp(ax->key, "time_step_s") != 0
        && strcasecmp(ax->key, "repeat") != 0) {
        say_error("%s: every design runs over the one schedule; of [schedule] a sweep varies "
                  "time_step_s and repeat (--schedule or --set chooses the schedule)",
                  name);
        return EXIT_BAD_INPUT;
    }
    /* Every design is resized to the size axes (the deck's sizes when they
     * are not given), which would undo a rating or a mass set here. */
    if ((strcasecmp(ax->sec, "motor") == 0 && strcasecmp(ax->key, "rated_power_kw") == 0)
        || (strcasecmp(ax->sec, "battery") == 0 && strcasecmp(ax->key, "mass_kg") == 0)) {
        bool motor = strcasecmp(ax->sec, "motor") == 0;

        say_error("%s: every design is resized to the %s axis (the deck's %s without it); "
                  "give the %s as %s A:B:STEP",
                  name, motor ? "--motor-kw" : "--battery-kg", motor ? "rating" : "mass",
                  motor ? "ratings" : "masses", motor ? "--motor-kw" : "--battery-kg");
        return EXIT_BAD_INPUT;
    }
    if (!sweep_axis_parse(text, ax, why, sizeof why)) {
        say_error("%s: %s", name, why);
        return EXIT_BAD_INPUT;
    }
    for (long long i = 0; i < ax->n; i++) {
        struct sim_config scratch = *read;
        const char *opt = setup_overridden(o, ax->sec, ax->key, sweep_axis_value(ax, i));

        sweep_number_text(sweep_axis_value(ax, i), v, sizeof v);
        /* An option that decides the key for every design would make the
         * axis a column of values no design ran with. */
        if (opt != NULL && strcmp(opt, "--controller") == 0) {
            say_error("%s: a driver (--controller) runs at 1/8 s at most, so %s s would run at "
                      "0.125 s; vary time_step_s up to 0.125",
                      name, v);
            return EXIT_BAD_INPUT;
        }
        if (opt != NULL) {
            say_error("%s: %s sets %s.%s for every design; give the one or the other", name,
                      opt, ax->sec, ax->key);
            return EXIT_BAD_INPUT;
        }
        if (setup_set_key(&scratch, name, ax->sec, ax->key, v, &fail) != 0)
            return say_fail(&fail);
    }
    return 0;
}

/* Where the rows go, the map's figures, and how far the sweep has come. */
struct emit {
    const struct sweep *sw;
    FILE *out;                           /* CSV or JSON lines; NULL for none */
    bool json;
    int nfig;                            /* the header's figures: a failed row's empty fields */
    int plot;                            /* the figure's index in a row, or -1 */
    double *z;                           /* [map][motor][battery] */
    unsigned char *mark;                 /* as z: what the map marks a design as, or NULL */
    struct sweep_judge *judge;           /* requirements, the Pareto set, the best */
    bool judge_failed;                   /* out of memory for the Pareto set */
    long long count;
    struct timespec start, last;
    bool progress, shown;
    int failed;
};

static double since(const struct timespec *a, const struct timespec *b)
{
    return (double)(b->tv_sec - a->tv_sec) + (double)(b->tv_nsec - a->tv_nsec) / 1e9;
}

/* A CSV field (RFC 4180): quoted if it holds a comma, a quote or a line end. */
static void csv_text(FILE *f, const char *s)
{
    if (strpbrk(s, ",\"\r\n") == NULL) {
        fputs(s, f);
        return;
    }
    fputc('"', f);
    for (; *s != '\0'; s++) {
        if (*s == '"')
            fputc('"', f);
        fputc(*s, f);
    }
    fputc('"', f);
}

static void put_csv_header(FILE *f, const struct sweep *sw, const struct report_figure *fig,
                           int nfig, bool judged)
{
    for (int a = 0; a < sw->naxes; a++)
        fprintf(f, "%s,", sw->axes[a].name);
    fputs("status,why", f);
    for (int i = 0; i < nfig; i++)
        fprintf(f, ",%s", fig[i].key);
    /* With requirements, whether each design meets them, and which it fails. */
    if (judged)
        fputs(",meets,fails", f);
    fputs("\r\n", f);
}

/* A row, and with requirements whether it meets them and those it fails. */
static void put_row(const struct emit *e, const struct sweep_row *row, bool meets,
                    unsigned failed)
{
    bool judged = e->judge->nreq > 0;
    char v[40], fails[JUDGE_MAX_REQUIRE * 130];

    if (e->json) {
        struct json j;

        json_start(&j, e->out);
        json_object(&j, NULL);
        /* Each axis's value as the command line gives it to a run. */
        for (int a = 0; a < e->sw->naxes; a++)
            json_number_digits(&j, e->sw->axes[a].name, row->values[a],
                               sweep_number_digits(row->values[a]));
        json_string(&j, "status", row->rc == 0 ? "ok" : "failed");
        if (row->rc == 0)
            report_json_figures(&j, row->fig, row->nfig);
        else
            json_string(&j, "why", row->why);
        if (judged) {
            json_string(&j, "meets", meets ? "yes" : "no");
            json_array(&j, "fails");
            for (int i = 0; i < e->judge->nreq; i++) {
                if (failed & (1u << i))
                    json_string(&j, NULL, e->judge->req[i].text);
            }
            json_end_array(&j);
        }
        json_end_object(&j);
        fputc('\n', e->out);
        return;
    }
    for (int a = 0; a < e->sw->naxes; a++) {
        sweep_number_text(row->values[a], v, sizeof v);
        fprintf(e->out, "%s,", v);
    }
    fputs(row->rc == 0 ? "ok," : "failed,", e->out);
    csv_text(e->out, row->why);
    /* A design that did not run has no figures: empty fields, so that
     * every row has the header's columns. */
    for (int i = 0; i < e->nfig; i++) {
        fputc(',', e->out);
        if (i >= row->nfig)
            continue;
        if (row->fig[i].word != NULL)
            fputs(row->fig[i].word, e->out);
        else if (isfinite(row->fig[i].v))
            fprintf(e->out, REPORT_NUMBER_FORMAT, row->fig[i].v);
    }
    if (judged) {
        judge_fails_text(e->judge, failed, fails, sizeof fails);
        fputs(meets ? ",yes," : ",no,", e->out);
        csv_text(e->out, fails);
    }
    fputs("\r\n", e->out);
}

/* Where design `index` is in the maps' arrays: [map][motor][battery]. */
static long long map_cell(const struct sweep *sw, long long index)
{
    long long nm = sw->axes[0].n, nb = sw->axes[1].n, per = sw->total / (nm * nb);

    return (index % per * nm + index / (sw->total / nm)) * nb + index / per % nb;
}

static void each_row(void *ctx, const struct sweep_row *row)
{
    struct emit *e = ctx;
    bool meets;
    unsigned failed;

    if (judge_row(e->judge, row, &meets, &failed) != 0)
        e->judge_failed = true;
    if (e->out != NULL)
        put_row(e, row, meets, failed);
    if (row->rc != 0)
        e->failed++;
    if (e->z != NULL && row->rc == 0)
        e->z[map_cell(e->sw, row->index)] = row->fig[e->plot].v;
    if (e->mark != NULL && row->rc == 0 && !meets)
        e->mark[map_cell(e->sw, row->index)] |= HEATMAP_FAILS;
}

/* How far the sweep has come, from the designs run (the rows come a chunk
 * at a time, after its designs have run). */
static void each_done(void *ctx, long long done)
{
    struct emit *e = ctx;
    struct timespec now;

    clock_gettime(CLOCK_MONOTONIC, &now);
    /* Only a sweep that takes a while says how far it has come. */
    if (since(&e->start, &now) < 1.0 || (e->shown && since(&e->last, &now) < 0.25))
        return;
    e->last = now;
    e->shown = true;
    fprintf(stderr, "\r\033[Kevsim: sweep: %lld of %lld designs, %.0f s, about %.0f s to go",
            done, e->count, since(&e->start, &now),
            since(&e->start, &now) * (double)(e->count - done) / (double)done);
}

/* Map m's --vary values, ", KEY = V" each, into buf. */
static void map_values(const struct sweep *sw, long long m, char *buf, size_t n)
{
    size_t used = 0;

    buf[0] = '\0';
    for (int a = sw->naxes - 1; a >= 2 && used < n; a--) {
        char v[40];

        sweep_number_text(sweep_axis_value(&sw->axes[a], m % sw->axes[a].n), v, sizeof v);
        used += (size_t)snprintf(buf + used, n - used, ", %s = %s", sw->axes[a].name, v);
        m /= sw->axes[a].n;
    }
}

/* The maps: one for each combination of the --vary keys' values. */
static void print_maps(const struct sweep *sw, const struct emit *e, const char *key,
                       const char *deck)
{
    long long nm = sw->axes[0].n, nb = sw->axes[1].n, maps = sw->total / (nm * nb);
    double *x = malloc((size_t)nm * sizeof *x), *y = malloc((size_t)nb * sizeof *y);
    struct winsize ws;
    bool tty = isatty(STDOUT_FILENO);
    const char *nc = getenv("NO_COLOR"), *term = getenv("TERM");
    struct heatmap h = {
        .x_name = "motor_kw (rated motor power, kW)",
        .y_name = "battery_kg",
        .nx = (int)nm,
        .ny = (int)nb,
        .color = tty && (nc == NULL || nc[0] == '\0') && term != NULL
                 && strcmp(term, "dumb") != 0,
        .width = 80,
        .height = 40,
    };
    char title[600];

    if (x == NULL || y == NULL) {
        say_error("out of memory for the heat map");
        free(x);
        free(y);
        return;
    }
    if (tty && ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col >= 20) {
        h.width = ws.ws_col;
        h.height = ws.ws_row > 30 ? ws.ws_row - 18 : 12;
    }
    for (long long i = 0; i < nm; i++)
        x[i] = sweep_axis_value(&sw->axes[0], i);
    for (long long i = 0; i < nb; i++)
        y[i] = sweep_axis_value(&sw->axes[1], i);
    h.x = x;
    h.y = y;
    for (long long m = 0; m < maps; m++) {
        int used = snprintf(title, sizeof title, "%s over motor_kw x battery_kg: %s", key, deck);

        map_values(sw, m, title + used, sizeof title - (size_t)used);
        h.title = title;
        h.z = e->z + m * nm * nb;
        h.mark = e->mark != NULL ? e->mark + m * nm * nb : NULL;
        if (m > 0)
            fputc('\n', stdout);
        heatmap_print(stdout, &h);
    }
    free(x);
    free(y);
}

/* The history's one row for the sweep: what it ran over, in its shares. */
static void keep(const struct run_setup *setup, const struct sweep *sw, const struct sweep_own *own)
{
    struct sim_totals t;
    struct sim_quality q;
    struct fail note;
    char who[64], grid[200];
    int used;

    memset(&t, 0, sizeof t);
    memset(&q, 0, sizeof q);
    if (setup->driver.cls != NULL)
        sim_driver_describe(&setup->driver, who, sizeof who);
    else
        snprintf(who, sizeof who, "schedule");
    used = snprintf(grid, sizeof grid, "%lld designs: motor_kw %s, battery_kg %s",
                    sweep_shard_count(sw), own->motor != NULL ? own->motor : "the deck's",
                    own->battery != NULL ? own->battery : "the deck's");
    for (int i = 0; i < own->nvary && used < (int)sizeof grid; i++)
        used += snprintf(grid + used, sizeof grid - (size_t)used, ", %s", own->vary[i]);
    if (sw->shard_n > 1 && used < (int)sizeof grid)
        snprintf(grid + used, sizeof grid - (size_t)used, ", shard %d/%d", sw->shard_k,
                 sw->shard_n);
    fail_clear(&note);
    batch_keep("sweep", setup, who, grid, setup->states, &t, &q, "", &note);
    say_fail(&note);
}

/* The grid from the options: the sizes first, then the --vary keys, the
 * last varying fastest. */
static int make_grid(struct sweep *sw, const struct sweep_own *own, const struct run_options *o,
                     const struct run_setup *s)
{
    int rc = size_axis("motor-kw", "motor_kw", own->motor, &s->read, "motor", "rated_power_kw",
                       s->read.motor.rated_kw, &sw->axes[0]);

    if (rc == 0)
        rc = size_axis("battery-kg", "battery_kg", own->battery, &s->read, "battery", "mass_kg",
                       s->read.battery.mass_kg, &sw->axes[1]);
    if (rc != 0)
        return rc;
    sw->motor_axis = 0;
    sw->battery_axis = 1;
    sw->naxes = 2;
    for (int i = 0; i < own->nvary; i++) {
        rc = vary_axis(own->vary[i], o, &s->read, &sw->axes[sw->naxes]);
        if (rc != 0)
            return rc;
        for (int a = 2; a < sw->naxes; a++) {
            if (strcasecmp(sw->axes[a].name, sw->axes[sw->naxes].name) == 0) {
                say_error("--vary %s: the key is varied twice", own->vary[i]);
                return EXIT_BAD_INPUT;
            }
        }
        sw->naxes++;
    }
    sw->total = 1;
    for (int a = 0; a < sw->naxes; a++) {
        if ((double)sw->total * (double)sw->axes[a].n > (double)SWEEP_MAX_DESIGNS) {
            double all = 1.0;

            for (int b = 0; b < sw->naxes; b++)
                all *= (double)sw->axes[b].n;
            say_error("sweep: a grid of %.0f designs is more than %lld (10^7); take a coarser "
                      "STEP or a smaller range",
                      all, SWEEP_MAX_DESIGNS);
            return EXIT_BAD_INPUT;
        }
        sw->total *= sw->axes[a].n;
    }
    return 0;
}

/* n with a comma between each three digits: 10,605. */
static void count_text(long long n, char *buf, size_t size)
{
    char digits[32];
    int len = snprintf(digits, sizeof digits, "%lld", n), used = 0;

    for (int i = 0; i < len && used + 2 < (int)size; i++) {
        if (i > 0 && digits[i - 1] != '-' && (len - i) % 3 == 0)
            buf[used++] = ',';
        buf[used++] = digits[i];
    }
    buf[used] = '\0';
}

/* A design by its axes' values: "14 kW, 520 kg, vehicle.payload_kg 100". */
static void design_text(const struct sweep *sw, const double *values, char *buf, size_t size)
{
    size_t used = 0;

    buf[0] = '\0';
    for (int a = 0; a < sw->naxes && used < size; a++) {
        char v[40];

        sweep_number_text(values[a], v, sizeof v);
        used += (size_t)snprintf(buf + used, size - used, "%s%s%s%s", a == 0 ? "" : ", ",
                                 a == sw->motor_axis || a == sw->battery_axis ? "" : sw->axes[a].name,
                                 a == sw->motor_axis || a == sw->battery_axis ? "" : " ", v);
        if (a == sw->motor_axis || a == sw->battery_axis)
            used += (size_t)snprintf(buf + used, size - used, " %s",
                                     a == sw->motor_axis ? "kW" : "kg");
    }
}

/* A figure's value with the unit its name ends in: "96.2 km", "3.1 km/h". */
static void figure_text(const char *key, double v, char *buf, size_t size)
{
    static const struct {
        const char *suffix, *unit;
    } units[] = { { "_per_km", "$/km" }, { "_kmh", "km/h" }, { "_km", "km" }, { "_min", "min" },
                  { "_kwh", "kWh" },     { "_pct", "%" },    { "_s", "s" },   { "_l", "L" } };
    size_t klen = strlen(key);

    for (size_t i = 0; i < sizeof units / sizeof units[0]; i++) {
        size_t n = strlen(units[i].suffix);

        if (klen > n && strcmp(key + klen - n, units[i].suffix) == 0) {
            snprintf(buf, size, "%.4g %s", v, units[i].unit);
            return;
        }
    }
    snprintf(buf, size, "%s %.4g", key, v);
}

/* The Pareto set, a line a design, in order. */
static void print_pareto(FILE *f, const struct sweep *sw, struct sweep_judge *j)
{
    const struct objective *p = j->pareto;
    char design[400], a[64], b[64];

    judge_front_sorted(j);
    fprintf(f, "pareto: %zu design%s that no other beats on both %s (%s) and %s (%s)%s:\n",
            j->nfront, j->nfront == 1 ? "" : "s", p[0].key, p[0].sign > 0 ? "more" : "less",
            p[1].key, p[1].sign > 0 ? "more" : "less",
            j->nreq > 0 ? ", of those that meet the requirements" : "");
    for (size_t i = 0; i < j->nfront; i++) {
        design_text(sw, j->front[i].values, design, sizeof design);
        figure_text(p[0].key, j->front[i].a * p[0].sign, a, sizeof a);
        figure_text(p[1].key, j->front[i].b * p[1].sign, b, sizeof b);
        fprintf(f, "  %s: %s, %s\n", design, a, b);
    }
}

/* The answer in a line: the best design of those that meet the
 * requirements, how many do; or that none does, and what failed most. */
static void print_answer(FILE *f, const struct sweep *sw, struct sweep_judge *j, long long count)
{
    char design[400], value[64], met[32], all[32], most[32];

    count_text(j->met, met, sizeof met);
    count_text(count, all, sizeof all);
    if (j->nreq > 0 && j->met == 0) {
        int worst = judge_most_failed(j);

        if (worst < 0) {
            fprintf(f, "best: none: no design of %s ran\n", all);
            return;
        }
        count_text(j->failed_by[worst], most, sizeof most);
        fprintf(f, "best: none: no design of %s meets the %d requirement%s; %s failed most (%s "
                   "of %s)\n",
                all, j->nreq, j->nreq == 1 ? "" : "s", j->req[worst].text, most, all);
        return;
    }
    if (!j->has_best) {
        if (j->nreq > 0)
            fprintf(f, "%s of %s designs meet the %d requirement%s\n", met, all, j->nreq,
                    j->nreq == 1 ? "" : "s");
        return;
    }
    design_text(sw, j->best.values, design, sizeof design);
    figure_text(j->best_by.key, j->best.a * j->best_by.sign, value, sizeof value);
    if (j->nreq > 0)
        fprintf(f, "best: %s: %s, meets %d of %d (%s of %s do)\n", design, value, j->nreq,
                j->nreq, met, all);
    else
        fprintf(f, "best: %s: %s (%s the %s of %s designs)\n", design, value,
                j->best_by.sign > 0 ? "the most" : "the least", j->best_by.key, all);
}

/* The map's marks of the Pareto set and the best, once the rows are in. */
static void mark_front(const struct emit *e)
{
    const struct sweep_judge *j = e->judge;

    for (size_t i = 0; i < j->nfront; i++)
        e->mark[map_cell(e->sw, j->front[i].index)] |= HEATMAP_PARETO;
    if (j->has_best)
        e->mark[map_cell(e->sw, j->best.index)] |= HEATMAP_BEST;
}

/* --svg FILE: the carpet of the --plot figure, written whole or not at all. */
static int write_svg(const struct sweep *sw, const struct emit *e, const char *key,
                     const char *deck, const char *path)
{
    long long nm = sw->axes[0].n, nb = sw->axes[1].n, maps = sw->total / (nm * nb);
    double x[SWEEP_SVG_MAX], y[SWEEP_SVG_MAX];
    char titles[MAX_MAPS][400], title[600];
    const char *panel[MAX_MAPS];
    struct sweep_carpet c = { title, key, x, y, (int)nm, (int)nb, (int)maps, panel, e->z,
                              e->mark };
    struct savefile save;
    const char *why;

    for (long long i = 0; i < nm; i++)
        x[i] = sweep_axis_value(&sw->axes[0], i);
    for (long long i = 0; i < nb; i++)
        y[i] = sweep_axis_value(&sw->axes[1], i);
    for (long long m = 0; m < maps; m++) {
        map_values(sw, m, titles[m], sizeof titles[m]);
        /* Past its ", ". */
        panel[m] = titles[m][0] != '\0' ? titles[m] + 2 : NULL;
    }
    snprintf(title, sizeof title, "%s over motor rating and battery mass: %s", key, deck);
    if (savefile_open(&save, path, &why) != 0) {
        fprintf(stderr, "%s: cannot write: %s\n", path, why);
        return 1;
    }
    sweep_figure_write(&c, save.f, NULL);
    if (savefile_commit(&save, &why) != 0) {
        fprintf(stderr, "%s: cannot write: %s\n", path, why);
        return 1;
    }
    return 0;
}

/* Everything checked, the grid made: run it and print. */
static int sweep_print(struct sweep *sw, const struct sweep_own *own, struct run_setup *setup,
                       struct sweep_judge *judge)
{
    struct report_figure names[REPORT_MAX_FIGURES];
    int nfig = figure_names(&setup->deck.cfg, names);
    struct emit e = { .sw = sw, .plot = -1, .count = sweep_shard_count(sw),
                      .json = own->json, .nfig = nfig, .judge = judge };
    struct savefile save;
    struct fail fail;
    const char *why;
    bool answer;
    int rc;

    if (own->svg != NULL && (sw->axes[0].n > SWEEP_SVG_MAX || sw->axes[1].n > SWEEP_SVG_MAX)) {
        say_error("--svg %s: an axis of more than %d values is finer than the figure's pixels; "
                  "take a coarser STEP",
                  own->svg, SWEEP_SVG_MAX);
        return EXIT_BAD_INPUT;
    }
    fail_clear(&fail);
    for (int i = 0; i < own->nreq; i++) {
        if (judge_require(judge, own->require[i], names, nfig, &fail) != 0)
            return say_fail(&fail);
    }
    if (own->pareto != NULL && judge_pareto(judge, own->pareto, names, nfig, &fail) != 0)
        return say_fail(&fail);

    if (own->plot != NULL) {
        long long maps = sw->total / (sw->axes[0].n * sw->axes[1].n);

        /* A figure --plot can draw: a number of the summary. */
        e.plot = report_figure_index(own->plot, names, nfig);
        if (e.plot < 0) {
            char keys[1200];

            report_figure_names(names, nfig, keys, sizeof keys);
            say_error("--plot %s: expected a figure of the summary: %s", own->plot, keys);
            return EXIT_BAD_INPUT;
        }
        if (maps > MAX_MAPS) {
            say_error("--plot %s: a map for each of %lld combinations of the --vary keys' "
                      "values; at most %d",
                      own->plot, maps, MAX_MAPS);
            return EXIT_BAD_INPUT;
        }
        e.z = malloc((size_t)sw->total * sizeof *e.z);
        if (e.z == NULL) {
            say_error("out of memory for the heat map");
            return 1;
        }
        for (long long i = 0; i < sw->total; i++)
            e.z[i] = (double)NAN;
        judge_best_by(judge, own->plot, e.plot, judge_better(own->plot));
    }
    /* Best on the map's figure if it has a better way, else on the Pareto set's first. */
    if (!judge->has_best_by && judge->has_pareto)
        judge_best_by(judge, judge->pareto[0].key, judge->pareto[0].fig, judge->pareto[0].sign);
    answer = judge->nreq > 0 || judge->has_pareto || judge->has_best_by;
    if (e.z != NULL && answer) {
        e.mark = calloc((size_t)sw->total, 1);
        if (e.mark == NULL) {
            free(e.z);
            say_error("out of memory for the heat map");
            return 1;
        }
    }
    /* The rows go to the standard output unless a file or the map takes it. */
    if (own->json || (own->csv != NULL && strcmp(own->csv, "-") == 0)
        || (own->csv == NULL && own->plot == NULL)) {
        e.out = stdout;
    } else if (own->csv != NULL) {
        if (savefile_open(&save, own->csv, &why) != 0) {
            say_error("%s: cannot write: %s", own->csv, why);
            free(e.z);
            return EXIT_BAD_INPUT;
        }
        e.out = save.f;
    }
    if (e.out != NULL && !e.json)
        put_csv_header(e.out, sw, names, nfig, judge->nreq > 0);
    /* Each design's run allocates its traces afresh, blocks above glibc's
     * mmap threshold: mapped, faulted in page by page and unmapped again,
     * design after design, a third of a sweep's time went to the kernel.
     * Kept in the heap, the next design reuses them (2.4 s for 3.8 s). */
#if defined(M_MMAP_THRESHOLD) && defined(M_TRIM_THRESHOLD)
    mallopt(M_MMAP_THRESHOLD, 64 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
    /* A progress line on the terminal the rows go to would run into them. */
    e.progress = isatty(STDERR_FILENO) && (e.out != stdout || !isatty(STDOUT_FILENO));
    clock_gettime(CLOCK_MONOTONIC, &e.start);
    fail_clear(&fail);
    rc = sweep_run(sw, each_row, e.progress ? each_done : NULL, &e, &fail);
    if (e.shown)
        fputs("\r\033[K", stderr);
    say_fail(&fail);
    if (e.out != NULL && e.out != stdout) {
        if (rc != 0) {
            savefile_abort(&save);
        } else if (savefile_commit(&save, &why) != 0) {
            say_error("%s: cannot write: %s", own->csv, why);
            rc = 1;
        }
    }
    if (rc == 0 && e.judge_failed) {
        say_error("out of memory for the Pareto set");
        rc = 1;
    }
    if (rc == 0 && e.mark != NULL)
        mark_front(&e);
    if (rc == 0 && e.z != NULL)
        print_maps(sw, &e, own->plot, setup->deck.name);
    if (rc == 0 && own->svg != NULL)
        rc = write_svg(sw, &e, own->plot, setup->deck.name, own->svg);
    if (rc == 0 && e.failed > 0)
        say_error("sweep: %d of %lld designs did not run; their rows say why", e.failed,
                  e.count);
    /* The answer goes where the rows do not: after the map, or beside them. */
    if (rc == 0 && judge->has_pareto)
        print_pareto(e.out == stdout ? stderr : stdout, sw, judge);
    if (rc == 0 && answer)
        print_answer(e.out == stdout ? stderr : stdout, sw, judge, e.count);
    free(e.z);
    free(e.mark);
    return rc;
}

static int cmd_sweep_exec(int argc, char **argv)
{
    struct run_options opts;
    struct sweep_own own = { .keep = true, .shard_k = 1, .shard_n = 1 };
    struct run_setup setup;
    struct sweep sw;
    struct fail fail;
    const struct option_group groups[] = {
        { setup_deck_options, setup_take, &opts },
        { setup_driver_options, setup_take, &opts },
        { setup_run_options, setup_take, &opts },
        { sweep_options, take_own, &own },
    };
    const char *clash;
    int rc;

    /* The shards' tables joined is the sweep's other form, with options of its own. */
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--join") == 0)
            return cmd_sweep_join_exec(argc, argv);
    }
    memset(&opts, 0, sizeof opts);
    memset(&sw, 0, sizeof sw);
    rc = parse_run("sweep", USAGE, argc, argv, groups, sizeof groups / sizeof groups[0], &opts);
    if (rc != 0)
        return rc == OPTIONS_HELP ? 0 : rc;
    clash = output_stdout_clash(&own.csv, own.json);
    if (clash != NULL)
        return usage_error(clash);
    /* The rows are one format: --json sends them to the standard output,
     * and a --csv FILE beside it would be left unwritten. */
    if (own.json && own.csv != NULL)
        return usage_error("--json and --csv FILE: the rows are either JSON lines on the "
                           "standard output or CSV in the file; give one");
    if (own.plot != NULL && (own.json || (own.csv != NULL && strcmp(own.csv, "-") == 0)))
        return usage_error("--plot draws on the standard output: send the rows to --csv FILE");
    if (own.svg != NULL && own.plot == NULL)
        return usage_error("--svg draws the carpet of a figure: give it with --plot KEY");
    if (own.svg != NULL && own.shard_n > 1)
        return usage_error("--svg draws the whole grid and --shard runs a part of it: join the "
                           "shards (--join) and sweep whole for the picture");
    if (own.svg != NULL) {
        const char *why;

        if (savefile_check(own.svg, &why) != 0) {
            fprintf(stderr, "%s: cannot write: %s\n", own.svg, why);
            return EXIT_BAD_INPUT;
        }
    }
    /* A shard holds one design in N: its map would be mostly blank cells. */
    if (own.plot != NULL && own.shard_n > 1)
        return usage_error("--plot draws the whole grid and --shard runs a part of it: plot "
                           "the joined shards' CSV (decks/sweep-map.gp), or sweep without "
                           "--shard");
    /* A grid of one design is a run, and a sweep without an axis is a mistake. */
    if (own.motor == NULL && own.battery == NULL && own.nvary == 0)
        return usage_error("a sweep needs an axis: --motor-kw A:B:STEP, --battery-kg A:B:STEP "
                           "or --vary SECTION.KEY=A:B:STEP (one design is 'evsim run')");
    if (opts.driver.cls != NULL && opts.driver.cls->arg != NULL)
        return usage_error("a sweep runs the built-in drivers; a controller of your own drives "
                           "one run at a time (evsim run --controller)");
    if (own.csv != NULL && strcmp(own.csv, "-") != 0) {
        const char *why;

        if (savefile_check(own.csv, &why) != 0) {
            say_error("%s: cannot write: %s", own.csv, why);
            return EXIT_BAD_INPUT;
        }
    }
    fail_clear(&fail);
    rc = setup_load(&opts, &setup, &fail);
    if (rc != 0)
        return say_fail(&fail);
    if (setup.read.program.option == SIM_PROGRAM_DESIGN) {
        setup_free(&setup);
        return usage_error("the deck's [program] option = design searches for one vehicle; a "
                           "sweep runs each design as it is (--set program.option=evaluate)");
    }
    rc = make_grid(&sw, &own, &opts, &setup);
    if (rc == 0) {
        long online = sysconf(_SC_NPROCESSORS_ONLN);

        sw.o = &opts;
        sw.base = &setup;
        sw.shard_k = own.shard_k;
        sw.shard_n = own.shard_n;
        sw.jobs = own.jobs > 0 ? own.jobs : online > 0 ? (int)(online < MAX_JOBS ? online
                                                                                 : MAX_JOBS)
                                                       : 1;
        struct sweep_judge judge;

        judge_init(&judge);
        rc = sweep_print(&sw, &own, &setup, &judge);
        judge_free(&judge);
    }
    if (rc == 0 && own.keep)
        keep(&setup, &sw, &own);
    setup_free(&setup);
    if (fflush(stdout) != 0) {
        say_error("cannot write the standard output");
        return 1;
    }
    return rc;
}

const struct cmd_entry cmd_sweep_entry = {
    "sweep", USAGE, "run every design on a grid of motor, battery and deck keys",
    cmd_sweep_exec,
};
