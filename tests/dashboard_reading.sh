#!/bin/sh
# dashboard_reading.sh - the dashboard as a new user reads it, in tmux at
# 120x40 and at the smallest size, 80x24: the trace's colours and shapes
# cell by cell (capture-pane -e), the boxes fitting the screen, any other
# key going back, the digits as steps, who drove a handed-over drive, the
# whole drive's picture, and a replay seeking like a player.
. "$EVSIM_SRCDIR/tests/tap.sh"
tmp=$(mktemp -d)
. "$EVSIM_SRCDIR/tests/tmux.sh"

need_tmux

E="$EVSIM"
esc=$(printf '\033')

# runs: the screen's trace glyphs (Braille), each run of them by the SGR
# sequences that open it, one a line ("ESC[1mESC[32m"), so that what a cell
# is drawn in can be asked of its run.
runs() {
    tm capture-pane -e -p -t t >"$tmp/attrs"
    LC_ALL=C grep -o "\\($esc\\[[0-9;]*m\\)\\+$(printf '\342')[$(printf '\240-\243')]" "$tmp/attrs" \
        | LC_ALL=C sed "s/$(printf '\342').*//" | sort -u >"$tmp/runs"
}
# run_has RE...: is there a run whose sequences match every RE?
run_has() {
    cp "$tmp/runs" "$tmp/match"
    for re in "$@"; do
        grep -E -- "$re" "$tmp/match" >"$tmp/match2"
        mv "$tmp/match2" "$tmp/match"
    done
    [ -s "$tmp/match" ]
}
# wait_runs RE...: runs, until one matches every RE (a frame arrives in
# pieces, so its last rows may not be drawn yet), 20 s at most.
runs_have() { runs && run_has "$@"; }
wait_runs() { poll runs_have "$@"; }
shown() { cat -v "$tmp/runs"; }
# An SGR sequence holding parameter P: ESC[P m, ESC[..;P;..m.
sgr() { printf '%s' "\\[([0-9;]*;)?$1(;[0-9;]*)?m"; }

# A drive paused: five seconds at rest on the schedule's rest (inside the
# band), then eight at full pedal while the schedule is still at rest (far
# outside it).
in_and_out() {
    wait_for 't 0.0 s'
    keys '>' '>' '>' '>' '>'
    wait_for 't 5.0 s' && keys 9
    keys '>' '>' '>' '>' '>' '>' '>' '>'
    wait_for 't 13.0 s'
}

# --- The trace: the band a shaded corridor, the schedule an amber line in
# it, your speed a heavy green line on top, red and underlined outside, each
# one of xterm's fixed 256 colours (light ones over the shade). ---
for size in 120x40 80x24; do
    start $size "$E --paused"
    in_and_out
    wait_runs "$(sgr 4)"
    run_has "$(sgr '(4[0-7]|48;5;[0-9]+)')"
    ok $? "$size: the band is a shaded corridor (a background colour)" "$(shown)"
    run_has "$(sgr '38;5;(136|222)')"
    ok $? "$size: the schedule is an amber line" "$(shown)"
    run_has "$(sgr '38;5;(28|120)')" "$(sgr 1)"
    ok $? "$size: your speed inside the band is heavy and green" "$(shown)"
    run_has "$(sgr '38;5;(160|217)')" "$(sgr 4)"
    ok $? "$size: outside the band it is red and underlined" "$(shown)"
    ! run_has "$(sgr '38;5;(160|217)')" "$(sgr '38;5;(28|120)')"
    ok $? "$size: no cell is both" "$(shown)"
    # The band's edges to an eighth of a cell: blocks (U+2581-2587) in the
    # shade's colour, reversed where the band is the cell's upper part.
    LC_ALL=C grep -o "\\($esc\\[[0-9;]*m\\)\\+$(printf '\342\226')[$(printf '\201-\207')]" \
        "$tmp/attrs" | LC_ALL=C sed "s/$(printf '\342').*//" | sort -u >"$tmp/blocks"
    grep -Eq "$(sgr '38;5;25')" "$tmp/blocks" && grep -E "$(sgr '38;5;25')" "$tmp/blocks" \
        | grep -Eq "$(sgr 7)" && grep -E "$(sgr '38;5;25')" "$tmp/blocks" | grep -Evq "$(sgr 7)"
    ok $? "$size: the band's edges are drawn to an eighth of a cell" "$(cat -v "$tmp/blocks")"
done

# With 8 colours there is no shade red reads well on: the band is its
# edges, in blue, and nothing has a background.
start 100x30 "TERM=screen $E --paused"
in_and_out
wait_runs "$(sgr 4)"
run_has "$(sgr 34)" && ! run_has "$(sgr '(4[0-7]|48;5;[0-9]+)')" && run_has "$(sgr 31)" "$(sgr 4)"
ok $? "8 colours: the band is blue edges, no corridor; outside the band still red, underlined" \
    "$(shown)"

