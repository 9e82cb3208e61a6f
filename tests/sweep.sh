#!/bin/sh
# sweep.sh - `evsim sweep` and the options it is built on: any row is what
# `evsim run --motor-kw X --battery-kg Y --json` says to the last digit,
# shards together are the whole grid, threads change nothing, bad grids and
# --set keys are refused with the deck's own messages, --set is the deck
# edited, and the heat map is labelled.
. "$EVSIM_SRCDIR/tests/tap.sh"
decks="$EVSIM_SRCDIR/decks"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# A small grid over the FUDS: 7 x 5 designs, a few milliseconds each.
grid="--motor-kw 4:10:1 --battery-kg 250:450:50"

# The figures of a run --json without its context, and of a sweep's JSON
# row without its axes and status: the same text if they are the same.
run_figures() { sed 's/^{//; s/, "context": {[^}]*}}$/}/' "$1"; }
row_figures() { sed 's/^{"motor_kw": [^,]*, "battery_kg": [^,]*, "status": "ok", //'; }

"$EVSIM" sweep $grid --json --jobs 2 >"$tmp/rows.json" 2>"$tmp/err"
rc=$?
n=$(wc -l <"$tmp/rows.json")
[ "$rc" -eq 0 ] && [ "$n" -eq 35 ] && [ "$(grep -c '"status": "ok"' "$tmp/rows.json")" -eq 35 ]
ok $? "a 7 x 5 sweep gives 35 rows, every design run" "status $rc, $n rows" "$(cat "$tmp/err")"

# Four rows picked at random, each against its own evsim run.
seed=$(od -An -N2 -tu2 /dev/urandom | tr -d ' ')
picks=$(awk -v s="$seed" 'BEGIN { srand(s); for (i = 0; i < 4; i++) print 1 + int(rand() * 35) }')
for line in $picks; do
    sed -n "${line}p" "$tmp/rows.json" >"$tmp/row"
    x=$(sed 's/^{"motor_kw": \([^,]*\),.*/\1/' "$tmp/row")
    y=$(sed 's/^{"motor_kw": [^,]*, "battery_kg": \([^,]*\),.*/\1/' "$tmp/row")
    "$EVSIM" run --motor-kw "$x" --battery-kg "$y" --json --no-history >"$tmp/run" 2>&1
    [ "$(row_figures <"$tmp/row")" = "$(run_figures "$tmp/run")" ] \
        && grep -q "\"final_motor_kw\": $x, \"final_battery_kg\": $y," "$tmp/run"
    ok $? "row $line (motor $x kW, battery $y kg) is run --motor-kw $x --battery-kg $y --json" \
        "seed $seed" "row: $(cat "$tmp/row")" "run: $(cat "$tmp/run")"
done

# The CSV carries the JSON's figures: every row's distance and endurance.
"$EVSIM" sweep $grid --csv "$tmp/rows.csv" --jobs 2 >"$tmp/out" 2>&1
head -n 1 "$tmp/rows.csv" | tr -d '\r' >"$tmp/header"
missing=""
for key in $(sed 's/"j2951": {\([^}]*\)}/\1/; s/"\([a-z0-9_]*\)": /\n\1\n/g' "$tmp/run" \
    | grep '^[a-z][a-z0-9_]*$' | grep -v -e '^context$' -e '^deck$' -e '^schedule$' \
    -e '^controller$' -e '^evsim$'); do
    tr ',' '\n' <"$tmp/header" | sed 's/^j2951\.//' | grep -qx "$key" || missing="$missing $key"
done
dcol=$(tr ',' '\n' <"$tmp/header" | grep -nx distance_km | cut -d: -f1)
ecol=$(tr ',' '\n' <"$tmp/header" | grep -nx endurance_min | cut -d: -f1)
tail -n +2 "$tmp/rows.csv" | tr -d '\r' | cut -d, -f"$dcol,$ecol" >"$tmp/csv-figs"
sed 's/.*"distance_km": \([^,]*\),.*"endurance_min": \([^,]*\),.*/\1,\2/' "$tmp/rows.json" \
    >"$tmp/json-figs"
