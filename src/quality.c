/*
 * quality.c - drive quality (SPEC §14): the dynamometer's speed tolerance
 * band (40 CFR 86.115, 600.109) and the SAE J2951 ratings.
 */
#include <math.h>
#include <stdlib.h>

#include "sim.h"

#define J2951_HZ 10.0
#define J2951_DT (1.0 / J2951_HZ)
#define J2951_STOP_MS 0.03          /* speeds at or below this are rest */
#define J2951_MASS_FACTOR 1.015     /* effective mass over test mass */
#define TOLERANCE_SHORT_S 2.0       /* excursions shorter than this are tolerated */

void sim_tolerance_band(const double *t, const double *target_kmh, size_t n, size_t i,
                        double *lower, double *upper)
{
    double hi = target_kmh[i], lo = target_kmh[i];

    for (size_t k = i; k-- > 0 && t[k] >= t[i] - SIM_TOLERANCE_WINDOW_S - 1e-9;) {
        hi = fmax(hi, target_kmh[k]);
        lo = fmin(lo, target_kmh[k]);
    }
    for (size_t k = i + 1; k < n && t[k] <= t[i] + SIM_TOLERANCE_WINDOW_S + 1e-9; k++) {
        hi = fmax(hi, target_kmh[k]);
        lo = fmin(lo, target_kmh[k]);
    }
    *upper = hi + SIM_TOLERANCE_KMH;
    *lower = fmax(lo - SIM_TOLERANCE_KMH, 0.0);
}

/* The samples in the band's window about sample i: t[i] - 1 s to t[i] + 1 s
 * (times do not decrease, so the window is a run of samples). */
static bool before_window(const double *t, size_t k, size_t i)
{
    return t[k] < t[i] - SIM_TOLERANCE_WINDOW_S - 1e-9;
}

static bool in_window_ahead(const double *t, size_t k, size_t i)
{
    return t[k] <= t[i] + SIM_TOLERANCE_WINDOW_S + 1e-9;
}

/* The most samples any window holds: what a queue over it needs. */
static size_t widest_window(const double *t, size_t n)
{
    size_t most = 1, lo = 0, hi = 0;

    for (size_t i = 0; i < n; i++) {
        while (before_window(t, lo, i))
            lo++;
        while (hi < n && in_window_ahead(t, hi, i))
            hi++;
        if (hi - lo > most)
            most = hi - lo;
    }
    return most;
}

/* A monotone queue of sample indices in a ring: the window's highest (or,
 * lowest) target at its head, each sample in and out once. */
struct extreme {
    size_t *ring, cap, head, len;
    int sign;                        /* +1 the highest, -1 the lowest */
};

static void extreme_push(struct extreme *q, const double *v, size_t k)
{
    /* Samples the new one outdoes can never be the extreme again. */
    while (q->len > 0 && q->sign * v[q->ring[(q->head + q->len - 1) % q->cap]] <= q->sign * v[k])
        q->len--;
    q->ring[(q->head + q->len) % q->cap] = k;
    q->len++;
}

static void extreme_drop_before(struct extreme *q, const double *t, size_t i)
{
    while (q->len > 0 && before_window(t, q->ring[q->head], i)) {
        q->head = (q->head + 1) % q->cap;
        q->len--;
    }
}

/* SPEC §14: the band's edges at every sample in turn, to each(): 3.2 km/h
 * outside the highest and lowest target within 1 s.  The cost grows with
 * the samples, not with the samples times those a window holds (2,000 at a
 * 1 ms step).  False if memory is short. */
