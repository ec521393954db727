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
die() { echo "stability-map: $*" >&2; exit 1; }
[ $# -ge 1 ] || die "usage: stability_map.sh COLUMN... (a speed, or a gait file)"
[ -x "$HORSE" ] || die "$HORSE is not an executable (make)"
dir=${OUT%.csv}.points
mkdir -p "$dir/logs" || die "cannot create $dir"
list=$dir/map.jobs.$$     # per run: two runs on one map must not share it
: >"$list"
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
    printf '%s\t%s\t%s\n' "$name" "$dir/$name.csv" "$cmd" >>"$list"
done
echo "stability-map: $(grep -c . "$list") of $# columns to compute, $JOBS at a time (7-17 minutes each on a shared 2-core machine)"
bash experiments/scripts/jobs.sh --jobs "$JOBS" "$list" "$dir/logs"
rc=$?
rm -f "$list"
tmp=$OUT.tmp.$$
{
    echo "# written by: experiments/scripts/stability_map.sh $*"
    echo "# each column: horse scan GAIT $SCAN (docs/orbit.md, \"The stability map\"); its rows in value order"
    first=1
    for f in "$dir"/*.csv; do
        [ -f "$f" ] || continue
        if [ $first = 1 ]; then grep -v '^#' "$f" | head -n1 | sed 's/^/column,/'; first=0; fi
        grep -v '^#' "$f" | tail -n +2 | sed "s/^/$(basename "$f" .csv),/"
    done | awk -F, 'NR == 1 { print; next } { print | "sort -t, -k3,3n -k4,4n" }'
} >"$tmp" && mv "$tmp" "$OUT" || { rm -f "$tmp"; die "cannot write $OUT"; }
echo "stability-map: $OUT: $(($(grep -vc '^#' "$OUT") - 1)) points"
exit $rc
