/*
 * fuzz.h - the fuzz harnesses of evsim's readers: a deck, a card deck, a
 * schedule file, a recording or journal (played back too).  Each takes any
 * bytes and must return without a crash, a sanitizer's report, a hang or
 * memory past the limits, whatever the bytes are.  With --enable-fuzzing
 * each is a libFuzzer target (tests/fuzz/fuzz_*); tests/fuzz_regress runs
 * them over the inputs that once failed (tests/fuzz/regress/) and the seeds
 * in every build.
 */
#ifndef EVSIM_FUZZ_H
#define EVSIM_FUZZ_H

#include <stddef.h>
#include <stdint.h>

int fuzz_deck(const uint8_t *data, size_t size);
int fuzz_card(const uint8_t *data, size_t size);
int fuzz_schedule(const uint8_t *data, size_t size);
int fuzz_recording(const uint8_t *data, size_t size);

/* What every harness does first: GSL's errors returned, not aborted on (as
 * main has it), and the core's assertions aborting (a finding). */
void fuzz_init(void);

/* data as a NUL-terminated string of its own (the readers are given a
 * length, but a file read is terminated), or NULL. */
char *fuzz_text(const uint8_t *data, size_t size);

/* A few increments of a vehicle over a schedule: what a reader accepted
 * must also build and run. */
struct sim_config;
struct sim_schedule;
void fuzz_drive(const struct sim_config *cfg, const struct sim_schedule *schedule);

/* The libFuzzer entry points of a harness, one line in its file; without
 * libFuzzer nothing (tests/fuzz_regress calls the harness itself). */
#ifdef EVSIM_LIBFUZZER
#define FUZZ_TARGET(harness)                                                                   \
    int LLVMFuzzerInitialize(int *argc, char ***argv);                                         \
    int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);                              \
    int LLVMFuzzerInitialize(int *argc, char ***argv)                                          \
    {                                                                                          \
        (void)argc;                                                                            \
        (void)argv;                                                                            \
        fuzz_init();                                                                           \
        return 0;                                                                              \
    }                                                                                          \
    int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)                               \
    {                                                                                          \
        return harness(data, size);                                                            \
    }
#else
#define FUZZ_TARGET(harness)
#endif

#endif
