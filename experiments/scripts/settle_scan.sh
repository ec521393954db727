#!/usr/bin/env bash
# make continuation-settle: the leading multiplier of the paper-valued family's cycle at
# single speeds, estimated the way horse scan does it (docs/orbit.md, "The stability
# map"): from the branch's cycle at U (horse gait --unverified), three fixed-point steps
# of the mode fit onto the cycle, then two estimates from disturbances of 1e-5, 16
# strides at 1e-10 each. Used for the branch points continuation-verify could not verify
# and for speeds between them. Each item is a job of experiments/scripts/jobs.sh.
#
#   HORSE=build/horse BRANCH=B.csv OUT=S.csv [TABLE=DIR] bash experiments/scripts/settle_scan.sh ITEM...
#
# TABLE: the family's folder (default experiments/gaits, the paper-valued table); the scan
# holds controller.k_neck at its members' value.
# ITEM: point-K (branch point K, at its U) or u-U (a nominal speed U, m/s). OUT: one row an
# item (item, the mean speed of the branch's cycle there, interpolated linearly between
# its points, then horse scan's columns). Resumable: an item whose result
# (OUT.points/ITEM.csv) exists is not run again.
set -uo pipefail
cd "$(dirname "$0")/../.." || exit 1
HORSE=${HORSE:-build/horse}
BRANCH=${BRANCH:-experiments/continuation/gallop-branch.csv}
OUT=${OUT:-experiments/continuation/gallop-branch-settled.csv}
TABLE=${TABLE:-experiments/gaits}
JOBS=${JOBS:-$(nproc 2>/dev/null || echo 2)}
WHAT=continuation-settle
die() { echo "$WHAT: $*" >&2; exit 1; }
. experiments/scripts/job_list.sh
[ $# -ge 1 ] || die "usage: settle_scan.sh point-K|u-U..."
[ -x "$HORSE" ] || die "$HORSE is not an executable (make)"
[ -f "$BRANCH" ] || die "no branch $BRANCH (make continuation)"
first=$(ls "$TABLE"/gallop-*.ini 2>/dev/null | head -n1)
[ -n "$first" ] || die "no gait files in $TABLE"
k_neck=$(gait_value "$first" controller k_neck) || exit 1
dir=${OUT%.csv}.points
job_list_begin "$dir"
for item in "$@"; do
    case "$item" in
    point-*)
        k=${item#point-}
        [[ "$k" =~ ^[0-9]+$ ]] || die "$item: not a point number"
        u=$(awk -F, -v k="$k" '/^#/ { next } !h { h = 1; next } $1 == k { print $2 }' "$BRANCH")
        [ -n "$u" ] || die "$BRANCH has no point $k" ;;
    u-*)
        u=${item#u-}
        [[ "$u" =~ ^[0-9]+(\.[0-9]+)?$ ]] || die "$item: not a speed" ;;
    *) die "$item is neither point-K nor u-U" ;;
    esac
    [ -f "$dir/$item.csv" ] && continue
    job_list_add "$item" "$dir/$item.csv" \
        "$HORSE gait --speed $u --unverified --table $TABLE --branch $BRANCH --out $dir/$item.ini >/dev/null && $HORSE scan $dir/$item.ini --vary controller.k_neck --min $k_neck --max $k_neck --step 100 --out $dir/$item.csv && rm -f $dir/$item.ini"
done
job_list_run "$# items" "about 80 s of one core each"
rc=$?
gather() {
    echo "# written by: experiments/scripts/settle_scan.sh (BRANCH=$BRANCH$([ "$TABLE" = experiments/gaits ] || echo ", TABLE=$TABLE")), from $dir/ITEM.csv"
    echo "# each item: horse gait --speed U --unverified, then horse scan --vary controller.k_neck --min $k_neck --max $k_neck --step 100 (docs/orbit.md, \"The stability map\")"
    first=1
    for f in "$dir"/*.csv; do
        [ -f "$f" ] || continue
        item=$(basename "$f" .csv)
        if [ $first = 1 ]; then grep -v '^#' "$f" | head -n1 | sed 's/^point,/item,scan_point,/'; first=0; fi
        grep -v '^#' "$f" | tail -n +2 | sed "s/^/$item,/"
    done | awk -F, -v branch="$BRANCH" '
        BEGIN { while ((getline l < branch) > 0) { if (l ~ /^#/) continue; split(l, f, ",")
                    if (!h++) continue; n++; bu[n] = f[2]; bm[n] = f[3] } }
        function mean(u,   k) { for (k = 1; k < n; k++) if (bu[k] <= u && u <= bu[k + 1])
                                     return bm[k] + (u - bu[k]) / (bu[k + 1] - bu[k]) * (bm[k + 1] - bm[k])
                                 return "nan" }
        NR == 1 { sub(/^item,/, "item,mean_speed_m_per_s,"); print; next }
        { i = index($0, ","); print substr($0, 1, i) sprintf("%.6f", mean($3)) "," substr($0, i + 1) | "sort -t, -k4,4n" }'
}
job_list_gather "$OUT" gather
echo "$WHAT: $OUT: $(($(grep -vc '^#' "$OUT") - 1)) items"
exit $rc
