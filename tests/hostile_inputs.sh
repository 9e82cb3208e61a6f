#!/bin/sh
# hostile_inputs.sh - the files people pass around, made by hand to hurt:
# card decks with repeat counts no deck can hold, recordings whose numbers
# lie or that name files to read, names that would break the format, a
# schedule past any length, a pack driven past empty.  Each is refused at
# its own line at once (no spin, no memory growing, no file opened), or
# runs to a result that keeps its invariants.
. "$EVSIM_SRCDIR/tests/tap.sh"
decks="$EVSIM_SRCDIR/decks"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
E="$EVSIM"

# quick WANT ARGS...: `evsim ARGS` exits 2 within 10 s, saying WANT on its
# first line, no sanitizer's mark; its output in $tmp/out.
quick() {
    want=$1
    shift
    timeout 10 "$E" "$@" >"$tmp/out" 2>&1
    rc=$?
    [ "$rc" -eq 2 ] && head -1 "$tmp/out" | grep -q -- "$want" && sanitizer_clean "$tmp/out"
}

# --- Card decks: a repeat count is a whole number within what the READ
# has left, refused on its own line however large. ---
for count in 2000000000 1e51 99999999999999999999 5; do
    sed "1s/^.*\$/$count*.42/" "$decks/testbed.card" >"$tmp/r.card"
    quick "r.card:1: READ 1 (CD FA PM FM): '$count\\*.42'" run "$tmp/r.card" --summary
    ok $? "a card's repeat count $count*.42 is refused on line 1 at once (rc $rc)" "$(cat "$tmp/out")"
done
sed '1s/^.*$/4*.42/' "$decks/testbed.card" >"$tmp/r.card"
"$E" check "$tmp/r.card" >"$tmp/out" 2>&1
ok $? "4*.42 fills READ 1 and the deck reads" "$(cat "$tmp/out")"

# --- Recordings: every count against the format and the lines left, the
# step within --step's range, before anything is allocated. ---
"$E" run --schedule j227a-b --controller micro:2 --record "$tmp/r.evrec" --summary >/dev/null 2>&1
ok $? "a run's recording to play with"
line_of() { grep -n "^$1" "$tmp/r.evrec" | head -1 | cut -d: -f1; }
sed 's/^step .*$/step 1e-9/' "$tmp/r.evrec" >"$tmp/x.evrec"
quick "x.evrec:$(line_of step): expected 'step SECONDS' (0.001 to 10)" replay --batch "$tmp/x.evrec"
ok $? "a recording's step of 1e-9 s is refused, not run for ever" "$(cat "$tmp/out")"
for n in 2147483648 16777217 5000; do
    sed "s/^events .*\$/events $n/" "$tmp/r.evrec" >"$tmp/x.evrec"
    quick "x.evrec:$(line_of events): events: $n" replay --batch "$tmp/x.evrec"
    ok $? "'events $n' is refused before anything is allocated" "$(cat "$tmp/out")"
done
sed "s/^events /schedule 2147483648 x\\nevents /" "$tmp/r.evrec" >"$tmp/x.evrec"
quick "x.evrec:$(line_of events): schedule: 2147483648 is more than a recording holds" \
    replay --batch "$tmp/x.evrec"
ok $? "'schedule 2147483648 x' is refused before anything is allocated" "$(cat "$tmp/out")"

# A recording names no file the replayer reads: a schedule path in its
# options is refused without opening it (a FIFO would hang whoever did).
mkfifo "$tmp/fifo"
sed "s|^option j227a-b\$|option $tmp/fifo|" "$tmp/r.evrec" >"$tmp/x.evrec"
quick "x.evrec: the recording's options name a schedule file, '$tmp/fifo'" replay --batch "$tmp/x.evrec"
ok $? "a recording's --schedule FILE is refused, the file never opened" "$(cat "$tmp/out")"
sed "s|^option j227a-b\$|option /etc/passwd|" "$tmp/r.evrec" >"$tmp/x.evrec"
quick "opens no file it names" replay "$tmp/x.evrec" && ! grep -q 'root' "$tmp/out" \
    && [ "$(wc -l <"$tmp/out")" -eq 1 ]
ok $? "nor is /etc/passwd read, in the dashboard's replay either; one message, no follow-up" \
    "$(cat "$tmp/out")"
# A deck in the recording naming a schedule file, and no schedule kept.
awk -v f="$tmp/fifo" '/^cycle = / { print "cycle = file"; print "file = " f; next } { print }' \
    "$tmp/r.evrec" | sed 's/^deck \([0-9]*\)$/deck DECKLINES/' >"$tmp/y.evrec"
