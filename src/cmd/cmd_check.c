/* cmd_check.c - `evsim check [DECK]`: validate a deck and summarise its vehicle. */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "cmd.h"
#include "deckfile.h"
#include "fail.h"
#include "options.h"
#include "parse.h"
#include "say.h"
#include "setup.h"
#include "sim.h"

/* The vehicle's lines: its build (Eq 17-21) or its coastdown. */
static void print_vehicle(const struct sim_config *c, const struct sim_summary *s)
{
    switch (c->vehicle.road_load) {
    case SIM_ROAD_REPORT:
        printf("  vehicle       test mass %.1f kg (gross %.1f kg), frontal area %.2f m^2, "
               "Cd %.2f\n",
               s->test_mass_kg, s->gross_mass_kg, s->frontal_area_m2,
               c->vehicle.drag_coefficient);
        printf("  masses        fixed %.0f kg, battery %.0f kg, motor %.1f kg",
               c->vehicle.fixed_mass_kg, c->battery.mass_kg, s->motor_mass_kg);
        if (c->hybrid.present)
            printf(" (engine %.1f kg)", s->engine_mass_kg);
        printf(", payload %.0f kg (half carried)\n", c->vehicle.payload_kg);
        return;
    case SIM_ROAD_COASTDOWN:
        printf("  vehicle       test mass %.1f kg (equivalent test weight), coastdown A %.3f lbf, "
               "B %.5f lbf/mph, C %.6f lbf/mph^2\n",
               s->test_mass_kg, c->vehicle.target_a_lbf, c->vehicle.target_b_lbf_per_mph,
               c->vehicle.target_c_lbf_per_mph2);
        return;
    }
}

static void print_summary(const struct run_setup *setup)
{
    const struct loaded_deck *d = &setup->deck;
    const struct sim_config *c = &d->cfg;
    struct sim_summary s;
    char line[400];

    if (sim_config_summary(c, &s) != SIM_OK) {
        say_error("%s: out of memory", d->name);
        return;
    }
    printf("%s: ok\n", d->name);
    print_vehicle(c, &s);
    c->motor.kind->summary(c, &s, line, sizeof line);
    printf("  motor         %s\n", line);
    c->ctl.kind->summary(c, s.pack_voltage_v, line, sizeof line);
    printf("  controller    %s\n", line);
    c->battery.kind->summary(c, &s, line, sizeof line);
    printf("  battery       %s\n", line);
    c->trans.kind->summary(c, line, sizeof line);
    printf("  transmission  %s\n", line);
    if (c->hybrid.present) {
        printf("  hybrid        engine ratio %.3f, coupling %.1f %%, engages at %.1f km/h",
               c->hybrid.speed_ratio, c->hybrid.coupling_pct, c->hybrid.engage_kmh);
        if (sim_transmission_gears(c) > 0)
            printf(", gears 1 to %d", c->hybrid.gear);
        printf("\n");
    } else {
        printf("  hybrid        none (all electric)\n");
    }
    if (c->schedule.cycle == SIM_CYCLE_CRUISE)
        printf("  schedule      cruise at %.1f km/h", c->schedule.cruise_kmh);
    else if (setup->from_card)
        printf("  schedule      the card deck's own, %zu points over %.0f s",
               sim_schedule_count(setup->schedule), sim_schedule_duration(setup->schedule));
    else if (c->schedule.cycle == SIM_CYCLE_FILE)
        printf("  schedule      file %s, %zu points over %.0f s", c->schedule.file,
               sim_schedule_count(setup->schedule), sim_schedule_duration(setup->schedule));
    else
        printf("  schedule      %s", sim_cycle_name(c->schedule.cycle));
    printf(", %g s increments, ", c->schedule.time_step_s);
    if (c->schedule.repeat == 0)
        printf("repeated until the battery is empty\n");
    else
        printf("%d pass%s\n", c->schedule.repeat, c->schedule.repeat == 1 ? "" : "es");
    printf("  program       %s, %s mode\n",
           c->program.option == SIM_PROGRAM_DESIGN ? "design" : "evaluate",
           sim_compat_name(c->program.compat));
}

#define USAGE "[DECK...]"

static const struct option_def check_options[] = {
    { NULL, NULL, NULL, 0, NULL },
};

static int take_none(void *ctx, int id, const char *value, struct fail *why)
{
    (void)ctx;
    (void)id;
    (void)value;
    (void)why;
    return 0;
}

/* One deck read as `evsim run` reads it (an INI deck, or an original card
 * deck by its content), its schedule with it; NULL for the built-in one. */
static int check_one(const char *path)
{
    struct run_options o;
    struct run_setup setup;
    struct fail why;

    memset(&o, 0, sizeof o);
    o.deck = path;
    fail_clear(&why);
    if (setup_load(&o, &setup, &why) != 0)
        return say_fail(&why);
    print_summary(&setup);
    setup_free(&setup);
    return 0;
}

static int cmd_check_exec(int argc, char **argv)
{
    const struct option_group groups[] = { { check_options, take_none, NULL } };
    int rc, status = 0, first;

    rc = parse_options("check", USAGE, argc, argv, groups, 1, &first);
    if (rc != 0)
        return rc == OPTIONS_HELP ? 0 : rc;
    if (first == argc)
        return check_one(NULL);
    for (int i = first; i < argc; i++) {
        rc = check_one(argv[i]);
        if (rc != 0)
            status = rc;
    }
    return status;
}

const struct cmd_entry cmd_check_entry = {
    "check", USAGE, "validate decks and summarise each vehicle", cmd_check_exec,
};
