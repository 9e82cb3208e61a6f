/* output.c - a batch run's outputs, as the command line asks (output.h). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "drive_figure.h"
#include "output.h"
#include "say.h"

enum { OUT_JSON, OUT_SUMMARY, OUT_CSV, OUT_SVG };

const struct option_def output_options[] = {
    { "json", NULL, "the summary as one JSON object, instead of the report", OUT_JSON, NULL },
    { "summary", NULL, "the report without its table of increments", OUT_SUMMARY, NULL },
    { "csv", "FILE|-", "the trace of every increment as CSV, to a file or the standard output",
      OUT_CSV, NULL },
    { "svg", "FILE", "the drive as an SVG figure: speed and band, who drove, current, battery",
      OUT_SVG, NULL },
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
    else if (id == OUT_SVG)
        out->svg = value;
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

/* The report held, printed if the run came to 0; rc, or 1 if it could not
 * be held whole. */
static int print_held(struct output *o, int rc)
{
    bool whole;

    if (o->held == NULL)
        return rc;
    whole = !ferror(o->held);
    if (fclose(o->held) != 0)
        whole = false;
    o->held = NULL;
    if (rc == 0 && !whole) {
        say_error("no memory to hold the report");
        rc = 1;
    }
    if (rc == 0 && (fwrite(o->held_text, 1, o->held_len, stdout) != o->held_len
                    || fflush(stdout) != 0)) {
        say_error("cannot write the standard output");
        rc = 1;
    }
    free(o->held_text);
    o->held_text = NULL;
    return rc;
}

int output_check(const struct output *o)
{
    const char *paths[2] = { csv_file(o) ? o->csv : NULL, o->svg }, *why;

    for (int i = 0; i < 2; i++) {
        if (paths[i] != NULL && savefile_check(paths[i], &why) != 0) {
            say_error("%s: cannot write: %s", paths[i], why);
            return EXIT_BAD_INPUT;
        }
    }
    return 0;
}

int output_open(struct output *o, struct batch_output *b)
{
    const char *why;

    memset(b, 0, sizeof *b);
    o->held = NULL;
    b->table = o->table;
    b->json = o->json ? stdout : NULL;
    /* The report goes to the standard output unless something else does:
     * held until the run is done, so that a run that fails (its CSV file
     * unwritable halfway, say) leaves no half of a report behind. */
    if (!o->json && (o->csv == NULL || csv_file(o))) {
        o->held = open_memstream(&o->held_text, &o->held_len);
        if (o->held == NULL) {
            say_error("no memory to hold the report: %s", strerror(errno));
            return 1;
        }
        b->report = o->held;
    }
    if (o->svg != NULL) {
        o->figure = drive_figure_new();
        if (o->figure == NULL) {
            say_error("no memory for the drive's figure");
            return print_held(o, 1);
        }
        b->figure = o->figure;
    }
    if (o->csv != NULL && !csv_file(o)) {
        b->csv = stdout;
    } else if (csv_file(o)) {
        if (savefile_open(&o->save, o->csv, &why) != 0) {
            say_error("%s: cannot write: %s", o->csv, why);
            return print_held(o, EXIT_BAD_INPUT);
        }
        b->csv = o->save.f;
    }
    return 0;
}

/* The figure to o->svg, whole or not at all; rc, or 1 after saying why. */
static int save_figure(struct output *o, int rc)
{
    struct savefile save;
    const char *why;

    if (rc != 0 || o->figure == NULL)
        return rc;
    if (savefile_open(&save, o->svg, &why) != 0) {
        say_error("%s: cannot write: %s", o->svg, why);
        return 1;
    }
    if (drive_figure_write(o->figure, save.f, NULL) != 0) {
        savefile_abort(&save);
        say_error("%s: no memory to draw the figure", o->svg);
        return 1;
    }
    if (savefile_commit(&save, &why) != 0) {
        say_error("%s: cannot write: %s", o->svg, why);
        return 1;
    }
    return 0;
}

int output_close(struct output *o, int rc)
{
    const char *why;

    if (csv_file(o) && rc != 0) {
        savefile_abort(&o->save);
    } else if (csv_file(o) && savefile_commit(&o->save, &why) != 0) {
        say_error("%s: cannot write: %s", o->csv, why);
        rc = 1;
    }
    rc = save_figure(o, rc);
    drive_figure_free(o->figure);
    o->figure = NULL;
    return print_held(o, rc);
}
