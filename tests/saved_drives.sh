#!/bin/sh
# saved_drives.sh - drives kept and played back as a user keeps them: a run
# recorded and replayed bit for bit, a keyboard drive saved in the dashboard
# (tmux) and replayed, a recording that stands alone, one whose deck was
# changed, corrupt ones, and a drive killed with -9 and recovered.
. "$EVSIM_SRCDIR/tests/tap.sh"
tmp=$(mktemp -d)
. "$EVSIM_SRCDIR/tests/tmux.sh"
E="$EVSIM"
cd "$tmp" || exit 1

# --- evsim run --record, evsim replay --batch. ---
for who in "--controller micro:2" "--controller lqr:8" "" "--schedule j227a-d --controller operator"; do
    # shellcheck disable=SC2086
    "$E" run $who --record r.evrec --csv a.csv --summary >a.txt 2>a.err
    rc1=$?
    "$E" replay --batch r.evrec --csv b.csv --summary >b.txt 2>b.err
    rc2=$?
    [ $rc1 -eq 0 ] && [ $rc2 -eq 0 ] && cmp -s a.csv b.csv && cmp -s a.txt b.txt && [ ! -s b.err ]
    ok $? "run ${who:-following the schedule} --record, then replay --batch: the same report and trace, bit for bit" \
        "rc $rc1 $rc2" "$(cat a.err b.err)" "$(diff a.txt b.txt | head -5)"
done
"$E" run --controller micro:3 --record r.evrec --json >a.json 2>/dev/null
"$E" replay --batch r.evrec --json >b.json 2>/dev/null
cmp -s a.json b.json && grep -q '"distance_km"' b.json
ok $? "replay --batch --json prints run's JSON" "$(cat b.json)"
"$E" replay r.evrec </dev/null >/dev/null 2>nt.err
[ $? -eq 2 ] && grep -q "needs a terminal; for a batch run use 'evsim replay --batch FILE'" nt.err
ok $? "a run's recording without a terminal points to replay --batch" "$(cat nt.err)"
head -1 r.evrec | grep -q '^evsim-recording 1$' && grep -q '^version ' r.evrec \
    && grep -q '^deck [0-9]*$' r.evrec && grep -q '^\[vehicle\]' r.evrec && grep -q '^result ' r.evrec \
    && tail -1 r.evrec | grep -q '^end$'
ok $? "a recording is versioned text holding its deck and its result" "$(head -12 r.evrec)"

# A schedule from a file goes into the recording: it stands alone.
printf 'seconds,mph\n0,0\n10,20\n40,20\n50,0\n60,0\n' >mine.csv
"$E" run --schedule mine.csv --controller micro:1 --record mine.evrec --summary >m1.txt 2>&1
mkdir -p elsewhere && mv mine.evrec elsewhere/ && rm mine.csv
(cd elsewhere && "$E" replay --batch mine.evrec --summary >../m2.txt 2>&1)
rc=$?
[ $rc -eq 0 ] && cmp -s m1.txt m2.txt && grep -q '^schedule 5 mine.csv$' elsewhere/mine.evrec
ok $? "a recording carries its schedule file and replays without it" "rc $rc" "$(diff m1.txt m2.txt | head)"

# A recording whose deck no longer gives its drive says so.
sed 's/^payload_kg = .*/payload_kg = 500/' r.evrec >changed.evrec
"$E" replay --batch changed.evrec --summary >/dev/null 2>c.err
rc=$?
[ $rc -eq 1 ] && grep -q 'no longer reproduces' c.err && grep -q 'evsim 0' c.err
ok $? "a recording that no longer reproduces says so plainly (exit 1)" "rc $rc" "$(cat c.err)"

