#!/bin/sh
# dashboard.sh - the dashboard driven as a user drives it: the real binary in
# tmux, keys sent, the screen read back.  Nothing waits on a guess: a drive
# started --paused moves only when '.' (an increment) or '>' (a second) is
# pressed, and every check waits for the screen to show what it expects.
. "$EVSIM_SRCDIR/tests/tap.sh"
tmp=$(mktemp -d)
. "$EVSIM_SRCDIR/tests/tmux.sh"

need_tmux

# Does the screen (on stdin) hold Braille cells (U+2800-28FF)?
has_braille() { LC_ALL=C grep -q "$(printf '\342')[$(printf '\240-\243')]"; }
# Or block elements (U+2580-259F) or the present-moment triangle (U+25B2)?
has_blocks() { LC_ALL=C grep -q "$(printf '\342\226')"; }

# Is an annunciator lit?  Its label is always shown; lit, it is drawn on
# yellow (or red, an alarm), so the colour just before it says.
lit() {
    tm capture-pane -e -p -t t >"$tmp/attrs"
    grep -o "$(printf '\033')\\[[0-9;]*m[^$(printf '\033')]*$1" "$tmp/attrs" \
        | grep -Eq '[[;](4[13]|48;5;(136|160))[;m]'
}
# Out: the label there, not lit.
unlit() { ! lit "$1" && grep -q -- "$1" "$tmp/attrs"; }
# Until it is lit, or out (a frame arrives in pieces), 20 s at most.
wait_lit() { poll lit "$1"; }
wait_unlit() { poll unlit "$1"; }

# The value after a gauge's label: "speed     35.3 km/h" -> 35.3.
gauge() { screen | sed -n "s/.* $1  *\\([-+]*[0-9][0-9.]*\\).*/\\1/p" | head -1; }

E="$EVSIM"

# --- It opens on the reference deck: trace, gauges, battery bar. ---
start 100x30 "$E"
wait_for 'armature' 'testbed\.deck \(built in\)' 'FUDS' 'km/h' 'schedule' 'battery  █' \
    'driver: you' '100 % left' ' s$' && has_braille <"$tmp/screen"
ok $? "evsim alone opens the dashboard on the reference deck: trace, gauges, battery bar" "$(screen)"
wait_for 't [1-9][0-9.]* s'
ok $? "at 1x the drive runs with the wall clock" "$(screen)"
keys q
wait_for 'Quit\?  s saves first, y quits without saving, any other key goes back' && keys y && wait_for 'MODES' && grep -q 'EXIT=0' "$tmp/screen" \
    && grep -q 'icanon echo MODES' "$tmp/screen"
ok $? "q asks before losing a drive, y quits, and the terminal is sane afterwards" "$(screen)"

# --- The stage's current limit: a full pedal from rest starts on step 1. ---
start 100x30 "$E --paused"
wait_for 't 0.0 s' && ! lit 'CURRENT LIMIT' && keys 9 && wait_for 'pedal .* 5 of 5' && keys .
wait_for 't 0.1 s' 'step .* 1 of 5' 'armature .* [0-9]+/400 A' \
    && a=$(sed -n 's/.*armature .* \([0-9][0-9]*\)\/400 A.*/\1/p' "$tmp/screen") \
    && [ -n "$a" ] && [ "$a" -le 400 ] && wait_lit 'CURRENT LIMIT'
ok $? "a full pedal from rest starts on step 1 within the motor's 400 A ($a A), CURRENT LIMIT lit" \
    "$(cat "$tmp/attrs")"
# Lit is a true black on amber, never bold black (a grey in xterm).
grep -o "\\($(printf '\033')\\[[0-9;]*m\\)\\+ CURRENT LIMIT" "$tmp/attrs" >"$tmp/lit"
grep -Eq '38;5;16[;m]' "$tmp/lit" && grep -Eq '48;5;136[;m]' "$tmp/lit" \
    && ! grep -Eq '\[(1|[0-9;]*;1)[;m]' "$tmp/lit"
