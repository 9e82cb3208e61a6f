/*
 * cmd_compare.c - `evsim compare [DECK]`: the report's comparisons of who
 * drives (ch. IV-V).  Table IV's shape: the operator, the microcomputer and
 * the schedule-follower on power stages of 3, 6 and 256 states over the FUDS,
 * with the range each gives (and its change against the operator on 3
 * states) and the spread of its speed about the schedule.  Table VII's shape:
 * LQR cases 1, 3 and 8 on a five-minute urban segment and on a cruise, in the
 * full vehicle and, as the report computed it, on the reduced-order plant of
 * Eq 60 alone (sim_lqr_table7), beside the report's figures.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "batch.h"
#include "cli.h"
#include "cmd.h"
#include "options.h"
#include "report.h"
#include "session.h"
#include "setup.h"
#include "sim.h"

/* Table IV's rows: the classes compared on each stage, then the schedule
 * itself; Table VII's: each shown variant of the regulators. */
#define MAX_ROWS 8

struct rows {
    struct sim_driver_spec t4[MAX_ROWS];   /* cls NULL: the schedule-follower */
    int n4;
    struct sim_driver_spec t7[MAX_ROWS];
    int n7;
};

struct outcome {
    double range_km;          /* distance per discharge, extrapolated to 100 % */
    double sigma_kmh;         /* standard deviation of actual - scheduled */
    double rms_kmh;
    double battery_kwh;
    double motor_kwh;
    double engine_kwh;
    double distance_km;
};

/* Distance per motor output energy, km/kWh: the report's simulation counted
 * the motor's output (its listing's W), not the battery's. */
static double motor_km_per_kwh(const struct outcome *o)
{
    return o->motor_kwh > 0.0 ? o->distance_km / o->motor_kwh : (double)NAN;
}

static double change_pct(double x, double base)
{
    return (x / base - 1.0) * 100.0;
}

/* A table cell: the figure to `decimals` (with its sign if `sign`), or "-"
 * where it has no value.  Four to a printf at most (the buffers take turns). */
static const char *cell(double v, int decimals, bool sign)
{
    static char buf[4][32];
    static int next;
    char *b = buf[next++ % 4];

    if (isfinite(v))
        snprintf(b, sizeof buf[0], sign ? "%+.*f" : "%.*f", decimals, v);
    else
        snprintf(b, sizeof buf[0], "-");
    return b;
}

/* The deviation's sums for its standard deviation: each increment's, by its
 * length. */
struct deviation {
    double dt, sum, sum2;
};

static void add_deviation(void *ctx, const struct sim_record *r)
{
    struct deviation *d = ctx;

    d->sum += r->deviation_kmh * d->dt;
    d->sum2 += r->deviation_kmh * r->deviation_kmh * d->dt;
}

/* One run of cfg over sched with a driver (or following the schedule). */
static int run_one(const struct sim_config *base, const struct sim_schedule *sched, int states,
                   const struct sim_driver_spec *spec, struct outcome *out)
{
    struct sim_config cfg;
    struct sim *s;
    struct sim_driver *drv = NULL;
    struct sim_totals t;
    struct sim_driver_fault fault;
    enum sim_status st;
    struct deviation dev = { 0.0, 0.0, 0.0 };
    double sum, sum2;

    if (sim_config_power_stage(base, spec != NULL ? sim_driver_states(spec, states) : states,
                               &cfg) != SIM_OK
        || sim_create(&cfg, sched, &s) != SIM_OK)
        return 1;
    if (spec != NULL && (st = sim_driver_create(spec, s, sim_driver_states(spec, states), &drv,
                                                &fault))
                            != SIM_OK) {
        if (st == SIM_EDRIVER) {
            sim_free(s);
            return batch_driver_failed("compare: ", &fault);
        }
        cli_error("compare: a driver cannot take the wheel (%s)",
                  st == SIM_ENOMEM              ? "out of memory"
                  : sim_cause(s)[0] != '\0' ? sim_cause(s)
                                              : "its law has no solution");
        sim_free(s);
        return 1;
    }
    /* Drivers sample at 8 Hz; the schedule-follower takes the report's 1 s. */
    dev.dt = spec != NULL ? 1.0 / SIM_SAMPLE_HZ : cfg.schedule.time_step_s;
    st = sim_drive(s, drv, dev.dt, add_deviation, &dev);
    if (st != SIM_OK) {
        int rc = st == SIM_EDRIVER ? batch_driver_failed("compare: ", sim_driver_fault(drv)) : 1;

        if (st != SIM_EDRIVER)
            cli_error("compare: %s", sim_cause(s));
        sim_driver_free(drv);
        sim_free(s);
        return rc;
    }
    sum = dev.sum;
    sum2 = dev.sum2;
    sim_get_totals(s, &t);
    out->distance_km = t.distance_km;
    out->range_km = t.discharge_pct > 0.0 ? t.distance_km * 100.0 / t.discharge_pct : (double)NAN;
    out->rms_kmh = t.rms_deviation_kmh;
    out->sigma_kmh = sqrt(fmax(sum2 / t.time_s - (sum / t.time_s) * (sum / t.time_s), 0.0));
    out->battery_kwh = t.battery_kwh;
    out->motor_kwh = t.motor_kwh;
    out->engine_kwh = t.engine_kwh;
    sim_driver_free(drv);
    sim_free(s);
    return 0;
}

