#!/bin/sh
# run_cli.sh - `evsim run` and `evsim design` as a user meets them: the
# report, the JSON summary's keys, the CSV trace (RFC 4180, CRLF, a header
# with units), card decks by flag and by content, atomic --csv files,
# bit-identical reruns, and bad command lines with exit status 2.
. "$EVSIM_SRCDIR/tests/tap.sh"
decks="$EVSIM_SRCDIR/decks"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

"$EVSIM" run --summary >"$tmp/report" 2>&1
rc=$?
grep -q "E L E C T R I C   V E H I C L E" "$tmp/report" && grep -q "DRAG COEFFICIENT = 0.42" "$tmp/report" \
    && grep -q "5 STEP CONTROLLER VARIABLES ARE:" "$tmp/report" \
    && grep -q "TOTAL CYCLE DISTANCE (KM) = " "$tmp/report" && grep -q "schedule completed" "$tmp/report"
ok $((rc + $?)) "run prints Fig 12's constants and the recap" "$(tail -20 "$tmp/report")"

"$EVSIM" run >"$tmp/full" 2>&1
rows=$(grep -c '^ *[0-9][0-9]*\.[0-9][0-9] ' "$tmp/full")
[ "$rows" -eq 1369 ]
ok $? "run prints a row for each of the FUDS's 1369 increments (got $rows)"

"$EVSIM" run --json >"$tmp/json" 2>&1
rc=$?
missing=""
for key in time_s distance_km motor_kwh engine_kwh regen_kwh battery_kwh discharge_pct \
    electric_cost_per_km fuel_cost_per_km rms_deviation_kmh max_deviation_kmh range_km \
    final_motor_kw final_battery_kg; do
    grep -q "\"$key\": " "$tmp/json" || missing="$missing $key"
done
[ "$rc" -eq 0 ] && [ -z "$missing" ] && [ "$(wc -l <"$tmp/json")" -eq 1 ] \
    && grep -q '^{.*}$' "$tmp/json"
ok $? "run --json prints one object with every summary key" "missing:$missing" "$(cat "$tmp/json")"

# A car too weak for its schedule: no violations (the band's rule allows
# running slow at full power), but every summary says how long and how far
# behind the band it was, beside the violations.
"$EVSIM" run --schedule us06 --summary --no-history >"$tmp/us06" 2>&1
"$EVSIM" run --schedule us06 --json --no-history >"$tmp/us06.json" 2>&1
slow=$(sed -n 's/^BEHIND THE BAND AT FULL POWER, ALLOWED = \([0-9.]*\) S, AT WORST \([0-9.]*\) KM\/HR UNDER IT$/\1 \2/p' "$tmp/us06")
js=$(sed -n 's/.*"excused_s": \([0-9.e]*\), "excused_kmh": \([0-9.e]*\),.*/\1 \2/p' "$tmp/us06.json")
grep -q '^TOLERANCE BAND VIOLATIONS = [0-9]* ([0-9.]* S)$' "$tmp/us06" \
    && echo "$slow" | awk '{ exit !($1 > 100 && $2 > 10) }' \
    && echo "$js" | awk -v s="$slow" '{ split(s, t, " "); exit !($1 > 100 && $2 > 10 && $1 - t[1] < 0.05 && $1 - t[1] > -0.05 && $2 - t[2] < 0.05 && $2 - t[2] > -0.05) }'
ok $? "us06 beyond the car: the report and the JSON say how long and how far behind the band at full power" \
    "report: $slow; json: $js" "$(tail -6 "$tmp/us06")"
XDG_DATA_HOME="$tmp/us06-data" "$EVSIM" run --schedule us06 --summary >/dev/null 2>&1
XDG_DATA_HOME="$tmp/us06-data" "$EVSIM" history >"$tmp/h.txt" 2>&1
XDG_DATA_HOME="$tmp/us06-data" "$EVSIM" history --json >"$tmp/h.json" 2>&1
hslow=$(awk 'NR == 2 { print $NF }' "$tmp/h.txt")
head -1 "$tmp/h.txt" | grep -q ' band slow$' && [ "$hslow" = "$(echo "$slow" | awk '{ printf "%.0f", $1 }')" ] \
    && grep -q "\"excused_s\": [0-9.]*, \"excused_kmh\": $(echo "$js" | cut -d' ' -f2)," "$tmp/h.json"