static bool each_band(const double *t, const double *target, size_t n,
                      void (*each)(void *ctx, size_t i, double lo, double hi), void *ctx)
{
    size_t cap = widest_window(t, n) + 1, ahead = 0;
    struct extreme hi = { malloc(cap * sizeof(size_t)), cap, 0, 0, +1 };
    struct extreme lo = { malloc(cap * sizeof(size_t)), cap, 0, 0, -1 };

    if (hi.ring == NULL || lo.ring == NULL) {
        free(hi.ring);
        free(lo.ring);
        return false;
    }
    for (size_t i = 0; i < n; i++) {
        /* Out with the samples behind the window first: the queues then
         * never hold more than a window. */
        extreme_drop_before(&hi, t, i);
        extreme_drop_before(&lo, t, i);
        for (; ahead < n && in_window_ahead(t, ahead, i); ahead++) {
            extreme_push(&hi, target, ahead);
            extreme_push(&lo, target, ahead);
        }
        each(ctx, i, fmax(target[lo.ring[lo.head]] - SIM_TOLERANCE_KMH, 0.0),
             target[hi.ring[hi.head]] + SIM_TOLERANCE_KMH);
    }
    free(hi.ring);
    free(lo.ring);
    return true;
}

/* SPEC §14: the excursions out of the band, judged a sample at a time (2 s
 * or more is a violation; slow at full available power is allowed). */
struct judge {
    const double *t, *driven;
    const unsigned char *full;
    double run, excused;
    int violations;
    double violation_s;
};

/* The end of a run of samples out of the band: an excursion if it lasted. */
static void judge_back_in(struct judge *j)
{
    if (j->run >= TOLERANCE_SHORT_S - 1e-9) {
        j->violations++;
        j->violation_s += j->run;
    }
    j->run = 0.0;
}

static void judge_sample(void *ctx, size_t i, double lo, double hi)
{
    struct judge *j = ctx;
    const double *t = j->t;
    /* Running slow at full available power is allowed. */
    bool slow_at_full = j->driven[i] < lo && j->full != NULL && j->full[i];
    bool out = j->driven[i] > hi || (j->driven[i] < lo && !slow_at_full);

    if (slow_at_full && i > 0)
        j->excused += t[i] - t[i - 1];
    if (out)
        j->run += i > 0 ? t[i] - t[i - 1] : 0.0;
    else
        judge_back_in(j);
}

/* The same, each sample's band found on its own: where memory is short. */
static void each_band_slowly(const double *t, const double *target, size_t n, struct judge *j)
{
    for (size_t i = 0; i < n; i++) {
        double lo, hi;

        sim_tolerance_band(t, target, n, i, &lo, &hi);
        judge_sample(j, i, lo, hi);
    }
}

/* SPEC §14 (40 CFR 86.115): the whole trace judged. */
void sim_tolerance(const double *t, const double *driven_kmh, const double *target_kmh,
                   const unsigned char *full, size_t n, int *violations, double *violation_s,
                   double *excused_s)
{
    struct judge j = { t, driven_kmh, full, 0.0, 0.0, 0, 0.0 };

    if (n > 0 && !each_band(t, target_kmh, n, judge_sample, &j))
        each_band_slowly(t, target_kmh, n, &j);
    judge_back_in(&j);
    *violations = j.violations;
    *violation_s = j.violation_s;
    if (excused_s != NULL)
        *excused_s = j.excused;
}

/* Linear resampling of (t, v) at 10 Hz from t[0], in m/s; n >= 2. */
static double *resample(const double *t, const double *v_kmh, size_t n, size_t m)
{
    double *out = malloc(m * sizeof *out);
    size_t k = 0;

    if (out == NULL)
        return NULL;
    for (size_t i = 0; i < m; i++) {
        double ti = t[0] + (double)i * J2951_DT, v;

        while (k + 2 < n && t[k + 1] < ti)
            k++;
        if (ti <= t[k])
            v = v_kmh[k];
        else if (ti >= t[k + 1])
            v = v_kmh[k + 1];
        else
            v = v_kmh[k] + (ti - t[k]) / (t[k + 1] - t[k]) * (v_kmh[k + 1] - v_kmh[k]);
        out[i] = v / 3.6;
    }
    return out;
}

