/*
 * history.c - the history of runs in SQLite (history.h).
 *
 * The schema's version is the database's user_version.  Version 1 kept who
 * drove what and how far; version 2 added the deck's hash, the power stage,
 * the range, the drive quality, the recording and the evsim that ran it;
 * version 3 each driver's share of a drive with hand-overs; version 4 the
 * pending file a run waited in (pending.h), so that it is kept once;
 * version 5 how long and how far a run was behind the band at full power
 * (NULL for the runs kept before, which did not say).
 * Opening a database whose schema is behind migrates it forward in one
 * transaction; a reader of one that is current takes no lock and writes
 * nothing.
 *
 * A writer waits a moment for another (BUSY_WAIT_MS), never seconds: a run
 * that finds the history held longer waits in a pending file instead, and
 * the next evsim to open the history to write folds it in.
 */
#include <errno.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <time.h>
#include <unistd.h>

#include <sqlite3.h>

#include "build-config.h"
#include "datadir.h"
#include "fail.h"
#include "history.h"
#include "pending.h"

#define BUSY_WAIT_MS 250             /* another evsim writing: wait this long, then pend */
#define READ_WAIT_MS 250             /* a reader: through another's checkpoint or recovery */
#define WAL_RETRY_MS 5               /* between asks for the WAL journal */

struct history {
    sqlite3 *db;
    bool read_only;                  /* this evsim may not write it */
    bool held;                       /* another held it past BUSY_WAIT_MS: runs go pending */
    char path[4096];
    struct pending_place pending;
    char note[1000];                 /* what folding the pending runs in left to say, or "" */
};

static void (*open_hook)(struct sqlite3 *db);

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

/* The name of the pending file a run was folded in from (NULL for one kept
 * at once), one row a name. */
static const char migrate_v4[] =
    "ALTER TABLE runs ADD COLUMN pending TEXT;"
    "CREATE UNIQUE INDEX runs_by_pending ON runs (pending);";

/* The time behind the band at full power, which the band's rule excuses,
 * and the most km/h below it then. */
static const char migrate_v5[] =
    "ALTER TABLE runs ADD COLUMN excused_s REAL;"
    "ALTER TABLE runs ADD COLUMN excused_kmh REAL;";

void history_set_open_hook(void (*hook)(struct sqlite3 *db))
{
    open_hook = hook;
}

/* Was that another evsim holding the history past the busy wait? */
static bool busy(int rc)
{
    return (rc & 0xff) == SQLITE_BUSY || (rc & 0xff) == SQLITE_LOCKED;
}

static int add_run(struct history *h, const struct history_run *r, long long *id, char *err,
                   size_t errlen);
static bool disk_full(const struct history *h);

static int sql_fail(struct history *h, const char *what, char *err, size_t errlen)
{
    /* What access() did not see (a file opened read-only by another's
     * hand, say) is still said as the user would put it. */
    if (h->db != NULL && sqlite3_errcode(h->db) == SQLITE_READONLY)
        snprintf(err, errlen, "%s is read-only: %s: %s", h->path, what, sqlite3_errmsg(h->db));
    /* A full disk fails the write-ahead log's index as "disk I/O error", and
     * a log that cannot grow as "database or disk is full" (which is the
     * disk only if the disk has no room left). */
    else if (h->db != NULL
             && (sqlite3_system_errno(h->db) == ENOSPC
                 || ((sqlite3_errcode(h->db) & 0xff) == SQLITE_FULL && disk_full(h))))
        snprintf(err, errlen, "%s: %s: the disk is full", h->path, what);
    else if (h->db != NULL && busy(sqlite3_errcode(h->db)))
        snprintf(err, errlen, "%s is busy (another evsim is writing it): %s: %s", h->path, what,
                 sqlite3_errmsg(h->db));
    else
        snprintf(err, errlen, "%s: %s: %s", h->path, what, sqlite3_errmsg(h->db));
    return -1;
}

static int exec(struct history *h, const char *sql, const char *what, char *err, size_t errlen)
{
    int rc = sqlite3_exec(h->db, sql, NULL, NULL, NULL);

    if (rc == SQLITE_OK)
        return 0;
    h->held = busy(rc);
    return sql_fail(h, what, err, errlen);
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

/* Has the file system the history is on no room left for a page? */
static bool disk_full(const struct history *h)
{
    char dir[4096];
    struct statvfs fs;

    dir_of(h->path, dir, sizeof dir);
    return statvfs(dir, &fs) == 0 && (unsigned long long)fs.f_bavail * fs.f_frsize < 65536;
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
            || waited >= BUSY_WAIT_MS) {
            h->held = busy(rc);
            return sql_fail(h, "cannot keep its journal in WAL mode", err, errlen);
        }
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
    if (v < 4 && exec(h, migrate_v4, "cannot migrate the history to schema 4", err, errlen) != 0)
        goto rollback;
    if (v < 5 && exec(h, migrate_v5, "cannot migrate the history to schema 5", err, errlen) != 0)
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
    if (open_hook != NULL)
        open_hook(h->db);
    return 0;
}

