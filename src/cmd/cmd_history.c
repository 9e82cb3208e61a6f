/*
 * cmd_history.c - `evsim history`: the runs kept, newest first, filtered by
 * deck, schedule and driver; as a table, or --json.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "deckfile.h"
#include "fail.h"
#include "history.h"
#include "json.h"
#include "options.h"
#include "parse.h"
#include "report.h"
#include "say.h"
#include "sim.h"

#define USAGE "[OPTIONS]"

static int usage_error(const char *what)
{
    return parse_usage_error("history", USAGE, what);
}

/* What the options ask for. */
struct history_args {
    struct history_filter f;
    const char *db;
    bool json, wide;
};

enum history_opt { OPT_DECK, OPT_SCHEDULE, OPT_DRIVER, OPT_LIMIT, OPT_JSON, OPT_WIDE, OPT_DB };

static const struct option_def history_options[] = {
    { "deck", "NAME", "runs of decks whose name holds NAME", OPT_DECK, NULL },
    { "schedule", "NAME", "runs over this schedule", OPT_SCHEDULE, NULL },
    { "driver", "WHO", "runs of drivers whose name begins so (micro: every type)", OPT_DRIVER,
      NULL },
    { "limit", "N", "the newest N runs", OPT_LIMIT, NULL },
    { "json", NULL, "the runs as a JSON array", OPT_JSON, NULL },
    { "wide", NULL, "every column (kind, whole names, shares, recording), however wide",
      OPT_WIDE, NULL },
    { "db", "FILE", "another history than evsim's own", OPT_DB, NULL },
    { NULL, NULL, NULL, 0, NULL },
};

static int take_arg(void *ctx, int id, const char *value, struct fail *why)
{
    struct history_args *a = ctx;
    char *end;

    switch ((enum history_opt)id) {
    case OPT_DECK:
        a->f.deck = value;
        break;
    case OPT_SCHEDULE:
        a->f.schedule = value;
        break;
    case OPT_DRIVER:
        a->f.driver = value;
        break;
    case OPT_DB:
        a->db = value;
        break;
    case OPT_JSON:
        a->json = true;
        break;
    case OPT_WIDE:
        a->wide = true;
        break;
    case OPT_LIMIT:
        a->f.limit = (int)strtol(value, &end, 10);
        if (a->f.limit <= 0 || *end != '\0')
            return options_usage_fail(why, "history", USAGE,
                                      "--limit takes a number of runs, 1 or more");
        break;
    }
    return 0;
}

struct printer {
    bool json;
    bool wide;                       /* every column, however wide */
    int n;
    struct json j;                   /* the array the runs are written into, with --json */
};

/* A deck's name without its directories, "(built in)" or the ".deck" every
 * INI deck's name ends in (a card deck keeps its ".card"). */
static const char *short_deck(const char *deck)
{
    static char out[SIM_PATH_MAX];
    const char *slash = strrchr(deck, '/'), *base = slash != NULL ? slash + 1 : deck;
    size_t len = deckfile_bare_len(base);

    if (len > 5 && strncmp(base + len - 5, ".deck", 5) == 0)
        len -= 5;
    snprintf(out, sizeof out, "%.*s", (int)len, base);
    return out;
}

/* A driver's name with each word's directories left out ("exec python3
 * /home/me/pi.py" as "exec python3 pi.py"); a sweep's row, which no one
 * drove, by its designs ("35 designs"). */
static const char *short_driver(const struct history_run *r)
{
    static char out[sizeof r->driver + sizeof r->shares];
    size_t used = 0;

    if (strcmp(r->kind, "sweep") == 0) {
        snprintf(out, sizeof out, "%.*s", (int)strcspn(r->shares, ":"), r->shares);
        return out;
    }
    for (const char *w = r->driver; *w != '\0' && used + 1 < sizeof out;) {
        size_t len = strcspn(w, " ");
        const char *base = w;

        for (const char *c = w; c < w + len; c++) {
            if (*c == '/')
                base = c + 1;
        }
        used += (size_t)snprintf(out + used, sizeof out - used, "%s%.*s", used > 0 ? " " : "",
                                 (int)(w + len - base), base);
        w += len;
        w += strspn(w, " ");
    }
    out[used < sizeof out ? used : sizeof out - 1] = '\0';
    return out;
}

/* text in a column `width` wide: whole and padded if it fits, else cut and
 * marked with a '~' (ASCII, for a pipe or a file as for a terminal), never
 * cut without a mark: "cruise:8" would read as 8 km/h. */
static const char *fit(const char *text, int width)
{
    static char out[4][256];
    static int next;
    char *b = out[next++ % 4];
    int len = (int)strlen(text);

    if (width >= (int)sizeof out[0] / 2)
        width = (int)sizeof out[0] / 2 - 1;
    if (len <= width)
        snprintf(b, sizeof out[0], "%-*s", width, text);
    else
        snprintf(b, sizeof out[0], "%.*s~", width - 1, text);
    return b;
}

/* "2026-12-15 10:34:12" as "12-15 10:34". */
static const char *short_when(const char *at)
{
    static char out[16];

    snprintf(out, sizeof out, "%.5s %.5s", strlen(at) >= 19 ? at + 5 : at,
             strlen(at) >= 19 ? at + 11 : "");
    return out;
}

/* A figure to `decimals` in a column `width` wide, or "-" for one not kept
 * (a run kept before the history kept it).  Four to a printf at most. */
static const char *figure(double v, int width, int decimals)
{
    static char buf[4][32];
    static int next;
    char *b = buf[next++ % 4];

    if (isfinite(v))
        snprintf(b, sizeof buf[0], "%*.*f", width, decimals, v);
    else
        snprintf(b, sizeof buf[0], "%*s", width, "-");
    return b;
}

