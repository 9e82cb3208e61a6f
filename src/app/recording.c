/*
 * recording.c - reading and writing saved drives (recording.h).  The format
 * is line by line, a keyword first:
 *
 *   evsim-recording 1
 *   version 0.2.0
 *   kind drive | run
 *   deck-name NAME
 *   option ARG                  (each run option, in order)
 *   step SECONDS
 *   deck N                      (then the deck's N lines, verbatim)
 *   schedule N NAME             (optional: then N lines "t_s kmh")
 *   script N NAME               (format 2, optional: a Lua controller's N lines)
 *   events N                    (then N lines "K T pedal NOTCH", "K T clutch -1|0|1",
 *                                "K T driver WHO VARIANT [SOURCE]",
 *                                "K T command STEP MOTOR_V BRAKE CLUTCH" (format 2):
 *                                K increments run before it, T the simulation time)
 *   stopped                     (format 3, optional: saved before its end, the result
 *                                where it stopped)
 *   result K TIME KM KWH PCT HASH
 *   end
 *
 * Numbers are written with 17 significant digits, so they read back to the
 * same doubles.  Lines starting with # are comments.  A name, an option or a
 * source holding a backslash or a control character (a newline would end
 * its line) is written escaped, \\ \n \r \t or \xHH, in format 3; formats 1
 * and 2 read them as they stand.
 */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "build-config.h"
#include "cli.h"
#include "fail.h"
#include "recording.h"

/* The driver events name who takes the wheel by the class's name, "you" for
 * nobody: the names are the table's (sim_driver_class_find), never positions. */
#define RECORDING_YOU "you"

/* Would s break its line, or read back otherwise, written as it stands? */
static bool needs_escape(const char *s)
{
    for (; s != NULL && *s != '\0'; s++)
        if (*s == '\\' || (unsigned char)*s < 0x20 || *s == 0x7f)
            return true;
    return false;
}

/* Does any string of r need format 3's escapes? */
static bool any_escaped(const struct recording *r)
{
    if (needs_escape(r->deck_name) || (r->points > 0 && needs_escape(r->schedule_name))
        || (r->script_text != NULL && needs_escape(r->script_name)))
        return true;
    for (int i = 0; i < r->argc; i++)
        if (needs_escape(r->argv[i]))
            return true;
    for (size_t i = 0; i < r->n_events; i++)
        if (needs_escape(r->events[i].source))
            return true;
    return false;
}

int recording_format_of(const struct recording *r)
{
    if (r->format >= 3 || r->stopped || any_escaped(r))
        return 3;
    if (r->format >= 2 || r->script_text != NULL)
        return 2;
    for (size_t i = 0; i < r->n_events; i++) {
        if (r->events[i].kind == EVENT_COMMAND || r->events[i].source != NULL)
            return 2;
    }
    return 1;
}

/* s on its line: escaped in format 3, as it stands before. */
static void put_string(FILE *f, const char *s, int format)
{
    if (format < 3) {
        fputs(s, f);
        return;
    }
    for (; *s != '\0'; s++) {
        unsigned char c = (unsigned char)*s;

        if (c == '\\')
            fputs("\\\\", f);
        else if (c == '\n')
            fputs("\\n", f);
        else if (c == '\r')
            fputs("\\r", f);
        else if (c == '\t')
            fputs("\\t", f);
        else if (c < 0x20 || c == 0x7f)
            fprintf(f, "\\x%02x", c);
        else
            fputc(c, f);
    }
}

int recording_write(FILE *f, const struct recording *r)
{
    int format = recording_format_of(r);

    if (recording_write_head(f, r, "evsim-recording", format) != 0)
        return -1;
    fprintf(f, "events %zu\n", r->n_events);
    for (size_t i = 0; i < r->n_events; i++)
        recording_write_event(f, &r->events[i], r->dt, format);
    if (r->stopped && r->has_result)
        fprintf(f, "stopped\n");
    if (r->has_result)
        fprintf(f, "result %ld %.17g %.17g %.17g %.17g %016llx\n", r->result.increments,
                r->result.time_s, r->result.distance_km, r->result.battery_kwh,
                r->result.discharge_pct, r->result.trace_hash);
    fprintf(f, "end\n");
    return ferror(f) ? -1 : 0;
}

