/*
 * fit.h - text made to fit a width without cutting a word: the columns a
 * text takes, the first of its forms (longest first) that fits, a long
 * text wrapped at its spaces, and a driver's name said shorter by rule
 * ("LQR case 8", "LQR 8", "L8").  A leaf: no curses, nothing else of the
 * dashboard's.
 */
#ifndef EVSIM_UI_FIT_H
#define EVSIM_UI_FIT_H

#include <stddef.h>

/* The columns a UTF-8 text takes (every character the dashboard draws is
 * one column wide). */
int fit_columns(const char *s);

/* The first of n forms that fits width columns; the last if none does
 * (it is the shortest, and the caller's to keep short enough). */
const char *fit_first(int width, const char *const *forms, size_t n);

/* A line of a wrapped text: its bytes from `from`, len of them. */
struct fit_line {
    int from, len;
};

/* text wrapped into lines of at most width columns at its spaces (and at
 * its newlines), into out[0..max); how many lines it takes (which may be
 * more than max: those past it are not kept).  A word longer than a line
 * is broken after a '/' if it has one in reach, else at the width. */
int fit_wrap(const char *text, int width, struct fit_line *out, int max);

/* A driver's name in at most width columns, into out[0..n): the name
 * whole; its paths to their last parts ("lua pi.lua"); its first word and
 * its last ("LQR 8"); the first word's initial and a variant's number
 * ("L8"); the first word; its initial; or "" where nothing fits.  A part in
 * brackets ("you (70 %)") is a word of its own. */
void fit_name(const char *name, int width, char *out, size_t n);

/* A path in at most width columns, into out[0..n): whole, or its last
 * parts after ".../" as many as fit (the file's name at least). */
void fit_path(const char *path, int width, char *out, size_t n);

#endif
