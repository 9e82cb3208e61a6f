/*
 * history.c - the history of runs in SQLite (history.h).
 *
 * The schema's version is the database's user_version.  Version 1 kept who
 * drove what and how far; version 2 added the deck's hash, the power stage,
 * the range, the drive quality, the recording and the evsim that ran it;
 * version 3 each driver's share of a drive with hand-overs.
 * Opening a database whose schema is behind migrates it forward in one
 * transaction; a reader of one that is current takes no lock and writes
 * nothing.
 */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <sqlite3.h>

#include "build-config.h"
#include "datadir.h"
#include "history.h"

#define BUSY_WAIT_MS 10000           /* another evsim writing: wait this long */
#define READ_WAIT_MS 250             /* a reader: through another's checkpoint or recovery */
#define WAL_RETRY_MS 5               /* between asks for the WAL journal */

struct history {
    sqlite3 *db;
    bool read_only;                  /* this evsim may not write it */
    char path[4096];
};

static const char schema_v1[] =
    "CREATE TABLE runs ("
    " id INTEGER PRIMARY KEY,"
    " at TEXT NOT NULL,"
    " deck TEXT NOT NULL,"
    " schedule TEXT NOT NULL,"
    " driver TEXT NOT NULL,"
    " time_s REAL, distance_km REAL, battery_kwh REAL, discharge_pct REAL, rms_kmh REAL);";

static const char migrate_v2[] =
    "ALTER TABLE runs ADD COLUMN kind TEXT NOT NULL DEFAULT 'run';"
    "ALTER TABLE runs ADD COLUMN deck_hash TEXT NOT NULL DEFAULT '';"
    "ALTER TABLE runs ADD COLUMN states INTEGER NOT NULL DEFAULT 0;"
    "ALTER TABLE runs ADD COLUMN range_km REAL;"
    "ALTER TABLE runs ADD COLUMN violations INTEGER;"
    "ALTER TABLE runs ADD COLUMN violation_s REAL;"
    "ALTER TABLE runs ADD COLUMN er REAL;"
    "ALTER TABLE runs ADD COLUMN dr REAL;"
    "ALTER TABLE runs ADD COLUMN eer REAL;"
    "ALTER TABLE runs ADD COLUMN ascr REAL;"
    "ALTER TABLE runs ADD COLUMN iwr REAL;"
    "ALTER TABLE runs ADD COLUMN rmsse_kmh REAL;"
    "ALTER TABLE runs ADD COLUMN end_reason TEXT NOT NULL DEFAULT '';"
    "ALTER TABLE runs ADD COLUMN recording TEXT NOT NULL DEFAULT '';"
    "ALTER TABLE runs ADD COLUMN version TEXT NOT NULL DEFAULT '';"
    /* What version 1 kept gives version 2's range. */
    "UPDATE runs SET range_km = distance_km * 100.0 / discharge_pct WHERE discharge_pct > 0;"
    "CREATE INDEX runs_by_deck ON runs (deck_hash, schedule);";

static const char migrate_v3[] = "ALTER TABLE runs ADD COLUMN shares TEXT NOT NULL DEFAULT '';";

static int sql_fail(struct history *h, const char *what, char *err, size_t errlen)
{
    /* What access() did not see (a file opened read-only by another's
     * hand, say) is still said as the user would put it. */
    if (h->db != NULL && sqlite3_errcode(h->db) == SQLITE_READONLY)
        snprintf(err, errlen, "%s is read-only: %s: %s", h->path, what, sqlite3_errmsg(h->db));
    else
        snprintf(err, errlen, "%s: %s: %s", h->path, what, sqlite3_errmsg(h->db));
    return -1;
}

static int exec(struct history *h, const char *sql, const char *what, char *err, size_t errlen)
{
    if (sqlite3_exec(h->db, sql, NULL, NULL, NULL) != SQLITE_OK)
        return sql_fail(h, what, err, errlen);
    return 0;
}

