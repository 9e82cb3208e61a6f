#!/bin/sh
# layers.sh - the layers hold as the code draws them (tools/layers.py): no
# file includes a header of a layer above its own, no module calls one, and
# no headers or modules go round in a cycle; and the check finds each of
# those when one is planted in a small tree of its own.
. "$EVSIM_SRCDIR/tests/tap.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
check="python3 $EVSIM_SRCDIR/tools/layers.py"
build=$(dirname "$EVSIM")

$check "$EVSIM_SRCDIR" "$build" >"$tmp/out" 2>&1
ok $? "evsim's layers: nothing up a layer, no cycle" "$(cat "$tmp/out")"
grep -q ' 0 problems$' "$tmp/out" && grep -q '[1-9][0-9]* modules' "$tmp/out"
ok $? "the check read the build's modules" "$(tail -n 1 "$tmp/out")"

# plant DIR: a tree of the four layers, a file each, that holds.
plant() {
    rm -rf "$1"
    mkdir -p "$1/src/core" "$1/src/app" "$1/src/cmd" "$1/ui"
    printf 'int core_f(void);\n' >"$1/src/core/core.h"
    printf '#include "core.h"\nint core_f(void) { return 1; }\n' >"$1/src/core/core.c"
    printf 'int app_f(void);\n' >"$1/src/app/app.h"
    printf '#include "app.h"\n#include "core.h"\nint app_f(void) { return core_f(); }\n' \
        >"$1/src/app/app.c"
    printf 'int ui_f(void);\n' >"$1/ui/ui.h"
    printf '#include "ui.h"\n#include "app.h"\nint ui_f(void) { return app_f(); }\n' >"$1/ui/ui.c"
    printf '#include "ui.h"\nint main(void) { return ui_f(); }\n' >"$1/src/cmd/main.c"
}

# objects DIR: each file compiled where the build puts its objects.
objects() {
    for c in "$1"/src/core/*.c "$1"/src/app/*.c "$1"/ui/*.c "$1"/src/cmd/*.c; do
        d=$(dirname "$c")
        cc -c -I"$1/src/core" -I"$1/src/app" -I"$1/ui" -I"$1/src/cmd" "$c" \
            -o "$d/lib_a-$(basename "$c" .c).o" || return 1
    done
}

plant "$tmp/good"
objects "$tmp/good" && $check "$tmp/good" "$tmp/good" >"$tmp/out" 2>&1
ok $? "a tree that holds passes" "$(cat "$tmp/out")"

plant "$tmp/up"
printf '#include "ui.h"\nint core_f(void) { return 1; }\n' >"$tmp/up/src/core/core.c"
objects "$tmp/up"
$check "$tmp/up" "$tmp/up" >"$tmp/out" 2>&1
[ $? -eq 1 ] && grep -q '^up: src/core/core.c includes ui/ui.h' "$tmp/out"
ok $? "an include up a layer is found" "$(cat "$tmp/out")"

plant "$tmp/call"
printf '#include "core.h"\nint ui_f(void);\nint core_f(void) { return ui_f(); }\n' \
    >"$tmp/call/src/core/core.c"
objects "$tmp/call"
$check "$tmp/call" "$tmp/call" >"$tmp/out" 2>&1
[ $? -eq 1 ] && grep -q '^up: core/core calls ui/ui (ui_f)' "$tmp/out"
ok $? "a call up a layer is found" "$(cat "$tmp/out")"

plant "$tmp/round"
printf '#pragma once\n#include "other.h"\nint app_f(void);\n' >"$tmp/round/src/app/app.h"
printf '#pragma once\n#include "app.h"\nint app_g(void);\n' >"$tmp/round/src/app/other.h"
printf '#include "app.h"\nint app_f(void) { return app_g(); }\n' >"$tmp/round/src/app/app.c"
printf '#include "other.h"\nint app_g(void) { return app_f(); }\n' >"$tmp/round/src/app/other.c"
objects "$tmp/round"
$check "$tmp/round" "$tmp/round" >"$tmp/out" 2>&1
[ $? -eq 1 ] && grep -q '^link cycle: app/app, app/other' "$tmp/out" \
    && grep -q '^include cycle: src/app/app.h -> src/app/other.h' "$tmp/out"
ok $? "a cycle of modules and one of headers are found" "$(cat "$tmp/out")"

done_testing