static void note(struct history *h, const char *what)
{
    size_t used = strlen(h->note);

    snprintf(h->note + used, sizeof h->note - used, "%s%s", used > 0 ? "; " : "", what);
}

/* A run into the table; pending, the name of the file it waited in, or
 * NULL.  SQLite's status: SQLITE_DONE if it is in. */
static int insert_run(struct history *h, const struct history_run *r, const char *pending)
{
    static const char sql[] =
        "INSERT INTO runs (at, kind, deck, deck_hash, schedule, driver, states, time_s,"
        " distance_km, battery_kwh, discharge_pct, range_km, rms_kmh, violations, violation_s,"
        " er, dr, eer, ascr, iwr, rmsse_kmh, excused_s, excused_kmh, end_reason, recording,"
        " version, shares, pending)"
        " VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17,"
        " ?18, ?19, ?20, ?21, ?22, ?23, ?24, ?25, ?26, ?27, ?28) ON CONFLICT (pending) DO NOTHING;";
    const double nums[] = { r->time_s, r->distance_km, r->battery_kwh, r->discharge_pct,
                            r->range_km, r->rms_kmh };
    const double quality[] = { r->violation_s, r->er, r->dr, r->eer, r->ascr, r->iwr,
                               r->rmsse_kmh, r->excused_s, r->excused_kmh };
    sqlite3_stmt *st;
    int rc = sqlite3_prepare_v2(h->db, sql, -1, &st, NULL);

    if (rc != SQLITE_OK)
        return rc;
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
    for (int i = 0; i < 9; i++)
        sqlite3_bind_double(st, 15 + i, quality[i]);
    sqlite3_bind_text(st, 24, r->end, -1, SQLITE_STATIC);
    sqlite3_bind_text(st, 25, r->recording, -1, SQLITE_STATIC);
    sqlite3_bind_text(st, 26, r->version, -1, SQLITE_STATIC);
    sqlite3_bind_text(st, 27, r->shares, -1, SQLITE_STATIC);
    if (pending != NULL)
        sqlite3_bind_text(st, 28, pending, -1, SQLITE_STATIC);
    rc = sqlite3_step(st);
    sqlite3_finalize(st);
    return rc;
}

/* The runs of names, each into the history in the transaction begun. */
static int fold_each(struct history *h, char **names, int n, char *err, size_t errlen)
{
    char why[600], path[4600];
    struct history_run run;

    for (int i = 0; i < n; i++) {
        pending_path(&h->pending, names[i], path, sizeof path);
        /* One file that is not a run (no evsim writes one) keeps no other
         * waiting; it stays for the user to look at. */
        if (pending_read(path, &run, why, sizeof why) != 0) {
            note(h, why);
            names[i][0] = '\0';     /* not to be removed */
            continue;
        }
        if (insert_run(h, &run, names[i]) != SQLITE_DONE)
            return sql_fail(h, "cannot fold in the pending runs", err, errlen);
    }
    return 0;
}

/* The runs that waited while another evsim held the history, folded in
 * oldest first, in one transaction.  Their files go once it is committed; a
 * file folded in already (by an evsim stopped before it removed it, or by
 * another folding at the same time) is kept once, by its name.  Held again:
 * they wait for the next evsim. */
