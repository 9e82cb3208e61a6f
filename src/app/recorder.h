/*
 * recorder.h - making and keeping recordings (recording.h) for the front
 * ends: a recording of a run's setup and options, a dashboard drive's events
 * and result, saving it so that a file is never half-written, reading one
 * back, and the setup that replays it.
 */
#ifndef EVSIM_RECORDER_H
#define EVSIM_RECORDER_H

#include "recording.h"
#include "session.h"
#include "setup.h"

struct fail;
struct scenario;

/* A recording of a run about to be made from setup, with the run options
 * argv[0..argc) as given.  0, or 1 (out of memory) with *why. */
int recorder_begin(struct recording *r, enum recording_kind kind, const struct run_setup *setup,
                   int argc, const char *const *argv, struct fail *why);

/* The drive's events and, if it has ended, its result.  0, or 1 (no
 * memory) with *why. */
int recorder_take_session(struct recording *r, const struct session *s, struct fail *why);

/* Play r back in s, a session of setup (recorder_setup's): a drive's
 * events, and where one saved before its end stops; a run's driver from
 * its start on the run's stage (the schedule itself if it had none), and a
 * controller of the user's own's commands.  As session_set_driver returns. */
enum sim_status recorder_play(struct session *s, const struct recording *r,
                              const struct run_setup *setup);

/* The one run (scenario.h) that plays r back on setup (recorder_setup's),
 * as recorder_play does: who drives, on what stage, and the commands. */
void recorder_scenario(const struct recording *r, const struct run_setup *setup,
                       struct scenario *sc);

/* A copy of a run's events (a controller of the user's own's commands).
 * 0, or 1 (no memory) with *why. */
int recorder_take_events(struct recording *r, const struct session_event *events, size_t n,
                         struct fail *why);

/* The script another recording holds (a drive recovered from its journal
 * carries on with it), if r has none.  0, or 1 (no memory) with *why. */
int recorder_take_script(struct recording *r, const struct recording *from, struct fail *why);

/* Save atomically: the old file or the whole new one.  0, or -1 with *why. */
int recorder_save(const struct recording *r, const char *path, const char **why);

/* Read and check the recording at path; 0, or EXIT_BAD_INPUT with the
 * problem, at its file and line, in *why. */
int recorder_load(const char *path, struct recording *r, struct fail *why);

/* The setup a recording ran with: its deck, options and schedule.  0, or an
 * exit status with every problem in *why. */
int recorder_setup(const struct recording *r, struct run_setup *out, struct fail *why);

#endif
