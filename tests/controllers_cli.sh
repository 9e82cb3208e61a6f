#!/bin/sh
# controllers_cli.sh - `evsim lqr`, `evsim compare` and `evsim run --controller`
# as a user meets them: Table VI's gains in text and JSON, the reduced plant's
# responses, Table IV's and VII's shapes and the findings the model bears out,
# drive quality in the run's JSON, Table VII on the reduced plant against an
# independent simulation, and bad arguments with exit status 2.
. "$EVSIM_SRCDIR/tests/tap.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

num() { sed -n "s/.*\"$1\": \\([-0-9.e]*\\).*/\\1/p"; }

"$EVSIM" lqr >"$tmp/t" 2>&1
rc=$?
[ "$rc" -eq 0 ] && [ "$(grep -c '^ *[1-8] ' "$tmp/t")" -eq 8 ] && grep -q -- '-60.80, -2.03' "$tmp/t" \
    && grep -q -- '-5.25 + j3.90, -5.25 - j3.90' "$tmp/t"
ok $? "lqr prints Table VI's eight cases" "$(cat "$tmp/t")"

"$EVSIM" lqr --json >"$tmp/j" 2>&1
n=$(grep -o '"case": [0-9]' "$tmp/j" | wc -l)
[ "$n" -eq 8 ] && grep -q '^\[{' "$tmp/j" && grep -q '"eigenvalues": \[{"re": ' "$tmp/j"
ok $? "lqr --json prints an array of eight objects" "$(cat "$tmp/j")"

"$EVSIM" lqr --case 3 --json >"$tmp/c3" 2>&1
k1=$(num k1 <"$tmp/c3")
k2=$(num k2 <"$tmp/c3")
awk -v a="$k1" -v b="$k2" 'BEGIN { exit !(a > 0.937 && a < 0.939 && b > 9.155 && b < 9.157) }' \
    && grep -q '^{"case": 3, "q11": 1, "q22": 100, "r": 1,' "$tmp/c3"
ok $? "lqr --case 3 --json: K1* 0.938, K2* 9.156 (Table VI: 0.937, 9.155)" "$(cat "$tmp/c3")"

"$EVSIM" lqr --q11 5 --q22 50 --r 2 --json >"$tmp/w" 2>&1
grep -q '"case": null, "q11": 5, "q22": 50, "r": 2,' "$tmp/w" && grep -q '"residual": ' "$tmp/w"
ok $? "lqr takes weights of one's own" "$(cat "$tmp/w")"

"$EVSIM" lqr --case 3 --step --duration 5 --dt 0.5 >"$tmp/s" 2>&1
rows=$(grep -c '^ *[0-9]' "$tmp/s")
last=$(tail -n 1 "$tmp/s" | awk '{ print $3 }')
[ "$rows" -eq 11 ] && awk -v v="$last" 'BEGIN { exit !(v > 39.99 && v < 40.01) }'
ok $? "lqr --step prints the time series and settles at 40 km/h" "$(cat "$tmp/s")"

"$EVSIM" lqr --case 1 --hill --duration 20 --dt 1 >"$tmp/h" 2>&1
low=$(awk '!/^#/ { if (m == "" || $3 < m) m = $3 } END { print m }' "$tmp/h")
awk -v v="$low" 'BEGIN { exit !(v < 39 && v > 37) }'
ok $? "lqr --hill sags under the 3 % hill (case 1: $low km/h)" "$(cat "$tmp/h")"

"$EVSIM" compare --json >"$tmp/cmp" 2>&1
rc=$?
rows4=$(grep -o '"driver": "[a-z]*", "states": [0-9]*' "$tmp/cmp" | wc -l)
# The full vehicle's Table VII, before the reduced plant's.
sed 's/, "table7_reduced".*//' "$tmp/cmp" >"$tmp/cmp7"
rows7=$(grep -o '"driver": "lqr", "case": [138], "segment": "[a-z]*"' "$tmp/cmp7" | wc -l)
[ "$rc" -eq 0 ] && [ "$rows4" -eq 9 ] && [ "$rows7" -eq 6 ] && grep -q '^{"table4": \[' "$tmp/cmp"
ok $? "compare --json has Table IV's nine cells and Table VII's six" "$(cat "$tmp/cmp")"

# One field of a table-4 cell, or of a table-7 cell.
cell4() { grep -o "{\"driver\": \"$1\", \"states\": $2,[^}]*}" "$tmp/cmp" | num "$3"; }
cell7() { grep -o "{\"driver\": \"lqr\", \"case\": $1, \"segment\": \"$2\",[^}]*}" "$tmp/cmp7" | num "$3"; }
less() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a < b) }'; }