/* The directory the history is in. */
static void dir_of(const char *path, char *out, size_t n)
{
    const char *slash = strrchr(path, '/');

    if (slash == NULL)
        snprintf(out, n, ".");
    else if (slash == path)
        snprintf(out, n, "/");
    else
        snprintf(out, n, "%.*s", (int)(slash - path), path);
}

/* Why the history cannot be written (access's errno e, for the file or its
 * directory), as the user would put it. */
static int not_writable(struct history *h, int e, const char *dir, char *err, size_t errlen)
{
    h->read_only = e == EROFS || e == EACCES || e == EPERM;
    if (!h->read_only)
        snprintf(err, errlen, "%s cannot be written: %s: %s", h->path, dir != NULL ? dir : h->path,
                 strerror(e));
    else if (e == EROFS)
        snprintf(err, errlen, "%s is read-only (on a read-only file system)", h->path);
    else if (dir == NULL)
        snprintf(err, errlen, "%s is read-only (you may not write it)", h->path);
    else
        snprintf(err, errlen,
                 "%s is read-only (you may not write its directory %s, where SQLite keeps its "
                 "write-ahead log)",
                 h->path, dir);
    return -1;
}

/* The file, if it is there yet, and its directory, where SQLite makes the
 * write-ahead log beside it, must both be writable.  SQLite itself opens a
 * write-protected file read-only without a word and fails later with
 * "unable to open database file" or "attempt to write a readonly
 * database"; access() says so at once, and knows a read-only file system
 * for root too. */
static int check_writable(struct history *h, char *err, size_t errlen)
{
    char dir[4096];

    if (access(h->path, W_OK) != 0 && errno != ENOENT)
        return not_writable(h, errno, NULL, err, errlen);
    dir_of(h->path, dir, sizeof dir);
    if (access(dir, W_OK) != 0)
        return not_writable(h, errno, dir, err, errlen);
    return 0;
}

/* The journal in WAL mode.  WAL is kept in the file, so once one open has
 * converted it there is nothing to do; but the conversion needs the file to
 * itself and SQLite does not wait for that through the busy handler, so two
 * evsims opening a new history at once would see "database is locked".  It
 * is asked again, a few milliseconds apart, within the busy wait. */
static int set_wal(struct history *h, char *err, size_t errlen)
{
    for (int waited = 0;; waited += WAL_RETRY_MS) {
        sqlite3_stmt *st;
        int rc = sqlite3_prepare_v2(h->db, "PRAGMA journal_mode = WAL;", -1, &st, NULL);
        bool wal = false;

        if (rc == SQLITE_OK) {
            const unsigned char *mode;

            rc = sqlite3_step(st);
            mode = rc == SQLITE_ROW ? sqlite3_column_text(st, 0) : NULL;
            wal = mode != NULL && strcmp((const char *)mode, "wal") == 0;
            sqlite3_finalize(st);
        }
        if (wal)
            return 0;
        if ((rc != SQLITE_BUSY && rc != SQLITE_LOCKED && rc != SQLITE_ROW)
            || waited >= BUSY_WAIT_MS)
            return sql_fail(h, "cannot keep its journal in WAL mode", err, errlen);
        sqlite3_sleep(WAL_RETRY_MS);
    }
}

int history_schema(struct history *h)
{
    sqlite3_stmt *st;
    int v = -1;

    if (sqlite3_prepare_v2(h->db, "PRAGMA user_version;", -1, &st, NULL) != SQLITE_OK)
        return -1;
    if (sqlite3_step(st) == SQLITE_ROW)
        v = sqlite3_column_int(st, 0);
    sqlite3_finalize(st);
    return v;
}

/* The schema's version, 0 to HISTORY_SCHEMA; -1 with err if it cannot be
 * read or is newer than this evsim knows. */
static int schema_of(struct history *h, char *err, size_t errlen)
{
    int v = history_schema(h);

    if (v < 0)
        return sql_fail(h, "cannot read the schema's version", err, errlen);
    if (v > HISTORY_SCHEMA) {
        snprintf(err, errlen, "%s: schema %d is newer than this evsim knows (%d)", h->path, v,
                 HISTORY_SCHEMA);
        return -1;
    }
    return v;
}

