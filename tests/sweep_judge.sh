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

# The carpet as SVG: parsed, its elements counted against the rows.
"$EVSIM" sweep $grid --require 'rms_deviation_kmh<=3' --pareto range_km,-battery_kwh \
    --repeat until-empty --plot range_km --csv svg.csv --svg carpet.svg >svg.out 2>&1
rc=$?
python3 - carpet.svg svg.csv svg.out <<'PY' >svg.check 2>&1
import csv, re, sys
import xml.etree.ElementTree as ET
ns = "{http://www.w3.org/2000/svg}"
root = ET.parse(sys.argv[1]).getroot()
rows = list(csv.DictReader(open(sys.argv[2], newline="")))
out = open(sys.argv[3]).read()
def cls(tag, c):
    return [e for e in root.iter(ns + tag) if c in (e.get("class") or "").split()]
meets = [r for r in rows if r["meets"] == "yes"]
fails = [r for r in rows if r["status"] == "ok" and r["meets"] == "no"]
assert len(cls("rect", "cell")) == len(meets), (len(cls("rect", "cell")), len(meets))
assert len(cls("rect", "fails")) == len(fails) + 1, len(cls("rect", "fails"))   # and the legend's
pareto = re.findall(r"^  [\d.]+ kW, [\d.]+ kg:", out, re.M)
assert len(cls("circle", "pareto")) == len(pareto) + 1, (len(cls("circle", "pareto")), len(pareto))
assert len(cls("circle", "best")) == 2                                       # and the legend's
assert len(cls("rect", "bar")) == 64
texts = [e.text for e in root.iter(ns + "text")]
assert any(t and t.startswith("range_km over motor rating and battery mass: testbed.deck") for t in texts), texts[:3]
assert "motor rating, kW" in texts and "battery mass, kg" in texts
for v in ("4", "12", "250", "550"):
    assert v in texts, v
# Every cell coloured from viridis' ends and between.
fills = [e.get("fill") for e in cls("rect", "cell")]
assert all(re.fullmatch(r"#[0-9a-f]{6}", f) for f in fills), fills[:3]
print(len(meets), "cells,", len(fails), "hatched,", len(pareto), "on the Pareto set")
PY
[ $? -eq 0 ] && [ $rc -eq 0 ]
ok $? "--svg: the carpet parses, a cell each that meets, each failure hatched, the Pareto set and the best marked, a colour bar" \
    "status $rc" "$(cat svg.check)" "$(tail -n 5 svg.out)"
bad "--svg draws the carpet of a figure: give it with --plot KEY" sweep $grid --svg x.svg
bad "/proc/version: cannot write" sweep $grid --plot range_km --svg /proc/version
bad "--require range_kmh>=80: no figure 'range_kmh'; expected one of: time_s, distance_km" \
    sweep $grid --require 'range_kmh>=80'
bad "--require range_km=80: expected FIGURE<=VALUE" sweep $grid --require 'range_km=80'
bad "--require range_km>=lots: expected a number after '>='" sweep $grid --require 'range_km>=lots'
bad "--pareto range_km: expected two figures, A,B" sweep $grid --pareto range_km
bad "--pareto range_km,-cost: no figure 'cost'" sweep $grid --pareto range_km,-cost
bad "--pareto range_km,range_km: two different figures" sweep $grid --pareto range_km,range_km

done_testing
