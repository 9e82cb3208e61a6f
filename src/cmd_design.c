/* cmd_design.c - `evsim design [DECK]`: the design option on any deck (SPEC §8). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "app.h"

static int usage_error(const char *what)
{
    cli_error("design: %s\nusage: evsim design [DECK] [--max-discharge PCT] "
              "[--max-deviation KMH] [--card] [--compat 1983|default] [--schedule NAME|FILE] "
              "[--repeat N|until-empty] [--step SECONDS] [--json] [--summary]",
              what);
    return EXIT_BAD_INPUT;
}

static bool limit_value(const char *s, double *out)
{
    return cli_number(s, out) && *out > 0.0;
}

static int cmd_design_exec(int argc, char **argv)
{
    struct run_options opts;
    struct run_setup setup;
    struct sim_program *p;
    double dsmax = 0.0, dvmax = 0.0;
    bool json = false, table = true;
    char what[160];
    int rc;

    memset(&opts, 0, sizeof opts);
    for (int i = 1; i < argc; i++) {
        rc = setup_parse_option(argc, argv, &i, &opts);
        if (rc == EXIT_BAD_INPUT)
            return rc;
        if (rc == 1)
            continue;
        if (strcmp(argv[i], "--max-discharge") == 0 || strcmp(argv[i], "--max-deviation") == 0) {
            bool discharge = strcmp(argv[i], "--max-discharge") == 0;
            double v;

            if (i + 1 >= argc || !limit_value(argv[i + 1], &v)
                || (discharge && v > 100.0) || (!discharge && v > 200.0))
                return usage_error(discharge ? "--max-discharge takes a percentage above 0 and "
                                               "at most 100"
                                             : "--max-deviation takes km/h above 0 and at most "
                                               "200");
            *(discharge ? &dsmax : &dvmax) = v;
            i++;
        } else if (strcmp(argv[i], "--json") == 0) {
            json = true;
        } else if (strcmp(argv[i], "--summary") == 0) {
            table = false;
        } else if (setup_take_deck(argv[i], &opts, what, sizeof what) != 0) {
            return usage_error(what);
        }
    }
    rc = setup_load(&opts, &setup);
    if (rc != 0)
        return rc;
    p = &setup.deck.cfg.program;
    if (dsmax > 0.0)
        p->max_discharge_pct = dsmax;
    if (dvmax > 0.0)
        p->max_deviation_kmh = dvmax;
    if (!(p->max_discharge_pct > 0.0) || !(p->max_deviation_kmh > 0.0)) {
        cli_error("%s: the design option needs its limits: [program] max_discharge_pct and "
                  "max_speed_deviation_kmh in the deck, or --max-discharge and --max-deviation",
                  setup.deck.name);
        setup_free(&setup);
        return EXIT_BAD_INPUT;
    }
    p->option = SIM_PROGRAM_DESIGN;
    if (!json)
        report_constants(stdout, &setup.deck.cfg, setup.schedule, setup.dt);
    rc = batch_design(&setup, json ? NULL : stdout, NULL, table, json);
    setup_free(&setup);
    return rc;
}

const struct cmd_entry cmd_design_entry = {
    "design", "[DECK] [OPTIONS]", "grow battery and motor until the limits hold (design option)",
    cmd_design_exec,
};