# Without colour every line still reads: the band dim dots, your speed
# bold, outside the band underlined too, and no colour at all.
start 100x30 "NO_COLOR=1 $E --paused"
in_and_out
wait_runs "$(sgr 4)"
! grep -q "$(sgr '(3[0-7]|4[0-7]|38;5;[0-9]+|48;5;[0-9]+)')" "$tmp/runs" \
    && ! grep -Eq "$esc\\[([0-9;]*;)?(3[0-7]|4[0-7])(;[0-9;]*)?m" "$tmp/attrs"
ok $? "NO_COLOR: no colour anywhere on the screen" "$(shown)"
run_has "$(sgr 2)" && run_has "$(sgr 1)" && run_has "$(sgr 4)"
ok $? "NO_COLOR: the band dim, your speed bold, outside the band underlined" "$(shown)"

# --- Boxes fit 80x24. ---
start 80x24 "$E --paused"
wait_for 't 0.0 s' && keys '?'
wait_for 'Down for more' '│ Up k / Down j' '└─*┘' && tail -2 "$tmp/screen" | head -1 | grep -q '└─*┘'
ok $? "80x24: the help fits, its frame whole, and says it scrolls" "$(screen)"
keys NPage NPage
wait_for 'Up scrolls back' 'q               quit' \
    'the brake; PgUp or a digit lifts the foot off it'
ok $? "PgDn (twice) scrolls it to its last line" "$(screen)"
keys x
wait_for 'armature' && ! grep -q 'keys ─' "$tmp/screen"
ok $? "any other key closes it" "$(screen)"
keys h
wait_for 'Any key closes' 'operator \(now\)' 'micro 2 \(now\)' 'LQR case 8 \(now\)' \
    'distance per discharge' '└─*┘'
ok $? "80x24: h on a fresh install runs the controllers, its box whole" "$(screen)"
keys z
wait_for 'armature' && ! grep -q 'history: this deck' "$tmp/screen"
ok $? "any key closes the history" "$(screen)"

# --- Any other key goes back, in every dialog (a drive begun, to lose). ---
keys '>'
wait_for 't 1.0 s' && keys q
wait_for 'Quit\?' && keys x && wait_gone 'Quit\?' && wait_for 'armature' \
    && ! grep -q 'EXIT=' "$tmp/screen"
ok $? "q, then any other key: back to the drive" "$(screen)"
keys r
wait_for 'Start again\?' && keys 7 && wait_gone 'Start again' \
    && wait_for 'armature' 't 1\.0 s' 'pedal .* 0 of 5'
ok $? "r, then any other key: back, the key not taken as a pedal" "$(screen)"

# --- Digits mean steps: N is step N, and past the top, the top. ---
keys 3
wait_for 'pedal .* 3 of 5'
ok $? "3 is step 3 on the five-step car" "$(screen)"
keys 5
wait_for 'pedal .* 5 of 5' 'stage *deck, 5 steps'
ok $? "5 is step 5 (the stage says 'deck, 5 steps')" "$(screen)"
keys 0
wait_for 'pedal .* 0 of 5'
ok $? "0 is off" "$(screen)"
keys q y
start 100x30 "$E --paused $EVSIM_SRCDIR/decks/testbed-chopper.deck"
wait_for 't 0.0 s' && keys 5 && wait_for 'pedal .* 10 of 20' 'deck, chopper'
ok $? "on a chopper a digit is tenths: 5 is half" "$(screen)"
keys q y

# --- Who drove: a drive handed to micro 3 at 2 s is micro 3's. ---
DATA="$tmp/shared"
start 80x24 "$E --paused --schedule j227a-b"
wait_for 't 0.0 s' && keys 9 '>' '>' c c c
wait_for 'driver: micro 3' && keys p + + + + + + + + + +
wait_for 'The schedule is done: the whole drive' 'driven by +micro 3 9[0-9] %, you [0-9] %' \
    '^who  +(y )?micro 3' 'r drive again  s save' 'J2951 %  +ER [-+][0-9.]+ DR'
ok $? "at the end the whole drive in one picture: who drove it, and the keys that work" "$(screen)"
wait_runs "$(sgr '38;5;(136|222)')"
run_has "$(sgr '38;5;(136|222)')" && run_has "$(sgr '38;5;(28|120)')"
ok $? "the whole drive's picture has the schedule and your speed in their colours" "$(shown)"
keys h
wait_for 'Any key closes' '│ micro 3  +1 ' 'against the operator' \
    && ! grep -q '│ you ' "$tmp/screen"