/* The first `seconds` of a schedule. */
static struct sim_schedule *segment(const struct sim_schedule *s, double seconds)
{
    size_t n = sim_schedule_count(s), k = 0;
    double *t = malloc(n * sizeof *t), *v = malloc(n * sizeof *v);
    struct sim_schedule *out = NULL;

    if (t != NULL && v != NULL) {
        for (size_t i = 0; i < n && sim_schedule_time(s, i) <= seconds; i++, k++) {
            t[k] = sim_schedule_time(s, i);
            v[k] = sim_schedule_point_kmh(s, i);
        }
        if (sim_schedule_from_points(t, v, k, "udds, first five minutes", &out) != SIM_OK)
            out = NULL;
    }
    free(t);
    free(v);
    return out;
}

static const int states_of[3] = { 3, 6, 256 };

/* The report's Table VII RMS speed schedule variation, km/h (urban, cruise).
 * Its other column, headed energy, is of a measure the report does not name:
 * it is quoted in the footnote and set beside nothing. */
static const struct {
    int case_no;
    double rms_kmh[2], energy[2];
} report_t7[] = {
    { 1, { 3.84, 2.64 }, { 0.91, 1.20 } },
    { 3, { 1.17, 0.96 }, { 4.35, 3.76 } },
    { 8, { 1.90, 1.28 }, { 1.06, 1.76 } },
};

static double report_rms(int case_no, int segment)
{
    for (size_t i = 0; i < sizeof report_t7 / sizeof report_t7[0]; i++) {
        if (report_t7[i].case_no == case_no)
            return report_t7[i].rms_kmh[segment];
    }
    return (double)NAN;
}

/* Table VII on the reduced plant for the built-in regulator rows (a
 * controller of one's own has no reduced-plant law). */
struct reduced {
    int case_no[MAX_ROWS];
    struct sim_lqr_figures f[MAX_ROWS][2];
    int n;
};

static int reduced_rows(const struct rows *rows, struct reduced *out)
{
    out->n = 0;
    for (int c = 0; c < rows->n7; c++) {
        struct sim_lqr g;
        int k = out->n;

        if (rows->t7[c].cls->arg != NULL)
            continue;
        out->case_no[k] = rows->t7[c].variant;
        if (sim_lqr_case(out->case_no[k], &g) != SIM_OK
            || sim_lqr_table7(&g, SIM_LQR_URBAN, &out->f[k][0]) != SIM_OK
            || sim_lqr_table7(&g, SIM_LQR_CRUISE, &out->f[k][1]) != SIM_OK) {
            cli_error("compare: LQR case %d on the reduced plant could not be integrated",
                      out->case_no[k]);
            return 1;
        }
        out->n++;
    }
    return 0;
}

static void print_reduced_json(const struct reduced *r)
{
    printf(", \"table7_reduced\": [");
    for (int k = 0; k < r->n; k++) {
        for (int g = 0; g < 2; g++) {
            const struct sim_lqr_figures *f = &r->f[k][g];

            printf("{\"driver\": \"lqr\", \"case\": %d, \"segment\": \"%s\", "
                   "\"plant\": \"reduced\", ",
                   r->case_no[k], g == 0 ? "urban" : "cruise");
            report_json_number(stdout, "rms_kmh", f->rms_kmh, true);
            report_json_number(stdout, "effort_v2s", f->effort_v2s, true);
            report_json_number(stdout, "abs_u_vs", f->abs_u_vs, true);
            report_json_number(stdout, "peak_control_v", f->peak_control_v, true);
            report_json_number(stdout, "report_rms_kmh", report_rms(r->case_no[k], g), false);
            printf("}%s", k == r->n - 1 && g == 1 ? "" : ", ");
        }
    }
    printf("]");
}

