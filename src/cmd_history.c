/*
 * cmd_history.c - `evsim history`: the runs kept, newest first, filtered by
 * deck, schedule and driver; as a table, or --json.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app.h"

#define USAGE "[OPTIONS]"

static int usage_error(const char *what)
{
    return options_usage_error("history", USAGE, what);
}

/* What the options ask for. */
struct history_args {
    struct history_filter f;
    const char *db;
    bool json;
};

enum { OPT_DECK, OPT_SCHEDULE, OPT_DRIVER, OPT_LIMIT, OPT_JSON, OPT_DB };

static const struct option_def history_options[] = {
    { "deck", "NAME", "runs of decks whose name holds NAME", OPT_DECK, NULL },
    { "schedule", "NAME", "runs over this schedule", OPT_SCHEDULE, NULL },
    { "driver", "WHO", "runs of drivers whose name begins so (micro: every type)", OPT_DRIVER,
      NULL },
    { "limit", "N", "the newest N runs", OPT_LIMIT, NULL },
    { "json", NULL, "the runs as a JSON array", OPT_JSON, NULL },
    { "db", "FILE", "another history than evsim's own", OPT_DB, NULL },
    { NULL, NULL, NULL, 0, NULL },
};

static int take_arg(void *ctx, int id, const char *value)
{
    struct history_args *a = ctx;
    char *end;

    switch (id) {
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
    default:
        a->f.limit = (int)strtol(value, &end, 10);
        if (a->f.limit <= 0 || *end != '\0')
            return usage_error("--limit takes a number of runs, 1 or more");
        break;
    }
    return 0;
}

struct printer {
    bool json;
    int n;
};

static void print_run(void *ctx, const struct history_run *r)
{
    struct printer *p = ctx;

    if (!p->json) {
        if (p->n == 0)
            printf("%5s  %-19s  %-5s  %-24s  %-9s  %-12s  %8s  %9s  %6s  %5s  %s\n", "id", "when",
                   "kind", "deck", "schedule", "driver", "km", "range km", "rms", "band",
                   "recording");
        printf("%5lld  %-19s  %-5s  %-24.24s  %-9.9s  %-12.12s  %8.3f  %9.1f  %6.2f  %5d  %s\n",
               r->id, r->at, r->kind, r->deck, r->schedule, r->driver, r->distance_km, r->range_km,
               r->rms_kmh, r->violations, r->recording);
        p->n++;
        return;
    }
    {
        const struct sim_quality q = { r->violations, r->violation_s, r->er, r->dr, r->eer,
                                       r->ascr, r->iwr, r->rmsse_kmh };

        printf("%s{\"id\": %lld, ", p->n == 0 ? "" : ", ", r->id);
        report_json_string(stdout, "at", r->at, true);
        report_json_string(stdout, "kind", r->kind, true);
        report_json_string(stdout, "deck", r->deck, true);
        report_json_string(stdout, "deck_hash", r->deck_hash, true);
        report_json_string(stdout, "schedule", r->schedule, true);
        report_json_string(stdout, "driver", r->driver, true);
        printf("\"states\": %d, ", r->states);
        report_json_number(stdout, "time_s", r->time_s, true);
        report_json_number(stdout, "distance_km", r->distance_km, true);
        report_json_number(stdout, "battery_kwh", r->battery_kwh, true);
        report_json_number(stdout, "discharge_pct", r->discharge_pct, true);
        report_json_number(stdout, "range_km", r->range_km, true);
        report_json_number(stdout, "rms_deviation_kmh", r->rms_kmh, true);
        report_json_quality(stdout, &q);
        printf(", ");
        report_json_string(stdout, "end", r->end, true);
        report_json_string(stdout, "recording", r->recording, true);
        report_json_string(stdout, "version", r->version, false);
        printf("}");
    }
    p->n++;
}

static int cmd_history_exec(int argc, char **argv)
{
    struct history_args a = { { NULL, NULL, NULL, NULL, 0 }, NULL, false };
    const struct option_group groups[] = { { history_options, take_arg, &a } };
    struct history_filter *f = &a.f;
    struct printer p = { false, 0 };
    struct history *h;
    char err[600];
    int rc, first;

    rc = options_parse("history", USAGE, argc, argv, groups, 1, &first);
    if (rc != 0)
        return rc == OPTIONS_HELP ? 0 : rc;
    if (first < argc) {
        char what[160];

        snprintf(what, sizeof what, "'%s': history takes only options", argv[first]);
        return usage_error(what);
    }
    p.json = a.json;
    h = history_open(a.db, err, sizeof err);
    if (h == NULL) {
        fprintf(stderr, "evsim: %s\n", err);
        return 1;
    }
    if (p.json)
        putchar('[');
    rc = history_list(h, f, print_run, &p, err, sizeof err);
    if (p.json)
        printf("]\n");
    else if (rc == 0 && p.n == 0)
        printf("no runs kept%s\n", f->deck || f->schedule || f->driver ? " that match" : " yet");
    history_close(h);
    if (rc != 0) {
        fprintf(stderr, "evsim: %s\n", err);
        return 1;
    }
    return fflush(stdout) == 0 ? 0 : 1;
}

const struct cmd_entry cmd_history_entry = {
    "history", USAGE, "the runs kept: when, deck, driver, totals, quality",
    cmd_history_exec,
};
