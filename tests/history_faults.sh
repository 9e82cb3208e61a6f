#!/bin/sh
# history_faults.sh - the history as a user meets it when something is wrong
# with it: where its directory should be there is a file.  A run that cannot
# be kept still succeeds, and says why it was not kept.
. "$EVSIM_SRCDIR/tests/tap.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# --- evsim's data directory is a file. ---
mkdir -p "$tmp/filed" && echo "not a directory" >"$tmp/filed/evsim"
XDG_DATA_HOME="$tmp/filed" "$EVSIM" run --json >"$tmp/out" 2>"$tmp/err"
rc=$?
[ "$rc" -eq 0 ] && grep -q '"distance_km"' "$tmp/out" \
    && grep -q "evsim: the run is not kept in the history: .*$tmp/filed/evsim is a file, not a directory" \
        "$tmp/err"
ok $? "a file where the data directory goes: the run succeeds and names the file" "rc $rc" \
    "$(cat "$tmp/err")"
XDG_DATA_HOME="$tmp/filed" "$EVSIM" history >"$tmp/out" 2>"$tmp/err"
rc=$?
[ "$rc" -eq 1 ] && [ "$(cat "$tmp/filed/evsim")" = "not a directory" ] \
    && grep -q "$tmp/filed/evsim is a file, not a directory: evsim keeps its history" "$tmp/err"
ok $? "... and evsim history says what it expected there, leaving the file be" "rc $rc" \
    "$(cat "$tmp/err")"

done_testing
