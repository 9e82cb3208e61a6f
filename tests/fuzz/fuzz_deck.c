/* fuzz_deck.c - an INI deck (evsim-deck(5)): read, and if it reads, built
 * and driven a little over its schedule (a built-in one; a file it names is
 * not opened). */
#include <stdlib.h>

#include "fuzz.h"
#include "sim.h"

int fuzz_deck(const uint8_t *data, size_t size)
{
    char *text = fuzz_text(data, size);
    struct sim_config cfg;
    struct sim_diags diags = { .file = "fuzz.deck" };
    struct sim_schedule *schedule = NULL;

    if (text == NULL)
        return 0;
    sim_config_default(&cfg);
    if (sim_deck_parse(text, size, &cfg, &diags) == SIM_OK && cfg.schedule.cycle != SIM_CYCLE_FILE
        && sim_schedule_make(&cfg.schedule, cfg.program.compat, &schedule, &diags) == SIM_OK) {
        fuzz_drive(&cfg, schedule);
        sim_schedule_free(schedule);
    }
    free(text);
    return 0;
}

FUZZ_TARGET(fuzz_deck)
