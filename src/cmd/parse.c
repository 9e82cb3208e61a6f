/* parse.c - a command's command line (parse.h). */
#include <stdio.h>
#include <string.h>

#include "fail.h"
#include "options.h"
#include "parse.h"
#include "say.h"
#include "setup.h"

/* The command's usage and every option of its groups, to stdout. */
static void print_help(const char *cmd, const char *usage, const struct option_group *groups,
                       size_t n_groups)
{
    int width = 0;

    for (size_t g = 0; g < n_groups; g++) {
        for (const struct option_def *d = groups[g].defs; d->name != NULL; d++) {
            int w = (int)strlen(d->name) + (d->arg != NULL ? (int)strlen(d->arg) + 1 : 0);

            width = w > width ? w : width;
        }
    }
    printf("usage: evsim %s %s\n\noptions:\n", cmd, usage);
    for (size_t g = 0; g < n_groups; g++) {
        for (const struct option_def *d = groups[g].defs; d->name != NULL; d++) {
            char left[96], choices[400] = "";

            snprintf(left, sizeof left, "%s%s%s", d->name, d->arg != NULL ? " " : "",
                     d->arg != NULL ? d->arg : "");
            if (d->choices != NULL)
                d->choices(choices, sizeof choices);
            printf("  --%-*s  %s%s%s\n", width, left, d->help, choices[0] != '\0' ? " " : "",
                   choices);
        }
    }
    printf("  --%-*s  %s\n\nSee evsim(1).\n", width, "help", "this help");
}

int parse_options(const char *cmd, const char *usage, int argc, char **argv,
                  const struct option_group *groups, size_t n_groups, int *first)
{
    struct fail why;
    int rc;

    fail_clear(&why);
    rc = options_parse(cmd, usage, argc, argv, groups, n_groups, first, &why);
    if (rc == OPTIONS_HELP)
        print_help(cmd, usage, groups, n_groups);
    else if (rc != 0)
        say_fail(&why);
    return rc;
}

int parse_run(const char *cmd, const char *usage, int argc, char **argv,
              const struct option_group *groups, size_t n_groups, struct run_options *o)
{
    int first, rc = parse_options(cmd, usage, argc, argv, groups, n_groups, &first);

    if (rc != 0)
        return rc;
    if (argc - first > 1)
        return parse_usage_error(cmd, usage, "one deck at a time");
    o->deck = first < argc ? argv[first] : NULL;
    o->say = say_line;
    return 0;
}

int parse_usage_error(const char *cmd, const char *usage, const char *what)
{
    struct fail why;

    fail_clear(&why);
    options_usage_fail(&why, cmd, usage, what);
    return say_fail(&why);
}