head -n 1 "$tmp/header" | grep -q '^motor_kw,battery_kg,status,why,time_s,' && [ -z "$missing" ] \
    && cmp -s "$tmp/csv-figs" "$tmp/json-figs" && [ "$(wc -l <"$tmp/csv-figs")" -eq 35 ]
ok $? "the CSV has the axes, a status and every run --json key, and the JSON rows' figures" \
    "missing:$missing" "$(cat "$tmp/header")" "$(diff "$tmp/csv-figs" "$tmp/json-figs" | head -5)"

# Rows in the grid's order, whatever the threads: motor, then battery.
tail -n +2 "$tmp/rows.csv" | sort -c -t, -k1,1g -k2,2g
ok $? "the rows come in the grid's order"

"$EVSIM" sweep $grid --jobs 1 >"$tmp/j1" 2>&1 && "$EVSIM" sweep $grid --jobs 2 >"$tmp/j2" 2>&1
cmp -s "$tmp/j1" "$tmp/j2" && cmp -s "$tmp/j1" "$tmp/rows.csv"
ok $? "--jobs 1 and --jobs 2 give byte-identical output" "$(diff "$tmp/j1" "$tmp/j2" | head -5)"

# Three shards are the whole grid, each row once.
for k in 1 2 3; do
    "$EVSIM" sweep $grid --shard "$k/3" --jobs 2 >"$tmp/shard$k" 2>&1
done
cat "$tmp/shard1" "$tmp/shard2" "$tmp/shard3" | grep -v '^motor_kw,' | sort >"$tmp/shards"
tail -n +2 "$tmp/rows.csv" | sort >"$tmp/whole"
cmp -s "$tmp/shards" "$tmp/whole" && [ "$(wc -l <"$tmp/shard1")" -eq 13 ] \
    && [ "$(wc -l <"$tmp/shard3")" -eq 12 ]
ok $? "three shards' rows together are the whole sweep's (12, 11 and 11 rows and headers)" \
    "$(diff "$tmp/shards" "$tmp/whole" | head -5)"

# One history row for the whole sweep.
before=$("$EVSIM" history --json | grep -o '"kind": "sweep"' | wc -l)
"$EVSIM" sweep $grid >/dev/null 2>&1
after=$("$EVSIM" history --json | grep -o '"kind": "sweep"' | wc -l)
[ "$after" -eq $((before + 1)) ] && "$EVSIM" history --wide | grep -q '35 designs: motor_kw 4:10:1'
ok $? "a sweep of 35 designs is one row of the history" "$before then $after"

bad "a reversed axis: A (10) is above B (4)" sweep --motor-kw 10:4:1
bad "an empty axis: STEP 0 is not above 0" sweep --battery-kg 250:450:0
bad "an empty axis: STEP -5 is not above 0" sweep --battery-kg 250:450:-5
bad "expected A:B:STEP" sweep --motor-kw ""
# 9991 ratings (1 to 1000 in tenths) by 1001 masses: 10000991, just over.
bad "a grid of 10000991 designs is more than 10000000 (10^7)" sweep --motor-kw 1:1000:0.1 \
    --battery-kg 1:1001:1
bad "shard 4 is not one of the 3; expected K from 1 to 3" sweep $grid --shard 4/3
bad "shard 0 is not one of the 3" sweep $grid --shard 0/3
bad "expected K/N" sweep $grid --shard 2
bad "a sweep needs an axis: --motor-kw A:B:STEP, --battery-kg A:B:STEP or --vary" sweep
bad "a sweep needs an axis" sweep --jobs 2 --no-history
bad "\[motor\] rated_powr_kw: unknown key; did you mean 'rated_power_kw'?" sweep \
    --vary motor.rated_powr_kw=4:6:1
bad "\[motor\] rated_power_kw: 0 is out of range: expected 0.1 to 2000 kW" sweep --motor-kw 0:4:1

