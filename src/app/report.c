/* report.c - the EVSIM report (Fig 12), its CSV trace and JSON summary. */
#include <math.h>
#include <string.h>

#include "build-config.h"
#include "fixed.h"
#include "report.h"

const char *report_end_text(enum sim_end end)
{
    switch (end) {
    case SIM_RUNNING:
        return "running";
    case SIM_END_SCHEDULE:
        return "schedule completed";
    case SIM_END_BATTERY:
        return "battery fully discharged";
    case SIM_END_NO_DRAIN:
        return "the schedule draws no charge: it would never empty the battery";
    case SIM_END_PASS_LIMIT:
        return "stopped after the most passes";
    }
    return "?";
}

/* The vehicle's constants: the report's build, or a coastdown's coefficients. */
static void report_vehicle(FILE *f, const struct sim_vehicle *v)
{
    switch (v->road_load) {
    case SIM_ROAD_REPORT:
        fprintf(f, "    DRAG COEFFICIENT = %.2f\n", v->drag_coefficient);
        fprintf(f, "    FRONTAL AREA = %.2f SQUARE METERS\n", v->frontal_area_m2);
        fprintf(f, "    PAYLOAD MASS = %.0f KILOGRAMS\n", v->payload_kg);
        fprintf(f, "    FIXED MASS = %.0f KILOGRAMS\n", v->fixed_mass_kg);
        return;
    case SIM_ROAD_COASTDOWN:
        fprintf(f, "    COASTDOWN A = %.3f LBF\n", v->target_a_lbf);
        fprintf(f, "    COASTDOWN B = %.5f LBF/MPH\n", v->target_b_lbf_per_mph);
        fprintf(f, "    COASTDOWN C = %.6f LBF/MPH**2\n", v->target_c_lbf_per_mph2);
        fprintf(f, "    EQUIVALENT TEST WEIGHT = %.0f KILOGRAMS\n", v->test_mass_kg);
        return;
    }
}

void report_constants(FILE *f, const struct sim_config *c, const struct sim_schedule *sched,
                      double dt)
{
    struct sim_summary s;
    char lines[1024];

    fprintf(f, "* * * E L E C T R I C   V E H I C L E   S I M U L A T I O N * * *\n\n");
    fprintf(f, "VEHICLE CONSTANTS ARE:\n");
    report_vehicle(f, &c->vehicle);
    fprintf(f, "ENVIRONMENTAL CONSTANTS ARE:\n");
    fprintf(f, "    AMBIENT TEMPERATURE = %.0f CELSIUS\n", c->env.temperature_c);
    fprintf(f, "    ELECTRIC ENERGY COST = $%.3f PER KWHR\n", c->env.electricity_cost_per_kwh);
    fprintf(f, "    PETROLEUM FUEL COST = $%.2f PER LITER\n", c->env.fuel_cost_per_litre);
    fprintf(f, "POWER REDUCTION VARIABLES ARE:\n");
    fprintf(f, "    TIRE ROLLING RADIUS = %.3f METERS\n", c->vehicle.rolling_radius_m);
    if (c->vehicle.road_load == SIM_ROAD_REPORT)
        fprintf(f, "    ROLLING COEFFICIENT = %.4f\n", c->vehicle.rolling_coefficient);
    fprintf(f, "    AXLE RATIO = %.2f\n", c->vehicle.axle_ratio);
    fprintf(f, "    NUMBER FORWARD GEARS = %d\n", sim_transmission_gears(c));
    fprintf(f, "    MAXIMUM VELOCITY = %.0f KM/HR\n", c->vehicle.max_speed_kmh);
    c->trans.kind->report(c, lines, sizeof lines);
    fputs(lines, f);
    c->motor.kind->report(c, lines, sizeof lines);
    fputs(lines, f);
    c->ctl.kind->report(c, lines, sizeof lines);
    fputs(lines, f);
    c->battery.kind->report(c, lines, sizeof lines);
    fputs(lines, f);
    if (c->hybrid.present) {
        fprintf(f, "7KW SERIES HYBRID VARIABLES ARE:\n");
        fprintf(f, "    HYBRID/MOTOR SPEED RATIO = %.3f\n", c->hybrid.speed_ratio);
        fprintf(f, "    COUPLING EFFICIENCY = %.1f%%\n", c->hybrid.coupling_pct);
        fprintf(f, "    ENGAGEMENT SPEED = %.1f KM/HR\n", c->hybrid.engage_kmh);
        if (sim_transmission_gears(c) > 0)
            fprintf(f, "    TRANSMISSION POSITION = %d GEAR\n", c->hybrid.gear);
    }
    fprintf(f, "\nSYSTEM %s OPTION SELECTED\n",
            c->program.option == SIM_PROGRAM_DESIGN ? "DESIGN" : "EVALUATION");
    if (c->program.option == SIM_PROGRAM_DESIGN)
        fprintf(f, "    MAX BATTERY DISCHARGE = %.1f %%\n    MAX SPEED DEVIATION = %.1f KM/HR\n",
                c->program.max_discharge_pct, c->program.max_deviation_kmh);
    if (sim_config_summary(c, &s) == SIM_OK)
        fprintf(f, "\nTEST MASS = %.1f KG (MOTOR %.1f KG), PMAX = %.1f KW\n", s.test_mass_kg,
                s.motor_mass_kg, s.max_motor_kw);
    fprintf(f, "SCHEDULE = %s, %.0f S A PASS, %.3f KM; INCREMENT %g S; ",
            sim_schedule_name(sched), sim_schedule_duration(sched),
            sim_schedule_distance_km(sched), dt);
    if (c->schedule.repeat == 0)
        fprintf(f, "REPEATED UNTIL THE BATTERY IS EMPTY\n");
    else
        fprintf(f, "%d PASS%s\n", c->schedule.repeat, c->schedule.repeat == 1 ? "" : "ES");
    fprintf(f, "MODE = %s\n\n",
            c->program.compat == SIM_COMPAT_1983 ? "1983 (THE LISTING'S ARITHMETIC)"
                                                 : "DEFAULT (THE REPORT'S PHYSICS)");
}

