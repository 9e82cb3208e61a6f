/*
 * sweep.c - a design sweep (sweep.h): the grid's axes, one design made and
 * run as `evsim run` would, and the designs shared among threads a chunk
 * at a time, each chunk's rows handed over in order before the next.
 */
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "batch.h"
#include "cli.h"
#include "fail.h"
#include "report.h"
#include "setup.h"
#include "sweep.h"

/* Designs run between two hand-overs: enough that the threads rarely wait
 * on the slowest design of a chunk, few enough that the rows in hand stay
 * a megabyte or two. */
#define SWEEP_CHUNK 1024

/* Decimals of a number as written: the digits after its point, less its
 * exponent (1e-1 has one, 2.5e-2 three, 1.5e3 none); -1 for an exponent
 * too large to mean decimals. */
static int decimals_of(const char *s)
{
    const char *e = strpbrk(s, "eE"), *dot = strchr(s, '.');
    const char *mantissa_end = e != NULL ? e : s + strlen(s);
    long digits = dot != NULL && dot < mantissa_end ? (long)(mantissa_end - dot - 1) : 0;

    if (e != NULL) {
        char *end;
        long x = strtol(e + 1, &end, 10);

        if (*end != '\0' || x < -100 || x > 100)
            return -1;
        digits -= x;
    }
    return digits < 0 ? 0 : (int)digits;
}

bool sweep_axis_parse(const char *text, struct sweep_axis *ax, char *why, size_t n)
{
    char part[3][64];
    const char *p = text;
    double v[3];
    int k = 0, da, ds;

    for (;;) {
        const char *colon = strchr(p, ':');
        size_t len = colon != NULL ? (size_t)(colon - p) : strlen(p);

        if (k == 3 || len >= sizeof part[0]) {
            snprintf(why, n, "expected A:B:STEP, three numbers (or one value)");
            return false;
        }
        snprintf(part[k], sizeof part[k], "%.*s", (int)len, p);
        if (!cli_number(part[k], &v[k])) {
            snprintf(why, n, "%s: expected A:B:STEP, three numbers (or one value)",
                     part[k][0] == '\0' ? "an empty part" : "not a number");
            return false;
        }
        k++;
        if (colon == NULL)
            break;
        p = colon + 1;
    }
    if (k == 2) {
        snprintf(why, n, "expected A:B:STEP; the STEP is missing");
        return false;
    }
    if (k == 1) {
        v[1] = v[0];
        v[2] = 1.0;
        snprintf(part[2], sizeof part[2], "1");
    }
    if (!(v[2] > 0.0)) {
        snprintf(why, n, "an empty axis: STEP %s is not above 0", part[2]);
        return false;
    }
    if (v[0] > v[1]) {
        snprintf(why, n, "a reversed axis: A (%s) is above B (%s); give A:B:STEP from low to high",
                 part[0], part[1]);
        return false;
    }
    ax->a = v[0];
    ax->b = v[1];
    ax->step = v[2];
    da = decimals_of(part[0]);
    ds = decimals_of(part[2]);
    ax->decimals = da < 0 || ds < 0 ? -1 : (da > ds ? da : ds);
    if (ax->decimals > 12)
        ax->decimals = -1;
    {
        /* B counts when it is within a millionth of a step of the grid. */
        double q = (v[1] - v[0]) / v[2];

        if (q > (double)SWEEP_MAX_DESIGNS) {
            snprintf(why, n, "more than %lld values", SWEEP_MAX_DESIGNS);
            return false;
        }
        ax->n = (long long)floor(q + 1e-6) + 1;
    }
    return true;
}

double sweep_axis_value(const struct sweep_axis *ax, long long i)
{
    double v = ax->a + (double)i * ax->step;

    if (ax->decimals >= 0) {
        double scale = pow(10.0, ax->decimals);

        v = round(v * scale) / scale;
    }
    return v;
}

int sweep_number_digits(double v)
{
    char buf[40];

    for (int digits = 15; digits < 17; digits++) {
        snprintf(buf, sizeof buf, "%.*g", digits, v);
        if (strtod(buf, NULL) == v)
            return digits;
    }
    return 17;
}

void sweep_number_text(double v, char *buf, size_t n)
{
    snprintf(buf, n, "%.*g", sweep_number_digits(v), v);
}

long long sweep_shard_count(const struct sweep *sw)
{
    long long first = sw->shard_k - 1;

    return sw->total > first ? (sw->total - first + sw->shard_n - 1) / sw->shard_n : 0;
}

/* The row's why from a key's problems: the first, as --set would say it. */
static void set_failed(struct sweep_row *row, const char *name, const char *text,
                       struct sim_diags *diags)
{
    char line[SIM_PATH_MAX + 400];

    if (text != NULL)
        snprintf(diags->file, sizeof diags->file, "--vary %s=%s", name, text);
    else
        snprintf(diags->file, sizeof diags->file, "%s", name);
    sim_diag_format(diags, 0, line, sizeof line);
    memcpy(row->why, line, sizeof row->why - 1);
    row->why[sizeof row->why - 1] = '\0';
    row->rc = EXIT_BAD_INPUT;
}

