/*
 * cmd_history.c - `evsim history`: the runs kept, newest first, filtered by
 * deck, schedule and driver; as a table, or --json.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app.h"

static int usage_error(const char *what)
{
    cli_error("history: %s\nusage: evsim history [--deck NAME] [--schedule NAME] "
              "[--driver WHO] [--limit N] [--json] [--db FILE]",
              what);
    return EXIT_BAD_INPUT;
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
    struct history_filter f = { NULL, NULL, NULL, NULL, 0 };
    struct printer p = { false, 0 };
    const char *db = NULL;
    struct history *h;
    char err[600];
    int rc;

    for (int i = 1; i < argc; i++) {
        const char **val = strcmp(argv[i], "--deck") == 0       ? &f.deck
                           : strcmp(argv[i], "--schedule") == 0 ? &f.schedule
                           : strcmp(argv[i], "--driver") == 0   ? &f.driver
                           : strcmp(argv[i], "--db") == 0       ? &db
                                                                : NULL;

        if (val != NULL) {
            if (i + 1 >= argc)
                return usage_error("an option needs its value");
            *val = argv[++i];
        } else if (strcmp(argv[i], "--limit") == 0) {
            char *end;

            if (i + 1 >= argc || (f.limit = (int)strtol(argv[i + 1], &end, 10)) <= 0
                || *end != '\0')
                return usage_error("--limit takes a number of runs, 1 or more");
            i++;
        } else if (strcmp(argv[i], "--json") == 0) {
            p.json = true;
        } else {
            char what[160];

            snprintf(what, sizeof what, "unknown option '%s'", argv[i]);
            return usage_error(what);
        }
    }
    h = history_open(db, err, sizeof err);
    if (h == NULL) {
        fprintf(stderr, "evsim: %s\n", err);
        return 1;
    }
    if (p.json)
        putchar('[');
    rc = history_list(h, &f, print_run, &p, err, sizeof err);
    if (p.json)
        printf("]\n");
    else if (rc == 0 && p.n == 0)
        printf("no runs kept%s\n", f.deck || f.schedule || f.driver ? " that match" : " yet");
    history_close(h);
    if (rc != 0) {
        fprintf(stderr, "evsim: %s\n", err);
        return 1;
    }
    return fflush(stdout) == 0 ? 0 : 1;
}

const struct cmd_entry cmd_history_entry = {
    "history", "[OPTIONS]", "the runs kept: when, deck, driver, totals, quality",
    cmd_history_exec,
};
