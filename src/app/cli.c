/* cli.c - the numbers the command line and a recording's options take (cli.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "cli.h"

bool cli_number(const char *s, double *out)
{
    char *end;

    *out = strtod(s, &end);
    return end != s && *end == '\0' && isfinite(*out);
}

bool cli_whole(const char *s, long lo, long hi, long *out)
{
    double v;

    if (!cli_number(s, &v) || v != floor(v) || v < (double)lo || v > (double)hi)
        return false;
    *out = (long)v;
    return true;
}
