/* schedule.c - driving schedules: EPA tables, SAE J227a, cruise, user files (docs/design.md §9). */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "diag.h"
#include "schedule.h"


/* J227a's coast has no speed of its own (no tractive power); points drawn
 * for it use this nominal deceleration, for display only (km/h per s). */
#define SCHED_COAST_NOMINAL_KMH_S 0.5

double sim_mile_km(enum sim_compat compat)
{
    /* The listing converts with 1.609 (its CONV = 0 branch). */
    return compat == SIM_COMPAT_1983 ? 1.609 : 1.609344;
}

static struct sim_schedule *alloc_schedule(size_t n, const char *name)
{
    struct sim_schedule *s = calloc(1, sizeof *s);

    if (s == NULL)
        return NULL;
    s->n = n;
    s->t = malloc(n * sizeof *s->t);
    s->v = malloc(n * sizeof *s->v);
    s->phase = calloc(n, 1);
    if (s->t == NULL || s->v == NULL || s->phase == NULL) {
        sim_schedule_free(s);
        return NULL;
    }
    snprintf(s->name, sizeof s->name, "%s", name);
    return s;
}

void sim_schedule_free(struct sim_schedule *s)
{
    if (s == NULL)
        return;
    free(s->t);
    free(s->v);
    free(s->phase);
    free(s);
}

struct sim_schedule *sim_schedule_clone(const struct sim_schedule *s)
{
    struct sim_schedule *c = alloc_schedule(s->n, s->name);

    if (c == NULL)
        return NULL;
    memcpy(c->t, s->t, s->n * sizeof *s->t);
    memcpy(c->v, s->v, s->n * sizeof *s->v);
    memcpy(c->phase, s->phase, s->n);
    c->repeat_from_s = s->repeat_from_s;
    return c;
}

enum sim_status sim_schedule_from_points(const double *t_s, const double *v_kmh, size_t n,
                                         const char *name, struct sim_schedule **out)
{
    struct sim_schedule *s;

    if (n < 2 || n > SIM_SCHEDULE_MAX_POINTS || t_s[0] != 0.0)
        return SIM_EDECK;
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(t_s[i]) || !isfinite(v_kmh[i]) || v_kmh[i] < 0.0
            || v_kmh[i] > SIM_SCHEDULE_MAX_KMH || t_s[i] > SIM_SCHEDULE_MAX_S
            || (i > 0 && t_s[i] <= t_s[i - 1]))
            return SIM_EDECK;
    }
    s = alloc_schedule(n, name);
    if (s == NULL)
        return SIM_ENOMEM;
    memcpy(s->t, t_s, n * sizeof *t_s);
    memcpy(s->v, v_kmh, n * sizeof *v_kmh);
    *out = s;
    return SIM_OK;
}

double sim_schedule_duration(const struct sim_schedule *s)
{
    return s->t[s->n - 1];
}

size_t sim_schedule_count(const struct sim_schedule *s)
{
    return s->n;
}

double sim_schedule_time(const struct sim_schedule *s, size_t i)
{
    return s->t[i];
}

double sim_schedule_point_kmh(const struct sim_schedule *s, size_t i)
{
    return s->v[i];
}

const char *sim_schedule_name(const struct sim_schedule *s)
{
    return s->name;
}

size_t sched_segment(const struct sim_schedule *s, double t, size_t *hint)
{
    size_t i = hint != NULL && *hint >= 1 && *hint < s->n ? *hint : 1;

    if (t <= 0.0)
        i = 1;
    else if (t >= s->t[s->n - 1])
        i = s->n - 1;
    else {
        /* Step from the hint: consecutive increments move by at most a few
         * points; a jump (a seek, a new pass) falls back to bisection. */
        if (t > s->t[i] + 60.0 || t <= s->t[i - 1] - 60.0) {
            size_t lo = 1, hi = s->n - 1;

            while (lo < hi) {
                size_t mid = (lo + hi) / 2;

                if (s->t[mid] < t)
                    lo = mid + 1;
                else
                    hi = mid;
            }
            i = lo;
        }
        while (i < s->n - 1 && s->t[i] < t)
            i++;
        while (i > 1 && s->t[i - 1] >= t)
            i--;
    }
    if (hint != NULL)
        *hint = i;
    return i;
}

