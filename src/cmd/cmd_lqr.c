/* cmd_lqr.c - `evsim lqr`: the report's optimal regulators (Table V, VI), their responses
 * (Fig 23, 24) and Table VII's figures, all on the reduced-order plant. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cmd.h"
#include "fail.h"
#include "json.h"
#include "options.h"
#include "parse.h"
#include "report.h"
#include "say.h"
#include "sim.h"

#define USAGE \
    "[--case N | --q11 X --q22 Y --r Z] [--json] [--step | --hill | --segment urban|cruise] " \
    "[OPTIONS]"

static int usage_error(const char *what)
{
    return parse_usage_error("lqr", USAGE, what);
}

/* What the options ask for. */
struct lqr_args {
    int case_no, test, segment;
    double q11, q22, r, dt, duration;
    bool json;
};

enum lqr_opt {
    OPT_CASE, OPT_Q11, OPT_Q22, OPT_R, OPT_DT, OPT_DURATION, OPT_JSON, OPT_STEP, OPT_HILL,
    OPT_SEGMENT
};

/* Table VII's two segments (report ch. V). */
enum { SEGMENT_NONE = -1, SEGMENT_URBAN, SEGMENT_CRUISE };

static const char *const segment_names[] = { "urban", "cruise" };

static const struct option_def lqr_options[] = {
    { "case", "N", "Table V's case 1-7, or 8 (the operator as a gain)", OPT_CASE, NULL },
    { "q11", "X", "a weight of one's own on the motor voltage (Eq 63)", OPT_Q11, NULL },
    { "q22", "Y", "... on the speed", OPT_Q22, NULL },
    { "r", "Z", "... on the control", OPT_R, NULL },
    { "json", NULL, "the gains and eigenvalues as JSON", OPT_JSON, NULL },
    { "step", NULL, "the reduced plant's response to a set-point step to 40 km/h (Fig 23)",
      OPT_STEP, NULL },
    { "hill", NULL, "its response at 40 km/h to a 3 % hill from 2 to 12 s (Fig 24)", OPT_HILL,
      NULL },
    { "segment", "NAME",
      "Table VII's figures for the reduced plant from rest: urban (the FUDS's first 300 s) "
      "or cruise (88 km/h for 300 s)",
      OPT_SEGMENT, NULL },
    { "dt", "SECONDS", "the response's sampling, 0.0001 to 10 s (0.05)", OPT_DT, NULL },
    { "duration", "SECONDS", "the response's length, up to 3600 s (20)", OPT_DURATION, NULL },
    { NULL, NULL, NULL, 0, NULL },
};

/* A mistake in an option's value, with the usage. */
static int usage_fail(struct fail *why, const char *what)
{
    return options_usage_fail(why, "lqr", USAGE, what);
}

/* --NAME's value (option id) as a number into *v. */
static int number_of(int id, const char *value, double *v, struct fail *why)
{
    const struct option_def *d = lqr_options;
    char what[96];

    if (cli_number(value, v))
        return 0;
    while (d->id != id)
        d++;
    snprintf(what, sizeof what, "--%s needs a number", d->name);
    return usage_fail(why, what);
}

static int take_segment(struct lqr_args *a, const char *value, struct fail *why)
{
    char what[96];

    for (int i = 0; i < 2; i++) {
        if (strcmp(value, segment_names[i]) == 0) {
            a->segment = i;
            return 0;
        }
    }
    snprintf(what, sizeof what, "--segment takes urban or cruise, not '%.40s'", value);
    return usage_fail(why, what);
}

static int take_arg(void *ctx, int id, const char *value, struct fail *why)
{
    struct lqr_args *a = ctx;
    double v = 0.0;

    switch ((enum lqr_opt)id) {
    case OPT_JSON:
        a->json = true;
        return 0;
    case OPT_STEP:
        a->test = SIM_LQR_STEP;
        return 0;
    case OPT_HILL:
        a->test = SIM_LQR_HILL;
        return 0;
    case OPT_SEGMENT:
        return take_segment(a, value, why);
    case OPT_CASE:
        if (number_of(id, value, &v, why) != 0)
            return EXIT_BAD_INPUT;
        if (v != floor(v) || v < 1 || v > 8)
            return usage_fail(why, "--case takes 1 to 8 (Table V's seven and the operator's 8)");
        a->case_no = (int)v;
        return 0;
    case OPT_Q11:
        return number_of(id, value, &a->q11, why);
    case OPT_Q22:
        return number_of(id, value, &a->q22, why);
    case OPT_R:
        return number_of(id, value, &a->r, why);
    case OPT_DT:
        if (number_of(id, value, &v, why) != 0)
            return EXIT_BAD_INPUT;
        if (!(v >= 1e-4 && v <= 10.0))
            return usage_fail(why, "--dt takes 0.0001 to 10 seconds");
        a->dt = v;
        return 0;
    case OPT_DURATION:
        if (number_of(id, value, &v, why) != 0)
            return EXIT_BAD_INPUT;
        if (!(v > 0.0 && v <= 3600.0))
            return usage_fail(why, "--duration takes up to 3600 seconds");
        a->duration = v;
        return 0;
    }
    return 0;
}

