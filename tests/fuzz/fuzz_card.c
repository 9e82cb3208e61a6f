/* fuzz_card.c - an original 1983 card deck (docs/design.md §13): read in both modes,
 * and if it reads, built and driven a little over the schedule it holds. */
#include <stdlib.h>

#include "fuzz.h"
#include "sim.h"

int fuzz_card(const uint8_t *data, size_t size)
{
    char *text = fuzz_text(data, size);

    if (text == NULL)
        return 0;
    for (int mode = 0; mode < 2; mode++) {
        struct sim_config cfg;
        struct sim_diags diags = { .file = "fuzz.card" };
        struct sim_schedule *schedule = NULL;

        sim_config_default(&cfg);
        if (sim_card_parse(text, size, mode ? SIM_COMPAT_1983 : SIM_COMPAT_DEFAULT, &cfg, &schedule,
                           &diags)
            == SIM_OK) {
            fuzz_drive(&cfg, schedule);
            sim_schedule_free(schedule);
        }
    }
    free(text);
    return 0;
}

FUZZ_TARGET(fuzz_card)
