#!/bin/sh
# history_faults.sh - the history as a user meets it when something is wrong
# with it: where its directory should be there is a file; the user may read
# it but not write it; another evsim holds it; the disk is full.  A run that
# cannot be kept still succeeds, and says why it was not kept; a run that
# finds it held is pending, and kept by the next.
. "$EVSIM_SRCDIR/tests/tap.sh"
tmp=$(mktemp -d)
holder=""
# A place a user other than root may use too (see as_user).
user=$(mktemp -d "${TMPDIR:-/tmp}/evsim-user.XXXXXX")
trap '[ -z "$holder" ] || kill "$holder" 2>/dev/null; chmod -R u+w "$user"; rm -rf "$tmp" "$user"' \
    EXIT

# The runs `evsim history` lists for the data directory $1.
runs() {
    XDG_DATA_HOME=$1 "$EVSIM" history 2>&1 | grep -c '^ *[0-9][0-9]* '
}

# as_user CMD...: CMD as a user whom file permissions bind.  Root writes
# whatever they say, so root runs it as nobody, who owns $user and its copy
# of evsim (the build tree may be closed to nobody).
chmod 755 "$user"
cp "$EVSIM" "$user/evsim"
[ "$(id -u)" -ne 0 ] || chown -R 65534:65534 "$user"
as_user() {
    if [ "$(id -u)" -eq 0 ]; then
        setpriv --reuid=65534 --regid=65534 --clear-groups "$@"
    else
        "$@"
    fi
}

# by_permission TARGET CMD...: CMD as that user, with TARGET (a file or a
# directory) chmod a-w for its time.
by_permission() {
    target=$1
    shift
    chmod a-w "$target"
    as_user "$@"
    ro_rc=$?
    chmod u+w "$target"
    return $ro_rc
}

# on_read_only_fs TARGET CMD...: CMD with TARGET a read-only bind mount of
# itself, in a mount namespace of the command's own that goes with it (and
# a user namespace too, for anyone but root).
on_read_only_fs() {
    target=$1
    shift
    ns=-m
    [ "$(id -u)" -eq 0 ] || ns=-rm
    unshare $ns sh -c 'mount --bind "$0" "$0" && mount -o remount,bind,ro "$0" && exec "$@"' \
        "$target" "$@"
}

# hold DB: a process holding DB's write lock, as another evsim keeping a
# run does, until it is killed; its pid in $holder once it holds the lock.
hold() {
    python3 -c 'import sqlite3, sys, time
c = sqlite3.connect(sys.argv[1], isolation_level=None)
c.execute("BEGIN IMMEDIATE")
print("held", flush=True)
time.sleep(120)' "$1" >"$tmp/held" 2>&1 &
    holder=$!
    for i in $(seq 100); do
        grep -q held "$tmp/held" && return 0
        sleep 0.1
    done
    return 1
}

release() {
    kill "$holder"
    wait "$holder" 2>/dev/null
    holder=""
}

# Milliseconds since the epoch.
ms() {
    echo $(($(date +%s%N) / 1000000))
}

# --- evsim's data directory is a file. ---
mkdir -p "$tmp/filed" && echo "not a directory" >"$tmp/filed/evsim"
XDG_DATA_HOME="$tmp/filed" "$EVSIM" run --json >"$tmp/out" 2>"$tmp/err"
rc=$?
[ "$rc" -eq 0 ] && grep -q '"distance_km"' "$tmp/out" \
    && grep -q "evsim: the run is not kept in the history: .*$tmp/filed/evsim is a file, not a directory" \
        "$tmp/err"
ok $? "a file where the data directory goes: the run succeeds and names the file" "rc $rc" \
    "$(cat "$tmp/err")"
XDG_DATA_HOME="$tmp/filed" "$EVSIM" history >"$tmp/out" 2>"$tmp/err"
rc=$?
[ "$rc" -eq 1 ] && [ "$(cat "$tmp/filed/evsim")" = "not a directory" ] \
    && grep -q "$tmp/filed/evsim is a file, not a directory: evsim keeps its history" "$tmp/err"
ok $? "... and evsim history says what it expected there, leaving the file be" "rc $rc" \
    "$(cat "$tmp/err")"

# --- A history the user may read but not write. ---
for way in by_permission on_read_only_fs; do
    data="$user/$way"
    as_user env XDG_DATA_HOME="$data" "$user/evsim" run --json >/dev/null 2>&1
    for target in "$data/evsim" "$data/evsim/history.sqlite"; do
        what="$([ -d "$target" ] && echo "its directory" || echo "the file") read-only ($way)"
        $way "$target" env XDG_DATA_HOME="$data" "$user/evsim" history >"$tmp/out" 2>"$tmp/err"
        rc=$?
        [ "$rc" -eq 0 ] && [ "$(grep -c '^ *1 .* udds .* schedule ' "$tmp/out")" -eq 1 ] \
            && [ ! -s "$tmp/err" ]
        ok $? "$what: evsim history lists the runs kept" "rc $rc" "$(cat "$tmp/out" "$tmp/err")"
        $way "$target" env XDG_DATA_HOME="$data" "$user/evsim" run --json >"$tmp/out" 2>"$tmp/err"
        rc=$?
        kept=$(as_user env XDG_DATA_HOME="$data" "$user/evsim" history | grep -c '^ *[0-9]')
        [ "$rc" -eq 0 ] && grep -q '"distance_km"' "$tmp/out" && [ "$kept" -eq 1 ] \
            && grep -q "^evsim: the run is not kept in the history: $data/evsim/history.sqlite is read-only" \
                "$tmp/err"
        ok $? "$what: the run succeeds and says plainly why it is not kept" "rc $rc" \
            "$(cat "$tmp/err")"
    done
