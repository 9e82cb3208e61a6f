#!/bin/sh
# dashboard_watch.sh - any run watched in the dashboard: a recording `evsim
# run --record` made (the schedule followed, one of the core's controllers
# on the stage the run asked for, a controller of the user's own) plays as a
# drive does, named, seekable, its whole drive with w, increment for
# increment the run's; it races as a ghost too.  And a controller of the
# user's own that fails mid-drive: the drive stops there, the accelerator
# off, its whole message in a box, and a key takes the wheel.
. "$EVSIM_SRCDIR/tests/tap.sh"
tmp=$(mktemp -d)
. "$EVSIM_SRCDIR/tests/tmux.sh"

need_tmux

E="$EVSIM"
cp "$EVSIM_SRCDIR/decks/pi-speed.lua" "$tmp/pi.lua"
(
    cd "$tmp" || exit 1
    "$E" run --schedule j227a-b --no-history --record schedule.rec &&
        "$E" run --schedule j227a-b --no-history --controller micro:2 --record micro.rec &&
        "$E" run --schedule j227a-b --no-history --controller lqr:8 --states 6 --record lqr.rec &&
        "$E" run --schedule j227a-b --no-history --controller lua:pi.lua --record lua.rec
) >"$tmp/runs" 2>&1
ok $? "four runs recorded" "$(tail -5 "$tmp/runs")"

# Each plays in the dashboard, its driver named from t = 0, to its end,
# where it says it is the run's drive; seeks back and forth; w shows it
# whole, who drove it under the picture.
for run in "schedule schedule" "micro micro 2" "lqr LQR case 8" "lua lua pi.lua"; do
    file=${run%% *}.rec
    who=${run#* }
    start 100x30 "$E replay --paused $file"
    wait_for "driver: $who " 't 0\.0 s' 'replaying'
    ok $? "$file: a run's recording plays in the dashboard, $who at the wheel" "$(screen)"
    keys End
    wait_for 't 72\.0 s' 'The schedule is done' 'the replay is its recording.s drive, increment for'
    ok $? "$file: End plays it to its end, the run's drive increment for increment" "$(screen)"
    keys PPage
    wait_for 't 12\.0 s' "driver: $who "
    ok $? "$file: PgUp goes back a minute" "$(screen)"
    keys t 3 0 Enter
    wait_for 't 30\.0 s'
    ok $? "$file: t and a typed time go there" "$(screen)"
    keys w
    wait_for 'The recording: the whole drive, the replay at 30\.0 s' "^who  *$who"
    ok $? "$file: w shows the whole run, who drove it beneath" "$(screen)"
    keys w q
    wait_for 'EXIT=0'
    ok $? "$file: q quits at once (a replay has nothing to lose)" "$(screen)"
done

# The LQR ran on six states: the replay's stage is the run's, not the
# 8-bit stage the LQR takes in a drive.
start 100x30 "$E replay --paused lqr.rec"
wait_for 'driver: LQR case 8' && keys '>' && wait_for 't 1\.0 s' 'stage +6 states'
ok $? "a run's replay keeps the stage the run asked for (--states 6)" "$(screen)"
keys q

# A run races as a ghost.
start 100x30 "$E --paused --schedule j227a-b --ghost micro.rec"
wait_for 'racing micro\.rec' 'ghost'
ok $? "a run's recording races as a ghost" "$(screen)"
keys q

# --batch stays: the report, the run's drive.
"$E" replay --batch --summary "$tmp/micro.rec" >"$tmp/batch" 2>&1
rc=$?
[ $rc -eq 0 ] && ! grep -q 'no longer reproduces' "$tmp/batch"
ok $? "replay --batch still plays a run's recording for its report" "rc $rc" "$(tail -3 "$tmp/batch")"

# --- A Lua controller that fails at 100 s, with a message longer than a
# status line. ---
cat >"$tmp/fails.lua" <<'LUA'
function control(s)
  local e = s.schedule_at(s.t + 1) - s.speed_kmh
  if s.t > 100 then
    error("the speed estimator lost its lock on the wheel-speed sensor after the hill, " ..
          "and the gain schedule has no entry for this state of charge, so it stops here")
  end
  return math.max(0, math.min(1, 0.15 * e + 0.3)), 0
end
LUA
for size in 80x24 120x40; do
    start $size "$E --controller lua:fails.lua --rate 64"
    wait_for 'your controller failed: you have the wheel' 'Any key takes the wheel'
    ok $? "$size: a controller that fails at 100 s: a box says so" "$(screen)"
    # Every word of the message, the box's lines joined.
    sed -n 's/^.*│ \(.*[^ ]\) *│.*$/\1/p' "$tmp/screen" | tr '\n' ' ' >"$tmp/said"
    grep -q 'fails.lua:4: the speed estimator lost its lock on the wheel-speed sensor after the hill, and the gain schedule has no entry for this state of charge, so it stops here (at t = 100.125 s)' "$tmp/said"
    ok $? "$size: the whole message, wrapped at its spaces" "$(cat "$tmp/said")" "$(screen)"
    t1=$(sed -n 's/.* t \([0-9.]*\) s *$/\1/p' "$tmp/screen" | head -1)
    sleep 0.5
    t2=$(screen | sed -n 's/.* t \([0-9.]*\) s *$/\1/p' | head -1)
    [ -n "$t1" ] && [ "$t1" = "$t2" ] && awk -v t="$t1" 'BEGIN { exit !(t >= 100.1 && t < 100.5) }'
    ok $? "$size: the drive stops where it failed and waits (t $t1, then $t2)" "$(screen)"
    keys x
    wait_for 'driver: you ' 'pedal .* 0 of 5' 'the accelerator off' \
        && ! grep -q 'your controller failed' "$tmp/screen"
    ok $? "$size: a key takes the wheel, the accelerator off" "$(screen)"
    wait_for 't 1[1-9][0-9]\.[0-9] s'
    ok $? "$size: and the drive goes on" "$(screen)"
    keys q y
done

# A controller that cannot start: the box from the first frame, the drive
# waiting at t = 0, and a key gives the wheel to you.
printf 'function control(s)\n  return 1 +\nend\n' >"$tmp/bad.lua"
start 100x30 "$E --controller lua:bad.lua"
wait_for 'your controller failed' 'bad\.lua:3:' 't 0\.0 s' 'driver: you '
ok $? "a controller that cannot start: its message in a box, the drive waiting" "$(screen)"
keys x
wait_for 't [1-9][0-9.]* s' 'driver: you ' && ! grep -q 'your controller failed' "$tmp/screen"
ok $? "a key: you drive" "$(screen)"
keys q y

done_testing
