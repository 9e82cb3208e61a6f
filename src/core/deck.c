/*
 * deck.c - reading an evsim deck: INI text in the sections of the report's
 * Table II, parsed with inih, every value checked against deck_keys.c.
 *
 * inih hands over lines through deck_reader(), which counts them (so every
 * problem has its line), checks that the text is text, and notes section
 * headers (so a repeated or unknown section is found even when it is empty).
 * deck_handler() then sees each key = value and each continuation line.
 */
#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include <ini.h>

#include "config.h"
#include "deck_keys.h"
#include "diag.h"

#define DECK_MAX_KEYS 96
#define DECK_MAX_SECTIONS 16
#define DECK_MAX_TOKENS 64

struct deck_state {
    struct sim_config *cfg;
    struct sim_diags *diags;

    const char *text;        /* the reader's input */
    size_t len, pos;
    int line;                /* line last handed to inih, from 1 */
    bool indented;           /* that line began with white space */

    int section;             /* index into deck_sections, -1 outside or unknown */
    bool skip_section;       /* unknown or repeated: its keys are not read */
    int section_line[DECK_MAX_SECTIONS];
    int last_key;            /* key a continuation line continues, -1 none */
    int key_line[DECK_MAX_KEYS];
    int count[DECK_MAX_KEYS];   /* values read into a list, rows into a table */
    bool bad[DECK_MAX_KEYS];    /* a value was rejected: no "missing" follows */
    bool suggested[DECK_MAX_KEYS];  /* offered for a misspelt key: no "missing" either */
};

static void trim(char *s)
{
    size_t n = strlen(s), start = 0;

    while (n > 0 && isspace((unsigned char)s[n - 1]))
        s[--n] = '\0';
    while (isspace((unsigned char)s[start]))
        start++;
    memmove(s, s + start, n - start + 1);
}

/* Cut an inline comment (';' after white space, as inih reads it) and the
 * white space before it. */
static void strip_comment(char *s)
{
    for (char *p = s; *p != '\0'; p++) {
        if (*p == ';' && (p == s || isspace((unsigned char)p[-1]))) {
            *p = '\0';
            break;
        }
    }
    trim(s);
}

bool sim_word_near(const char *name, int distance)
{
    return distance * 3 <= (int)strlen(name) + 2;
}

int sim_word_distance(const char *a, const char *b)
{
    int prev[48], cur[48];
    int la = (int)strlen(a), lb = (int)strlen(b);

    if (la > 46 || lb > 46)
        return 99;
    for (int j = 0; j <= lb; j++)
        prev[j] = j;
    for (int i = 1; i <= la; i++) {
        cur[0] = i;
        for (int j = 1; j <= lb; j++) {
            int sub = prev[j - 1] + (tolower((unsigned char)a[i - 1]) != b[j - 1]);
            int del = prev[j] + 1, ins = cur[j - 1] + 1;

            cur[j] = sub < del ? (sub < ins ? sub : ins) : (del < ins ? del : ins);
        }
        memcpy(prev, cur, sizeof prev);
    }
    return prev[lb];
}

/* The closest name within a third of its length, or NULL. */
static const char *nearest_key(const char *section, const char *name)
{
    const char *best = NULL;
    int best_d = 99;

    for (size_t i = 0; i < deck_key_count; i++) {
        int d;

        if (strcmp(deck_keys[i].section, section) != 0)
            continue;
        d = sim_word_distance(name, deck_keys[i].name);
        if (d < best_d) {
            best_d = d;
            best = deck_keys[i].name;
        }
        /* A name that is a prefix or extension (rated_power for
         * rated_power_kw) is as good as a near miss. */
        if (strncasecmp(name, deck_keys[i].name, strlen(name)) == 0 && strlen(name) >= 4
            && best_d > 1) {
            best_d = 1;
            best = deck_keys[i].name;
        }
    }
    return best != NULL && sim_word_near(name, best_d) ? best : NULL;
}