static int fold_pending(struct history *h, char *err, size_t errlen)
{
    char **names, why[600], path[4600];
    int n = pending_list(&h->pending, &names, why, sizeof why);

    if (n < 0)
        note(h, why);
    if (n <= 0)
        return 0;
    if (exec(h, "BEGIN IMMEDIATE;", "cannot begin", err, errlen) != 0) {
        pending_free(names, n);
        return h->held ? 0 : -1;
    }
    if (fold_each(h, names, n, err, errlen) != 0
        || exec(h, "COMMIT;", "cannot commit the pending runs", err, errlen) != 0) {
        sqlite3_exec(h->db, "ROLLBACK;", NULL, NULL, NULL);
        pending_free(names, n);
        return -1;
    }
    for (int i = 0; i < n; i++) {
        pending_path(&h->pending, names[i], path, sizeof path);
        /* Another evsim folding them at the same time may have been first. */
        if (names[i][0] != '\0' && unlink(path) != 0 && errno != ENOENT) {
            char say[sizeof path + 100];

            snprintf(say, sizeof say, "cannot remove %s, kept: %s", path, strerror(errno));
            note(h, say);
        }
    }
    pending_free(names, n);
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
    /* Under WAL, NORMAL syncs at checkpoints, not at each commit: a run kept
     * just before a power cut may be lost, the history is never corrupted
     * (SQLite's documentation of synchronous), and a run is not kept waiting
     * on the disk.  A crash of evsim itself loses nothing. */
    if (exec(h, "PRAGMA synchronous = NORMAL;", "cannot set its synchronous mode", err, errlen)
        != 0)
        return -1;
    v = schema_of(h, err, errlen);
    if (v < 0 || (v < HISTORY_SCHEMA && migrate(h, err, errlen) != 0))
        return -1;
    return fold_pending(h, err, errlen);
}

/* Did the first read fail for want of the write-ahead log's index, which
 * SQLite could not make?  In a directory the user may not write it says
 * SQLITE_READONLY_DIRECTORY (CANTOPEN on a read-only file system). */
static bool no_index(const struct history *h)
{
    int rc = sqlite3_extended_errcode(h->db);

    return (rc & 0xff) == SQLITE_CANTOPEN || rc == SQLITE_READONLY_DIRECTORY
           || rc == SQLITE_READONLY_CANTINIT
           || (((rc & 0xff) == SQLITE_IOERR || (rc & 0xff) == SQLITE_FULL)
               && sqlite3_system_errno(h->db) == ENOSPC);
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
    static const char plain[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                "abcdefghijklmnopqrstuvwxyz0123456789/-._~";
    size_t used = (size_t)snprintf(out, n, "file:");

    for (const char *p = path; *p != '\0' && used + 4 < n; p++) {
        if (strchr(plain, *p) != NULL)
            out[used++] = *p;
        else
            used += (size_t)snprintf(out + used, n - used, "%%%02X", (unsigned char)*p);
    }
    snprintf(out + used, n - used, "?immutable=1");
}

/* A reader of a WAL database needs its -shm index, which SQLite cannot make
 * in a directory the user may not write ("attempt to write a readonly
 * database", or "unable to open database file" on a read-only file
 * system) or on a full disk ("disk I/O error").  With no write-ahead log beside it
 * either, everything kept is in the file itself and no evsim is writing it
 * (it could not make its log), so the file is read as it stands. */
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
    if (history_schema(h) < 0 && no_index(h) && !has_log(h) && open_unchanging(h, err, errlen) != 0)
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

/* A history at path, or evsim's own, not yet open. */
static struct history *history_new(const char *path, char *err, size_t errlen)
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
    pending_place_of(&h->pending, h->path);
    return h;
}

static struct history *open_history(const char *path, enum history_mode mode, char *err,
                             size_t errlen)
{
    struct history *h = history_new(path, err, errlen);

    if (h == NULL)
        return NULL;
    if ((mode == HISTORY_READ ? open_reader(h, err, errlen) : open_writer(h, err, errlen)) != 0) {
        history_close(h);
        return NULL;
    }
    return h;
}

static int keep_run(const char *path, const struct history_run *run, long long *id, char *err,
                 size_t errlen)
{
    struct history *h = history_new(path, err, errlen);
    int rc;

    if (id != NULL)
        *id = 0;
    if (h == NULL)
        return -1;
    /* Held while it was opened, it is still a place for the run to wait. */
    if (open_writer(h, err, errlen) != 0 && !h->held)
        rc = -1;
    else
        rc = add_run(h, run, id, err, errlen);
    if (rc == 0)
        snprintf(err, errlen, "%s", h->note);
    history_close(h);
    return rc;
}

const char *history_note(const struct history *h)
{
    return h->note;
}

static int count_pending(struct history *h, char *err, size_t errlen)
{
    char **names;
    int n = pending_list(&h->pending, &names, err, errlen);

    if (n > 0)
        pending_free(names, n);
    return n;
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
    run->excused_s = q->excused_s;
    run->excused_kmh = q->excused_kmh;
    snprintf(run->end, sizeof run->end, "%s", end_name(t->end));
    snprintf(run->version, sizeof run->version, "%s", PACKAGE_VERSION);
}

/* The run into a pending file, for the next evsim that can write the
 * history to keep. */
