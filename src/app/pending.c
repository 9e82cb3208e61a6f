/*
 * pending.c - runs waiting to be kept in the history (pending.h).
 *
 * A pending file is text: a first line saying what it is, then the run's
 * fields one a line, "name value", with a value's backslashes and line ends
 * escaped.  One table of the fields serves the writer and the reader.  The
 * file is written beside its final name and renamed into place
 * (savefile.h), so a reader finds the whole run or none; its name is the
 * time and the process that wrote it, so that none is written twice.
 */
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "pending.h"
#include "savefile.h"

#define PENDING_HEAD "evsim pending run 1"
#define PENDING_SUFFIX ".run"

enum field_type { FIELD_TEXT, FIELD_INT, FIELD_REAL };

struct field {
    const char *name;
    enum field_type type;
    size_t offset;
    size_t size;                     /* a text's room, with its '\0' */
};

#define RUN_FIELD(f, t)                                                                    \
    { .name = #f, .type = (t), .offset = offsetof(struct history_run, f),                  \
      .size = sizeof(((struct history_run *)0)->f) }

static const struct field fields[] = {
    RUN_FIELD(at, FIELD_TEXT),
    RUN_FIELD(kind, FIELD_TEXT),
    RUN_FIELD(deck, FIELD_TEXT),
    RUN_FIELD(deck_hash, FIELD_TEXT),
    RUN_FIELD(schedule, FIELD_TEXT),
    RUN_FIELD(driver, FIELD_TEXT),
    RUN_FIELD(shares, FIELD_TEXT),
    RUN_FIELD(states, FIELD_INT),
    RUN_FIELD(time_s, FIELD_REAL),
    RUN_FIELD(distance_km, FIELD_REAL),
    RUN_FIELD(battery_kwh, FIELD_REAL),
    RUN_FIELD(discharge_pct, FIELD_REAL),
    RUN_FIELD(range_km, FIELD_REAL),
    RUN_FIELD(rms_kmh, FIELD_REAL),
    RUN_FIELD(violations, FIELD_INT),
    RUN_FIELD(violation_s, FIELD_REAL),
    RUN_FIELD(er, FIELD_REAL),
    RUN_FIELD(dr, FIELD_REAL),
    RUN_FIELD(eer, FIELD_REAL),
    RUN_FIELD(ascr, FIELD_REAL),
    RUN_FIELD(iwr, FIELD_REAL),
    RUN_FIELD(rmsse_kmh, FIELD_REAL),
    RUN_FIELD(excused_s, FIELD_REAL),
    RUN_FIELD(excused_kmh, FIELD_REAL),
    RUN_FIELD(end, FIELD_TEXT),
    RUN_FIELD(recording, FIELD_TEXT),
    RUN_FIELD(version, FIELD_TEXT),
};

#define N_FIELDS (sizeof fields / sizeof fields[0])

void pending_place_of(struct pending_place *p, const char *path)
{
    const char *slash = strrchr(path, '/');

    if (slash == NULL)
        snprintf(p->dir, sizeof p->dir, "pending");
    else
        snprintf(p->dir, sizeof p->dir, "%.*s/pending", (int)(slash - path), path);
    snprintf(p->prefix, sizeof p->prefix, "%s-", slash != NULL ? slash + 1 : path);
}

void pending_path(const struct pending_place *p, const char *name, char *out, size_t n)
{
    snprintf(out, n, "%s/%s", p->dir, name);
}

static void put_text(FILE *f, const char *s)
{
    for (; *s != '\0'; s++) {
        if (*s == '\\')
            fputs("\\\\", f);
        else if (*s == '\n')
            fputs("\\n", f);
        else if (*s == '\r')
            fputs("\\r", f);
        else
            fputc(*s, f);
    }
}

static void put_field(FILE *f, const struct field *fd, const struct history_run *run)
{
    const char *at = (const char *)run + fd->offset;

    fprintf(f, "%s ", fd->name);
    if (fd->type == FIELD_TEXT)
        put_text(f, at);
    else if (fd->type == FIELD_INT)
        fprintf(f, "%d", *(const int *)(const void *)at);
    else
        fprintf(f, "%.17g", *(const double *)(const void *)at);   /* read back bit for bit */
    fputc('\n', f);
}

/* A name no other pending run has: the time to the nanosecond (UTC, so
 * that the names sort oldest first), the process and its count. */
static void new_name(const struct pending_place *p, char *out, size_t n)
{
    static int count;
    struct timespec now;
    struct tm tm;
    char stamp[32];

    clock_gettime(CLOCK_REALTIME, &now);
    gmtime_r(&now.tv_sec, &tm);
    strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%S", &tm);
    snprintf(out, n, "%s%s.%09ld-%ld-%d" PENDING_SUFFIX, p->prefix, stamp, now.tv_nsec,
             (long)getpid(), count++);
}

