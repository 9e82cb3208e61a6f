/*
 * quality.c - drive quality (docs/design.md §14): the dynamometer's speed tolerance
 * band (40 CFR 86.115, 600.109) and the SAE J2951 ratings.
 */
#include <math.h>
#include <stdlib.h>

#include "catmull_rom.h"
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

/* docs/design.md §14: the band's edges at every sample in turn, to each(): 3.2 km/h
 * outside the highest and lowest target within 1 s.  The cost grows with
 * the samples, not with the samples times those a window holds (2,000 at a
 * 1 ms step).  False if memory is short. */
bool sim_tolerance_bands(const double *t, const double *target, size_t n,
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

/* docs/design.md §14: the excursions out of the band, judged a sample at a time (2 s
 * or more is a violation; slow at full available power is allowed). */
struct judge {
    const double *t, *driven;
    const unsigned char *full;
    double run, excused;
    double excused_kmh;              /* the most below the band while excused */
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
    if (slow_at_full)
        j->excused_kmh = fmax(j->excused_kmh, lo - j->driven[i]);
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

/* docs/design.md §14 (40 CFR 86.115): the whole trace judged. */
void sim_tolerance(const double *t, const double *driven_kmh, const double *target_kmh,
                   const unsigned char *full, size_t n, int *violations, double *violation_s,
                   double *excused_s, double *excused_kmh)
{
    struct judge j = { t, driven_kmh, full, 0.0, 0.0, 0.0, 0, 0.0 };

    if (n > 0 && !sim_tolerance_bands(t, target_kmh, n, judge_sample, &j))
        each_band_slowly(t, target_kmh, n, &j);
    judge_back_in(&j);
    *violations = j.violations;
    *violation_s = j.violation_s;
    if (excused_s != NULL)
        *excused_s = j.excused;
    if (excused_kmh != NULL)
        *excused_kmh = j.excused_kmh;
}

/* The J2951 speed traces, driven and target, made a sample at a time with
 * no array of their own (a FUDS is 13,690 samples a trace, and fresh memory
 * costs more to touch than the arithmetic): resampled linearly at 10 Hz from
 * t[0], in m/s; two passes of a centred 5-point moving average, shorter at
 * the ends; rest below the stop speed.  Sample i of the result is ready once
 * sample i + 4 of the resampling is, so each stage keeps the last few in a
 * ring.  The two traces share their times, so they go together, a lane
 * each: one search for the segment, and the same steps for both. */
#define RING 8
#define AT(ring, i) ((ring)[(i) % RING])
#define LANES 2                      /* 0 driven, 1 target */

struct trace_stream {
    const double *t, *v_kmh[LANES];
    size_t n, k;                     /* the input, and the segment resampling is in */
    double slope[LANES];             /* the segment's, km/h a second */
    size_t m;                        /* samples at 10 Hz */
    double r[LANES][RING], p1[LANES][RING], w[LANES][RING];   /* resampled, one pass, the trace */
};

static double segment_slope(const double *t, const double *v, size_t k)
{
    double span = t[k + 1] - t[k];

    return span > 0.0 ? (v[k + 1] - v[k]) / span : 0.0;
}

static void stream_begin(struct trace_stream *s, const double *t, const double *driven_kmh,
                         const double *target_kmh, size_t n, size_t m)
{
    *s = (struct trace_stream){ .t = t, .v_kmh = { driven_kmh, target_kmh }, .n = n, .m = m };
    for (int l = 0; l < LANES; l++)
        s->slope[l] = segment_slope(t, s->v_kmh[l], 0);
}

/* Sample i of the resampling into both lanes (i increasing, n >= 2). */
static inline void resample(struct trace_stream *s, size_t i)
{
    const double *t = s->t;
    double ti = t[0] + (double)i * J2951_DT;
    size_t k;

    if (s->k + 2 < s->n && t[s->k + 1] < ti) {
        while (s->k + 2 < s->n && t[s->k + 1] < ti)
            s->k++;
        for (int l = 0; l < LANES; l++)
            s->slope[l] = segment_slope(t, s->v_kmh[l], s->k);
    }
    k = s->k;
    for (int l = 0; l < LANES; l++) {
        const double *v = s->v_kmh[l];

        AT(s->r[l], i) = ti <= t[k]       ? v[k] * (1.0 / 3.6)
                         : ti >= t[k + 1] ? v[k + 1] * (1.0 / 3.6)
                                          : (v[k] + (ti - t[k]) * s->slope[l]) * (1.0 / 3.6);
    }
}

/* The average of the five ring samples centred on a. */
static inline double centred5(const double *ring, size_t a)
{
    return (AT(ring, a - 2) + AT(ring, a - 1) + AT(ring, a) + AT(ring, a + 1) + AT(ring, a + 2))
           * 0.2;
}

/* The average of ring's samples about a, within [0, m): five, or fewer at
 * the ends. */
static double average5(const double *ring, size_t a, size_t m)
{
    size_t lo = a >= 2 ? a - 2 : 0, hi = a + 2 < m ? a + 2 : m - 1;
    double sum = 0.0;

    if (hi - lo == 4)
        return centred5(ring, a);
    for (size_t k = lo; k <= hi; k++)
        sum += AT(ring, k);
    return sum / (double)(hi - lo + 1);
}

static inline double stopped(double w)
{
    return w <= J2951_STOP_MS ? 0.0 : w;
}

/* Step j: resampled sample j, first-pass sample j - 2, trace sample j - 4,
 * each if it exists. */
static void stream_step(struct trace_stream *s, size_t j)
{
    if (j < s->m)
        resample(s, j);
    for (int l = 0; l < LANES; l++) {
        if (j >= 2 && j - 2 < s->m)
            AT(s->p1[l], j - 2) = average5(s->r[l], j - 2, s->m);
        if (j >= 4 && j - 4 < s->m)
            AT(s->w[l], j - 4) = stopped(average5(s->p1[l], j - 4, s->m));
    }
}

/* The same, for 6 <= j < m, where every average has all five samples: the
 * FUDS but for its first and last half-second. */
static void stream_step_inside(struct trace_stream *s, size_t j)
{
    resample(s, j);
    for (int l = 0; l < LANES; l++) {
        AT(s->p1[l], j - 2) = centred5(s->r[l], j - 2);
        AT(s->w[l], j - 4) = stopped(centred5(s->p1[l], j - 4));
    }
}

/* The highest speed of a trace: the reach of the road-load table. */
static double highest(const double *v_kmh, size_t n)
{
    double top = 0.0;

    for (size_t i = 0; i < n; i++)
        top = v_kmh[i] > top ? v_kmh[i] : top;
    return top / 3.6;
}

/* The road-load force as a table over the speeds a trace reaches, read by
 * cubic (Catmull-Rom) interpolation: a road load that is quadratic in speed
 * comes out exact, the rolling term's v^2.8 to within 1e-9 of the force at
 * this spacing; tens of thousands of samples then cost a few hundred
 * evaluations of road(), not one each. */
#define ROAD_TABLE_STEP_MS (1.0 / 16.0)

struct road_table {
    double *f;      /* f[j] = road(ctx, (j - 1) h), j >= 1; f[0] one step below rest */
    size_t n;
};

static bool road_table_make(struct road_table *rt, double v_max,
                            double (*road)(const void *ctx, double v_ms), const void *ctx)
{
    rt->n = (size_t)ceil(v_max / ROAD_TABLE_STEP_MS) + 4;
    rt->f = malloc(rt->n * sizeof *rt->f);
    if (rt->f == NULL)
        return false;
    for (size_t j = 1; j < rt->n; j++)
        rt->f[j] = road(ctx, ((double)j - 1.0) * ROAD_TABLE_STEP_MS);
    /* Below rest, the quadratic through the first three nodes: the drag's
     * v|v| turns over at rest, and the table should not see it do so. */
    rt->f[0] = 3.0 * rt->f[1] - 3.0 * rt->f[2] + rt->f[3];
    return true;
}

/* The force at v (0 <= v <= the table's v_max). */
static inline double road_table_at(const struct road_table *rt, double v)
{
    double x = v / ROAD_TABLE_STEP_MS, u;
    long j = (long)x;   /* signed: one instruction each way, where size_t takes a dozen */
    const double *p = rt->f + j;   /* p[0..3]: the nodes at j-1 .. j+2 steps */

    u = x - (double)j;
    return catmull_rom(p, u);
}

struct j2951_sums {
    double ce;     /* cycle energy: sum of max(F_RL + F_I, 0) d */
    double d;      /* distance */
    double asc;    /* 0.1 sum |a| */
    double iw;     /* sum of F_I d over F_I >= 0 */
};

/* Sample i of a trace w (its neighbours are in the ring, m samples in all)
 * into the sums. */
static inline void j2951_add(const double *w, size_t i, size_t m, double me,
                      const struct road_table *road, struct j2951_sums *sum)
{
    double v = AT(w, i);
    double a = i > 0 && i + 1 < m ? (AT(w, i + 1) - AT(w, i - 1)) * (0.5 * J2951_HZ) : 0.0;
    double d = J2951_DT * v, f_i = me * a, f_eng = road_table_at(road, v) + f_i;

    if (f_eng > 0.0)
        sum->ce += f_eng * d;
    sum->d += d;
    sum->asc += J2951_DT * fabs(a);
    if (f_i >= 0.0)
        sum->iw += f_i * d;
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
    double sq = 0.0, me = J2951_MASS_FACTOR * test_mass_kg;
    struct j2951_sums d = { 0 }, g = { 0 };
    struct trace_stream s;
    struct road_table rt;

    out->er = out->dr = out->eer = out->ascr = out->iwr = out->rmsse_kmh = 0.0;
    if (n < 2 || !(t[n - 1] > t[0]))
        return SIM_OK;
    m = (size_t)floor((t[n - 1] - t[0]) * J2951_HZ + 1e-9) + 1;
    /* Smoothing never raises the highest speed, and resampling keeps it. */
    if (!road_table_make(&rt, fmax(highest(driven_kmh, n), highest(target_kmh, n)), road, ctx))
        return SIM_ENOMEM;
    stream_begin(&s, t, driven_kmh, target_kmh, n, m);
    /* Sample i's sums need the trace to i + 1, which step i + 5 makes. */
    for (size_t j = 0; j < m + 5; j++) {
        if (j >= 6 && j < m)
            stream_step_inside(&s, j);
        else
            stream_step(&s, j);
        if (j >= 5) {
            size_t i = j - 5;
            double dv = AT(s.w[0], i) - AT(s.w[1], i);

            j2951_add(s.w[0], i, m, me, &rt, &d);
            j2951_add(s.w[1], i, m, me, &rt, &g);
            sq += dv * dv;
        }
    }
    out->er = ratio_pct(d.ce, g.ce);
    out->dr = ratio_pct(d.d, g.d);
    out->eer = (1.0 - (1.0 + out->dr / 100.0) / (1.0 + out->er / 100.0)) * 100.0;
    out->ascr = ratio_pct(d.asc, g.asc);
    out->iwr = ratio_pct(d.iw, g.iw);
    out->rmsse_kmh = sqrt(sq / (double)m) * 3.6;
    free(rt.f);
    return SIM_OK;
}