static int pend(struct history *h, const struct history_run *r, char *err, size_t errlen)
{
    char path[4600], why[600];

    if (pending_write(&h->pending, r, path, sizeof path, why, sizeof why) != 0) {
        snprintf(err, errlen, "%s is busy (another evsim is writing it), and the run cannot wait "
                              "for it: %s",
                 h->path, why);
        return -1;
    }
    snprintf(err, errlen, "%s is busy (another evsim is writing it): the run is pending in %s, "
                          "to be kept by the next evsim that writes the history",
             h->path, path);
    return HISTORY_PENDING;
}

static int add_run(struct history *h, const struct history_run *r, long long *id, char *err,
                size_t errlen)
{
    int rc;

    if (id != NULL)
        *id = 0;
    if (!h->held) {
        rc = insert_run(h, r, NULL);
        if (rc == SQLITE_DONE) {
            if (id != NULL)
                *id = sqlite3_last_insert_rowid(h->db);
            return 0;
        }
        if (!busy(rc))
            return sql_fail(h, "cannot keep the run", err, errlen);
        h->held = true;
    }
    return pend(h, r, err, errlen);
}

static int set_recording(struct history *h, long long id, const char *path, char *err,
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

static int list_runs(struct history *h, const struct history_filter *f, history_fn fn, void *ctx,
                 char *err, size_t errlen)
{
    static const char sql[] =
        "SELECT id, at, kind, deck, deck_hash, schedule, driver, states, time_s, distance_km,"
        " battery_kwh, discharge_pct, range_km, rms_kmh, violations, violation_s, er, dr, eer,"
        " ascr, iwr, rmsse_kmh, excused_s, excused_kmh, end_reason, recording, version, shares"
        " FROM runs"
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
                              &r.rmsse_kmh, &r.excused_s, &r.excused_kmh };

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
        for (int i = 0; i < 9; i++)
            *quality[i] = sqlite3_column_type(st, 15 + i) == SQLITE_NULL
                              ? (double)NAN : sqlite3_column_double(st, 15 + i);
        column_text(st, 24, r.end, sizeof r.end);
        column_text(st, 25, r.recording, sizeof r.recording);
        column_text(st, 26, r.version, sizeof r.version);
        column_text(st, 27, r.shares, sizeof r.shares);
        fn(ctx, &r);
    }
    sqlite3_finalize(st);
    if (rc != SQLITE_DONE)
        return sql_fail(h, "cannot read the history", err, errlen);
    return 0;
}

/* ---- The history's functions: each tells what went wrong (or what keeping
 * a run left to say) in a fail record. ---- */

/* The functions above say what went wrong into a buffer: long enough for
 * a message about a path of PATH_MAX. */
#define HISTORY_ERR_MAX 16384

/* err into *why: a failure (status 1), or a note (status 0) if not empty. */
static void tell(struct fail *why, int status, const char *err)
{
    if (err[0] != '\0')
        fail_add(why, status, "", "%s", err);
}

struct history *history_open(const char *path, enum history_mode mode, struct fail *why)
{
    char err[HISTORY_ERR_MAX] = "";
    struct history *h = open_history(path, mode, err, sizeof err);

    if (h == NULL)
        tell(why, 1, err);
    return h;
}

int history_keep(const char *path, const struct history_run *run, long long *id,
                 struct fail *why)
{
    char err[HISTORY_ERR_MAX] = "";
    int rc = keep_run(path, run, id, err, sizeof err);

    tell(why, rc < 0 ? 1 : 0, err);
    return rc;
}

int history_add(struct history *h, const struct history_run *run, long long *id,
                struct fail *why)
{
    char err[HISTORY_ERR_MAX] = "";
    int rc = add_run(h, run, id, err, sizeof err);

    tell(why, rc < 0 ? 1 : 0, err);
    return rc;
}

int history_pending(struct history *h, struct fail *why)
{
    char err[HISTORY_ERR_MAX] = "";
    int n = count_pending(h, err, sizeof err);

    if (n < 0)
        tell(why, 1, err);
    return n;
}

int history_set_recording(struct history *h, long long id, const char *path, struct fail *why)
{
    char err[HISTORY_ERR_MAX] = "";
    int rc = set_recording(h, id, path, err, sizeof err);

    if (rc != 0)
        tell(why, 1, err);
    return rc;
}

int history_list(struct history *h, const struct history_filter *f, history_fn fn, void *ctx,
                 struct fail *why)
{
    char err[HISTORY_ERR_MAX] = "";
    int rc = list_runs(h, f, fn, ctx, err, sizeof err);

    if (rc != 0)
        tell(why, 1, err);
    return rc;
}
