#!/usr/bin/env bash
# Where the branch's cycle loses or regains stability, to the step of a speed grid: at each
# U a gait on the family's cycle (horse gait --unverified: the branch's section states
# interpolated at U) is run through 44 hind1 touchdowns at accuracy 1e-10 and its leading
# multipliers are fitted to the touchdowns after the second (horse orbit --follow, the
# mode fit of experiments/lib/stride_modes.c). Each U is a job of experiments/scripts/jobs.sh.
#
#   HORSE=build/horse OUT=experiments/continuation/gallop-crossings.csv \
#       bash experiments/scripts/crossing_scan.sh U U...
#
# OUT: one row a U (u_m_per_s, max_modulus, lead_re, lead_im, kind, modes, fit_residual).
# Resumable: a U whose result (OUT.points/U.txt) exists is not run again.
set -uo pipefail
cd "$(dirname "$0")/../.." || exit 1
HORSE=${HORSE:-build/horse}
OUT=${OUT:-experiments/continuation/gallop-crossings.csv}
JOBS=${JOBS:-$(nproc 2>/dev/null || echo 2)}
WHAT=crossing-scan
die() { echo "$WHAT: $*" >&2; exit 1; }
. experiments/scripts/job_list.sh
[ $# -ge 1 ] || die "usage: crossing_scan.sh U U..."
[ -x "$HORSE" ] || die "$HORSE is not an executable (make)"
dir=${OUT%.csv}.points
job_list_begin "$dir"
for u in "$@"; do
    [ -f "$dir/$u.txt" ] && continue
    job_list_add "u-$u" "$dir/$u.txt" \
        "$HORSE gait --speed $u --unverified --out $dir/$u.ini >/dev/null && $HORSE orbit $dir/$u.ini --follow 44 --fit-from 3 --accuracy 1e-10 > $dir/$u.tmp && mv $dir/$u.tmp $dir/$u.txt && rm -f $dir/$u.ini"
done
job_list_run "$# speeds" "about 25 s of one core each"
rc=$?
args="$*"
gather() {
    echo "# written by: experiments/scripts/crossing_scan.sh $args"
    echo "# the leading multiplier fitted to 42 simulated strides of the family's cycle at U (horse gait --unverified, horse orbit --follow 44 --fit-from 3 --accuracy 1e-10); docs/orbit.md"
    echo "u_m_per_s,max_modulus,lead_re,lead_im,kind,modes,fit_residual"
    for f in "$dir"/*.txt; do
        [ -f "$f" ] || continue
        u=$(basename "$f" .txt)
        # "... (5 modes, fit residual 2.0e-04): max |multiplier| 0.966836, complex; -0.87+0.42i ..."
        sed -n 's/^leading multipliers fitted.*(\([0-9]*\) modes, fit residual \([^)]*\)): max |multiplier| \([0-9.]*\), \([a-z +-]*\); \([-+]\{0,1\}[0-9.]*\)\([-+][0-9.]*\)i.*/\3,\5,\6,\4,\1,\2/p' "$f" |
            sed "s/^/$u,/"
    done | sort -t, -k1 -n
}
job_list_gather "$OUT" gather
echo "$WHAT: $OUT: $(($(grep -vc '^#' "$OUT") - 1)) speeds"
exit $rc
