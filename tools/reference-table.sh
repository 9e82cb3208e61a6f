#!/bin/sh
# reference-table.sh - run the shipped reference deck as the report ran its
# test-bed car (ch. IV) and print the side-by-side table of docs/reference-results.md.
# Usage: tools/reference-table.sh [EVSIM]   (default ./evsim)
set -eu
evsim=${1:-./evsim}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

num() { sed -n "s/.*\"$1\": \\([-0-9.e]*\\).*/\\1/p" "$2"; }
pct() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%+.1f %%", (a - b) / b * 100 }'; }

printf 'time_s,speed_kmh\n0,50\n60,50\n' >"$tmp/accel.csv"
printf 'time_s,speed_kmh\n0,150\n900,150\n' >"$tmp/top.csv"

for mode in default 1983; do
    "$evsim" run --compat $mode --json >"$tmp/fuds.$mode"
    "$evsim" run --compat $mode --schedule cruise:88 --repeat until-empty --json >"$tmp/cruise.$mode"
    # The first 1-s increment at or above 50 km/h (an increment that can reach
    # the schedule's 50 ends on it exactly: a whole second by construction);
    # and, from 0.1-s increments, the moment the speed, linear between
    # increments, passes 50.
    "$evsim" run --compat $mode --schedule "$tmp/accel.csv" --csv - \
        | awk -F, 'NR > 1 && $3 >= 50 { print $1 + 0; exit }' >"$tmp/accel.$mode"
    [ $mode = default ] && "$evsim" run --compat $mode --schedule "$tmp/accel.csv" --step 0.1 --csv - \
        | awk -F, 'NR > 1 && $3 >= 50 { printf "%.1f\n", t0 + (50 - v0) / ($3 - v0) * ($1 - t0); exit }
                   NR > 1 { t0 = $1; v0 = $3 }' >>"$tmp/accel.$mode"
    "$evsim" run --compat $mode --schedule "$tmp/top.csv" --csv - \
        | awk -F, 'NR > 1 && $3 > m { m = $3 } END { printf "%.1f\n", m }' >"$tmp/top.$mode"
done

row() {
    printf '| %s | %s | %s | %s | %s | %s |\n' "$1" "$2" "$3" "$4" "$(pct "$3" "$2")" "$(pct "$4" "$2")"
}
urban() { awk -v e="$(num electric_cost_per_km "$1")" -v f="$(num fuel_cost_per_km "$1")" 'BEGIN { printf "%.4f", e + f }'; }
urban_motor() {
    awk -v m="$(num motor_kwh "$1")" -v d="$(num distance_km "$1")" -v f="$(num fuel_cost_per_km "$1")" \
        'BEGIN { printf "%.4f", m / 0.6 * 0.05 / d + f }'
}
endurance() { awk -v t="$(num time_s "$1")" -v p="$(num discharge_pct "$1")" 'BEGIN { printf "%.0f", t / 60 * 100 / p }'; }

echo "| figure | report | evsim default | evsim 1983 | default vs report | 1983 vs report |"
echo "|---|---|---|---|---|---|"
row "urban (FUDS) cost, \$/km" 0.012 "$(urban "$tmp/fuds.default")" "$(urban "$tmp/fuds.1983")"
row "  the same on the report's basis (motor output)" 0.012 "$(urban_motor "$tmp/fuds.default")" "$(urban_motor "$tmp/fuds.1983")"
row "88 km/h cruise cost, \$/km" 0.0188 "$(urban "$tmp/cruise.default")" "$(urban "$tmp/cruise.1983")"
row "88 km/h range to 100 % discharge, km" 173 "$(printf '%.1f' "$(num range_km "$tmp/cruise.default")")" \
    "$(printf '%.1f' "$(num range_km "$tmp/cruise.1983")")"
row "speed at the end of the range, km/h" 86.9 "$(printf '%.1f' "$(num end_speed_kmh "$tmp/cruise.default")")" \
    "$(printf '%.1f' "$(num end_speed_kmh "$tmp/cruise.1983")")"
row "0-50 km/h, s" 13 "$(sed -n 1p "$tmp/accel.default")" "$(sed -n 1p "$tmp/accel.1983")"
# (The 1983 mode's 0.05 km/h steps of the terminal speed leave it on a grid
# below 50 at 0.1-s increments: it has no such moment.)
printf '| %s | 13 | %s | - | %s | - |\n' "  the moment it passes 50 km/h (0.1-s increments, interpolated), s" \
    "$(sed -n 2p "$tmp/accel.default")" "$(pct "$(sed -n 2p "$tmp/accel.default")" 13)"
row "top speed, km/h" 90 "$(cat "$tmp/top.default")" "$(cat "$tmp/top.1983")"
row "urban endurance from one FUDS, min" 157 "$(endurance "$tmp/fuds.default")" "$(endurance "$tmp/fuds.1983")"
