#!/usr/bin/env bash
# horse continue --verify without the hours it costs: bad input exits 2 and writes
# nothing; --resume refuses a file made with other settings and, on the committed
# experiments/continuation/gallop-branch-verified.csv, has nothing to compute (no
# Newton, no Jacobian: seconds) and prints each point's verdict from the file; the
# committed file's spread and agree columns follow from its moduli and its tolerance
# (agree: the two simulated estimates within it, and of one kind).
# Usage: test_continuation_verify.sh HORSE_BINARY SOURCE_DIR
set -u
horse=$1
src=$2
branch=$src/experiments/continuation/gallop-branch.csv
verified=$src/experiments/continuation/gallop-branch-verified.csv
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
n_ok=0
n_bad=0
# verdict 1|0 WHAT: count a check, naming it when it failed.
verdict() {
    if [ "$1" = 1 ]; then n_ok=$((n_ok + 1)); else n_bad=$((n_bad + 1)); echo "FAILED: $2"; fi
}
# runs STATUS PATTERN CMD...: CMD exits STATUS with a line of stdout+stderr matching PATTERN.
runs() {
    local want=$1 pattern=$2 got ok=0
    shift 2
    "$@" >"$tmp/out" 2>&1
    got=$?
    [ "$got" -eq "$want" ] && grep -q -- "$pattern" "$tmp/out" && ok=1
    verdict $ok "$* exited $got (wanted $want and a line matching '$pattern')"
    [ $ok = 1 ] || sed 's/^/    /' "$tmp/out" | head -20
}
# The branch's family, from its provenance line.
gaits=()
for w in $(sed -n '1s/^# written by: horse continue //p' "$branch"); do
    case $w in --*) break ;; esac
    gaits+=("$src/$w")
done

v=("$horse" continue "${gaits[@]}" --verify "$branch")
runs 2 "has points 0\.\." "${v[@]}" --verify-points 999 --out "$tmp/v.csv"
runs 2 "not a list of point numbers" "${v[@]}" --verify-points 3,x --out "$tmp/v.csv"
runs 2 "not a list of point numbers" "${v[@]}" --verify-points 5-3 --out "$tmp/v.csv"
runs 2 "needs --verify" "$horse" continue "${gaits[@]}" --verify-points 3 --out "$tmp/v.csv"
runs 2 "cannot open" "$horse" continue "${gaits[@]}" --verify "$tmp/none.csv" --out "$tmp/v.csv"
runs 2 "an input of this run" "${v[@]}" --out "$branch"
runs 2 "not at --from" "${v[@]}" --from 5.0 --out "$tmp/v.csv"
runs 2 "is not a number in" "${v[@]}" --tolerance 0 --out "$tmp/v.csv"
[ -e "$tmp/v.csv" ] && verdict 0 "bad input wrote $tmp/v.csv" || verdict 1 ""

if [ -f "$verified" ]; then
    cp "$verified" "$tmp/v.csv"
    points=$(sed -n 's/^# points: //p' "$verified")
    runs 2 "other settings" "${v[@]}" --verify-points "$points" --accuracy 1e-9 --resume \
        --out "$tmp/v.csv"
    cmp -s "$verified" "$tmp/v.csv"; verdict $((1 - $?)) "a refused --resume changed the file"
    runs 0 "points agree within" "${v[@]}" --verify-points "$points" --resume --out "$tmp/v.csv"
    cmp -s "$verified" "$tmp/v.csv"; verdict $((1 - $?)) "--resume with nothing to do changed the file"
    n=$(grep -c '^point [0-9]*, U' "$tmp/out")
    [ "$n" -eq "$(echo "$points" | tr ',' '\n' | wc -l)" ]
    verdict $((1 - $?)) "--resume printed $n verdicts for points $points"
    # spread = max - min of the four FD moduli; agree = the two simulated moduli (a, b)
    # within the tolerance of the settings line, and of one kind (real +, real -,
    # complex: |im| > 1e-6 |mu|).
    tol=$(sed -n 's/^# settings:.*tolerance \([0-9.e+-]*\);.*/\1/p' "$verified")
    bad=$(awk -F, -v tol="$tol" '
        function kind(re, im) { if ((im < 0 ? -im : im) > 1e-6 * sqrt(re * re + im * im)) return "c"
                                return re < 0 ? "-" : "+" }
        /^#/ { next }
        !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
        {
            lo = 1e9; hi = -1e9
            split("base fd_large fd_small accurate", s, " ")
            for (k = 1; k <= 4; k++) { m = $c["max_modulus_" s[k]]; if (m < lo) lo = m; if (m > hi) hi = m }
            d = $c["max_modulus_sim_b"] - $c["max_modulus_sim_a"]
            ad = d < 0 ? -d : d
            ag = (ad <= tol && kind($c["lead_re_sim_a"], $c["lead_im_sim_a"]) == kind($c["lead_re_sim_b"], $c["lead_im_sim_b"]))
            e = (hi - lo) - $c["spread"]; if (e < 0) e = -e    # spread has 4 digits
            f = d - $c["sim_b_minus_a"]; if (f < 0) f = -f
            # the moduli have 8 digits: their difference is known to 1e-7
            if (e > 1e-3 * (hi - lo) + 1e-9 || f > 1e-3 * ad + 1e-7 || ag != $c["agree"])
                print "point " $c["point"]
        }' "$verified")
    [ -z "$bad" ]
    verdict $((1 - $?)) "spread or agree do not follow from the moduli: $bad"
else
    echo "note: $verified does not exist (make continuation-verify): its checks skipped"
fi

echo "test_continuation_verify: $n_ok passed, $n_bad failed"
[ "$n_bad" -eq 0 ]
