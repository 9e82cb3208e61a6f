/* cmd_lqr.c - `evsim lqr`: the report's optimal regulators (Table V, VI) and their responses (Fig 23, 24). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "app.h"

static int usage_error(const char *what)
{
    cli_error("lqr: %s\nusage: evsim lqr [--case N | --q11 X --q22 Y --r Z] [--json] "
              "[--step | --hill] [--dt SECONDS] [--duration SECONDS]",
              what);
    return EXIT_BAD_INPUT;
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

static void print_json(const struct sim_lqr *g)
{
    printf("{\"case\": ");
    if (g->case_no > 0)
        printf("%d, ", g->case_no);
    else
        printf("null, ");
    report_json_number(stdout, "q11", g->q11, true);
    report_json_number(stdout, "q22", g->q22, true);
    report_json_number(stdout, "r", g->r, true);
    printf("\"k1\": %.10g, \"k2\": %.10g, \"k3\": %.10g, \"feedback\": [%.10g, %.10g], "
           "\"eigenvalues\": [{\"re\": %.10g, \"im\": %.10g}, {\"re\": %.10g, \"im\": %.10g}], "
           "\"residual\": %.3g}",
           g->k1, g->k2, g->k3, g->kx1, g->kx2, g->eig_re[0], g->eig_im[0], g->eig_re[1],
           g->eig_im[1], g->residual);
}

static void print_sample(void *ctx, const struct sim_lqr_sample *s)
{
    (void)ctx;
    printf("%8.3f %10.4f %10.4f %10.4f %10.4f\n", s->t_s, s->motor_v, s->speed_kmh, s->control_v,
           s->disturbance);
}

static int cmd_lqr_exec(int argc, char **argv)
{
    int case_no = 0, test = -1;
    double q11 = NAN, q22 = NAN, r = NAN, dt = 0.05, duration = 20.0, v;
    bool json = false;
    struct sim_lqr g;
    enum sim_status st;

    for (int i = 1; i < argc; i++) {
        const char *o = argv[i];
        bool takes = strcmp(o, "--case") == 0 || strcmp(o, "--q11") == 0
                     || strcmp(o, "--q22") == 0 || strcmp(o, "--r") == 0
                     || strcmp(o, "--dt") == 0 || strcmp(o, "--duration") == 0;

        if (takes) {
            char what[96];

            if (i + 1 >= argc || !cli_number(argv[i + 1], &v)) {
                snprintf(what, sizeof what, "%s needs a number", o);
                return usage_error(what);
            }
            i++;
            if (strcmp(o, "--case") == 0) {
                if (v != floor(v) || v < 1 || v > 8)
                    return usage_error("--case takes 1 to 8 (Table V's seven and the operator's 8)");
                case_no = (int)v;
            } else if (strcmp(o, "--q11") == 0) {
                q11 = v;
            } else if (strcmp(o, "--q22") == 0) {
                q22 = v;
            } else if (strcmp(o, "--r") == 0) {
                r = v;
            } else if (strcmp(o, "--dt") == 0) {
                if (!(v >= 1e-4 && v <= 10.0))
                    return usage_error("--dt takes 0.0001 to 10 seconds");
                dt = v;
            } else {
                if (!(v > 0.0 && v <= 3600.0))
                    return usage_error("--duration takes up to 3600 seconds");
                duration = v;
            }
        } else if (strcmp(o, "--json") == 0) {
            json = true;
        } else if (strcmp(o, "--step") == 0) {
            test = SIM_LQR_STEP;
        } else if (strcmp(o, "--hill") == 0) {
            test = SIM_LQR_HILL;
        } else {
            char what[96];

            snprintf(what, sizeof what, "unknown option '%s'", o);
            return usage_error(what);
        }
    }
    if (!isnan(q11) || !isnan(q22) || !isnan(r)) {
        if (case_no != 0)
            return usage_error("give --case or the weights, not both");
        if (isnan(q11) || isnan(q22) || isnan(r))
            return usage_error("weights of one's own need all of --q11, --q22 and --r");
        st = sim_lqr_weights(q11, q22, r, &g);
        if (st == SIM_EDECK)
            return usage_error("the weights need q11 >= 0, q22 >= 0 and r > 0");
        if (st != SIM_OK) {
            cli_error("lqr: no stabilising Riccati solution for these weights");
            return 1;
        }
    } else if (case_no != 0) {
        if (sim_lqr_case(case_no, &g) != SIM_OK) {
            cli_error("lqr: case %d could not be solved", case_no);
            return 1;
        }
    } else if (test >= 0) {
        return usage_error("--step and --hill need a --case or weights");
    } else {
        /* All eight cases: Table VI's shape. */
        if (json)
            printf("[");
        else
            print_text_header();
        for (int c = 1; c <= 8; c++) {
            if (sim_lqr_case(c, &g) != SIM_OK) {
                cli_error("lqr: case %d could not be solved", c);
                return 1;
            }
            if (json) {
                print_json(&g);
                printf(c < 8 ? ", " : "]\n");
            } else {
                print_text(&g);
            }
        }
        return 0;
    }
    if (test >= 0) {
        printf("# %s response of the reduced-order plant (Eq 60-64), ", test == SIM_LQR_STEP
                                                                           ? "set-point step"
                                                                           : "hill");
        if (g.case_no > 0)
            printf("case %d\n", g.case_no);
        else
            printf("q11 %g q22 %g r %g\n", g.q11, g.q22, g.r);
        printf("# %6s %10s %10s %10s %10s\n", "t_s", "motor_v", "speed_kmh", "control_v",
               "disturbance");
        st = sim_lqr_response(&g, (enum sim_lqr_test)test, dt, duration, print_sample, NULL);
        if (st != SIM_OK) {
            cli_error("lqr: the response could not be integrated");
            return 1;
        }
        return 0;
    }
    if (json) {
        print_json(&g);
        printf("\n");
    } else {
        print_text_header();
        print_text(&g);
    }
    return 0;
}

const struct cmd_entry cmd_lqr_entry = {
    "lqr", "[OPTIONS]", "the report's LQR regulators: gains, eigenvalues, responses", cmd_lqr_exec,
};