void report_table_header(FILE *f)
{
    fprintf(f, "%8s %8s %8s %9s %7s %7s %8s %7s %7s %4s %6s %6s %4s %6s %6s %8s\n", "TIME",
            "VELC-SCH", "VELC-ACT", "DEVIATION", "F-ROLL", "F-AIR", "F-ACCEL", "MOTOR",
            "HYBRID", "GEAR", "MOTOR", "HYBRID", "STEP", "MTR", "ARM", "BAT");
    fprintf(f, "%8s %8s %8s %9s %7s %7s %8s %7s %7s %4s %6s %6s %4s %6s %6s %8s\n", "(S)",
            "(KM/HR)", "(KM/HR)", "(KM/HR)", "(N)", "(N)", "(N)", "(KW)", "(KW)", "", "(RPM)",
            "(RPM)", "", "(V)", "(A)", "DISCH(%)");
}

void report_table_row(FILE *f, const struct sim_record *r)
{
    /* The columns as "%8.2f %8.1f %8.1f %9.2f %7.0f %7.0f %8.0f %7.2f %7.2f
     * %4d %6.0f %6.0f %4d %6.1f %6.0f %8.3f": a run's table is most of its
     * printout, and printf's exact decimal conversion most of that. */
    const struct {
        double v;
        int w, d;
    } col[] = {
        { r->t_s, 8, 2 },         { r->sched_kmh, 8, 1 },  { r->speed_kmh, 8, 1 },
        { r->deviation_kmh, 9, 2 }, { r->f_roll_n, 7, 0 }, { r->f_air_n, 7, 0 },
        { r->f_accel_n, 8, 0 },   { r->motor_kw, 7, 2 },   { r->engine_kw, 7, 2 },
        { r->gear, 4, 0 },        { r->motor_rpm, 6, 0 },  { r->engine_rpm, 6, 0 },
        { r->step, 4, 0 },        { r->motor_v, 6, 1 },    { r->armature_a, 6, 0 },
        { r->discharge_pct, 8, 3 },
    };
    char line[1024];
    size_t n = 0;

    /* Any value a record can hold fits: 9 characters at most each but for
     * an absurd one, which comes out whole if there is room and cut if not. */
    for (size_t i = 0; i < sizeof col / sizeof col[0] && n + 2 < sizeof line; i++) {
        if (i > 0)
            line[n++] = ' ';
        n += (size_t)fixed_put(line + n, sizeof line - n - 1, col[i].v, col[i].w, col[i].d);
    }
    line[n++] = '\n';
    fwrite(line, 1, n, f);
}

