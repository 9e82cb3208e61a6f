/*
 * soak.c - a long day of driving (`make soak`; not a test): sessions as the
 * dashboard runs them, at the fastest rate, the FUDS driven until the pack
 * is empty and then again, the wheel handed over every few minutes (you at
 * the pedal, the operator, each microcomputer type, each LQR case, and back)
 * until SOAK_HOURS (24) of simulated driving are done.  It prints the
 * resident memory each simulated hour and the most each drive took: a
 * drive's memory grows with its trace's history and goes at its end, so
 * once the allocator has its arenas (the first few drives) each drive's
 * most is the same, or the program leaks.  Exit 1 if the last whole drive
 * took a twentieth more than the third, or a drive failed.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>

#include "fail.h"
#include "session.h"
#include "setup.h"
#include "sim.h"

#define HAND_OVER_S 180.0            /* simulated seconds between hand-overs */
#define SETTLED_DRIVE 3              /* the drive whose most the others are held to */

static long rss_kb(void)
{
    FILE *f = fopen("/proc/self/statm", "r");
    long pages = 0, resident = 0;

    if (f == NULL)
        return -1;
    if (fscanf(f, "%ld %ld", &pages, &resident) != 2)
        resident = -1;
    fclose(f);
    return resident < 0 ? -1 : resident * (sysconf(_SC_PAGESIZE) / 1024);
}

/* The drivers in turn: you, then each of the report's, every variant. */
static int next_driver(int turn, struct sim_driver_spec *spec)
{
    int n = 0;

    memset(spec, 0, sizeof *spec);
    for (;;) {
        for (size_t c = 0; sim_driver_class_at(c) != NULL; c++) {
            const struct sim_driver_class *cls = sim_driver_class_at(c);

            if (cls->arg != NULL)
                continue;
            for (int v = cls->variant_min; v <= cls->variant_max; v++) {
                if (n++ == turn) {
                    spec->cls = cls;
                    spec->variant = v;
                    return turn + 1;
                }
            }
        }
        if (n++ == turn)
            return turn + 1;         /* you, the pedal where the last left it */
        turn %= n;
        n = 0;
    }
}

int main(void)
{
    const char *hours_env = getenv("SOAK_HOURS");
    double hours = hours_env != NULL ? atof(hours_env) : 24.0, driven = 0.0, next_hour = 3600.0;
    struct run_options o = { .repeat_given = true, .repeat = 0, .states = SIM_STAGE_DECK };
    struct run_setup setup;
    struct fail why;
    struct session s;
    long first_peak = -1, last_peak = -1, peak = 0, rss, drives = 1, hand_overs = 0;
    int turn = 0;
    clock_t cpu0 = clock();

    gsl_set_error_handler_off();
    /* The reference deck over the FUDS until the pack is empty, as
     * `evsim --repeat until-empty` sets it up. */
    fail_clear(&why);
    if (setup_load(&o, &setup, &why) != 0) {
        fprintf(stderr, "soak: the reference deck does not load\n");
        return 1;
    }
    if (session_start(&s, &setup.deck.cfg, setup.schedule, 1.0 / SIM_SAMPLE_HZ) != SIM_OK) {
        fprintf(stderr, "soak: cannot start a drive\n");
        return 1;
    }
    s.forgiving = true;
    printf("soak: %.0f simulated hours, the wheel handed over every %.0f s\n", hours, HAND_OVER_S);
    printf("%8s %8s %10s %8s\n", "hour", "drives", "handovers", "RSS kB");
    while (driven < hours * 3600.0) {
        double at = sim_time(s.sim);
        struct sim_driver_spec spec;

        session_step(&s);
        if (s.failed != SIM_OK && s.failed != SIM_EDRIVER) {
            fprintf(stderr, "soak: drive %ld failed at %.1f s: %s\n", drives, at, sim_cause(s.sim));
            return 1;
        }
        driven += sim_time(s.sim) - at;
        if (s.k % 4096 == 0 && (rss = rss_kb()) > peak)
            peak = rss;
        if (s.ended) {
            printf("%8s drive %ld ended at %.2f h, its most %ld kB\n", "", drives,
                   driven / 3600.0, peak);
            if (drives <= SETTLED_DRIVE)
                first_peak = peak;
            last_peak = peak;
            peak = 0;
            if (session_restart(&s) != SIM_OK)
                return 1;
            drives++;
        }
        if (driven >= (double)(hand_overs + 1) * HAND_OVER_S) {
            turn = next_driver(turn, &spec);
            if (session_set_driver(&s, &spec) != SIM_OK && s.fault.kind == SIM_FAULT_NONE)
                return 1;
            session_pedal_move(&s, 3);   /* you: a pedal of your own */
            hand_overs++;
        }
        if (driven >= next_hour) {
            rss = rss_kb();
            printf("%8.0f %8ld %10ld %8ld\n", driven / 3600.0, drives, hand_overs, rss);
            next_hour += 3600.0;
        }
    }
    printf("soak: %ld drives, %ld hand-overs, %.1f s of CPU; drive %d took %ld kB at most, the "
           "last whole drive %ld kB\n",
           drives, hand_overs, (double)(clock() - cpu0) / CLOCKS_PER_SEC, SETTLED_DRIVE,
           first_peak, last_peak);
    session_stop(&s);
    setup_free(&setup);
    return first_peak > 0 && last_peak > first_peak + first_peak / 20;
}
