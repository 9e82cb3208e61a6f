#!/bin/sh
# sweep_judge.sh - which designs of a sweep do the job, and which is best:
# --require on a small grid that some, all and none of the designs meet,
# each row's meets and fails checked against its own figures; --pareto's
# set against a brute force over the CSV; the best line's design the best
# of those that meet; the map's marks; and mistakes refused with the list.
. "$EVSIM_SRCDIR/tests/tap.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
grid="--motor-kw 4:12:2 --battery-kg 250:550:100 --no-history"

# Some meet: each row's verdict from its own figures.
"$EVSIM" sweep $grid --require 'rms_deviation_kmh<=3' --require 'max_behind_kmh<20' \
    --pareto range_km,-battery_kwh --repeat until-empty --csv some.csv >some.out 2>some.err
rc=$?
python3 - some.csv some.out <<'PY' >check.out 2>&1
import csv, re, sys
rows = list(csv.DictReader(open(sys.argv[1], newline="")))
out = open(sys.argv[2]).read()
assert len(rows) == 20, len(rows)
met = []
for r in rows:
    want = []
    if not float(r["rms_deviation_kmh"]) <= 3: want.append("rms_deviation_kmh<=3")
    if not float(r["max_behind_kmh"]) < 20: want.append("max_behind_kmh<20")
    assert r["meets"] == ("no" if want else "yes"), r
    assert r["fails"] == "; ".join(want), (r["fails"], want)
    if not want: met.append(r)
assert 0 < len(met) < len(rows), len(met)
# The Pareto set by brute force: no other meeting design at least as good on both, better on one.
def key(r): return (float(r["range_km"]), -float(r["battery_kwh"]))
front = set()
for r in met:
    a = key(r)
    if not any(key(q)[0] >= a[0] and key(q)[1] >= a[1] and key(q) != a for q in met):
        front.add((float(r["motor_kw"]), float(r["battery_kg"])))
printed = set((float(m), float(b)) for m, b in re.findall(r"^  ([\d.]+) kW, ([\d.]+) kg:", out, re.M))
assert printed == front, (printed, front)
best = max(met, key=lambda r: float(r["range_km"]))
m = re.search(r"^best: ([\d.]+) kW, ([\d.]+) kg: ([\d.]+) km, meets 2 of 2 \((\d+) of 20 do\)$", out, re.M)
assert m, out
assert (float(m.group(1)), float(m.group(2))) == (float(best["motor_kw"]), float(best["battery_kg"])), m.groups()
assert int(m.group(4)) == len(met)
print(len(met), "meet,", len(front), "on the Pareto set")
PY
ok $? "--require: each row meets or fails by its own figures, some do; --pareto is the brute force's set; best is the best that meets" \
    "status $rc" "$(cat check.out)" "$(cat some.out some.err)"

# All meet: every row says so, and the line says all do.
"$EVSIM" sweep $grid --require 'distance_km>0' --plot distance_km --csv all.csv >all.out 2>&1
[ $? -eq 0 ] && [ "$(grep -c ',yes,' all.csv)" -eq 20 ] && ! grep -q ',no,' all.csv \
    && grep -q '^best: .*, meets 1 of 1 (20 of 20 do)$' all.out && grep -q 'B' all.out \
    && ! grep -q '^ *[0-9]* |.*/' all.out
ok $? "a requirement all meet: every row yes, no hatched cell, 20 of 20 do" "$(cat all.out)"

# None meets: the line says so and which failed most.
"$EVSIM" sweep $grid --require 'rms_deviation_kmh<0.01' --require 'distance_km>0' \
    --plot rms_deviation_kmh --csv none.csv >none.out 2>&1
[ $? -eq 0 ] && ! grep -q ',yes,' none.csv \
    && grep -q '^best: none: no design of 20 meets the 2 requirements; rms_deviation_kmh<0.01 failed most (20 of 20)$' none.out \
    && [ "$(grep -c '^ *[0-9][0-9]* |/*$' none.out)" -eq 4 ]
ok $? "a requirement none meets: every cell hatched, and the line names what failed most" \
    "$(cat none.out)"

# The rows on the standard output: the answer goes to the standard error.
"$EVSIM" sweep $grid --require 'rms_deviation_kmh<=3' >rows.out 2>rows.err
[ $? -eq 0 ] && ! grep -q '^best' rows.out && grep -q '^[0-9]* of 20 designs meet the 1 requirement$' rows.err
ok $? "with the rows on the standard output, the answer is on the standard error" \
    "$(cat rows.err)"

# JSON rows say it too.
"$EVSIM" sweep $grid --require 'rms_deviation_kmh<=3' --json >rows.json 2>/dev/null
python3 - rows.json <<'PY'
import json, sys
for line in open(sys.argv[1]):
    r = json.loads(line)
    assert r["meets"] == ("yes" if r["rms_deviation_kmh"] <= 3 else "no"), r
    assert r["fails"] == ([] if r["meets"] == "yes" else ["rms_deviation_kmh<=3"]), r
PY
ok $? "JSON rows carry meets and the list of what they fail"

bad "--require range_kmh>=80: no figure 'range_kmh'; expected one of: time_s, distance_km" \
    sweep $grid --require 'range_kmh>=80'
bad "--require range_km=80: expected FIGURE<=VALUE" sweep $grid --require 'range_km=80'
bad "--require range_km>=lots: expected a number after '>='" sweep $grid --require 'range_km>=lots'
bad "--pareto range_km: expected two figures, A,B" sweep $grid --pareto range_km
bad "--pareto range_km,-cost: no figure 'cost'" sweep $grid --pareto range_km,-cost
bad "--pareto range_km,range_km: two different figures" sweep $grid --pareto range_km,range_km

done_testing