lines=$(awk '/^deck DECKLINES$/ { on = 1; next } on && /^events / { exit } on { n++ } END { print n }' "$tmp/y.evrec")
sed "s/^deck DECKLINES\$/deck $lines/; /^option --schedule\$/d; /^option j227a-b\$/d" "$tmp/y.evrec" \
    >"$tmp/x.evrec"
quick "x.evrec: the recording's deck names a schedule file" replay --batch "$tmp/x.evrec"
ok $? "nor a schedule file its deck names" "$(cat "$tmp/out")"

# An error in the deck a recording holds points into the recording.
deck_at=$(line_of 'deck ')
bad_at=$((deck_at + 20))
sed "${bad_at}s/.*/mass_kg = heavy/" "$tmp/r.evrec" >"$tmp/x.evrec"
quick "x.evrec:$bad_at: .*(line 20 of its deck, testbed.deck (built in))" replay --batch "$tmp/x.evrec" \
    && grep -q 'x.evrec: the deck it holds does not load in this evsim' "$tmp/out"
ok $? "a bad line in a recording's deck is reported at its line in the recording" "$(cat "$tmp/out")"

# --- Names that would break the format are escaped, and replay. ---
odd=$(printf 'odd\nname\\n.deck')
cp "$decks/testbed.deck" "$tmp/$odd"
(cd "$tmp" && "$E" run "$odd" --schedule j227a-b --record n.evrec --summary) >"$tmp/out" 2>&1 \
    && head -1 "$tmp/n.evrec" | grep -q '^evsim-recording 3$' \
    && grep -q '^deck-name odd\\nname\\\\n.deck$' "$tmp/n.evrec" \
    && "$E" replay --batch "$tmp/n.evrec" --summary >"$tmp/out" 2>&1 \
    && ! grep -q 'no longer reproduces' "$tmp/out"
ok $? "a deck whose name holds a newline records (escaped, format 3) and replays" \
    "$(head -8 "$tmp/n.evrec")" "$(tail -5 "$tmp/out")"

# --- Schedules: past the longest, refused on their line. ---
printf 'seconds,kmh\n0 0\n10 30\n1e308 0\n' >"$tmp/long.csv"
quick "long.csv:4: time 1e+308 s is past the longest schedule" run --schedule "$tmp/long.csv"
ok $? "a schedule reaching 1e308 s is refused, not costed at 4e302 \$/km" "$(cat "$tmp/out")"

# --- A pack driven past empty: the last increment ends where it does. ---
"$E" run --repeat until-empty --json --no-history >"$tmp/json" 2>&1
pct=$(sed -n 's/.*"discharge_pct": \([0-9.]*\).*/\1/p' "$tmp/json")
[ "$pct" = "100" ] || [ "$pct" = "100.0" ] || awk "BEGIN { exit !($pct == 100) }"
ok $? "--repeat until-empty ends at 100 % discharge (got $pct)" "$(cat "$tmp/json")"
sed 's/^mass_kg = 350.*$/mass_kg = 1.1/' "$decks/testbed.deck" >"$tmp/tiny.deck"
"$E" run "$tmp/tiny.deck" --json --no-history >"$tmp/json" 2>&1
pct=$(sed -n 's/.*"discharge_pct": \([0-9.]*\).*/\1/p' "$tmp/json")
awk "BEGIN { exit !($pct == 100) }" && grep -q '"end": "battery"' "$tmp/json"
ok $? "a 1.1 kg pack ends at 100 %, not past it (got $pct)" "$(cat "$tmp/json")"

# --- A full disk: a recording says so, and leaves nothing behind. ---
# A small file system of the test's own, filled up.
full="$tmp/full"
mkdir "$full"
on_small_fs "$full" 64k '
    dd if=/dev/zero of="$0/filler" bs=4k 2>/dev/null
    "$1" run --record "$0/r.evrec" --summary --no-history >/dev/null 2>"$2/full.err"
    echo $? >"$2/full.rc"
    ls "$0" >"$2/full.ls"' "$E" "$tmp" 2>"$tmp/ns.err"
[ "$(cat "$tmp/full.rc" 2>/dev/null)" = 1 ] \
    && grep -q "r.evrec: cannot save the recording: No space left on device" "$tmp/full.err" \
    && [ "$(cat "$tmp/full.ls")" = filler ]
ok $? "a full disk: the recording says 'No space left on device', and leaves no file" \
    "$(cat "$tmp/ns.err" "$tmp/full.rc" "$tmp/full.err" "$tmp/full.ls" 2>&1)"

done_testing