/* Two passes of a centred 5-point moving average (shorter at the ends). */
static void smooth(double *v, double *tmp, size_t m)
{
    for (int pass = 0; pass < 2; pass++) {
        for (size_t i = 0; i < m; i++) {
            size_t lo = i >= 2 ? i - 2 : 0, hi = i + 2 < m ? i + 2 : m - 1;
            double sum = 0.0;

            for (size_t k = lo; k <= hi; k++)
                sum += v[k];
            tmp[i] = sum / (double)(hi - lo + 1);
        }
        for (size_t i = 0; i < m; i++)
            v[i] = tmp[i];
    }
    for (size_t i = 0; i < m; i++) {
        if (v[i] <= J2951_STOP_MS)
            v[i] = 0.0;
    }
}

struct j2951_sums {
    double ce;     /* cycle energy: sum of max(F_RL + F_I, 0) d */
    double d;      /* distance */
    double asc;    /* 0.1 sum |a| */
    double iw;     /* sum of F_I d over F_I >= 0 */
};

static void j2951_sums(const double *v, size_t m, double me,
                       double (*road)(const void *ctx, double v_ms), const void *ctx, struct j2951_sums *s)
{
    s->ce = s->d = s->asc = s->iw = 0.0;
    for (size_t i = 0; i < m; i++) {
        double a = i > 0 && i + 1 < m ? (v[i + 1] - v[i - 1]) / (2.0 * J2951_DT) : 0.0;
        double d = J2951_DT * v[i], f_i = me * a, f_eng = fmax(road(ctx, v[i]) + f_i, 0.0);

        s->ce += f_eng * d;
        s->d += d;
        s->asc += J2951_DT * fabs(a);
        if (f_i >= 0.0)
            s->iw += f_i * d;
    }
}

static double ratio_pct(double driven, double target)
{
    return target != 0.0 ? (driven - target) / target * 100.0 : 0.0;
}

enum sim_status sim_j2951(const double *t, const double *driven_kmh, const double *target_kmh,
                          size_t n, double test_mass_kg, double (*road)(const void *ctx, double v_ms),
                          const void *ctx, struct sim_quality *out)
{
    size_t m;
    double *vd, *vt, *tmp, sq = 0.0;
    struct j2951_sums d, g;

    out->er = out->dr = out->eer = out->ascr = out->iwr = out->rmsse_kmh = 0.0;
    if (n < 2 || !(t[n - 1] > t[0]))
        return SIM_OK;
    m = (size_t)floor((t[n - 1] - t[0]) * J2951_HZ + 1e-9) + 1;
    vd = resample(t, driven_kmh, n, m);
    vt = resample(t, target_kmh, n, m);
    tmp = malloc(m * sizeof *tmp);
    if (vd == NULL || vt == NULL || tmp == NULL) {
        free(vd);
        free(vt);
        free(tmp);
        return SIM_ENOMEM;
    }
    smooth(vd, tmp, m);
    smooth(vt, tmp, m);
    j2951_sums(vd, m, J2951_MASS_FACTOR * test_mass_kg, road, ctx, &d);
    j2951_sums(vt, m, J2951_MASS_FACTOR * test_mass_kg, road, ctx, &g);
    for (size_t i = 0; i < m; i++)
        sq += (vd[i] - vt[i]) * (vd[i] - vt[i]);
    out->er = ratio_pct(d.ce, g.ce);
    out->dr = ratio_pct(d.d, g.d);
    out->eer = (1.0 - (1.0 + out->dr / 100.0) / (1.0 + out->er / 100.0)) * 100.0;
    out->ascr = ratio_pct(d.asc, g.asc);
    out->iwr = ratio_pct(d.iw, g.iw);
    out->rmsse_kmh = sqrt(sq / (double)m) * 3.6;
    free(vd);
    free(vt);
    free(tmp);
    return SIM_OK;
}
