#!/bin/sh
# user_controllers.sh - controllers of the user's own, as a control engineer
# brings one: a Lua script in the process (--controller lua:FILE) and any
# program over a pipe (--controller exec:COMMAND).  They drive the FUDS
# sanely, replay bit for bit without being run, fail at their own lines,
# keep to the sandbox, and are stopped when they run away, hang, quit or
# answer nonsense; compare gives them rows of their own.
. "$EVSIM_SRCDIR/tests/tap.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
E="$EVSIM"
decks="$EVSIM_SRCDIR/decks"
XDG_DATA_HOME="$tmp/data"
export XDG_DATA_HOME
cd "$tmp" || exit 1

num() { sed -n "s/.*\"$1\": \\([-0-9.e]*\\).*/\\1/p"; }
less() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a < b) }'; }
# The share of increments within the band's 3.2 km/h of the schedule, % (from a CSV).
inside() { awk -F, 'NR > 1 { n++; d = $4 < 0 ? -$4 : $4; if (d <= 3.2) k++ } END { printf "%.1f", 100 * k / n }' "$1"; }

# A proportional driver, the simplest a user would write.
cat >p.lua <<'LUA'
-- A proportional driver: the pedal in proportion to the error a second ahead.
function control(s)
  local want = s.schedule_at(s.t + 1)
  local e = want - s.speed_kmh
  if e < -2 then return 0, math.min(1, -e / 10) end
  return math.max(0, math.min(1, 0.15 * e + want / 100)), 0
end
LUA
cat >p.py <<'PY'
import json, sys
for line in sys.stdin:
    s = json.loads(line)
    if s.get("type") == "init":
        continue
    want = s["ahead_kmh"][0]
    e = want - s["speed_kmh"]
    if e < -2:
        print(json.dumps({"accel": 0, "brake": min(1, -e / 10)}), flush=True)
    else:
        print(json.dumps({"accel": max(0, min(1, 0.15 * e + want / 100)), "brake": 0}), flush=True)
PY

# --- They drive the FUDS sanely. ---
"$E" run --controller lua:p.lua --json --csv lua.csv >lua.json 2>lua.err
rc=$?
rms=$(num rms_deviation_kmh <lua.json)
km=$(num distance_km <lua.json)
share=$(inside lua.csv)
[ $rc -eq 0 ] && grep -q '"increments": 10952' lua.json && less "$rms" 5 && less 11.2 "$km" \
    && less 85 "$share" && [ ! -s lua.err ]
ok $? "a proportional Lua driver drives the FUDS: rms $rms km/h, $km km, $share % inside the band" \
    "rc $rc" "$(cat lua.err)" "$(cat lua.json)"

# A Python program's first answer includes Python's start, which a loaded
# machine can stretch past the 2 s default: given longer wherever the timeout
# is not what is tested (it is, below).
py_start="--controller-timeout 10"
if command -v python3 >/dev/null 2>&1; then
    "$E" run --controller "exec:python3 p.py" $py_start --json --csv py.csv >py.json 2>py.err
    rc=$?
    [ $rc -eq 0 ] && cmp -s lua.csv py.csv && [ ! -s py.err ]
    ok $? "the same law in Python over the pipe drives the same, increment for increment" \
        "rc $rc" "$(cat py.err)" "$(diff lua.json py.json)"
else
    ok 1 "python3 is needed to test exec: controllers (apt-get install python3)"
fi

# The shipped examples drive the FUDS inside the band most of the time.
for ex in pi-speed.lua eco-lookahead.lua; do
    "$E" run --controller "lua:$decks/$ex" --json --csv ex.csv >ex.json 2>ex.err
    rc=$?
    share=$(inside ex.csv)
    v=$(num violations <ex.json)
    [ $rc -eq 0 ] && less 85 "$share" && [ "$v" -le 2 ] && [ ! -s ex.err ]
    ok $? "decks/$ex drives the FUDS: $share % inside the band, $v violations" "rc $rc" "$(cat ex.err)"
done
lua_kwh=$("$E" run --controller "lua:$decks/pi-speed.lua" --json | num battery_kwh)
eco_kwh=$("$E" run --controller "lua:$decks/eco-lookahead.lua" --json | num battery_kwh)
less "$eco_kwh" "$lua_kwh"
ok $? "the look-ahead eco driver uses less energy than the PI driver ($eco_kwh against $lua_kwh kWh)"
if command -v python3 >/dev/null 2>&1; then
    "$E" run --controller "exec:python3 $decks/pi-speed.py" $py_start --csv pyex.csv --summary \
        >/dev/null 2>pyex.err
    "$E" run --controller "lua:$decks/pi-speed.lua" --csv luaex.csv --summary >/dev/null 2>&1
    cmp -s pyex.csv luaex.csv && [ ! -s pyex.err ]
    ok $? "decks/pi-speed.py, stdlib Python, drives as decks/pi-speed.lua does" "$(cat pyex.err)"