static const char *nearest_section(const char *name)
{
    const char *best = NULL;
    int best_d = 99;

    for (size_t i = 0; i < deck_section_count; i++) {
        int d = sim_word_distance(name, deck_sections[i].name);

        if (d < best_d) {
            best_d = d;
            best = deck_sections[i].name;
        }
    }
    return sim_word_near(name, best_d) ? best : NULL;
}

/* A section header seen by the reader. */
static void on_section(struct deck_state *st, char *name)
{
    const char *near;
    int idx;

    trim(name);
    st->last_key = -1;
    st->skip_section = true;
    st->section = -1;
    idx = deck_section_find(name);
    if (idx < 0) {
        near = nearest_section(name);
        if (near != NULL)
            diag_add(st->diags, st->line, name, "", "unknown section; did you mean [%s]?", near);
        else
            diag_add(st->diags, st->line, name, "",
                     "unknown section; a deck has [vehicle], [environment], [transmission], "
                     "[motor], [controller], [battery], [hybrid], [schedule] and [program]");
        return;
    }
    if (st->section_line[idx] != 0) {
        diag_add(st->diags, st->line, deck_sections[idx].name, "",
                 "section appears twice (first on line %d); give each section once",
                 st->section_line[idx]);
        return;
    }
    st->section_line[idx] = st->line;
    st->section = idx;
    st->skip_section = false;
}

/* What inih will make of the line, checked ahead of it so that every bad
 * line gets its own message (inih reports only the first). */
static void inspect_line(struct deck_state *st, const char *line)
{
    char buf[INI_MAX_LINE];
    const char *s = line;
    const char *end;

    while (*s == ' ' || *s == '\t')
        s++;
    if (*s == '\0' || *s == '\n' || *s == ';' || *s == '#')
        return;
    if (*s == '[') {
        end = strchr(s, ']');
        if (end == NULL) {
            diag_add(st->diags, st->line, "", "", "section header without its closing ']'");
            st->section = -1;
            st->skip_section = true;
            return;
        }
        snprintf(buf, sizeof buf, "%.*s", (int)(end - s - 1), s + 1);
        on_section(st, buf);
        return;
    }
    if (st->indented && st->last_key >= 0)
        return;   /* a continuation line */
    if (strpbrk(s, "=:") == NULL) {
        snprintf(buf, sizeof buf, "%s", s);
        strip_comment(buf);
        diag_add(st->diags, st->line, "", "",
                 "expected 'key = value', a [section] header or a comment, got '%.40s'", buf);
    }
}

/* inih's fgets: one line of the buffer at a time. */
static char *deck_reader(char *str, int num, void *stream)
{
    struct deck_state *st = stream;
    const char *start, *nl;
    size_t take, content;

    if (st->pos >= st->len)
        return NULL;
    start = st->text + st->pos;
    nl = memchr(start, '\n', st->len - st->pos);
    take = nl != NULL ? (size_t)(nl - start) + 1 : st->len - st->pos;
    st->pos += take;
    st->line++;
    content = nl != NULL ? take - 1 : take;
    if (content > 0 && start[content - 1] == '\r')
        content--;
    st->indented = content > 0 && (start[0] == ' ' || start[0] == '\t');
    if (content + 2 > (size_t)num) {
        diag_add(st->diags, st->line, "", "",
                 "line is %zu characters long, more than %d; split a long list over "
                 "indented continuation lines",
                 content, num - 2);
        str[0] = '\n';
        str[1] = '\0';
        st->last_key = -1;
        return str;
    }
    /* A UTF-8 byte-order mark is no part of the first line. */
    if (st->line == 1 && content >= 3 && memcmp(start, "\xef\xbb\xbf", 3) == 0) {
        start += 3;
        content -= 3;
    }
    memcpy(str, start, content);
    str[content] = '\n';
    str[content + 1] = '\0';
    inspect_line(st, str);
    return str;
}