# --set, refused with the message the deck itself would give.
edit() { sed "s/^$1 *=.*/$2/" "$decks/testbed.deck" >"$3"; }
message() { sed -n 's/.*\(\[motor\] .*\)/\1/p' "$1"; }
edit rated_power_kw "rated_power_kw = abc" "$tmp/bad-value.deck"
"$EVSIM" run "$tmp/bad-value.deck" >"$tmp/deck-says" 2>&1
for cmd in run sweep; do
    axis=""
    [ "$cmd" = sweep ] && axis="--battery-kg 300:400:100"
    "$EVSIM" $cmd $axis --set motor.rated_power_kw=abc >"$tmp/set-says" 2>&1
    rc=$?
    [ "$rc" -eq 2 ] && [ -n "$(message "$tmp/deck-says")" ] \
        && [ "$(message "$tmp/set-says")" = "$(message "$tmp/deck-says")" ] \
        && grep -q "^evsim: --set motor.rated_power_kw=abc: \[motor\]" "$tmp/set-says"
    ok $? "$cmd --set with a bad value: status 2 and the deck's message" "status $rc" \
        "$(cat "$tmp/set-says")" "the deck: $(cat "$tmp/deck-says")"
done
edit rated_power_kw "rated_powr_kw = 6" "$tmp/bad-key.deck"
"$EVSIM" run "$tmp/bad-key.deck" >"$tmp/deck-says" 2>&1
"$EVSIM" run --set motor.rated_powr_kw=6 >"$tmp/set-says" 2>&1
rc=$?
[ "$rc" -eq 2 ] && [ -n "$(message "$tmp/deck-says")" ] \
    && [ "$(message "$tmp/set-says")" = "$(message "$tmp/deck-says")" ]
ok $? "--set with a bad key: status 2 and the deck's message" "status $rc" \
    "$(cat "$tmp/set-says")" "the deck: $(cat "$tmp/deck-says")"
bad "--set motor: expected SECTION.KEY=VALUE" run --set motor
bad "--set transmission.upshift_rpm=100: \[transmission\] upshift_rpm: 100 rpm is not above" \
    run --set transmission.upshift_rpm=100

# --set is the deck edited: a run, a drive's deck and a sweep's --vary.
edit drag_coefficient "drag_coefficient = 0.3" "$tmp/edited.deck"
"$EVSIM" run "$tmp/edited.deck" --json --no-history >"$tmp/edited" 2>&1
"$EVSIM" run --set vehicle.drag_coefficient=0.3 --json --no-history >"$tmp/set" 2>&1
"$EVSIM" run --json --no-history >"$tmp/plain" 2>&1
[ "$(run_figures "$tmp/set")" = "$(run_figures "$tmp/edited")" ] \
    && [ "$(run_figures "$tmp/set")" != "$(run_figures "$tmp/plain")" ]
ok $? "run --set vehicle.drag_coefficient=0.3 gives the edited deck's figures, not the deck's" \
    "set: $(cat "$tmp/set")" "edited: $(cat "$tmp/edited")"
"$EVSIM" run "$tmp/edited.deck" --motor-kw 8 --battery-kg 300 --json --no-history \
    >"$tmp/edited-sized" 2>&1
"$EVSIM" sweep --motor-kw 8 --battery-kg 300 --vary vehicle.drag_coefficient=0.3:0.42:0.12 \
    --json >"$tmp/varied" 2>&1
sed -n 1p "$tmp/varied" | sed 's/, "vehicle.drag_coefficient": 0.3, /, /' | row_figures >"$tmp/v03"
[ "$(wc -l <"$tmp/varied")" -eq 2 ] && [ "$(cat "$tmp/v03")" = "$(run_figures "$tmp/edited-sized")" ]
ok $? "a sweep's --vary row is the edited deck's run with its sizes" "$(cat "$tmp/varied")" \
    "edited: $(cat "$tmp/edited-sized")"
"$EVSIM" drive --set vehicle.drag_coefficient=3 >"$tmp/drive" 2>&1 </dev/null
rc=$?
[ "$rc" -eq 2 ] && grep -q "^evsim: --set vehicle.drag_coefficient=3: \[vehicle\] drag_coefficient: 3 is out of range" "$tmp/drive"
ok $? "drive --set refuses a value out of the deck's range before the dashboard opens" \
    "status $rc" "$(cat "$tmp/drive")"

# Resized to its own sizes, the deck is the deck (Eq 38-39 with R = 1).
"$EVSIM" run --motor-kw 6 --battery-kg 350 --json --no-history >"$tmp/own" 2>&1
cmp -s "$tmp/own" "$tmp/plain"
ok $? "run --motor-kw 6 --battery-kg 350 is the reference deck's own run" "$(cat "$tmp/own")"

