# tap.sh - TAP output for evsim's shell tests (sourced).
# ok CONDITION-STATUS NAME [DIAGNOSTIC...]: one test line; plan at the end with done_testing.
tap_n=0
tap_failed=0
# Each test's history and journals in a directory of its own, outside the
# tree and the user's; done_testing removes it.
tap_data=$(mktemp -d "${TMPDIR:-/tmp}/evsim-test.XXXXXX")
XDG_DATA_HOME=$tap_data
export XDG_DATA_HOME

ok() {
    status=$1
    name=$2
    shift 2
    tap_n=$((tap_n + 1))
    if [ "$status" -eq 0 ]; then
        echo "ok $tap_n - $name"
    else
        echo "not ok $tap_n - $name"
        tap_failed=$((tap_failed + 1))
        for line in "$@"; do
            printf '%s\n' "$line" | sed 's/^/# /'
        done
    fi
}

# skip NAME REASON: a test that cannot run here, and why (TAP's SKIP).
skip() {
    tap_n=$((tap_n + 1))
    echo "ok $tap_n - $1 # SKIP $2"
}

done_testing() {
    echo "1..$tap_n"
    rm -rf "$tap_data"
    [ "$tap_failed" -eq 0 ]
}

# Did a sanitizer or a crash leave its mark in this output?
sanitizer_clean() {
    ! grep -q -e 'AddressSanitizer' -e 'LeakSanitizer' -e 'runtime error:' -e 'Segmentation' "$@"
}

# bad WANT ARGS...: one test that `evsim ARGS` exits with status 2 and says
# WANT, with no sanitizer's mark (its output is left in $tmp/bad).
bad() {
    want=$1
    shift
    "$EVSIM" "$@" >"$tmp/bad" 2>&1
    rc=$?
    [ "$rc" -eq 2 ] && grep -q -- "$want" "$tmp/bad" && sanitizer_clean "$tmp/bad"
    ok $? "evsim $* fails with status 2: $want" "status $rc" "$(cat "$tmp/bad")"
}

# on_small_fs DIR SIZE SCRIPT [ARG...]: sh -c SCRIPT with DIR a file system
# of its own of SIZE (tmpfs), $0 in the script and ARGs after it, in a mount
# namespace that goes with it (a user namespace too for anyone but root).
on_small_fs() {
    small_dir=$1
    small_size=$2
    small_script=$3
    shift 3
    small_ns=-m
    [ "$(id -u)" -eq 0 ] || small_ns=-rm
    unshare $small_ns sh -c "mount -t tmpfs -o size=$small_size evsim-test \"\$0\" || exit
$small_script" "$small_dir" "$@"
}