double sched_speed_at(const struct sim_schedule *s, double t, size_t *hint)
{
    size_t i;
    double f;

    if (t <= 0.0)
        return s->v[0];
    if (t >= s->t[s->n - 1])
        return s->v[s->n - 1];
    i = sched_segment(s, t, hint);
    f = (t - s->t[i - 1]) / (s->t[i] - s->t[i - 1]);
    return s->v[i - 1] + f * (s->v[i] - s->v[i - 1]);
}

double sim_schedule_speed_kmh(const struct sim_schedule *s, double t_s)
{
    double d = sim_schedule_duration(s), later = d - s->repeat_from_s;

    if (t_s > d) {
        /* Later passes run from repeat_from_s to the end. */
        t_s = fmod(t_s - d, later);
        t_s = s->repeat_from_s + (t_s == 0.0 ? later : t_s);
    }
    return sched_speed_at(s, t_s, NULL);
}

/* Trapezoids: the speed is linear between points. */
double sim_schedule_distance_km(const struct sim_schedule *s)
{
    double d = 0.0;

    for (size_t i = 1; i < s->n; i++)
        d += 0.5 * (s->v[i] + s->v[i - 1]) * (s->t[i] - s->t[i - 1]);
    return d / 3600.0;
}

/* SAE J227a (docs/design.md §9; the standard itself is not at hand, these are its
 * commonly quoted values): accelerate at a constant rate to the cruise
 * speed, cruise, coast without tractive power, brake to rest, idle. */
struct j227a {
    const char *name;
    double cruise_kmh, accel_s, cruise_s, coast_s, brake_s, idle_s;
};

static const struct j227a j227a_cycles[] = {
    { "j227a-b", 32.0, 19.0, 19.0, 4.0, 5.0, 25.0 },
    { "j227a-c", 48.0, 18.0, 20.0, 8.0, 9.0, 25.0 },
    { "j227a-d", 72.0, 28.0, 50.0, 10.0, 9.0, 25.0 },
};

static enum sim_status make_j227a(const struct j227a *c, struct sim_schedule **out)
{
    struct sim_schedule *s = alloc_schedule(6, c->name);
    double t = 0.0, coast_end_kmh = c->cruise_kmh - SCHED_COAST_NOMINAL_KMH_S * c->coast_s;

    if (s == NULL)
        return SIM_ENOMEM;
    s->t[0] = 0.0;
    s->v[0] = 0.0;
    s->t[1] = t += c->accel_s;
    s->v[1] = c->cruise_kmh;
    s->t[2] = t += c->cruise_s;
    s->v[2] = c->cruise_kmh;
    s->t[3] = t += c->coast_s;
    s->v[3] = coast_end_kmh;
    s->phase[3] = SCHED_COAST;
    s->t[4] = t += c->brake_s;
    s->v[4] = 0.0;
    s->phase[4] = SCHED_BRAKE;
    s->t[5] = t + c->idle_s;
    s->v[5] = 0.0;
    *out = s;
    return SIM_OK;
}

/* A cruise (the report's 88 km/h range test): from rest the schedule climbs
 * at ramp km/h per s (0: the set speed from the first moment) and holds the
 * speed to the end of the pass.  A repeated pass holds it throughout. */
static enum sim_status make_cruise(double kmh, double duration_s, double ramp,
                                   struct sim_schedule **out)
{
    char name[SIM_NAME_MAX];
    double climb = ramp > 0.0 ? kmh / ramp : 0.0;
    struct sim_schedule *s;

    snprintf(name, sizeof name, "cruise:%g", kmh);
    if (climb >= duration_s)
        climb = 0.0;
    s = alloc_schedule(climb > 0.0 ? 3 : 2, name);
    if (s == NULL)
        return SIM_ENOMEM;
    s->t[0] = 0.0;
    s->v[0] = climb > 0.0 ? 0.0 : kmh;
    if (climb > 0.0) {
        s->t[1] = climb;
        s->v[1] = kmh;
    }
    s->t[s->n - 1] = duration_s;
    s->v[s->n - 1] = kmh;
    s->repeat_from_s = climb;
    *out = s;
    return SIM_OK;
}

enum sim_status sim_schedule_make(const struct sim_schedule_ref *ref, enum sim_compat compat,
                                  struct sim_schedule **out, struct sim_diags *diags)
{
    const char *file = NULL;
    const struct sim_builtin *b;
    enum sim_status st;
    char name[SIM_PATH_MAX];