static void print_reduced_text(const struct reduced *r, int w)
{
    printf("\nthe same cases on the reduced-order plant of Eq 60 alone, as the report "
           "computed Table VII\n(`evsim lqr --segment`: from rest, u unclamped, the cruise "
           "a set-point step to 88 km/h)\n\n");
    printf("%-*s %36s %36s\n", w, "", "urban, first 5 minutes", "cruise at 88 km/h, 5 min");
    printf("%-*s", w, "case");
    for (int g = 0; g < 2; g++)
        printf(" %8s %7s %10s %9s", "rms km/h", "report", "effort", "|u| dt");
    printf("\n");
    for (int k = 0; k < r->n; k++) {
        printf("%-*d", w, r->case_no[k]);
        for (int g = 0; g < 2; g++)
            printf(" %8.2f %7s %10.1f %9.1f", r->f[k][g].rms_kmh,
                   cell(report_rms(r->case_no[k], g), 2, false), r->f[k][g].effort_v2s,
                   r->f[k][g].abs_u_vs);
        printf("\n");
    }
    printf("\nrms: of speed less set point, km/h; report: Table VII's RMS column; effort: "
           "the integral\nof (u - V_cs)^2, V^2 s; |u| dt: V s.  The report's other column, "
           "headed energy (urban\n%.2f / %.2f / %.2f, cruise %.2f / %.2f / %.2f for cases "
           "%d / %d / %d), is of a measure it does\nnot name: no figure here is that.\n",
           report_t7[0].energy[0], report_t7[1].energy[0], report_t7[2].energy[0],
           report_t7[0].energy[1], report_t7[1].energy[1], report_t7[2].energy[1],
           report_t7[0].case_no, report_t7[1].case_no, report_t7[2].case_no);
}

/* The rows from the core's table of drivers, and the user's controller
 * (cls NULL if none) after the built-in ones. */
static void find_rows(struct rows *r, const struct sim_driver_spec *yours)
{
    const struct sim_driver_class *c;

    memset(r, 0, sizeof *r);
    for (size_t i = 0; (c = sim_driver_class_at(i)) != NULL; i++) {
        if (c->arg != NULL)
            continue;
        if ((c->compare & SIM_COMPARE_STAGES) != 0 && r->n4 < MAX_ROWS - 2)
            r->t4[r->n4++].cls = c;
        for (int k = 0; (c->compare & SIM_COMPARE_REGULATORS) != 0 && k < SIM_DRIVER_SHOWN_MAX
                        && c->shown[k] != 0 && r->n7 < MAX_ROWS - 1;
             k++)
            r->t7[r->n7++] = (struct sim_driver_spec){ .cls = c, .variant = c->shown[k] };
    }
    if (yours->cls != NULL && (yours->cls->compare & SIM_COMPARE_STAGES) != 0)
        r->t4[r->n4++] = *yours;
    if (yours->cls != NULL && (yours->cls->compare & SIM_COMPARE_REGULATORS) != 0)
        r->t7[r->n7++] = *yours;
    r->n4++;   /* the schedule-follower, cls NULL */
}

/* A row's name: a built-in class's ("micro"), or the user's controller's
 * ("lua pi.lua"). */
static const char *row_name(const struct sim_driver_spec *spec)
{
    static char name[4][64];
    static int next;
    char *b = name[next++ % 4];

    if (spec->cls == NULL)
        return "schedule";
    if (spec->cls->arg == NULL)
        return spec->cls->name;
    sim_driver_describe(spec, b, sizeof name[0]);
    return b;
}

#define USAGE "[DECK] [OPTIONS]"

static const struct option_def compare_options[] = {
    { "json", NULL, "both tables as one JSON object", 0, NULL },
    { NULL, NULL, NULL, 0, NULL },
};

static int take_own(void *ctx, int id, const char *value)
{
    bool *json = ctx;

    (void)id;
    (void)value;
    *json = true;
    return 0;
}

