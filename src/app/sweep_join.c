/*
 * sweep_join.c - shards' CSV files joined into the whole sweep's table
 * (sweep_join.h).  The files are read a line at a time, in turn, so that a
 * sweep of millions of designs is joined in the memory of a line each.
 */
#include <errno.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "fail.h"
#include "sweep.h"
#include "sweep_join.h"

/* The distinct values an axis took: an open-addressed set of doubles. */
struct value_set {
    double *v;
    unsigned char *used;
    size_t n, cap;
};

static size_t slot_of(const struct value_set *set, double x)
{
    unsigned long long bits;
    size_t i;

    memcpy(&bits, &x, sizeof bits);
    bits ^= bits >> 33;
    bits *= 0xff51afd7ed558ccdULL;
    bits ^= bits >> 33;
    for (i = (size_t)bits & (set->cap - 1); set->used[i] && set->v[i] != x;)
        i = (i + 1) & (set->cap - 1);
    return i;
}

/* Add x; 0, or -1 if memory could not be had. */
static int set_add(struct value_set *set, double x)
{
    size_t i;

    if (2 * (set->n + 1) > set->cap) {
        struct value_set bigger = { NULL, NULL, 0, set->cap == 0 ? 64 : 2 * set->cap };

        bigger.v = malloc(bigger.cap * sizeof *bigger.v);
        bigger.used = calloc(bigger.cap, 1);
        if (bigger.v == NULL || bigger.used == NULL) {
            free(bigger.v);
            free(bigger.used);
            return -1;
        }
        for (size_t k = 0; k < set->cap; k++) {
            if (set->used[k]) {
                size_t j = slot_of(&bigger, set->v[k]);

                bigger.v[j] = set->v[k];
                bigger.used[j] = 1;
                bigger.n++;
            }
        }
        free(set->v);
        free(set->used);
        *set = bigger;
    }
    i = slot_of(set, x);
    if (!set->used[i]) {
        set->v[i] = x;
        set->used[i] = 1;
        set->n++;
    }
    return 0;
}

struct shard {
    const char *path;
    FILE *f;
    char *line;
    size_t room;
    long line_no;
    long rows;
};

/* The shard's next line into sh->line: its length, 0 at its end, or -1 if
 * it cannot be read or does not end (cut short), with *why. */
static long next_line(struct shard *sh, struct fail *why)
{
    ssize_t len;

    errno = 0;
    len = getline(&sh->line, &sh->room, sh->f);
    if (len < 0) {
        if (ferror(sh->f))
            return fail_add(why, EXIT_BAD_INPUT, sh->path, "cannot read: %s", strerror(errno)),
                   -1;
        return 0;
    }
    sh->line_no++;
    if (sh->line[len - 1] != '\n') {
        fail_add(why, EXIT_BAD_INPUT, "", "%s:%ld: the line is cut short (no line end): not a "
                 "whole shard", sh->path, sh->line_no);
        return -1;
    }
    return (long)len;
}

/* The header's axes: the columns before "status". */
static int axes_of(const char *header)
{
    int n = 0;

    for (const char *p = header; *p != '\0' && *p != '\r' && *p != '\n'; n++) {
        size_t len = strcspn(p, ",\r\n");

        if (len == 6 && strncmp(p, "status", 6) == 0)
            return n;
        p += len;
        if (*p == ',')
            p++;
    }
    return -1;
}

/* The row's axis values (the first n fields); false if one is not a number. */
static bool values_of(const char *row, int n, double *v)
{
    const char *p = row;

    for (int i = 0; i < n; i++) {
        char *end;

        v[i] = strtod(p, &end);
        if (end == p || *end != ',')
            return false;
        p = end + 1;
    }
    return true;
}

/* a before b in the grid's order: the first axis slowest, the last fastest. */
static bool grid_before(const double *a, const double *b, int n)
{
    for (int i = 0; i < n; i++) {
        if (a[i] != b[i])
            return a[i] < b[i];
    }
    return false;
}

/* Every shard's header, the same as the first's; the number of axes. */
static int read_headers(struct shard *sh, int n, int *naxes, struct fail *why)
{
    for (int k = 0; k < n; k++) {
        long len = next_line(&sh[k], why);

        if (len < 0)
            return EXIT_BAD_INPUT;
        if (len == 0)
            return fail_add(why, EXIT_BAD_INPUT, sh[k].path,
                            "empty: not a sweep's CSV (evsim sweep --shard K/N --csv FILE)");
        if (k == 0) {
            *naxes = axes_of(sh[0].line);
            if (*naxes < 1 || *naxes > SWEEP_MAX_AXES)
                return fail_add(why, EXIT_BAD_INPUT, "",
                                "%s:1: not a sweep's CSV header (its axes, status, why and the "
                                "figures)",
                                sh[0].path);
        } else if (strcmp(sh[k].line, sh[0].line) != 0) {
            return fail_add(why, EXIT_BAD_INPUT, "",
                            "%s:1: its columns are not %s's: the shards of one sweep have "
                            "the same header",
                            sh[k].path, sh[0].path);
        }
    }
    return 0;
}

