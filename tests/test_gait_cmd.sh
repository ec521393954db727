#!/usr/bin/env bash
# horse gait: a gait at a speed between the table's, from a family's verified branch
# (U: the paper-valued family's; soft-neck:U the soft-neck family's, --family
# soft-neck), passes the paper's test after 5 s and again over the 45 cycles after 40 s
# (horse check --also-transient 40 --also-cycles 45); a speed outside the verified
# stable ranges is refused with the ranges named; --branch none writes the unknowns
# alone; bad input exits 2 and writes nothing.
#   tests/test_gait_cmd.sh PATH/TO/horse SOURCE_DIR UNSTABLE_U [soft-neck:]U...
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

run 2 "--family with --table" --family soft-neck --table experiments/gaits --speed 6 --out "$work/g.ini"
contains "$work/err" "not with --table" "the clash is named"
run 2 "an unknown family" --family soft --speed 6 --out "$work/g.ini"
contains "$work/err" "the families are paper and soft-neck" "the families are named"
run 2 "--branch none off the family's speeds" --branch none --speed 8.5 --out "$work/g.ini"
contains "$work/err" "spans U" "the family's span is named"
check "bad input wrote no gait" test ! -e "$work/g.ini"
run 0 "--branch none writes the unknowns at U" --table experiments/gaits/soft-neck --branch none \
    --speed 6.5 --out "$work/g-none.ini"
check "--branch none writes no [state]" bash -c "! grep -q '^\[state\]' '$work/g-none.ini'"
check "--branch none's unknowns lie between its neighbours'" awk '
    FNR == 1 { f++ } /^\[/ { s = ($0 ~ /^\[gait\]/) } s && $1 == "hind1_angle" { v[f] = $3 }
    END { exit !((v[1] - v[2]) * (v[1] - v[3]) < 0) }' "$work/g-none.ini" \
    experiments/gaits/soft-neck/gallop-6.4.ini experiments/gaits/soft-neck/gallop-6.8.ini

# The soft-neck family (make family-soft-neck): a member at every 0.1 m/s from 5.0 to 7.8,
# each passing horse check when the chain kept it, all sharing the table's fixed
# parameters (horse gait loads them as one family, or refuses).
fam=experiments/gaits/soft-neck-family
check "the soft-neck family has 29 members" test "$(ls "$fam"/gallop-*.ini 2>/dev/null | wc -l)" -eq 29
check "its chain kept every speed 5.0-7.8 m/s after horse check passed" awk -F, '
    NR > 1 && $9 == "passes" && $2 != "" { ok[$1] = 1 }
    END { for (k = 50; k <= 78; k++) if (!(sprintf("%.1f", k / 10) in ok)) exit 1 }' "$fam/chain.csv"
run 0 "--branch none on the soft-neck family (its members load as one family)" --table "$fam" \
    --branch none --speed 6.55 --out "$work/g-fam.ini"

for arg in "$@"; do
    u=${arg#*:}
    fam=()
    [ "$u" = "$arg" ] || fam=(--family "${arg%%:*}")
    run 0 "a gait at $u m/s${fam[*]:+ (${fam[*]})}" "${fam[@]}" --speed "$u" --out "$work/g-$u.ini"
    "$horse" check "$work/g-$u.ini" --also-transient 40 --also-cycles 45 >"$work/check-$u" 2>&1
    rc=$?
    if [ $rc -eq 0 ]; then pass; else
        fail "the gait at $u m/s does not pass horse check after 5 s and 40 s (exit $rc)"
        grep '^verdict' "$work/check-$u" | sed 's/^/    /' >&2
    fi
done
report
