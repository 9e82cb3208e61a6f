/* fuzz_regress.c - the fuzz harnesses (tests/fuzz/) over every input that
 * once failed one (tests/fuzz/regress/HARNESS/) and over their seeds (the
 * shipped decks and schedules, tests/fuzz/seeds/HARNESS/), in every build:
 * a finding stays found.  A harness that crashes ends this program, which
 * the harness counts as failing; TAP, a line an input. */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "deckfile.h"
#include "fuzz/fuzz.h"

#define FUZZ_INPUT_MAX (64u << 20)   /* as big as a recording may be */

static const struct harness {
    const char *name;
    int (*run)(const uint8_t *data, size_t size);
    const char *shipped;             /* the decks/ files that seed it, by their ending */
} harnesses[] = {
    { "deck", fuzz_deck, ".deck" },
    { "card", fuzz_card, ".card" },
    { "schedule", fuzz_schedule, ".csv" },
    { "recording", fuzz_recording, NULL },
};

static int tests_run;

/* Does name end with ending (NULL: any file but the directory's own)? */
static int ends_with(const char *name, const char *ending)
{
    size_t n = strlen(name), e = ending != NULL ? strlen(ending) : 0;

    if (name[0] == '.')
        return 0;
    return ending == NULL || (n > e && strcmp(name + n - e, ending) == 0);
}

/* The harness over every file of dir that ends so; 0, or 1 if one could
 * not be read. */
static int run_dir(const struct harness *h, const char *dir, const char *ending)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    int bad = 0;

    if (d == NULL)
        return 0;
    while ((e = readdir(d)) != NULL) {
        char path[4096], *data;
        const char *why;
        size_t size = 0;

        if (!ends_with(e->d_name, ending))
            continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        data = deckfile_read(path, FUZZ_INPUT_MAX, &size, &why);
        if (data == NULL) {
            printf("not ok %d - %s: %s cannot be read: %s\n", ++tests_run, h->name, path, why);
            bad = 1;
            continue;
        }
        fflush(stdout);
        h->run((const uint8_t *)data, size);
        printf("ok %d - %s: %s\n", ++tests_run, h->name, path);
        free(data);
    }
    closedir(d);
    return bad;
}

int main(void)
{
    const char *src = getenv("EVSIM_SRCDIR");
    int bad = 0;

    fuzz_init();
    if (src == NULL)
        src = ".";
    for (size_t i = 0; i < sizeof harnesses / sizeof harnesses[0]; i++) {
        const struct harness *h = &harnesses[i];
        char dir[4096];

        snprintf(dir, sizeof dir, "%s/tests/fuzz/regress/%s", src, h->name);
        bad |= run_dir(h, dir, NULL);
        snprintf(dir, sizeof dir, "%s/tests/fuzz/seeds/%s", src, h->name);
        bad |= run_dir(h, dir, NULL);
        if (h->shipped != NULL) {
            snprintf(dir, sizeof dir, "%s/decks", src);
            bad |= run_dir(h, dir, h->shipped);
        }
    }
    printf("1..%d\n", tests_run);
    return bad || tests_run == 0;
}
