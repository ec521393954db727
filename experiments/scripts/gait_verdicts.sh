#!/usr/bin/env bash
# make gait-verdicts: two verdicts for every gait of a table, side by side. The paper's
# trend test (horse check: the 20 cycles after 5 s and the 45 after 40 s of one 60 s
# run, the smallest p of its three trends in each window) and the leading multiplier of
# the gait's cycle from simulation (horse scan at the gait's own stance neck spring: its
# cycle settled, then two estimates from disturbances; docs/orbit.md, "The stability
# map"). A trend p within a factor 2 of the test's 0.05 (0.025 <= p < 0.1) is marked
# borderline: another cut of the same run into cycles can move it across 0.05, and the
# multiplier settles the verdict. Each gait is a job of experiments/scripts/jobs.sh.
#
#   HORSE=build/horse OUT=V.csv bash experiments/scripts/gait_verdicts.sh GAIT.ini...
#
# OUT: one row a gait, in the order given. Resumable: a gait whose results
# (OUT.points/NAME.check.json and NAME.scan.csv) exist is not run again.
set -uo pipefail
cd "$(dirname "$0")/../.." || exit 1
HORSE=${HORSE:-build/horse}
OUT=${OUT:-experiments/continuation/verdicts-friction.csv}
JOBS=${JOBS:-$(nproc 2>/dev/null || echo 2)}
WHAT=gait-verdicts
die() { echo "$WHAT: $*" >&2; exit 1; }
. experiments/scripts/job_list.sh
[ $# -ge 1 ] || die "usage: gait_verdicts.sh GAIT.ini..."
[ -x "$HORSE" ] || die "$HORSE is not an executable (make)"
dir=${OUT%.csv}.points
job_list_begin "$dir"
for g in "$@"; do
    [ -f "$g" ] || die "$g does not exist"
    name=$(basename "$g" .ini)
    k=$(gait_value "$g" controller k_neck) || exit 1
    [ -f "$dir/$name.scan.csv" ] && [ -f "$dir/$name.check.json" ] && continue
    # horse check exits 4 for a gait that fails the test: a verdict, not a failure.
    job_list_add "$name" "$dir/$name.scan.csv" \
        "{ $HORSE check $g --also-transient 40 --also-cycles 45 --json > $dir/$name.check.json.tmp; rc=\$?; [ \$rc -eq 0 ] || [ \$rc -eq 4 ]; } && mv $dir/$name.check.json.tmp $dir/$name.check.json && $HORSE scan $g --vary controller.k_neck --min $k --max $k --step 100 --out $dir/$name.scan.csv"
done
job_list_run $# "about a minute of one core each"
rc=$?
args=("$@")     # gather is a function: its own $@ is empty
gather() {
    echo "# written by: experiments/scripts/gait_verdicts.sh ${args[*]}"
    echo "# p_*: the smallest p of horse check's three trends (apex height, pitch, speed) in the window after 5 s (20 cycles) and after 40 s (45); borderline: 0.025 <= p < 0.1 in either; max_modulus_a/_b, kind, scan_verdict: horse scan at the gait's own k_neck"
    echo "gait,file,speed_m_per_s,mean_speed_m_per_s,stride_frequency_hz,clean_5s,p_5s,clean_40s,p_40s,check_verdict,borderline,scan_verdict,max_modulus_a,max_modulus_b,kind"
    for g in "${args[@]}"; do
        name=$(basename "$g" .ini)
        [ -f "$dir/$name.scan.csv" ] || continue
        check=$(python3 - "$dir/$name.check.json" <<'EOF'
import json, sys
c = json.load(open(sys.argv[1]))
a = c.get("also", {})
def pmin(w):
    p = w.get("p_values") or {}
    return min(p.values()) if p else float("nan")
p5, p40 = pmin(c), pmin(a)
border = any(0.025 <= p < 0.1 for p in (p5, p40))
print("%.4f,%.3f,%d/%d,%.4g,%d/%d,%.4g,%s,%s" % (
    c.get("mean_speed", float("nan")), c.get("stride_frequency", float("nan")), c.get("clean_cycles", 0), c.get("n_cycles", 0), p5,
    a.get("clean_cycles", 0), a.get("n_cycles", 0), p40,
    "stable" if c.get("exit_status") == 0 else "not stable", "yes" if border else "no"))
EOF
) || check=",,,,,,,,"
        grep -v '^#' "$dir/$name.scan.csv" | awk -F, -v n="$name" -v f="$g" -v c="$check" '
            NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i; next }
            { printf "%s,%s,%s,%s,%s,%s,%s,%s\n", n, f, $h["speed_m_per_s"], c, $h["verdict"],
                     $h["max_modulus_a"], $h["max_modulus_b"], $h["kind_a"] }'
    done
}
job_list_gather "$OUT" gather
echo "$WHAT: $OUT: $(($(grep -vc '^#' "$OUT") - 1)) gaits"
exit $rc
