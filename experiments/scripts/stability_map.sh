#!/usr/bin/env bash
# make stability-map: where in (speed, k_neck) the gallop's period-1 cycle is stable
# (docs/orbit.md, "The stability map"). Each column is one speed: horse scan moves the
# stance neck spring controller.k_neck over 300-1200 N m/rad in steps of 100 from the
# gait's own value, bisecting each change of verdict to +-25 N m/rad. A column is a
# job of experiments/scripts/jobs.sh; the columns are gathered into OUT.
#
#   HORSE=build/horse OUT=experiments/continuation/stability-map-paper.csv \
#       bash experiments/scripts/stability_map.sh COLUMN...
#
# COLUMN: a speed U (m/s): the gait horse gait --speed U --unverified writes from the
# paper-valued table's family, started on its cycle; or a gait file: started from its
# own start after a 20 s transient. Resumable: a column whose result (OUT.points/NAME.csv)
# exists is not run again. JOBS (default nproc) run at once.
set -uo pipefail
cd "$(dirname "$0")/../.." || exit 1
HORSE=${HORSE:-build/horse}
OUT=${OUT:-experiments/continuation/stability-map-paper.csv}
JOBS=${JOBS:-$(nproc 2>/dev/null || echo 2)}
SCAN="--vary controller.k_neck --min 300 --max 1200 --step 100 --refine 25"
WHAT=stability-map
die() { echo "$WHAT: $*" >&2; exit 1; }
. experiments/scripts/job_list.sh
[ $# -ge 1 ] || die "usage: stability_map.sh COLUMN... (a speed, or a gait file)"
[ -x "$HORSE" ] || die "$HORSE is not an executable (make)"
dir=${OUT%.csv}.points
job_list_begin "$dir"
for c in "$@"; do
    case "$c" in
    *.ini)
        [ -f "$c" ] || die "no gait file $c"
        name=$(basename "$c" .ini)
        cmd="$HORSE scan $c $SCAN --transient 20 --out $dir/$name.csv" ;;
    *)
        [[ "$c" =~ ^[0-9]+(\.[0-9]+)?$ ]] || die "$c is neither a speed nor a gait file"
        name=u-$c
        cmd="$HORSE gait --speed $c --unverified --out $dir/$name.ini >/dev/null && $HORSE scan $dir/$name.ini $SCAN --out $dir/$name.csv && rm -f $dir/$name.ini" ;;
    esac
    [ -f "$dir/$name.csv" ] && continue
    job_list_add "$name" "$dir/$name.csv" "$cmd"
done
job_list_run "$# columns" "7-17 minutes each on a shared 2-core machine"
rc=$?
args="$*"
gather() {
    echo "# written by: experiments/scripts/stability_map.sh $args"
    echo "# each column: horse scan GAIT $SCAN (docs/orbit.md, \"The stability map\"); its rows in value order"
    first=1
    for f in "$dir"/*.csv; do
        [ -f "$f" ] || continue
        if [ $first = 1 ]; then grep -v '^#' "$f" | head -n1 | sed 's/^/column,/'; first=0; fi
        grep -v '^#' "$f" | tail -n +2 | sed "s/^/$(basename "$f" .csv),/"
    done | awk -F, 'NR == 1 { print; fflush(); next } { print | "sort -t, -k3,3n -k4,4n" }'
}
job_list_gather "$OUT" gather
echo "$WHAT: $OUT: $(($(grep -vc '^#' "$OUT") - 1)) points"
exit $rc