/* Shard k has a row past the interleave's turn: past where shard `ended` ended. */
static int extra_row(const struct shard *sh, int k, int ended, int n, struct fail *why)
{
    return fail_add(why, EXIT_BAD_INPUT, "",
                    "%s:%ld: a row more than %s has: the shards are not given in their order, 1 "
                    "to %d, or are not of one sweep",
                    sh[k].path, sh[k].line_no, sh[ended].path, n);
}

/* The rows in turn, shard 1 to N, until each is at its end: every shard
 * then at its end within the same round, none before a shard it follows. */
static int interleave(struct shard *sh, int n, int naxes, struct value_set *seen, FILE *out,
                      struct fail *why)
{
    double prev[SWEEP_MAX_AXES], cur[SWEEP_MAX_AXES];
    bool any = false;
    int ended = -1;                      /* the first shard found at its end */

    while (ended < 0) {
        for (int k = 0; k < n; k++) {
            long len = next_line(&sh[k], why);

            if (len < 0)
                return EXIT_BAD_INPUT;
            if (len == 0) {
                if (ended < 0)
                    ended = k;
                continue;
            }
            if (ended >= 0)
                return extra_row(sh, k, ended, n, why);
            if (!values_of(sh[k].line, naxes, cur))
                return fail_add(why, EXIT_BAD_INPUT, "",
                                "%s:%ld: expected the row's %d axis values, numbers, first",
                                sh[k].path, sh[k].line_no, naxes);
            if (any && !grid_before(prev, cur, naxes))
                return fail_add(why, EXIT_BAD_INPUT, "",
                                "%s:%ld: this design comes before the one it follows on the "
                                "grid: give the shards in their order, 1 to %d, each of one "
                                "sweep",
                                sh[k].path, sh[k].line_no, n);
            for (int a = 0; a < naxes; a++) {
                if (set_add(&seen[a], cur[a]) != 0)
                    return fail_add(why, 1, "", "out of memory joining the shards");
            }
            memcpy(prev, cur, sizeof cur);
            any = true;
            sh[k].rows++;
            fputs(sh[k].line, out);
        }
    }
    /* Those before the first to end have had their last row: nothing more. */
    for (int k = 0; k < ended; k++) {
        long len = next_line(&sh[k], why);

        if (len < 0)
            return EXIT_BAD_INPUT;
        if (len > 0)
            return extra_row(sh, k, ended, n, why);
    }
    return 0;
}

/* The rows are the whole grid: as many as every combination of the axes'
 * values (a shard left out leaves combinations out). */
static int whole_grid(const struct shard *sh, int n, int naxes, const struct value_set *seen,
                      struct fail *why)
{
    double combinations = 1.0;
    long rows = 0;

    for (int a = 0; a < naxes; a++)
        combinations *= (double)seen[a].n;
    for (int k = 0; k < n; k++)
        rows += sh[k].rows;
    if ((double)rows == combinations)
        return 0;
    return fail_add(why, EXIT_BAD_INPUT, "",
                    "%d files hold %ld designs of a grid of %.0f: a shard is missing (give "
                    "every shard, 1 to N)",
                    n, rows, combinations);
}

int sweep_join(const char *const *paths, int n, FILE *out, struct fail *why)
{
    struct shard *sh = calloc((size_t)n, sizeof *sh);
    struct value_set seen[SWEEP_MAX_AXES];
    int naxes = 0, rc = 0;

    if (sh == NULL)
        return fail_add(why, 1, "", "out of memory joining %d shards", n);
    for (int k = 0; k < n && rc == 0; k++) {
        sh[k].path = paths[k];
        sh[k].f = fopen(paths[k], "rb");
        if (sh[k].f == NULL)
            rc = fail_add(why, EXIT_BAD_INPUT, paths[k], "cannot read: %s", strerror(errno));
    }
    if (rc == 0)
        rc = read_headers(sh, n, &naxes, why);
    memset(seen, 0, sizeof seen);
    if (rc == 0) {
        fputs(sh[0].line, out);
        rc = interleave(sh, n, naxes, seen, out, why);
    }
    if (rc == 0)
        rc = whole_grid(sh, n, naxes, seen, why);
    for (int a = 0; a < SWEEP_MAX_AXES; a++) {
        free(seen[a].v);
        free(seen[a].used);
    }
    for (int k = 0; k < n; k++) {
        if (sh[k].f != NULL)
            fclose(sh[k].f);
        free(sh[k].line);
    }
    free(sh);
    return rc;
}