# The heat map: both axes and the scale, without colour off a terminal.
"$EVSIM" sweep $grid --plot endurance_min --jobs 2 >"$tmp/map" 2>&1
rc=$?
[ "$rc" -eq 0 ] && grep -q '^endurance_min over motor_kw x battery_kg' "$tmp/map" \
    && grep -q '^battery_kg$' "$tmp/map" && grep -q '^ *450 |' "$tmp/map" \
    && grep -q '^ *250 |' "$tmp/map" && grep -q '^ *4 *5 *6 *7 *8 *9 *10$' "$tmp/map" \
    && grep -q 'motor_kw (rated motor power, kW)' "$tmp/map" && grep -q '^scale (10 steps' "$tmp/map" \
    && [ "$(grep -c '^ *[0-9][0-9]* |' "$tmp/map")" -eq 5 ] && ! grep -q "$(printf '\033')" "$tmp/map"
ok $? "--plot draws a labelled heat map with its scale, in plain characters off a terminal" \
    "status $rc" "$(cat "$tmp/map")"
bad "--plot end: expected a figure of the summary" sweep $grid --plot end
grep '^ *+[-+]*$' "$tmp/map" >"$tmp/x-axis"
[ "$(wc -l <"$tmp/x-axis")" -eq 1 ] && grep -q '^ *+-' "$tmp/x-axis" && ! grep -q '++' "$tmp/x-axis"
ok $? "the map's x axis starts at its corner, no '++'" "$(cat "$tmp/x-axis")"

# On a terminal, the map is in viridis: its scale's colours (xterm-256
# entries, read back from the escapes) rise in lightness step by step, as a
# rainbow's do not, and the text on each is black or white, whichever reads.
if command -v script >/dev/null 2>&1; then
    script -qec "\"$EVSIM\" sweep $grid --plot endurance_min --no-history" "$tmp/colour-map" \
        >/dev/null 2>&1 </dev/null
    sed -n '/^scale/,$p' "$tmp/colour-map" | grep -o '\[[0-9]*;48;5;[0-9]*m' >"$tmp/legend"
    python3 - "$tmp/legend" <<'PY'
