/* say.c - the commands' messages on stderr (say.h). */
#include <stdarg.h>
#include <stdio.h>

#include "fail.h"
#include "say.h"

int say_fail(const struct fail *f)
{
    char line[FAIL_WHERE_MAX + FAIL_TEXT_MAX + 8];

    for (int i = 0; i < f->n; i++) {
        fail_line_text(f, i, "evsim", line, sizeof line);
        fprintf(stderr, "%s\n", line);
    }
    return f->status;
}

void say_error(const char *fmt, ...)
{
    va_list ap;

    fputs("evsim: ", stderr);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
}

void say_line(void *ctx, const char *text)
{
    (void)ctx;
    fprintf(stderr, "%s\n", text);
}