/* The reader's place in the text. */
struct reader {
    const char *p, *end;
    const char *file;
    int line;
    struct fail *why;
    char buf[4096];
};

static int fail(struct reader *rd, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* What is wrong, at the file's line. */
static int fail(struct reader *rd, const char *fmt, ...)
{
    char what[512], where[FAIL_WHERE_MAX];
    va_list ap;

    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    snprintf(where, sizeof where, "%s:%d", rd->file, rd->line);
    fail_add(rd->why, EXIT_BAD_INPUT, where, "%s", what);
    return -1;
}

/* The next line (without its newline) into rd->buf; false at the end. */
static bool next_raw(struct reader *rd)
{
    const char *nl;
    size_t n;

    if (rd->p >= rd->end)
        return false;
    nl = memchr(rd->p, '\n', (size_t)(rd->end - rd->p));
    n = nl != NULL ? (size_t)(nl - rd->p) : (size_t)(rd->end - rd->p);
    if (n > 0 && rd->p[n - 1] == '\r')
        n--;
    if (n >= sizeof rd->buf)
        n = sizeof rd->buf - 1;
    memcpy(rd->buf, rd->p, n);
    rd->buf[n] = '\0';
    rd->p = nl != NULL ? nl + 1 : rd->end;
    rd->line++;
    return true;
}

/* The next line that is not a comment or blank. */
static bool next_line(struct reader *rd)
{
    while (next_raw(rd)) {
        if (rd->buf[0] != '#' && rd->buf[strspn(rd->buf, " \t")] != '\0')
            return true;
    }
    return false;
}

/* "KEY VALUE": the value after key, or NULL if the line is another key. */
static const char *value_of(const char *line, const char *key)
{
    size_t n = strlen(key);

    if (strncmp(line, key, n) != 0 || (line[n] != ' ' && line[n] != '\0'))
        return NULL;
    return line[n] == ' ' ? line + n + 1 : line + n;
}

/* The lines the rest of the file has: what any count in it can be. */
static size_t lines_left(const struct reader *rd)
{
    size_t n = 0;

    for (const char *p = rd->p; p < rd->end; p++) {
        p = memchr(p, '\n', (size_t)(rd->end - p));
        if (p == NULL)
            return n + 1;
        n++;
    }
    return n;
}

/* A count of what follows, one a line: within the format's limit, and no
 * more than the file's lines left, before anything is allocated for it. */
static int check_count(struct reader *rd, const char *what, size_t n, size_t max)
{
    size_t left;

    if (n > max)
        return fail(rd, "%s: %zu is more than a recording holds (%zu at most)", what, n, max);
    left = lines_left(rd);
    if (n > left)
        return fail(rd, "%s: %zu, but the file has only %zu lines after this one (is it cut "
                        "short?)",
                    what, n, left);
    return 0;
}

/* A string as the file has it (s, the rest of its line) into out: format
 * 3's escapes undone, earlier formats' strings as they stand.  False for an
 * escape that is not one, or one that would end the string (\x00). */
static bool take_string(const struct reader *rd, const struct recording *r, const char *s,
                        char *out, size_t size)
{
    size_t n = 0;

    if (r->format < 3) {
        snprintf(out, size, "%s", s);
        return true;
    }
    (void)rd;
    for (; *s != '\0' && n + 1 < size; s++) {
        unsigned int c = (unsigned char)*s;

        if (c == '\\') {
            s++;
            if (*s == '\\')
                c = '\\';
            else if (*s == 'n')
                c = '\n';
            else if (*s == 'r')
                c = '\r';
            else if (*s == 't')
                c = '\t';
            else if (*s == 'x' && isxdigit((unsigned char)s[1]) && isxdigit((unsigned char)s[2])
                     && sscanf(s + 1, "%2x", &c) == 1 && c != 0)
                s += 2;
            else
                return false;
        }
        out[n++] = (char)c;
    }
    out[n] = '\0';
    return true;
}

static bool to_double(const char *s, double *out)
{
    char *end;

    errno = 0;
    *out = strtod(s, &end);
    return end != s && *end == '\0' && errno == 0 && isfinite(*out);
}

static bool to_count(const char *s, size_t *out)
{
    char *end;
    unsigned long long v;

    if (*s < '0' || *s > '9')
        return false;
    errno = 0;
    v = strtoull(s, &end, 10);
    if (*end != '\0' || errno != 0 || v > (1ULL << 31))
        return false;
    *out = (size_t)v;
    return true;
}

static int expect_key(struct reader *rd, const char *key, const char **val)
{
    if (!next_line(rd))
        return fail(rd, "the file ends before '%s' (is it cut short?)", key);
    *val = value_of(rd->buf, key);
    if (*val == NULL)
        return fail(rd, "expected '%s', found '%.40s'", key, rd->buf);
    return 0;
}

/* N lines verbatim (a deck, a script) into *out, NUL-terminated. */
static int read_lines(struct reader *rd, const char *what, size_t lines, char **out,
                      size_t *out_len)
{
    size_t cap = 4096, len = 0;
    char *text;

    if (check_count(rd, what, lines, RECORDING_MAX_LINES) != 0)
        return -1;
    text = malloc(cap);
    if (text == NULL)
        return fail(rd, "out of memory");
    for (size_t i = 0; i < lines; i++) {
        const char *nl;
        size_t n;

        if (rd->p >= rd->end) {
            free(text);
            return fail(rd, "the %s ends after %zu of its %zu lines (is the file cut short?)", what,
                        i, lines);
        }
        nl = memchr(rd->p, '\n', (size_t)(rd->end - rd->p));
        n = nl != NULL ? (size_t)(nl - rd->p) : (size_t)(rd->end - rd->p);
        while (len + n + 2 > cap) {
            char *t = realloc(text, cap * 2);

            if (t == NULL) {
                free(text);
                return fail(rd, "out of memory");
            }
            text = t;
            cap *= 2;
        }
        memcpy(text + len, rd->p, n);
        len += n;
        text[len++] = '\n';
        rd->p = nl != NULL ? nl + 1 : rd->end;
        rd->line++;
    }
    text[len] = '\0';
    *out = text;
    *out_len = len;
    return 0;
}

static int read_schedule(struct reader *rd, struct recording *r, size_t n)
{
    if (check_count(rd, "schedule", n, SIM_SCHEDULE_MAX_POINTS) != 0)
        return -1;
    r->point_t = malloc((n ? n : 1) * sizeof *r->point_t);
    r->point_kmh = malloc((n ? n : 1) * sizeof *r->point_kmh);
    if (r->point_t == NULL || r->point_kmh == NULL)
        return fail(rd, "out of memory");
    for (size_t i = 0; i < n; i++) {
        char *sp;

        if (!next_line(rd))
            return fail(rd, "the schedule ends after %zu of its %zu points (is the file cut short?)",
                        i, n);
        sp = strchr(rd->buf, ' ');
        if (sp == NULL)
            return fail(rd, "a schedule point: expected 'seconds km/h'");
        *sp = '\0';
        if (!to_double(rd->buf, &r->point_t[i]) || !to_double(sp + 1, &r->point_kmh[i]))
            return fail(rd, "a schedule point: expected two numbers, 'seconds km/h'");
    }
    r->points = n;
    return 0;
}

/* A string the recording keeps (a driver event's source). */
static const char *keep_string(struct recording *r, const char *text)
{
    char **more = realloc(r->strings, (r->n_strings + 1) * sizeof *more);
    char *copy = strdup(text);

    if (more != NULL)
        r->strings = more;
    if (more == NULL || copy == NULL) {
        free(copy);
        return NULL;
    }
    r->strings[r->n_strings++] = copy;
    return copy;
}

/* "STEP MOTOR_V BRAKE CLUTCH": what a controller of the user's own asked. */
static bool read_command(const char *v, struct sim_command *cmd)
{
    char mv[40], br[40];
    int step, clutch, n = 0;
    double motor_v, brake;

    if (sscanf(v, "%d %39s %39s %d%n", &step, mv, br, &clutch, &n) != 4 || v[n] != '\0'
        || !to_double(mv, &motor_v) || !to_double(br, &brake) || step < 0
        || step > SIM_MAX_STEPS || motor_v < 0.0 || brake < 0.0 || brake > 1.0 || clutch < -1
        || clutch > 1)
        return false;
    *cmd = (struct sim_command){ step, motor_v, brake, clutch };
    return true;
}

static int read_event(struct reader *rd, struct recording *r, struct session_event *e)
{
    char kind[16], who[16];
    long k;
    double t;
    int a, b, n = 0, m = 0;

    if (sscanf(rd->buf, "%ld %lf %15s %n", &k, &t, kind, &n) < 3 || n == 0 || k < 0)
        return fail(rd, "an event: expected 'INCREMENT SECONDS pedal|clutch|driver ...'");
    memset(e, 0, sizeof *e);
    e->k = k;
    if (strcmp(kind, "command") == 0 && r->format >= 2) {
        e->kind = EVENT_COMMAND;
        if (!read_command(rd->buf + n, &e->cmd))
            return fail(rd, "command: expected 'STEP MOTOR_V BRAKE CLUTCH' (a step of 0 to %d, "
                            "volts, a brake of 0 to 1, a clutch of -1, 0 or 1)",
                        SIM_MAX_STEPS);
        return 0;
    }
    if (strcmp(kind, "pedal") == 0 && sscanf(rd->buf + n, "%d", &a) == 1
        && a >= -PEDAL_BRAKE_NOTCHES && a <= SIM_MAX_STEPS + PEDAL_MOST_NOTCHES) {
        e->kind = EVENT_PEDAL;
        e->a = a;
        return 0;
    }
    if (strcmp(kind, "clutch") == 0 && sscanf(rd->buf + n, "%d", &a) == 1 && a >= -1 && a <= 1) {
        e->kind = EVENT_CLUTCH;
        e->a = a;
        return 0;
    }
    if (strcmp(kind, "driver") == 0 && sscanf(rd->buf + n, "%15s %d%n", who, &b, &m) == 2) {
        const char *source = rd->buf + n + m;
        char names[200];

        e->kind = EVENT_DRIVER;
        e->a = b;
        e->driver = sim_driver_class_find(who);
        /* A controller of the user's own names its file or command. */
        if (*source == ' ' && source[1] != '\0' && r->format >= 2) {
            char text[sizeof rd->buf];

            if (!take_string(rd, r, source + 1, text, sizeof text))
                return fail(rd, "driver: its source has an escape that is not one (\\\\, \\n, "
                                "\\r, \\t or \\xHH)");
            e->source = keep_string(r, text);
            if (e->source == NULL)
                return fail(rd, "out of memory");
        }
        if (e->driver != NULL || strcmp(who, RECORDING_YOU) == 0)
            return 0;
        snprintf(names, sizeof names, RECORDING_YOU);
        for (size_t i = 0; sim_driver_class_at(i) != NULL; i++) {
            size_t used = strlen(names);

            snprintf(names + used, sizeof names - used, "%s%s",
                     sim_driver_class_at(i + 1) != NULL ? ", " : " or ",
                     sim_driver_class_at(i)->name);
        }
        return fail(rd, "driver '%s': expected %s", who, names);
    }
    return fail(rd, "an event: expected 'INCREMENT SECONDS pedal NOTCH', "
                    "'INCREMENT SECONDS clutch -1|0|1' or 'INCREMENT SECONDS driver WHO VARIANT'");
}

static int read_events(struct reader *rd, struct recording *r, size_t n)
{
    if (check_count(rd, "events", n, RECORDING_MAX_EVENTS) != 0)
        return -1;
    r->events = calloc(n ? n : 1, sizeof *r->events);
    if (r->events == NULL)
        return fail(rd, "out of memory");
    for (size_t i = 0; i < n; i++) {
        if (!next_line(rd))
            return fail(rd, "the events end after %zu of %zu (is the file cut short?)", i, n);
        if (read_event(rd, r, &r->events[i]) != 0)
            return -1;
        if (i > 0 && r->events[i].k < r->events[i - 1].k)
            return fail(rd, "events must be in order: increment %ld after %ld", r->events[i].k,
                        r->events[i - 1].k);
        r->n_events = i + 1;
    }
    return 0;
}

static int read_result(struct reader *rd, struct recording *r, const char *v)
{
    struct recording_result *res = &r->result;
    char t[32], km[32], kwh[32], pct[32];
    unsigned long long hash;

    if (sscanf(v, "%ld %31s %31s %31s %31s %llx", &res->increments, t, km, kwh, pct, &hash) != 6
        || !to_double(t, &res->time_s) || !to_double(km, &res->distance_km)
        || !to_double(kwh, &res->battery_kwh) || !to_double(pct, &res->discharge_pct))
        return fail(rd, "result: expected 'INCREMENTS SECONDS KM KWH PERCENT HASH'");
    res->trace_hash = hash;
    r->has_result = true;
    return 0;
}

/* The head both a recording and a journal begin with, up to and with the
 * schedule; leaves the next line in rd->buf. */
static int parse_head(struct reader *rd, struct recording *r, const char *magic)
{
    char option[sizeof rd->buf];
    const char *v;
    size_t n;

    if (!next_line(rd) || (v = value_of(rd->buf, magic)) == NULL)
        return fail(rd,
                    "not an %s: one begins '%s N', N from 1 to %d, the formats evsim writes "
                    "(evsim-recording(5))",
                    strcmp(magic, "evsim-journal") == 0 ? "evsim journal" : "evsim recording",
                    magic, RECORDING_FORMAT);
    if (sscanf(v, "%d", &r->format) != 1 || r->format < 1)
        return fail(rd, "evsim-recording: expected a format number");
    if (r->format > RECORDING_FORMAT)
        return fail(rd, "format %d is newer than this evsim reads (%d); a newer evsim made it",
                    r->format, RECORDING_FORMAT);
    if (expect_key(rd, "version", &v) != 0)
        return -1;
    snprintf(r->version, sizeof r->version, "%s", v);
    if (expect_key(rd, "kind", &v) != 0)
        return -1;
    if (strcmp(v, "drive") != 0 && strcmp(v, "run") != 0)
        return fail(rd, "kind '%s': expected drive or run", v);
    r->kind = strcmp(v, "run") == 0 ? RECORDING_RUN : RECORDING_DRIVE;
    if (expect_key(rd, "deck-name", &v) != 0)
        return -1;
    if (!take_string(rd, r, v, r->deck_name, sizeof r->deck_name))
        return fail(rd, "deck-name: an escape that is not one (\\\\, \\n, \\r, \\t or \\xHH)");
    for (;;) {
        if (!next_line(rd))
            return fail(rd, "the file ends before 'step' (is it cut short?)");
        if ((v = value_of(rd->buf, "option")) == NULL)
            break;
        if (r->argc == RECORDING_MAX_OPTIONS)
            return fail(rd, "more than %d options", RECORDING_MAX_OPTIONS);
        if (!take_string(rd, r, v, option, sizeof option))
            return fail(rd, "option: an escape that is not one (\\\\, \\n, \\r, \\t or \\xHH)");
        r->argv[r->argc] = strdup(option);
        if (r->argv[r->argc] == NULL)
            return fail(rd, "out of memory");
        r->argc++;
    }
    /* The increments --step allows: a finer one would run a replay for ever. */
    if ((v = value_of(rd->buf, "step")) == NULL || !to_double(v, &r->dt)
        || r->dt < SIM_STEP_MIN_S || r->dt > SIM_STEP_MAX_S)
        return fail(rd, "expected 'step SECONDS' (%g to %g)", SIM_STEP_MIN_S, SIM_STEP_MAX_S);
    if (expect_key(rd, "deck", &v) != 0)
        return -1;
    if (!to_count(v, &n))
        return fail(rd, "deck: expected its number of lines");
    r->deck_line = rd->line;
    if (read_lines(rd, "deck", n, &r->deck_text, &r->deck_len) != 0)
        return -1;
    if (!next_line(rd))
        return fail(rd, "the file ends before 'events' (is it cut short?)");
    if ((v = value_of(rd->buf, "schedule")) != NULL) {
        char count[32];
        const char *sp = strchr(v, ' ');

        snprintf(count, sizeof count, "%.*s", sp != NULL ? (int)(sp - v) : (int)strlen(v), v);
        if (!to_count(count, &n) || n < 2)
            return fail(rd, "schedule: expected its number of points (at least 2) and its name");
        if (!take_string(rd, r, sp != NULL ? sp + 1 : "recorded", r->schedule_name,
                         sizeof r->schedule_name))
            return fail(rd, "schedule: its name has an escape that is not one");
        if (read_schedule(rd, r, n) != 0)
            return -1;
        if (!next_line(rd))
            return fail(rd, "the file ends before 'events' (is it cut short?)");
    }
    if ((v = value_of(rd->buf, "script")) != NULL && r->format >= 2) {
        char count[32];
        const char *sp = strchr(v, ' ');

        snprintf(count, sizeof count, "%.*s", sp != NULL ? (int)(sp - v) : (int)strlen(v), v);
        if (!to_count(count, &n))
            return fail(rd, "script: expected its number of lines and its name");
        if (!take_string(rd, r, sp != NULL ? sp + 1 : "script", r->script_name,
                         sizeof r->script_name))
            return fail(rd, "script: its name has an escape that is not one");
        if (read_lines(rd, "script", n, &r->script_text, &r->script_len) != 0)
            return -1;
        if (!next_line(rd))
            return fail(rd, "the file ends before 'events' (is it cut short?)");
    }
    return 0;
}

static int parse(struct reader *rd, struct recording *r, long *unused)
{
    const char *v;
    size_t n;

    (void)unused;
    if (parse_head(rd, r, "evsim-recording") != 0)
        return -1;
    if ((v = value_of(rd->buf, "events")) == NULL || !to_count(v, &n))
        return fail(rd, "expected 'events N'");
    if (read_events(rd, r, n) != 0)
        return -1;
    if (!next_line(rd))
        return fail(rd, "the file ends before 'end' (is it cut short?)");
    if (r->format >= 3 && value_of(rd->buf, "stopped") != NULL) {
        r->stopped = true;
        if (!next_line(rd) || value_of(rd->buf, "result") == NULL)
            return fail(rd, "stopped: expected 'result' after it, where the drive stopped");
    }
    if ((v = value_of(rd->buf, "result")) != NULL) {
        if (read_result(rd, r, v) != 0)
            return -1;
        if (!next_line(rd))
            return fail(rd, "the file ends before 'end' (is it cut short?)");
    }
    if (value_of(rd->buf, "end") == NULL)
        return fail(rd, "expected 'end', found '%.40s'", rd->buf);
    if (next_line(rd))
        return fail(rd, "text after 'end'");
    return 0;
}

/* Read text with one of the parsers: a text file only, and nothing kept
 * of one that fails. */
static int read_with(int (*parser)(struct reader *, struct recording *, long *), const char *text,
                     size_t len, const char *file, struct recording *out, long *at_k,
                     struct fail *why)
{
    struct reader rd = { text, text + len, file, 0, why, { 0 } };

    memset(out, 0, sizeof *out);
    snprintf(out->file, sizeof out->file, "%s", file);
    if (memchr(text, '\0', len) != NULL) {
        rd.line = 1;
        return fail(&rd, "not a text file");
    }
    if (parser(&rd, out, at_k) != 0) {
        recording_free(out);
        return -1;
    }
    return 0;
}

int recording_parse(const char *text, size_t len, const char *file, struct recording *out,
                    struct fail *why)
{
    return read_with(parse, text, len, file, out, NULL, why);
}

/* A journal's events: appended as they came, "at K" as the drive went on,
 * "restart" when it began again; a last line cut short is the crash's. */
static int parse_journal(struct reader *rd, struct recording *r, long *at_k)
{
    size_t cap = 256;

    if (parse_head(rd, r, "evsim-journal") != 0)
        return -1;
    if (value_of(rd->buf, "journal") == NULL)
        return fail(rd, "expected 'journal'");
    r->events = malloc(cap * sizeof *r->events);
    if (r->events == NULL)
        return fail(rd, "out of memory");
    *at_k = 0;
    while (rd->p < rd->end) {
        const char *v;

        if (memchr(rd->p, '\n', (size_t)(rd->end - rd->p)) == NULL)
            break;   /* the line being written when the drive stopped */
        if (!next_line(rd))
            break;
        if (value_of(rd->buf, "restart") != NULL) {
            r->n_events = 0;
            *at_k = 0;
            continue;
        }
        if ((v = value_of(rd->buf, "at")) != NULL) {
            long k;

            if (sscanf(v, "%ld", &k) != 1 || k < *at_k)
                return fail(rd, "at: expected the increments run so far");
            *at_k = k;
            continue;
        }
        if (r->n_events == cap) {
            struct session_event *e = realloc(r->events, 2 * cap * sizeof *e);

            if (e == NULL)
                return fail(rd, "out of memory");
            r->events = e;
            cap *= 2;
        }
        if (read_event(rd, r, &r->events[r->n_events]) != 0)
            return -1;
        if (r->events[r->n_events].k > *at_k)
            *at_k = r->events[r->n_events].k;
        r->n_events++;
    }
    return 0;
}

int recording_parse_journal(const char *text, size_t len, const char *file,
                            struct recording *out, long *at_k, struct fail *why)
{
    return read_with(parse_journal, text, len, file, out, at_k, why);
}

/* The lines of text[0..len): a last one without its newline counts. */
static size_t count_lines(const char *text, size_t len)
{
    size_t lines = 0;

    for (size_t i = 0; i < len; i++)
        lines += text[i] == '\n';
    return lines + (len > 0 && text[len - 1] != '\n');
}

/* text[0..len) a line at a time, each with its newline. */
static void write_lines(FILE *f, const char *text, size_t len)
{
    const char *p = text, *end = text + len;

    while (p < end) {
        const char *nl = memchr(p, '\n', (size_t)(end - p));
        size_t n = nl != NULL ? (size_t)(nl - p) : (size_t)(end - p);

        fwrite(p, 1, n, f);
        fputc('\n', f);
        p += n + (nl != NULL);
    }
}

int recording_write_head(FILE *f, const struct recording *r, const char *magic, int format)
{
    size_t lines = count_lines(r->deck_text, r->deck_len);

    fprintf(f, "%s %d\n", magic, format);
    fprintf(f, "# A drive saved by evsim %s; 'evsim replay FILE' plays it back.\n", PACKAGE_VERSION);
    fprintf(f, "# See evsim-recording(5).\n");
    fprintf(f, "version %s\n", PACKAGE_VERSION);
    fprintf(f, "kind %s\n", r->kind == RECORDING_RUN ? "run" : "drive");
    fputs("deck-name ", f);
    put_string(f, r->deck_name, format);
    fputc('\n', f);
    for (int i = 0; i < r->argc; i++) {
        fputs("option ", f);
        put_string(f, r->argv[i], format);
        fputc('\n', f);
    }
    fprintf(f, "step %.17g\n", r->dt);
    fprintf(f, "deck %zu\n", lines);
    write_lines(f, r->deck_text, r->deck_len);
    if (r->points > 0) {
        fprintf(f, "schedule %zu ", r->points);
        put_string(f, r->schedule_name, format);
        fputc('\n', f);
        for (size_t i = 0; i < r->points; i++)
            fprintf(f, "%.17g %.17g\n", r->point_t[i], r->point_kmh[i]);
    }
    if (r->script_text != NULL) {
        fprintf(f, "script %zu ", count_lines(r->script_text, r->script_len));
        put_string(f, r->script_name, format);
        fputc('\n', f);
        write_lines(f, r->script_text, r->script_len);
    }
    return ferror(f) ? -1 : 0;
}

int recording_write_event(FILE *f, const struct session_event *e, double dt, int format)
{
    /* The increment is what a replay goes by; the time is for reading. */
    double t = (double)e->k * dt;
    const char *who = e->driver != NULL ? e->driver->name : RECORDING_YOU;
    int w = -1;

    switch (e->kind) {
    case EVENT_PEDAL:
        w = fprintf(f, "%ld %.3f pedal %d\n", e->k, t, e->a);
        break;
    case EVENT_CLUTCH:
        w = fprintf(f, "%ld %.3f clutch %d\n", e->k, t, e->a);
        break;
    case EVENT_DRIVER:
        w = fprintf(f, "%ld %.3f driver %s %d%s", e->k, t, who, e->a, e->source != NULL ? " " : "");
        if (e->source != NULL)
            put_string(f, e->source, format);
        if (fputc('\n', f) == EOF)
            w = -1;
        break;
    case EVENT_COMMAND:
        w = fprintf(f, "%ld %.3f command %d %.17g %.17g %d\n", e->k, t, e->cmd.step,
                    e->cmd.motor_v, e->cmd.brake, e->cmd.clutch);
        break;
    }
    return w < 0 ? -1 : 0;
}

void recording_free(struct recording *r)
{
    free(r->deck_text);
    free(r->script_text);
    for (size_t i = 0; i < r->n_strings; i++)
        free(r->strings[i]);
    free(r->strings);
    for (int i = 0; i < r->argc; i++)
        free(r->argv[i]);
    free(r->point_t);
    free(r->point_kmh);
    free(r->events);
    memset(r, 0, sizeof *r);
}

void recording_result_of(long increments, const struct sim_totals *t,
                         unsigned long long trace_hash, struct recording_result *out)
{
    out->increments = increments;
    out->time_s = t->time_s;
    out->distance_km = t->distance_km;
    out->battery_kwh = t->battery_kwh;
    out->discharge_pct = t->discharge_pct;
    out->trace_hash = trace_hash;
}

void recording_set_result(struct recording *r, long increments, const struct sim_totals *t,
                          unsigned long long trace_hash)
{
    r->has_result = true;
    recording_result_of(increments, t, trace_hash, &r->result);
}

bool recording_same_result(const struct recording_result *a, const struct recording_result *b)
{
    return a->increments == b->increments && a->time_s == b->time_s
           && a->distance_km == b->distance_km && a->battery_kwh == b->battery_kwh
           && a->discharge_pct == b->discharge_pct && a->trace_hash == b->trace_hash;
}