ok $? "a lit annunciator is a true black on its colour, not bold" "$(cat -v "$tmp/lit")"
keys '>' '>'
wait_for 't 2.1 s' 'step .* 5 of 5' 'armature .* [0-9]+/400 A' \
    && a=$(sed -n 's/.*armature .* \([0-9][0-9]*\)\/400 A.*/\1/p' "$tmp/screen") \
    && [ -n "$a" ] && [ "$a" -le 400 ] && wait_unlit 'CURRENT LIMIT'
ok $? "as the car gathers speed the stage lets the pedal's step in ($a A), CURRENT LIMIT out" \
    "$(cat "$tmp/attrs")"
keys q y

# --- Stepping while paused, the accelerator, the brake. ---
start 100x30 "$E --paused"
wait_for 'PAUSED' && wait_for 't 0.0 s'
ok $? "--paused opens paused at t = 0" "$(screen)"
keys .
wait_for 't 0.1 s'
ok $? "'.' steps one increment (1/8 s)" "$(screen)"
keys '>'
wait_for 't 1.1 s'
ok $? "'>' steps one second" "$(screen)"
keys k k k
wait_for 'pedal .* 3 of 5'
ok $? "Up/k moves the accelerator a notch at a time" "$(screen)"
for i in 1 2 3 4 5 6; do keys '>'; done
wait_for 't 7.1 s'
v=$(gauge speed)
awk -v v="$v" 'BEGIN { exit !(v > 5) }'
ok $? "pressing the accelerator raises the speed ($v km/h after 6 s)" "$(screen)"
keys j j j j
wait_for 'brake .* 25 %'
ok $? "Down past off goes onto the brake" "$(screen)"
for i in 1 2 3; do keys '>'; done
wait_for 't 10.1 s'
v2=$(gauge speed)
awk -v a="$v" -v b="$v2" 'BEGIN { exit !(b < a) }'
ok $? "the brake slows the car ($v -> $v2 km/h)" "$(screen)"
keys 9
wait_for 'pedal .* 5 of 5'
ok $? "a digit sets the accelerator straight away (9: full), off the brake" "$(screen)"

# --- Handing over: the microcomputer, the LQR, and back. ---
keys c
wait_for 'driver: micro 1' && wait_for 'stage +3 states'
ok $? "c hands the wheel to the microcomputer, type 1 on its 3 states" "$(screen)"
keys c
wait_for 'driver: micro 2' && wait_for 'stage +6 states'
ok $? "c again: type 2 on 6 states" "$(screen)"
for i in $(seq 1 50); do keys '>'; done
wait_for 't 60.1 s'
sp=$(gauge speed)
sc=$(gauge schedule)
awk -v a="$sp" -v b="$sc" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d < 6 && b > 10) }'
ok $? "the microcomputer follows the schedule ($sp km/h against $sc)" "$(screen)"
keys l
wait_for 'driver: LQR case 1' && wait_for 'stage +256 states'
ok $? "l hands the wheel to the LQR, case 1 on the 8-bit stage" "$(screen)"
keys l
wait_for 'driver: LQR case 3'
ok $? "l again: case 3" "$(screen)"
for i in $(seq 1 40); do keys '>'; done
wait_for 't 100.1 s'
sp=$(gauge speed)
sc=$(gauge schedule)
awk -v a="$sp" -v b="$sc" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d < 6) }'
ok $? "the LQR follows the schedule ($sp km/h against $sc)" "$(screen)"
before=$(gauge speed)
keys m
wait_for 'driver: you' && wait_for 'stage +deck, 5 steps'
keys .
wait_for 't 100.2 s'
after=$(gauge speed)
awk -v a="$before" -v b="$after" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d < 2) }'
ok $? "m takes the wheel back without a jump in speed ($before -> $after km/h)" "$(screen)"
keys k
wait_for 'pedal .* [1-5] of 5'
ok $? "and the pedal answers again" "$(screen)"

