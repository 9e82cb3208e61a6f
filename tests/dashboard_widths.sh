#!/bin/sh
# dashboard_widths.sh - the dashboard read at 80, 120 and 200 columns: the
# whole drive's picture across the screen's whole width, zoomed and panned
# with + - Left Right Home; the strip of how far off the schedule each
# stretch was; who drove which stretch, micro 1 and LQR 8 told apart by
# name; and no text cut: every figure of the summary, the title and the
# status line (a long message too) ends as it should, whole.
. "$EVSIM_SRCDIR/tests/tap.sh"
tmp=$(mktemp -d)
. "$EVSIM_SRCDIR/tests/tmux.sh"

need_tmux

E="$EVSIM"

# The summary's figures as they end, whole: each value runs to two spaces
# or the line's end, in one of its forms.
whole_summary() {
    for re in 'driven by +you 100 %' \
        'time +[0-9.]+ s, [0-9.]+ km' \
        'battery +[0-9.]+ kWh(, [0-9.]+ % used)?' \
        'motor +[0-9.]+ kWh(, engine [0-9.]+( kWh)?)?' \
        'cost +\$[0-9.]+/km(, fuel \$[0-9.]+)?' \
        'off by +rms [0-9.]+, max [0-9.]+( km/h)?' \
        'band +[0-9]+ out, [0-9.]+ s' \
        'behind +[0-9]+ s( at full power| flat out)?, [0-9.]+ km/h' \
        'J2951 % +ER [-+][0-9.]+ DR [-+][0-9.]+ EER ([-+][0-9.]+|none)' \
        'J2951 +ASCR [-+][0-9.]+ %, IWR [-+][0-9.]+ %' \
        'RMSSE +[0-9.]+ km/h( \(J2951.s\))?'; do
        grep -Eq "(^| )$re( {2,}|$)" "$tmp/screen" || { echo "not whole: $re"; return 1; }
    done
}

for size in 80x24 120x40 200x60; do
    cols=${size%x*}
    # A car that cannot keep up (us06 at full pedal): violations, and, on a
    # line of its own, how long and how far below the band at full power it
    # was, which the band's rule excuses.
    start $size "$E --schedule us06 --paused"
    wait_for 't 0\.0 s' && keys 9 && wait_for 'pedal .* 5 of 5' && keys p
    keys + + + + + + + + + +
    wait_for 'The schedule is done: the whole drive' 'RMSSE' 'q quit *$'
    ok $? "$size: the drive's end, its whole picture" "$(screen)"
    whole_summary >"$tmp/why"
    ok $? "$size: every figure of the summary ends whole" "$(cat "$tmp/why")" "$(screen)"
    # The picture spans the screen: the time axis's "s" in the last column
    # but one, the strip of deviation beneath reaching as far.
    axis=$(grep '^    └' "$tmp/screen" | head -1)
    off=$(grep '^off  ' "$tmp/screen" | head -1 | sed 's/ *$//')
    [ "$(printf '%s' "$axis" | sed 's/ *$//' | wc -m)" -eq $((cols - 1)) ] \
        && printf '%s' "$axis" | grep -q 's *$' \
        && [ "$(printf '%s' "$off" | wc -m)" -ge $((cols * 9 / 10)) ] \
        && printf '%s' "$off" | grep -q '█'
    ok $? "$size: the picture and its deviation strip take the full width" "$axis" "$off"
    tail -1 "$tmp/screen" | grep -Eq '^ r drive again .*q quit *$'
    ok $? "$size: the status line's keys end whole" "$(tail -1 "$tmp/screen")"
    keys +
    wait_for 'The schedule is done: 150 to 450 s of the drive.s 600'
    ok $? "$size: + zooms the picture in about its middle" "$(screen)"
    keys Right
    wait_for 'The schedule is done: 225 to 525 s of the drive.s 600'
    ok $? "$size: Right pans it a quarter" "$(screen)"
    keys Left Left
    wait_for 'The schedule is done: 75 to 375 s of the drive.s 600'
    ok $? "$size: Left pans it back" "$(screen)"
    keys -
    wait_for 'The schedule is done: the whole drive'
    ok $? "$size: - zooms out to the whole drive" "$(screen)"
    keys + + Home
    wait_for 'The schedule is done: the whole drive' 'the whole drive: \+ zooms in'
    ok $? "$size: Home shows it all" "$(screen)"
    keys q y
done

# Who drove: micro 1 most of it, LQR 8 its last seconds, each named.
for size in 80x24 200x60; do
    start $size "$E --schedule j227a-b --paused"
    wait_for 't 0\.0 s' && keys c && wait_for 'driver: micro 1'
    i=0
    while [ $i -lt 64 ]; do keys '>'; i=$((i + 1)); done
    wait_for 't 64\.0 s' && keys l l l && wait_for 'driver: LQR case 8' && keys p + + + +
    wait_for 'The schedule is done' '^who '
    who=$(grep '^who ' "$tmp/screen")
    printf '%s' "$who" | grep -Eq '^who  micro 1 .* (LQR case 8|LQR 8|L8) *$'
    ok $? "$size: the who strip names micro 1 and LQR 8 apart" "$who"
    keys q y
done

# A long name and a long message, whole at 80 columns: the title says the
# driver shorter, and a controller's printed line takes two rows.
mkdir -p "$tmp/controllers/of/someone/with/a/long/path"
long="$tmp/controllers/of/someone/with/a/long/path/a-controller-with-a-long-name.lua"
cat >"$long" <<'LUA'
local said = false
function control(s)
  if s.t > 1 and not said then
    said = true
    print("the gain is scheduled on speed and on the state of charge, which is past its table's last row")
  end
  return 0.3, 0
end
LUA
start 120x40 "$E --paused --controller lua:$long"
wait_for 't 0\.0 s' && head -1 "$tmp/screen" \
    | grep -Eq 'driver: lua a-controller-with-a-long-name\.lua +1× PAUSED +t 0\.0 s *$'
ok $? "120x40: the title names a long-pathed controller by its file, whole" "$(head -1 "$tmp/screen")"
keys q
start 80x24 "$E --paused --controller lua:$long"
wait_for 't 0\.0 s' && head -1 "$tmp/screen" | grep -Eq ' driver: lua +1× PAUSED +t 0\.0 s *$'
ok $? "80x24: there, shorter by rule, still whole" "$(head -1 "$tmp/screen")"
keys '>' '>'
wait_for 'past its table' && tail -2 "$tmp/screen" | tr '\n' ' ' | sed 's/  */ /g' \
    | grep -q "a-controller-with-a-long-name.lua: the gain is scheduled on speed and on the state of charge, which is past its table's last row"
ok $? "80x24: a message longer than the status line is whole on two rows" "$(tail -3 "$tmp/screen")"
keys q y

done_testing
