/*
 * options.c - a command's option tables read with getopt_long (options.h).
 * Long options may be shortened to any unambiguous prefix and given as
 * --name VALUE or --name=VALUE, as GNU tools take them.
 */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "fail.h"
#include "options.h"

#define OPTIONS_MAX 64
#define OPT_BASE 256                 /* getopt's val for the k-th option: OPT_BASE + k */

/* Every option of the groups, flat, with the group each came from. */
struct flat {
    struct option longs[OPTIONS_MAX + 2];
    const struct option_def *def[OPTIONS_MAX];
    size_t group[OPTIONS_MAX];
    int n;
};

static void flatten(const struct option_group *groups, size_t n_groups, struct flat *f)
{
    f->n = 0;
    for (size_t g = 0; g < n_groups; g++) {
        for (const struct option_def *d = groups[g].defs; d->name != NULL; d++) {
            if (f->n == OPTIONS_MAX)
                break;
            f->longs[f->n] = (struct option){ d->name, d->arg != NULL ? required_argument
                                                                       : no_argument,
                                              NULL, OPT_BASE + f->n };
            f->def[f->n] = d;
            f->group[f->n] = g;
            f->n++;
        }
    }
    f->longs[f->n] = (struct option){ "help", no_argument, NULL, 'h' };
    f->longs[f->n + 1] = (struct option){ NULL, 0, NULL, 0 };
}

int options_usage_fail(struct fail *why, const char *cmd, const char *usage, const char *what)
{
    if (usage == NULL)
        return fail_add(why, EXIT_BAD_INPUT, "", "%s: %s", cmd, what);
    return fail_add(why, EXIT_BAD_INPUT, "",
                    "%s: %s\nusage: evsim %s %s ('evsim %s --help' lists the options)", cmd, what,
                    cmd, usage, cmd);
}

/* An option getopt refused: unknown, or the prefix of several. */
static int refused(const char *cmd, const char *usage, const struct flat *f, const char *token,
                   struct fail *why)
{
    char what[400];
    size_t len = strcspn(token, "=");
    int matches = 0;

    if (strncmp(token, "--", 2) == 0 && len > 2) {
        size_t used = (size_t)snprintf(what, sizeof what, "ambiguous option '%.*s': it could be",
                                       (int)len, token);

        for (int k = 0; k < f->n; k++) {
            if (strncmp(f->def[k]->name, token + 2, len - 2) == 0 && used < sizeof what) {
                used += (size_t)snprintf(what + used, sizeof what - used, "%s --%s",
                                         matches > 0 ? "," : "", f->def[k]->name);
                matches++;
            }
        }
        if (matches > 1)
            return options_usage_fail(why, cmd, usage, what);
    }
    snprintf(what, sizeof what, "unknown option '%.*s'", (int)len, token);
    return options_usage_fail(why, cmd, usage, what);
}

int options_parse(const char *cmd, const char *usage, int argc, char **argv,
                  const struct option_group *groups, size_t n_groups, int *first,
                  struct fail *why)
{
    struct flat f;
    char **positional = malloc((size_t)(argc > 0 ? argc : 1) * sizeof *positional);
    int npos = 0, ch, index, rc = 0;

    if (positional == NULL)
        return fail_add(why, 1, "", "%s: out of memory", cmd);
    flatten(groups, n_groups, &f);
    opterr = 0;
    optind = 0;   /* glibc: start afresh, as for a new argv */
    /* '-': the other arguments come back in order as 1; ':' a missing
     * value as ':'. */
    while (rc == 0 && (ch = getopt_long(argc, argv, "-:h", f.longs, &index)) != -1) {
        if (ch == 1) {
            positional[npos++] = optarg;
        } else if (ch == 'h' && usage != NULL) {
            rc = OPTIONS_HELP;
        } else if (ch == 'h') {
            rc = refused(cmd, usage, &f, argv[optind - 1], why);
        } else if (ch == ':') {
            char what[160];

            if (optopt >= OPT_BASE && optopt < OPT_BASE + f.n)
                snprintf(what, sizeof what, "--%s needs %s", f.def[optopt - OPT_BASE]->name,
                         f.def[optopt - OPT_BASE]->arg);
            else
                snprintf(what, sizeof what, "'%s' needs a value", argv[optind - 1]);
            rc = options_usage_fail(why, cmd, usage, what);
        } else if (ch == '?') {
            char token[3] = { '-', (char)optopt, '\0' };

            rc = refused(cmd, usage, &f, optopt != 0 ? token : argv[optind - 1], why);
        } else {
            const struct option_group *g = &groups[f.group[ch - OPT_BASE]];

            rc = g->take(g->ctx, f.def[ch - OPT_BASE]->id, optarg, why);
        }
    }
    /* The other arguments at the end of argv, in the order given. */
    for (int i = 0; rc == 0 && i < npos; i++)
        argv[argc - npos + i] = positional[i];
    *first = argc - npos;
    free(positional);
    return rc;
}