static void print_run(void *ctx, const struct history_run *r)
{
    struct printer *p = ctx;

    /* Beside the band's violations, the time behind it at full power the
     * rule excuses ("slow"), so that no violations cannot read as a kept
     * schedule. */
    if (!p->json && p->wide) {
        if (p->n == 0)
            printf("%5s  %-19s  %-5s  %-24s  %-9s  %-16s  %8s  %9s  %6s  %5s  %6s  %6s  %-24s  "
                   "%s\n",
                   "id", "when", "kind", "deck", "schedule", "driver", "km", "range km", "rms",
                   "band", "slow s", "behind", "shares", "recording");
        printf("%5lld  %-19s  %-5s  %-24s  %-9s  %-16s  %8.3f  %9.1f  %6.2f  %5d  %s  %s  %-24s  "
               "%s\n",
               r->id, r->at, r->kind, r->deck, r->schedule, r->driver, r->distance_km,
               r->range_km, r->rms_kmh, r->violations, figure(r->excused_s, 6, 1),
               figure(r->excused_kmh, 6, 1), r->shares, r->recording);
        p->n++;
        return;
    }
    if (!p->json) {
        /* Eighty columns, the kind of row first (a sweep's figures are its
         * designs', in its CSV, not one run's); --wide for the rest, the
         * range among them. */
        bool sweep = strcmp(r->kind, "sweep") == 0;

        if (p->n == 0)
            printf("%4s %-11s %-5s %-11s %-9s %-12s %6s %5s %4s %4s\n", "id", "when", "kind",
                   "deck", "schedule", "driver", "km", "rms", "band", "slow");
        printf("%4lld %-11s %s %s %s %s %s %s %s %s\n", r->id, short_when(r->at),
               fit(r->kind, 5), fit(short_deck(r->deck), 11), fit(r->schedule, 9),
               fit(short_driver(r), 12), figure(sweep ? (double)NAN : r->distance_km, 6, 2),
               figure(sweep ? (double)NAN : r->rms_kmh, 5, 2),
               figure(sweep ? (double)NAN : r->violations, 4, 0),
               figure(sweep ? (double)NAN : r->excused_s, 4, 0));
        p->n++;
        return;
    }
    {
        const struct sim_quality q = { .violations = r->violations,
                                       .violation_s = r->violation_s, .er = r->er, .dr = r->dr,
                                       .eer = r->eer, .ascr = r->ascr, .iwr = r->iwr,
                                       .rmsse_kmh = r->rmsse_kmh, .excused_s = r->excused_s,
                                       .excused_kmh = r->excused_kmh };

        struct json *j = &p->j;

        json_object(j, NULL);
        json_integer(j, "id", r->id);
        json_string(j, "at", r->at);
        json_string(j, "kind", r->kind);
        json_string(j, "deck", r->deck);
        json_string(j, "deck_hash", r->deck_hash);
        json_string(j, "schedule", r->schedule);
        json_string(j, "driver", r->driver);
        json_string(j, "shares", r->shares);
        json_integer(j, "states", r->states);
        json_number(j, "time_s", r->time_s);
        json_number(j, "distance_km", r->distance_km);
        json_number(j, "battery_kwh", r->battery_kwh);
        json_number(j, "discharge_pct", r->discharge_pct);
        json_number(j, "range_km", r->range_km);
        json_number(j, "rms_deviation_kmh", r->rms_kmh);
        report_json_quality(j, &q);
        json_string(j, "end", r->end);
        json_string(j, "recording", r->recording);
        json_string(j, "version", r->version);
        json_end_object(j);
    }
    p->n++;
}

/* Runs that waited while another evsim held the history are not in it yet:
 * a reader does not write, so they are said, to stderr (the standard
 * output may be JSON). */
static void say_pending(struct history *h)
{
    struct fail why;
    int n;

    fail_clear(&why);
    n = history_pending(h, &why);
    if (n < 0)
        say_fail(&why);
    else if (n > 0)
        fprintf(stderr, "evsim: %d more run%s pending, kept when an evsim next keeps a run\n", n,
                n == 1 ? " is" : "s are");
}

static int cmd_history_exec(int argc, char **argv)
{
    struct history_args a = { { NULL, NULL, NULL, NULL, 0 }, NULL, false, false };
    const struct option_group groups[] = { { history_options, take_arg, &a } };
    struct history_filter *f = &a.f;
    struct printer p = { .json = false };
    struct history *h;
    struct fail why;
    int rc, first;

    fail_clear(&why);
    rc = parse_options("history", USAGE, argc, argv, groups, 1, &first);
    if (rc != 0)
        return rc == OPTIONS_HELP ? 0 : rc;
    if (first < argc) {
        char what[160];

        snprintf(what, sizeof what, "'%s': history takes only options", argv[first]);
        return usage_error(what);
    }
    p.json = a.json;
    p.wide = a.wide;
    h = history_open(a.db, HISTORY_READ, &why);
    if (h == NULL) {
        say_fail(&why);
        return 1;
    }
    if (p.json) {
        json_start(&p.j, stdout);
        json_array(&p.j, NULL);
    }
    rc = history_list(h, f, print_run, &p, &why);
    if (p.json) {
        json_end_array(&p.j);
        printf("\n");
    }
    else if (rc == 0 && p.n == 0)
        printf("no runs kept%s\n", f->deck || f->schedule || f->driver ? " that match" : " yet");
    if (rc == 0)
        say_pending(h);
    history_close(h);
    if (rc != 0) {
        say_fail(&why);
        return 1;
    }
    return fflush(stdout) == 0 ? 0 : 1;
}

const struct cmd_entry cmd_history_entry = {
    "history", USAGE, "the runs kept: when, deck, driver, totals, quality",
    cmd_history_exec,
};
