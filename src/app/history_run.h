/*
 * history_run.h - one finished run as the history keeps it (history.h)
 * and as a run waiting for the history is written (pending.h): when, the
 * deck, the schedule, who drove, the totals and the drive quality.
 */
#ifndef EVSIM_HISTORY_RUN_H
#define EVSIM_HISTORY_RUN_H

#include "sim.h"

struct history_run {
    long long id;
    char at[32];                     /* local time, YYYY-MM-DD HH:MM:SS */
    char kind[8];                    /* "drive" (the dashboard) or "run" */
    char deck[SIM_PATH_MAX];
    char deck_hash[17];
    char schedule[64];
    char driver[64];                 /* "you", "operator", "micro 2", "LQR case 3", "lua pi.lua",
                                        "schedule"; a drive's is the driver's who drove most of it,
                                        "you" if you drove (almost) all of it, "you (70 %)" if not */
    char shares[200];                /* each driver's share of a drive: "you 72 %, micro 3 28 %" */
    int states;                      /* the power stage (0: the deck's) */
    double time_s, distance_km, battery_kwh, discharge_pct;
    double range_km;                 /* distance per discharge, to 100 % */
    double rms_kmh;
    int violations;
    double violation_s;
    double er, dr, eer, ascr, iwr, rmsse_kmh;
    double excused_s, excused_kmh;   /* behind the band at full power, allowed: how long (s) and
                                        the most below it (km/h); NaN for a run kept before the
                                        history kept them */
    char end[16];                    /* "schedule", "battery", ... */
    char recording[4096];            /* the saved recording, or "" */
    char version[32];
};

#endif