# Corrupt and cut-short recordings: the file and line, exit 2.
head -c 2000 r.evrec >cut.evrec
"$E" replay --batch cut.evrec >/dev/null 2>cut.err
rc=$?
[ $rc -eq 2 ] && grep -q '^cut.evrec:[0-9]*: .*cut short' cut.err
ok $? "a cut-short recording: its name, the line, exit 2" "rc $rc" "$(cat cut.err)"
awk '/^events/ { print "events 1"; print "0 0.000 shove 3"; skip = 1; next } skip && /^(result|end)/ { skip = 0 } !skip' r.evrec >bad.evrec
"$E" replay --batch bad.evrec >/dev/null 2>bad.err
rc=$?
[ $rc -eq 2 ] && grep -q '^bad.evrec:[0-9]*: an event: expected' bad.err
ok $? "a corrupt event line: its name, the line, what was expected" "rc $rc" "$(cat bad.err)"
"$E" replay --batch nothing.evrec >/dev/null 2>no.err
rc=$?
[ $rc -eq 2 ] && grep -q '^evsim: nothing.evrec: cannot read the recording' no.err
ok $? "a missing recording" "rc $rc" "$(cat no.err)"
"$E" replay --batch /bin/sh >/dev/null 2>bin.err
rc=$?
[ $rc -eq 2 ] && grep -q 'not a text file\|not an evsim recording' bin.err
ok $? "a binary file" "rc $rc" "$(cat bin.err)"

# --- The dashboard: a keyboard drive saved with s, replayed. ---
start() {
    new_server
    tm new-session -d -s t -x 100 -y 30 \
        "unset LC_ALL; LANG=C.UTF-8; export LANG; cd $tmp; $*; echo EXIT=\$?; echo DONE; sleep 600"
}

start "$E --paused --schedule j227a-c"
wait_for 'PAUSED'
keys k k k; for i in 1 2 3 4 5 6 7 8; do keys '>'; done
keys j j j j j; for i in 1 2 3; do keys '>'; done
keys c; for i in 1 2 3 4 5; do keys '>'; done
keys m k; for i in 1 2 3; do keys '>'; done
keys l; for i in 1 2 3; do keys '>'; done
keys m e; keys '>'; keys E
wait_for 't 23.0 s'
keys q
wait_for 'Quit\?  s saves'
ok $? "quitting an unsaved drive asks to save it" "$(screen)"
keys s
wait_for 'DONE'
saved=$(ls evsim-drive-*.evrec 2>/dev/null | head -1)
[ -n "$saved" ] && grep -q 'EXIT=0' "$tmp/screen" && grep -q '^[0-9]* [0-9.]* driver micro 1$' "$saved" \
    && grep -q '^[0-9]* [0-9.]* driver lqr 1$' "$saved" && grep -q '^[0-9]* [0-9.]* clutch 1$' "$saved" \
    && grep -q '^[0-9]* [0-9.]* pedal -1$' "$saved"
ok $? "s at the question saves the drive, every command in it, and quits" "$(screen)" "$(sed -n '/^events/,$p' "$saved" 2>/dev/null)"
"$E" replay --batch "$saved" --csv d1.csv --summary >d1.txt 2>d1.err
rc1=$?
"$E" replay --batch "$saved" --csv d2.csv --summary >d2.txt 2>d2.err
rc2=$?
last=$(grep '^result ' "$saved" | cut -d' ' -f3)
[ $rc1 -eq 0 ] && [ $rc2 -eq 0 ] && cmp -s d1.csv d2.csv && ! grep -q 'no longer reproduces' d1.err \
    && grep -q 'DISTANCE' d1.txt && grep -q '^stopped$' "$saved" \
    && awk -F, -v t="$last" 'END { exit !($1 + 0 == t + 0) }' d1.csv
ok $? "a saved unfinished drive replays to where it stopped ($last s), the same each time" \
    "rc $rc1 $rc2" "$(cat d1.err)" "$(tail -2 d1.csv)"
rm -f "$saved"

