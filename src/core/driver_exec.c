/*
 * driver_exec.c - any program as a controller (evsim-controller(7)): at each
 * sample one JSON object goes to its standard input, the state as a Lua
 * script sees it and ahead_kmh, the schedule for the next 10 s at 1 s; one
 * line comes back, {"accel": A, "brake": B}.  Before the first, one line
 * tells it the vehicle, {"type": "init", ...}, and asks no answer.  The front end starts the
 * program and moves the lines (sim_driver_host); this file is the protocol.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "driver.h"

#define EXEC_LINE_MAX 4096
#define EXEC_JSON_DEPTH 32
#define EXEC_AHEAD_S 10              /* the program's ahead_kmh: the schedule 1 s .. 10 s on */

struct exec_driver {
    const struct sim_driver_host *host;
    void *link;                      /* the host's handle on the program */
    bool started;                    /* the host started it: it is to be stopped */
};

/* ---- The reply: one JSON object (RFC 8259), read strictly. ---- */

struct json {
    const char *p;
};

static void json_space(struct json *j)
{
    while (*j->p == ' ' || *j->p == '\t' || *j->p == '\n' || *j->p == '\r')
        j->p++;
}

/* Four hex digits: their value, or -1. */
static long json_hex4(const char *p)
{
    long v = 0;

    for (int i = 0; i < 4; i++) {
        int c = p[i];

        v *= 16;
        if (c >= '0' && c <= '9')
            v += c - '0';
        else if (c >= 'a' && c <= 'f')
            v += c - 'a' + 10;
        else if (c >= 'A' && c <= 'F')
            v += c - 'A' + 10;
        else
            return -1;
    }
    return v;
}

/* A string, its text into out with its escapes decoded ("\u0065" is an
 * e), cut to n - 1 bytes; out may be NULL. */
static bool json_string(struct json *j, char *out, size_t n)
{
    static const char plain[] = "\"\\/bfnrt", meant[] = "\"\\/\b\f\n\r\t";
    size_t k = 0;

    if (*j->p != '"')
        return false;
    for (j->p++; *j->p != '"'; j->p++) {
        unsigned char bytes[3];
        int nb = 1;

        if ((unsigned char)*j->p < 0x20)
            return false;
        bytes[0] = (unsigned char)*j->p;
        if (*j->p == '\\') {
            const char *e;

            j->p++;
            if (*j->p == 'u') {
                long u = json_hex4(j->p + 1);

                if (u <= 0)
                    return false;   /* \u0000 would end the text early: refused */
                j->p += 4;
                /* UTF-8 of the code unit (a surrogate stays as it is). */
                if (u < 0x80) {
                    bytes[0] = (unsigned char)u;
                } else if (u < 0x800) {
                    bytes[0] = (unsigned char)(0xc0 | (u >> 6));
                    bytes[1] = (unsigned char)(0x80 | (u & 0x3f));
                    nb = 2;
                } else {
                    bytes[0] = (unsigned char)(0xe0 | (u >> 12));
                    bytes[1] = (unsigned char)(0x80 | ((u >> 6) & 0x3f));
                    bytes[2] = (unsigned char)(0x80 | (u & 0x3f));
                    nb = 3;
                }
            } else if (*j->p != '\0' && (e = strchr(plain, *j->p)) != NULL) {
                bytes[0] = (unsigned char)meant[e - plain];
            } else {
                return false;
            }
        }
        for (int i = 0; i < nb && out != NULL && k + 1 < n; i++)
            out[k++] = (char)bytes[i];
    }
    j->p++;
    if (out != NULL && n > 0)
        out[k] = '\0';
    return true;
}

static bool json_digits(struct json *j)
{
    const char *start = j->p;

    while (*j->p >= '0' && *j->p <= '9')
        j->p++;
    return j->p > start;
}