for st in 3 6 256; do
    less "$(cell4 micro $st sigma_kmh)" "$(cell4 operator $st sigma_kmh)"
    ok $? "on $st states the microcomputer tracks better than the operator"
    less "$(cell4 operator $st range_km)" "$(cell4 micro $st range_km)"
    ok $? "on $st states the microcomputer goes further than the operator"
done
for f in operator micro schedule; do
    less "$(cell4 $f 3 range_km)" "$(cell4 $f 6 range_km)"
    ok $? "the $f goes further on 6 states than on 3"
done
for f in micro schedule; do
    less "$(cell4 $f 6 motor_km_per_kwh)" "$(cell4 $f 256 motor_km_per_kwh)"
    ok $? "on the report's basis the $f goes further on 256 states than on 6"
done
for f in operator micro schedule; do
    used=""
    for st in 3 6 256; do
        [ "$(cell4 $f $st engine_kwh)" = "0" ] || used="$used $st"
    done
    [ -z "$used" ]
    ok $? "the $f's runs leave the built-in deck's hybrid engine out" "engine used on:$used"
done
[ "$(cell4 operator 3 range_change_pct)" = "0" ]
ok $? "range change is measured against the operator on 3 states"
less "$(cell7 1 urban energy_kwh)" "$(cell7 3 urban energy_kwh)" \
    && less "$(cell7 1 urban energy_kwh)" "$(cell7 8 urban energy_kwh)"
ok $? "LQR case 1 uses the least energy on the urban segment"
less "$(cell7 3 urban rms_kmh)" "$(cell7 1 urban rms_kmh)" && less "$(cell7 8 urban rms_kmh)" "$(cell7 1 urban rms_kmh)"
ok $? "LQR cases 3 and 8 track better than case 1"

"$EVSIM" compare >"$tmp/ct" 2>&1
grep -q "Table IV" "$tmp/ct" && grep -q "Table VII" "$tmp/ct" && grep -q "^micro " "$tmp/ct"
ok $? "compare prints both tables" "$(cat "$tmp/ct")"

for c in operator micro:1 micro:2 micro:3 lqr:1 lqr:3 lqr:8; do
    "$EVSIM" run --controller "$c" --json >"$tmp/r" 2>&1
    grep -q '"increments": 10952' "$tmp/r" && grep -q '"violations": [0-9]' "$tmp/r" \
        && grep -q '"j2951": {"er": [-0-9.e]*, "dr": [-0-9.e]*, "eer": [-0-9.e]*, "ascr": [-0-9.e]*, "iwr": [-0-9.e]*, "rmsse_kmh": [0-9.e]*}' "$tmp/r"
    ok $? "run --controller $c drives the FUDS at 8 Hz and judges the drive" "$(cat "$tmp/r")"
done

"$EVSIM" run --controller micro:2 --summary >"$tmp/rs" 2>&1
grep -q "DRIVEN BY micro 2 ON 6 STATES, SAMPLED AT 8 HZ" "$tmp/rs" && grep -q "TOLERANCE BAND VIOLATIONS" "$tmp/rs" \
    && grep -q "SAE J2951: ER" "$tmp/rs"
ok $? "the report names the driver and the drive quality" "$(cat "$tmp/rs")"
# On the deck's own stage the report names it in the stage kind's words.
"$EVSIM" run --controller operator --summary --no-history >"$tmp/rd" 2>&1
"$EVSIM" run "$EVSIM_SRCDIR/decks/testbed-chopper.deck" --controller operator --summary \
    --no-history >"$tmp/rc" 2>&1
grep -q "^DRIVEN BY operator ON THE DECK'S BATTERY SWITCHING (5 STEPS), SAMPLED AT 8 HZ$" \
    "$tmp/rd" && grep -q "^DRIVEN BY operator ON THE DECK'S CHOPPER, SAMPLED AT 8 HZ$" "$tmp/rc" \
    && ! grep -q "ON 0 STATES" "$tmp/rd" "$tmp/rc"
ok $? "the report names the deck's own stage it drives on" "$(grep DRIVEN "$tmp/rd" "$tmp/rc")"

level=$("$EVSIM" run --json | num battery_kwh)
hill=$("$EVSIM" run --hill 2:2:4 --json | num battery_kwh)
less "$level" "$hill"
ok $? "a 4 % hill costs energy ($level against $hill kWh)"

