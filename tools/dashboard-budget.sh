#!/bin/sh
# dashboard-budget.sh EVSIM [SECONDS] - the dashboard's budget as a user
# meets it, in tmux at 120x40: CPU and frame rate at 1x over SECONDS (60)
# with the microcomputer driving, then a whole FUDS at the fastest rate.
# Prints the dashboard's own --stats lines.  Not a test: the figures depend
# on the machine.
evsim=${1:?usage: dashboard-budget.sh EVSIM [SECONDS]}
secs=${2:-60}
tmp=$(mktemp -d)
sock="evsim-budget-$$"
tm() { tmux -L "$sock" -f /dev/null "$@"; }
# Its own data directory: the drives' journals and history are not the user's.
XDG_DATA_HOME="$tmp/data"
export XDG_DATA_HOME
trap 'tm kill-server 2>/dev/null; rm -rf "$tmp"; rm -f "${TMUX_TMPDIR:-/tmp}/tmux-$(id -u)/evsim-budget-$$"-*' EXIT

runs=0
run() {
    # A server of its own each time: no race with the last one's exit.
    runs=$((runs + 1))
    sock="evsim-budget-$$-$runs"
    tm new-session -d -s b -x 120 -y 40 "LANG=C.UTF-8 $evsim --stats $* 2>$tmp/stats; sleep 600"
}
finish() {
    tm send-keys -t b q
    sleep 0.5
    tm send-keys -t b y
    i=0
    while [ ! -s "$tmp/stats" ] && [ $i -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
    cat "$tmp/stats"
    tm kill-server
    rm -f "$tmp/stats"
}

echo "1x, microcomputer type 3 driving, ${secs} s:"
run --controller micro:3
sleep "$secs"
finish
echo "1x, you at the pedal (keys pressed every 2 s), ${secs} s:"
run
n=0
while [ $n -lt $((secs / 2)) ]; do
    tm send-keys -t b k
    sleep 2
    n=$((n + 1))
done
finish
echo "the fastest rate, microcomputer type 3, the whole FUDS:"
run --controller micro:3 --rate max
i=0
while ! tm capture-pane -p -t b | grep -q 'The schedule is done' && [ $i -lt 300 ]; do
    sleep 0.1
    i=$((i + 1))
done
finish
