/* test_history.c - the history database: created on first use at the
 * current schema, migrated from schema 1 with what it kept, refused when
 * newer or not a database, shared by processes writing at once, read
 * without waiting for a writer or writing anything, a run kept while
 * another holds the history pending until it is free, and a full database
 * said as such. */
#include "ensure.h"
#include "fail.h"
#include "history.h"
#include "setup.h"
#include "sim.h"

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <sqlite3.h>


/* The history's functions, what they say as the text a front end shows. */
static void text_of(const struct fail *why, char *err, size_t n)
{
    err[0] = '\0';
    if (why->n > 0)
        fail_line_text(why, 0, NULL, err, n);
}

static struct history *open_text(const char *path, enum history_mode mode, char *err, size_t n)
{
    struct fail why;
    struct history *h;

    fail_clear(&why);
    h = history_open(path, mode, &why);
    text_of(&why, err, n);
    return h;
}

static int add_text(struct history *h, const struct history_run *r, long long *id, char *err,
                    size_t n)
{
    struct fail why;
    int rc;

    fail_clear(&why);
    rc = history_add(h, r, id, &why);
    text_of(&why, err, n);
    return rc;
}

static int keep_text(const char *path, const struct history_run *r, long long *id, char *err,
                     size_t n)
{
    struct fail why;
    int rc;

    fail_clear(&why);
    rc = history_keep(path, r, id, &why);
    text_of(&why, err, n);
    return rc;
}

static int list_text(struct history *h, const struct history_filter *f, history_fn fn, void *ctx,
                     char *err, size_t n)
{
    struct fail why;
    int rc;

    fail_clear(&why);
    rc = history_list(h, f, fn, ctx, &why);
    text_of(&why, err, n);
    return rc;
}

static int pending_text(struct history *h, char *err, size_t n)
{
    struct fail why;
    int rc;

    fail_clear(&why);
    rc = history_pending(h, &why);
    text_of(&why, err, n);
    return rc;
}

static int set_recording_text(struct history *h, long long id, const char *path, char *err,
                              size_t n)
{
    struct fail why;
    int rc;

    fail_clear(&why);
    rc = history_set_recording(h, id, path, &why);
    text_of(&why, err, n);
    return rc;
}

static char dir[64];

static int setup_dir(void **state)
{
    (void)state;
    snprintf(dir, sizeof dir, "/tmp/evsim-history-XXXXXX");
    return mkdtemp(dir) == NULL;
}

static int remove_dir(void **state)
{
    char cmd[128];

    (void)state;
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    return system(cmd) != 0;
}

static void path_of(const char *name, char *out, size_t n)
{
    snprintf(out, n, "%s/%s", dir, name);
}

static void a_run(struct history_run *r, const char *driver, double km, double pct)
{
    struct sim_totals t;
    struct sim_quality q;

    memset(&t, 0, sizeof t);
    memset(&q, 0, sizeof q);
    t.time_s = 1369.0;
    t.distance_km = km;
    t.discharge_pct = pct;
    t.battery_kwh = 1.5;
    t.rms_deviation_kmh = 3.5;
    t.end = SIM_END_SCHEDULE;
    q.violations = 2;
    q.er = 1.0;
    q.excused_s = 433.0;
    q.excused_kmh = 35.25;
    history_fill(r, "run", "t.deck", "[vehicle]\n", 10, "udds", driver, 6, &t, &q);
}

struct count {
    int n;
    double range_km;
    char driver[64];
    double excused_s, excused_kmh;
};

static void counter(void *ctx, const struct history_run *r)
{
    struct count *c = ctx;

    if (c->n++ == 0) {
        c->range_km = r->range_km;
        snprintf(c->driver, sizeof c->driver, "%s", r->driver);
        c->excused_s = r->excused_s;
        c->excused_kmh = r->excused_kmh;
    }
}

/* a_run's time behind the band at full power and how far, read back. */
static void kept_behind(const struct count *c)
{
    ENSURE_NEAR(c->excused_s, 433.0, 0.0);
    ENSURE_NEAR(c->excused_kmh, 35.25, 0.0);
}