    switch (ref->cycle) {
    case SIM_CYCLE_UDDS:
        file = "udds.csv";
        break;
    case SIM_CYCLE_HWFET:
        file = "hwfet.csv";
        break;
    case SIM_CYCLE_US06:
        file = "us06.csv";
        break;
    case SIM_CYCLE_WLTC:
        file = "wltc.csv";
        break;
    case SIM_CYCLE_WLTC_LOW:
        file = "wltc-low.csv";
        break;
    case SIM_CYCLE_WLTC_MEDIUM:
        file = "wltc-medium.csv";
        break;
    case SIM_CYCLE_WLTC_HIGH:
        file = "wltc-high.csv";
        break;
    case SIM_CYCLE_WLTC_EXTRA_HIGH:
        file = "wltc-extra-high.csv";
        break;
    case SIM_CYCLE_J227A_B:
    case SIM_CYCLE_J227A_C:
    case SIM_CYCLE_J227A_D:
        return make_j227a(&j227a_cycles[ref->cycle - SIM_CYCLE_J227A_B], out);
    case SIM_CYCLE_CRUISE:
        return make_cruise(ref->cruise_kmh, ref->cruise_s, ref->cruise_ramp_kmh_s, out);
    case SIM_CYCLE_FILE:
        diag_add(diags, 0, "schedule", "file", "a schedule file must be read by the caller");
        return SIM_EDECK;
    }
    b = sim_builtin_find(file);
    if (b == NULL) {
        diag_add(diags, 0, "schedule", "cycle", "%s is not built into this evsim", file);
        return SIM_EDECK;
    }
    snprintf(name, sizeof name, "%s", diags->file);
    snprintf(diags->file, sizeof diags->file, "%s (built in)", file);
    st = sim_schedule_parse(b->text, b->len, SIM_UNIT_UNSTATED, compat, out, diags);
    snprintf(diags->file, sizeof diags->file, "%s", name);
    if (st == SIM_OK)
        snprintf((*out)->name, sizeof (*out)->name, "%.*s", (int)strcspn(file, "."), file);
    return st;
}

/* The unit a header line states, if any. */
static enum sim_speed_unit header_unit(const char *line)
{
    char low[256];
    size_t i;

    for (i = 0; line[i] != '\0' && i < sizeof low - 1; i++)
        low[i] = (char)tolower((unsigned char)line[i]);
    low[i] = '\0';
    if (strstr(low, "mph") != NULL || strstr(low, "mi/h") != NULL)
        return SIM_UNIT_MPH;
    if (strstr(low, "km/h") != NULL || strstr(low, "kmh") != NULL || strstr(low, "kph") != NULL)
        return SIM_UNIT_KMH;
    return SIM_UNIT_UNSTATED;
}

static bool has_letter(const char *s)
{
    for (; *s != '\0'; s++) {
        if (isalpha((unsigned char)*s) && *s != 'e' && *s != 'E')
            return true;
    }
    return false;
}

/* Room for more points: twice as many, up to the most a schedule holds.
 * False (the arrays as they were) if memory is short. */
static bool grow_points(double **t, double **v, size_t *cap)
{
    size_t ncap = *cap == 0 ? 1024 : 2 * *cap;
    double *nt, *nv;

    if (ncap > SIM_SCHEDULE_MAX_POINTS)
        ncap = SIM_SCHEDULE_MAX_POINTS;
    nt = realloc(*t, ncap * sizeof *nt);
    if (nt == NULL)
        return false;
    *t = nt;
    nv = realloc(*v, ncap * sizeof *nv);
    if (nv == NULL)
        return false;
    *v = nv;
    *cap = ncap;
    return true;
}

enum sim_status sim_schedule_parse(const char *text, size_t len, enum sim_speed_unit unit,
                                   enum sim_compat compat, struct sim_schedule **out,
                                   struct sim_diags *diags)
{
    size_t cap = 0, n = 0, pos = 0;
    double *t = NULL, *v = NULL;
    enum sim_speed_unit stated = SIM_UNIT_UNSTATED;
    int line = 0, unit_line = 0, data_lines = 0;
    enum sim_status st = SIM_EDECK;