/* A number as JSON writes it: -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)? */
static bool json_number(struct json *j, double *out)
{
    const char *start = j->p;

    if (*j->p == '-')
        j->p++;
    if (*j->p == '0')
        j->p++;
    else if (!json_digits(j))
        return false;
    if (*j->p == '.') {
        j->p++;
        if (!json_digits(j))
            return false;
    }
    if (*j->p == 'e' || *j->p == 'E') {
        j->p++;
        if (*j->p == '+' || *j->p == '-')
            j->p++;
        if (!json_digits(j))
            return false;
    }
    *out = strtod(start, NULL);
    return isfinite(*out);
}

static bool json_value(struct json *j, int depth);

/* An object or array: its members or elements, whatever they hold. */
static bool json_members(struct json *j, int depth, char close)
{
    j->p++;
    json_space(j);
    if (*j->p == close) {
        j->p++;
        return true;
    }
    for (;;) {
        if (close == '}') {
            if (!json_string(j, NULL, 0))
                return false;
            json_space(j);
            if (*j->p++ != ':')
                return false;
        }
        if (!json_value(j, depth + 1))
            return false;
        json_space(j);
        if (*j->p == close) {
            j->p++;
            return true;
        }
        if (*j->p++ != ',')
            return false;
    }
}

static bool json_value(struct json *j, int depth)
{
    double v;

    json_space(j);
    if (depth > EXEC_JSON_DEPTH)
        return false;
    switch (*j->p) {
    case '"':
        return json_string(j, NULL, 0);
    case '{':
        return json_members(j, depth, '}');
    case '[':
        return json_members(j, depth, ']');
    case 't':
        return strncmp(j->p, "true", 4) == 0 ? (j->p += 4, true) : false;
    case 'f':
        return strncmp(j->p, "false", 5) == 0 ? (j->p += 5, true) : false;
    case 'n':
        return strncmp(j->p, "null", 4) == 0 ? (j->p += 4, true) : false;
    default:
        return json_number(j, &v);
    }
}

/* {"accel": A, "brake": B}: A a number, B a number or left out (0); other
 * members are let be, so a program may say more.  False for anything else. */
static bool read_reply(const char *line, double *accel, double *brake)
{
    struct json j = { line };
    bool have_accel = false;

    *brake = 0.0;
    json_space(&j);
    if (*j.p != '{')
        return false;
    j.p++;
    json_space(&j);
    if (*j.p == '}')
        return false;
    for (;;) {
        char key[16];
        double *want;

        json_space(&j);
        if (!json_string(&j, key, sizeof key))
            return false;
        json_space(&j);
        if (*j.p++ != ':')
            return false;
        json_space(&j);
        want = strcmp(key, "accel") == 0 ? accel : strcmp(key, "brake") == 0 ? brake : NULL;
        if (want != NULL && !json_number(&j, want))
            return false;
        if (want == NULL && !json_value(&j, 1))
            return false;
        have_accel = have_accel || want == accel;
        json_space(&j);
        if (*j.p == '}')
            break;
        if (*j.p++ != ',')
            return false;
    }
    j.p++;
    json_space(&j);
    return *j.p == '\0' && have_accel;
}

/* ---- The request. ---- */

/* The sample as one line: the view's fields, then ahead_kmh. */
static void write_request(const struct sim_driver *d, const struct sim *s,
                          const struct sim_state *st, char *out, size_t n)
{
    double v[DRIVER_VIEW_FIELDS];
    size_t used = 0;

    driver_view(d, s, st, v);
    for (int i = 0; i < DRIVER_VIEW_FIELDS && used < n; i++) {
        const char *sep = i == 0 ? "{" : ", ";

        if (driver_view_fields[i].kind == VIEW_BOOL)
            used += (size_t)snprintf(out + used, n - used, "%s\"%s\": %s", sep,
                                     driver_view_fields[i].name, v[i] != 0.0 ? "true" : "false");
        else
            used += (size_t)snprintf(out + used, n - used, "%s\"%s\": %.17g", sep,
                                     driver_view_fields[i].name, v[i]);
    }
    for (int k = 1; k <= EXEC_AHEAD_S && used < n; k++)
        used += (size_t)snprintf(out + used, n - used, "%s%.17g", k == 1 ? ", \"ahead_kmh\": [" : ", ",
                                 sim_schedule_at(s, st->t_s + k));
    if (used < n)
        snprintf(out + used, n - used, "]}");
}

