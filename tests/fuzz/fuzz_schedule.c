/* fuzz_schedule.c - a schedule file (seconds and speeds): read with each
 * unit, and if it reads, its speeds asked for across it. */
#include <stdlib.h>

#include "fuzz.h"
#include "sim.h"

int fuzz_schedule(const uint8_t *data, size_t size)
{
    static const enum sim_speed_unit units[] = { SIM_UNIT_UNSTATED, SIM_UNIT_KMH, SIM_UNIT_MPH };
    char *text = fuzz_text(data, size);

    if (text == NULL)
        return 0;
    for (size_t u = 0; u < sizeof units / sizeof units[0]; u++) {
        struct sim_diags diags = { .file = "fuzz.csv" };
        struct sim_schedule *s = NULL;

        if (sim_schedule_parse(text, size, units[u], SIM_COMPAT_DEFAULT, &s, &diags) != SIM_OK)
            continue;
        for (int i = 0; i <= 16; i++)
            (void)sim_schedule_speed_kmh(s, sim_schedule_duration(s) * i / 16.0);
        sim_schedule_free(s);
    }
    free(text);
    return 0;
}

FUZZ_TARGET(fuzz_schedule)