ok $? "the history keeps them beside the violations (the table's slow column, the JSON)" \
    "$(cat "$tmp/h.txt")" "$(cat "$tmp/h.json")"
# The history's table: the kind of each row, names cut only with a mark
# ("cruise:1~", never "cruise:1", which reads as a schedule of its own), the
# driver's paths left out, a sweep's row by its designs and no run's figures.
mkdir -p "$tmp/some/dir"
cp "$decks/testbed.deck" "$tmp/a-deck-with-a-long-name.deck"
printf 'function control(s) return 0.3, 0 end\n' >"$tmp/some/dir/steady.lua"
H="$tmp/table-data"
XDG_DATA_HOME=$H "$EVSIM" run "$tmp/a-deck-with-a-long-name.deck" --schedule cruise:100 \
    --controller "lua:$tmp/some/dir/steady.lua" --summary >/dev/null 2>&1
XDG_DATA_HOME=$H "$EVSIM" sweep --motor-kw 4:6:2 --battery-kg 300:300:100 >/dev/null 2>&1
XDG_DATA_HOME=$H "$EVSIM" history >"$tmp/table.txt" 2>&1
head -1 "$tmp/table.txt" | grep -q '^  id when        kind  deck        schedule  driver ' \
    && grep -Eq '^ +1 [0-9-]+ [0-9:]+ run   a-deck-wit~ cruise:1~ lua steady.~ ' "$tmp/table.txt" \
    && grep -Eq '^ +2 [0-9-]+ [0-9:]+ sweep testbed     udds      2 designs +- +- +- +-$' "$tmp/table.txt" \
    && [ "$(awk 'length($0) > 80' "$tmp/table.txt" | wc -l)" -eq 0 ]
ok $? "history: the kind of row, names cut with a mark, a sweep by its designs, in 80 columns" \
    "$(cat "$tmp/table.txt")"

"$EVSIM" run --csv - >"$tmp/csv" 2>&1
rc=$?
head -n 1 "$tmp/csv" | grep -q '^time_s,schedule_kmh,speed_kmh,deviation_kmh,.*discharge_pct,' \
    && [ "$(grep -c "$(printf '\r')\$" "$tmp/csv")" -eq 1370 ] && [ "$(wc -l <"$tmp/csv")" -eq 1370 ] \
    && ! grep -q '"' "$tmp/csv"
ok $((rc + $?)) "run --csv - writes a header with units and 1369 CRLF rows" "$(head -3 "$tmp/csv")"

cols=$(head -n 1 "$tmp/csv" | tr ',' '\n' | wc -l)
bad=$(awk -F, -v n="$cols" 'NF != n' "$tmp/csv" | wc -l)
[ "$bad" -eq 0 ]
ok $? "every CSV row has the header's $cols fields"

# The pedals and the fuel: the accelerator and the brake in % of their
# travel, the engine's fuel in L/h, which over the run adds up to the
# summary's litres.  Following the schedule applies no brake; the operator
# brakes.
head -n 1 "$tmp/csv" | grep -q ',engine_engaged,accel_pct,brake_pct,fuel_l_h.$' \
    && awk -F, 'NR > 1 && ($25 < 0 || $25 > 100 || $26 != 0) { bad++ } NR > 1 && $25 > 0 { up++ }
        END { exit !(bad == 0 && up > 100) }' "$tmp/csv"
ok $? "the CSV's accelerator and brake: the schedule followed asks the stage, brakes none" \
    "$(head -n 1 "$tmp/csv")"
