/* cmd_sweep_join.c - `evsim sweep --join FILE...`: the CSV files of a
 * sweep's shards, 1 to N, joined into the whole sweep's table as one run
 * writes it (sweep_join.h), to the standard output or a file kept whole. */
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "cmd.h"
#include "fail.h"
#include "options.h"
#include "parse.h"
#include "savefile.h"
#include "say.h"
#include "sweep_join.h"

#define JOIN_USAGE "--join FILE... [--csv FILE|-]"

enum join_opt { OPT_JOIN, OPT_CSV };

static const struct option_def join_options[] = {
    { "join", NULL, "join the shards' CSV files, given 1 to N, into the whole sweep's table",
      OPT_JOIN, NULL },
    { "csv", "FILE|-", "the table to a file, kept whole, or the standard output (the default: -)",
      OPT_CSV, NULL },
    { NULL, NULL, NULL, 0, NULL },
};

static int take_join(void *ctx, int id, const char *value, struct fail *why)
{
    const char **csv = ctx;

    (void)why;
    switch ((enum join_opt)id) {
    case OPT_JOIN:
        return 0;
    case OPT_CSV:
        *csv = value;
        return 0;
    }
    return 0;                        /* every option has its case above */
}

/* The joined table to path, written whole or not at all. */
static int join_to_file(const char *const *paths, int n, const char *path)
{
    struct savefile save;
    struct fail why;
    const char *err;
    int rc;

    if (savefile_open(&save, path, &err) != 0) {
        fprintf(stderr, "%s: cannot write: %s\n", path, err);
        return EXIT_BAD_INPUT;
    }
    fail_clear(&why);
    rc = sweep_join(paths, n, save.f, &why);
    if (rc != 0) {
        savefile_abort(&save);
        return say_fail(&why);
    }
    if (savefile_commit(&save, &err) != 0) {
        fprintf(stderr, "%s: cannot write: %s\n", path, err);
        return 1;
    }
    return 0;
}

int cmd_sweep_join_exec(int argc, char **argv)
{
    const char *csv = NULL;
    const struct option_group group = { join_options, take_join, &csv };
    struct fail why;
    int first, rc;

    rc = parse_options("sweep", JOIN_USAGE, argc, argv, &group, 1, &first);
    if (rc != 0)
        return rc == OPTIONS_HELP ? 0 : rc;
    if (first >= argc)
        return parse_usage_error("sweep", JOIN_USAGE,
                                 "--join needs the shards' CSV files, shard 1 first");
    if (csv != NULL && strcmp(csv, "-") != 0)
        return join_to_file((const char *const *)argv + first, argc - first, csv);
    fail_clear(&why);
    rc = sweep_join((const char *const *)argv + first, argc - first, stdout, &why);
    if (rc != 0)
        return say_fail(&why);
    if (fflush(stdout) != 0) {
        say_error("cannot write the standard output");
        return 1;
    }
    return 0;
}
