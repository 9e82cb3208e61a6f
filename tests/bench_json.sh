#!/bin/sh
# bench_json.sh - `tests/bench --json` prints one JSON object on the
# standard output and nothing else (its table goes to the standard error),
# with every headline figure a positive number.  Its figures are the
# benchmark's to print, not this test's to judge: a few runs suffice.
. "$EVSIM_SRCDIR/tests/tap.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
bench="$(dirname "$EVSIM")/tests/bench"

EVSIM="$EVSIM" "$bench" --json 2 >"$tmp/out" 2>"$tmp/err"
rc=$?
python3 - "$tmp/out" <<'PY'
import json, sys
with open(sys.argv[1]) as f:
    d = json.load(f)
keys = ["fuds_backward_us", "fuds_forward_us", "quality_us", "compat1983_us",
        "sweep_designs_per_s", "peak_rss_kb"]
assert all(isinstance(d[k], (int, float)) and d[k] > 0 for k in keys), d
PY
[ $? -eq 0 ] && [ $rc -eq 0 ]
ok $? "bench --json prints one JSON object alone, its figures positive" "status $rc" \
    "$(cat "$tmp/out")" "$(tail -n 3 "$tmp/err")"
grep -q 'median' "$tmp/err" && ! grep -q 'median' "$tmp/out"
ok $? "its table goes to the standard error" "$(head -n 3 "$tmp/err")"
"$bench" 2 >"$tmp/out2" 2>/dev/null
grep -q 'median' "$tmp/out2" && ! grep -q '^{' "$tmp/out2"
ok $? "without --json the table is on the standard output, and no JSON" "$(head -n 3 "$tmp/out2")"

done_testing
