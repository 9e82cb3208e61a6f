#!/bin/sh
# bad_decks.sh - every deck in tests/bad-decks/ fails `evsim check` with exit
# status 2 and the message in its .expect file (DECK standing for its path),
# with nothing on stdout and no sanitizer report.  Also files that cannot be
# read at all.
. "$EVSIM_SRCDIR/tests/tap.sh"
dir="$EVSIM_SRCDIR/tests/bad-decks"
out=$(mktemp) err=$(mktemp)
trap 'rm -f "$out" "$err"' EXIT

check_deck() {
    deck=$1
    expect=$2
    name=$3
    "$EVSIM" check "$deck" >"$out" 2>"$err"
    rc=$?
    if [ "$rc" -eq 2 ] && [ ! -s "$out" ] && grep -qxF -- "$expect" "$err" && sanitizer_clean "$err"; then
        ok 0 "$name"
    else
        ok 1 "$name" "exit status $rc (want 2)" "want: $expect" "got:" "$(cat "$err" "$out")"
    fi
}

for deck in "$dir"/*.deck; do
    name=$(basename "$deck" .deck)
    expect=$(sed "s|DECK|$deck|" "$dir/$name.expect")
    check_deck "$deck" "$expect" "$name"
done

check_deck /nonexistent/evsim.deck "evsim: /nonexistent/evsim.deck: cannot read deck: No such file or directory" \
    "file that does not exist"
check_deck "$dir" "evsim: $dir: cannot read deck: is a directory" "a directory"
done_testing
