#!/bin/sh
# reference.sh - the shipped reference car reproduces the report's predictions
# for it (ch. IV) within 10 %, in both modes, for every figure but the two that
# docs/reference-results.md explains: the urban cost on the battery's basis
# (default mode) and the 0-50 km/h time.
. "$EVSIM_SRCDIR/tests/tap.sh"
table=$(sh "$EVSIM_SRCDIR/tools/reference-table.sh" "$EVSIM")

within() {
    row=$1
    col=$2   # 6: default vs report, 7: 1983 vs report
    line=$(printf '%s\n' "$table" | grep -F "| $row |")
    dev=$(printf '%s\n' "$line" | awk -F'|' -v c="$col" '{ gsub(/[ %+]/, "", $c); print $c }')
    awk -v d="$dev" 'BEGIN { exit !(d <= 10 && d >= -10) }'
    ok $? "$row, $([ "$col" -eq 6 ] && echo default || echo 1983) mode, within 10 % ($dev %)" "$line"
}

for col in 6 7; do
    within "  the same on the report's basis (motor output)" $col
    within "88 km/h cruise cost, \$/km" $col
    within "88 km/h range to 100 % discharge, km" $col
    within "speed at the end of the range, km/h" $col
    within "top speed, km/h" $col
done
within "urban (FUDS) cost, \$/km" 7
within "urban endurance from one FUDS, min" 6
within "urban endurance from one FUDS, min" 7

# The two figures outside 10 % are as docs/reference-results.md says: slower
# than the report's 13 s but under 20 s (whole seconds, and interpolated at
# 0.1-s increments, no later than the whole second), and the battery's basis
# dearer.
accel=$(printf '%s\n' "$table" | grep -F "| 0-50 km/h, s |" | awk -F'|' '{ print $4 + 0 }')
fine=$(printf '%s\n' "$table" | grep -F "the moment it passes 50 km/h" | awk -F'|' '{ print $4 + 0 }')
[ "$accel" -gt 13 ] && [ "$accel" -lt 20 ] \
    && awk -v f="$fine" -v a="$accel" 'BEGIN { exit !(f > 13 && f <= a + 1) }'
ok $? "0-50 km/h in $accel s ($fine s interpolated): slower than the report's 13 s, as explained"
done_testing