static void print_eigenvalue(FILE *f, double re, double im)
{
    if (im == 0.0)
        fprintf(f, "%.2f", re);
    else
        fprintf(f, "%.2f %s j%.2f", re, im < 0.0 ? "-" : "+", fabs(im));
}

static void print_text_header(void)
{
    printf("%4s %6s %6s %6s %9s %9s %9s   %s\n", "case", "q11", "q22", "r", "K1*", "K2*", "K3*",
           "closed-loop eigenvalues");
}

static void print_text(const struct sim_lqr *g)
{
    if (g->case_no == 8)
        printf("%4d %6s %6s %6s", g->case_no, "-", "-", "-");
    else if (g->case_no == 0)
        printf("%4s %6g %6g %6g", "-", g->q11, g->q22, g->r);
    else
        printf("%4d %6g %6g %6g", g->case_no, g->q11, g->q22, g->r);
    printf(" %9.4f %9.4f %9.3f   ", g->k1, g->k2, g->k3);
    print_eigenvalue(stdout, g->eig_re[0], g->eig_im[0]);
    printf(", ");
    print_eigenvalue(stdout, g->eig_re[1], g->eig_im[1]);
    printf("\n");
}

/* The regulator's case (null for weights of one's own), as a member. */
static void json_case(struct json *j, const struct sim_lqr *g)
{
    if (g->case_no > 0)
        json_integer(j, "case", g->case_no);
    else
        json_null(j, "case");
}

static void print_json(const struct sim_lqr *g)
{
    struct json j;

    json_start(&j, stdout);
    json_object(&j, NULL);
    json_case(&j, g);
    json_number(&j, "q11", g->q11);
    json_number(&j, "q22", g->q22);
    json_number(&j, "r", g->r);
    json_number(&j, "k1", g->k1);
    json_number(&j, "k2", g->k2);
    json_number(&j, "k3", g->k3);
    json_array(&j, "feedback");
    json_number(&j, NULL, g->kx1);
    json_number(&j, NULL, g->kx2);
    json_end_array(&j);
    json_array(&j, "eigenvalues");
    for (int i = 0; i < 2; i++) {
        json_object(&j, NULL);
        json_number(&j, "re", g->eig_re[i]);
        json_number(&j, "im", g->eig_im[i]);
        json_end_object(&j);
    }
    json_end_array(&j);
    json_number_digits(&j, "residual", g->residual, 3);
    json_end_object(&j);
}

static void print_sample(void *ctx, const struct sim_lqr_sample *s)
{
    (void)ctx;
    printf("%8.3f %10.4f %10.4f %10.4f %10.4f\n", s->t_s, s->motor_v, s->speed_kmh, s->control_v,
           s->disturbance);
}

/* Table VII's figures for one regulator on the reduced plant (sim_lqr_table7:
 * u unclamped, Eq 60 being linear; why, in docs/controllers.md). */
static int print_segment(const struct sim_lqr *g, int segment, bool json)
{
    struct sim_lqr_figures f;

    if (sim_lqr_table7(g, segment == SEGMENT_URBAN ? SIM_LQR_URBAN : SIM_LQR_CRUISE, &f)
        != SIM_OK) {
        say_error("lqr: the %s segment could not be integrated", segment_names[segment]);
        return 1;
    }
    if (json) {
        struct json j;

        json_start(&j, stdout);
        json_object(&j, NULL);
        json_case(&j, g);
        if (g->case_no <= 0) {
            json_number(&j, "q11", g->q11);
            json_number(&j, "q22", g->q22);
            json_number(&j, "r", g->r);
        }
        json_string(&j, "segment", segment_names[segment]);
        json_string(&j, "plant", "reduced");
        json_number_digits(&j, "seconds", f.seconds, 6);
        json_number(&j, "rms_kmh", f.rms_kmh);
        json_number(&j, "effort_v2s", f.effort_v2s);
        json_number(&j, "abs_u_vs", f.abs_u_vs);
        json_number(&j, "peak_control_v", f.peak_control_v);
        json_number(&j, "peak_motor_v", f.peak_motor_v);
        json_end_object(&j);
        printf("\n");
        return 0;
    }
    printf("# Table VII on the reduced-order plant (Eq 60-64), from rest, u unclamped: ");
    if (g->case_no > 0)
        printf("case %d, ", g->case_no);
    else
        printf("q11 %g q22 %g r %g, ", g->q11, g->q22, g->r);
    if (segment == SEGMENT_URBAN)
        printf("urban (the FUDS's first %g s)\n", f.seconds);
    else
        printf("cruise (%g km/h for %g s)\n", SIM_LQR_CRUISE_KMH, f.seconds);
    printf("rms_kmh         %.4f   RMS of speed - set point\n", f.rms_kmh);
    printf("effort_v2s      %.4f   integral of (u - V_cs)^2 dt, V_cs = v_as / 7.56\n",
           f.effort_v2s);
    printf("abs_u_vs        %.4f   integral of |u| dt\n", f.abs_u_vs);
    printf("peak_control_v  %.4f   largest |u|\n", f.peak_control_v);
    printf("peak_motor_v    %.4f   largest |x1|\n", f.peak_motor_v);
    return 0;
}

