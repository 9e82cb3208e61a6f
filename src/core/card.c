/*
 * card.c - reading an original 1983 EVSIM card deck (docs/design.md §13): one FORTRAN
 * READ after another, list-directed (blank- or comma-separated values that
 * may continue over lines) or in fixed columns (10F5.1, 18F4.1, where a field
 * without a decimal point has one implied decimal and a blank field is 0).
 */
#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "diag.h"
#include "schedule.h"

#define CARD_MAX_LINE 256
#define CARD_MAX_SPEEDS 100000
#define CARD_END_MARKER 99.9      /* after the last speed; the listing stops at it */

struct card {
    const char *text;
    size_t len, pos;
    int line;                     /* line last read, from 1 */
    int read_no;                  /* the READ being read, numbered as docs/design.md §13 */
    const char *what;             /* its variables, for messages */
    char buf[CARD_MAX_LINE];      /* the current line */
    const char *cur;              /* list-directed: where the next value starts */
    struct sim_diags *diags;
    int item_line[64];            /* line of each READ, for the validation's messages */
};

static void card_error(struct card *c, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

static void card_error(struct card *c, const char *fmt, ...)
{
    char text[200];
    va_list ap;
    struct sim_diag *e;

    va_start(ap, fmt);
    vsnprintf(text, sizeof text, fmt, ap);
    va_end(ap);
    diag_add(c->diags, c->line, "", "", "%s", text);
    if (c->diags->count > 0) {
        e = &c->diags->d[c->diags->count - 1];
        snprintf(e->item, sizeof e->item, "READ %d (%s)", c->read_no, c->what);
    }
}

/* The next line into c->buf; false at the end of the deck. */
static bool next_line(struct card *c)
{
    const char *start, *nl;
    size_t take;

    if (c->pos >= c->len)
        return false;
    start = c->text + c->pos;
    nl = memchr(start, '\n', c->len - c->pos);
    take = nl != NULL ? (size_t)(nl - start) : c->len - c->pos;
    c->pos += take + (nl != NULL);
    c->line++;
    if (take > 0 && start[take - 1] == '\r')
        take--;
    if (take >= sizeof c->buf)
        take = sizeof c->buf - 1;
    memcpy(c->buf, start, take);
    c->buf[take] = '\0';
    c->cur = c->buf;
    return true;
}

/* Begin READ number n. */
static void begin(struct card *c, int n, const char *what)
{
    c->read_no = n;
    c->what = what;
    c->cur = NULL;   /* each READ starts on a new line */
}

/* docs/design.md §13: the r of an r*value token (tok, its star at star): FORTRAN's unsigned
 * nonzero integer constant, and no more values than the READ has left, so
 * that a count the deck cannot hold is refused on its own line at once. */
static bool repeat_count(struct card *c, const char *tok, const char *star, int left, int *reps)
{
    long r = 0;

    for (const char *p = tok; p < star; p++) {
        if (*p < '0' || *p > '9') {
            r = 0;
            break;
        }
        if (r <= left)   /* past what is left it is refused: no need to count on */
            r = r * 10 + (*p - '0');
    }
    if (r < 1) {
        card_error(c, "'%s' is not a repeat count r*value (r a whole number from 1)", tok);
        return false;
    }
    if (r > left) {
        card_error(c, "'%s' repeats a value %.*s times, but the READ has %d value%s left", tok,
                   (int)(star - tok), tok, left, left == 1 ? "" : "s");
        return false;
    }
    *reps = (int)r;
    return true;
}

/* A list-directed READ of count values (docs/design.md §13, "*"): blanks and commas
 * separate them, r*v repeats v r times, and the values may run on over
 * lines.  Blank lines are passed over, as FORTRAN does. */
static bool read_list(struct card *c, double *out, int count)
{
    int got = 0;

    c->cur = NULL;
    while (got < count) {
        char tok[64], *end;
        size_t n;
        double v;
        int reps = 1;
        const char *star;

        if (c->cur == NULL || *c->cur == '\0') {
            if (!next_line(c)) {
                card_error(c, "the deck ends after %d of its %d values", got, count);
                return false;
            }
            if (got == 0)
                c->item_line[c->read_no] = c->line;
            continue;
        }
        while (*c->cur == ' ' || *c->cur == '\t' || *c->cur == ',')
            c->cur++;
        if (*c->cur == '\0')
            continue;
        n = strcspn(c->cur, " \t,");
        if (n >= sizeof tok) {
            card_error(c, "a value of more than %zu characters", sizeof tok - 1);
            return false;
        }
        memcpy(tok, c->cur, n);
        tok[n] = '\0';
        c->cur += n;
        star = strchr(tok, '*');
        if (star != NULL) {
            if (!repeat_count(c, tok, star, count - got, &reps))
                return false;
            memmove(tok, star + 1, strlen(star + 1) + 1);
        }
        /* FORTRAN's D exponent reads as E. */
        for (char *p = tok; *p != '\0'; p++) {
            if (*p == 'd' || *p == 'D')
                *p = 'E';
        }
        v = strtod(tok, &end);
        if (end == tok || *end != '\0' || !isfinite(v)) {
            card_error(c, "value %d is '%s', not a number", got + 1, tok);
            return false;
        }
        for (int r = 0; r < reps; r++)
            out[got++] = v;
    }
    return true;
}

/* A fixed-column READ: count values in fields of `width` columns, `per_line`
 * to a line, each with one implied decimal if it has no point. */
static bool read_fixed(struct card *c, double *out, int count, int per_line, int width)
{
    int got = 0;

    while (got < count) {
        size_t len;

        if (!next_line(c)) {
            card_error(c, "the deck ends after %d of its %d fixed-column values", got, count);
            return false;
        }
        if (got == 0)
            c->item_line[c->read_no] = c->line;
        len = strlen(c->buf);
        for (int k = 0; k < per_line && got < count; k++) {
            char field[16];
            size_t at = (size_t)(k * width);
            char *p, *end;
            double v;

            memset(field, 0, sizeof field);
            if (at < len)
                memcpy(field, c->buf + at, len - at < (size_t)width ? len - at : (size_t)width);
            p = field;
            while (*p == ' ')
                p++;
            if (*p == '\0') {
                out[got++] = 0.0;   /* a blank field reads as zero */
                continue;
            }
            for (char *q = p; *q != '\0'; q++) {
                if (*q == ' ')
                    *q = '0';   /* FORTRAN reads embedded blanks as zeros */
            }
            v = strtod(p, &end);
            if (end == p || *end != '\0' || !isfinite(v)) {
                card_error(c, "columns %zu-%zu hold '%s', not an F%d.1 number", at + 1,
                           at + (size_t)width, field, width);
                return false;
            }
            out[got++] = strchr(p, '.') != NULL ? v : v / 10.0;
        }
    }
    return true;
}

/* A value that must be a whole number. */
static bool whole(struct card *c, double v, const char *name, int lo, int hi, int *out)
{
    if (v != floor(v) || v < lo || v > hi) {
        card_error(c, "%s is %g; expected a whole number from %d to %d", name, v, lo, hi);
        return false;
    }
    *out = (int)v;
    return true;
}

/* Which READ gave each deck key, for the messages of the validation. */
struct card_key {
    const char *section, *key, *symbol;
    int read_no;
};

static const struct card_key card_keys[] = {
    { "vehicle", "drag_coefficient", "CD", 1 },
    { "vehicle", "frontal_area_m2", "FA", 1 },
    { "vehicle", "payload_kg", "PM", 1 },
    { "vehicle", "fixed_mass_kg", "FM", 1 },
    { "environment", "ambient_temperature_c", "TMP", 2 },
    { "environment", "electricity_cost_per_kwh", "ECOST", 2 },
    { "environment", "fuel_cost_per_litre", "FCOST", 2 },
    { "vehicle", "rolling_radius_m", "RR", 3 },
    { "vehicle", "rolling_coefficient", "CR", 3 },
    { "vehicle", "axle_ratio", "AR", 3 },
    { "vehicle", "max_design_speed_kmh", "VMAX", 3 },
    { "transmission", "gear_ratios", "GR", 4 },
    { "transmission", "upshift_rpm", "UPSHFT", 5 },
    { "transmission", "downshift_rpm", "DNSHFT", 5 },
    { "transmission", "rated_power_kw", "PRATT", 4 },
    { "transmission", "speed_ratios", "TSTP", 5 },
    { "transmission", "efficiency_pct", "ETAT", 6 },
    { "motor", "type", "MTYP", 7 },
    { "motor", "k_star_ohm_per_rpm", "KMOT", 7 },
    { "motor", "armature_resistance_ohm", "RARM", 7 },
    { "motor", "field_resistance_ohm", "RFLD", 7 },
    { "motor", "rated_power_kw", "PRATM", 7 },
    { "motor", "max_power_ratio", "IPMAX", 7 },
    { "motor", "max_armature_current_a", "AMAX", 7 },
    { "motor", "base_speed_rpm", "BSPD", 7 },
    { "motor", "efficiency_speeds_rpm", "RMSTP", 8 },
    { "motor", "efficiency_pct", "ETAM", 9 },
    { "controller", "voltage_fractions", "CSTP", 12 },
    { "controller", "source_resistances_ohm", "RBAT", 12 },
    { "controller", "source_resistance_ohm", "RBAT", 12 },
    { "battery", "nominal_voltage_v", "VNOM", 13 },
    { "battery", "mass_kg", "BM", 13 },
    { "hybrid", "speed_ratio", "HR", 15 },
    { "hybrid", "coupling_efficiency_pct", "ETAH", 15 },
    { "hybrid", "engagement_speed_kmh", "VH", 15 },
    { "hybrid", "gear", "ISH", 15 },
    { "schedule", "time_step_s", "T", 16 },
    { "program", "max_discharge_pct", "DSMAX", 20 },
    { "program", "max_speed_deviation_kmh", "DVMAX", 20 },
};

/* The READs in the order of docs/design.md §13, numbered for the messages. */
static const char *const read_names[] = {
    [1] = "CD FA PM FM",
    [2] = "TMP ECOST FCOST",
    [3] = "RR CR AR IS VMAX",
    [4] = "GR(1..IS) or PRATT ITSTP",
    [5] = "UPSHFT DNSHFT or TSTP(1..ITSTP)",
    [6] = "ETAT, 10F5.1",
    [7] = "MTYP KMOT RARM RFLD PRATM IPMAX AMAX BSPD IMSTP",
    [8] = "RMSTP(1..IMSTP)",
    [9] = "ETAM, 10F5.1",
    [10] = "CTYP",
    [11] = "ICSTP",
    [12] = "CSTP(1..ICSTP) RBAT(1..ICSTP) or RBAT(1)",
    [13] = "VNOM BM",
    [14] = "IHYB",
    [15] = "HR ETAH VH ISH",
    [16] = "T NDATA",
    [17] = "speeds, 18F4.1",
    [18] = "CONV",
    [19] = "IPROG",
    [20] = "DSMAX DVMAX",
};

static void begin_n(struct card *c, int n)
{
    begin(c, n, read_names[n]);
}

/* The validation reports against deck keys; a card deck names its READs. */
static void remap_diags(struct card *c, int first)
{
    for (int i = first; i < c->diags->count; i++) {
        struct sim_diag *e = &c->diags->d[i];

        for (size_t k = 0; k < sizeof card_keys / sizeof card_keys[0]; k++) {
            if (strcmp(card_keys[k].section, e->section) == 0
                && strcmp(card_keys[k].key, e->key) == 0) {
                e->line = c->item_line[card_keys[k].read_no];
                snprintf(e->item, sizeof e->item, "READ %d (%s) %s", card_keys[k].read_no,
                         read_names[card_keys[k].read_no], card_keys[k].symbol);
                break;
            }
        }
    }
}

static bool read_vehicle(struct card *c, struct sim_config *cfg)
{
    double v[9];
    int is, imstp;

    begin_n(c, 1);
    if (!read_list(c, v, 4))
        return false;
    cfg->vehicle.drag_coefficient = v[0];
    cfg->vehicle.frontal_area_m2 = v[1];
    cfg->vehicle.payload_kg = v[2];
    cfg->vehicle.fixed_mass_kg = v[3];
    begin_n(c, 2);
    if (!read_list(c, v, 3))
        return false;
    cfg->env.temperature_c = v[0];
    cfg->env.electricity_cost_per_kwh = v[1];
    cfg->env.fuel_cost_per_litre = v[2];
    begin_n(c, 3);
    if (!read_list(c, v, 5) || !whole(c, v[3], "IS", 0, SIM_MAX_GEARS, &is))
        return false;
    cfg->vehicle.rolling_radius_m = v[0];
    cfg->vehicle.rolling_coefficient = v[1];
    cfg->vehicle.axle_ratio = v[2];
    cfg->vehicle.max_speed_kmh = v[4];
    /* IS: the count of gears, or 0 for a CVT. */
    cfg->trans.kind = sim_transmission_kind_card(is > 0 ? 1 : 0);
    if (is > 0) {
        cfg->trans.gears = is;
        begin_n(c, 4);
        if (!read_list(c, cfg->trans.ratios, is))
            return false;
        begin_n(c, 5);
        if (!read_list(c, v, 2))
            return false;
        cfg->trans.upshift_rpm = v[0];
        cfg->trans.downshift_rpm = v[1];
    } else {
        int rows;

        begin_n(c, 4);
        if (!read_list(c, v, 2) || !whole(c, v[1], "ITSTP", 1, SIM_CVT_MAX_ROWS, &rows))
            return false;
        cfg->trans.cvt_rated_kw = v[0];
        cfg->trans.cvt_rows = rows;
        begin_n(c, 5);
        if (!read_list(c, cfg->trans.cvt_speed_ratios, rows))
            return false;
        begin_n(c, 6);
        for (int i = 0; i < rows; i++) {
            if (!read_fixed(c, cfg->trans.cvt_eff_pct[i], SIM_CVT_COLS, 10, 5))
                return false;
        }
    }
    begin_n(c, 7);
    if (!read_list(c, v, 9))
        return false;
    if (v[0] != 0.0 && v[0] != 1.0) {
        card_error(c, "MTYP is %g; expected 0 (shunt) or 1 (series)", v[0]);
        return false;
    }
    cfg->motor.kind = sim_motor_kind_card((int)v[0]);
    cfg->motor.k_star = v[1];
    cfg->motor.armature_ohm = v[2];
    cfg->motor.field_ohm = v[3];
    cfg->motor.rated_kw = v[4];
    cfg->motor.max_power_ratio = v[5];
    cfg->motor.max_current_a = v[6];
    cfg->motor.base_rpm = v[7];
    if (!whole(c, v[8], "IMSTP", 1, SIM_MOTOR_MAX_ROWS, &imstp))
        return false;
    cfg->motor.eff_rows = imstp;
    begin_n(c, 8);
    if (!read_list(c, cfg->motor.eff_rpm, imstp))
        return false;
    begin_n(c, 9);
    for (int i = 0; i < imstp; i++) {
        if (!read_fixed(c, cfg->motor.eff_pct[i], SIM_MOTOR_COLS, 10, 5))
            return false;
    }
    return true;
}

static bool read_power(struct card *c, struct sim_config *cfg)
{
    double v[2 * SIM_MAX_STEPS];
    int ctyp, steps, ihyb;

    begin_n(c, 10);
    if (!read_list(c, v, 1) || !whole(c, v[0], "CTYP", 1, 2, &ctyp))
        return false;
    cfg->ctl.kind = sim_stage_kind_card(ctyp);
    if (ctyp == 1) {
        /* The card deck's step controller: ICSTP, then its fractions and resistances. */
        begin_n(c, 11);
        if (!read_list(c, v, 1) || !whole(c, v[0], "ICSTP", 1, SIM_MAX_STEPS, &steps))
            return false;
        cfg->ctl.steps = steps;
        begin_n(c, 12);
        if (!read_list(c, v, 2 * steps))
            return false;
        for (int i = 0; i < steps; i++) {
            cfg->ctl.fractions[i] = v[i];
            cfg->ctl.resistances_ohm[i] = v[steps + i];
        }
    } else {
        begin_n(c, 12);
        if (!read_list(c, v, 1))
            return false;
        cfg->ctl.chopper_resistance_ohm = v[0];
    }
    begin_n(c, 13);
    if (!read_list(c, v, 2))
        return false;
    cfg->battery.nominal_v = v[0];
    cfg->battery.mass_kg = v[1];
    begin_n(c, 14);
    if (!read_list(c, v, 1) || !whole(c, v[0], "IHYB", 0, 1, &ihyb))
        return false;
    cfg->hybrid.present = ihyb == 1;
    if (ihyb == 1) {
        double h[4];

        begin_n(c, 15);
        if (!read_list(c, h, 4) || !whole(c, h[3], "ISH", 1, SIM_MAX_GEARS, &cfg->hybrid.gear))
            return false;
        cfg->hybrid.speed_ratio = h[0];
        cfg->hybrid.coupling_pct = h[1];
        cfg->hybrid.engage_kmh = h[2];
    }
    return true;
}

/* READs 16-18: T, NDATA; the speeds in 18F4.1 with the 99.9 end marker
 * after the last; CONV.  The program inserts the starting speed 0 itself. */
static bool read_speeds(struct card *c, struct sim_config *cfg, enum sim_compat compat,
                        struct sim_schedule **out)
{
    double v[2], *speeds, *t, conv;
    int ndata, fields, n;
    enum sim_status st;

    begin_n(c, 16);
    if (!read_list(c, v, 2) || !whole(c, v[1], "NDATA", 1, CARD_MAX_SPEEDS, &ndata))
        return false;
    if (!(v[0] > 0.0 && v[0] <= 10.0)) {
        card_error(c, "T is %g s; expected a time increment above 0 and at most 10 s", v[0]);
        return false;
    }
    cfg->schedule.time_step_s = v[0];
    fields = (ndata / 18 + 1) * 18;
    speeds = malloc((size_t)fields * sizeof *speeds);
    t = malloc((size_t)(fields + 1) * sizeof *t);
    if (speeds == NULL || t == NULL) {
        free(speeds);
        free(t);
        card_error(c, "out of memory");
        return false;
    }
    begin_n(c, 17);
    if (!read_fixed(c, speeds, fields, 18, 4)) {
        free(speeds);
        free(t);
        return false;
    }
    /* The listing stops at the first value of 99.9 or more. */
    for (n = 0; n < fields && speeds[n] < CARD_END_MARKER; n++)
        ;
    if (n == fields || n > ndata || (n < ndata && n == 0)) {
        card_error(c, "no %.1f end marker after the %d speeds of NDATA", CARD_END_MARKER, ndata);
        free(speeds);
        free(t);
        return false;
    }
    begin_n(c, 18);
    if (!read_list(c, &conv, 1) || (conv != 0.0 && conv != 1.0)) {
        if (c->diags->count == 0)
            card_error(c, "CONV is %g; expected 0 (speeds in mph) or 1 (km/h)", conv);
        free(speeds);
        free(t);
        return false;
    }
    /* VX(1) = 0 at t = 0, then each card value at T, 2T, ... */
    memmove(speeds + 1, speeds, (size_t)n * sizeof *speeds);
    speeds[0] = 0.0;
    for (int i = 0; i <= n; i++) {
        t[i] = i * cfg->schedule.time_step_s;
        if (conv == 0.0)
            speeds[i] *= sim_mile_km(compat);
    }
    st = sim_schedule_from_points(t, speeds, (size_t)n + 1, "card deck", out);
    free(speeds);
    free(t);
    if (st != SIM_OK) {
        card_error(c, "the speeds do not make a schedule (negative speed?)");
        return false;
    }
    return true;
}

static bool read_program(struct card *c, struct sim_config *cfg)
{
    double v[2];
    int iprog;

    begin_n(c, 19);
    if (!read_list(c, v, 1) || !whole(c, v[0], "IPROG", 0, 1, &iprog))
        return false;
    cfg->program.option = iprog == 1 ? SIM_PROGRAM_DESIGN : SIM_PROGRAM_EVALUATE;
    if (iprog == 1) {
        begin_n(c, 20);
        if (!read_list(c, v, 2))
            return false;
        cfg->program.max_discharge_pct = v[0];
        cfg->program.max_deviation_kmh = v[1];
    }
    return true;
}

bool sim_text_is_card_deck(const char *text, size_t len)
{
    size_t i = 0;

    /* The first line that is not blank: a card deck opens with numbers. */
    while (i < len && isspace((unsigned char)text[i]))
        i++;
    if (i >= len)
        return false;
    return isdigit((unsigned char)text[i]) || text[i] == '.' || text[i] == '-' || text[i] == '+';
}

enum sim_status sim_card_parse(const char *text, size_t len, enum sim_compat compat,
                               struct sim_config *cfg, struct sim_schedule **schedule,
                               struct sim_diags *diags)
{
    struct card c;
    int first;

    memset(&c, 0, sizeof c);
    c.text = text;
    c.len = len;
    c.diags = diags;
    diags->count = 0;
    diags->dropped = 0;
    *schedule = NULL;
    if (memchr(text, '\0', len) != NULL) {
        diag_add(diags, 0, "", "", "binary data; a card deck is text");
        return SIM_EDECK;
    }
    cfg->schedule.cycle = SIM_CYCLE_FILE;
    snprintf(cfg->schedule.file, sizeof cfg->schedule.file, "(card deck)");
    cfg->program.compat = compat;
    if (!read_vehicle(&c, cfg) || !read_power(&c, cfg) || !read_speeds(&c, cfg, compat, schedule)
        || !read_program(&c, cfg)) {
        sim_schedule_free(*schedule);
        *schedule = NULL;
        return SIM_EDECK;
    }
    /* Nothing may follow the last READ but blank lines. */
    while (next_line(&c)) {
        const char *p = c.buf;

        while (isspace((unsigned char)*p))
            p++;
        if (*p != '\0') {
            c.read_no = 19;
            c.what = "end of the deck";
            diag_add(diags, c.line, "", "", "text after the last READ (IPROG and its limits)");
            break;
        }
    }
    first = diags->count;
    if (first == 0)
        sim_config_validate(cfg, diags);
    remap_diags(&c, first);
    diag_sort(diags);
    if (diags->count > 0) {
        sim_schedule_free(*schedule);
        *schedule = NULL;
        return SIM_EDECK;
    }
    return SIM_OK;
}