/* Bring the schema to HISTORY_SCHEMA, all or nothing. */
static int migrate(struct history *h, char *err, size_t errlen)
{
    int v;
    char sql[64];

    if (exec(h, "BEGIN IMMEDIATE;", "cannot begin", err, errlen) != 0)
        return -1;
    /* Another evsim may have migrated it since it was looked at. */
    v = schema_of(h, err, errlen);
    if (v < 0)
        goto rollback;
    if (v < 1 && exec(h, schema_v1, "cannot create the history", err, errlen) != 0)
        goto rollback;
    if (v < 2 && exec(h, migrate_v2, "cannot migrate the history to schema 2", err, errlen) != 0)
        goto rollback;
    if (v < 3 && exec(h, migrate_v3, "cannot migrate the history to schema 3", err, errlen) != 0)
        goto rollback;
    snprintf(sql, sizeof sql, "PRAGMA user_version = %d;", HISTORY_SCHEMA);
    if (exec(h, sql, "cannot set the schema's version", err, errlen) != 0)
        goto rollback;
    return exec(h, "COMMIT;", "cannot commit the schema", err, errlen);
rollback:
    sqlite3_exec(h->db, "ROLLBACK;", NULL, NULL, NULL);
    return -1;
}

static int connect(struct history *h, const char *name, int flags, int wait_ms, char *err,
                   size_t errlen)
{
    sqlite3_close(h->db);
    h->db = NULL;
    if (sqlite3_open_v2(name, &h->db, flags, NULL) != SQLITE_OK)
        return sql_fail(h, "cannot open", err, errlen);
    sqlite3_busy_timeout(h->db, wait_ms);
    return 0;
}

/* A writer's connection: the history made if it is new, its journal in WAL
 * mode (readers and a writer at once, and a crash mid-write loses nothing
 * kept), its schema migrated if it is behind - and only then is the write
 * lock taken. */
static int open_writer(struct history *h, char *err, size_t errlen)
{
    int v;

    if (check_writable(h, err, errlen) != 0
        || connect(h, h->path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, BUSY_WAIT_MS, err,
                   errlen) != 0
        || set_wal(h, err, errlen) != 0)
        return -1;
    v = schema_of(h, err, errlen);
    if (v < 0)
        return -1;
    return v < HISTORY_SCHEMA ? migrate(h, err, errlen) : 0;
}

/* Does the write-ahead log beside the history hold anything? */
static bool has_log(const struct history *h)
{
    char wal[4200];
    struct stat st;

    snprintf(wal, sizeof wal, "%s-wal", h->path);
    return stat(wal, &st) == 0 && st.st_size > 0;
}

/* The history as a file URI with immutable=1: every byte but the
 * unreserved ones and '/' as %XX, so that no '?' or '#' in the path is
 * read as the URI's. */
static void immutable_uri(const char *path, char *out, size_t n)
{
    size_t used = (size_t)snprintf(out, n, "file:");

    for (const unsigned char *p = (const unsigned char *)path; *p != '\0' && used + 4 < n; p++) {
        if (isalnum(*p) || strchr("/-._~", *p) != NULL)
            out[used++] = (char)*p;
        else
            used += (size_t)snprintf(out + used, n - used, "%%%02X", *p);
    }
    snprintf(out + used, n - used, "?immutable=1");
}

/* A reader of a WAL database needs its -shm index, which SQLite cannot make
 * in a directory the user may not write: "unable to open database file".
 * With no write-ahead log beside it either, everything kept is in the file
 * itself and no evsim is writing it (it could not make its log), so the
 * file is read as it stands. */
static int open_unchanging(struct history *h, char *err, size_t errlen)
{
    char uri[3 * sizeof h->path + 32];

    immutable_uri(h->path, uri, sizeof uri);
    return connect(h, uri, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, READ_WAIT_MS, err, errlen);
}

