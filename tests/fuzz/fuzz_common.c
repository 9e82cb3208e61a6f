/* fuzz_common.c - what the harnesses share (fuzz.h). */
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "fuzz.h"
#include "sim.h"

#define FUZZ_INCREMENTS 200          /* enough to build and move the car, fast enough to fuzz */

void fuzz_init(void)
{
    gsl_set_error_handler_off();
}

char *fuzz_text(const uint8_t *data, size_t size)
{
    char *text = malloc(size + 1);

    if (text == NULL)
        return NULL;
    memcpy(text, data, size);
    text[size] = '\0';
    return text;
}

void fuzz_drive(const struct sim_config *cfg, const struct sim_schedule *schedule)
{
    struct sim *s;
    struct sim_record r;

    if (sim_create(cfg, schedule, &s) != SIM_OK)
        return;
    sim_judge(s);
    for (int i = 0; i < FUZZ_INCREMENTS && !sim_finished(s); i++)
        if (sim_step(s, cfg->schedule.time_step_s, NULL, &r) != SIM_OK)
            break;
    sim_free(s);
}
