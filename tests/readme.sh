#!/bin/sh
# readme.sh - the README's sample output is the program's: every command in
# it that shows output is run, and each line it shows must be in what evsim
# prints (a "..." line stands for lines left out).  A change that moves a
# figure fails here until the README says it too.
. "$EVSIM_SRCDIR/tests/tap.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
XDG_DATA_HOME="$tmp/data"
export XDG_DATA_HOME
ln -s "$EVSIM_SRCDIR/decks" "$tmp/decks"
# The README's my.deck: the reference deck with a negative payload (line 13)
# and a misspelt key (line 33).
sed -e '13s/^payload_kg = 270/payload_kg = -70/' -e '33s/^rated_power_kw/rated_powr_kw/' \
    "$EVSIM_SRCDIR/decks/testbed.deck" >"$tmp/my.deck"

# The README's blocks: "    $ ./evsim ARGS" and the lines shown after it.
awk '
    /^    \$ \.\/evsim/ { if (cmd != "" && n > 0) print cmd "\t" lines; cmd = substr($0, 7);
                          sub(/ +#.*$/, "", cmd); lines = ""; n = 0; next }
    /^    / && !/^    \$/ && cmd != "" { line = substr($0, 5); if (line !~ /^ *\.\.\.$/) { lines = lines line "\001"; n++ }; next }
    { if (cmd != "" && n > 0) print cmd "\t" lines; cmd = ""; n = 0 }
    END { if (cmd != "" && n > 0) print cmd "\t" lines }
' "$EVSIM_SRCDIR/README.md" >"$tmp/blocks"
[ -s "$tmp/blocks" ]
ok $? "the README shows commands with their output" "$(cat "$tmp/blocks")"

while IFS="$(printf '\t')" read -r cmd shown; do
    args=${cmd#./evsim}
    (cd "$tmp" && eval "\"\$EVSIM\" $args") >"$tmp/out" 2>&1
    missing=""
    printf '%s' "$shown" | tr '\001' '\n' >"$tmp/shown"
    while IFS= read -r line; do
        grep -qxF -- "$line" "$tmp/out" || missing="$missing
  $line"
    done <"$tmp/shown"
    [ -z "$missing" ]
    ok $? "README: $cmd prints what the README shows" "missing:$missing" "$(head -40 "$tmp/out")"
done <"$tmp/blocks"
done_testing
