#!/usr/bin/env bash
# horse scan (docs/orbit.md, "The stability map"): bad input exits 2 and writes nothing;
# one value on the paper-valued family's branch point 10 (U 6.009 m/s, started on the
# branch's cycle) gives the leading multiplier that horse continue --verify found there
# (within 0.03 with 12 strides fitted, where the committed file used 40; both at
# 1e-10); and the committed stability maps hold together: their boundaries are bisected
# to +-25 N m/rad, and at k_neck 1000 the paper-valued map agrees within 0.02 with the
# crossing scan (another start, other strides and accuracy) at the speeds both have.
#   tests/test_scan.sh PATH/TO/horse SOURCE_DIR
set -u
horse=${1:?usage: test_scan.sh PATH/TO/horse SOURCE_DIR}
root=${2:?usage: test_scan.sh PATH/TO/horse SOURCE_DIR}
horse=$(cd "$(dirname "$horse")" && pwd)/$(basename "$horse")
. "$root/tests/lib.sh"
make_work test_scan
cd "$root" || exit 1

run() { local want=$1 what=$2; shift 2; run_horse "$want" "$what" scan "$@"; } # STATUS DESCRIPTION ARGS...

g=experiments/gaits/gallop-6.0.ini
k=(--vary controller.k_neck --min 900 --max 1000 --step 100)
run 0 "--help" --help
contains "$work/out" "usage: horse scan" "--help prints the usage"
run 2 "no gait" "${k[@]}" --out "$work/s.csv"
run 2 "no --step" "$g" --vary controller.k_neck --min 900 --max 1000 --out "$work/s.csv"
contains "$work/err" "are required" "the missing option is named"
run 2 "an unknown key" "$g" --vary controller.k_necks --min 900 --max 1000 --step 100 --out "$work/s.csv"
contains "$work/err" "no number key of that name" "the unknown key is named"
run 2 "a key that is not a number" "$g" --vary sim.integrator --min 0 --max 1 --step 1 --out "$work/s.csv"
run 2 "--min above --max" "$g" --vary controller.k_neck --min 1000 --max 900 --step 100 --out "$work/s.csv"
run 2 "the gait's own value off the range" "$g" --vary controller.k_neck --min 300 --max 900 --step 100 --out "$work/s.csv"
contains "$work/err" "lies outside" "the gait's value is named"
run 2 "a grid outside the key's range" "$g" --vary controller.k_neck --min -100 --max 1000 \
    --step 100 --out "$work/s.csv"
contains "$work/err" "controller.k_neck must lie in" "the key and its range are named"
run 2 "the gait as --out" "$g" "${k[@]}" --out "$g"
run 2 "a negative step" "$g" --vary controller.k_neck --min 900 --max 1000 --step -100 --out "$work/s.csv"
check "bad input wrote nothing" test ! -e "$work/s.csv"

# One value on branch point 10, against horse continue --verify's estimate there.
branch=experiments/continuation/gallop-branch.csv
verified=experiments/continuation/gallop-branch-verified.csv
u=$(awk -F, '/^#/ { next } !h { h = 1; next } $1 == 10 { print $2 }' "$branch")
want=$(awk -F, '/^#/ { next } !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
                $1 == 10 { print $c["max_modulus_sim_a"] }' "$verified")
"$horse" gait --speed "$u" --unverified --out "$work/g.ini" >/dev/null 2>"$work/err" ||
    fail "horse gait --speed $u --unverified: $(cat "$work/err")"
run 0 "one value on branch point 10" "$work/g.ini" --vary controller.k_neck --min 1000 --max 1000 \
    --step 100 --strides 12 --out "$work/s.csv"
got=$(awk -F, '/^#/ { next } !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
               { print $c["verdict"], $c["max_modulus_a"], $c["max_modulus_b"] }' "$work/s.csv")
read -r verdict ma mb <<<"$got"
check "point 10 is stable (got '$got')" test "$verdict" = stable
check "estimates $ma and $mb lie within 0.03 of --verify's $want" \
    awk -v a="$ma" -v b="$mb" -v w="$want" 'BEGIN { d1 = a - w; d2 = b - w
        exit !(d1 < 0.03 && d1 > -0.03 && d2 < 0.03 && d2 > -0.03) }'
contains "$work/s.csv" "# written by: horse scan" "the file names the command"

# The committed maps.
for m in experiments/continuation/stability-map-paper.csv experiments/continuation/stability-map-soft-neck.csv; do
    if [ ! -f "$m" ]; then fail "no committed map $m (make stability-map)"; continue; fi
    bash experiments/scripts/stability_boundary.sh "$m" >"$work/b.csv" || fail "no boundary of $m"
    cmp -s "$work/b.csv" "${m%.csv}-boundary.csv" ||
        fail "${m%.csv}-boundary.csv is not the boundary of $m (make stability-map)"
    check "every boundary of $m is bisected to +-25 N m/rad" \
        awk -F, '/^#/ { next } !h { h = 1; next } { d = $3 - $4; if (d < 0) d = -d; if (d > 50.001) bad++ }
                 END { exit bad > 0 }' "$work/b.csv"
done
m=experiments/continuation/stability-map-paper.csv
x=experiments/continuation/gallop-crossings.csv
if [ -f "$m" ]; then
    n=$(awk -F, -v map="$m" '
        FNR == 1 { f++ }
        /^#/ { next }
        f == 1 && !h1 { for (i = 1; i <= NF; i++) c[$i] = i; h1 = 1; next }
        f == 1 { if ($c["value"] == 1000 && $c["bisected"] == 0 && $c["verdict"] ~ /stable/)
                     mod[sprintf("%.2f", $c["speed_m_per_s"])] = $c["max_modulus_a"]; next }
        f == 2 && !h2 { h2 = 1; next }
        f == 2 { u = sprintf("%.2f", $1); if (u in mod) { n++; d = mod[u] - $2; if (d < 0) d = -d
                     if (d > 0.02) { printf "U %s: map %s, crossing scan %s\n", u, mod[u], $2 > "/dev/stderr"; bad++ } } }
        END { print n + 0; exit bad > 0 }' "$m" "$x")
    rc=$?
    check "the map at k_neck 1000 agrees with the crossing scan within 0.02 ($n speeds)" test $rc -eq 0
    check "the map and the crossing scan share at least two speeds ($n)" test "$n" -ge 2
fi
report
