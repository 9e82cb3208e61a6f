/* cmd_design.c - `evsim design [DECK]`: the design option on any deck (docs/design.md §8). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "batch.h"
#include "cli.h"
#include "cmd.h"
#include "fail.h"
#include "options.h"
#include "parse.h"
#include "report.h"
#include "say.h"
#include "setup.h"
#include "sim.h"

#define USAGE "[DECK] [OPTIONS]"

static int usage_error(const char *what, struct fail *why)
{
    return options_usage_fail(why, "design", USAGE, what);
}

/* design's own options: its two limits, and what it prints. */
struct design_own {
    double dsmax, dvmax;
    bool json, table;
};

enum { OPT_MAX_DISCHARGE, OPT_MAX_DEVIATION, OPT_JSON, OPT_SUMMARY };

static const struct option_def design_options[] = {
    { "max-discharge", "PCT", "the discharge the battery may reach (DSMAX)", OPT_MAX_DISCHARGE,
      NULL },
    { "max-deviation", "KMH", "how far behind the schedule the car may fall (DVMAX)",
      OPT_MAX_DEVIATION, NULL },
    { "json", NULL, "the final vehicle's summary as one JSON object", OPT_JSON, NULL },
    { "summary", NULL, "the report without its table of increments", OPT_SUMMARY, NULL },
    { NULL, NULL, NULL, 0, NULL },
};

static int take_own(void *ctx, int id, const char *value, struct fail *why)
{
    struct design_own *own = ctx;
    bool discharge = id == OPT_MAX_DISCHARGE;
    double v;

    if (id == OPT_JSON || id == OPT_SUMMARY) {
        *(id == OPT_JSON ? &own->json : &own->table) = id == OPT_JSON;
        return 0;
    }
    if (!cli_number(value, &v) || !(v > 0.0) || (discharge && v > 100.0)
        || (!discharge && v > 200.0))
        return usage_error(discharge ? "--max-discharge takes a percentage above 0 and at most 100"
                                     : "--max-deviation takes km/h above 0 and at most 200",
                           why);
    *(discharge ? &own->dsmax : &own->dvmax) = v;
    return 0;
}

static int cmd_design_exec(int argc, char **argv)
{
    struct run_options opts;
    struct run_setup setup;
    struct sim_program *p;
    struct design_own own = { 0.0, 0.0, false, true };
    struct batch_output out = { NULL, true, NULL, NULL, NULL };
    struct fail why;
    const struct option_group groups[] = {
        { setup_deck_options, setup_take, &opts },
        { setup_driver_options, setup_take, &opts },
        { setup_run_options, setup_take, &opts },
        { design_options, take_own, &own },
    };
    int rc;

    memset(&opts, 0, sizeof opts);
    fail_clear(&why);
    rc = parse_run("design", USAGE, argc, argv, groups, sizeof groups / sizeof groups[0], &opts);
    if (rc != 0)
        return rc == OPTIONS_HELP ? 0 : rc;
    rc = setup_load(&opts, &setup, &why);
    if (rc != 0)
        return say_fail(&why);
    p = &setup.deck.cfg.program;
    if (own.dsmax > 0.0)
        p->max_discharge_pct = own.dsmax;
    if (own.dvmax > 0.0)
        p->max_deviation_kmh = own.dvmax;
    if (!(p->max_discharge_pct > 0.0) || !(p->max_deviation_kmh > 0.0)) {
        say_error("%s: the design option needs its limits: [program] max_discharge_pct and "
                  "max_speed_deviation_kmh in the deck, or --max-discharge and --max-deviation",
                  setup.deck.name);
        setup_free(&setup);
        return EXIT_BAD_INPUT;
    }
    p->option = SIM_PROGRAM_DESIGN;
    out.report = own.json ? NULL : stdout;
    out.table = own.table;
    out.json = own.json ? stdout : NULL;
    if (out.report != NULL)
        report_constants(out.report, &setup.deck.cfg, setup.schedule, setup.dt);
    rc = batch_design(&setup, &out, &why);
    if (rc != 0)
        say_fail(&why);
    setup_free(&setup);
    return rc;
}

const struct cmd_entry cmd_design_entry = {
    "design", USAGE, "grow battery and motor until the limits hold (design option)",
    cmd_design_exec,
};
