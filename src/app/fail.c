/* fail.c - records of what went wrong (fail.h). */
#include <ctype.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "fail.h"

void fail_clear(struct fail *f)
{
    f->status = 0;
    f->n = 0;
}

static void add_line(struct fail *f, int status, const char *where, const char *fmt, va_list ap)
    __attribute__((format(printf, 4, 0)));

static void add_line(struct fail *f, int status, const char *where, const char *fmt, va_list ap)
{
    if (status != 0)
        f->status = status;
    if (f->n >= FAIL_MAX_LINES)
        return;
    snprintf(f->line[f->n].where, sizeof f->line[0].where, "%s", where != NULL ? where : "");
    vsnprintf(f->line[f->n].text, sizeof f->line[0].text, fmt, ap);
    f->n++;
}

int fail_add(struct fail *f, int status, const char *where, const char *fmt, ...)
{
    va_list ap;

    va_start(ap, fmt);
    add_line(f, status, where, fmt, ap);
    va_end(ap);
    return f->status;
}

int fail_diags(struct fail *f, const struct sim_diags *diags)
{
    char where[FAIL_WHERE_MAX], text[FAIL_TEXT_MAX];

    for (int i = 0; i < diags->count; i++) {
        sim_diag_where(diags, i, where, sizeof where);
        sim_diag_text(diags, i, text, sizeof text);
        fail_add(f, EXIT_BAD_INPUT, where, "%s", text);
    }
    if (diags->dropped > 0)
        fail_add(f, EXIT_BAD_INPUT, diags->file, "and %d more problems", diags->dropped);
    f->status = EXIT_BAD_INPUT;
    return f->status;
}

void fail_preface(struct fail *f, const char *fmt, ...)
{
    char *text = f->line[0].text;
    char before[FAIL_TEXT_MAX];
    size_t nb, keep;
    va_list ap;

    if (f->n == 0) {
        f->line[0].where[0] = '\0';
        text[0] = '\0';
        f->n = 1;
    }
    va_start(ap, fmt);
    vsnprintf(before, sizeof before, fmt, ap);
    va_end(ap);
    /* The line's own text moved along (as much as fits), the preface before it. */
    nb = strlen(before);
    keep = strlen(text);
    if (nb + keep > FAIL_TEXT_MAX - 1)
        keep = nb < FAIL_TEXT_MAX - 1 ? FAIL_TEXT_MAX - 1 - nb : 0;
    if (nb > FAIL_TEXT_MAX - 1)
        nb = FAIL_TEXT_MAX - 1;
    memmove(text + nb, text, keep);
    memcpy(text, before, nb);
    text[nb + keep] = '\0';
}

/* Is where a place in a file, "FILE:LINE"? */
static bool at_a_line(const char *where)
{
    const char *colon = strrchr(where, ':');
    const char *d = colon != NULL ? colon + 1 : NULL;

    if (d == NULL || *d == '\0' || colon == where)
        return false;
    for (; *d != '\0'; d++) {
        if (!isdigit((unsigned char)*d))
            return false;
    }
    return true;
}

void fail_line_text(const struct fail *f, int i, const char *program, char *buf, size_t n)
{
    const struct fail_line *l = &f->line[i];

    /* A place in a file leads, as a compiler's messages do (an editor
     * jumps to it); any other line is the program's, a file it names after
     * the program. */
    if (at_a_line(l->where) || (program == NULL && l->where[0] != '\0'))
        snprintf(buf, n, "%s: %s", l->where, l->text);
    else if (l->where[0] != '\0')
        snprintf(buf, n, "%s: %s: %s", program, l->where, l->text);
    else if (program != NULL)
        snprintf(buf, n, "%s: %s", program, l->text);
    else
        snprintf(buf, n, "%s", l->text);
}