ok $? "the history keeps it as micro 3's, not yours" "$(screen)"
keys x r
wait_for 'Start again\?' && keys y
wait_for 'a new drive: you drive, at 1' && wait_for 'driver: you +1×'
ok $? "r after a hand-over: a new drive, you at the wheel at 1x" "$(screen)"
keys q y
unset DATA

# --- Drive, save, drive again: each drive its own file and history row; a
# drive saved before its end replays to where it stopped. ---
DATA="$tmp/again"
start 100x30 "$E --paused --schedule j227a-b"
wait_for 't 0.0 s' && keys 9 '>' '>' '>' '>' '>' '>'
wait_for 't 6.0 s' && keys s && wait_for 'saved to evsim-drive-[0-9-]*\.evrec'
first=$(sed -n 's/.*saved to \(evsim-drive-[0-9-]*\.evrec\).*/\1/p' "$tmp/screen" | head -1)
sleep 1.1   # the next drive's file is named by the second
keys r
wait_for 'a new drive: you drive' && keys 9 + + + + + + + + + +
wait_for 'The schedule is done' && keys PPage && keys s && wait_for 'saved to evsim-drive-[0-9-]*\.evrec'
second=$(sed -n 's/.*saved to \(evsim-drive-[0-9-]*\.evrec\).*/\1/p' "$tmp/screen" | head -1)
keys q
wait_for 'EXIT=0' && grep -q "the drive is saved in $second" "$tmp/screen"
ok $? "q after s quits at once, and says where the drive is (no pedal after the end to lose)" \
    "$(screen)"
[ -n "$first" ] && [ -n "$second" ] && [ "$first" != "$second" ] \
    && "$E" replay --batch "$tmp/$first" --json >"$tmp/j1" 2>&1 \
    && grep -q '"time_s": 6,' "$tmp/j1" && grep -q '^stopped$' "$tmp/$first" \
    && "$E" replay --batch "$tmp/$second" --json >"$tmp/j2" 2>&1 && grep -q '"time_s": 72,' "$tmp/j2"
ok $? "after r the second drive is saved to a file of its own; the first, saved at 6 s, replays to 6 s" \
    "$first $second" "$(cat "$tmp/j1" "$tmp/j2")"
XDG_DATA_HOME=$DATA "$E" history --wide >"$tmp/h" 2>&1
[ "$(grep -c ' drive ' "$tmp/h")" -eq 1 ] && grep -q " drive .*$second" "$tmp/h"
ok $? "the drive after r is kept in the history, with its own recording" "$(cat "$tmp/h")"
unset DATA

# --- A small terminal says the drive is paused. ---
start 60x20 "$E"
wait_for 'terminal too small \(have 60×20, need 80×24\): paused'
ok $? "too small a terminal: the drive is paused, and says so" "$(screen)"
keys q q

# --- A replay seeks like a player: a drive micro 2 made, saved. ---
start 100x30 "$E --schedule j227a-b --controller micro:2 --rate max"
wait_for 'The schedule is done' && keys s && wait_for 'saved to evsim-drive-[0-9-]*\.evrec'
saved=$(sed -n 's/.*saved to \(evsim-drive-[0-9-]*\.evrec\).*/\1/p' "$tmp/screen" | head -1)
keys q
start 100x30 "$E replay --paused $saved"
wait_for 't 0\.0 s' 'driver: micro 2'
ok $? "a replay names its driver from t = 0" "$(screen)"
keys End
wait_for 't 72.0 s' && wait_for 'r play again  \+/- zoom'
ok $? "End goes to the end, its picture and keys" "$(screen)"
keys PPage
wait_for 't 12.0 s'
ok $? "PgUp goes back a minute" "$(screen)"
keys NPage
wait_for 't 72.0 s'
ok $? "PgDn a minute on (the end, no further)" "$(screen)"
keys Home t
wait_for 'time, s:' && keys 3 0 Enter
wait_for 't 30.0 s' && wait_for '█+░+ 30/72 s'
ok $? "t and a typed time go there; the status line's bar shows where" "$(screen)"
keys t 4
wait_for 'time, s: *4' && keys x && wait_gone 'time, s:' && wait_for 'armature' 't 30\.0 s'
ok $? "any other key leaves the time unentered" "$(screen)"
keys w
wait_for 'The recording: the whole drive, the replay at 30.0 s ▲' 'time +72.0 s'
ok $? "w: the whole recording in one picture, the replay's place marked" "$(screen)"
keys w
wait_for 'armature'
ok $? "w again: the trace" "$(screen)"
keys q

done_testing
