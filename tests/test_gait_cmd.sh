#!/usr/bin/env bash
# horse gait: a gait at a speed between the table's, from the paper-valued family's
# verified branch, passes the paper's test after 5 s and again over the 45 cycles
# after 40 s (horse check --also-transient 40 --also-cycles 45); a speed outside the
# verified stable ranges is refused with the ranges named; bad input exits 2 and
# writes nothing.
#   tests/test_gait_cmd.sh PATH/TO/horse SOURCE_DIR UNSTABLE_U U...
set -u
horse=${1:?usage: test_gait_cmd.sh PATH/TO/horse SOURCE_DIR UNSTABLE_U U...}
root=${2:?usage: test_gait_cmd.sh PATH/TO/horse SOURCE_DIR UNSTABLE_U U...}
unstable=${3:?usage: test_gait_cmd.sh PATH/TO/horse SOURCE_DIR UNSTABLE_U U...}
shift 3
horse=$(cd "$(dirname "$horse")" && pwd)/$(basename "$horse")
. "$root/tests/lib.sh"
make_work test_gait_cmd
cd "$root" || exit 1

run() { local want=$1 what=$2; shift 2; run_horse "$want" "$what" gait "$@"; } # STATUS DESCRIPTION ARGS...

run 0 "--help" --help
contains "$work/out" "usage: horse gait" "--help prints the usage"
run 2 "no --speed" --out "$work/g.ini"
contains "$work/err" "--speed" "the missing --speed is named"
run 2 "no --out" --speed 5.5
run 2 "a table with no gaits" --speed 5.5 --table "$work" --out "$work/g.ini"
contains "$work/err" "no two gait files" "the empty table is named"
run 2 "a speed outside the stable ranges" --speed "$unstable" --out "$work/g.ini"
contains "$work/err" "verified stable only for U in" "the stable ranges are named"
run 2 "a speed off the branch, even with --unverified" --speed 9.5 --unverified --out "$work/g.ini"
contains "$work/err" "covers U" "the branch's range is named"
run 2 "the branch as --out" --speed 5.5 --out experiments/continuation/gallop-branch.csv
check "bad input wrote no gait" test ! -e "$work/g.ini"

run 0 "--unverified writes a gait where the branch is not verified stable" --speed "$unstable" \
    --unverified --out "$work/g-unverified.ini"
contains "$work/g-unverified.ini" "NOT both verified stable" "the file says it is not verified"
rm -f "$work/g-unverified.ini"

for u in "$@"; do
    run 0 "a gait at $u m/s" --speed "$u" --out "$work/g-$u.ini"
    "$horse" check "$work/g-$u.ini" --also-transient 40 --also-cycles 45 >"$work/check-$u" 2>&1
    rc=$?
    if [ $rc -eq 0 ]; then pass; else
        fail "the gait at $u m/s does not pass horse check after 5 s and 40 s (exit $rc)"
        grep '^verdict' "$work/check-$u" | sed 's/^/    /' >&2
    fi
done
report
