#!/bin/sh
# drive_figure.sh - `run --svg` and `replay --batch --svg`: the drive as an
# SVG figure, parsed, with the schedule, the band, the speed, the stretches
# outside the band, who drove, the current and the battery, axes in their
# units and a title naming the deck, the schedule and the driver; a replay
# draws its recording's figure byte for byte; a figure is written whole or
# not at all, and a path that cannot be written is refused before the run.
. "$EVSIM_SRCDIR/tests/tap.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1

# parse SVG ARGS: the figure's elements checked in Python (ARGS: what it expects).
parse() {
    python3 - "$@" <<'PY'
import sys
import xml.etree.ElementTree as ET
ns = "{http://www.w3.org/2000/svg}"
path, title, outside, who = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
root = ET.parse(path).getroot()
def cls(tag, c):
    return [e for e in root.iter(ns + tag) if (e.get("class") or "") == c]
texts = [e.text for e in root.iter(ns + "text")]
assert root.find(ns + "title").text == title, (root.find(ns + "title").text, title)
for c in ("schedule", "speed", "current", "battery"):
    lines = cls("polyline", c)
    # the legend's line, and the series
    series = [l for l in lines if len(l.get("points", "").split()) > 2]
    assert len(series) == 1, (c, len(series))
    assert len(series[0].get("points").split()) > 100, c
assert len(cls("polygon", "band")) == 1
n_out = len([l for l in cls("polyline", "outside") if l.get("points")])
assert (n_out > 0) if outside == "some" else (n_out == 0), (outside, n_out)
assert len(cls("rect", "who")) == 1 and who in texts, (who, texts[:20])
for t in ("speed, km/h", "armature, A", "battery, % left", "time, s"):
    assert t in texts, t
PY
}

"$EVSIM" run --controller micro:3 --no-history --summary --svg micro.svg >report.txt 2>err
rc=$?
parse micro.svg "testbed.deck (built in) — udds — micro 3" some "micro 3" >check 2>&1
[ $? -eq 0 ] && [ $rc -eq 0 ] && grep -q 'TOTAL MOTOR OUTPUT ENERGY' report.txt
ok $? "run --svg: the drive's figure, the stretches outside the band marked, micro 3 named" \
    "status $rc" "$(cat err check)"

"$EVSIM" run --no-history --schedule cruise:40 --svg schedule.svg >/dev/null 2>err
parse schedule.svg "testbed.deck (built in) — cruise:40 — the schedule" none "the schedule" >check 2>&1
ok $? "a cruise the car can hold, followed backward-facing: no stretch outside the band" \
    "$(cat err check)"

"$EVSIM" run --controller micro:3 --no-history --record micro.evrec >/dev/null 2>&1
"$EVSIM" replay --batch micro.evrec --summary --svg replayed.svg >/dev/null 2>err
[ $? -eq 0 ] && cmp -s micro.svg replayed.svg
ok $? "replay --batch --svg draws its recording's figure, byte for byte" "$(cat err)"

# Whole or not at all: a run that fails writes no figure and leaves the file as it was.
echo kept >kept.svg
"$EVSIM" run --no-history --repeat until-empty "$EVSIM_SRCDIR/decks/testbed-design.deck" \
    --svg kept.svg >/dev/null 2>err
[ $? -ne 0 ] && [ "$(cat kept.svg)" = kept ] && [ "$(ls -a | grep -c '^\.kept\.svg')" -eq 0 ]
ok $? "a run that fails leaves --svg FILE as it was" "$(cat err)" "$(ls -a)"

bad "/proc/version: cannot write" run --no-history --svg /proc/version
bad "--json, --csv, --svg and --summary go with --batch" replay micro.evrec --svg x.svg

done_testing
