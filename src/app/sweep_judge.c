/* sweep_judge.c - requirements, the Pareto set and the best design of a sweep (sweep_judge.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "fail.h"
#include "sweep_judge.h"

void judge_init(struct sweep_judge *j)
{
    memset(j, 0, sizeof *j);
}

void judge_free(struct sweep_judge *j)
{
    free(j->front);
    j->front = NULL;
    j->nfront = j->cap = 0;
}

static int unknown_figure(const char *opt, const char *text, const char *key,
                          const struct report_figure *names, int nfig, struct fail *why)
{
    char list[2048];

    report_figure_names(names, nfig, list, sizeof list);
    return fail_add(why, EXIT_BAD_INPUT, "", "--%s %s: no figure '%s'; expected one of: %s", opt,
                    text, key, list);
}

int judge_require(struct sweep_judge *j, const char *text, const struct report_figure *names,
                  int nfig, struct fail *why)
{
    static const struct {
        const char *op;
        enum judge_op code;
    } ops[] = { { "<=", JUDGE_LE }, { ">=", JUDGE_GE }, { "<", JUDGE_LT }, { ">", JUDGE_GT } };
    struct requirement *r = &j->req[j->nreq];
    size_t klen = strcspn(text, "<>");
    const char *rest = text + klen;
    char *end;

    if (j->nreq >= JUDGE_MAX_REQUIRE)
        return fail_add(why, EXIT_BAD_INPUT, "", "--require %s: at most %d requirements", text,
                        JUDGE_MAX_REQUIRE);
    if (*rest == '\0' || klen == 0 || klen >= sizeof r->key)
        return fail_add(why, EXIT_BAD_INPUT, "",
                        "--require %s: expected FIGURE<=VALUE, >=, < or > "
                        "(rms_deviation_kmh<=3, range_km>=80)",
                        text);
    memset(r, 0, sizeof *r);
    snprintf(r->text, sizeof r->text, "%s", text);
    memcpy(r->key, text, klen);
    for (size_t i = 0; i < sizeof ops / sizeof ops[0]; i++) {
        size_t n = strlen(ops[i].op);

        if (strncmp(rest, ops[i].op, n) == 0) {
            r->op = ops[i].code;
            rest += n;
            break;
        }
    }
    r->value = strtod(rest, &end);
    if (end == rest || *end != '\0' || !isfinite(r->value))
        return fail_add(why, EXIT_BAD_INPUT, "", "--require %s: expected a number after '%.*s'",
                        text, (int)(rest - text - (long)klen), text + klen);
    r->fig = report_figure_index(r->key, names, nfig);
    if (r->fig < 0)
        return unknown_figure("require", text, r->key, names, nfig, why);
    j->nreq++;
    return 0;
}

int judge_pareto(struct sweep_judge *j, const char *text, const struct report_figure *names,
                 int nfig, struct fail *why)
{
    const char *comma = strchr(text, ',');
    const char *part[2] = { text, comma != NULL ? comma + 1 : NULL };
    size_t len[2] = { comma != NULL ? (size_t)(comma - text) : 0, 0 };

    if (comma == NULL || strchr(comma + 1, ',') != NULL)
        return fail_add(why, EXIT_BAD_INPUT, "",
                        "--pareto %s: expected two figures, A,B, each made large or, after a "
                        "'-', small (range_km,-battery_kwh)",
                        text);
    len[1] = strlen(part[1]);
    for (int i = 0; i < 2; i++) {
        struct objective *o = &j->pareto[i];
        bool small = part[i][0] == '-';
        size_t n = len[i] - (small ? 1 : 0);

        if (n == 0 || n >= sizeof o->key)
            return fail_add(why, EXIT_BAD_INPUT, "", "--pareto %s: expected two figures, A,B",
                            text);
        memcpy(o->key, part[i] + (small ? 1 : 0), n);
        o->key[n] = '\0';
        o->sign = small ? -1 : 1;
        o->fig = report_figure_index(o->key, names, nfig);
        if (o->fig < 0)
            return unknown_figure("pareto", text, o->key, names, nfig, why);
    }
    if (j->pareto[0].fig == j->pareto[1].fig)
        return fail_add(why, EXIT_BAD_INPUT, "", "--pareto %s: two different figures", text);
    j->has_pareto = true;
    return 0;
}

void judge_best_by(struct sweep_judge *j, const char *key, int fig, int sign)
{
    snprintf(j->best_by.key, sizeof j->best_by.key, "%s", key);
    j->best_by.fig = fig;
    j->best_by.sign = sign;
    j->has_best_by = sign != 0;
}

int judge_better(const char *key)
{
    static const char *const large[] = { "range_km", "endurance_min", "distance_km",
                                         "top_speed_kmh" };
    static const char *const small[] = {
        "rms_deviation_kmh", "max_deviation_kmh", "max_behind_kmh", "motor_kwh",
        "motor_input_kwh", "engine_kwh", "battery_kwh", "discharge_pct", "fuel_l",
        "electric_cost_per_km", "fuel_cost_per_km", "violations", "violation_s", "excused_s",
        "excused_kmh", "j2951.rmsse_kmh", "accel_0_50_s", "accel_0_96_s",
    };

    for (size_t i = 0; i < sizeof large / sizeof large[0]; i++) {
        if (strcmp(key, large[i]) == 0)
            return 1;
    }
    for (size_t i = 0; i < sizeof small / sizeof small[0]; i++) {
        if (strcmp(key, small[i]) == 0)
            return -1;
    }
    return 0;
}

static bool holds(const struct requirement *r, double v)
{
    /* A figure a design does not have (NaN: a range never run to empty)
     * meets no requirement on it. */
    if (!isfinite(v))
        return false;
    switch (r->op) {
    case JUDGE_LE:
        return v <= r->value;
    case JUDGE_GE:
        return v >= r->value;
    case JUDGE_LT:
        return v < r->value;
    case JUDGE_GT:
        return v > r->value;
    }
    return false;
}