/* First use: the file and the current schema; a run kept reads back. */
static void created(void **state)
{
    char path[128], err[600];
    struct history *h;
    struct history_run r;
    struct history_filter f = { NULL, NULL, NULL, NULL, 0 };
    struct count c = { 0, 0.0, "", 0.0, 0.0 };
    long long id;

    (void)state;
    path_of("new.sqlite", path, sizeof path);
    h = open_text(path, HISTORY_WRITE, err, sizeof err);
    assert_non_null(h);
    assert_int_equal(history_schema(h), HISTORY_SCHEMA);
    a_run(&r, "micro 2", 11.6, 12.5);
    ENSURE_NEAR(r.range_km, 92.8, 1e-9);   /* 11.6 km for 12.5 %: 92.8 km to 100 % */
    assert_int_equal(add_text(h, &r, &id, err, sizeof err), 0);
    assert_true(id > 0);
    assert_int_equal(set_recording_text(h, id, "/x/y.evrec", err, sizeof err), 0);
    assert_int_equal(list_text(h, &f, counter, &c, err, sizeof err), 0);
    assert_int_equal(c.n, 1);
    assert_string_equal(c.driver, "micro 2");
    /* How long and how far behind the band at full power, kept beside the
     * violations. */
    kept_behind(&c);
    f.driver = "micro";
    c.n = 0;
    assert_int_equal(list_text(h, &f, counter, &c, err, sizeof err), 0);
    assert_int_equal(c.n, 1);
    f.driver = "LQR";
    c.n = 0;
    assert_int_equal(list_text(h, &f, counter, &c, err, sizeof err), 0);
    assert_int_equal(c.n, 0);
    history_close(h);
}

/* A database of schema 1 (who drove what, how far) is migrated: its runs
 * kept, the range they imply filled in. */
static void migrated(void **state)
{
    char path[128], err[600];
    sqlite3 *db;
    struct history *h;
    struct history_filter f = { NULL, NULL, NULL, NULL, 0 };
    struct count c = { 0, 0.0, "", 0.0, 0.0 };

    (void)state;
    path_of("old.sqlite", path, sizeof path);
    assert_int_equal(sqlite3_open(path, &db), SQLITE_OK);
    assert_int_equal(sqlite3_exec(db,
                                  "CREATE TABLE runs (id INTEGER PRIMARY KEY, at TEXT NOT NULL,"
                                  " deck TEXT NOT NULL, schedule TEXT NOT NULL, driver TEXT NOT NULL,"
                                  " time_s REAL, distance_km REAL, battery_kwh REAL,"
                                  " discharge_pct REAL, rms_kmh REAL);"
                                  "INSERT INTO runs (at, deck, schedule, driver, time_s, distance_km,"
                                  " battery_kwh, discharge_pct, rms_kmh) VALUES ('2026-01-01 10:00:00',"
                                  " 'old.deck', 'udds', 'you', 1369, 10.0, 1.4, 12.5, 4.0);"
                                  "PRAGMA user_version = 1;",
                                  NULL, NULL, NULL),
                     SQLITE_OK);
    sqlite3_close(db);
    /* A reader migrates it too: it could not read schema 1's table. */
    h = open_text(path, HISTORY_READ, err, sizeof err);
    if (h == NULL)
        fail_msg("%s", err);
    assert_int_equal(history_schema(h), HISTORY_SCHEMA);
    assert_int_equal(list_text(h, &f, counter, &c, err, sizeof err), 0);
    assert_int_equal(c.n, 1);
    assert_string_equal(c.driver, "you");
    ENSURE_NEAR(c.range_km, 80.0, 1e-9);
    history_close(h);
    /* Opened again, nothing more to do. */
    h = open_text(path, HISTORY_WRITE, err, sizeof err);
    assert_non_null(h);
    assert_int_equal(history_schema(h), HISTORY_SCHEMA);
    history_close(h);
}

/* A database of schema 4, before the time behind the band at full power was
 * kept: migrated, its run says it does not know (NaN), a run kept after it
 * keeps both figures. */