fi

# --- A replay plays the recorded commands back, without the controller. ---
"$E" run --controller lua:p.lua --record p.evrec --csv a.csv --summary >a.txt 2>&1
mv p.lua p.lua.away
"$E" replay --batch p.evrec --csv b.csv --summary >b.txt 2>b.err
rc=$?
mv p.lua.away p.lua
[ $rc -eq 0 ] && cmp -s a.csv b.csv && cmp -s a.txt b.txt && [ ! -s b.err ] \
    && head -1 p.evrec | grep -q '^evsim-recording 2$' && grep -q "^script 7 p.lua$" p.evrec \
    && grep -q '^0 0.000 driver lua 0 p.lua$' p.evrec && grep -q ' command [0-5] ' p.evrec \
    && ! grep -q '^option --controller' p.evrec
ok $? "a recorded Lua run replays bit for bit with its script gone; the script rides along" \
    "rc $rc" "$(cat b.err)" "$(diff a.txt b.txt | head -5)"
grep -q 'DRIVEN BY lua p.lua' b.txt
ok $? "the replay's report names the controller" "$(head -60 b.txt | tail -15)"
"$E" history --driver lua >h.txt 2>&1
grep -q 'lua p.lua' h.txt
ok $? "the history knows the run by the script's name" "$(cat h.txt)"

# A recording never opens a file it names.
awk '/^step /{print "option --controller"; print "option lua:/etc/passwd"} {print}' p.evrec >bad.evrec
"$E" replay --batch bad.evrec --summary >bad.txt 2>&1
rc=$?
[ $rc -eq 2 ] && grep -q "a recording holds what it asked instead" bad.txt && ! grep -q 'root:' bad.txt
ok $? "a recording naming a controller file in its options is refused, the file unread" "rc $rc" "$(cat bad.txt)"

# --- Mistakes are reported where they are, exit 2. ---
lua_bad() {
    want=$1
    printf '%b' "$2" >bad.lua
    "$E" run --controller lua:bad.lua --summary >bad.out 2>bad.err
    rc=$?
    [ $rc -eq "${3:-2}" ] && grep -q -- "$want" bad.err && sanitizer_clean bad.err
    ok $? "lua: $want (exit ${3:-2})" "rc $rc" "$(cat bad.err)"
}
lua_bad "bad.lua:3: unexpected symbol near 'end'" 'function control(s)\n  return 1 +\nend\n'
lua_bad "bad.lua:4: attempt to index a nil value (local 'x') (at t = 5.125 s)" \
    'function control(s)\n  if s.t > 5 then\n    local x = nil\n    return x.y\n  end\n  return 0.5, 0\nend\n'
lua_bad "bad.lua:1: control returned string, nil where it should return accel, brake" \
    'function control(s) return "fast" end\n'
lua_bad "bad.lua: defines no function control(s)" 'x = 1\n'
lua_bad "bad.lua: sample_hz must be a number from 0.1 to 100" 'sample_hz = 1000\nfunction control(s) return 0, 0 end\n'
lua_bad "bad.lua:2: control ran past 10 million instructions" 'function control(s)\n  while true do end\nend\n'
lua_bad "bad.lua:2: control ran past 10 million instructions" \
    'function control(s)\n  while true do pcall(function() while true do end end) end\nend\n'
lua_bad "bad.lua:1: the script ran past 100 million instructions" 'while true do end\n'
lua_bad "bad.lua: the script ran out of the 64 MB" \
    'local t = {}\nfor i = 1, 1e9 do t[i] = string.rep("x", 1000) .. i end\nfunction control(s) return 0, 0 end\n'
lua_bad "bad.lua: a precompiled (binary) chunk" '\033Lua\124\000'
lua_bad "bad.lua:1: x" 'setmetatable(_G, {__index = function() error("x") end})\nfunction control(s) return 0, 0 end\n'
lua_bad "setmetatable: a controller may not have __gc finalizers" \
    'setmetatable({}, {__gc = function() while true do end end})\ncollectgarbage()\nfunction control(s) return 0, 0 end\n'