/* A history that is not there yet, for a reader: made, as a writer would;
 * where it cannot be made, one with nothing kept, in memory. */
static int open_first(struct history *h, char *err, size_t errlen)
{
    if (open_writer(h, err, errlen) == 0)
        return 0;
    if (!h->read_only)
        return -1;
    if (connect(h, ":memory:", SQLITE_OPEN_READWRITE, READ_WAIT_MS, err, errlen) != 0)
        return -1;
    return migrate(h, err, errlen);
}

/* A reader's connection: read-only, so that it takes no lock and never
 * waits for a writer (WAL lets readers and a writer go at once), and
 * changes nothing - unless the schema is behind, when it is migrated once,
 * as a writer would. */
static int open_reader(struct history *h, char *err, size_t errlen)
{
    char why[600];
    int v;

    if (access(h->path, F_OK) != 0 && errno == ENOENT)
        return open_first(h, err, errlen);
    if (connect(h, h->path, SQLITE_OPEN_READONLY, READ_WAIT_MS, err, errlen) != 0)
        return -1;
    if (history_schema(h) < 0 && sqlite3_errcode(h->db) == SQLITE_CANTOPEN && !has_log(h)
        && open_unchanging(h, err, errlen) != 0)
        return -1;
    v = schema_of(h, err, errlen);
    if (v < 0 || v == HISTORY_SCHEMA)
        return v < 0 ? -1 : 0;
    if (open_writer(h, why, sizeof why) == 0)
        return 0;
    if (h->read_only)
        snprintf(err, errlen, "%s; its schema %d must be brought up to %d before this evsim can "
                              "read it, by an evsim that can write it",
                 why, v, HISTORY_SCHEMA);
    else
        snprintf(err, errlen, "%s", why);
    return -1;
}

struct history *history_open(const char *path, enum history_mode mode, char *err,
                             size_t errlen)
{
    struct history *h = calloc(1, sizeof *h);
    const char *why;

    if (h == NULL) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    if (path != NULL)
        snprintf(h->path, sizeof h->path, "%s", path);
    else if (datadir_path("history.sqlite", h->path, sizeof h->path, &why) != 0) {
        snprintf(err, errlen, "no place for the history: %s", why);
        free(h);
        return NULL;
    }
    if ((mode == HISTORY_READ ? open_reader(h, err, errlen) : open_writer(h, err, errlen)) != 0) {
        history_close(h);
        return NULL;
    }
    return h;
}

void history_close(struct history *h)
{
    if (h == NULL)
        return;
    sqlite3_close(h->db);
    free(h);
}

void history_deck_hash(const char *text, size_t len, char out[17])
{
    unsigned long long v = 14695981039346656037ULL;

    for (size_t i = 0; i < len; i++) {
        v ^= (unsigned char)text[i];
        v *= 1099511628211ULL;
    }
    snprintf(out, 17, "%016llx", v);
}

static const char *end_name(enum sim_end e)
{
    switch (e) {
    case SIM_END_BATTERY:
        return "battery";
    case SIM_END_NO_DRAIN:
        return "no drain";
    case SIM_END_PASS_LIMIT:
        return "pass limit";
    case SIM_END_SCHEDULE:
        return "schedule";
    case SIM_RUNNING:
        break;
    }
    return "stopped";
}

