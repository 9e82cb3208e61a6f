/* dash_options.c - the dashboard's command-line options (dash_options.h). */
#include "cli.h"
#include "dash_options.h"
#include "dashboard.h"
#include "fail.h"
#include "rate.h"

enum dash_option { OPT_NO_COLOR, OPT_ASCII, OPT_PAUSED, OPT_STATS, OPT_RATE };

const struct option_def dash_option_defs[] = {
    { "no-color", NULL, "no colour (so does NO_COLOR in the environment)", OPT_NO_COLOR, NULL },
    { "ascii", NULL, "plain ASCII, even where Unicode would do", OPT_ASCII, NULL },
    { "paused", NULL, "start paused: . steps an increment, > a second", OPT_PAUSED, NULL },
    { "stats", NULL, "on the way out, the frame rate and CPU used", OPT_STATS, NULL },
    { "rate", "R", "the starting rate: 1/4, 1/2, 1, 2, 4, 8, 16, 32, 64 or max", OPT_RATE,
      NULL },
    { NULL, NULL, NULL, 0, NULL },
};

int dash_take_option(void *ctx, int id, const char *value, struct fail *why)
{
    struct dash_options *o = ctx;

    switch ((enum dash_option)id) {
    case OPT_NO_COLOR:
        o->no_color = true;
        break;
    case OPT_ASCII:
        o->ascii = true;
        break;
    case OPT_PAUSED:
        o->paused = true;
        break;
    case OPT_STATS:
        o->stats = true;
        break;
    case OPT_RATE:
        if (!rate_parse(value, &o->rate))
            return fail_add(why, EXIT_BAD_INPUT, "",
                            "--rate takes 1/4, 1/2, 1, 2, 4, 8, 16, 32, 64 or max, not '%s'",
                            value);
        break;
    }
    return 0;
}
