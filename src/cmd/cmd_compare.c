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

#include "cli.h"
#include "cmd.h"
#include "fail.h"
#include "json.h"
#include "options.h"
#include "parse.h"
#include "say.h"
#include "scenario.h"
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

/* One run of cfg over sched on a power stage of `states`, with a driver
 * (or following the schedule): 0, or an exit status with *why. */
static int run_one(const char *name, const struct sim_config *base,
                   const struct sim_schedule *sched, int states,
                   const struct sim_driver_spec *spec, struct outcome *out, struct fail *why)
{
    struct deviation dev = { 0.0, 0.0, 0.0 };
    struct scenario sc = {
        .name = name,
        .cfg = base,
        .schedule = sched,
        .states = states,
        .fit_stage = true,
        .each = add_deviation,
        .ctx = &dev,
    };
    struct scenario_result res;
    const struct sim_totals *t = &res.tot;
    int rc;

    if (spec != NULL)
        sc.driver = *spec;
    /* Drivers sample at 8 Hz; the schedule-follower takes the report's 1 s. */
    dev.dt = spec != NULL ? 1.0 / SIM_SAMPLE_HZ : base->schedule.time_step_s;
    sc.dt = dev.dt;
    rc = scenario_run(&sc, &res, why);
    scenario_result_free(&res);
    if (rc != 0)
        return rc;
    out->distance_km = t->distance_km;
    out->range_km = t->discharge_pct > 0.0 ? t->distance_km * 100.0 / t->discharge_pct : (double)NAN;
    out->rms_kmh = t->rms_deviation_kmh;
    out->sigma_kmh = sqrt(fmax(dev.sum2 / t->time_s - (dev.sum / t->time_s) * (dev.sum / t->time_s),
                               0.0));
    out->battery_kwh = t->battery_kwh;
    out->motor_kwh = t->motor_kwh;
    out->engine_kwh = t->engine_kwh;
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

/* Table VII's stage: the regulators' 8-bit one (sim_driver_states), and
 * every row of the table on it, a controller of the user's own too. */
#define T7_STATES 256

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

static int reduced_rows(const struct rows *rows, struct reduced *out, struct fail *why)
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
            || sim_lqr_table7(&g, SIM_LQR_CRUISE, &out->f[k][1]) != SIM_OK)
            return fail_add(why, 1, "",
                            "compare: LQR case %d on the reduced plant could not be integrated",
                            out->case_no[k]);
        out->n++;
    }
    return 0;
}