"$EVSIM" run "$decks/testbed-chopper.deck" --controller operator --csv - --no-history >"$tmp/op.csv" 2>&1
"$EVSIM" run "$decks/testbed-chopper.deck" --controller operator --json --no-history >"$tmp/op.json" 2>&1
litres=$(sed -n 's/.*"fuel_l": \([0-9.e-]*\).*/\1/p' "$tmp/op.json")
awk -F, -v want="$litres" 'NR > 1 { f += $27 * ($1 - t) / 3600; t = $1; if ($26 > 0) braked++ }
    END { d = f - want; exit !(want > 0.01 && d < 1e-4 && d > -1e-4 && braked > 100) }' "$tmp/op.csv"
ok $? "the operator brakes, and the fuel rate adds up to the summary's $litres L" \
    "$(sed -n '2,3p' "$tmp/op.csv")"

"$EVSIM" run --json >"$tmp/json2" 2>&1 && "$EVSIM" run --csv - >"$tmp/csv2" 2>&1
cmp -s "$tmp/json" "$tmp/json2" && cmp -s "$tmp/csv" "$tmp/csv2"
ok $? "the same deck run twice gives bit-identical output"

# The figures alike; the context says which deck and schedule they are of.
figures() { sed 's/, "context": {[^}]*}//' "$1"; }
"$EVSIM" run "$decks/testbed.card" --json >"$tmp/card" 2>&1 \
    && "$EVSIM" run --card "$decks/testbed.card" --json >"$tmp/card2" 2>&1
[ "$(figures "$tmp/card")" = "$(figures "$tmp/json")" ] && [ "$(figures "$tmp/card2")" = "$(figures "$tmp/json")" ] \
    && grep -q '"context": {"deck": "[^"]*testbed.card", "schedule": "card deck", "controller": "schedule", "compat": "default", "evsim": "' "$tmp/card" \
    && grep -q '"context": {"deck": "testbed.deck (built in)", "schedule": "udds"' "$tmp/json" \
    && grep -q '"endurance_min": 167.4' "$tmp/json"
ok $? "the card deck, by content and by --card, gives the INI deck's results" "$(cat "$tmp/card")"

"$EVSIM" run "$decks/testbed.card" --compat 1983 --json >"$tmp/c83" 2>&1 \
    && "$EVSIM" run --compat 1983 --json >"$tmp/i83" 2>&1
[ "$(figures "$tmp/c83")" = "$(figures "$tmp/i83")" ] && grep -q '"compat": "1983"' "$tmp/c83" && grep -q '"cost_basis": "motor"' "$tmp/c83"
ok $? "in 1983 mode too, and the cost is charged to the motor's output" "$(cat "$tmp/c83")"

echo "old contents" >"$tmp/trace.csv"
"$EVSIM" run --csv "$tmp/trace.csv" --summary >/dev/null 2>&1
rc=$?
head -n 1 "$tmp/trace.csv" | grep -q '^time_s,' && [ "$(wc -l <"$tmp/trace.csv")" -eq 1370 ] \
    && [ -z "$(ls "$tmp" | grep 'trace.csv.tmp')" ]
ok $((rc + $?)) "--csv FILE replaces the file whole and leaves no temporary"

# The standard output by another name (here a link of the test's own to
# /proc/self/fd/1, as /dev/stdout is) is --csv -: the trace alone, whole, in
# the file the output went to, and the link still a link.
ln -s /proc/self/fd/1 "$tmp/stdout"
"$EVSIM" run --csv "$tmp/stdout" --no-history >"$tmp/via.csv" 2>"$tmp/via.err"
rc=$?
"$EVSIM" run --csv - --no-history >"$tmp/dash.csv" 2>/dev/null
[ "$rc" -eq 0 ] && cmp -s "$tmp/via.csv" "$tmp/dash.csv" && [ -L "$tmp/stdout" ]
ok $? "--csv naming the standard output is --csv -, and the link stays" "rc $rc" "$(head -c 300 "$tmp/via.csv")" "$(cat "$tmp/via.err")"
mkfifo "$tmp/nobody"
"$EVSIM" run --csv "$tmp/nobody" --no-history >/dev/null 2>"$tmp/fifo.err" &
pid=$!
( trap - EXIT; sleep 20; kill "$pid" 2>/dev/null ) &
watchdog=$!
wait "$pid"
rc=$?
kill "$watchdog" 2>/dev/null
[ "$rc" -ne 0 ] && [ "$rc" -lt 128 ] && grep -q "no process is reading it" "$tmp/fifo.err"
ok $? "--csv to a pipe nobody reads is refused, not waited on" "rc $rc" "$(cat "$tmp/fifo.err")"