/* One design: the deck as read, its --vary keys set as --set sets them,
 * then shaped and run as setup_load and batch_run do for `evsim run`. */
static void run_design(const struct sweep *sw, long long index, struct sweep_row *row)
{
    struct run_options o = *sw->o;
    struct run_setup s = *sw->base;
    struct sim_config cfg = sw->base->read;
    struct sim_totals tot;
    struct sim_quality q;
    struct sim_diags diags;
    struct fail why;
    long long rest = index;
    bool varied = false;

    memset(row, 0, sizeof *row);
    row->index = index;
    for (int a = sw->naxes - 1; a >= 0; a--) {
        row->values[a] = sweep_axis_value(&sw->axes[a], rest % sw->axes[a].n);
        rest /= sw->axes[a].n;
    }
    for (int a = 0; a < sw->naxes; a++) {
        const struct sweep_axis *ax = &sw->axes[a];
        char text[40];

        if (ax->sec[0] == '\0')
            continue;
        sweep_number_text(row->values[a], text, sizeof text);
        if (sim_deck_set(&cfg, ax->sec, ax->key, text, &diags) != SIM_OK) {
            set_failed(row, ax->name, text, &diags);
            return;
        }
        varied = true;
    }
    if (varied && sim_config_validate(&cfg, &diags) != SIM_OK) {
        set_failed(row, "the design", NULL, &diags);
        return;
    }
    if (sw->motor_axis >= 0)
        o.motor_kw = row->values[sw->motor_axis];
    if (sw->battery_axis >= 0)
        o.battery_kg = row->values[sw->battery_axis];
    fail_clear(&why);
    row->rc = setup_shape(&o, &cfg, &s.states, &s.dt, &why);
    if (row->rc == 0) {
        s.deck.cfg = cfg;
        row->rc = batch_evaluate(&s, &tot, &q, &why);
    }
    if (row->rc == 0)
        row->nfig = report_summary_figures(&s.deck.cfg, &tot, &q, row->fig);
    else if (why.n > 0)
        fail_line_text(&why, 0, NULL, row->why, sizeof row->why);
}

/* A chunk of the shard's designs, taken one at a time by whichever thread
 * is free: the k-th of the chunk is the shard's (first + k)-th design. */
struct chunk {
    const struct sweep *sw;
    long long first, count;
    atomic_llong next;
    atomic_llong done;                   /* the shard's designs run, over every chunk */
    struct sweep_row *rows;
    sweep_progress_fn progress;          /* the calling thread's, or NULL */
    void *ctx;
};

static void work(struct chunk *c, bool caller)
{
    long long k;

    while ((k = atomic_fetch_add(&c->next, 1)) < c->count) {
        long long j = c->first + k, done;

        run_design(c->sw, (long long)(c->sw->shard_k - 1) + j * c->sw->shard_n, &c->rows[k]);
        done = atomic_fetch_add(&c->done, 1) + 1;
        if (caller && c->progress != NULL)
            c->progress(c->ctx, done);
    }
}

static void *helper(void *arg)
{
    work(arg, false);
    return NULL;
}

int sweep_run(const struct sweep *sw, sweep_row_fn fn, sweep_progress_fn progress, void *ctx,
              struct fail *why)
{
    long long count = sweep_shard_count(sw);
    int helpers = sw->jobs > 1 ? sw->jobs - 1 : 0;
    pthread_t *threads = calloc((size_t)helpers + 1, sizeof *threads);
    struct chunk c = { .sw = sw, .progress = progress, .ctx = ctx };

    atomic_init(&c.done, 0);
    c.rows = malloc(SWEEP_CHUNK * sizeof *c.rows);
    if (threads == NULL || c.rows == NULL) {
        free(threads);
        free(c.rows);
        return fail_add(why, 1, "", "out of memory for the sweep's rows");
    }
    for (c.first = 0; c.first < count; c.first += SWEEP_CHUNK) {
        int started = 0;

        c.count = count - c.first < SWEEP_CHUNK ? count - c.first : SWEEP_CHUNK;
        atomic_store(&c.next, 0);
        /* No more helpers than designs in the chunk would keep busy.  A
         * thread the system will not give makes the sweep slower, not
         * wrong: the calling thread runs whatever the others do not. */
        for (int t = 0; t < helpers && t + 1 < c.count; t++) {
            int err = pthread_create(&threads[t], NULL, helper, &c);

            if (err != 0) {
                fail_add(why, 0, "", "the sweep goes on in %d threads: no more to be had (%s)",
                         t + 1, strerror(err));
                helpers = t;
                break;
            }
            started++;
        }
        work(&c, true);
        for (int t = 0; t < started; t++)
            pthread_join(threads[t], NULL);
        for (long long k = 0; k < c.count; k++)
            fn(ctx, &c.rows[k]);
    }
    free(threads);
    free(c.rows);
    return 0;
}
