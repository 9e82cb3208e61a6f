/*
 * json.h - JSON as every evsim command writes it: members and elements
 * with ", " between them and ": " after a key, a number in the fewest
 * digits that keep ten of them (null when it is not finite: JSON has no
 * infinity or NaN), a string escaped.  The writer keeps where it is, so
 * no caller counts commas.
 */
#ifndef EVSIM_JSON_H
#define EVSIM_JSON_H

#include <stdbool.h>
#include <stdio.h>

#define JSON_NUMBER_FORMAT "%.10g"
#define JSON_MAX_DEPTH 8

struct json {
    FILE *f;
    int depth;                       /* objects and arrays open */
    bool empty[JSON_MAX_DEPTH + 1];  /* nothing in the one at each depth yet */
};

/* Begin writing one value (an object, an array) to f. */
void json_start(struct json *j, FILE *f);

/* An object or an array, as a member (key) or an element (key NULL), and
 * its end. */
void json_object(struct json *j, const char *key);
void json_array(struct json *j, const char *key);
void json_end_object(struct json *j);
void json_end_array(struct json *j);

/* A value, as a member (key) or an element (key NULL). */
void json_number(struct json *j, const char *key, double v);
void json_integer(struct json *j, const char *key, long long v);
void json_string(struct json *j, const char *key, const char *s);
void json_null(struct json *j, const char *key);
/* A number (finite) in at most `digits` significant digits, as "%.*g". */
void json_number_digits(struct json *j, const char *key, double v, int digits);

#endif
