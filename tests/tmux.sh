# tmux.sh - driving evsim in tmux for the shell tests (sourced, after tap.sh
# and with $tmp made): a server of its own for each session, the screen read
# back, keys sent, and waiting for what the screen should show.
#   new_server    the next server (no race with the last one's exit)
#   tm ARGS       tmux on the current server
#   screen        the pane's text;  keys KEYS...  send them
#   wait_for RE   until the screen matches (grep -E), 20 s at most; the
#                 screen it matched is in $tmp/screen
#   dash_pid      the process the pane's shell runs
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
wait_for() {
    i=0
    while [ $i -lt 200 ]; do
        screen >"$tmp/screen"
        grep -q -E -- "$1" "$tmp/screen" && return 0
        sleep 0.1
        i=$((i + 1))
    done
    return 1
}
dash_pid() { pgrep -P "$(tm display-message -p -t t '#{pane_pid}')" | head -1; }
