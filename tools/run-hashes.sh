#!/bin/sh
# tools/run-hashes.sh EVSIM [OUT] - a fingerprint of everything evsim computes,
# so that a change meant to leave behaviour alone (a refactor) can be shown to:
#
#     tools/run-hashes.sh ./evsim before.txt     # on the old build
#     tools/run-hashes.sh ./evsim after.txt      # on the new one
#     diff before.txt after.txt                  # nothing
#
# Each line is a SHA-256 of what one command printed (standard output, standard
# error and its exit status) and the command.  It covers every shipped deck
# (text and card) x every driver x both modes (the report, its table of
# increments, the JSON summary and the CSV trace), replays of recordings made by
# `run --record`, `compare --json`, `check`, `design`, a small sweep and the LQR
# command.  Run it from the top of a source tree; it keeps no history.
set -u
evsim=${1:?usage: tools/run-hashes.sh EVSIM [OUT]}
out=${2:-/dev/stdout}
case $evsim in /*) ;; *) evsim=$(pwd)/$evsim ;; esac

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export HOME="$work/home" XDG_DATA_HOME="$work/data" XDG_STATE_HOME="$work/state"
mkdir -p "$HOME"

# Print one line: the hash of a command's output and status, then the command.
hash_of() {
    { "$evsim" "$@" 2>&1; echo "exit $?"; } | sed "s|$work|WORK|g" >"$work/o"
    printf '%s  %s\n' "$(sha256sum <"$work/o" | cut -c1-16)" "$(echo "$*" | sed "s|$work|WORK|g")"
}

decks="decks/testbed.deck decks/testbed-electric.deck decks/testbed-chopper.deck
decks/testbed-design.deck decks/shunt-chopper-cvt.deck decks/testbed.card"
drivers="schedule operator micro:1 micro:2 micro:3 lqr:1 lqr:2 lqr:3 lqr:4 lqr:5 lqr:6 lqr:7 lqr:8
lua:decks/pi-speed.lua exec:python3_decks/pi-speed.py"

{
    for deck in $decks; do
        hash_of check "$deck"
        for mode in default 1983; do
            for d in $drivers; do
                if [ "$d" = schedule ]; then set -- ; else
                    set -- --controller "$(echo "$d" | tr _ ' ')" --controller-timeout 20
                fi
                hash_of run "$deck" --compat "$mode" --no-history "$@"
                hash_of run "$deck" --compat "$mode" --no-history --json "$@"
                hash_of run "$deck" --compat "$mode" --no-history --summary --csv - "$@"
            done
            hash_of compare "$deck" --compat "$mode" --json
            hash_of compare "$deck" --compat "$mode"
            hash_of design "$deck" --compat "$mode" --summary
            rec="$work/r.evrec"
            rm -f "$rec"
            "$evsim" run "$deck" --compat "$mode" --no-history --controller micro:3 \
                --record "$rec" >/dev/null 2>&1
            hash_of replay "$rec" --batch
            hash_of replay "$rec" --batch --json
        done
        for states in 3 6 256; do
            hash_of run "$deck" --states "$states" --controller lqr:3 --no-history --json
            hash_of run "$deck" --states "$states" --controller micro:2 --no-history --json
        done
        hash_of run "$deck" --schedule us06 --no-history --json
        hash_of run "$deck" --schedule hwfet --repeat 2 --grade 1 --wind 10 --no-history --json
        hash_of run "$deck" --hill 1:2:4 --gust 10:30 --no-history --json
        hash_of run "$deck" --repeat until-empty --no-history --summary
        hash_of sweep "$deck" --motor-kw 4:10:3 --battery-kg 300:500:100 --no-history --jobs 1
    done
    for c in 1 2 3 4 5 6 7 8; do
        hash_of lqr --case "$c" --json
        hash_of lqr --case "$c" --step
    done
    hash_of lqr --segment urban
    hash_of lqr --segment cruise
    # What evsim says when it refuses: every bad deck of the test corpus, and
    # a bad value, a bad option and a bad file for each command.
    for deck in tests/bad-decks/*.deck; do
        hash_of check "$deck"
        hash_of run "$deck" --no-history --json
    done
    hash_of run --grade 99 --no-history
    hash_of run --set motor.nonesuch=1 --no-history
    hash_of run --set motor.rated_power_kw=-3 --no-history
    hash_of run --schedule nonesuch --no-history
    hash_of run --schedule "$work/none.csv" --no-history
    hash_of run --states 7 --no-history
    hash_of run --controller micro:9 --no-history
    hash_of run --controller lua:"$work/none.lua" --no-history
    hash_of run --fast
    hash_of run --json --csv -
    hash_of run "$work/none.deck"
    hash_of compare --controller micro:2
    hash_of design --max-discharge 0
    hash_of lqr --case 9
    hash_of lqr --segment town
    hash_of history --limit 0
    hash_of sweep --motor-kw 10:4:1 --battery-kg 300:400:100 --no-history
    hash_of sweep --vary vehicle.nonesuch=1:2:1 --no-history
    hash_of sweep --motor-kw 4:6:1 --jobs 0 --no-history
    hash_of replay "$work/none.evrec" --batch
    "$evsim" run --no-history --grade 1 --record "$work/r.evrec" >/dev/null 2>&1
    sed 's/^step .*/step banana/' "$work/r.evrec" >"$work/bad.evrec"
    hash_of replay "$work/bad.evrec" --batch
    sed 's/^option --grade/option --fast/' "$work/r.evrec" >"$work/bad.evrec"
    hash_of replay "$work/bad.evrec" --batch
    hash_of replay "$work/r.evrec"
    hash_of help nonesuch
    hash_of nonesuch
} >"$out"