lua_bad "bad.lua:1: control returned string, 0 where it should return accel, brake" 'function control(s) return "0.5", 0 end\n'
# A bad answer is reported at the return that gave it (a helper's returns
# are not control's), or at the end it fell off.
lua_bad "bad.lua:7: control returned string, 0 where it should return accel, brake (numbers from 0 to 1) (at t = 5.125 s)" \
    'local function h(x)\n  return x\nend\nfunction control(s)\n  local a = h(0.2)\n  if s.t > 5 then\n    return h("x"), 0\n  end\n  return a, 0\nend\n'
lua_bad "bad.lua:3: control returned nil, nil where" 'function control(s)\n  local a = 1\nend\n'
"$E" run --controller lua:nosuch.lua --summary >bad.out 2>bad.err
[ $? -eq 2 ] && grep -q "nosuch.lua: cannot read the controller: No such file or directory" bad.err
ok $? "a missing script is refused before the run" "$(cat bad.err)"

# --- The sandbox. ---
for esc in 'os.execute("touch pwned")' 'io.open("/etc/passwd")' 'require("os")' 'dofile("/etc/passwd")' \
    'loadfile("/etc/passwd")' 'load(string.dump(function() return 1 end))()' 'debug.getinfo(1)' \
    'package.loadlib("libc.so.6", "system")' 'load("\\27Lua")()' 'coroutine.create(print)'; do
    printf 'local ok, e = pcall(function() return %s end)\nif ok then error("escaped: " .. tostring(e)) end\nfunction control(s) return 0, 0 end\n' "$esc" >esc.lua
    "$E" run --controller lua:esc.lua --schedule cruise:10 --repeat 1 --summary >esc.out 2>esc.err
    rc=$?
    [ $rc -eq 0 ] && [ ! -e pwned ]
    ok $? "the sandbox keeps out $esc" "rc $rc" "$(cat esc.err)"
done
printf 'print("pi =", math.pi, string.format("%%.2f", 1), table.concat({1, 2}), utf8.char(72))\nfunction control(s) return 0, 0 end\n' >lib.lua
# Lua's pattern matcher runs in C, out of the budget's reach: find is plain, the rest are gone.
printf 'assert(string.match == nil and string.gmatch == nil and string.gsub == nil)\nassert(("a.b"):find(".") == 2)\nassert(string.find(("a"):rep(40), "a-a-a-a-a-a-a-a-a-a-a-a-b") == nil)\nfunction control(s) return 0, 0 end\n' >pat.lua
"$E" run --controller lua:pat.lua --schedule cruise:10 --summary >pat.out 2>pat.err
ok $? "string patterns cannot hang the run: find is plain, match and gsub are not there" "$(cat pat.err)"
"$E" run --controller lua:lib.lua --schedule cruise:10 --summary >lib.out 2>lib.err
[ $? -eq 0 ] && grep -q '^lib.lua: pi =	3.14159.*	1.00	12	H$' lib.err
ok $? "math, string, table and utf8 are there; print goes to stderr, named" "$(cat lib.err)"

