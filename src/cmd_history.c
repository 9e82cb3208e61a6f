/*
 * cmd_history.c - `evsim history`: the runs kept, newest first, filtered by
 * deck, schedule and driver; as a table, or --json.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "history.h"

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

static void json_string(const char *s)
{
    putchar('"');
    for (; *s != '\0'; s++) {
        if (*s == '"' || *s == '\\')
            printf("\\%c", *s);
        else if ((unsigned char)*s < 0x20)
            printf("\\u%04x", *s);
        else
            putchar(*s);
    }
    putchar('"');
}

/* ", KEY: number" in JSON (sep first), null when there is none. */
static void json_number(const char *sep, const char *key, double v)
{
    if (isfinite(v))
        printf("%s\"%s\": %.10g", sep, key, v);
    else
        printf("%s\"%s\": null", sep, key);
}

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
    printf("%s{\"id\": %lld, \"at\": ", p->n == 0 ? "" : ", ", r->id);
    json_string(r->at);
    printf(", \"kind\": ");
    json_string(r->kind);
    printf(", \"deck\": ");
    json_string(r->deck);
    printf(", \"deck_hash\": ");
    json_string(r->deck_hash);
    printf(", \"schedule\": ");
    json_string(r->schedule);
    printf(", \"driver\": ");
    json_string(r->driver);
    printf(", \"states\": %d", r->states);
    json_number(", ", "time_s", r->time_s);
    json_number(", ", "distance_km", r->distance_km);
    json_number(", ", "battery_kwh", r->battery_kwh);
    json_number(", ", "discharge_pct", r->discharge_pct);
    json_number(", ", "range_km", r->range_km);
    json_number(", ", "rms_deviation_kmh", r->rms_kmh);
    printf(", \"violations\": %d", r->violations);
    json_number(", ", "violation_s", r->violation_s);
    printf(", \"j2951\": {");
    json_number("", "er", r->er);
    json_number(", ", "dr", r->dr);
    json_number(", ", "eer", r->eer);
    json_number(", ", "ascr", r->ascr);
    json_number(", ", "iwr", r->iwr);
    json_number(", ", "rmsse_kmh", r->rmsse_kmh);
    printf("}, \"end\": ");
    json_string(r->end);
    printf(", \"recording\": ");
    json_string(r->recording);
    printf(", \"version\": ");
    json_string(r->version);
    printf("}");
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
