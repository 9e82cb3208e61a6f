#!/bin/sh
# valgrind.sh [EVSIM] - evsim under valgrind's memcheck: batch commands (a
# run of each shipped deck, a controller's run, a recording's replay, the
# comparison, a design) and a scripted dashboard session in tmux (a drive
# handed over, saved, replayed, quit).  Each must report no errors and no
# leaks; prints a line for each and exits 1 if any did.  Run from the
# source tree after building: tools/valgrind.sh ./evsim
E=${1:-./evsim}
tmp=$(mktemp -d)
trap 'tmux -L evsim-vg kill-server 2>/dev/null; rm -rf "$tmp"' EXIT
XDG_DATA_HOME=$tmp/data
export XDG_DATA_HOME
bad=0
VG="valgrind --leak-check=full --show-leak-kinds=definite,indirect --errors-for-leak-kinds=definite,indirect --error-exitcode=99 --track-origins=yes"

check() {
    name=$1
    shift
    $VG "$@" >"$tmp/out" 2>"$tmp/vg"
    rc=$?
    if [ "$rc" -eq 99 ] || grep -q 'Invalid \|uninitialised\|definitely lost: [1-9]' "$tmp/vg"; then
        echo "FAIL $name"
        grep -A12 -m3 'Invalid \|uninitialised\|definitely lost' "$tmp/vg" | head -40
        bad=1
    else
        echo "ok   $name: $(grep -o 'ERROR SUMMARY: [0-9]* errors' "$tmp/vg"), $(grep -o 'in use at exit: [0-9,]* bytes' "$tmp/vg")"
    fi
}

for deck in decks/testbed.deck decks/testbed-chopper.deck decks/shunt-chopper-cvt.deck decks/testbed.card; do
    check "run $deck" "$E" run "$deck" --summary
    check "run $deck --compat 1983" "$E" run "$deck" --compat 1983 --summary
done
check "run --controller micro:3" "$E" run --controller micro:3 --summary
check "run --controller lqr:8" "$E" run --controller lqr:8 --summary
check "run --controller lua:decks/pi-speed.lua" "$E" run --schedule j227a-c --controller lua:decks/pi-speed.lua --summary
check "run --record" "$E" run --controller operator --record "$tmp/r.evrec" --summary
check "replay --batch" "$E" replay --batch "$tmp/r.evrec" --summary
check "run --repeat until-empty" "$E" run --schedule cruise:88 --repeat until-empty --summary
check "design" "$E" run decks/testbed-design.deck --summary
check "compare" "$E" compare
check "history" "$E" history

# The dashboard, scripted in tmux: the report of the run is valgrind's.
if command -v tmux >/dev/null 2>&1; then
    tmux -L evsim-vg -f /dev/null new-session -d -s t -x 100 -y 30 \
        "cd $tmp && LANG=C.UTF-8 XDG_DATA_HOME=$XDG_DATA_HOME $VG --log-file=$tmp/vg-dash $(cd "$(dirname "$E")" && pwd)/$(basename "$E") --schedule j227a-b --paused; echo EXIT=\$? >$tmp/dash-exit; sleep 60"
    sleep 8
    for k in 9 '>' '>' c '>' '>' l '>' '>' o '>' m '>' h x '?' x p; do
        tmux -L evsim-vg send-keys -t t "$k"
        sleep 0.5
    done
    sleep 20
    tmux -L evsim-vg send-keys -t t s
    sleep 3
    tmux -L evsim-vg send-keys -t t q
    sleep 2
    tmux -L evsim-vg send-keys -t t y
    i=0
    while [ ! -s "$tmp/dash-exit" ] && [ $i -lt 120 ]; do sleep 1; i=$((i + 1)); done
    if grep -q 'EXIT=99' "$tmp/dash-exit" 2>/dev/null \
        || grep -q 'Invalid \|uninitialised\|definitely lost: [1-9]' "$tmp/vg-dash"; then
        echo "FAIL the dashboard, scripted"
        grep -A12 -m3 'Invalid \|uninitialised\|definitely lost' "$tmp/vg-dash" | head -40
        bad=1
    else
        echo "ok   the dashboard, scripted: $(grep -o 'ERROR SUMMARY: [0-9]* errors' "$tmp/vg-dash"), $(cat "$tmp/dash-exit" 2>/dev/null)"
    fi
fi
exit $bad