void report_recap(FILE *f, const struct sim_config *c, const struct sim_totals *t,
                  const struct sim_quality *q)
{
    fprintf(f, "\n%s.\n", report_end_text(t->end));
    fprintf(f, "TOTAL CYCLE TIME (MIN) = %.4f\n", t->time_s / 60.0);
    fprintf(f, "TOTAL CYCLE DISTANCE (KM) = %.4f\n", t->distance_km);
    fprintf(f, "TOTAL MOTOR OUTPUT ENERGY (KW-HR) = %.4f\n", t->motor_kwh);
    fprintf(f, "TOTAL ENGINE OUTPUT ENERGY (KW-HR) = %.4f\n", t->engine_kwh);
    fprintf(f, "TOTAL REGENERATION ENERGY AVAILABLE (KW-HR) = %.4f\n", t->regen_kwh);
    fprintf(f, "BATTERY OUTPUT ENERGY (KW-HR) = %.4f\n", t->battery_kwh);
    if (t->reports_wall) {
        fprintf(f, "REGENERATION ENERGY INTO THE PACK (KW-HR) = %.4f\n", t->regen_pack_kwh);
        fprintf(f, "AUXILIARY ENERGY (KW-HR) = %.4f\n", t->aux_kwh);
        fprintf(f, "ENERGY FROM THE WALL (KW-HR) = %.4f   (through a %.1f %% charger)\n",
                t->wall_kwh, c->battery.charger_eff_pct);
    }
    fprintf(f, "BATTERY DISCHARGE AT END OF CYCLE (%%) = %.4f\n", t->discharge_pct);
    fprintf(f, "AVG CYCLE ELECTRICAL COST ($/KM) = %.4f   (from the %s energy / 0.6)\n",
            t->electric_cost_per_km, t->cost_from_motor ? "motor output" : "battery output");
    fprintf(f, "AVG PETROLEUM FUEL COST ($/KM) = %.4f   (%.3f LITERS)\n", t->fuel_cost_per_km,
            t->fuel_l);
    fprintf(f, "RMS / MAX SPEED DEVIATION (KM/HR) = %.3f / %.3f\n", t->rms_deviation_kmh,
            t->max_deviation_kmh);
    fprintf(f, "TOLERANCE BAND VIOLATIONS = %d (%.1f S)\n", q->violations, q->violation_s);
    /* The band's rule excuses a car too weak for the schedule (§14): how
     * long and how far it fell behind so is said on a line of its own, so
     * that no violations cannot read as a schedule kept. */
    if (q->excused_s > 0.0)
        fprintf(f, "BEHIND THE BAND AT FULL POWER, ALLOWED = %.1f S, AT WORST %.1f KM/HR "
                   "UNDER IT\n",
                q->excused_s, q->excused_kmh);
    /* No cycle energy driven (the car stood still): no energy economy rating. */
    if (isfinite(q->eer))
        fprintf(f, "SAE J2951: ER %.2f %%, DR %.2f %%, EER %.2f %%, ASCR %.2f %%, IWR %.2f %%, "
                   "RMSSE %.3f KM/HR\n",
                q->er, q->dr, q->eer, q->ascr, q->iwr, q->rmsse_kmh);
    else
        fprintf(f, "SAE J2951: ER %.2f %%, DR %.2f %%, EER NONE, ASCR %.2f %%, IWR %.2f %%, "
                   "RMSSE %.3f KM/HR\n",
                q->er, q->dr, q->ascr, q->iwr, q->rmsse_kmh);
    if (t->end == SIM_END_BATTERY && c->schedule.repeat == 0)
        fprintf(f, "RANGE TO 100%% DISCHARGE (KM) = %.2f, ENDING AT %.1f KM/HR\n", t->distance_km,
                t->end_speed_kmh);
    else if (t->discharge_pct > 0.0)
        fprintf(f, "EXTRAPOLATED ENDURANCE (MIN) = %.0f\n", t->time_s / 60.0 * 100.0
                                                                 / t->discharge_pct);
}