void history_fill(struct history_run *run, const char *kind, const char *deck,
                  const char *deck_text, size_t deck_len, const char *schedule,
                  const char *driver, int states, const struct sim_totals *t,
                  const struct sim_quality *q)
{
    time_t now = time(NULL);
    struct tm tm;

    memset(run, 0, sizeof *run);
    localtime_r(&now, &tm);
    strftime(run->at, sizeof run->at, "%Y-%m-%d %H:%M:%S", &tm);
    snprintf(run->kind, sizeof run->kind, "%s", kind);
    snprintf(run->deck, sizeof run->deck, "%s", deck);
    history_deck_hash(deck_text, deck_len, run->deck_hash);
    snprintf(run->schedule, sizeof run->schedule, "%s", schedule);
    snprintf(run->driver, sizeof run->driver, "%s", driver);
    run->states = states;
    run->time_s = t->time_s;
    run->distance_km = t->distance_km;
    run->battery_kwh = t->battery_kwh;
    run->discharge_pct = t->discharge_pct;
    run->range_km = t->discharge_pct > 0.0 ? t->distance_km * 100.0 / t->discharge_pct : 0.0;
    run->rms_kmh = t->rms_deviation_kmh;
    run->violations = q->violations;
    run->violation_s = q->violation_s;
    run->er = q->er;
    run->dr = q->dr;
    run->eer = q->eer;
    run->ascr = q->ascr;
    run->iwr = q->iwr;
    run->rmsse_kmh = q->rmsse_kmh;
    snprintf(run->end, sizeof run->end, "%s", end_name(t->end));
    snprintf(run->version, sizeof run->version, "%s", PACKAGE_VERSION);
}

int history_add(struct history *h, const struct history_run *r, long long *id, char *err,
                size_t errlen)
{
    static const char sql[] =
        "INSERT INTO runs (at, kind, deck, deck_hash, schedule, driver, states, time_s,"
        " distance_km, battery_kwh, discharge_pct, range_km, rms_kmh, violations, violation_s,"
        " er, dr, eer, ascr, iwr, rmsse_kmh, end_reason, recording, version, shares)"
        " VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17,"
        " ?18, ?19, ?20, ?21, ?22, ?23, ?24, ?25);";
    const double nums[] = { r->time_s, r->distance_km, r->battery_kwh, r->discharge_pct,
                            r->range_km, r->rms_kmh };
    const double quality[] = { r->violation_s, r->er, r->dr, r->eer, r->ascr, r->iwr,
                               r->rmsse_kmh };
    sqlite3_stmt *st;
    int rc;

    if (sqlite3_prepare_v2(h->db, sql, -1, &st, NULL) != SQLITE_OK)
        return sql_fail(h, "cannot keep the run", err, errlen);
    sqlite3_bind_text(st, 1, r->at, -1, SQLITE_STATIC);
    sqlite3_bind_text(st, 2, r->kind, -1, SQLITE_STATIC);
    sqlite3_bind_text(st, 3, r->deck, -1, SQLITE_STATIC);
    sqlite3_bind_text(st, 4, r->deck_hash, -1, SQLITE_STATIC);
    sqlite3_bind_text(st, 5, r->schedule, -1, SQLITE_STATIC);
    sqlite3_bind_text(st, 6, r->driver, -1, SQLITE_STATIC);
    sqlite3_bind_int(st, 7, r->states);
    for (int i = 0; i < 6; i++)
        sqlite3_bind_double(st, 8 + i, nums[i]);
    sqlite3_bind_int(st, 14, r->violations);
    for (int i = 0; i < 7; i++)
        sqlite3_bind_double(st, 15 + i, quality[i]);
    sqlite3_bind_text(st, 22, r->end, -1, SQLITE_STATIC);
    sqlite3_bind_text(st, 23, r->recording, -1, SQLITE_STATIC);
    sqlite3_bind_text(st, 24, r->version, -1, SQLITE_STATIC);
    sqlite3_bind_text(st, 25, r->shares, -1, SQLITE_STATIC);
    rc = sqlite3_step(st);
    sqlite3_finalize(st);
    if (rc != SQLITE_DONE)
        return sql_fail(h, "cannot keep the run", err, errlen);
    if (id != NULL)
        *id = sqlite3_last_insert_rowid(h->db);
    return 0;
}

int history_set_recording(struct history *h, long long id, const char *path, char *err,
                          size_t errlen)
{
    sqlite3_stmt *st;
    int rc;

    if (sqlite3_prepare_v2(h->db, "UPDATE runs SET recording = ?1 WHERE id = ?2;", -1, &st, NULL)
        != SQLITE_OK)
        return sql_fail(h, "cannot note the recording", err, errlen);
    sqlite3_bind_text(st, 1, path, -1, SQLITE_STATIC);
    sqlite3_bind_int64(st, 2, id);
    rc = sqlite3_step(st);
    sqlite3_finalize(st);
    return rc == SQLITE_DONE ? 0 : sql_fail(h, "cannot note the recording", err, errlen);
}