# Table VII on the reduced plant: each figure of `lqr --segment` within 0.5 %
# of an independent simulation (tests/lqr_segment_ref.c: its own Riccati
# solution, FUDS reading, RK4 and quadrature), and the report's ordering.
"$EVSIM_LQR_REF" "$EVSIM_SRCDIR/decks/udds.csv" >"$tmp/ref" 2>&1
ok $? "the independent simulation of the reduced plant runs" "$(cat "$tmp/ref")"
for seg in urban cruise; do
    for c in 1 3 8; do
        "$EVSIM" lqr --case $c --segment $seg --json >"$tmp/seg" 2>&1
        rc=$?
        set -- $(awk -v c=$c -v s=$seg '$1 == c && $2 == s { print $3, $4, $5 }' "$tmp/ref")
        rms=$(num rms_kmh <"$tmp/seg")
        eff=$(num effort_v2s <"$tmp/seg")
        absu=$(num abs_u_vs <"$tmp/seg")
        [ "$rc" -eq 0 ] && [ $# -eq 3 ] && grep -q "^{\"case\": $c, \"segment\": \"$seg\", \"plant\": \"reduced\", \"seconds\": 300," "$tmp/seg" \
            && awk -v a="$rms" -v b="$1" -v c="$eff" -v d="$2" -v e="$absu" -v f="$3" '
                function near(x, y) { return x != "" && y > 0 && x / y > 0.995 && x / y < 1.005 }
                BEGIN { exit !(near(a, b) && near(c, d) && near(e, f)) }'
        ok $? "lqr --case $c --segment $seg: rms $rms, effort $eff, |u| $absu (independent: $*)" \
            "$(cat "$tmp/seg")"
        eval "rms_${c}_$seg=\$rms"
    done
    less "$(eval echo \$rms_3_$seg)" "$(eval echo \$rms_8_$seg)" \
        && less "$(eval echo \$rms_8_$seg)" "$(eval echo \$rms_1_$seg)"
    ok $? "on the $seg segment case 3 tracks best, case 8 next, case 1 worst (Table VII's order)"
done
"$EVSIM" lqr --case 8 --segment cruise >"$tmp/segt" 2>&1
grep -q '^# Table VII on the reduced-order plant (Eq 60-64), from rest, u unclamped: case 8, cruise (88 km/h for 300 s)$' "$tmp/segt" \
    && grep -q '^rms_kmh  *2\.09[0-9]* ' "$tmp/segt" && grep -q '^effort_v2s  *[0-9.]* ' "$tmp/segt" \
    && grep -q '^abs_u_vs  *[0-9.]* ' "$tmp/segt"
ok $? "lqr --segment prints its figures as text, named" "$(cat "$tmp/segt")"
"$EVSIM" lqr --q11 1 --q22 100 --r 1 --segment urban --json >"$tmp/segw" 2>&1
[ "$(num rms_kmh <"$tmp/segw")" = "$rms_3_urban" ] && grep -q '^{"case": null, "q11": 1, "q22": 100, "r": 1, "segment": "urban"' "$tmp/segw"
ok $? "lqr --segment takes weights of one's own (case 3's give case 3's figures)" "$(cat "$tmp/segw")"
red() { grep -o "{\"driver\": \"lqr\", \"case\": $1, \"segment\": \"$2\", \"plant\": \"reduced\",[^}]*}" "$tmp/cmp" | num "$3"; }
[ "$(red 3 urban rms_kmh)" = "$rms_3_urban" ] && [ "$(red 1 cruise rms_kmh)" = "$rms_1_cruise" ] \
    && [ "$(red 8 urban report_rms_kmh)" = "1.9" ] && [ "$(red 3 cruise report_rms_kmh)" = "0.96" ] \
    && [ "$(grep -o '"plant": "reduced"' "$tmp/cmp" | wc -l)" -eq 6 ]
ok $? "compare --json gives the reduced plant's Table VII beside the report's figures" "$(cat "$tmp/cmp")"
grep -q "^the LQR cases in the full vehicle" "$tmp/ct" && grep -q "^the same cases on the reduced-order plant" "$tmp/ct" \
    && grep -q "is of a measure it does$" "$tmp/ct"
ok $? "compare labels the full vehicle's Table VII and the reduced plant's" "$(cat "$tmp/ct")"

bad "--segment takes urban or cruise, not 'hill'" lqr --case 1 --segment hill
bad "--step, --hill and --segment need a --case or weights" lqr --segment urban
bad "give one of --step, --hill and --segment" lqr --case 1 --segment urban --step
bad "--case takes 1 to 8" lqr --case 9
bad "weights of one's own need all" lqr --q11 1
bad "the weights need q11 >= 0" lqr --q11 1 --q22 1 --r 0
bad "expected operator, micro:1" run --controller pilot
bad "expected 3, 6 or 256" run --states 4
bad "expected a grade from -30 to 30" run --grade 45
bad "expected START_KM:LENGTH_KM:PCT" run --hill 1:2
bad "unknown option '--fast'" compare --fast
done_testing