# --- Help, rate, redraw. ---
keys '?'
wait_for 'LQR regulator drives' 'Ctrl-L' && keys NPage && wait_for 'hand throttle'
ok $? "? shows the help with every key and, scrolled, the pedal's feel" "$(screen)"
keys x
wait_for 'Up/Down pedal'
ok $? "any key closes the help" "$(screen)"
keys +
wait_for 'rate 2×' && wait_for '2× PAUSED'
ok $? "+ raises the rate" "$(screen)"
keys - -
wait_for '½×'
ok $? "- lowers it" "$(screen)"
keys C-l
wait_for 'armature'
ok $? "Ctrl-L redraws" "$(screen)"

# --- Resizing. ---
tm resize-window -t t -x 60 -y 20
wait_for 'terminal too small \(have 60×20, need 80×24\)'
ok $? "at 60x20 the dashboard says the terminal is too small" "$(screen)"
tm resize-window -t t -x 100 -y 30
wait_for 'armature' 'driver: you' 'battery'
ok $? "back at 100x30 the layout is restored" "$(screen)"
tm resize-window -t t -x 80 -y 24
wait_for 'armature' 'OUT OF BAND' 'time '
ok $? "at 80x24 everything still fits" "$(screen)"
tm resize-window -t t -x 200 -y 60
# The trace's rows and the gauges, asked of one capture (a 200x60 frame is
# tens of kilobytes, and reaches the pane in pieces).
plot_rows() { grep -c '^ *[0-9]* *[│┤]' "$tmp/screen"; }
grown() { capture_has 'armature' && [ "$(plot_rows)" -ge 40 ]; }
poll grown
ok $? "at 200x60 the trace grows ($(plot_rows) rows)" "$(screen)"
tm resize-window -t t -x 60 -y 20
wait_for 'too small'
keys q
wait_for 'q again quits without saving the drive'
ok $? "too small a screen still asks before losing a drive" "$(screen)"
keys q
wait_for 'MODES' && grep -q 'EXIT=0' "$tmp/screen"
ok $? "and q again quits" "$(screen)"

# --- Signals put the terminal back. ---
start 100x30 "$E"
wait_for 'armature'
kill -TERM "$(dash_pid)"
wait_for 'MODES' && grep -q 'EXIT=143' "$tmp/screen" && grep -q 'icanon echo MODES' "$tmp/screen"
ok $? "SIGTERM ends the drive and restores the terminal" "$(screen)"
start 100x30 "$E"
wait_for 'armature'
kill -HUP "$(dash_pid)"
wait_for 'MODES' && grep -q 'EXIT=129' "$tmp/screen" && grep -q 'icanon echo MODES' "$tmp/screen"
ok $? "SIGHUP too" "$(screen)"
start 100x30 "$E --paused"
wait_for 'armature'
keys C-c
wait_for 'MODES' && grep -q 'EXIT=130' "$tmp/screen" && grep -q 'icanon echo MODES' "$tmp/screen"
ok $? "Ctrl-C (SIGINT) does too" "$(screen)"

# Ctrl-Z in a shell with job control: the shell's prompt, then fg brings the
# dashboard back as it was.
new_server
tm new-session -d -s t -x 100 -y 30 "unset LC_ALL; XDG_DATA_HOME=$tmp/data$tmux_runs; export XDG_DATA_HOME; PS1='prompt\$ ' bash --norc --noprofile -i"
wait_for 'prompt'
keys "LANG=C.UTF-8 $E --paused" Enter
wait_for 'armature'
keys C-z
wait_for 'Stopped' 'prompt' && ! grep -q 'armature' "$tmp/screen"
ok $? "Ctrl-Z suspends the dashboard and gives the shell its screen back" "$(screen)"
keys fg Enter
wait_for 'armature' 'PAUSED'
ok $? "fg resumes it" "$(screen)"
keys q
wait_for 'prompt' && keys "stty -a | tr ' ;' '\\n\\n' | grep -E '^-?(icanon|echo)\$' | tr '\\n' ' '; echo MO''DES" Enter
wait_for '^-?icanon -?echo MODES' && grep -q '^icanon echo MODES' "$tmp/screen"
ok $? "and q leaves the shell's terminal sane" "$(screen)"

