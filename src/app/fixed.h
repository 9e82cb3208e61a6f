/* fixed.h - numbers as fixed-point text, the same characters as printf's
 * "%W.Df", without its arbitrary-precision cost (the report's table is tens
 * of thousands of numbers).  For the report, not for parsing. */
#ifndef EVSIM_FIXED_H
#define EVSIM_FIXED_H

#include <stddef.h>

/* v as "%*.*f" with width w and d decimals at p, at most size - 1
 * characters and a NUL (as snprintf cuts it); the characters written, NUL
 * excluded.  size must be at least 1. */
int fixed_put(char *p, size_t size, double v, int w, int d);

#endif