/* Split a value into numbers' tokens at white space and commas. */
static int tokenize(char *value, char **tokens, int most)
{
    char *save = NULL;
    int n = 0;

    /* strtok_r: strtok's place is the process's, and a sweep's threads
     * read values at once (sim_deck_set). */
    for (char *t = strtok_r(value, " \t,", &save); t != NULL;
         t = strtok_r(NULL, " \t,", &save)) {
        if (n < most)
            tokens[n] = t;
        n++;
    }
    return n;
}

/* A decimal number, nothing else: no hex, no inf or nan, no trailing text. */
static bool parse_number(const char *s, double *out)
{
    const char *p = s;
    bool digits = false;
    char *end;

    if (*p == '+' || *p == '-')
        p++;
    while (isdigit((unsigned char)*p)) {
        p++;
        digits = true;
    }
    if (*p == '.') {
        p++;
        while (isdigit((unsigned char)*p)) {
            p++;
            digits = true;
        }
    }
    if (!digits)
        return false;
    if (*p == 'e' || *p == 'E') {
        p++;
        if (*p == '+' || *p == '-')
            p++;
        if (!isdigit((unsigned char)*p))
            return false;
        while (isdigit((unsigned char)*p))
            p++;
    }
    if (*p != '\0')
        return false;
    *out = strtod(s, &end);
    return isfinite(*out);
}

