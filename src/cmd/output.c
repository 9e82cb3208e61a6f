/* output.c - a batch run's outputs, as the command line asks (output.h). */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "output.h"

enum { OUT_JSON, OUT_SUMMARY, OUT_CSV };

const struct option_def output_options[] = {
    { "json", NULL, "the summary as one JSON object, instead of the report", OUT_JSON, NULL },
    { "summary", NULL, "the report without its table of increments", OUT_SUMMARY, NULL },
    { "csv", "FILE|-", "the trace of every increment as CSV, to a file or the standard output",
      OUT_CSV, NULL },
    { NULL, NULL, NULL, 0, NULL },
};

int output_take(void *ctx, int id, const char *value, struct fail *why)
{
    struct output *out = ctx;

    (void)why;
    if (id == OUT_JSON)
        out->json = true;
    else if (id == OUT_SUMMARY)
        out->table = false;
    else
        out->csv = value;
    return 0;
}

const char *output_stdout_clash(const char **csv, bool json)
{
    /* --csv /dev/stdout (or the file the output is redirected to) is --csv -:
     * the trace alone, not interleaved with the report. */
    if (*csv != NULL && savefile_descriptor(*csv) == 1)
        *csv = "-";
    if (json && *csv != NULL && strcmp(*csv, "-") == 0)
        return "--json and --csv - both want the standard output";
    return NULL;
}

/* Is the CSV a file of its own? */
static bool csv_file(const struct output *o)
{
    return o->csv != NULL && strcmp(o->csv, "-") != 0;
}

int output_open(struct output *o, struct batch_output *b)
{
    const char *why;

    memset(b, 0, sizeof *b);
    b->table = o->table;
    b->json = o->json ? stdout : NULL;
    /* The report goes to the standard output unless something else does. */
    if (!o->json && (o->csv == NULL || csv_file(o)))
        b->report = stdout;
    if (o->csv != NULL && !csv_file(o)) {
        b->csv = stdout;
    } else if (csv_file(o)) {
        if (savefile_open(&o->save, o->csv, &why) != 0) {
            fprintf(stderr, "%s: cannot write: %s\n", o->csv, why);
            return EXIT_BAD_INPUT;
        }
        b->csv = o->save.f;
    }
    return 0;
}

int output_close(struct output *o, int rc)
{
    const char *why;

    if (!csv_file(o))
        return rc;
    if (rc != 0) {
        savefile_abort(&o->save);
    } else if (savefile_commit(&o->save, &why) != 0) {
        fprintf(stderr, "%s: cannot write: %s\n", o->csv, why);
        return 1;
    }
    return rc;
}
