/* fuzz_recording.c - a recording or a journal (evsim-recording(5)): read,
 * and if it reads, set up as a replay is (no file or program it names is
 * opened) and played back for a few hundred increments. */
#include <stdio.h>
#include <stdlib.h>

#include "fail.h"
#include "fuzz.h"
#include "recorder.h"
#include "recording.h"
#include "session.h"
#include "setup.h"
#include "sim.h"

#define FUZZ_PLAYED 400              /* increments of the playback */

static void play(const struct recording *r)
{
    struct run_setup setup;
    struct session s;
    struct fail why;

    fail_clear(&why);
    if (recorder_setup(r, &setup, &why) != 0)
        return;
    if (session_start(&s, &setup.deck.cfg, setup.schedule, setup.dt) == SIM_OK) {
        recorder_play(&s, r, &setup);
        for (int i = 0; i < FUZZ_PLAYED && !s.ended; i++)
            session_step(&s);
    }
    session_stop(&s);
    setup_free(&setup);
}

int fuzz_recording(const uint8_t *data, size_t size)
{
    char *text = fuzz_text(data, size);
    struct recording r;
    struct fail why;
    long at_k;

    if (text == NULL)
        return 0;
    fail_clear(&why);
    if (recording_parse(text, size, "fuzz.evrec", &r, &why) == 0) {
        play(&r);
        recording_free(&r);
    }
    fail_clear(&why);
    if (recording_parse_journal(text, size, "fuzz.journal", &r, &at_k, &why) == 0) {
        play(&r);
        recording_free(&r);
    }
    free(text);
    return 0;
}

FUZZ_TARGET(fuzz_recording)