static void migrated_from_4(void **state)
{
    struct history_filter f = { NULL, NULL, NULL, NULL, 1 };
    struct count c = { 0, 0.0, "", 0.0, 0.0 };
    char path[128], err[600];
    struct history_run r;
    struct history *h;
    long long id;
    sqlite3 *db;

    (void)state;
    path_of("four.sqlite", path, sizeof path);
    assert_int_equal(sqlite3_open(path, &db), SQLITE_OK);
    assert_int_equal(
        sqlite3_exec(db,
                     "CREATE TABLE runs (id INTEGER PRIMARY KEY, at TEXT NOT NULL,"
                     " deck TEXT NOT NULL, schedule TEXT NOT NULL, driver TEXT NOT NULL,"
                     " time_s REAL, distance_km REAL, battery_kwh REAL, discharge_pct REAL,"
                     " rms_kmh REAL, kind TEXT NOT NULL DEFAULT 'run',"
                     " deck_hash TEXT NOT NULL DEFAULT '', states INTEGER NOT NULL DEFAULT 0,"
                     " range_km REAL, violations INTEGER, violation_s REAL, er REAL, dr REAL,"
                     " eer REAL, ascr REAL, iwr REAL, rmsse_kmh REAL,"
                     " end_reason TEXT NOT NULL DEFAULT '', recording TEXT NOT NULL DEFAULT '',"
                     " version TEXT NOT NULL DEFAULT '', shares TEXT NOT NULL DEFAULT '',"
                     " pending TEXT);"
                     "CREATE INDEX runs_by_deck ON runs (deck_hash, schedule);"
                     "CREATE UNIQUE INDEX runs_by_pending ON runs (pending);"
                     "INSERT INTO runs (at, deck, schedule, driver, time_s, distance_km,"
                     " battery_kwh, discharge_pct, rms_kmh, violations, violation_s) VALUES"
                     " ('2026-12-01 10:00:00', 'four.deck', 'us06', 'schedule', 600, 12.0,"
                     " 2.0, 10.0, 18.9, 0, 0);"
                     "PRAGMA user_version = 4;",
                     NULL, NULL, NULL),
        SQLITE_OK);
    sqlite3_close(db);
    h = open_text(path, HISTORY_WRITE, err, sizeof err);
    if (h == NULL)
        fail_msg("%s", err);
    assert_int_equal(history_schema(h), 5);
    assert_int_equal(list_text(h, &f, counter, &c, err, sizeof err), 0);
    assert_int_equal(c.n, 1);
    assert_string_equal(c.driver, "schedule");
    assert_true(isnan(c.excused_s) && isnan(c.excused_kmh));
    a_run(&r, "micro 3", 11.6, 12.5);
    assert_int_equal(add_text(h, &r, &id, err, sizeof err), 0);
    c.n = 0;
    assert_int_equal(list_text(h, &f, counter, &c, err, sizeof err), 0);
    assert_string_equal(c.driver, "micro 3");
    kept_behind(&c);
    history_close(h);
}

static void refused(void **state)
{
    char path[128], err[600];
    sqlite3 *db;
    FILE *f;

    (void)state;
    path_of("newer.sqlite", path, sizeof path);
    assert_int_equal(sqlite3_open(path, &db), SQLITE_OK);
    assert_int_equal(sqlite3_exec(db, "PRAGMA user_version = 99;", NULL, NULL, NULL), SQLITE_OK);
    sqlite3_close(db);
    for (int mode = HISTORY_READ; mode <= HISTORY_WRITE; mode++) {
        assert_null(open_text(path, mode, err, sizeof err));
        assert_non_null(strstr(err, "schema 99 is newer"));
    }
    path_of("junk.sqlite", path, sizeof path);
    f = fopen(path, "w");
    assert_non_null(f);
    fputs("this is not a database, but it is where the history should be\n", f);
    for (int i = 0; i < 200; i++)
        fputs("junk junk junk junk junk junk junk junk\n", f);
    fclose(f);
    for (int mode = HISTORY_READ; mode <= HISTORY_WRITE; mode++) {
        assert_null(open_text(path, mode, err, sizeof err));
        assert_non_null(strstr(err, path));
        assert_non_null(strstr(err, "file is not a database"));
    }
}

/* Processes opening a new history at once and keeping runs: every run kept,
 * none lost, no "database is locked" - those that found it held past the
 * busy wait pending, and folded in by the next to open it to write. */