static void print_reduced_json(struct json *j, const struct reduced *r)
{
    json_array(j, "table7_reduced");
    for (int k = 0; k < r->n; k++) {
        for (int g = 0; g < 2; g++) {
            const struct sim_lqr_figures *f = &r->f[k][g];

            json_object(j, NULL);
            json_string(j, "driver", "lqr");
            json_integer(j, "case", r->case_no[k]);
            json_string(j, "segment", g == 0 ? "urban" : "cruise");
            json_string(j, "plant", "reduced");
            json_number(j, "rms_kmh", f->rms_kmh);
            json_number(j, "effort_v2s", f->effort_v2s);
            json_number(j, "abs_u_vs", f->abs_u_vs);
            json_number(j, "peak_control_v", f->peak_control_v);
            json_number(j, "report_rms_kmh", report_rms(r->case_no[k], g));
            json_end_object(j);
        }
    }
    json_end_array(j);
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

static int take_own(void *ctx, int id, const char *value, struct fail *why)
{
    bool *json = ctx;

    (void)id;
    (void)value;
    (void)why;
    *json = true;
    return 0;
}

/* The comparisons as computed, for printing. */
struct tables {
    const char *deck;
    bool hybrid;                     /* the deck's hybrid engine rode along, not engaged */
    struct rows rows;
    struct outcome t4[MAX_ROWS][3], t7[MAX_ROWS][2];
    struct reduced reduced;
};

/* The schedules the comparisons run over: the FUDS, its first five
 * minutes, and five minutes of cruise at 88 km/h from rest. */
struct segments {
    struct sim_schedule *udds, *urban, *cruise;
};

static int make_segments(const struct sim_config *cfg, struct segments *sg, struct fail *why)
{
    struct sim_schedule_ref ref = cfg->schedule;
    struct sim_diags diags = { .file = "compare" };

    memset(sg, 0, sizeof *sg);
    ref.cycle = SIM_CYCLE_UDDS;
    if (sim_schedule_make(&ref, cfg->program.compat, &sg->udds, &diags) != SIM_OK)
        return fail_diags(why, &diags);
    ref.cycle = SIM_CYCLE_CRUISE;
    ref.cruise_kmh = 88.0;
    ref.cruise_s = 300.0;
    ref.cruise_ramp_kmh_s = 3.0;
    sg->urban = segment(sg->udds, 300.0);
    if (sg->urban == NULL)
        return fail_add(why, 1, "", "out of memory");
    if (sim_schedule_make(&ref, cfg->program.compat, &sg->cruise, &diags) != SIM_OK)
        return fail_diags(why, &diags);
    return 0;
}

static void free_segments(struct segments *sg)
{
    sim_schedule_free(sg->udds);
    sim_schedule_free(sg->urban);
    sim_schedule_free(sg->cruise);
}

/* Table IV: each row's class on each stage over the FUDS. */
static int run_table4(const struct sim_config *deck, const char *name, const struct segments *sg,
                      struct tables *t, struct fail *why)
{
    /* Table IV compares the stages on the electric drive.  A hybrid engine
     * stays aboard (its mass counts) but is never engaged: it helps only at a
     * stage's top state, which a coarse stage reaches far more often, so its
     * fuel would pay for the coarse stages' climbs and the range would no
     * longer compare the stages.  (Table VII's cases share one stage.) */
    struct sim_config electric = *deck;

    electric.hybrid.engage_kmh = HUGE_VAL;
    for (int f = 0; f < t->rows.n4; f++) {
        for (int k = 0; k < 3; k++) {
            struct sim_driver_spec spec = t->rows.t4[f];
            int rc;

            if (spec.cls != NULL && spec.cls->arg == NULL)
                spec.variant = sim_driver_variant_for(spec.cls, states_of[k]);
            rc = run_one(name, &electric, sg->udds, states_of[k], spec.cls != NULL ? &spec : NULL,
                         &t->t4[f][k], why);
            if (rc != 0)
                return rc;
        }
    }
    return 0;
}

/* Table VII: each regulator row on the urban segment and the cruise, all on
 * the stage its heading names: a controller that takes the stage it is
 * given would otherwise work the deck's own, and be compared unfairly. */
static int run_table7(const struct sim_config *deck, const char *name, const struct segments *sg,
                      struct tables *t, struct fail *why)
{
    for (int c = 0; c < t->rows.n7; c++) {
        int rc = run_one(name, deck, sg->urban, T7_STATES, &t->rows.t7[c], &t->t7[c][0], why);

        if (rc == 0)
            rc = run_one(name, deck, sg->cruise, T7_STATES, &t->rows.t7[c], &t->t7[c][1], why);
        if (rc != 0)
            return rc;
    }
    return 0;
}

/* Both tables for the deck of setup (and the user's controller's rows). */
static int compute(const struct run_setup *setup, struct tables *t, struct fail *why)
{
    struct sim_config deck = setup->deck.cfg;
    struct segments sg;
    int rc;

    /* The comparisons are the report's: over the FUDS, once. */
    deck.schedule.repeat = 1;
    deck.schedule.time_step_s = 1.0;
    t->deck = setup->deck.name;
    t->hybrid = deck.hybrid.present;
    find_rows(&t->rows, &setup->driver);
    rc = make_segments(&deck, &sg, why);
    if (rc == 0)
        rc = run_table4(&deck, setup->deck.name, &sg, t, why);
    if (rc == 0)
        rc = run_table7(&deck, setup->deck.name, &sg, t, why);
    if (rc == 0)
        rc = reduced_rows(&t->rows, &t->reduced, why);
    free_segments(&sg);
    return rc;
}

static void print_json(const struct tables *t)
{
    const struct outcome *op = &t->t4[0][0];
    struct json j;

    json_start(&j, stdout);
    json_object(&j, NULL);
    json_array(&j, "table4");
    for (int f = 0; f < t->rows.n4; f++) {
        for (int k = 0; k < 3; k++) {
            const struct outcome *o = &t->t4[f][k];

            json_object(&j, NULL);
            json_string(&j, "driver", row_name(&t->rows.t4[f]));
            json_integer(&j, "states", states_of[k]);
            json_number(&j, "range_km", o->range_km);
            json_number(&j, "range_change_pct", change_pct(o->range_km, op->range_km));
            json_number(&j, "sigma_kmh", o->sigma_kmh);
            json_number(&j, "battery_kwh", o->battery_kwh);
            json_number(&j, "motor_kwh", o->motor_kwh);
            json_number(&j, "engine_kwh", o->engine_kwh);
            json_number(&j, "distance_km", o->distance_km);
            json_number(&j, "motor_km_per_kwh", motor_km_per_kwh(o));
            json_number(&j, "motor_change_pct",
                        change_pct(motor_km_per_kwh(o), motor_km_per_kwh(op)));
            json_end_object(&j);
        }
    }
    json_end_array(&j);
    json_array(&j, "table7");
    for (int c = 0; c < t->rows.n7; c++) {
        for (int g = 0; g < 2; g++) {
            const struct sim_driver_spec *r7 = &t->rows.t7[c];

            json_object(&j, NULL);
            json_string(&j, "driver", row_name(r7));
            if (r7->cls->variant_word != NULL)
                json_integer(&j, r7->cls->variant_word, r7->variant);
            json_string(&j, "segment", g == 0 ? "urban" : "cruise");
            json_integer(&j, "states", T7_STATES);
            json_number(&j, "energy_kwh", t->t7[c][g].battery_kwh);
            json_number(&j, "rms_kmh", t->t7[c][g].rms_kmh);
            json_end_object(&j);
        }
    }
    json_end_array(&j);
    print_reduced_json(&j, &t->reduced);
    json_end_object(&j);
    printf("\n");
}

/* Table IV as the report sets it out: range and its change, the spread
 * of the speed; then on the motor's energy. */
static void print_table4(const struct tables *t, int w)
{
    const struct outcome *op = &t->t4[0][0];

    printf("%s: who drives, as the report's Table IV compares it (FUDS)\n\n", t->deck);
    printf("%-*s %28s %28s %28s\n", w, "", "3 states", "6 states", "256 states");
    printf("%-*s", w, "");
    for (int k = 0; k < 3; k++)
        printf(" %9s %9s %8s", "range km", "change %", "sigma");
    printf("\n");
    for (int f = 0; f < t->rows.n4; f++) {
        printf("%-*s", w, row_name(&t->rows.t4[f]));
        for (int k = 0; k < 3; k++)
            printf(" %9s %9s %8.2f", cell(t->t4[f][k].range_km, 1, false),
                   cell(change_pct(t->t4[f][k].range_km, op->range_km), 1, true),
                   t->t4[f][k].sigma_kmh);
        printf("\n");
    }
    printf("\non the report's basis, the motor's output energy:\n");
    printf("%-*s", w, "");
    for (int k = 0; k < 3; k++)
        printf(" %9s %9s%s", "km/kWh", "change %", k < 2 ? "         " : "\n");
    for (int f = 0; f < t->rows.n4; f++) {
        printf("%-*s", w, row_name(&t->rows.t4[f]));
        for (int k = 0; k < 3; k++)
            printf(" %9s %9s%s", cell(motor_km_per_kwh(&t->t4[f][k]), 2, false),
                   cell(change_pct(motor_km_per_kwh(&t->t4[f][k]), motor_km_per_kwh(op)), 1,
                        true),
                   k < 2 ? "         " : "\n");
    }
    printf("\nrange: distance per discharge, to 100 %%; change against the operator on 3 "
           "states; sigma: spread of the speed about the schedule, km/h\n");
    printf("operator and micro at 8 Hz on their stage (micro types 1, 2, 3); schedule: the "
           "backward-facing run\n");
    if (t->hybrid)
        printf("the hybrid engine rides along but is not engaged: the stages are compared "
               "on the electric drive\n");
    printf("\n");
}

/* Table VII's shape in the full vehicle, then on the reduced plant. */
static void print_table7(const struct tables *t, int w)
{
    printf("the LQR cases in the full vehicle, Table VII's shape (%d states)\n\n", T7_STATES);
    printf("%-*s %6s %24s %24s\n", w, "", "", "urban, first 5 minutes",
           "cruise at 88 km/h, 5 min");
    printf("%-*s %6s %12s %11s %12s %11s\n", w, "case", "states", "energy kWh", "rms km/h",
           "energy kWh", "rms km/h");
    for (int c = 0; c < t->rows.n7; c++) {
        char label[64];

        if (t->rows.t7[c].cls->arg == NULL)
            snprintf(label, sizeof label, "%d", t->rows.t7[c].variant);
        else
            snprintf(label, sizeof label, "%s", row_name(&t->rows.t7[c]));
        printf("%-*s %6d %12.4f %11.2f %12.4f %11.2f\n", w, label, T7_STATES,
               t->t7[c][0].battery_kwh, t->t7[c][0].rms_kmh, t->t7[c][1].battery_kwh,
               t->t7[c][1].rms_kmh);
    }
    print_reduced_text(&t->reduced, w);
}

static void print_text(const struct tables *t)
{
    /* The rows' names, in a column as wide as the longest. */
    int w = 10;

    for (int f = 0; f < t->rows.n4; f++) {
        int n = (int)strlen(row_name(&t->rows.t4[f])) + 1;

        w = n > w ? n : w;
    }
    print_table4(t, w);
    print_table7(t, w);
}

static int cmd_compare_exec(int argc, char **argv)
{
    struct run_options opts;
    struct run_setup setup;
    struct tables *t;
    struct fail why;
    bool json = false;
    const struct option_group groups[] = {
        { setup_deck_options, setup_take, &opts },
        { setup_driver_options, setup_take, &opts },
        { compare_options, take_own, &json },
    };
    int rc;

    memset(&opts, 0, sizeof opts);
    fail_clear(&why);
    rc = parse_run("compare", USAGE, argc, argv, groups, sizeof groups / sizeof groups[0], &opts);
    if (rc != 0)
        return rc == OPTIONS_HELP ? 0 : rc;
    if (opts.driver.cls != NULL && opts.driver.cls->arg == NULL)
        return parse_usage_error("compare", USAGE,
                                 "--controller adds a controller of your own (lua:FILE or "
                                 "exec:COMMAND); the built-in ones are all compared");
    /* Each row's stage is fitted as it runs; the deck keeps its own. */
    opts.session_stages = true;
    rc = setup_load(&opts, &setup, &why);
    if (rc != 0)
        return say_fail(&why);
    t = calloc(1, sizeof *t);
    rc = t == NULL ? fail_add(&why, 1, "", "out of memory") : compute(&setup, t, &why);
    if (rc == 0 && json)
        print_json(t);
    else if (rc == 0)
        print_text(t);
    if (rc != 0) {
        /* What failed, in compare; a run that could not be made names its deck. */
        fail_preface(&why, "compare: ");
        if (rc == 1)
            fail_add(&why, 1, "", "compare: %s: a run could not be made", setup.deck.name);
        say_fail(&why);
    }
    free(t);
    setup_free(&setup);
    return rc;
}

const struct cmd_entry cmd_compare_entry = {
    "compare", USAGE, "who drives: the report's Tables IV and VII", cmd_compare_exec,
};