void report_csv_header(FILE *f)
{
    fputs("time_s,schedule_kmh,speed_kmh,deviation_kmh,f_roll_n,f_air_n,f_accel_n,wheel_kw,"
          "motor_kw,engine_kw,regen_kw,gear,motor_rpm,engine_rpm,step,motor_v,armature_a,"
          "battery_a,battery_v,battery_kw,discharge_pct,current_limited,voltage_limited,"
          "engine_engaged,accel_pct,brake_pct,fuel_l_h\r\n",
          f);
}

void report_csv_row(FILE *f, const struct sim_record *r)
{
    fprintf(f, "%.4f,%.6f,%.6f,%.6f,%.4f,%.4f,%.4f,%.6f,%.6f,%.6f,%.6f,%d,%.3f,%.3f,%d,%.4f,%.4f,"
               "%.4f,%.4f,%.6f,%.6f,%d,%d,%d,%.3f,%.3f,%.6f\r\n",
            r->t_s, r->sched_kmh, r->speed_kmh, r->deviation_kmh, r->f_roll_n, r->f_air_n,
            r->f_accel_n, r->wheel_kw, r->motor_kw, r->engine_kw, r->regen_kw, r->gear,
            r->motor_rpm, r->engine_rpm, r->step, r->motor_v, r->armature_a, r->battery_a,
            r->battery_v, r->battery_kw, r->discharge_pct, r->current_limited, r->voltage_limited,
            r->engine_engaged, 100.0 * r->accel, 100.0 * r->brake, r->fuel_l_h);
}

/* The drive quality's figures (the J2951 ones as "j2951.KEY"). */
static int quality_figures(const struct sim_quality *q, struct report_figure *out)
{
    const struct report_figure f[] = {
        { "violations", q->violations, NULL },
        { "violation_s", q->violation_s, NULL },
        { "excused_s", q->excused_s, NULL },
        { "excused_kmh", q->excused_kmh, NULL },
        { "j2951.er", q->er, NULL },
        { "j2951.dr", q->dr, NULL },
        { "j2951.eer", q->eer, NULL },
        { "j2951.ascr", q->ascr, NULL },
        { "j2951.iwr", q->iwr, NULL },
        { "j2951.rmsse_kmh", q->rmsse_kmh, NULL },
    };

    memcpy(out, f, sizeof f);
    return (int)(sizeof f / sizeof f[0]);
}

void report_json_figures(struct json *j, const struct report_figure *fig, int n)
{
    for (int i = 0; i < n; i++) {
        const char *dot = strchr(fig[i].key, '.');
        const char *key = dot != NULL ? dot + 1 : fig[i].key;
        size_t glen = dot != NULL ? (size_t)(dot - fig[i].key) : 0;
        bool opens = dot != NULL && (i == 0 || strncmp(fig[i - 1].key, fig[i].key, glen + 1) != 0);
        bool closes = dot != NULL
                      && (i == n - 1 || strncmp(fig[i + 1].key, fig[i].key, glen + 1) != 0);

        if (opens) {
            char group[64];

            snprintf(group, sizeof group, "%.*s", (int)glen, fig[i].key);
            json_object(j, group);
        }
        if (fig[i].word != NULL)
            json_string(j, key, fig[i].word);
        else
            json_number(j, key, fig[i].v);
        if (closes)
            json_end_object(j);
    }
}

void report_json_quality(struct json *j, const struct sim_quality *q)
{
    struct report_figure fig[REPORT_MAX_FIGURES];

    report_json_figures(j, fig, quality_figures(q, fig));
}