static int cmd_lqr_exec(int argc, char **argv)
{
    struct lqr_args a = {
        .case_no = 0, .test = -1, .segment = SEGMENT_NONE,
        .q11 = (double)NAN, .q22 = (double)NAN, .r = (double)NAN,
        .dt = 0.05, .duration = 20.0, .json = false,
    };
    const struct option_group groups[] = { { lqr_options, take_arg, &a } };
    struct sim_lqr g;
    enum sim_status st;
    int rc, first;

    rc = parse_options("lqr", USAGE, argc, argv, groups, 1, &first);
    if (rc != 0)
        return rc == OPTIONS_HELP ? 0 : rc;
    if (first < argc) {
        char what[160];

        snprintf(what, sizeof what, "'%s': lqr takes no deck, only options", argv[first]);
        return usage_error(what);
    }
    if (!isnan(a.q11) || !isnan(a.q22) || !isnan(a.r)) {
        if (a.case_no != 0)
            return usage_error("give --case or the weights, not both");
        if (isnan(a.q11) || isnan(a.q22) || isnan(a.r))
            return usage_error("weights of one's own need all of --q11, --q22 and --r");
        st = sim_lqr_weights(a.q11, a.q22, a.r, &g);
        if (st == SIM_EDECK)
            return usage_error("the weights need q11 >= 0, q22 >= 0 and r > 0");
        if (st != SIM_OK) {
            say_error("lqr: no stabilising Riccati solution for these weights");
            return 1;
        }
    } else if (a.case_no != 0) {
        if (sim_lqr_case(a.case_no, &g) != SIM_OK) {
            say_error("lqr: case %d could not be solved", a.case_no);
            return 1;
        }
    } else if (a.test >= 0 || a.segment != SEGMENT_NONE) {
        return usage_error("--step, --hill and --segment need a --case or weights");
    } else {
        /* All eight cases: Table VI's shape. */
        if (a.json)
            printf("[");
        else
            print_text_header();
        for (int c = 1; c <= 8; c++) {
            if (sim_lqr_case(c, &g) != SIM_OK) {
                say_error("lqr: case %d could not be solved", c);
                return 1;
            }
            if (a.json) {
                print_json(&g);
                printf(c < 8 ? ", " : "]\n");
            } else {
                print_text(&g);
            }
        }
        return 0;
    }
    if (a.segment != SEGMENT_NONE) {
        if (a.test >= 0)
            return usage_error("give one of --step, --hill and --segment");
        return print_segment(&g, a.segment, a.json);
    }
    if (a.test >= 0) {
        printf("# %s response of the reduced-order plant (Eq 60-64), ",
               a.test == SIM_LQR_STEP ? "set-point step" : "hill");
        if (g.case_no > 0)
            printf("case %d\n", g.case_no);
        else
            printf("q11 %g q22 %g r %g\n", g.q11, g.q22, g.r);
        printf("# %6s %10s %10s %10s %10s\n", "t_s", "motor_v", "speed_kmh", "control_v",
               "disturbance");
        st = sim_lqr_response(&g, (enum sim_lqr_test)a.test, a.dt, a.duration, print_sample,
                              NULL);
        if (st != SIM_OK) {
            say_error("lqr: the response could not be integrated");
            return 1;
        }
        return 0;
    }
    if (a.json) {
        print_json(&g);
        printf("\n");
    } else {
        print_text_header();
        print_text(&g);
    }
    return 0;
}

const struct cmd_entry cmd_lqr_entry = {
    "lqr", USAGE, "the report's LQR regulators: gains, eigenvalues, responses", cmd_lqr_exec,
};
