# tmux.sh - driving evsim in tmux for the shell tests (sourced, after tap.sh
# and with $tmp made): a server of its own for each session, the screen read
# back, keys sent, and waiting for what the screen should show.
#   new_server    the next server (no race with the last one's exit)
#   tm ARGS       tmux on the current server
#   screen        the pane's text;  keys KEYS...  send them
#   wait_for RE...  until one capture of the screen matches every RE
#                 (grep -E), 20 s at most; that capture is in $tmp/screen.
#                 A frame reaches the pane in pieces (the pty hands tmux a
#                 few kilobytes at a time), so what one frame draws is
#                 asked of one capture, never matched once and grepped after.
#   wait_gone RE  until a capture no longer matches RE (a box closed), 20 s
#                 at most; that capture is in $tmp/screen
#   poll CMD...   until CMD succeeds, tried every 0.1 s, 20 s at most
#   dash_pid      the process the pane's shell runs
#   need_tmux     a failing test and the end, where there is no tmux
#   start SIZE CMD  a fresh session running CMD, reporting its end
#
# The script's own greps read UTF-8 (each drive gets its own LANG), and the
# journals and history of its drives stay in $tmp/data, not in the user's.
LC_ALL=C.UTF-8
export LC_ALL
XDG_DATA_HOME="$tmp/data"
export XDG_DATA_HOME
tmux_runs=0
tmux_base="evsim-$(basename "$0" .sh)-$$"
sock="$tmux_base-0"
tm() { tmux -L "$sock" -f /dev/null "$@"; }
new_server() {
    tm kill-server 2>/dev/null
    tmux_runs=$((tmux_runs + 1))
    sock="$tmux_base-$tmux_runs"
}
# The servers go, and the sockets they leave.
trap 'tm kill-server 2>/dev/null; rm -rf "$tmp"; rm -f "${TMUX_TMPDIR:-/tmp}/tmux-$(id -u)/$tmux_base"-*' EXIT
screen() { tm capture-pane -p -t t; }
keys() { tm send-keys -t t "$@"; }
poll() {
    poll_i=0
    while [ $poll_i -lt 200 ]; do
        "$@" && return 0
        sleep 0.1
        poll_i=$((poll_i + 1))
    done
    return 1
}
wait_for() { poll capture_has "$@"; }
wait_gone() { poll capture_lacks "$1"; }
# A capture into $tmp/screen: does it match every RE given?  Does it lack RE?
capture_has() {
    screen >"$tmp/screen"
    for wf_re in "$@"; do
        grep -q -E -- "$wf_re" "$tmp/screen" || return 1
    done
}
capture_lacks() {
    screen >"$tmp/screen"
    ! grep -q -E -- "$1" "$tmp/screen"
}
dash_pid() { pgrep -P "$(tm display-message -p -t t '#{pane_pid}')" | head -1; }

# need_tmux: without tmux, one failing test that says so, and the end.
need_tmux() {
    command -v tmux >/dev/null 2>&1 && return 0
    ok 1 "tmux is needed to test the dashboard (apt-get install tmux)"
    done_testing
    exit
}

# start COLSxROWS COMMAND...: a fresh session running COMMAND in a shell,
# which then reports the exit status and the terminal's modes.  The shell
# ignores SIGINT so that it outlives a Ctrl-C to report on it.  Each drive
# has a data directory of its own (journals, history) unless DATA names one;
# LANG is C.UTF-8 unless DASH_LANG says otherwise.
start() {
    size=$1
    shift
    new_server
    tm new-session -d -s t -x "${size%x*}" -y "${size#*x}" \
        "trap '' INT; unset LC_ALL; LANG=${DASH_LANG:-C.UTF-8}; export LANG; XDG_DATA_HOME=${DATA:-$tmp/data$tmux_runs}; export XDG_DATA_HOME; cd $tmp; $*; echo EXIT=\$?; stty -a | tr ' ;' '\\n\\n' | grep -E '^-?(icanon|echo)\$' | tr '\\n' ' '; echo MODES; sleep 600"
}