/* p beats q: at least as good on both objectives, better on one (each
 * figure already signed so that larger is better). */
static bool beats(const struct judged_design *p, const struct judged_design *q)
{
    return p->a >= q->a && p->b >= q->b && (p->a > q->a || p->b > q->b);
}

/* d into the Pareto set, unless one there beats it; those it beats go. */
static int front_add(struct sweep_judge *j, const struct judged_design *d)
{
    size_t kept = 0;

    for (size_t i = 0; i < j->nfront; i++) {
        if (beats(&j->front[i], d) || (j->front[i].a == d->a && j->front[i].b == d->b))
            return 0;
    }
    for (size_t i = 0; i < j->nfront; i++) {
        if (!beats(d, &j->front[i]))
            j->front[kept++] = j->front[i];
    }
    j->nfront = kept;
    if (j->nfront == j->cap) {
        size_t cap = j->cap == 0 ? 16 : 2 * j->cap;
        struct judged_design *bigger = realloc(j->front, cap * sizeof *bigger);

        if (bigger == NULL)
            return -1;
        j->front = bigger;
        j->cap = cap;
    }
    j->front[j->nfront++] = *d;
    return 0;
}

void judge_fails_text(const struct sweep_judge *j, unsigned failed, char *buf, size_t n)
{
    size_t used = 0;

    buf[0] = '\0';
    for (int i = 0; i < j->nreq && used < n; i++) {
        if (failed & (1u << i))
            used += (size_t)snprintf(buf + used, n - used, "%s%s", used == 0 ? "" : "; ",
                                     j->req[i].text);
    }
}

int judge_row(struct sweep_judge *j, const struct sweep_row *row, bool *meets, unsigned *failed)
{
    struct judged_design d;

    *meets = row->rc == 0;
    *failed = 0;
    if (row->rc != 0)
        return 0;
    j->ran++;
    for (int i = 0; i < j->nreq; i++) {
        if (holds(&j->req[i], row->fig[j->req[i].fig].v))
            continue;
        *meets = false;
        *failed |= 1u << i;
        j->failed_by[i]++;
    }
    if (!*meets)
        return 0;
    j->met++;
    d.index = row->index;
    memcpy(d.values, row->values, sizeof d.values);
    if (j->has_best_by && isfinite(row->fig[j->best_by.fig].v)) {
        double v = row->fig[j->best_by.fig].v * j->best_by.sign;

        /* The first of equals on the grid stays the best. */
        if (!j->has_best || v > j->best.a) {
            j->best = d;
            j->best.a = v;
            j->has_best = true;
        }
    }
    if (j->has_pareto) {
        d.a = row->fig[j->pareto[0].fig].v * j->pareto[0].sign;
        d.b = row->fig[j->pareto[1].fig].v * j->pareto[1].sign;
        if (isfinite(d.a) && isfinite(d.b) && front_add(j, &d) != 0)
            return -1;
    }
    return 0;
}

static int by_first(const void *x, const void *y)
{
    const struct judged_design *p = x, *q = y;

    return p->a > q->a ? -1 : p->a < q->a ? 1 : (p->index > q->index) - (p->index < q->index);
}

void judge_front_sorted(struct sweep_judge *j)
{
    if (j->nfront > 1)
        qsort(j->front, j->nfront, sizeof j->front[0], by_first);
}

int judge_most_failed(const struct sweep_judge *j)
{
    int most = -1;

    for (int i = 0; i < j->nreq; i++) {
        if (j->failed_by[i] > 0 && (most < 0 || j->failed_by[i] > j->failed_by[most]))
            most = i;
    }
    return most;
}