import re, sys
cube = [0, 95, 135, 175, 215, 255]
def rgb(n):
    if n >= 232:
        v = 8 + 10 * (n - 232)
        return (v, v, v)
    n -= 16
    return (cube[n // 36], cube[n // 6 % 6], cube[n % 6])
def lum(c):
    lin = [x / 255 / 12.92 if x / 255 <= 0.03928 else ((x / 255 + 0.055) / 1.055) ** 2.4 for x in c]
    return 0.2126 * lin[0] + 0.7152 * lin[1] + 0.0722 * lin[2]
cells = [tuple(map(int, m)) for m in re.findall(r"\[(\d+);48;5;(\d+)m", open(sys.argv[1]).read())]
assert len(cells) == 10, cells
ls = [lum(rgb(bg)) for _, bg in cells]
assert all(a <= b for a, b in zip(ls, ls[1:])) and ls[0] < ls[-1] and len(set(ls)) >= 8, ls
for fg, bg in cells:
    l = lum(rgb(bg))
    text = 1.0 if fg == 97 else 0.0
    ratio = (max(l, text) + 0.05) / (min(l, text) + 0.05)
    assert ratio >= 4.5, (fg, bg, ratio)
PY
    ok $? "on a terminal the scale is viridis: lighter step by step, its text readable on it" \
        "$(cat "$tmp/legend" | tr '\n' ' ')"
else
    ok 0 "# SKIP no script(1) for a terminal"
fi

# --json with --csv FILE: the rows cannot go to both, and the file must not
# be silently left unwritten.
bad "--json and --csv FILE" sweep $grid --json --csv "$tmp/both.csv"
[ ! -e "$tmp/both.csv" ]
ok $? "sweep --json --csv FILE writes no file it was refused" "$(ls -l "$tmp/both.csv" 2>&1)"

# A --vary key that something else decides for every design would be a
# column of values no design ran with: the size axes resize each design,
# and the options setup_shape applies replace the deck's keys.
bad "--vary motor.rated_power_kw=4:6:1: every design is resized to the --motor-kw axis" sweep \
    --vary motor.rated_power_kw=4:6:1
bad "give the masses as --battery-kg A:B:STEP" sweep $grid --vary battery.mass_kg=300:400:50
bad "--vary schedule.repeat=1:3:1: --repeat sets schedule.repeat for every design" sweep \
    --vary schedule.repeat=1:3:1 --repeat 2
bad "--step sets schedule.time_step_s for every design" sweep \
    --vary schedule.time_step_s=0.5:1:0.5 --step 0.25
bad "--gust sets environment.gust_period_s" sweep --vary environment.gust_period_s=10:20:10 \
    --gust 5:30
bad "a driver (--controller) runs at 1/8 s at most, so 0.2 s would run at 0.125 s" sweep \
    --vary schedule.time_step_s=0.1:0.2:0.1 --controller micro:1
# Within a driver's 1/8 s the increment is the key's: each row is run --set.
"$EVSIM" sweep --vary schedule.time_step_s=0.0625:0.125:0.0625 --controller micro:1 --json \
    >"$tmp/steps" 2>&1
"$EVSIM" run --set schedule.time_step_s=0.0625 --controller micro:1 --json --no-history \
    >"$tmp/step-run" 2>&1
sed -n 1p "$tmp/steps" | sed 's/, "schedule.time_step_s": 0.0625, /, /' | row_figures >"$tmp/s1"
[ "$(wc -l <"$tmp/steps")" -eq 2 ] && [ "$(cat "$tmp/s1")" = "$(run_figures "$tmp/step-run")" ] \
    && [ "$(cat "$tmp/s1")" != "$(sed -n 2p "$tmp/steps" | sed 's/, "[^"]*": 0.125, /, /' \
        | row_figures)" ]
ok $? "--vary time_step_s within a driver's 1/8 s: rows differ, each is run --set with it" \
    "$(cat "$tmp/steps")" "run: $(cat "$tmp/step-run")"

# The progress line is for a terminal the rows do not go to: with both on
# the one terminal it would run into them.  A sweep of a few seconds, its
# rows and its standard error on a terminal (script's).
if command -v script >/dev/null 2>&1; then
    script -qec "\"$EVSIM\" sweep --motor-kw 4:30:0.5 --battery-kg 200:700:5 --no-history" \
        "$tmp/typescript" >/dev/null 2>&1 </dev/null
    rows=$(grep -c '^[0-9.]*,[0-9.]*,ok,' "$tmp/typescript")
    [ "$rows" -eq 5353 ] && ! grep -q 'designs, ' "$tmp/typescript"
    ok $? "no progress line on the terminal the rows go to" "$rows rows" \
        "$(tr '\r' '\n' <"$tmp/typescript" | grep 'designs, ' | head -3)"
else
    ok 0 "# SKIP no script(1) for a terminal"
fi

# A design that did not run has a row as wide as the header: its figures'
# fields are there, empty (fields counted outside quotes, RFC 4180).
"$EVSIM" sweep --vary transmission.upshift_rpm=100:6100:1500 >"$tmp/failed.csv" 2>"$tmp/err"
tr -d '\r' <"$tmp/failed.csv" | sed 's/"[^"]*"//g' | awk -F, '{ print NF }' | sort -u >"$tmp/widths"
[ "$(grep -c ',failed,' "$tmp/failed.csv")" -eq 1 ] && [ "$(wc -l <"$tmp/widths")" -eq 1 ] \
    && [ "$(cat "$tmp/widths")" -gt 10 ]
ok $? "a failed design's CSV row has as many fields as the header" "widths: $(cat "$tmp/widths")" \
    "$(cut -c1-200 "$tmp/failed.csv")"

# Long values along the motor axis: the last still labelled, every line
# within the map's 80 columns (off a terminal).
"$EVSIM" sweep --motor-kw 1.234567:1.9:0.01 --plot endurance_min --jobs 2 >"$tmp/wide" 2>&1
widest=$(awk '{ if (length($0) > w) w = length($0) } END { print w + 0 }' "$tmp/wide")
[ "$widest" -le 80 ] && grep -q ' 1\.23457 .* 1\.89457$' "$tmp/wide"
ok $? "a heat map with long x labels keeps every line within 80 columns, the last labelled" \
    "widest $widest" "$(cat "$tmp/wide")"

# A shard's map would be one cell in N, a checkerboard: refused.
bad "--plot draws the whole grid and --shard runs a part of it" sweep $grid --plot endurance_min \
    --shard 1/2

# A whole table by --set: the motor's efficiency map, 300 numbers on one
# line (each written long, a row alone wider than a deck's line), runs as
# the same map edited into the deck.
awk '/^efficiency_pct =/ { inmap = 1; print; next }
     inmap && /^    [0-9]/ { line = "   "
                            for (i = 1; i <= NF; i++) line = line sprintf(" %.2f", $i - 3)
                            print line; next }
     { inmap = 0; print }' "$decks/testbed.deck" >"$tmp/map.deck"
map=$(sed -n '/^efficiency_pct =/,/^$/p' "$tmp/map.deck" | sed 1d | tr -s ' \n' '  ' \
    | sed 's/\([0-9]\) /\1000000 /g; s/^ //; s/ $//')
"$EVSIM" run "$tmp/map.deck" --json --no-history >"$tmp/map-deck" 2>&1
"$EVSIM" run "$decks/testbed.deck" --set "motor.efficiency_pct=$map" --json --no-history \
    >"$tmp/map-set" 2>&1
"$EVSIM" run "$decks/testbed.deck" --json --no-history >"$tmp/map-plain" 2>&1
[ "$(echo "$map" | wc -w)" -eq 300 ] && [ "${#map}" -gt 2000 ] \
    && [ "$(run_figures "$tmp/map-set")" = "$(run_figures "$tmp/map-deck")" ] \
    && [ "$(run_figures "$tmp/map-set")" != "$(run_figures "$tmp/map-plain")" ]
ok $? "--set motor.efficiency_pct=<300 numbers> runs as the map edited into the deck" \
    "$(echo "$map" | wc -w) numbers, ${#map} characters" "set: $(cut -c1-300 "$tmp/map-set")" \
    "deck: $(cut -c1-300 "$tmp/map-deck")"

# An axis written with exponents is rounded to the decimals it means:
# 1e-1 has one, 2.5e-2 three.
"$EVSIM" sweep --motor-kw 1e-1:0.7:1e-1 --battery-kg 350 --vary \
    vehicle.drag_coefficient=0.4:0.45:2.5e-2 >"$tmp/exp.csv" 2>"$tmp/err"
motors=$(tail -n +2 "$tmp/exp.csv" | cut -d, -f1 | uniq | tr '\n' ' ')
drags=$(tail -n +2 "$tmp/exp.csv" | cut -d, -f3 | sort -u | tr '\n' ' ')
[ "$motors" = "0.1 0.2 0.3 0.4 0.5 0.6 0.7 " ] && [ "$drags" = "0.4 0.425 0.45 " ]
ok $? "axes written with exponents (1e-1, 2.5e-2) give their values in their decimals" \
    "motor_kw: $motors" "drag: $drags" "$(cat "$tmp/err")"

# Only --no-history keeps a sweep out of the history; every other option of
# sweep's own leaves it in.
before=$("$EVSIM" history --json | grep -o '"kind": "sweep"' | wc -l)
"$EVSIM" sweep $grid --vary vehicle.drag_coefficient=0.3 --jobs 1 --shard 1/1 --json \
    >/dev/null 2>&1
"$EVSIM" sweep $grid --csv "$tmp/kept.csv" --plot endurance_min >/dev/null 2>&1
middle=$("$EVSIM" history --json | grep -o '"kind": "sweep"' | wc -l)
"$EVSIM" sweep $grid --no-history >/dev/null 2>&1
after=$("$EVSIM" history --json | grep -o '"kind": "sweep"' | wc -l)
[ "$middle" -eq $((before + 2)) ] && [ "$after" -eq "$middle" ]
ok $? "sweep's own options keep the sweep in the history, --no-history alone keeps it out" \
    "$before, then $middle, then $after"

done_testing