static int cmd_compare_exec(int argc, char **argv)
{
    struct run_options opts;
    struct run_setup setup;
    struct outcome t4[MAX_ROWS][3], t7[MAX_ROWS][2];
    struct rows rows;
    struct reduced reduced;
    struct sim_schedule *urban = NULL, *cruise = NULL, *udds = NULL;
    struct sim_schedule_ref ref;
    struct sim_diags diags = { .file = "compare" };
    struct sim_config electric;
    bool json = false;
    const struct option_group groups[] = {
        { setup_deck_options, setup_take, &opts },
        { setup_driver_options, setup_take, &opts },
        { compare_options, take_own, &json },
    };
    int rc;

    memset(&opts, 0, sizeof opts);
    rc = setup_parse("compare", USAGE, argc, argv, groups, sizeof groups / sizeof groups[0], &opts);
    if (rc != 0)
        return rc == OPTIONS_HELP ? 0 : rc;
    if (opts.driver.cls != NULL && opts.driver.cls->arg == NULL)
        return options_usage_error("compare", USAGE, "--controller adds a controller of your own "
                                                     "(lua:FILE or exec:COMMAND); the built-in "
                                                     "ones are all compared");
    /* Each row's stage is fitted below; the deck keeps its own. */
    opts.session_stages = true;
    rc = setup_load(&opts, &setup);
    if (rc != 0)
        return rc;
    /* The comparisons are the report's: over the FUDS, once. */
    setup.deck.cfg.schedule.repeat = 1;
    setup.deck.cfg.schedule.time_step_s = 1.0;
    ref = setup.deck.cfg.schedule;
    ref.cycle = SIM_CYCLE_UDDS;
    rc = 1;
    if (sim_schedule_make(&ref, setup.deck.cfg.program.compat, &udds, &diags) != SIM_OK)
        goto done;
    ref.cycle = SIM_CYCLE_CRUISE;
    ref.cruise_kmh = 88.0;
    ref.cruise_s = 300.0;
    ref.cruise_ramp_kmh_s = 3.0;
    urban = segment(udds, 300.0);
    if (urban == NULL || sim_schedule_make(&ref, setup.deck.cfg.program.compat, &cruise, &diags)
                             != SIM_OK)
        goto done;
    /* Table IV compares the stages on the electric drive.  A hybrid engine
     * stays aboard (its mass counts) but is never engaged: it helps only at a
     * stage's top state, which a coarse stage reaches far more often, so its
     * fuel would pay for the coarse stages' climbs and the range would no
     * longer compare the stages.  (Table VII's cases share one stage.) */
    electric = setup.deck.cfg;
    electric.hybrid.engage_kmh = HUGE_VAL;
    find_rows(&rows, &setup.driver);
    for (int f = 0; f < rows.n4; f++) {
        for (int k = 0; k < 3; k++) {
            struct sim_driver_spec spec = rows.t4[f];

            if (spec.cls != NULL && spec.cls->arg == NULL)
                spec.variant = sim_driver_variant_for(spec.cls, states_of[k]);
            rc = run_one(&electric, udds, states_of[k], spec.cls != NULL ? &spec : NULL,
                         &t4[f][k]);
            if (rc != 0)
                goto done;
        }
    }
    for (int c = 0; c < rows.n7; c++) {
        rc = run_one(&setup.deck.cfg, urban, SIM_STAGE_DECK, &rows.t7[c], &t7[c][0]);
        if (rc == 0)
            rc = run_one(&setup.deck.cfg, cruise, SIM_STAGE_DECK, &rows.t7[c], &t7[c][1]);
        if (rc != 0)
            goto done;
    }
    rc = reduced_rows(&rows, &reduced);
    if (rc != 0)
        goto done;
    if (json) {
        printf("{\"table4\": [");
        for (int f = 0; f < rows.n4; f++) {
            for (int k = 0; k < 3; k++) {
                const struct outcome *o = &t4[f][k];

                printf("{\"driver\": \"%s\", \"states\": %d, ", row_name(&rows.t4[f]),
                       states_of[k]);
                report_json_number(stdout, "range_km", o->range_km, true);
                report_json_number(stdout, "range_change_pct",
                                   change_pct(o->range_km, t4[0][0].range_km), true);
                report_json_number(stdout, "sigma_kmh", o->sigma_kmh, true);
                report_json_number(stdout, "battery_kwh", o->battery_kwh, true);
                report_json_number(stdout, "motor_kwh", o->motor_kwh, true);
                report_json_number(stdout, "engine_kwh", o->engine_kwh, true);
                report_json_number(stdout, "distance_km", o->distance_km, true);
                report_json_number(stdout, "motor_km_per_kwh", motor_km_per_kwh(o), true);
                report_json_number(stdout, "motor_change_pct",
                                   change_pct(motor_km_per_kwh(o), motor_km_per_kwh(&t4[0][0])),
                                   false);
                printf("}%s", f == rows.n4 - 1 && k == 2 ? "" : ", ");
            }
        }
        printf("], \"table7\": [");
        for (int c = 0; c < rows.n7; c++) {
            for (int g = 0; g < 2; g++) {
                const struct sim_driver_spec *r7 = &rows.t7[c];

                printf("{\"driver\": \"%s\", ", row_name(r7));
                if (r7->cls->variant_word != NULL)
                    printf("\"%s\": %d, ", r7->cls->variant_word, r7->variant);
                printf("\"segment\": \"%s\", ", g == 0 ? "urban" : "cruise");
                report_json_number(stdout, "energy_kwh", t7[c][g].battery_kwh, true);
                report_json_number(stdout, "rms_kmh", t7[c][g].rms_kmh, false);
                printf("}%s", c == rows.n7 - 1 && g == 1 ? "" : ", ");
            }
        }
        printf("]");
        print_reduced_json(&reduced);
        printf("}\n");
    } else {
        /* The rows' names, in a column as wide as the longest. */
        int w = 10;

        for (int f = 0; f < rows.n4; f++)
            w = (int)strlen(row_name(&rows.t4[f])) + 1 > w ? (int)strlen(row_name(&rows.t4[f])) + 1
                                                         : w;
        printf("%s: who drives, as the report's Table IV compares it (FUDS)\n\n",
               setup.deck.name);
        printf("%-*s %28s %28s %28s\n", w, "", "3 states", "6 states", "256 states");
        printf("%-*s", w, "");
        for (int k = 0; k < 3; k++)
            printf(" %9s %9s %8s", "range km", "change %", "sigma");
        printf("\n");
        for (int f = 0; f < rows.n4; f++) {
            printf("%-*s", w, row_name(&rows.t4[f]));
            for (int k = 0; k < 3; k++)
                printf(" %9s %9s %8.2f", cell(t4[f][k].range_km, 1, false),
                       cell(change_pct(t4[f][k].range_km, t4[0][0].range_km), 1, true),
                       t4[f][k].sigma_kmh);
            printf("\n");
        }
        printf("\non the report's basis, the motor's output energy:\n");
        printf("%-*s", w, "");
        for (int k = 0; k < 3; k++)
            printf(" %9s %9s%s", "km/kWh", "change %", k < 2 ? "         " : "\n");
        for (int f = 0; f < rows.n4; f++) {
            printf("%-*s", w, row_name(&rows.t4[f]));
            for (int k = 0; k < 3; k++)
                printf(" %9s %9s%s", cell(motor_km_per_kwh(&t4[f][k]), 2, false),
                       cell(change_pct(motor_km_per_kwh(&t4[f][k]), motor_km_per_kwh(&t4[0][0])),
                            1, true),
                       k < 2 ? "         " : "\n");
        }
        printf("\nrange: distance per discharge, to 100 %%; change against the operator on 3 "
               "states; sigma: spread of the speed about the schedule, km/h\n");
        printf("operator and micro at 8 Hz on their stage (micro types 1, 2, 3); schedule: the "
               "backward-facing run\n");
        if (setup.deck.cfg.hybrid.present)
            printf("the hybrid engine rides along but is not engaged: the stages are compared "
                   "on the electric drive\n");
        printf("\n");
        printf("the LQR cases in the full vehicle, Table VII's shape (256 states)\n\n");
        printf("%-*s %24s %24s\n", w, "", "urban, first 5 minutes", "cruise at 88 km/h, 5 min");
        printf("%-*s %12s %11s %12s %11s\n", w, "case", "energy kWh", "rms km/h", "energy kWh",
               "rms km/h");
        for (int c = 0; c < rows.n7; c++) {
            char label[64];

            if (rows.t7[c].cls->arg == NULL)
                snprintf(label, sizeof label, "%d", rows.t7[c].variant);
            else
                snprintf(label, sizeof label, "%s", row_name(&rows.t7[c]));
            printf("%-*s %12.4f %11.2f %12.4f %11.2f\n", w, label, t7[c][0].battery_kwh,
                   t7[c][0].rms_kmh, t7[c][1].battery_kwh, t7[c][1].rms_kmh);
        }
        print_reduced_text(&reduced, w);
    }
    rc = 0;
done:
    if (rc == 1)
        cli_error("compare: %s: a run could not be made", setup.deck.name);
    sim_schedule_free(udds);
    sim_schedule_free(urban);
    sim_schedule_free(cruise);
    setup_free(&setup);
    return rc;
}

const struct cmd_entry cmd_compare_entry = {
    "compare", USAGE, "who drives: the report's Tables IV and VII", cmd_compare_exec,
};
