/* deckfile.c - reading decks from disk (or the built-in reference) for the front ends. */
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include "deckfile.h"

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

void deckfile_print_diags(const struct sim_diags *diags)
{
    char line[SIM_PATH_MAX + 400];

    for (int i = 0; i < diags->count; i++) {
        sim_diag_format(diags, i, line, sizeof line);
        fprintf(stderr, "%s\n", line);
    }
    if (diags->dropped > 0)
        fprintf(stderr, "%s: and %d more problems\n", diags->file, diags->dropped);
}

int deckfile_load(const char *path, struct loaded_deck *out)
{
    struct sim_diags diags;
    const char *why, *slash;

    memset(out, 0, sizeof *out);
    if (path == NULL) {
        const struct sim_builtin *b = sim_builtin_find(CLI_REFERENCE_DECK);

        if (b == NULL) {
            cli_error("the built-in reference deck is missing from this build");
            return 1;
        }
        snprintf(out->name, sizeof out->name, "%s" DECKFILE_BUILT_IN, CLI_REFERENCE_DECK);
        out->text = malloc(b->len + 1);
        if (out->text == NULL) {
            cli_error("out of memory");
            return 1;
        }
        memcpy(out->text, b->text, b->len + 1);
        out->len = b->len;
    } else {
        snprintf(out->name, sizeof out->name, "%s", path);
        out->text = deckfile_read(path, DECK_MAX_BYTES, &out->len, &why);
        if (out->text == NULL) {
            fprintf(stderr, "%s: cannot read deck: %s\n", path, why);
            return EXIT_BAD_INPUT;
        }
        slash = strrchr(path, '/');
        if (slash == path)
            snprintf(out->dir, sizeof out->dir, "/");
        else if (slash != NULL)
            snprintf(out->dir, sizeof out->dir, "%.*s", (int)(slash - path), path);
        else
            snprintf(out->dir, sizeof out->dir, ".");
    }
    sim_config_default(&out->cfg);
    snprintf(diags.file, sizeof diags.file, "%s", out->name);
    if (sim_deck_parse(out->text, out->len, &out->cfg, &diags) != SIM_OK) {
        deckfile_print_diags(&diags);
        deckfile_free(out);
        return EXIT_BAD_INPUT;
    }
    return 0;
}

void deckfile_free(struct loaded_deck *d)
{
    free(d->text);
    d->text = NULL;
}

size_t deckfile_bare_len(const char *name)
{
    size_t n = strlen(name), b = strlen(DECKFILE_BUILT_IN);

    return n > b && strcmp(name + n - b, DECKFILE_BUILT_IN) == 0 ? n - b : n;
}