    diags->count = 0;
    diags->dropped = 0;
    while (pos < len && diags->count == 0) {
        char buf[256], *p, *end;
        const char *nl = memchr(text + pos, '\n', len - pos);
        size_t take = nl != NULL ? (size_t)(nl - (text + pos)) : len - pos;
        double a, b;

        line++;
        if (memchr(text + pos, '\0', take) != NULL) {
            diag_add(diags, line, "", "", "binary data; a schedule is text");
            break;
        }
        if (take >= sizeof buf) {
            diag_add(diags, line, "", "", "line longer than %zu characters", sizeof buf - 1);
            break;
        }
        memcpy(buf, text + pos, take);
        buf[take] = '\0';
        pos += take + (nl != NULL);
        if ((p = strchr(buf, '#')) != NULL)
            *p = '\0';
        for (p = buf; *p != '\0'; p++) {
            if (*p == ',' || *p == ';' || *p == '\t' || *p == '\r')
                *p = ' ';
        }
        p = buf;
        while (*p == ' ')
            p++;
        if (*p == '\0')
            continue;
        if (has_letter(p)) {
            if (data_lines > 0 || unit_line > 0) {
                diag_add(diags, line, "", "", "expected two numbers, time (s) and speed, got '%.40s'",
                         p);
                break;
            }
            unit_line = line;
            stated = header_unit(p);
            continue;
        }
        a = strtod(p, &end);
        if (end == p) {
            diag_add(diags, line, "", "", "expected two numbers, time (s) and speed, got '%.40s'", p);
            break;
        }
        p = end;
        b = strtod(p, &end);
        if (end == p) {
            diag_add(diags, line, "", "", "expected a speed after the time %g", a);
            break;
        }
        while (*end == ' ')
            end++;
        if (*end != '\0') {
            diag_add(diags, line, "", "", "expected two columns, time (s) and speed; got more");
            break;
        }
        if (!isfinite(a) || !isfinite(b)) {
            diag_add(diags, line, "", "", "time and speed must be finite numbers");
            break;
        }
        if (n == 0 && a != 0.0) {
            diag_add(diags, line, "", "", "the first time is %g s; a schedule starts at 0 s", a);
            break;
        }
        if (n > 0 && a <= t[n - 1]) {
            diag_add(diags, line, "", "", "time %g s does not increase (after %g s)", a, t[n - 1]);
            break;
        }
        if (b < 0.0) {
            diag_add(diags, line, "", "", "speed %g is negative", b);
            break;
        }
        if (a > SIM_SCHEDULE_MAX_S) {
            diag_add(diags, line, "", "", "time %g s is past the longest schedule, %g s", a,
                     SIM_SCHEDULE_MAX_S);
            break;
        }
        if (n == SIM_SCHEDULE_MAX_POINTS) {
            diag_add(diags, line, "", "", "more than %d points", SIM_SCHEDULE_MAX_POINTS);
            break;
        }
        if (n == cap && !grow_points(&t, &v, &cap)) {
            st = SIM_ENOMEM;
            diag_add(diags, line, "", "", "out of memory at %zu points", n);
            break;
        }
        t[n] = a;
        v[n] = b;
        n++;
        data_lines++;
    }
    if (diags->count == 0) {
        if (stated != SIM_UNIT_UNSTATED && unit != SIM_UNIT_UNSTATED && stated != unit)
            diag_add(diags, unit_line, "", "",
                     "the header says %s but the deck's speed_unit says %s",
                     stated == SIM_UNIT_MPH ? "mph" : "km/h", unit == SIM_UNIT_MPH ? "mph" : "km/h");
        else if (stated == SIM_UNIT_UNSTATED && unit == SIM_UNIT_UNSTATED)
            diag_add(diags, unit_line > 0 ? unit_line : 1, "", "",
                     "speed unit not stated: give a header such as 'seconds,mph' or "
                     "'time_s,speed_kmh', or [schedule] speed_unit in the deck");
        else if (n < 2)
            diag_add(diags, line, "", "", "a schedule needs at least two points, has %zu", n);
    }
    if (diags->count == 0) {
        double k = (stated != SIM_UNIT_UNSTATED ? stated : unit) == SIM_UNIT_MPH
                       ? sim_mile_km(compat)
                       : 1.0;

        for (size_t i = 0; i < n; i++) {
            v[i] *= k;
            if (v[i] > SIM_SCHEDULE_MAX_KMH && diags->count == 0)
                diag_add(diags, 0, "", "", "speed %g km/h at %g s is above %g km/h", v[i], t[i],
                         SIM_SCHEDULE_MAX_KMH);
        }
    }
    if (diags->count == 0)
        st = sim_schedule_from_points(t, v, n, diags->file, out);
    free(t);
    free(v);
    return st;
}
