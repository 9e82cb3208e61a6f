/*
 * fit.c - text made to fit a width without cutting a word (fit.h).
 */
#include <ctype.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "fit.h"

int fit_columns(const char *s)
{
    int n = 0;

    for (; *s != '\0'; s++)
        n += ((unsigned char)*s & 0xc0) != 0x80;
    return n;
}

const char *fit_first(int width, const char *const *forms, size_t n)
{
    for (size_t i = 0; i + 1 < n; i++)
        if (fit_columns(forms[i]) <= width)
            return forms[i];
    return forms[n - 1];
}

/* The byte after the character at i. */
static int next_char(const char *s, int i)
{
    i++;
    while (((unsigned char)s[i] & 0xc0) == 0x80)
        i++;
    return i;
}

/* Where a line from `from` that is full at `full` (the first character
 * that does not fit) breaks: at its last space, else after its last '/',
 * else where it is full.  *resume: where the next line starts. */
static int break_at(const char *text, int from, int full, int *resume)
{
    int space = -1, slash = -1;

    if (text[full] == ' ') {
        *resume = full + 1;
        return full;
    }
    for (int i = from; i < full; i++) {
        if (text[i] == ' ')
            space = i;
        else if (text[i] == '/' && i + 1 < full)
            slash = i;
    }
    if (space > from) {
        *resume = space + 1;
        return space;
    }
    *resume = slash >= from ? slash + 1 : full;
    return *resume;
}

int fit_wrap(const char *text, int width, struct fit_line *out, int max)
{
    int len = (int)strlen(text), pos = 0, n = 0;

    if (width < 1)
        return 0;
    while (pos < len) {
        int i = pos, cols = 0, end, resume;

        while (i < len && text[i] != '\n' && cols < width) {
            i = next_char(text, i);
            cols++;
        }
        if (i >= len || text[i] == '\n') {
            end = i;
            resume = i < len ? i + 1 : i;
        } else {
            end = break_at(text, pos, i, &resume);
        }
        while (end > pos && text[end - 1] == ' ')
            end--;
        if (n < max)
            out[n] = (struct fit_line){ pos, end - pos };
        n++;
        pos = resume;
        /* A line does not begin with the spaces a break left. */
        while (pos < len && text[pos] == ' ')
            pos++;
    }
    return n;
}

void fit_path(const char *path, int width, char *out, size_t n)
{
    const char *tail = path;

    if (fit_columns(path) <= width) {
        snprintf(out, n, "%s", path);
        return;
    }
    /* The parts from the first '/' whose rest fits beside ".../". */
    for (const char *p = path; *p != '\0'; p++) {
        if (*p != '/')
            continue;
        tail = p + 1;
        if (fit_columns(tail) + 4 <= width)
            break;
    }
    snprintf(out, n, ".../%s", tail);
}

#define NAME_WORDS 16

/* The words of a name: its parts between spaces, a part in brackets one
 * word however many spaces it holds. */
static int words_of(const char *name, char words[NAME_WORDS][128])
{
    int n = 0;
    const char *p = name;

    while (*p != '\0' && n < NAME_WORDS) {
        const char *end;
        size_t len;

        while (*p == ' ')
            p++;
        if (*p == '\0')
            break;
        end = *p == '(' && strchr(p, ')') != NULL ? strchr(p, ')') + 1 : p;
        while (*end != '\0' && *end != ' ')
            end++;
        len = (size_t)(end - p) < sizeof words[0] ? (size_t)(end - p) : sizeof words[0] - 1;
        memcpy(words[n], p, len);
        words[n++][len] = '\0';
        p = end;
    }
    return n;
}

/* A path's last part (itself if it has no '/' or ends in one). */
static const char *last_part(const char *word)
{
    const char *slash = strrchr(word, '/');

    return slash != NULL && slash[1] != '\0' ? slash + 1 : word;
}

static bool all_digits(const char *s)
{
    if (*s == '\0')
        return false;
    for (; *s != '\0'; s++)
        if (!isdigit((unsigned char)*s))
            return false;
    return true;
}

void fit_name(const char *name, int width, char *out, size_t n)
{
    char words[NAME_WORDS][128], forms[6][256];
    const char *form[7];
    int nw = words_of(name, words), k = 0;
    size_t used = 0;

    if (n == 0)
        return;
    out[0] = '\0';
    if (nw == 0 || width < 1)
        return;
    form[k++] = name;
    forms[1][0] = '\0';
    for (int i = 0; i < nw; i++)
        used +=
            (size_t)snprintf(forms[1] + used, used < sizeof forms[1] ? sizeof forms[1] - used : 0,
                             "%s%s", i > 0 ? " " : "", last_part(words[i]));
    form[k++] = forms[1];
    if (nw >= 3) {
        snprintf(forms[2], sizeof forms[2], "%s %s", words[0], last_part(words[nw - 1]));
        form[k++] = forms[2];
    }
    if (nw >= 2 && all_digits(words[nw - 1])) {
        int first = next_char(words[0], 0);

        snprintf(forms[3], sizeof forms[3], "%.*s%s", first, words[0], words[nw - 1]);
        form[k++] = forms[3];
    }
    snprintf(forms[4], sizeof forms[4], "%s", words[0]);
    form[k++] = forms[4];
    snprintf(forms[5], sizeof forms[5], "%.*s", next_char(words[0], 0), words[0]);
    form[k++] = forms[5];
    for (int i = 0; i < k; i++) {
        if (fit_columns(form[i]) <= width) {
            snprintf(out, n, "%s", form[i]);
            return;
        }
    }
}