int report_summary_figures(const struct sim_config *c, const struct sim_totals *t,
                           const struct sim_quality *q, struct report_figure *out)
{
    /* The range and the endurance the report quotes (over the FUDS, its
     * urban endurance): to 100 %, driven or per discharge, as the recap
     * prints them. */
    bool emptied = t->end == SIM_END_BATTERY && c->schedule.repeat == 0;
    const struct report_figure f[] = {
        { "time_s", t->time_s, NULL },
        { "distance_km", t->distance_km, NULL },
        { "motor_kwh", t->motor_kwh, NULL },
        { "motor_input_kwh", t->motor_input_kwh, NULL },
        { "engine_kwh", t->engine_kwh, NULL },
        { "regen_kwh", t->regen_kwh, NULL },
        { "battery_kwh", t->battery_kwh, NULL },
        { "discharge_pct", t->discharge_pct, NULL },
        { "fuel_l", t->fuel_l, NULL },
        { "electric_cost_per_km", t->electric_cost_per_km, NULL },
        { "fuel_cost_per_km", t->fuel_cost_per_km, NULL },
        { "cost_basis", 0.0, t->cost_from_motor ? "motor" : "battery" },
        { "rms_deviation_kmh", t->rms_deviation_kmh, NULL },
        { "max_deviation_kmh", t->max_deviation_kmh, NULL },
        { "max_behind_kmh", t->max_behind_kmh, NULL },
        { "range_km", emptied ? t->distance_km : (double)NAN, NULL },
        { "endurance_min",
          t->discharge_pct > 0.0 && !emptied ? t->time_s / 60.0 * 100.0 / t->discharge_pct
                                             : (double)NAN,
          NULL },
        { "end_speed_kmh", t->end_speed_kmh, NULL },
        { "final_motor_kw", c->motor.rated_kw, NULL },
        { "final_battery_kg", c->battery.mass_kg, NULL },
    };
    int n = (int)(sizeof f / sizeof f[0]);

    memcpy(out, f, sizeof f);
    n += quality_figures(q, out + n);
    out[n++] = (struct report_figure){ "passes", t->passes, NULL };
    out[n++] = (struct report_figure){ "increments", (double)t->increments, NULL };
    out[n++] = (struct report_figure){ "end", 0.0,
                                       t->end == SIM_END_BATTERY    ? "battery"
                                       : t->end == SIM_END_SCHEDULE ? "schedule"
                                       : t->end == SIM_END_NO_DRAIN ? "no-drain"
                                                                    : "pass-limit" };
    out[n++] = (struct report_figure){ "compat", 0.0, sim_compat_name(c->program.compat) };
    if (t->reports_wall) {
        out[n++] = (struct report_figure){ "regen_pack_kwh", t->regen_pack_kwh, NULL };
        out[n++] = (struct report_figure){ "aux_kwh", t->aux_kwh, NULL };
        out[n++] = (struct report_figure){ "wall_kwh", t->wall_kwh, NULL };
    }
    return n;
}

void report_json_summary(FILE *f, const struct sim_config *c, const struct sim_totals *t,
                         const struct sim_quality *q, const struct report_context *ctx)
{
    struct report_figure fig[REPORT_MAX_FIGURES];
    struct json j;

    json_start(&j, f);
    json_object(&j, NULL);
    report_json_figures(&j, fig, report_summary_figures(c, t, q, fig));
    /* What the figures are of, so that a file of them stands alone. */
    if (ctx != NULL) {
        json_object(&j, "context");
        json_string(&j, "deck", ctx->deck);
        json_string(&j, "schedule", ctx->schedule);
        json_string(&j, "controller", ctx->controller);
        json_string(&j, "compat", sim_compat_name(c->program.compat));
        json_string(&j, "evsim", PACKAGE_VERSION);
        json_end_object(&j);
    }
    json_end_object(&j);
}

int report_figure_index(const char *key, const struct report_figure *fig, int n)
{
    for (int i = 0; i < n; i++) {
        if (fig[i].word == NULL && strcmp(fig[i].key, key) == 0)
            return i;
    }
    return -1;
}

void report_figure_names(const struct report_figure *fig, int n, char *buf, size_t size)
{
    size_t used = 0;

    buf[0] = '\0';
    for (int i = 0; i < n && used < size; i++) {
        if (fig[i].word == NULL)
            used += (size_t)snprintf(buf + used, size - used, "%s%s", used == 0 ? "" : ", ",
                                     fig[i].key);
    }
}
