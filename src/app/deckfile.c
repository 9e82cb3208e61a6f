/* deckfile.c - loading a deck, whatever it is and wherever it comes from (deckfile.h). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "build-config.h"
#include "cli.h"
#include "deckfile.h"
#include "fail.h"

#define DECK_MAX_BYTES (4u << 20)   /* a deck is a page of text; refuse a disk image */

char *deckfile_read(const char *path, size_t max, size_t *len, const char **why)
{
    static char too_big[64];
    struct stat sb;
    FILE *f;
    char *buf;
    size_t n;

    f = fopen(path, "rb");
    if (f == NULL) {
        *why = strerror(errno);
        return NULL;
    }
    if (fstat(fileno(f), &sb) != 0) {
        *why = strerror(errno);
        fclose(f);
        return NULL;
    }
    if (S_ISDIR(sb.st_mode)) {
        *why = "is a directory";
        fclose(f);
        return NULL;
    }
    buf = malloc(max + 1);
    if (buf == NULL) {
        *why = "out of memory";
        fclose(f);
        return NULL;
    }
    n = fread(buf, 1, max + 1, f);
    if (ferror(f)) {
        *why = strerror(errno);
        free(buf);
        fclose(f);
        return NULL;
    }
    fclose(f);
    if (n > max) {
        snprintf(too_big, sizeof too_big, "larger than %zu bytes", max);
        *why = too_big;
        free(buf);
        return NULL;
    }
    buf[n] = '\0';
    *len = n;
    return buf;
}

/* A recording's deck's problems, where they are in the recording (its
 * line, and the deck's own line and name after it), then what was refused. */
static int recording_diags(const struct deck_source *src, const struct sim_diags *diags,
                           struct fail *why)
{
    char where[FAIL_WHERE_MAX], text[FAIL_TEXT_MAX];

    for (int i = 0; i < diags->count; i++) {
        struct sim_diags one = *diags;
        int deck_line = diags->d[i].line;

        snprintf(one.file, sizeof one.file, "%s", src->recording);
        if (deck_line > 0)
            one.d[i].line = src->recording_line + deck_line;
        sim_diag_where(&one, i, where, sizeof where);
        sim_diag_text(&one, i, text, sizeof text);
        if (deck_line > 0)
            fail_add(why, EXIT_BAD_INPUT, where, "%s (line %d of its deck, %s)", text, deck_line,
                     diags->file);
        else
            fail_add(why, EXIT_BAD_INPUT, where, "%s (its deck, %s)", text, diags->file);
    }
    if (diags->dropped > 0)
        fail_add(why, EXIT_BAD_INPUT, src->recording, "and %d more problems", diags->dropped);
    return fail_add(why, EXIT_BAD_INPUT, src->recording,
                    "the deck it holds does not load in this evsim (%s; the recording was made "
                    "by evsim %s)",
                    PACKAGE_VERSION,
                    src->recording_version != NULL ? src->recording_version : "unknown");
}

/* The text of the deck: its file's, the built-in deck's or the one given. */
static int read_text(const struct deck_source *src, struct loaded_deck *out, struct fail *why)
{
    const char *text = src->text, *err, *slash;
    size_t len = src->len;

    if (src->text == NULL && src->path != NULL) {
        snprintf(out->name, sizeof out->name, "%s", src->path);
        out->text = deckfile_read(src->path, DECK_MAX_BYTES, &out->len, &err);
        if (out->text == NULL)
            return fail_add(why, EXIT_BAD_INPUT, src->path, "cannot read %s: %s",
                            src->card ? "card deck" : "deck", err);
        slash = strrchr(src->path, '/');
        if (slash == src->path)
            snprintf(out->dir, sizeof out->dir, "/");
        else if (slash != NULL)
            snprintf(out->dir, sizeof out->dir, "%.*s", (int)(slash - src->path), src->path);
        else
            snprintf(out->dir, sizeof out->dir, ".");
        return 0;
    }
    if (src->text == NULL) {
        const struct sim_builtin *b = sim_builtin_find(CLI_REFERENCE_DECK);

        if (b == NULL)
            return fail_add(why, 1, "", "the built-in reference deck is missing from this build");
        snprintf(out->name, sizeof out->name, "%s" DECKFILE_BUILT_IN, CLI_REFERENCE_DECK);
        text = b->text;
        len = b->len;
    } else {
        snprintf(out->name, sizeof out->name, "%s", src->path != NULL ? src->path : "deck");
    }
    out->text = malloc(len + 1);
    if (out->text == NULL)
        return fail_add(why, 1, "", "out of memory");
    memcpy(out->text, text, len);
    out->text[len] = '\0';
    out->len = len;
    return 0;
}

int deckfile_load(const struct deck_source *src, struct loaded_deck *out, struct fail *why)
{
    struct sim_diags diags;
    enum sim_status st;
    int rc;

    memset(out, 0, sizeof *out);
    rc = read_text(src, out, why);
    if (rc != 0) {
        deckfile_free(out);
        return rc;
    }
    sim_config_default(&out->cfg);
    snprintf(diags.file, sizeof diags.file, "%s", out->name);
    out->card = src->card || sim_text_is_card_deck(out->text, out->len);
    if (out->card)
        st = sim_card_parse(out->text, out->len, src->compat, &out->cfg, &out->schedule, &diags);
    else
        st = sim_deck_parse(out->text, out->len, &out->cfg, &diags);
    if (st != SIM_OK) {
        rc = src->recording != NULL ? recording_diags(src, &diags, why)
                                    : fail_diags(why, &diags);
        deckfile_free(out);
        return rc;
    }
    return 0;
}

void deckfile_free(struct loaded_deck *d)
{
    free(d->text);
    d->text = NULL;
    sim_schedule_free(d->schedule);
    d->schedule = NULL;
}

size_t deckfile_bare_len(const char *name)
{
    size_t n = strlen(name), b = strlen(DECKFILE_BUILT_IN);

    return n > b && strcmp(name + n - b, DECKFILE_BUILT_IN) == 0 ? n - b : n;
}