# --- Programs that quit, hang or answer nonsense. ---
if command -v python3 >/dev/null 2>&1; then
    prog_bad() {
        want=$1
        rcw=$2
        printf '%b' "$3" >bad.py
        shift 3
        [ $# -eq 0 ] && set -- $py_start
        start=$(date +%s)
        "$E" run --controller "exec:python3 $tmp/bad.py" "$@" --summary >bad.out 2>bad.err
        rc=$?
        took=$(($(date +%s) - start))
        [ $rc -eq "$rcw" ] && grep -q -- "$want" bad.err && ! pgrep -f "python3 $tmp/bad.py" >/dev/null
        ok $? "exec: $want (exit $rcw, in ${took}s, no child left)" "rc $rc" "$(cat bad.err)"
    }
    prog_bad "at t = 0.000 s it answered 'hello', not {\"accel\": A" 2 'import sys\nsys.stdin.readline()\nprint("hello", flush=True)\nimport time\ntime.sleep(30)\n'
    prog_bad "it answered '{\"accel\": \"full\"}'" 2 'import sys\nsys.stdin.readline()\nprint("{\\"accel\\": \\"full\\"}", flush=True)\n'
    prog_bad "it exited with status 3; its last words: 'giving up'" 1 'import sys\nsys.stdin.readline()\nsys.stderr.write("giving up\\n")\nsys.exit(3)\n'
    prog_bad "at t = 0.000 s: it did not answer within 0.5 s (its first answer waits for its start-up too; --controller-timeout SECONDS allows longer)" 1 'import sys, time\nsys.stdin.readline()\ntime.sleep(60)\n' --controller-timeout 0.5
    prog_bad "at t = 12.000 s: it exited" 1 'import sys, json\nfor line in sys.stdin:\n    s = json.loads(line)\n    if s.get("type") == "init": continue\n    if s["t"] >= 12: sys.exit(0)\n    print("{\\"accel\\": 0.2, \\"brake\\": 0}", flush=True)\n'
    prog_bad "it answered '(a line longer than 4095 bytes)'" 2 'import sys\nsys.stdin.readline()\nprint("{\\"accel\\": 0.3}" + " " * 5000 + "x", flush=True)\n'
    prog_bad "it answered '(a line with a NUL byte in it)'" 2 'import sys\nsys.stdin.readline()\nsys.stdout.write("{\\"accel\\": 0.3}\\0junk\\n"); sys.stdout.flush()\nimport time; time.sleep(5)\n'
fi
# A program that floods its stderr, or answers without reading, or leaves a
# child behind, cannot hold the run; what it started goes with it.
prog_sh() {
    want=$1
    rcw=$2
    cmd=$3
    start=$(date +%s)
    "$E" run --controller "exec:$cmd" --controller-timeout 1 --summary >sh.out 2>sh.err
    rc=$?
    took=$(($(date +%s) - start))
    sleep 0.2
    [ $rc -eq "$rcw" ] && grep -qE -- "$want" sh.err && [ "$took" -le 20 ] \
        && ! pgrep -xf "sleep $nap" >/dev/null
    ok $? "exec: $cmd: $want (exit $rcw, in ${took}s, nothing left behind)" "rc $rc" "$(tail -3 sh.err)"
}
# What a program leaves behind is looked for by a sleep of a length this run
# alone uses (another suite may be running on the machine).
nap=$((100000 + $$))
prog_sh "it did not answer within 1 s" 1 "sh -c 'yes flooding >&2'"
prog_sh "it did not read its input within 1 s" 1 "sh -c 'while :; do echo {\\\"accel\\\":0.1}; done'"
# Late after its first answer (a shell starts in a millisecond, so that one
# is in time): no word of start-up.
prog_sh "at t = 0.125 s: it did not answer within 1 s$" 1 "sh -c 'read l; echo {\\\"accel\\\":0.2}; read l; sleep $nap'"
# The shell exits at once and its child holds the pipe: whether evsim sees the
# exit or the silence first is the scheduler's; either way nothing is left.
prog_sh "it (did not answer within 1 s|exited with status 0)" 1 "sh -c 'sleep $nap & exit 0'"
"$E" run --controller "exec:./no-such-program --x" --summary >bad.out 2>bad.err
[ $? -eq 2 ] && grep -q "cannot run './no-such-program': No such file or directory" bad.err
ok $? "a program that is not there is refused at once" "$(cat bad.err)"
"$E" run --controller "exec:python3 'p.py" --summary >bad.out 2>bad.err
[ $? -eq 2 ] && grep -q "cannot read the command: a ' is not closed" bad.err
ok $? "a command is split as a shell splits it, and an open quote is refused" "$(cat bad.err)"

# --- What a controller is told of the vehicle as it starts. ---
# The deck's design limit and the top speed the car holds on the level are
# two fields: the test bed's hybrid holds about 90 km/h (the engine helping),
# its electric twin about 75, both against a limit of 112.
cat >top.lua <<'LUA'
function init(deck)
  error(string.format("top %.1f of %.0f", deck.top_speed_kmh, deck.max_speed_kmh))
end
function control(s) return 0, 0 end
LUA
"$E" run --controller lua:top.lua --summary >top.out 2>top.err
"$E" run "$decks/testbed-electric.deck" --controller lua:top.lua --summary >top.out 2>top2.err
hy=$(sed -n 's/.*top \([0-9.]*\) of 112.*/\1/p' top.err)
el=$(sed -n 's/.*top \([0-9.]*\) of 112.*/\1/p' top2.err)
awk -v h="$hy" -v e="$el" 'BEGIN { exit !(h > 85 && h < 95 && e > 70 && e < 80) }'
ok $? "init(deck): top_speed_kmh (hybrid $hy, electric $el km/h) beside max_speed_kmh, the limit" \
    "$(cat top.err top2.err)"
# The full pedal does hold it: driven flat out on a long cruise, the car
# settles within 1 km/h of it.
printf 'function control(s) return 1, 0 end\n' >full.lua
"$E" run --controller lua:full.lua --schedule cruise:120 --csv full.csv --no-history >/dev/null 2>&1
most=$(awk -F, 'NR > 1 && $3 > m { m = $3 } END { print m }' full.csv)
awk -v m="$most" -v h="$hy" 'BEGIN { d = m - h; exit !(d < 1 && d > -1) }'
ok $? "the full pedal holds top_speed_kmh: $most km/h at most against $hy"
if command -v python3 >/dev/null 2>&1; then
    # A program's first line is the same vehicle, as JSON with "type": "init",
    # and asks no answer: this one checks it, then drives.
    cat >init.py <<'PY'
import json, sys
first = json.loads(sys.stdin.readline())
if first.get("type") != "init" or not 85 < first["top_speed_kmh"] < 95 \
        or first["max_speed_kmh"] != 112 or first["steps"] != 5 or len(first["step_fractions"]) != 5 \
        or first["schedule"] != "j227a-b" or first["dt"] != 0.125 or "t" in first:
    sys.stderr.write("bad first line: " + json.dumps(first) + "\n")
    sys.exit(5)
for line in sys.stdin:
    s = json.loads(line)
    print(json.dumps({"accel": 0.5 if s["speed_kmh"] < s["ahead_kmh"][0] else 0, "brake": 0}), flush=True)
PY
    "$E" run --controller "exec:python3 init.py" $py_start --schedule j227a-b --json --no-history \
        >init.json 2>init.err
    rc=$?
    km=$(num distance_km <init.json)
    [ $rc -eq 0 ] && less 0.2 "$km"
    ok $? "exec: the first line is the vehicle with \"type\": \"init\", then the samples" "rc $rc" \
        "$(cat init.err)"
else
    ok 1 "exec: the first line is the vehicle: python3 is needed to test it"
fi

# --- compare: your rows beside the report's. ---
"$E" compare --controller lua:p.lua --json >cmp.json 2>cmp.err
rc=$?
rows4=$(grep -o '"driver": "lua p.lua", "states": [0-9]*, "range_km"' cmp.json | wc -l)
rows7=$(grep -o '"driver": "lua p.lua", "segment": "[a-z]*", "states": 256' cmp.json | wc -l)
[ $rc -eq 0 ] && [ "$rows4" -eq 3 ] && [ "$rows7" -eq 2 ] && grep -q '"driver": "micro", "states": 6' cmp.json
ok $? "compare --controller lua:FILE adds its rows to Table IV (each stage) and Table VII" \
    "rc $rc $rows4 $rows7" "$(cat cmp.err)"
"$E" compare --controller lua:p.lua >cmp.txt 2>&1
grep -q '^lua p.lua  ' cmp.txt && grep -c 'lua p.lua' cmp.txt | grep -q '^3$'
ok $? "compare's tables name your controller" "$(cat cmp.txt)"
# Every row runs on the stage its heading names: a driver that stands still
# unless its stage is the 8-bit chopper (no steps) moves in Table VII (256
# states, as the LQR's rows beside it) and stands in Table IV's 3-state column.
cat >fine.lua <<'LUA'
local fine = false
function init(deck) fine = deck.steps == 0 end
function control(s)
  if not fine then return 0, 1 end
  local e = s.schedule_at(s.t + 1) - s.speed_kmh
  if e < -2 then return 0, math.min(1, -e / 10) end
  return math.max(0, math.min(1, 0.15 * e + s.schedule_kmh / 100)), 0
end
LUA
"$E" compare --controller lua:fine.lua --json >fine.json 2>fine.err
rc=$?
t7=$(grep -o '"driver": "lua fine.lua", "segment": "[a-z]*", "states": 256, "energy_kwh": [0-9.e-]*' \
    fine.json | sed 's/.*: //')
moved=$(echo "$t7" | awk '$1 > 0.05 { k++ } END { print k + 0 }')
t4_3=$(grep -o '"driver": "lua fine.lua", "states": 3, [^}]*"battery_kwh": [0-9.e-]*' fine.json \
    | sed 's/.*: //')
[ $rc -eq 0 ] && [ "$moved" -eq 2 ] && awk -v e="$t4_3" 'BEGIN { exit !(e < 0.01) }'
ok $? "compare runs your Table VII rows on 256 states, your Table IV rows on each column's" \
    "rc $rc, Table VII energy $t7, Table IV 3 states $t4_3" "$(cat fine.err)"
"$E" compare --controller lua:fine.lua >fine.txt 2>&1
grep -Eq '^lua fine.lua +256 +[0-9.]+ ' fine.txt && grep -Eq '^1 +256 ' fine.txt
ok $? "compare's Table VII says each row's stage" "$(cat fine.txt)"
bad "--controller adds a controller of your own" compare --controller micro:2
done_testing
