/*
 * lqr_segment_ref.c - an independent simulation of Table VII on the
 * reduced-order plant, for tests/controllers_cli.sh to hold `evsim lqr
 * --segment` against.  It shares no code with evsim: its own Riccati
 * solution (the scalar equations, by bisection), its own reading of the
 * FUDS's table, Eq 60 under Eq 64 written out, classical RK4 at 0.25 ms and
 * the trapezoidal rule.  Prints "CASE SEGMENT RMS_KMH EFFORT_V2S ABS_U_VS"
 * for cases 1, 3 and 8 on both segments.
 *
 * usage: lqr_segment_ref UDDS.CSV
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SEGMENT_S 300
#define STEPS_PER_S 4000
#define CRUISE_KMH 88.0
#define KM_PER_MILE 1.609344

/* The set point, km/h, at each whole second 0-300 of the segment. */
static double urban[SEGMENT_S + 1];

static int read_udds(const char *path)
{
    FILE *f = fopen(path, "r");
    char line[128];
    int n = 0;

    if (f == NULL) {
        perror(path);
        return 1;
    }
    while (fgets(line, sizeof line, f) != NULL && n <= SEGMENT_S) {
        int s;
        double mph;

        if (sscanf(line, "%d,%lf", &s, &mph) != 2)
            continue;   /* the header */
        if (s != n) {
            fprintf(stderr, "%s: second %d out of order\n", path, s);
            fclose(f);
            return 1;
        }
        urban[n++] = mph * KM_PER_MILE;
    }
    fclose(f);
    return n == SEGMENT_S + 1 ? 0 : 1;
}

/* Eq 66 for b = [60 0], P = [[p1 p2] [p2 p3]]: -20 p1 + 1.26 p2 + q11 -
 * 3600 p1^2 / r = 0, -p3 + q22 - 3600 p2^2 / r = 0, and the off-diagonal
 * -10.5 p2 + 0.63 p3 - 3600 p1 p2 / r = 0 solved for p2 by bisection;
 * K = b'P / r. */
static void gains(double q11, double q22, double r, double *k1, double *k2)
{
    double lo = 0.0, hi = sqrt(q22 * r / 3600.0), p1 = 0.0, p2 = 0.0;

    for (int it = 0; it < 200; it++) {
        double p3;

        p2 = 0.5 * (lo + hi);
        p1 = (-20.0 + sqrt(400.0 + 4.0 * 3600.0 / r * (1.26 * p2 + q11))) / (2.0 * 3600.0 / r);
        p3 = q22 - 3600.0 * p2 * p2 / r;
        if (-10.5 * p2 + 0.63 * p3 - 3600.0 * p1 * p2 / r > 0.0)
            lo = p2;
        else
            hi = p2;
    }
    *k1 = 60.0 * p1 / r;
    *k2 = 60.0 * p2 / r;
}

static double set_point(int cruise, double t)
{
    int s = (int)floor(t);

    if (cruise)
        return CRUISE_KMH;
    if (s >= SEGMENT_S)
        return urban[SEGMENT_S];
    return urban[s] + (t - s) * (urban[s + 1] - urban[s]);
}

/* Eq 64 with Eq 67-68's set point at the plant's own steady ratios:
 * x_s = [v / 1.26, v], V_cs = v / 7.56. */
static double law(double k1, double k2, const double *x, double v)
{
    return -k1 * (x[0] - v / 1.26) - k2 * (x[1] - v) + v / 7.56;
}

static void rhs(double k1, double k2, int cruise, double t, const double *x, double *dx)
{
    double u = law(k1, k2, x, set_point(cruise, t));

    dx[0] = -10.0 * x[0] + 60.0 * u;
    dx[1] = 0.63 * x[0] - 0.5 * x[1];
}

static void integrands(double k1, double k2, int cruise, double t, const double *x, double *f)
{
    double v = set_point(cruise, t), u = law(k1, k2, x, v);

    f[0] = (x[1] - v) * (x[1] - v);
    f[1] = (u - v / 7.56) * (u - v / 7.56);
    f[2] = fabs(u);
}

static void run(int case_no, double k1, double k2, int cruise)
{
    const double h = 1.0 / STEPS_PER_S;
    const long steps = (long)SEGMENT_S * STEPS_PER_S;
    double x[2] = { 0.0, 0.0 }, sum[3] = { 0.0, 0.0, 0.0 }, f[3];

    integrands(k1, k2, cruise, 0.0, x, f);
    for (int j = 0; j < 3; j++)
        sum[j] += 0.5 * h * f[j];
    for (long i = 0; i < steps; i++) {
        double t = (double)i * h, a[2], b[2], c[2], d[2], y[2];

        rhs(k1, k2, cruise, t, x, a);
        for (int j = 0; j < 2; j++)
            y[j] = x[j] + 0.5 * h * a[j];
        rhs(k1, k2, cruise, t + 0.5 * h, y, b);
        for (int j = 0; j < 2; j++)
            y[j] = x[j] + 0.5 * h * b[j];
        rhs(k1, k2, cruise, t + 0.5 * h, y, c);
        for (int j = 0; j < 2; j++)
            y[j] = x[j] + h * c[j];
        rhs(k1, k2, cruise, t + h, y, d);
        for (int j = 0; j < 2; j++)
            x[j] += h / 6.0 * (a[j] + 2.0 * b[j] + 2.0 * c[j] + d[j]);
        integrands(k1, k2, cruise, (double)(i + 1) * h, x, f);
        for (int j = 0; j < 3; j++)
            sum[j] += (i + 1 == steps ? 0.5 : 1.0) * h * f[j];
    }
    printf("%d %s %.8g %.8g %.8g\n", case_no, cruise ? "cruise" : "urban",
           sqrt(sum[0] / SEGMENT_S), sum[1], sum[2]);
}

int main(int argc, char **argv)
{
    /* Table V's cases 1 (1, 1, 1) and 3 (1, 100, 1); case 8 the operator as
     * a gain of 1 on the speed error. */
    double k[3][2];

    if (argc != 2) {
        fprintf(stderr, "usage: lqr_segment_ref UDDS.CSV\n");
        return 2;
    }
    if (read_udds(argv[1]) != 0)
        return 1;
    gains(1.0, 1.0, 1.0, &k[0][0], &k[0][1]);
    gains(1.0, 100.0, 1.0, &k[1][0], &k[1][1]);
    k[2][0] = 0.0;
    k[2][1] = 1.0;
    for (int cruise = 0; cruise < 2; cruise++) {
        run(1, k[0][0], k[0][1], cruise);
        run(3, k[1][0], k[1][1], cruise);
        run(8, k[2][0], k[2][1], cruise);
    }
    return 0;
}