int pending_write(const struct pending_place *p, const struct history_run *run, char *out,
                  size_t n, char *err, size_t errlen)
{
    struct savefile save;
    char name[512];
    const char *why;

    if (mkdir(p->dir, 0700) != 0 && errno != EEXIST) {
        snprintf(err, errlen, "cannot make %s: %s", p->dir, strerror(errno));
        return -1;
    }
    new_name(p, name, sizeof name);
    pending_path(p, name, out, n);
    if (savefile_open(&save, out, &why) != 0) {
        snprintf(err, errlen, "cannot write %s: %s", out, why);
        return -1;
    }
    fprintf(save.f, "%s\n", PENDING_HEAD);
    for (size_t i = 0; i < N_FIELDS; i++)
        put_field(save.f, &fields[i], run);
    if (savefile_commit(&save, &why) != 0) {
        snprintf(err, errlen, "cannot write %s: %s", out, why);
        return -1;
    }
    return 0;
}

static bool ours(const struct pending_place *p, const char *name)
{
    size_t len = strlen(name), lp = strlen(p->prefix), ls = strlen(PENDING_SUFFIX);

    return len > lp + ls && strncmp(name, p->prefix, lp) == 0
           && strcmp(name + len - ls, PENDING_SUFFIX) == 0;
}

static int by_name(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

int pending_list(const struct pending_place *p, char ***names, char *err, size_t errlen)
{
    DIR *d = opendir(p->dir);
    struct dirent *e;
    char **v = NULL;
    int n = 0, room = 0;

    *names = NULL;
    if (d == NULL && errno == ENOENT)
        return 0;
    if (d == NULL) {
        snprintf(err, errlen, "cannot read %s: %s", p->dir, strerror(errno));
        return -1;
    }
    while ((e = readdir(d)) != NULL) {
        if (!ours(p, e->d_name))
            continue;
        if (n == room) {
            char **more = realloc(v, (size_t)(room = room * 2 + 8) * sizeof *v);

            if (more == NULL)
                break;
            v = more;
        }
        if ((v[n] = strdup(e->d_name)) == NULL)
            break;
        n++;
    }
    closedir(d);
    if (e != NULL) {
        pending_free(v, n);
        snprintf(err, errlen, "cannot read %s: out of memory", p->dir);
        return -1;
    }
    if (n > 1)
        qsort(v, (size_t)n, sizeof *v, by_name);
    *names = v;
    return n;
}

void pending_free(char **names, int n)
{
    for (int i = 0; i < n; i++)
        free(names[i]);
    free(names);
}

/* A text value, unescaped into out.  0, or -1 if it does not fit. */
static int get_text(const char *v, char *out, size_t n)
{
    size_t used = 0;

    for (; *v != '\0'; v++) {
        char c = *v;

        if (c == '\\' && v[1] != '\0') {
            v++;
            c = *v == 'n' ? '\n' : *v == 'r' ? '\r' : *v;
        }
        if (used + 1 >= n)
            return -1;
        out[used++] = c;
    }
    out[used] = '\0';
    return 0;
}

static int get_field(const struct field *fd, const char *v, struct history_run *run)
{
    char *at = (char *)run + fd->offset, *end;

    if (fd->type == FIELD_TEXT)
        return get_text(v, at, fd->size);
    errno = 0;
    if (fd->type == FIELD_INT) {
        long x = strtol(v, &end, 10);

        *(int *)(void *)at = (int)x;
        return *v == '\0' || *end != '\0' || errno != 0 || x != (int)x ? -1 : 0;
    }
    *(double *)(void *)at = strtod(v, &end);
    return *v == '\0' || *end != '\0' ? -1 : 0;
}

static const struct field *field_named(const char *name)
{
    for (size_t i = 0; i < N_FIELDS; i++)
        if (strcmp(fields[i].name, name) == 0)
            return &fields[i];
    return NULL;
}

/* One "name value" line into run.  NULL, or what is wrong with it. */
static const char *get_line(char *line, struct history_run *run)
{
    char *space = strchr(line, ' ');
    const struct field *fd;

    if (space == NULL)
        return "expected a field's name and its value";
    *space = '\0';
    fd = field_named(line);
    if (fd == NULL)
        return "not a field of a run";
    if (get_field(fd, space + 1, run) != 0)
        return fd->type == FIELD_TEXT ? "too long a value" : "expected a number";
    return NULL;
}

int pending_read(const char *path, struct history_run *run, char *err, size_t errlen)
{
    FILE *f = fopen(path, "re");
    char *line = NULL;
    size_t room = 0;
    ssize_t len;
    const char *why = NULL;
    int n = 0;

    memset(run, 0, sizeof *run);
    /* A run written by an evsim that did not keep them: not known. */
    run->excused_s = run->excused_kmh = (double)NAN;
    if (f == NULL) {
        snprintf(err, errlen, "cannot read %s: %s", path, strerror(errno));
        return -1;
    }
    while (why == NULL && (len = getline(&line, &room, f)) >= 0) {
        n++;
        if (len > 0 && line[len - 1] == '\n')
            line[len - 1] = '\0';
        if (n == 1)
            why = strcmp(line, PENDING_HEAD) == 0 ? NULL : "expected \"" PENDING_HEAD "\"";
        else
            why = get_line(line, run);
    }
    if (why == NULL && (ferror(f) || n == 0))
        why = ferror(f) ? strerror(errno) : "empty";
    free(line);
    fclose(f);
    if (why != NULL) {
        snprintf(err, errlen, "%s:%d: not a pending run: %s", path, n, why);
        return -1;
    }
    return 0;
}
