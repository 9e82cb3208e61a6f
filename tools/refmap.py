#!/usr/bin/env python3
"""refmap.py - print the reference motor efficiency map of docs/design.md §11 as deck rows.

eta(n, p) = min(88, max(75, base(p) + delta(n))), base(p) = 87 - 11 log10(p/100)^2 for
p <= 100 and 87 - 2.3 (p - 100)/100 above; delta(n) = -5 ((2500 - n)/2000)^2 below
2500 rpm, 0 from 2500 to 4000 rpm, -0.5 above; rounded to 0.1; the 300 % column
repeats the 290 % column.  Kept to show where decks/testbed.deck's map came from.
"""
import math

SPEEDS = [500, 1000, 1500, 2000, 2500, 3000, 3500, 4000, 5000, 6000]


def base(p):
    if p <= 100:
        return 87 - 11 * math.log10(p / 100) ** 2
    return 87 - 2.3 * (p - 100) / 100


def delta(n):
    if n < 2500:
        return -5 * ((2500 - n) / 2000) ** 2
    if n <= 4000:
        return 0.0
    return -0.5


for n in SPEEDS:
    row = []
    for col in range(1, 31):
        p = min(col, 29) * 10
        row.append("%.1f" % round(min(88, max(75, base(p) + delta(n))), 1))
    print("    " + " ".join(row) + ("" if n == SPEEDS[-1] else ""))