echo "old contents" >"$tmp/keep.csv"
"$EVSIM" run "$EVSIM_SRCDIR/tests/bad-decks/unknown-key.deck" --csv "$tmp/keep.csv" >/dev/null 2>&1
rc=$?
[ "$rc" -eq 2 ] && [ "$(cat "$tmp/keep.csv")" = "old contents" ]
ok $? "a failed run leaves the old --csv file as it was"

# A failed run prints no report: not a half of one before its CSV failed,
# nor the head of one before its controller did.
"$EVSIM" run --csv /dev/full --no-history >"$tmp/full.out" 2>"$tmp/full.err"
rc=$?
[ "$rc" -eq 1 ] && [ ! -s "$tmp/full.out" ] && grep -q 'cannot write' "$tmp/full.err"
ok $? "run --csv /dev/full exits 1 and prints no report" "rc $rc" "$(head -c 300 "$tmp/full.out")" \
    "$(cat "$tmp/full.err")"
printf 'function control(s)\n  if s.t > 10 then error("gave up") end\n  return 0.3, 0\nend\n' >"$tmp/quits.lua"
"$EVSIM" run --controller "lua:$tmp/quits.lua" --no-history >"$tmp/quits.out" 2>"$tmp/quits.err"
rc=$?
[ "$rc" -eq 2 ] && [ ! -s "$tmp/quits.out" ] && grep -q 'gave up' "$tmp/quits.err"
ok $? "a controller that fails at 10 s leaves no report behind" "rc $rc" \
    "$(head -c 300 "$tmp/quits.out")" "$(cat "$tmp/quits.err")"

"$EVSIM" run --schedule cruise:88 --repeat until-empty --json >"$tmp/range" 2>&1
grep -q '"range_km": [0-9]' "$tmp/range" && grep -q '"end": "battery"' "$tmp/range"
ok $? "the range test runs to 100 % discharge and reports range_km" "$(cat "$tmp/range")"

for s in udds fuds hwfet us06 j227a-b j227a-c j227a-d cruise:50; do
    "$EVSIM" run --schedule "$s" --json >"$tmp/s" 2>&1
    grep -q '"end": "schedule"' "$tmp/s"
    ok $? "--schedule $s runs" "$(cat "$tmp/s")"
done

printf 'time_s,speed_kmh\n0,0\n30,40\n60,40\n90,0\n' >"$tmp/mine.csv"
"$EVSIM" run --schedule "$tmp/mine.csv" --json >"$tmp/s" 2>&1
grep -q '"time_s": 90,' "$tmp/s"
ok $? "--schedule FILE runs a user's schedule" "$(cat "$tmp/s")"

"$EVSIM" run --step 0.125 --json >"$tmp/s" 2>&1
grep -q '"increments": 10952' "$tmp/s"
ok $? "--step 0.125 runs 8 increments a second" "$(cat "$tmp/s")"

"$EVSIM" run --repeat 2 --json >"$tmp/s" 2>&1
grep -q '"time_s": 2738,' "$tmp/s" && grep -q '"passes": 2' "$tmp/s"
ok $? "--repeat 2 runs the schedule twice" "$(cat "$tmp/s")"

"$EVSIM" design "$decks/testbed-design.deck" --json >"$tmp/d" 2>&1
rc=$?
motor=$(sed -n 's/.*"final_motor_kw": \([0-9.]*\),.*/\1/p' "$tmp/d")
battery=$(sed -n 's/.*"final_battery_kg": \([0-9.]*\),.*/\1/p' "$tmp/d")
[ "$rc" -eq 0 ] && [ "${motor%.*}" -gt 6 ] && [ "${battery%.*}" -gt 350 ]
ok $? "design grows the motor and battery (${motor} kW, ${battery} kg)" "$(cat "$tmp/d")"