static void shared(void **state)
{
    char path[128], err[600];
    struct history *h;
    struct history_filter f = { NULL, NULL, NULL, NULL, 0 };
    struct count c = { 0, 0.0, "", 0.0, 0.0 };
    pid_t kids[6];
    int gate[2];

    (void)state;
    path_of("shared.sqlite", path, sizeof path);
    /* The children open together: each waits for the gate to close. */
    assert_int_equal(pipe(gate), 0);
    for (int k = 0; k < 6; k++) {
        kids[k] = fork();
        assert_true(kids[k] >= 0);
        if (kids[k] == 0) {
            struct history_run r;
            char byte;

            close(gate[1]);
            if (read(gate[0], &byte, 1) != 0)
                _exit(4);
            a_run(&r, k == 0 ? "you" : "operator", 10.0, 12.0);
            for (int i = 0; i < 20; i++)
                if (keep_text(path, &r, NULL, err, sizeof err) < 0) {
                    fprintf(stderr, "# child %d: %s\n", k, err);
                    _exit(3);
                }
            _exit(0);
        }
    }
    close(gate[0]);
    close(gate[1]);
    for (int k = 0; k < 6; k++) {
        int status;

        assert_int_equal(waitpid(kids[k], &status, 0), kids[k]);
        assert_true(WIFEXITED(status));
        assert_int_equal(WEXITSTATUS(status), 0);
    }
    h = open_text(path, HISTORY_WRITE, err, sizeof err);
    if (h == NULL)
        fail_msg("%s", err);
    assert_int_equal(list_text(h, &f, counter, &c, err, sizeof err), 0);
    assert_int_equal(c.n, 120);
    assert_int_equal(pending_text(h, err, sizeof err), 0);
    history_close(h);
}

/* Another evsim in the middle of keeping a run: a process holding the
 * history's write lock, a row written and not committed, until the pipe
 * *release is closed.  Its pid. */
static pid_t hold_lock(const char *path, int *release)
{
    int ready[2], go[2];
    pid_t pid;
    char byte;

    assert_int_equal(pipe(ready), 0);
    assert_int_equal(pipe(go), 0);
    pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        sqlite3 *db;

        close(ready[0]);
        close(go[1]);
        if (sqlite3_open(path, &db) != SQLITE_OK
            || sqlite3_exec(db, "BEGIN IMMEDIATE; INSERT INTO runs (at, deck, schedule, driver)"
                                " VALUES ('now', 'held.deck', 'udds', 'held');",
                            NULL, NULL, NULL) != SQLITE_OK)
            _exit(2);
        if (write(ready[1], "x", 1) != 1 || read(go[0], &byte, 1) != 0)
            _exit(3);
        sqlite3_close(db);
        _exit(0);
    }
    close(ready[1]);
    close(go[0]);
    assert_int_equal(read(ready[0], &byte, 1), 1);
    close(ready[0]);
    *release = go[1];
    return pid;
}

static void release_lock(pid_t pid, int release)
{
    int status;

    close(release);
    assert_int_equal(waitpid(pid, &status, 0), pid);
    assert_true(WIFEXITED(status));
    assert_int_equal(WEXITSTATUS(status), 0);
}

