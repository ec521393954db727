#!/usr/bin/env bash
# horse regress and horse precision on the command line: bad input exits 2
# naming the problem; a quantity that moved fails (exit 1) naming the gait,
# the quantity and both values; a column this binary does not compute is
# named and skipped; settings that differ from the file's are refused.
# One gait run (the first row of tests/reference/results.csv, from GAIT_DIR).
# Usage: test_regress_cli.sh HORSE_BINARY SOURCE_DIR GAIT_DIR
set -u
horse=$1
src=$2
gaits=$3
results=$src/tests/reference/results.csv
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# expect STATUS PATTERN CMD...: exit status and a line of stdout+stderr.
expect() {
    local want=$1 pattern=$2
    shift 2
    "$@" >"$tmp/out" 2>&1
    local got=$?
    if [ "$got" -ne "$want" ]; then
        fail "$* exited $got, not $want"; sed 's/^/    /' "$tmp/out" | head -20
    elif ! grep -q -- "$pattern" "$tmp/out"; then
        fail "$*: no line matching '$pattern'"; sed 's/^/    /' "$tmp/out" | head -20
    else
        pass
    fi
}

# Bad input.
expect 2 "give one RESULTS.csv" "$horse" regress
expect 2 "unknown option" "$horse" regress "$results" --bogus
expect 2 "cannot open" "$horse" regress "$tmp/none.csv"
expect 2 "needs the gait files" "$horse" regress --write "$tmp/r.csv"
printf 'gait,integrator,accuracy,fixed_step_s,stride_frequency_hz\nx,merson,0.001,0.0004,2\n' >"$tmp/bad.csv"
expect 2 "has no tolerance column" "$horse" regress "$tmp/bad.csv" --gait-dir "$gaits"
expect 2 "no gait file given" "$horse" precision
expect 2 "--accuracies" "$horse" precision "$gaits/x.ini" --accuracies 1e-3,fast
expect 2 "--steps" "$horse" precision "$gaits/x.ini" --steps 1
[ ! -e "$tmp/r.csv" ] && pass || fail "regress --write left a file after bad input"

if [ ! -f "$results" ]; then
    fail "$results is missing (make reference writes it)"
else
    # The first gait only, its stride frequency moved by 100 tolerances, and
    # an extra column of a later quantity.
    awk -F, -v OFS=, '
        /^#/ { print; next }
        !h { for (i = 1; i <= NF; i++) col[$i] = i; print $0, "later_quantity", "tol_later_quantity"; h = 1; next }
        !done { $col["stride_frequency_hz"] += 100 * $col["tol_stride_frequency_hz"]; print $0, "0.5", "0.01"; done = 1 }
    ' "$results" >"$tmp/moved.csv"
    gait=$(awk -F, '!/^#/ && n++ == 1 { print $1 }' "$results")
    expect 1 "FAILED: $gait: stride_frequency_hz moved from" "$horse" regress "$tmp/moved.csv" --gait-dir "$gaits" --no-orbit
    grep -q "column 'later_quantity' is not computed by this binary" "$tmp/out" && pass ||
        fail "the unknown column was not named"
    grep -q "1 failed" "$tmp/out" && pass || fail "not exactly one quantity failed"
    # Settings that differ from the file's.
    sed 's/^\('"$gait"'\),merson,[^,]*,/\1,merson,1e-05,/' "$tmp/moved.csv" >"$tmp/acc.csv"
    expect 2 "regenerate the file" "$horse" regress "$tmp/acc.csv" --gait-dir "$gaits" --no-orbit
    # A gait the directory does not have.
    expect 2 "cannot open" "$horse" regress "$results" --gait-dir "$tmp"
fi
report