"$EVSIM" design "$decks/testbed-design.deck" --summary >"$tmp/d" 2>&1
grep -q "CYCLE TERMINATED AT .* DUE TO INSUFFICIENT" "$tmp/d" && grep -q "FINAL VEHICLE PARAMETERS ARE:" "$tmp/d"
ok $? "design prints each iteration's reason and the final vehicle"

"$EVSIM" design >"$tmp/d" 2>&1
rc=$?
[ "$rc" -eq 2 ] && grep -q "the design option needs its limits" "$tmp/d"
ok $? "design without limits says which are missing" "$(cat "$tmp/d")"

bad "unknown option '--bogus'" run --bogus
bad "expected a whole number of passes" run --repeat 0
bad "expected an increment from 0.001 to 10 seconds" run --step 99
bad "expected 1983 or default" run --compat 1984
bad "cannot read schedule: No such file or directory" run --schedule "$tmp/nosuch.csv"
bad "tap.sh:4: expected two numbers, time (s) and speed" run --schedule "$EVSIM_SRCDIR/tests/tap.sh"
bad "one deck at a time" run a.deck b.deck
bad "both want the standard output" run --json --csv -
bad "^evsim: $tmp/nosuch.deck: cannot read deck: No such file or directory$" run "$tmp/nosuch.deck"
bad "unknown command 'fly'; try 'evsim --help'" fly
bad "^evsim: unknown command 'histroy'; did you mean 'history'?$" histroy
bad "^evsim: help: no command 'comapre'; did you mean 'compare'?$" help comapre
# A file that is there but cannot be written says why, not "No such file".
bad "^evsim: /proc/version: cannot write: a file is saved by writing a new one beside it, and /proc takes none" \
    run --csv /proc/version --summary
bad "^evsim: $tmp/no/such/x.csv: cannot write: no directory $tmp/no/such (" run --csv "$tmp/no/such/x.csv" --summary
# A deck given to replay: the message names the formats evsim writes.
bad "testbed.deck:[0-9]*: not an evsim recording: one begins 'evsim-recording N', N from 1 to 3, the formats evsim writes" \
    replay "$decks/testbed.deck" --batch
bad "ambiguous option '--s': it could be --schedule, --step, --states, --set, --summary" run --s 1
bad "run: --csv needs FILE|-" run --csv
bad "--rate takes 1/4" drive --rate 3
bad "'extra': lqr takes no deck" lqr extra
bad "one recording at a time" replay a.evrec b.evrec

# Each command's options are a table: --help lists them and exits 0; an
# option may be shortened or take its value after '='.
for c in check run design lqr compare drive replay history; do
    "$EVSIM" $c --help >"$tmp/h" 2>&1
    rc=$?
    [ "$rc" -eq 0 ] && head -1 "$tmp/h" | grep -q "^usage: evsim $c " && grep -q -- '--help  *this help' "$tmp/h"
    ok $? "evsim $c --help prints its usage and options" "rc=$rc" "$(cat "$tmp/h")"
done
"$EVSIM" run --help | grep -q -- '--controller DRIVER  *who drives: operator, micro:1, micro:2, micro:3, lqr:1 to lqr:8, lua:FILE or exec:COMMAND'
ok $? "run --help names every driver of the core's table"
a=$("$EVSIM" run --controller micro:2 --sched j227a-b --json --no-history 2>&1)
b=$("$EVSIM" run --controller=micro:2 --schedule=j227a-b --json --no-history 2>&1)
[ -n "$a" ] && [ "$a" = "$b" ] && echo "$a" | grep -q '"increments": '
ok $? "options shortened, or with '=', run the same" "$a" "$b"

printf '0.42 1.80 270 325\n27 0.05 0.35\n0.343 0.0105 4.13 4 112\n3.8 2.06 1.26\n' >"$tmp/short.card"
bad "short.card:4: READ 4 (GR(1..IS) or PRATT ITSTP): the deck ends after 3 of its 4 values" \
    run --card "$tmp/short.card"