# --- The end of the run. ---
start 100x30 "$E --schedule j227a-b --rate max"
wait_for 'The schedule is done' 'J2951 %  +ER [-+][0-9.]+ DR' 'r drive again  s save' \
    'band +[0-9]+ out, [0-9.]+ s' 'behind +[0-9]+ s at full power, [0-9.]+ km/h'
ok $? "at the fastest rate a schedule runs to its end-of-run panel, the band and full power's" \
    "$(screen)"
keys r
wait_for 'Start again\?  s saves first, y starts over, any other key goes back' && keys y && wait_for 'a new drive'
ok $? "r from the end panel drives again, asking first to save the drive" "$(screen)"

# --- Your own controller: named on the title and the gauges, handed over
# with u, and a failing one gives the wheel back with its message. ---
cat >"$tmp/mine.lua" <<'LUA'
function control(s)
  local e = s.schedule_at(s.t + 1) - s.speed_kmh
  if s.t > 30 then
    local broken = nil
    return broken.pedal
  end
  return math.max(0, math.min(1, 0.15 * e)), 0
end
LUA
start 100x30 "$E --controller lua:mine.lua --paused"
wait_for 'driver: lua mine\.lua' 'driver   lua mine\.lua'
ok $? "--controller lua:FILE drives from the start, named on the title and the gauges" "$(screen)"
keys m
wait_for 'driver: you'
keys u
wait_for 'lua mine.lua drives, sampling at 8 Hz' && wait_for 'driver: lua mine.lua'
ok $? "m takes the wheel, u gives it back to your controller" "$(screen)"
keys '?'
wait_for 'u  *your controller drives \(--controller lua:FILE, exec:CMD\)'
ok $? "the help names the key for your controller" "$(screen)"
keys x
i=0
while [ $i -lt 31 ]; do keys '>'; i=$((i + 1)); done
wait_for 'your controller failed' 'mine.lua:5: attempt to index a nil value' 'driver: you'
ok $? "a script that fails gives the wheel back to you, its FILE:LINE in a box" "$(screen)"
keys x
wait_for 'driver: you' 'pedal .* 0 of 5' && ! grep -q 'your controller failed' "$tmp/screen"
ok $? "any key closes the box: you drive, the accelerator off" "$(screen)"
keys q y

# A drive your controller made, saved in the dashboard, replays bit for bit
# from its recorded commands, the script gone.
cat >"$tmp/p.lua" <<'LUA'
function control(s)
  local want = s.schedule_at(s.t + 1)
  local e = want - s.speed_kmh
  if e < -2 then return 0, math.min(1, -e / 10) end
  return math.max(0, math.min(1, 0.15 * e + want / 100)), 0
end
LUA
start 100x30 "$E --schedule j227a-c --controller lua:p.lua --rate max"
wait_for 'The schedule is done' && keys s && wait_for 'saved to evsim-drive-[0-9-]*\.evrec'
saved=$(sed -n 's/.*saved to \(evsim-drive-[0-9-]*\.evrec\).*/\1/p' "$tmp/screen" | head -1)
keys q
mv "$tmp/p.lua" "$tmp/p.lua.away"
"$E" replay --batch "$tmp/$saved" --summary >"$tmp/replayed" 2>&1
rc=$?
[ -n "$saved" ] && [ $rc -eq 0 ] && ! grep -q 'no longer reproduces' "$tmp/replayed" \
    && grep -q '^0 0.000 driver lua 0 p.lua$' "$tmp/$saved" && grep -q ' command ' "$tmp/$saved" \
    && grep -q '^script 6 p.lua$' "$tmp/$saved"
ok $? "a drive by your controller, saved, replays bit for bit without its script" "rc $rc" \
    "$(cat "$tmp/replayed" | tail -5)"

