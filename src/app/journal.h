/*
 * journal.h - a drive in progress kept on disk as it goes, so that a crash,
 * a killed terminal or a power cut loses at most the last second of it: the
 * recording's head, then each command as it comes (flushed at once, synced
 * to disk at most once a second).  One journal per process, in evsim's data
 * directory; a journal whose process is gone is a drive to recover.
 */
#ifndef EVSIM_JOURNAL_H
#define EVSIM_JOURNAL_H

#include <stdbool.h>
#include <stdio.h>

#include "recording.h"
#include "session.h"

struct fail;

struct journal {
    FILE *f;
    char path[4096];
    size_t written;                  /* events of the session written */
    long at;                         /* increments last noted */
    double synced;                   /* wall time of the last sync */
};

/* Begin this process's journal of a drive with the head of rec.  0, or -1
 * with *why (the drive then goes on unjournaled). */
int journal_open(struct journal *j, const struct recording *rec, const char **why);

/* Write what the session did since the last note; now is the wall clock
 * (s), and sync says whether to note how far it got even if it is soon.
 * 0, or -1 with *why when the disk refuses it (the journal is then no use). */
int journal_note(struct journal *j, const struct session *s, double now, bool sync,
                 const char **why);

/* The session started again: its earlier events are void.  0, or -1 with *why. */
int journal_restart(struct journal *j, const char **why);

/* Close; remove it too when the drive needs no recovering (quit cleanly). */
void journal_close(struct journal *j, bool remove_it);

/* A journal left by a process that is gone: its path into out; false if none. */
bool journal_find_orphan(char *out, size_t n);

/* Read an orphaned journal: its drive as a recording, how far it got.  0,
 * or -1 with the problem, at its file and line, in *why. */
int journal_load(const char *path, struct recording *rec, long *at_k, struct fail *why);

#endif