# The label of a car of today (docs/design.md §17.8): its seven keys, the
# label's arithmetic between them, --set as run takes it, a bad key refused.
m3="$decks/tesla-model3-rwd-2022.deck"
"$EVSIM" label "$m3" --json >"$tmp/label" 2>&1
rc=$?
missing=""
for key in udds_unadjusted_mpge hwfet_unadjusted_mpge city_kwh_per_100mi highway_kwh_per_100mi \
    combined_mpge range_mi accel_0_60_mph_s; do
    grep -q "\"$key\": [0-9]" "$tmp/label" || missing="$missing $key"
done
[ "$rc" -eq 0 ] && [ -z "$missing" ] && python3 - "$tmp/label" <<'PY'
import json, sys
l = json.load(open(sys.argv[1]))
city = 33.705 * 100 / l["udds_unadjusted_mpge"] / 0.7
hwy = 33.705 * 100 / l["hwfet_unadjusted_mpge"] / 0.7
assert abs(city - l["city_kwh_per_100mi"]) < 1e-6 * city, city
assert abs(hwy - l["highway_kwh_per_100mi"]) < 1e-6 * hwy, hwy
assert abs(33.705 * 100 / (0.55 * city + 0.45 * hwy) - l["combined_mpge"]) < 1e-6 * l["combined_mpge"]
assert 100 < l["udds_unadjusted_mpge"] < 300 and 100 < l["range_mi"] < 400
assert abs(l["accel_0_60_mph_s"] - 5.8) < 0.58, l["accel_0_60_mph_s"]
PY
ok $((rc + $?)) "label --json: its seven keys and the label's arithmetic; 0-60 within 10 % of 5.8 s" \
    "missing:$missing" "$(cat "$tmp/label")"

"$EVSIM" label "$m3" --set motor.peak_power_kw=100 --set vehicle.test_mass_kg=2200 --json \
    >"$tmp/label2" 2>&1
rc=$?
[ "$rc" -eq 0 ] && python3 - "$tmp/label" "$tmp/label2" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert b["accel_0_60_mph_s"] > a["accel_0_60_mph_s"] * 1.3
assert b["udds_unadjusted_mpge"] < a["udds_unadjusted_mpge"]
PY
ok $((rc + $?)) "label takes --set: a heavier, weaker car is slower and uses more" "$(cat "$tmp/label2")"

"$EVSIM" label "$m3" --set motor.peak_power_kw=0 >"$tmp/out" 2>"$tmp/err"
rc=$?
[ "$rc" -eq 2 ] && grep -q "peak_power_kw" "$tmp/err"
ok $? "label refuses a bad --set with exit status 2" "$(cat "$tmp/err")"

"$EVSIM" label "$m3" >"$tmp/lines" 2>&1
rc=$?
[ "$rc" -eq 0 ] && grep -q "UDDS unadjusted .* MPGe" "$tmp/lines" && grep -q "0-60 mph .* s" "$tmp/lines" \
    && grep -q "range .* mi" "$tmp/lines"
ok $((rc + $?)) "label prints one line a figure" "$(cat "$tmp/lines")"

# The check against the EPA's list (tools/epa-check.py): every car of its
# extract labelled, the four figures printed.
python3 "$EVSIM_SRCDIR/tools/epa-check.py" "$EVSIM" --json >"$tmp/epa" 2>&1
rc=$?
[ "$rc" -eq 0 ] && python3 - "$tmp/epa" <<'PY'
import json, sys
f = json.load(open(sys.argv[1]))
assert f["cars"] >= 90, f
for k in ("udds_median_error_pct", "udds_within_10_pct", "hwfet_median_error_pct",
          "hwfet_within_10_pct"):
    assert 0 <= f[k] <= 100, (k, f)
PY
ok $((rc + $?)) "tools/epa-check.py labels the EPA's electric cars and gives the four figures" \
    "$(cat "$tmp/epa")"

done_testing
