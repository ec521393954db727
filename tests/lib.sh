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
