/* diag.c - the problems found in a deck, with their places. */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "diag.h"

static void copy(char *dst, size_t size, const char *src)
{
    snprintf(dst, size, "%s", src == NULL ? "" : src);
}

void diag_add(struct sim_diags *d, int line, const char *section, const char *key,
              const char *fmt, ...)
{
    struct sim_diag *e;
    va_list ap;

    if (d->count >= SIM_MAX_DIAGS) {
        d->dropped++;
        return;
    }
    e = &d->d[d->count++];
    e->line = line;
    copy(e->section, sizeof e->section, section);
    copy(e->key, sizeof e->key, key);
    e->item[0] = '\0';
    va_start(ap, fmt);
    vsnprintf(e->text, sizeof e->text, fmt, ap);
    va_end(ap);
}

void diag_sort(struct sim_diags *d)
{
    /* Insertion sort: a handful of records, and it keeps equal lines in order. */
    for (int i = 1; i < d->count; i++) {
        struct sim_diag tmp = d->d[i];
        int j = i - 1;

        while (j >= 0 && d->d[j].line > tmp.line) {
            d->d[j + 1] = d->d[j];
            j--;
        }
        d->d[j + 1] = tmp;
    }
}

void sim_diag_where(const struct sim_diags *diags, int i, char *buf, size_t size)
{
    const struct sim_diag *e = &diags->d[i];

    if (e->line > 0)
        snprintf(buf, size, "%s:%d", diags->file, e->line);
    else
        snprintf(buf, size, "%s", diags->file);
}

void sim_diag_text(const struct sim_diags *diags, int i, char *buf, size_t size)
{
    const struct sim_diag *e = &diags->d[i];

    /* The READ item of a card deck, else the section and key, as far as
     * they are known. */
    if (e->item[0] != '\0')
        snprintf(buf, size, "%s: %s", e->item, e->text);
    else if (e->section[0] != '\0' && e->key[0] != '\0')
        snprintf(buf, size, "[%s] %s: %s", e->section, e->key, e->text);
    else if (e->section[0] != '\0')
        snprintf(buf, size, "[%s]: %s", e->section, e->text);
    else if (e->key[0] != '\0')
        snprintf(buf, size, "%s: %s", e->key, e->text);
    else
        snprintf(buf, size, "%s", e->text);
}

void sim_diag_format(const struct sim_diags *diags, int i, char *buf, size_t size)
{
    char where[SIM_PATH_MAX + 16], text[400];

    sim_diag_where(diags, i, where, sizeof where);
    sim_diag_text(diags, i, text, sizeof text);
    snprintf(buf, size, "%s: %s", where, text);
}
