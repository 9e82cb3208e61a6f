#!/bin/sh
# shipped_decks.sh - every deck in decks/ passes `evsim check`, as does the
# built-in reference deck, and each summary names its test mass.
. "$EVSIM_SRCDIR/tests/tap.sh"
out=$(mktemp)
trap 'rm -f "$out"' EXIT

for deck in "$EVSIM_SRCDIR"/decks/*.deck; do
    "$EVSIM" check "$deck" >"$out" 2>&1
    rc=$?
    grep -q "^$deck: ok" "$out" && grep -q "test mass" "$out" && sanitizer_clean "$out"
    ok $(( rc + $? )) "$(basename "$deck") checks" "$(cat "$out")"
done

"$EVSIM" check >"$out" 2>&1
rc=$?
grep -q "^testbed.deck (built in): ok" "$out" && grep -q "test mass 1268.5 kg" "$out"
ok $(( rc + $? )) "built-in reference deck checks, test mass 1268.5 kg (Eq 18)" "$(cat "$out")"

# The built-in deck is the shipped one, byte for byte: their summaries agree.
"$EVSIM" check "$EVSIM_SRCDIR/decks/testbed.deck" | tail -n +2 >"$out.a"
"$EVSIM" check | tail -n +2 >"$out.b"
cmp -s "$out.a" "$out.b"
ok $? "built-in and shipped testbed.deck agree"
rm -f "$out.a" "$out.b"
done_testing