done

# --- Another evsim holds the history. ---
busy="$tmp/busy"
t0=$(ms)
XDG_DATA_HOME="$busy" "$EVSIM" run --json >/dev/null 2>&1
free=$(($(ms) - t0))
hold "$busy/evsim/history.sqlite"
ok $? "a process holds the history's write lock" "$(cat "$tmp/held")"
t0=$(ms)
XDG_DATA_HOME="$busy" "$EVSIM" history >"$tmp/out" 2>"$tmp/err"
rc=$?
took=$(($(ms) - t0))
# The holder keeps the lock 120 s; the checks catch a wait for it, with room
# for a loaded machine and the sanitizers' start-up.  (test_history holds a
# reader to no wait at all for the writer, and a pending run to 3 s.)
[ "$rc" -eq 0 ] && [ "$(grep -c '^ *1 .* udds ' "$tmp/out")" -eq 1 ] && [ "$took" -lt 5000 ]
ok $? "evsim history lists the runs at once while another evsim writes (${took} ms)" "rc $rc" \
    "$(cat "$tmp/out" "$tmp/err")"

t0=$(ms)
XDG_DATA_HOME="$busy" "$EVSIM" run --json >"$tmp/out" 2>"$tmp/err"
rc=$?
took=$(($(ms) - t0))
pending=$(ls "$busy/evsim/pending" 2>/dev/null | grep -c '^history\.sqlite-.*\.run$')
[ "$rc" -eq 0 ] && grep -q '"distance_km"' "$tmp/out" && [ "$pending" -eq 1 ] \
    && grep -q "^evsim: $busy/evsim/history.sqlite is busy (another evsim is writing it): the run is pending in $busy/evsim/pending/history.sqlite-" \
        "$tmp/err"
ok $? "a run while another evsim writes succeeds, and says it is pending" \
    "rc $rc, $pending pending" \
    "$(cat "$tmp/err")"
[ $((took - free)) -lt 5000 ]
ok $? "... without waiting for the other (${took} ms, ${free} ms with the history free)"
XDG_DATA_HOME="$busy" "$EVSIM" history >"$tmp/out" 2>"$tmp/err"
[ "$(grep -c '^ *[0-9][0-9]* ' "$tmp/out")" -eq 1 ] \
    && grep -q "^evsim: 1 more run is pending, kept when an evsim next keeps a run" "$tmp/err"
ok $? "evsim history says a run is pending" "$(cat "$tmp/out" "$tmp/err")"
release

XDG_DATA_HOME="$busy" "$EVSIM" run --json >/dev/null 2>"$tmp/err"
rc=$?
pending=$(ls "$busy/evsim/pending" | grep -c '\.run$')
[ "$rc" -eq 0 ] && [ ! -s "$tmp/err" ] && [ "$(runs "$busy")" -eq 3 ] && [ "$pending" -eq 0 ]
ok $? "the next run, the history free, keeps the pending run and its own" \
    "rc $rc, $pending pending" \
    "$(cat "$tmp/err")" "$(XDG_DATA_HOME="$busy" "$EVSIM" history --wide 2>&1)"

# --- The disk is full. ---
# A small file system of the test's own, a run kept on it, then filled up.
full="$tmp/full"
mkdir "$full"
on_small_fs "$full" 512k '
    XDG_DATA_HOME="$0" "$EVSIM" run --json >/dev/null 2>&1
    dd if=/dev/zero of="$0/filler" bs=4k 2>/dev/null
    XDG_DATA_HOME="$0" "$EVSIM" run --json >"$1/full.out" 2>"$1/full.err"
    echo $? >"$1/full.rc"
    XDG_DATA_HOME="$0" "$EVSIM" history >"$1/fullh.out" 2>"$1/fullh.err"
    echo $? >"$1/fullh.rc"' "$tmp" 2>"$tmp/ns.err"
[ "$(cat "$tmp/full.rc" 2>/dev/null)" = 0 ] && grep -q '"distance_km"' "$tmp/full.out" \
    && grep -q "^evsim: the run is not kept in the history: $full/evsim/history.sqlite: .*: the disk is full" \
        "$tmp/full.err"
ok $? "a full disk: the run succeeds and says it is not kept because the disk is full" \
    "$(cat "$tmp/ns.err" "$tmp/full.rc" "$tmp/full.err" 2>&1)"
[ "$(cat "$tmp/fullh.rc" 2>/dev/null)" = 0 ] \
    && [ "$(grep -c '^ *1 .* udds ' "$tmp/fullh.out")" -eq 1 ]
ok $? "... and evsim history still lists the run kept before" \
    "$(cat "$tmp/fullh.rc" "$tmp/fullh.out" "$tmp/fullh.err" 2>&1)"

done_testing
