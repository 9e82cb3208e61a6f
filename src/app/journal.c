/*
 * journal.c - a drive kept on disk as it goes (journal.h).
 */
#include <dirent.h>
#include <errno.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "datadir.h"
#include "deckfile.h"
#include "fail.h"
#include "journal.h"

#define JOURNAL_SYNC_S 1.0           /* to disk at most this often */
#define JOURNAL_PREFIX "drive-"
#define JOURNAL_SUFFIX ".journal"

static int fail_note(const char **why)
{
    *why = strerror(errno != 0 ? errno : EIO);
    return -1;
}

int journal_open(struct journal *j, const struct recording *rec, const char **why)
{
    char name[64];

    memset(j, 0, sizeof *j);
    snprintf(name, sizeof name, "journal/" JOURNAL_PREFIX "%ld" JOURNAL_SUFFIX, (long)getpid());
    if (datadir_path(name, j->path, sizeof j->path, why) != 0)
        return -1;
    j->f = fopen(j->path, "we");   /* not a controller's program's to inherit */
    if (j->f == NULL) {
        *why = strerror(errno);
        return -1;
    }
    if (recording_write_head(j->f, rec, "evsim-journal", RECORDING_FORMAT) != 0
        || fputs("journal\n", j->f) < 0 || fflush(j->f) != 0 || fdatasync(fileno(j->f)) != 0) {
        *why = strerror(errno);
        fclose(j->f);
        unlink(j->path);
        j->f = NULL;
        return -1;
    }
    return 0;
}

int journal_note(struct journal *j, const struct session *s, double now, bool sync,
                 const char **why)
{
    bool wrote = false;
    int bad = 0;

    if (j->f == NULL)
        return 0;
    for (; j->written < s->n_events; j->written++) {
        bad |= recording_write_event(j->f, &s->events[j->written], s->dt, RECORDING_FORMAT);
        wrote = true;
    }
    if (s->k != j->at && (sync || wrote || now - j->synced >= JOURNAL_SYNC_S)) {
        bad |= fprintf(j->f, "at %ld\n", s->k) < 0;
        j->at = s->k;
        wrote = true;
    }
    if (!wrote)
        return bad ? fail_note(why) : 0;
    /* Flushed, a killed process loses nothing; synced, a power cut at most a second. */
    bad |= fflush(j->f) != 0;
    if (now - j->synced >= JOURNAL_SYNC_S || sync) {
        bad |= fdatasync(fileno(j->f)) != 0;
        j->synced = now;
    }
    return bad ? fail_note(why) : 0;
}

int journal_restart(struct journal *j, const char **why)
{
    if (j->f == NULL)
        return 0;
    j->written = 0;
    j->at = 0;
    if (fputs("restart\n", j->f) < 0 || fflush(j->f) != 0)
        return fail_note(why);
    return 0;
}

void journal_close(struct journal *j, bool remove_it)
{
    if (j->f == NULL)
        return;
    fclose(j->f);
    j->f = NULL;
    if (remove_it)
        unlink(j->path);
}

/* Is the process whose pid a journal's name carries gone? */
static bool orphaned(const char *name)
{
    size_t lp = strlen(JOURNAL_PREFIX), ls = strlen(JOURNAL_SUFFIX), n = strlen(name);
    char *end;
    long pid;

    if (n <= lp + ls || strncmp(name, JOURNAL_PREFIX, lp) != 0
        || strcmp(name + n - ls, JOURNAL_SUFFIX) != 0)
        return false;
    pid = strtol(name + lp, &end, 10);
    if (end != name + n - ls || pid <= 0)
        return false;
    return pid != (long)getpid() && kill((pid_t)pid, 0) != 0 && errno == ESRCH;
}

bool journal_find_orphan(char *out, size_t n)
{
    char dir[4096];
    const char *why;
    DIR *d;
    struct dirent *e;
    bool found = false;

    if (datadir_path("journal/x", dir, sizeof dir, &why) != 0)
        return false;
    dir[strlen(dir) - 2] = '\0';
    d = opendir(dir);
    if (d == NULL)
        return false;
    while (!found && (e = readdir(d)) != NULL) {
        if (orphaned(e->d_name)) {
            snprintf(out, n, "%s/%s", dir, e->d_name);
            found = true;
        }
    }
    closedir(d);
    return found;
}

int journal_load(const char *path, struct recording *rec, long *at_k, struct fail *why)
{
    const char *err;
    size_t len;
    char *text = deckfile_read(path, 64u << 20, &len, &err);

    if (text == NULL) {
        fail_add(why, EXIT_BAD_INPUT, path, "cannot read the journal: %s", err);
        return -1;
    }
    if (recording_parse_journal(text, len, path, rec, at_k, why) != 0) {
        free(text);
        return -1;
    }
    free(text);
    return 0;
}