static void diag_key(struct deck_state *st, const struct deck_key *k, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

static void diag_key(struct deck_state *st, const struct deck_key *k, const char *fmt, ...)
{
    char text[200];
    va_list ap;

    va_start(ap, fmt);
    vsnprintf(text, sizeof text, fmt, ap);
    va_end(ap);
    diag_add(st->diags, st->line, k->section, k->name, "%s", text);
    st->bad[k - deck_keys] = true;
}

/* One number for key k, range-checked; false (with a message) if it is not. */
static bool take_number(struct deck_state *st, const struct deck_key *k, const char *tok,
                        double *out)
{
    char range[120];

    if (!parse_number(tok, out)) {
        diag_key(st, k, "expected a number%s%s%s, got '%.40s'", k->unit[0] ? " (" : "", k->unit,
                 k->unit[0] ? ")" : "", tok);
        return false;
    }
    if (!config_in_range(k, *out)) {
        config_range_text(k, range, sizeof range);
        diag_key(st, k, "%s is out of range: expected %s", tok, range);
        return false;
    }
    return true;
}

static void *field(struct deck_state *st, const struct deck_key *k)
{
    return (char *)st->cfg + k->offset;
}

/* A number key's value, its n tokens (value as given, for the messages). */
static void take_scalar(struct deck_state *st, const struct deck_key *k, const char *value,
                        char **tokens, int n)
{
    double v;

    if (n == 0) {
        diag_key(st, k, "no value; expected %s%s%s%s", k->what, k->unit[0] ? " (" : "", k->unit,
                 k->unit[0] ? ")" : "");
        return;
    }
    if (n > 1) {
        if (strchr(value, ',') != NULL && n == 2)
            diag_key(st, k, "expected one number, got '%s'; the decimal mark is '.'", value);
        else
            diag_key(st, k, "expected one number, got %d values", n);
        return;
    }
    if (!take_number(st, k, tokens[0], &v))
        return;
    if (k->kind == DECK_INTEGER) {
        if (v != floor(v)) {
            diag_key(st, k, "expected a whole number, got %s", tokens[0]);
            return;
        }
        *(int *)field(st, k) = (int)v;
        return;
    }
    *(double *)field(st, k) = v;
}

static void read_scalar(struct deck_state *st, const struct deck_key *k, char *value)
{
    char *tokens[DECK_MAX_TOKENS];
    char *copy = strdup(value);   /* tokenized; a --set's value may be any length */

    if (copy == NULL) {
        diag_key(st, k, "out of memory for its value");
        return;
    }
    take_scalar(st, k, value, tokens, tokenize(copy, tokens, DECK_MAX_TOKENS));
    free(copy);
}

static void read_choice(struct deck_state *st, const struct deck_key *k, char *value)
{
    char words[160] = "";

    trim(value);
    for (const struct deck_choice *c = k->choices; c->word != NULL; c++) {
        if (strcasecmp(c->word, value) == 0) {
            *(int *)field(st, k) = c->value;
            return;
        }
    }
    for (const struct deck_choice *c = k->choices; c->word != NULL; c++) {
        size_t used = strlen(words);

        snprintf(words + used, sizeof words - used, "%s%s", used ? ", " : "", c->word);
    }
    if (value[0] == '\0')
        diag_key(st, k, "no value; expected one of: %s", words);
    else
        diag_key(st, k, "expected one of: %s; got '%.40s'", words, value);
}

/* A kind: the row of its table whose word this is. */
static void read_kind(struct deck_state *st, const struct deck_key *k, char *value)
{
    char words[160] = "";
    const char *w;

    trim(value);
    if (k->kinds->set(st->cfg, value))
        return;
    for (size_t i = 0; (w = k->kinds->word_at(i)) != NULL; i++) {
        size_t used = strlen(words);

        snprintf(words + used, sizeof words - used, "%s%s", used ? ", " : "", w);
    }
    if (value[0] == '\0')
        diag_key(st, k, "no value; expected one of: %s", words);
    else
        diag_key(st, k, "expected one of: %s; got '%.40s'", words, value);
}

static void read_list(struct deck_state *st, const struct deck_key *k, char *value)
{
    char *tokens[DECK_MAX_TOKENS];
    int idx = (int)(k - deck_keys);
    int n = tokenize(value, tokens, DECK_MAX_TOKENS);
    double *out = field(st, k);

    for (int i = 0; i < n; i++) {
        double v;

        if (st->count[idx] >= k->max_count) {
            diag_key(st, k, "more than %d values; the most is %d", k->max_count, k->max_count);
            return;
        }
        if (i >= DECK_MAX_TOKENS || !take_number(st, k, tokens[i], &v))
            return;
        out[st->count[idx]++] = v;
    }
    *(int *)((char *)st->cfg + k->count_offset) = st->count[idx];
}

/* One row of a table from its n values' tokens (those of a row too long
 * counted, not read). */
static void take_table_row(struct deck_state *st, const struct deck_key *k, char **tokens, int n)
{
    int idx = (int)(k - deck_keys);
    double *row;

    if (st->count[idx] >= k->max_count) {
        diag_key(st, k, "more than %d rows; the most is %d", k->max_count, k->max_count);
        return;
    }
    if (n != k->cols) {
        diag_key(st, k, "row %d has %d values; expected %d (%s)", st->count[idx] + 1, n, k->cols,
                 k->what);
        st->count[idx]++;
        return;
    }
    row = (double *)field(st, k) + (size_t)st->count[idx] * (size_t)k->cols;
    for (int i = 0; i < n; i++) {
        if (!take_number(st, k, tokens[i], &row[i]))
            break;
    }
    st->count[idx]++;
}

static void read_table_row(struct deck_state *st, const struct deck_key *k, char *value)
{
    char *tokens[DECK_MAX_TOKENS];
    int n = tokenize(value, tokens, DECK_MAX_TOKENS);

    if (n == 0)
        return;   /* the key's own line may be empty, the rows following */
    take_table_row(st, k, tokens, n);   /* only n == k->cols is read, and cols < the most */
}

static void read_path(struct deck_state *st, const struct deck_key *k, char *value)
{
    trim(value);
    if (value[0] == '\0') {
        diag_key(st, k, "no value; expected %s", k->what);
        return;
    }
    if (strlen(value) >= SIM_PATH_MAX) {
        diag_key(st, k, "path longer than %d characters", SIM_PATH_MAX - 1);
        return;
    }
    snprintf(field(st, k), SIM_PATH_MAX, "%s", value);
}

static void read_repeat(struct deck_state *st, const struct deck_key *k, char *value)
{
    double v;

    trim(value);
    if (strcasecmp(value, "until-empty") == 0) {
        *(int *)field(st, k) = 0;
        return;
    }
    if (!parse_number(value, &v) || v != floor(v) || !config_in_range(k, v)) {
        diag_key(st, k, "expected a whole number of passes from 1 to 100000, or until-empty; "
                        "got '%.40s'",
                 value);
        return;
    }
    *(int *)field(st, k) = (int)v;
}

static void read_value(struct deck_state *st, const struct deck_key *k, char *value)
{
    switch (k->kind) {
    case DECK_NUMBER:
    case DECK_INTEGER:
        read_scalar(st, k, value);
        break;
    case DECK_CHOICE:
        read_choice(st, k, value);
        break;
    case DECK_KIND:
        read_kind(st, k, value);
        break;
    case DECK_LIST:
        read_list(st, k, value);
        break;
    case DECK_TABLE:
        read_table_row(st, k, value);
        break;
    case DECK_PATH:
        read_path(st, k, value);
        break;
    case DECK_REPEAT:
        read_repeat(st, k, value);
        break;
    }
}

/* A line that continues the previous key: more values for a list, another
 * row for a table, and a mistake for anything else. */
static void continue_key(struct deck_state *st, char *value)
{
    const struct deck_key *k = &deck_keys[st->last_key];

    strip_comment(value);
    if (k->kind == DECK_LIST || k->kind == DECK_TABLE) {
        read_value(st, k, value);
        return;
    }
    diag_add(st->diags, st->line, k->section, k->name,
             "indented line '%.40s' reads as a continuation of this key, which takes one "
             "value; start keys at the beginning of the line",
             value);
}

/* A key that section (an index into deck_sections) does not have: the
 * nearest it has, or the section it belongs in. */
static void unknown_key(struct deck_state *st, int section, const char *key)
{
    const char *sec = deck_sections[section].name;
    const char *near = nearest_key(sec, key);

    if (near != NULL) {
        diag_add(st->diags, st->line, sec, key, "unknown key; did you mean '%s'?", near);
        st->suggested[deck_key_find(sec, near) - deck_keys] = true;
        return;
    }
    for (size_t i = 0; i < deck_key_count; i++) {
        if (strcasecmp(deck_keys[i].name, key) == 0) {
            diag_add(st->diags, st->line, sec, key,
                     "unknown key in this section; it belongs in [%s]", deck_keys[i].section);
            return;
        }
    }
    diag_add(st->diags, st->line, sec, key, "unknown key; evsim-deck(5) lists the keys of [%s]",
             sec);
}

static int deck_handler(void *user, const char *section, const char *name, const char *value)
{
    struct deck_state *st = user;
    char sec[64], key[64], val[INI_MAX_LINE];
    const struct deck_key *k;
    int idx;

    snprintf(sec, sizeof sec, "%s", section);
    snprintf(key, sizeof key, "%s", name);
    snprintf(val, sizeof val, "%s", value);
    trim(sec);
    if (st->indented && st->last_key >= 0) {
        continue_key(st, val);
        return 1;
    }
    st->last_key = -1;
    if (sec[0] == '\0') {
        for (size_t i = 0; i < deck_key_count; i++) {
            if (strcasecmp(deck_keys[i].name, key) == 0) {
                diag_add(st->diags, st->line, "", key,
                         "key before any section; it belongs under [%s]",
                         deck_keys[i].section);
                return 1;
            }
        }
        diag_add(st->diags, st->line, "", key, "key before any section header");
        return 1;
    }
    if (st->skip_section)
        return 1;
    k = deck_key_find(sec, key);
    if (k == NULL) {
        unknown_key(st, st->section, key);
        return 1;
    }
    idx = (int)(k - deck_keys);
    if (st->key_line[idx] != 0) {
        diag_add(st->diags, st->line, k->section, k->name,
                 "given twice (first on line %d); give each key once", st->key_line[idx]);
        return 1;
    }
    st->key_line[idx] = st->line;
    st->last_key = idx;
    read_value(st, k, val);
    return 1;
}

/* Is this text?  No NUL or other control bytes, and valid UTF-8. */
static bool check_text(const char *text, size_t len, struct sim_diags *diags)
{
    int line = 1;

    for (size_t i = 0; i < len; i++) {
        unsigned char c = (unsigned char)text[i];
        size_t extra = 0;

        if (c == '\n') {
            line++;
            continue;
        }
        if (c < 0x20 && c != '\t' && c != '\r') {
            diag_add(diags, line, "", "",
                     "binary data (byte 0x%02x at offset %zu); a deck is plain text", c, i);
            return false;
        }
        if (c < 0x80 || c == 0x7f)
            continue;
        if ((c & 0xe0) == 0xc0 && c >= 0xc2)
            extra = 1;
        else if ((c & 0xf0) == 0xe0)
            extra = 2;
        else if ((c & 0xf8) == 0xf0 && c <= 0xf4)
            extra = 3;
        for (size_t j = 1; j <= extra; j++) {
            if (i + j >= len || ((unsigned char)text[i + j] & 0xc0) != 0x80)
                extra = 0;
        }
        if (extra == 0) {
            diag_add(diags, line, "", "",
                     "not UTF-8 text (byte 0x%02x at offset %zu); a deck is plain text", c, i);
            return false;
        }
        i += extra;
    }
    return true;
}

static int count_lines(const char *text, size_t len)
{
    int lines = 0;

    for (size_t i = 0; i < len; i++) {
        if (text[i] == '\n')
            lines++;
    }
    return len > 0 && text[len - 1] != '\n' ? lines + 1 : lines;
}

/* Where to report what is missing from a section: its header, or the end. */
static int section_place(const struct deck_state *st, const char *section, int end_line)
{
    int idx = deck_section_find(section);

    return idx >= 0 && st->section_line[idx] != 0 ? st->section_line[idx] : end_line;
}

struct check_ctx {
    struct deck_state *st;
    int end_line;
};

/* config_check() reports against keys; a deck knows their lines. */
static void report_at_key(void *ctx, const struct deck_key *k, const char *text)
{
    struct check_ctx *c = ctx;
    int idx = (int)(k - deck_keys);
    int line = c->st->key_line[idx] != 0 ? c->st->key_line[idx]
                                          : section_place(c->st, k->section, c->end_line);

    diag_add(c->st->diags, line, k->section, k->name, "%s", text);
}

/* Keys given where they are not read, and required keys not given. */
static void check_presence(struct deck_state *st, int end_line)
{
    char cond[160];

    for (size_t i = 0; i < deck_key_count; i++) {
        const struct deck_key *k = &deck_keys[i];
        int sec = deck_section_find(k->section);
        const struct deck_key *decider = config_when_key(k->when);
        bool holds;

        if (decider != NULL) {
            int d = (int)(decider - deck_keys);

            /* The key deciding it was bad or missing: reported there. */
            if (st->bad[d] || (decider->required && st->key_line[d] == 0))
                continue;
        }
        holds = config_when_holds(st->cfg, k->when);
        if (st->key_line[i] != 0 && !holds) {
            config_when_text(st->cfg, k->when, cond, sizeof cond);
            diag_add(st->diags, st->key_line[i], k->section, k->name, "only read when %s", cond);
            continue;
        }
        if (st->key_line[i] == 0 && k->required && holds && !st->suggested[i]
            && (deck_sections[sec].required || st->section_line[sec] != 0)) {
            if (st->section_line[sec] == 0 && deck_sections[sec].required)
                continue;   /* the whole section is missing: one message for it */
            diag_add(st->diags, section_place(st, k->section, end_line), k->section, k->name,
                     "missing; expected %s%s%s%s", k->what, k->unit[0] ? " (" : "", k->unit,
                     k->unit[0] ? ")" : "");
        }
    }
}

/* List and table sizes that must agree with each other. */
static const char *const pairs[][4] = {
    /* section, table or list, section, axis list */
    { "motor", "efficiency_pct", "motor", "efficiency_speeds_rpm" },
    { "transmission", "efficiency_pct", "transmission", "speed_ratios" },
    { "controller", "source_resistances_ohm", "controller", "voltage_fractions" },
};

static void check_counts(struct deck_state *st, int end_line)
{
    for (size_t i = 0; i < sizeof pairs / sizeof pairs[0]; i++) {
        const struct deck_key *a = deck_key_find(pairs[i][0], pairs[i][1]);
        const struct deck_key *b = deck_key_find(pairs[i][2], pairs[i][3]);
        int ia = (int)(a - deck_keys), ib = (int)(b - deck_keys);

        if (st->key_line[ia] == 0 || st->key_line[ib] == 0 || st->bad[ia] || st->bad[ib])
            continue;
        if (st->count[ia] == 0) {
            diag_add(st->diags, st->key_line[ia], a->section, a->name, "no values");
            st->bad[ia] = true;
        } else if (st->count[ia] != st->count[ib]) {
            diag_add(st->diags, st->key_line[ia], a->section, a->name,
                     "%d %s for %d values in %s (line %d)", st->count[ia],
                     a->kind == DECK_TABLE ? (st->count[ia] == 1 ? "row" : "rows")
                                           : (st->count[ia] == 1 ? "value" : "values"),
                     st->count[ib], b->name, st->key_line[ib]);
            st->bad[ia] = true;
        }
    }
    for (size_t i = 0; i < deck_key_count; i++) {
        if (deck_keys[i].kind == DECK_LIST && st->key_line[i] != 0 && st->count[i] == 0
            && !st->bad[i]) {
            diag_add(st->diags, st->key_line[i], deck_keys[i].section, deck_keys[i].name,
                     "no values; expected %s", deck_keys[i].what);
            st->bad[i] = true;
        }
    }
    (void)end_line;
}

enum sim_status sim_deck_parse(const char *text, size_t len, struct sim_config *cfg,
                               struct sim_diags *diags)
{
    struct deck_state st;
    struct check_ctx ctx;
    bool any_bad = false;
    int end_line, rc;

    diags->count = 0;
    diags->dropped = 0;
    if (!check_text(text, len, diags))
        return SIM_EDECK;
    memset(&st, 0, sizeof st);
    st.cfg = cfg;
    st.diags = diags;
    st.text = text;
    st.len = len;
    st.section = -1;
    st.skip_section = true;
    st.last_key = -1;
    end_line = count_lines(text, len);
    rc = ini_parse_stream(deck_reader, &st, deck_handler, &st);
    if (rc > 0 && diags->count == 0)
        diag_add(diags, rc, "", "", "cannot read this line");
    if (rc < 0) {
        diag_add(diags, 0, "", "", "out of memory while reading the deck");
        return SIM_EDECK;
    }
    {
        bool any_section = false;

        for (size_t i = 0; i < deck_section_count; i++)
            any_section |= st.section_line[i] != 0;
        if (!any_section && diags->count == 0) {
            diag_add(diags, 0, "", "",
                     "empty deck: no sections; a deck starts with [vehicle] (see evsim-deck(5))");
            return SIM_EDECK;
        }
    }
    for (size_t i = 0; i < deck_section_count; i++) {
        if (deck_sections[i].required && st.section_line[i] == 0)
            diag_add(diags, end_line, deck_sections[i].name, "",
                     "section missing; every deck has [vehicle], [environment], "
                     "[transmission], [motor], [controller] and [battery]");
    }
    cfg->hybrid.present = st.section_line[deck_section_find("hybrid")] != 0;
    check_counts(&st, end_line);
    check_presence(&st, end_line);
    for (size_t i = 0; i < deck_key_count; i++)
        any_bad |= st.bad[i];
    if (diags->count == 0 && !any_bad) {
        /* Relations between keys, only once each key is good on its own. */
        ctx.st = &st;
        ctx.end_line = end_line;
        config_check(cfg, report_at_key, &ctx);
    }
    diag_sort(diags);
    return diags->count > 0 || diags->dropped > 0 ? SIM_EDECK : SIM_OK;
}

/* The other half of a table and its axis (or two lists of one count), or NULL. */
static const struct deck_key *paired_key(const struct deck_key *k)
{
    for (size_t i = 0; i < sizeof pairs / sizeof pairs[0]; i++) {
        const struct deck_key *a = deck_key_find(pairs[i][0], pairs[i][1]);
        const struct deck_key *b = deck_key_find(pairs[i][2], pairs[i][3]);

        if (k == a)
            return b;
        if (k == b)
            return a;
    }
    return NULL;
}

/* A table given whole: its values row after row, read a row at a time as
 * the deck's continuation lines are. */
static void set_table(struct deck_state *st, const struct deck_key *k, char *value, int rows)
{
    char *tokens[SIM_MOTOR_MAX_ROWS * SIM_MOTOR_COLS + 1];
    int most = (int)(sizeof tokens / sizeof tokens[0]);
    int n = tokenize(value, tokens, most);

    if (n > most - 1 || n % k->cols != 0 || n / k->cols != rows) {
        diag_key(st, k, "%d values; expected %d rows of %d (%s), row after row", n, rows, k->cols,
                 k->what);
        return;
    }
    /* Each row's tokens straight from the value's: a row of long numbers
     * written back out would not fit a deck's line. */
    for (int r = 0; r < rows; r++)
        take_table_row(st, k, tokens + r * k->cols, k->cols);
}

enum sim_status sim_deck_set(struct sim_config *cfg, const char *section, const char *key,
                             const char *value, struct sim_diags *diags)
{
    struct deck_state st;
    const struct deck_key *k, *pair;
    char *val, cond[160];
    int sec = deck_section_find(section), before = 0;

    diags->count = 0;
    diags->dropped = 0;
    memset(&st, 0, sizeof st);
    st.cfg = cfg;
    st.diags = diags;
    st.section = sec;
    st.last_key = -1;
    if (sec < 0) {
        const char *near = nearest_section(section);

        if (near != NULL)
            diag_add(diags, 0, section, "", "unknown section; did you mean [%s]?", near);
        else
            diag_add(diags, 0, section, "",
                     "unknown section; a deck has [vehicle], [environment], [transmission], "
                     "[motor], [controller], [battery], [hybrid], [schedule] and [program]");
        return SIM_EDECK;
    }
    k = deck_key_find(section, key);
    if (k == NULL) {
        unknown_key(&st, sec, key);
        return SIM_EDECK;
    }
    if (!config_when_holds(cfg, k->when)) {
        config_when_text(cfg, k->when, cond, sizeof cond);
        diag_add(diags, 0, k->section, k->name, "only read when %s", cond);
        return SIM_EDECK;
    }
    /* As long as it is: a whole map is a few hundred numbers on one line,
     * more than a deck's line would hold. */
    val = malloc(strlen(value) + 1);
    if (val == NULL) {
        diag_key(&st, k, "out of memory for its value of %zu characters", strlen(value));
        return SIM_EDECK;
    }
    memcpy(val, value, strlen(value) + 1);
    strip_comment(val);
    /* A map keeps its rows and their axis its values: one of the pair alone
     * cannot change how many there are. */
    pair = paired_key(k);
    if (pair != NULL)
        before = *(int *)((char *)cfg + (pair->kind == DECK_LIST ? pair->count_offset
                                                                  : k->count_offset));
    if (k->kind == DECK_TABLE) {
        set_table(&st, k, val, before);
    } else {
        if (k->kind == DECK_LIST)
            *(int *)((char *)cfg + k->count_offset) = 0;
        read_value(&st, k, val);
    }
    if (diags->count == 0 && k->kind == DECK_LIST) {
        int n = *(int *)((char *)cfg + k->count_offset);

        if (n == 0)
            diag_key(&st, k, "no values; expected %s", k->what);
        else if (pair != NULL && n != before)
            diag_key(&st, k, "%d %s for the %d of %s; give as many (a deck, edited, can change "
                             "both)",
                     n, n == 1 ? "value" : "values", before, pair->name);
    }
    free(val);
    return diags->count > 0 || diags->dropped > 0 ? SIM_EDECK : SIM_OK;
}
