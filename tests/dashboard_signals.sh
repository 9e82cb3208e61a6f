#!/bin/sh
# dashboard_signals.sh - however the dashboard is stopped, the terminal is
# put back and the drive's journal stays to be recovered: the stop signals
# (INT, TERM, HUP, PIPE), the crash signals (QUIT, SEGV, ABRT, BUS, FPE),
# and a terminal that goes away without a hang-up.  In tmux, as a user
# would meet it; the shell in the pane reports the exit and the modes.
. "$EVSIM_SRCDIR/tests/tap.sh"
tmp=$(mktemp -d)
. "$EVSIM_SRCDIR/tests/tmux.sh"

need_tmux

E="$EVSIM"

# A drive under way: paused, five seconds driven at full pedal.
drive_a_little() {
    wait_for 't 0.0 s' && keys 9 '>' '>' '>' '>' '>' && wait_for 't 5.0 s'
}

journal_kept() { ls "$1"/evsim/journal/drive-*.journal >/dev/null 2>&1; }

# Each signal and its number (Linux's).
for pair in INT:2 TERM:15 HUP:1 PIPE:13 QUIT:3 SEGV:11 ABRT:6 BUS:7 FPE:8; do
    sig=${pair%:*}
    n=${pair#*:}
    data="$tmp/data-$sig"
    DATA=$data start 100x30 "$E --paused"
    drive_a_little
    kill -"$sig" "$(dash_pid)"
    wait_for 'MODES' && grep -q "EXIT=$((128 + n))" "$tmp/screen" \
        && grep -q 'icanon echo MODES' "$tmp/screen" && journal_kept "$data"
    ok $? "SIG$sig: the terminal put back, the drive's journal kept (exit $((128 + n)))" \
        "$(screen)" "$(ls -R "$data" 2>&1)"
done

# The next start offers the drive back, whatever stopped it.
DATA=$tmp/data-SEGV start 100x30 "$E"
wait_for 'a drive was cut short' 'stopped at 5\.0 s'
ok $? "after a crash the next start offers the drive back" "$(screen)"
keys d q
wait_for 'MODES'

# Its terminal gone without a hang-up (its writes fail, its reads end):
# the drive ends at once, not spinning, and its journal stays.
if command -v python3 >/dev/null 2>&1; then
    python3 "$EVSIM_SRCDIR/tests/lost_terminal.py" "$E" "$tmp/data-lost" >"$tmp/lost" 2>&1 \
        && journal_kept "$tmp/data-lost"
    ok $? "a terminal lost without a hang-up ends the drive at once, its journal kept" \
        "$(cat "$tmp/lost")" "$(ls -R "$tmp/data-lost" 2>&1)"
else
    ok 1 "python3 is needed for the lost terminal's test (apt-get install python3)"
fi

done_testing