# A whole drive saved at its end carries its result, and the replay meets it.
# You drive all of it: it is yours, in the history and for the ghost.
start "$E --paused --schedule j227a-b"
wait_for 'PAUSED'
keys k k k; i=0; while [ $i -lt 80 ]; do keys '>'; i=$((i + 1)); done
wait_for 'The schedule is done'
keys s
wait_for 'saved to evsim-drive-'
saved=$(ls evsim-drive-*.evrec 2>/dev/null | head -1)
keys q
wait_for 'DONE'
grep -q '^result ' "$saved" && "$E" replay --batch "$saved" --summary >/dev/null 2>w.err && [ ! -s w.err ]
ok $? "a finished drive saved from the end panel replays bit for bit (its result met)" "$(cat w.err)" "$(screen)"

# Played back in the dashboard: the recording drives; seek; to its end.
start "$E replay $saved --paused"
wait_for 'replay of testbed.deck' && wait_for 'PAUSED'
keys k
wait_for 'a replay: the recording drives'
ok $? "evsim replay plays it in the dashboard, where the recording has the wheel" "$(screen)"
keys Right
wait_for 'at 10.0 s' && wait_for 't 10.0 s'
ok $? "Right seeks 10 s ahead" "$(screen)"
keys Left
wait_for 'at 0.0 s'
ok $? "Left seeks back" "$(screen)"
keys Right Right Right Right Right Right Right Right
wait_for 'The schedule is done'
ok $? "and it plays to the end" "$(screen)"
keys q
wait_for 'DONE'
grep -q 'EXIT=0' "$tmp/screen"
ok $? "a replay quits without asking (nothing to lose)" "$(screen)"

# --- The history. ---
"$E" run --schedule j227a-b --controller micro:2 --summary >/dev/null 2>&1
"$E" run --schedule j227a-b --controller operator --summary >/dev/null 2>&1
"$E" history --wide >h.txt 2>h.err
rc=$?
[ $rc -eq 0 ] && grep -q 'micro 2' h.txt && grep -q 'LQR case 8' h.txt && grep -q ' schedule ' h.txt \
    && grep -q '^ *[0-9]*  [0-9-]* [0-9:]*  drive ' h.txt && grep -q 'evsim-drive-.*\.evrec' h.txt
ok $? "evsim history --wide lists every finished run and drive, with the recording saved" "$(cat h.txt h.err)"
"$E" history >h80.txt 2>&1
wide=$(awk 'length($0) > 80' h80.txt | wc -l)
[ "$wide" -eq 0 ] && grep -q 'micro 2' h80.txt && head -1 h80.txt | grep -q 'driver'
ok $? "evsim history fits 80 columns" "$(cat h80.txt)"
"$E" history --driver micro --json >hj.txt 2>&1
head -c 2 hj.txt | grep -q '^\[{' && grep -q '"driver": "micro 2"' hj.txt && ! grep -q '"driver": "operator"' hj.txt \
    && grep -q '"j2951": {"er": ' hj.txt && grep -q '"deck_hash": "[0-9a-f]\{16\}"' hj.txt
ok $? "history --driver micro --json: only the microcomputer's runs, as JSON" "$(head -c 600 hj.txt)"
XDG_DATA_HOME="$tmp/fresh" "$E" history >f.txt 2>&1
grep -q 'no runs kept yet' f.txt && [ -f "$tmp/fresh/evsim/history.sqlite" ]
ok $? "a first use creates the database" "$(cat f.txt)"
mkdir -p "$tmp/junk/evsim" && yes 'not a database' | head -300 >"$tmp/junk/evsim/history.sqlite"
XDG_DATA_HOME="$tmp/junk" "$E" run --summary >/dev/null 2>j.err
rc1=$?
XDG_DATA_HOME="$tmp/junk" "$E" history >/dev/null 2>j2.err
rc2=$?
[ $rc1 -eq 0 ] && grep -q 'not kept in the history' j.err && [ $rc2 -eq 1 ] && grep -q 'history.sqlite' j2.err
ok $? "a corrupt database: runs go on with a warning, history says what is wrong" "rc $rc1 $rc2" "$(cat j.err j2.err)"