static double now_s(void)
{
    struct timespec t;

    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* A history with one run kept, at path. */
static void one_run(const char *path)
{
    char err[600];
    struct history *h = open_text(path, HISTORY_WRITE, err, sizeof err);
    struct history_run r;

    if (h == NULL)
        fail_msg("%s", err);
    a_run(&r, "operator", 10.0, 12.0);
    assert_int_equal(add_text(h, &r, NULL, err, sizeof err), 0);
    history_close(h);
}

/* A busy wait of 10 s, so that a reader that waited at all for the writer
 * would be seen to, however loaded the machine the test runs on. */
static void wait_long(struct sqlite3 *db)
{
    assert_int_equal(sqlite3_busy_timeout(db, 10000), SQLITE_OK);
}

/* A reader while another evsim holds the write lock: the runs committed
 * before, at once - not after the writer's busy wait. */
static void reader_waits_for_no_writer(void **state)
{
    char path[128], err[600];
    struct history *h;
    struct history_filter f = { NULL, NULL, NULL, NULL, 0 };
    struct count c = { 0, 0.0, "", 0.0, 0.0 };
    int release;
    pid_t pid;
    double t0, took;

    (void)state;
    path_of("held.sqlite", path, sizeof path);
    one_run(path);
    pid = hold_lock(path, &release);
    history_set_open_hook(wait_long);
    t0 = now_s();
    h = open_text(path, HISTORY_READ, err, sizeof err);
    history_set_open_hook(NULL);
    if (h == NULL)
        fail_msg("%s", err);
    assert_int_equal(list_text(h, &f, counter, &c, err, sizeof err), 0);
    history_close(h);
    took = now_s() - t0;
    release_lock(pid, release);
    assert_int_equal(c.n, 1);
    assert_string_equal(c.driver, "operator");
    if (took > 2.0)
        fail_msg("the reader took %.3f s with a writer holding the history", took);
}

/* A reader of a history at the current schema leaves the file as it was:
 * no migration, no checkpoint on close. */
static void reader_writes_nothing(void **state)
{
    char path[128], err[600];
    struct history *h;
    struct history_filter f = { NULL, NULL, NULL, NULL, 0 };
    struct count c = { 0, 0.0, "", 0.0, 0.0 };
    struct stat before, after;

    (void)state;
    path_of("quiet.sqlite", path, sizeof path);
    one_run(path);
    assert_int_equal(stat(path, &before), 0);
    usleep(20000);                   /* past the file system's clock's tick */
    h = open_text(path, HISTORY_READ, err, sizeof err);
    if (h == NULL)
        fail_msg("%s", err);
    assert_int_equal(list_text(h, &f, counter, &c, err, sizeof err), 0);
    history_close(h);
    assert_int_equal(stat(path, &after), 0);
    assert_int_equal(c.n, 1);
    assert_true(after.st_size == before.st_size);
    assert_true(after.st_mtim.tv_sec == before.st_mtim.tv_sec
                && after.st_mtim.tv_nsec == before.st_mtim.tv_nsec);
}

/* The newest run a listing gives. */
static void newest(void *ctx, const struct history_run *r)
{
    struct history_run *first = ctx;

    if (first->id == 0)
        *first = *r;
}

/* The pending files of the history named name: how many, the last to out. */
static int pending_files(const char *name, char *out, size_t n)
{
    char pdir[128], prefix[64];
    DIR *d;
    struct dirent *e;
    int k = 0;

    snprintf(pdir, sizeof pdir, "%s/pending", dir);
    snprintf(prefix, sizeof prefix, "%s-", name);
    d = opendir(pdir);
    if (d == NULL)
        return 0;
    while ((e = readdir(d)) != NULL)
        if (strncmp(e->d_name, prefix, strlen(prefix)) == 0) {
            snprintf(out, n, "%s/%s", pdir, e->d_name);
            k++;
        }
    closedir(d);
    return k;
}

static void copy_file(const char *from, const char *to)
{
    char cmd[1000];

    snprintf(cmd, sizeof cmd, "cp '%s' '%s'", from, to);
    assert_int_equal(system(cmd), 0);
}

/* A run kept while another evsim holds the history: at once, pending in a
 * file of its own, every field as it was; folded in by the next evsim that
 * opens the history to write, and kept once even if its file comes back
 * (an evsim stopped between committing it and removing it). */
static void held_run_pending(void **state)
{
    char path[128], err[1200], file[400], copy[400];
    struct history *h;
    struct history_run r, got;
    struct history_filter f = { NULL, NULL, NULL, NULL, 0 };
    struct count c = { 0, 0.0, "", 0.0, 0.0 };
    long long id = 7;
    int release, rc;
    pid_t pid;
    double t0, took;

    (void)state;
    path_of("busy.sqlite", path, sizeof path);
    one_run(path);
    a_run(&r, "micro 2", 11.6, 12.5);
    snprintf(r.shares, sizeof r.shares, "you 50 %%, micro 2 50 %%\nand a \\ too");
    snprintf(r.recording, sizeof r.recording, "/a dir/with spaces.evrec");
    r.eer = (double)NAN;
    pid = hold_lock(path, &release);
    t0 = now_s();
    rc = keep_text(path, &r, &id, err, sizeof err);
    took = now_s() - t0;
    assert_int_equal(pending_files("busy.sqlite", file, sizeof file), rc == HISTORY_PENDING);
    release_lock(pid, release);
    if (rc != HISTORY_PENDING)
        fail_msg("kept as %d: %s", rc, err);
    assert_true(id == 0);
    assert_non_null(strstr(err, "is busy"));
    assert_non_null(strstr(err, file));
    /* Its wait is BUSY_WAIT_MS (250 ms), never seconds: 3 s leaves a loaded
     * machine room and still catches a wait of seconds. */
    if (took > 3.0)
        fail_msg("the run waited %.3f s for the history", took);
    path_of("kept-once.run", copy, sizeof copy);
    copy_file(file, copy);

    h = open_text(path, HISTORY_WRITE, err, sizeof err);
    if (h == NULL)
        fail_msg("%s", err);
    memset(&got, 0, sizeof got);
    assert_int_equal(list_text(h, &f, newest, &got, err, sizeof err), 0);
    assert_int_equal(list_text(h, &f, counter, &c, err, sizeof err), 0);
    history_close(h);
    assert_int_equal(c.n, 2);
    assert_int_equal(pending_files("busy.sqlite", file, sizeof file), 0);
    assert_string_equal(got.driver, "micro 2");
    assert_string_equal(got.shares, r.shares);
    assert_string_equal(got.recording, r.recording);
    assert_string_equal(got.at, r.at);
    assert_true(got.distance_km == r.distance_km && got.range_km == r.range_km);
    assert_true(isnan(got.eer) && got.er == r.er);
    assert_int_equal(got.violations, 2);
    assert_int_equal(got.states, 6);

    /* Its file again: nothing more is kept, and it goes. */
    copy_file(copy, file);
    assert_int_equal(pending_files("busy.sqlite", file, sizeof file), 1);
    h = open_text(path, HISTORY_WRITE, err, sizeof err);
    assert_non_null(h);
    c.n = 0;
    assert_int_equal(list_text(h, &f, counter, &c, err, sizeof err), 0);
    history_close(h);
    assert_int_equal(c.n, 2);
    assert_int_equal(pending_files("busy.sqlite", file, sizeof file), 0);
}

/* A pending file that is not a run keeps no other run from being kept; it
 * is said, and left for the user to look at. */
static void odd_pending_file(void **state)
{
    char path[128], err[1200], odd[200];
    struct history_run r;
    long long id = 0;
    FILE *f;

    (void)state;
    path_of("odd.sqlite", path, sizeof path);
    one_run(path);
    snprintf(odd, sizeof odd, "%s/pending", dir);
    mkdir(odd, 0700);
    snprintf(odd, sizeof odd, "%s/pending/odd.sqlite-by-hand.run", dir);
    f = fopen(odd, "w");
    assert_non_null(f);
    fputs("evsim pending run 1\ndriver you\nspeed fast\n", f);
    fclose(f);
    a_run(&r, "you", 10.0, 12.0);
    assert_int_equal(keep_text(path, &r, &id, err, sizeof err), 0);
    assert_true(id == 2);
    assert_non_null(strstr(err, "odd.sqlite-by-hand.run:3: not a pending run: not a field of a"
                                " run"));
    assert_int_equal(access(odd, F_OK), 0);
}

/* The database as full as it is now: SQLite's page limit at its size. */
static void no_more_pages(struct sqlite3 *db)
{
    assert_int_equal(sqlite3_exec(db, "PRAGMA max_page_count = 1;", NULL, NULL, NULL), SQLITE_OK);
}

/* A full database (SQLITE_FULL): the run is not kept, not pending, and err
 * says why. */
static void full(void **state)
{
    char path[128], err[1200], file[400];
    struct history *h;
    struct history_run r;
    struct history_filter f = { NULL, NULL, NULL, NULL, 0 };
    struct count c = { 0, 0.0, "", 0.0, 0.0 };
    long long id = 7;
    int rc;

    (void)state;
    path_of("full.sqlite", path, sizeof path);
    one_run(path);
    a_run(&r, "you", 10.0, 12.0);
    /* More than the free room in the table's page: it needs another. */
    memset(r.recording, 'x', sizeof r.recording - 1);
    history_set_open_hook(no_more_pages);
    rc = keep_text(path, &r, &id, err, sizeof err);
    history_set_open_hook(NULL);
    assert_int_equal(rc, -1);
    assert_true(id == 0);
    assert_non_null(strstr(err, path));
    assert_non_null(strstr(err, "cannot keep the run: database or disk is full"));
    assert_int_equal(pending_files("full.sqlite", file, sizeof file), 0);
    h = open_text(path, HISTORY_READ, err, sizeof err);
    assert_non_null(h);
    assert_int_equal(list_text(h, &f, counter, &c, err, sizeof err), 0);
    history_close(h);
    assert_int_equal(c.n, 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(created),
        cmocka_unit_test(migrated),
        cmocka_unit_test(migrated_from_4),
        cmocka_unit_test(refused),
        cmocka_unit_test(shared),
        cmocka_unit_test(reader_waits_for_no_writer),
        cmocka_unit_test(reader_writes_nothing),
        cmocka_unit_test(held_run_pending),
        cmocka_unit_test(odd_pending_file),
        cmocka_unit_test(full),
    };

    ensure_main();
    return cmocka_run_group_tests(tests, setup_dir, remove_dir);
}