# --- Controllers from the command line, colour, ASCII. ---
start 100x30 "$E --controller lqr:8 --paused"
wait_for 'driver: LQR case 8'
ok $? "--controller lqr:8 starts with the LQR at the wheel" "$(screen)"
keys k
wait_for 'has the wheel: m takes it back'
ok $? "the pedal says who has the wheel while a controller drives" "$(screen)"
tm capture-pane -e -p -t t >"$tmp/colour"
grep -q "$(printf '\033')\\[[0-9;]*3[0-7]m" "$tmp/colour"
ok $? "colours where the terminal has them" "$(head -5 "$tmp/colour")"
start 100x30 "NO_COLOR=1 $E --paused"
wait_for 'armature'
tm capture-pane -e -p -t t >"$tmp/mono"
! grep -q "$(printf '\033')\\[[0-9;]*3[0-7]m" "$tmp/mono" && grep -q 'armature' "$tmp/mono"
ok $? "NO_COLOR: no colour, still every gauge" "$(head -5 "$tmp/mono")"
start 100x30 "$E --no-color --paused"
wait_for 'armature'
tm capture-pane -e -p -t t >"$tmp/mono"
! grep -q "$(printf '\033')\\[[0-9;]*3[0-7]m" "$tmp/mono"
ok $? "--no-color too" "$(head -5 "$tmp/mono")"
DASH_LANG=C
start 100x30 "$E --paused"
wait_for 'armature' 'battery  #' && ! has_braille <"$tmp/screen" && ! has_blocks <"$tmp/screen"
ok $? "in a plain C locale the dashboard is clean ASCII" "$(screen)"
unset DASH_LANG

# --- A terminal that cannot draw it. ---
start 100x30 "TERM=dumb $E"
wait_for 'EXIT=' && grep -q "cannot draw here: the terminal type 'dumb' cannot move the cursor" "$tmp/screen" \
    && grep -q 'EXIT=2' "$tmp/screen"
ok $? "TERM=dumb is refused with the reason, exit 2" "$(screen)"

# --- Not on a terminal. ---
"$E" </dev/null >"$tmp/out" 2>"$tmp/err"
rc=$?
[ "$rc" -eq 2 ] && grep -q "evsim run" "$tmp/err"
ok $? "not on a terminal: exit 2 and a pointer to 'evsim run'" "rc=$rc" "$(cat "$tmp/err")"
"$E" drive --rate 3 >"$tmp/out" 2>"$tmp/err"
rc=$?
[ "$rc" -eq 2 ] && grep -q -- "--rate takes" "$tmp/err"
ok $? "a bad --rate is refused" "rc=$rc" "$(cat "$tmp/err")"

# --- A car of today (docs/design.md §17): its gauges from its kinds, REGEN lit braking. ---
start 100x30 "$E $EVSIM_SRCDIR/decks/tesla-model3-rwd-2022.deck --paused"
wait_for 't 0.0 s' 'torque .*Nm' 'inverter' 'regen .* kW in' 'REGEN' && ! lit 'REGEN'
ok $? "the Model 3 shows its torque against its envelope, the inverter, regen, REGEN out" "$(screen)"
keys 5
for i in 1 2 3 4 5 6 7 8; do keys '>'; done
wait_for 't 8.0 s' 'torque .*[1-9][0-9]*/[0-9]+ Nm'
v=$(gauge speed)
awk -v v="$v" 'BEGIN { exit !(v > 40) }'
ok $? "half the torque takes it past 40 km/h in 8 s ($v km/h)" "$(screen)"
keys 0 j j
wait_for 'brake .* 50 %' && keys '>' && wait_for 't 9.0 s' && wait_lit 'REGEN' \
    && wait_for 'regen +[1-9][0-9.]* kW in' 'pack .* -[0-9.]+ A' 'torque .* -[1-9][0-9]*/[0-9]+ Nm'
ok $? "Down past off brakes with the motor first: REGEN lit, current into the pack" "$(screen)" \
    "$(cat "$tmp/attrs")"

done_testing