static void column_text(sqlite3_stmt *st, int col, char *out, size_t n)
{
    const unsigned char *t = sqlite3_column_text(st, col);

    snprintf(out, n, "%s", t != NULL ? (const char *)t : "");
}

int history_list(struct history *h, const struct history_filter *f, history_fn fn, void *ctx,
                 char *err, size_t errlen)
{
    static const char sql[] =
        "SELECT id, at, kind, deck, deck_hash, schedule, driver, states, time_s, distance_km,"
        " battery_kwh, discharge_pct, range_km, rms_kmh, violations, violation_s, er, dr, eer,"
        " ascr, iwr, rmsse_kmh, end_reason, recording, version, shares FROM runs"
        " WHERE (?1 = '' OR deck_hash = ?1) AND (?2 = '' OR instr(deck, ?2) > 0)"
        " AND (?3 = '' OR schedule = ?3) AND (?4 = '' OR substr(driver, 1, length(?4)) = ?4)"
        " ORDER BY id DESC LIMIT ?5;";
    sqlite3_stmt *st;
    int rc;

    if (sqlite3_prepare_v2(h->db, sql, -1, &st, NULL) != SQLITE_OK)
        return sql_fail(h, "cannot read the history", err, errlen);
    sqlite3_bind_text(st, 1, f->deck_hash != NULL ? f->deck_hash : "", -1, SQLITE_STATIC);
    sqlite3_bind_text(st, 2, f->deck != NULL ? f->deck : "", -1, SQLITE_STATIC);
    sqlite3_bind_text(st, 3, f->schedule != NULL ? f->schedule : "", -1, SQLITE_STATIC);
    sqlite3_bind_text(st, 4, f->driver != NULL ? f->driver : "", -1, SQLITE_STATIC);
    sqlite3_bind_int(st, 5, f->limit > 0 ? f->limit : -1);
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
        struct history_run r;
        double *nums[] = { &r.time_s, &r.distance_km, &r.battery_kwh, &r.discharge_pct,
                           &r.range_km, &r.rms_kmh };
        double *quality[] = { &r.violation_s, &r.er, &r.dr, &r.eer, &r.ascr, &r.iwr,
                              &r.rmsse_kmh };

        memset(&r, 0, sizeof r);
        r.id = sqlite3_column_int64(st, 0);
        column_text(st, 1, r.at, sizeof r.at);
        column_text(st, 2, r.kind, sizeof r.kind);
        column_text(st, 3, r.deck, sizeof r.deck);
        column_text(st, 4, r.deck_hash, sizeof r.deck_hash);
        column_text(st, 5, r.schedule, sizeof r.schedule);
        column_text(st, 6, r.driver, sizeof r.driver);
        r.states = sqlite3_column_int(st, 7);
        for (int i = 0; i < 6; i++)
            *nums[i] = sqlite3_column_double(st, 8 + i);
        r.violations = sqlite3_column_int(st, 14);
        /* A figure that did not exist (no cycle energy, say) was kept as NULL. */
        for (int i = 0; i < 7; i++)
            *quality[i] = sqlite3_column_type(st, 15 + i) == SQLITE_NULL
                              ? (double)NAN : sqlite3_column_double(st, 15 + i);
        column_text(st, 22, r.end, sizeof r.end);
        column_text(st, 23, r.recording, sizeof r.recording);
        column_text(st, 24, r.version, sizeof r.version);
        column_text(st, 25, r.shares, sizeof r.shares);
        fn(ctx, &r);
    }
    sqlite3_finalize(st);
    if (rc != SQLITE_DONE)
        return sql_fail(h, "cannot read the history", err, errlen);
    return 0;
}