start "$E --schedule j227a-b --paused"
wait_for 'PAUSED'
keys h
wait_for 'Any key closes' 'history: this deck and schedule' 'you ' 'micro 2' 'operator' 'change %'
ok $? "h shows your drives beside the controllers' runs, in Table IV's shape" "$(screen)"
keys x g
wait_for 'racing your best' && wait_for 'ghost'
ok $? "g races your best saved drive as a ghost" "$(screen)"
keys g
wait_for 'no ghost'
ok $? "g again drops it" "$(screen)"
keys q
wait_for 'DONE'
start "$E --schedule j227a-b --paused --ghost $saved"
wait_for 'racing evsim-drive-' && ! grep -q 'no longer drives' "$tmp/screen"
ok $? "--ghost FILE races a recording" "$(screen)"
keys '>' '>' '>' '>' '>' '>' '>' '>' '>' '>'
wait_for 't 10\.0 s' '┄┄ ghost'
tm capture-pane -e -p -t t >"$tmp/attrs"
LC_ALL=C grep -Eq "$(printf '\033')\\[38;5;(133|219)m($(printf '\033')\\[[0-9;]*m)*$(printf '\342')[$(printf '\240-\243')]" "$tmp/attrs"
ok $? "the ghost is a line of its own: dashed in the legend, magenta on the trace" "$(cat -v "$tmp/attrs" | head -20)"
keys q
wait_for 'Quit\?' && keys y
wait_for 'DONE'
# A recording whose drive went otherwise (as one made by another evsim may):
# the ghost still runs, and the status line says it is not the drive that was.
sed 's/^\(result [0-9]* [^ ]* \)[^ ]*/\199.5/' "$saved" >"$tmp/other.evrec"
start "$E --schedule j227a-b --paused --ghost $tmp/other.evrec"
wait_for 'racing other\.evrec' 'no longer drives as it went'
ok $? "a ghost that no longer drives as it went says so" "$(screen)" "$(grep '^result' "$tmp/other.evrec")"
keys q
wait_for 'DONE'

# --- kill -9 mid-drive: the journal, recovery. ---
DATA="$tmp/crash"
start "XDG_DATA_HOME=$DATA $E --paused"
wait_for 'PAUSED'
keys k k k; for i in 1 2 3 4 5 6 7 8 9 10 11 12; do keys '>'; done
wait_for 't 12.0 s'
sleep 0.3
kill -9 "$(dash_pid)"
wait_for 'DONE'
ls "$DATA"/evsim/journal/drive-*.journal >/dev/null 2>&1
ok $? "a drive killed with -9 leaves its journal" "$(ls -R "$DATA" 2>&1)"
start "XDG_DATA_HOME=$DATA $E"
wait_for 'a drive was cut short' 'over FUDS, stopped at 12\.0 s'
ok $? "the next start offers to recover it" "$(screen)"
keys r
wait_for 'recovered at 12.0 s' && wait_for 'PAUSED' && wait_for 'pedal .* 3 of 5'
ok $? "r recovers it where it stopped, paused, with the pedal as it was" "$(screen)"
keys '>'
wait_for 't 13.0 s'
ok $? "and the drive goes on" "$(screen)"
keys q
wait_for 'Quit\?' && keys y
wait_for 'DONE'
! ls "$DATA"/evsim/journal/drive-*.journal >/dev/null 2>&1
ok $? "quitting it leaves no journal behind" "$(ls -R "$DATA" 2>&1)"
start "XDG_DATA_HOME=$DATA $E --paused"
wait_for 'PAUSED' && ! grep -q 'cut short' "$tmp/screen"
ok $? "and the next start asks nothing" "$(screen)"
keys k '>' '>'
wait_for 't 2.0 s'
kill -9 "$(dash_pid)"
wait_for 'DONE'
orphan=$(ls "$DATA"/evsim/journal/drive-*.journal 2>/dev/null | head -1)
start "XDG_DATA_HOME=$DATA $E --paused"
wait_for 'a drive was cut short'
keys d
wait_for 'discarded'
[ -n "$orphan" ] && [ ! -e "$orphan" ]
ok $? "d discards a cut-short drive" "$orphan" "$(screen)"

done_testing
