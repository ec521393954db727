# The shell tests' harness: sourced by tests/test_*.sh. Counts checks and ends with the
# line "N passed, M failed" (report), which ctest's log and CI read.
# shellcheck shell=bash

passed=0
failed=0
pass() { passed=$((passed + 1)); }
fail() { failed=$((failed + 1)); echo "FAILED: $*" >&2; }

# check DESCRIPTION COMMAND...: passes when COMMAND exits 0.
check() {
    local what=$1
    shift
    if "$@"; then pass; else fail "$what"; fi
}

contains() { # FILE TEXT DESCRIPTION
    if grep -qF -- "$2" "$1"; then pass; else fail "$3: '$2' not in $1"; fi
}

# run_horse STATUS DESCRIPTION ARGS...: "$horse" ARGS exits STATUS; its stdout and
# stderr are kept in $run_out and $run_err (default $work/out, $work/err).
run_horse() {
    local want=$1 what=$2 out=${run_out:-$work/out} err=${run_err:-$work/err}
    shift 2
    "$horse" "$@" >"$out" 2>"$err"
    local got=$?
    if [ "$got" -eq "$want" ]; then pass; else
        fail "$what: exit $got, expected $want (horse $*)"
        sed 's/^/    stderr: /' "$err" >&2
    fi
}

# A scratch folder under TMPDIR, removed on exit: sets $work.
make_work() {
    work=$(mktemp -d "${TMPDIR:-/tmp}/$1.XXXXXX") || exit 1
    trap 'rm -rf "$work"' EXIT
}

# Prints the closing line; returns 1 when a check failed.
report() {
    echo "$passed passed, $failed failed"
    [ "$failed" -eq 0 ]
}
