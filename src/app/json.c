/* json.c - JSON as evsim writes it (json.h). */
#include <math.h>

#include "json.h"

void json_start(struct json *j, FILE *f)
{
    j->f = f;
    j->depth = 0;
    j->empty[0] = true;
}

/* What goes before a value: ", " after the one before it, and its key. */
static void member(struct json *j, const char *key)
{
    if (!j->empty[j->depth])
        fputs(", ", j->f);
    j->empty[j->depth] = false;
    if (key != NULL) {
        fputc('"', j->f);
        for (const char *k = key; *k != '\0'; k++)
            fputc(*k, j->f);
        fputs("\": ", j->f);
    }
}

static void open(struct json *j, const char *key, char bracket)
{
    member(j, key);
    fputc(bracket, j->f);
    if (j->depth < JSON_MAX_DEPTH)
        j->depth++;
    j->empty[j->depth] = true;
}

static void end(struct json *j, char bracket)
{
    fputc(bracket, j->f);
    if (j->depth > 0)
        j->depth--;
}

void json_object(struct json *j, const char *key)
{
    open(j, key, '{');
}

void json_array(struct json *j, const char *key)
{
    open(j, key, '[');
}

void json_end_object(struct json *j)
{
    end(j, '}');
}

void json_end_array(struct json *j)
{
    end(j, ']');
}

void json_number(struct json *j, const char *key, double v)
{
    member(j, key);
    if (isfinite(v))
        fprintf(j->f, JSON_NUMBER_FORMAT, v);
    else
        fputs("null", j->f);
}

void json_integer(struct json *j, const char *key, long long v)
{
    member(j, key);
    fprintf(j->f, "%lld", v);
}

void json_null(struct json *j, const char *key)
{
    member(j, key);
    fputs("null", j->f);
}

void json_number_digits(struct json *j, const char *key, double v, int digits)
{
    member(j, key);
    fprintf(j->f, "%.*g", digits, v);
}

void json_string(struct json *j, const char *key, const char *s)
{
    member(j, key);
    fputc('"', j->f);
    for (; *s != '\0'; s++) {
        if (*s == '"' || *s == '\\')
            fprintf(j->f, "\\%c", *s);
        else if ((unsigned char)*s < 0x20)
            fprintf(j->f, "\\u%04x", *s);
        else
            fputc(*s, j->f);
    }
    fputc('"', j->f);
}
