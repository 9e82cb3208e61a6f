/* cmd_label.c - `evsim label [DECK]`: the window sticker the EPA's way (docs/design.md §17.8). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cmd.h"
#include "fail.h"
#include "json.h"
#include "options.h"
#include "parse.h"
#include "say.h"
#include "setup.h"
#include "sim.h"

#define USAGE "[DECK] [OPTIONS]"

/* label's own option: what it prints. */
struct label_own {
    bool json;
};

enum { OPT_JSON };

static const struct option_def label_options[] = {
    { "json", NULL, "the label as one JSON object", OPT_JSON, NULL },
    { NULL, NULL, NULL, 0, NULL },
};

static int take_own(void *ctx, int id, const char *value, struct fail *why)
{
    struct label_own *own = ctx;

    (void)id;
    (void)value;
    (void)why;
    own->json = true;
    return 0;
}

static void print_json(const struct sim_label *l)
{
    struct json j;

    json_start(&j, stdout);
    json_object(&j, NULL);
    json_number(&j, "udds_unadjusted_mpge", l->udds_unadjusted_mpge);
    json_number(&j, "hwfet_unadjusted_mpge", l->hwfet_unadjusted_mpge);
    json_number(&j, "city_kwh_per_100mi", l->city_kwh_per_100mi);
    json_number(&j, "highway_kwh_per_100mi", l->highway_kwh_per_100mi);
    json_number(&j, "combined_mpge", l->combined_mpge);
    json_number(&j, "range_mi", l->range_mi);
    json_number(&j, "accel_0_60_mph_s", l->accel_0_60_mph_s);
    json_end_object(&j);
    fputc('\n', stdout);
}

static void print_lines(const char *name, const struct sim_label *l)
{
    printf("%s: the EPA's label\n", name);
    printf("  UDDS unadjusted       %.1f MPGe (%.1f kWh/100 mi from the wall)\n",
           l->udds_unadjusted_mpge, SIM_LABEL_KWH_PER_GALLON * 100.0 / l->udds_unadjusted_mpge);
    printf("  HWFET unadjusted      %.1f MPGe (%.1f kWh/100 mi from the wall)\n",
           l->hwfet_unadjusted_mpge,
           SIM_LABEL_KWH_PER_GALLON * 100.0 / l->hwfet_unadjusted_mpge);
    printf("  city                  %.1f kWh/100 mi (%.0f MPGe)\n", l->city_kwh_per_100mi,
           SIM_LABEL_KWH_PER_GALLON * 100.0 / l->city_kwh_per_100mi);
    printf("  highway               %.1f kWh/100 mi (%.0f MPGe)\n", l->highway_kwh_per_100mi,
           SIM_LABEL_KWH_PER_GALLON * 100.0 / l->highway_kwh_per_100mi);
    printf("  combined              %.0f MPGe\n", l->combined_mpge);
    printf("  range                 %.0f mi\n", l->range_mi);
    if (isfinite(l->accel_0_60_mph_s))
        printf("  0-60 mph              %.1f s\n", l->accel_0_60_mph_s);
    else
        printf("  0-60 mph              not reached\n");
}

static int cmd_label_exec(int argc, char **argv)
{
    struct run_options opts;
    struct run_setup setup;
    struct label_own own = { false };
    struct sim_label label;
    struct fail why;
    const struct option_group groups[] = {
        { setup_deck_options, setup_take, &opts },
        { setup_run_options, setup_take, &opts },
        { label_options, take_own, &own },
    };
    enum sim_status st;
    int rc;

    memset(&opts, 0, sizeof opts);
    fail_clear(&why);
    rc = parse_run("label", USAGE, argc, argv, groups, sizeof groups / sizeof groups[0], &opts);
    if (rc != 0)
        return rc == OPTIONS_HELP ? 0 : rc;
    rc = setup_load(&opts, &setup, &why);
    if (rc != 0)
        return say_fail(&why);
    st = sim_label(&setup.deck.cfg, &label);
    if (st != SIM_OK) {
        say_error("%s: the label's runs failed (%s)", setup.deck.name,
                  st == SIM_ENOMEM ? "out of memory" : "a power balance could not be solved");
        setup_free(&setup);
        return st == SIM_ENOMEM ? EXIT_FAILURE : EXIT_BAD_INPUT;
    }
    if (own.json)
        print_json(&label);
    else
        print_lines(setup.deck.name, &label);
    setup_free(&setup);
    if (fflush(stdout) != 0) {
        say_error("cannot write the standard output");
        return 1;
    }
    return 0;
}

const struct cmd_entry cmd_label_entry = {
    "label", USAGE, "the window sticker the EPA's way: MPGe, range, 0-60 mph", cmd_label_exec,
};