/* ---- The class. ---- */

static enum sim_status exec_create(struct sim_driver *d, struct sim *s)
{
    struct exec_driver *x;
    struct driver_vehicle v;
    char why[300], init[EXEC_LINE_MAX];
    enum sim_status st;

    if (d->spec.host == NULL || d->spec.host->start == NULL)
        return driver_fail(d, SIM_FAULT_CONTROLLER, "%s: this front end runs no programs",
                           d->spec.source);
    x = calloc(1, sizeof *x);
    if (x == NULL)
        return SIM_ENOMEM;
    d->self = x;
    x->host = d->spec.host;
    if (x->host->start(x->host->ctx, d->spec.source, &x->link, why, sizeof why) != 0)
        return driver_fail(d, SIM_FAULT_CONTROLLER, "%s: %s", d->spec.source, why);
    x->started = true;
    /* Its first line is the vehicle, as a Lua script's init(deck) has it;
     * it asks no answer. */
    st = driver_vehicle_of(s, &v);
    if (st != SIM_OK)
        return st;
    if (!driver_vehicle_json(&v, d->interval_s, init, sizeof init))
        return driver_fail(d, SIM_FAULT_CONTROLLER, "%s: the vehicle is too long a line to tell",
                           d->spec.source);
    if (x->host->ask(x->host->ctx, x->link, init, NULL, 0, why, sizeof why) != 0)
        return driver_fail(d, SIM_FAULT_SILENT, "%s: as it started: %s", d->spec.source, why);
    return SIM_OK;
}

static enum sim_status exec_sample(struct sim_driver *d, const struct sim *s,
                                   const struct sim_state *st, struct driver_ask *ask)
{
    struct exec_driver *x = d->self;
    char request[EXEC_LINE_MAX], reply[EXEC_LINE_MAX], why[300];
    double accel, brake;

    write_request(d, s, st, request, sizeof request);
    if (x->host->ask(x->host->ctx, x->link, request, reply, sizeof reply, why, sizeof why) != 0)
        return driver_fail(d, SIM_FAULT_SILENT, "%s: at t = %.3f s: %s", d->spec.source, st->t_s,
                           why);
    if (!read_reply(reply, &accel, &brake))
        return driver_fail(d, SIM_FAULT_CONTROLLER,
                           "%s: at t = %.3f s it answered '%.200s', not {\"accel\": A, \"brake\": "
                           "B} with numbers from 0 to 1",
                           d->spec.source, st->t_s, reply);
    driver_ask_pedal(st, accel, brake, ask);
    return SIM_OK;
}

static void exec_free(void *self)
{
    struct exec_driver *x = self;

    if (x == NULL)
        return;
    if (x->started)
        x->host->stop(x->host->ctx, x->link);
    free(x);
}

/* "exec ./pi.py": the command as given. */
static void exec_describe(const struct sim_driver_spec *spec, char *out, size_t n)
{
    snprintf(out, n, "exec %s", spec->source != NULL ? spec->source : "?");
}

static const struct sim_driver_ops exec_ops = {
    .states = driver_states_asked,
    .create = exec_create,
    .sample = exec_sample,
    .describe = exec_describe,
    .free = exec_free,
};

const struct sim_driver_class driver_exec_class = {
    .name = "exec",
    .title = "your program",
    .arg = "COMMAND",
    .key = 'u',
    .key_label = "yours",
    .compare = SIM_COMPARE_STAGES | SIM_COMPARE_REGULATORS,
    .ops = &exec_ops,
};
