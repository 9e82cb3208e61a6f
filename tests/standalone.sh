#!/bin/sh
# standalone.sh - the project stands alone: what its code, decks, docs, man
# pages and tests cite is in the tree.  No file cites the model's old contract
# from outside the tree (its name in capitals, or that name's .md file), every
# page docs/<name>.md a file names exists, and every section of docs/design.md
# cited (the page's name, then "§N" or "§N.M", or a list, "§8, §12"; a bare
# "§N" inside the page) is a heading of the page.  It reads the source tree's own
# files: git's list in a checkout, the distributed folders in an unpacked
# tarball (make distcheck, where there is no .git).  Each check is also run
# on a small tree with one fault of its kind planted, which it must find.
. "$EVSIM_SRCDIR/tests/tap.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# The old contract's name, and the planted faults below, are put together so
# that this file, which the checks read too, does not hold them.
old=S
old="${old}PEC"

# list_files ROOT: the files of the tree at ROOT, one a line, relative to it.
list_files() {
    top=$(git -C "$1" rev-parse --show-toplevel 2>/dev/null)
    if [ -n "$top" ] && [ "$(cd "$top" && pwd -P)" = "$(cd "$1" && pwd -P)" ]; then
        git -C "$1" ls-files
    else
        # An unpacked distribution: its own folders, without what a build
        # in the tree would leave there.
        (cd "$1" && find README.md NEWS.md Makefile.am configure.ac src ui tests tools decks \
            docs man -type f ! -path '*/.deps/*' ! -name '*.o' ! -name '*.a' ! -name '*.log' \
            ! -name '*.trs' 2>/dev/null)
    fi
}

# in_files ROOT LIST GREP-ARGS...: grep every file of LIST (paths relative to
# ROOT), printing "file:match" lines.
in_files() {
    root=$1
    list=$2
    shift 2
    (cd "$root" && tr '\n' '\0' <"$list" | xargs -0 grep -H "$@" /dev/null) || true
}

# stale_citations ROOT LIST: each line that cites the old contract, even in
# a binary deck.
stale_citations() {
    in_files "$1" "$2" -n -a -w -e "$old"
}

# missing_docs ROOT LIST: each page docs/<name>.md cited that is not a file.
missing_docs() {
    in_files "$1" "$2" -o -I -E 'docs/[A-Za-z0-9_.-]+\.md' | while IFS= read -r hit; do
        doc=${hit#*:}
        [ -f "$1/$doc" ] || echo "$hit"
    done
}

# The sections docs/design.md has, "N" or "N.M" a line, from its headings
# ("## 12. Title", "### 12.6. Title").
design_sections() {
    sed -n 's/^##* \([0-9][0-9]*\(\.[0-9][0-9]*\)*\)\. .*/\1/p' "$1/docs/design.md"
}

# missing_sections ROOT LIST: each citation of a section docs/design.md
# does not have, as "file:§N".
missing_sections() {
    design_sections "$1" >"$tmp/sections"
    {
        # Elsewhere: the sections right after the page's name.
        in_files "$1" "$2" -o -I -E \
            'docs/design\.md,? §[0-9]+(\.[0-9]+)*((,| and| or) §[0-9]+(\.[0-9]+)*)*' |
            sed 's/^\([^:]*\):docs\/design\.md,\{0,1\} /\1:/'
        # In the page itself, every section sign.
        (cd "$1" && grep -o -E '§[0-9]+(\.[0-9]+)*' docs/design.md | sed 's/^/docs\/design.md:/')
    } | while IFS= read -r hit; do
        file=${hit%%:*}
        for s in $(echo "${hit#*:}" | grep -o -E '[0-9]+(\.[0-9]+)*'); do
            grep -qxF "$s" "$tmp/sections" || echo "$file:§$s"
        done
    done
}

src=$EVSIM_SRCDIR
list_files "$src" >"$tmp/files"
n=$(wc -l <"$tmp/files")
grep -qxF docs/design.md "$tmp/files" && grep -qxF src/core/sim.h "$tmp/files" \
    && grep -qxF tests/bad-decks/latin-1.deck "$tmp/files" && [ "$n" -gt 200 ]
ok $? "the tree's files are listed ($n of them)" "$(head -5 "$tmp/files")"

design_sections "$src" >"$tmp/have"
[ "$(grep -c -x '[0-9]*' "$tmp/have")" -ge 16 ] && grep -qxF 12.6 "$tmp/have"
ok $? "docs/design.md has its numbered sections" "$(tr '\n' ' ' <"$tmp/have")"

stale_citations "$src" "$tmp/files" >"$tmp/stale"
[ ! -s "$tmp/stale" ]
ok $? "no file cites the old contract from outside the tree" "$(head -20 "$tmp/stale")"

missing_docs "$src" "$tmp/files" >"$tmp/docs"
[ ! -s "$tmp/docs" ]
ok $? "every page of docs/ cited exists" "$(head -20 "$tmp/docs")"

missing_sections "$src" "$tmp/files" >"$tmp/sec"
[ ! -s "$tmp/sec" ]
ok $? "every section of docs/design.md cited exists" "$(head -20 "$tmp/sec")"

# The same checks on a tree with one fault of each kind: they must find it.
bad="$tmp/bad"
mkdir -p "$bad/docs" "$bad/src"
printf '## 1. One\n\n### 1.2. A part\n\nSee §1.2 and §3.\n' >"$bad/docs/design.md"
gone=docs/gone
printf '/* as %s §4 says; %s.md §1, §1.2 and §7.1; %s.md */\n' "$old" docs/design "$gone" \
    >"$bad/src/a.c"
printf 'docs/design.md\nsrc/a.c\n' >"$tmp/badfiles"
stale_citations "$bad" "$tmp/badfiles" >"$tmp/bstale"
[ "$(cut -d: -f1 "$tmp/bstale")" = src/a.c ]
ok $? "a planted citation of the old contract is found" "$(cat "$tmp/bstale")"
missing_docs "$bad" "$tmp/badfiles" >"$tmp/bdocs"
[ "$(cat "$tmp/bdocs")" = "src/a.c:$gone.md" ]
ok $? "a planted citation of a page that does not exist is found" "$(cat "$tmp/bdocs")"
missing_sections "$bad" "$tmp/badfiles" | sort >"$tmp/bsec"
[ "$(tr '\n' ' ' <"$tmp/bsec")" = "docs/design.md:§3 src/a.c:§7.1 " ]
ok $? "planted citations of sections that do not exist are found" "$(cat "$tmp/bsec")"
done_testing
