#!/usr/bin/env bash
# make continuation-verify: the multipliers of a continuation branch's points checked
# (horse continue --verify, docs/orbit.md), each point its own job, run through
# experiments/scripts/jobs.sh (GNU parallel on every core; HORSE_JOBS_ON spreads them
# over machines or a Slurm cluster), then gathered into one file.
#
#   HORSE=build/horse BRANCH=B.csv VERIFIED=V.csv POINTS="I,J-K" \
#       bash experiments/scripts/continuation_verify.sh GAIT.ini GAIT.ini...
#
# Resumable: a point whose file (V.points/point-K.csv) exists is not computed again;
# V.csv is rewritten from the point files after every run. POINTS (default: every
# point of the branch) chooses points. JOBS (default nproc) runs at once.
set -uo pipefail
cd "$(dirname "$0")/../.." || exit 1
HORSE=${HORSE:-build/horse}
BRANCH=${BRANCH:-experiments/continuation/gallop-branch.csv}
VERIFIED=${VERIFIED:-experiments/continuation/gallop-branch-verified.csv}
JOBS=${JOBS:-$(nproc 2>/dev/null || echo 2)}
WHAT=continuation-verify
die() { echo "$WHAT: $*" >&2; exit 1; }
. experiments/scripts/job_list.sh
[ $# -ge 2 ] || die "usage: continuation_verify.sh GAIT.ini GAIT.ini... (the branch's family)"
[ -x "$HORSE" ] || die "$HORSE is not an executable (make)"
[ -f "$BRANCH" ] || die "no branch $BRANCH (make continuation)"
dir=${VERIFIED%.csv}.points
job_list_begin "$dir"

n=$(grep -c '^[0-9]' "$BRANCH")
points=${POINTS:-0-$((n - 1))}
# I,J-K into one number a line.
list=$(tr ',' '\n' <<<"$points" | awk -F- -v n="$n" '
    /^[0-9]+(-[0-9]+)?$/ { hi = NF == 2 ? $2 : $1; for (k = $1; k <= hi; k++) print k; next }
    { print "bad:" $0 }')
grep -q '^bad:' <<<"$list" && die "POINTS=$points is not a list of point numbers (I,J-K)"
for k in $list; do
    [ "$k" -lt "$n" ] || die "$BRANCH has points 0..$((n - 1)), not $k"
    out=$dir/point-$k.csv
    [ -f "$out" ] && continue
    job_list_add "point-$k" "$out" "$HORSE continue $* --verify $BRANCH --verify-points $k --out $out"
done
job_list_run "$(wc -w <<<"$list") points" "about 2 minutes of one core each"
rc=$?

# Gather: the first point file's header (its settings line must be every file's),
# the points done, the rows in point order.
files=$(for f in "$dir"/point-*.csv; do [ -f "$f" ] && printf '%s\t%s\n' "${f##*point-}" "$f"; done |
        sort -n | cut -f2)
[ -n "$files" ] || die "no point is verified yet"
first=$(head -n1 <<<"$files")
settings=$(grep '^# settings:' "$first")
for f in $files; do
    [ "$(grep '^# settings:' "$f")" = "$settings" ] ||
        die "$f was made with other settings than $first (remove it to recompute it)"
done
done_points=$(for f in $files; do basename "$f" .csv | sed 's/^point-//'; done | sort -n | paste -sd,)
family="$*"
gather() {
    echo "# written by: experiments/scripts/continuation_verify.sh from $dir/point-K.csv (horse continue $family --verify $BRANCH --verify-points K)"
    grep '^#' "$first" | grep -v '^# written by:\|^# points:'
    echo "# points: $done_points"
    grep -v '^#' "$first" | head -n1
    for f in $files; do grep -v '^#' "$f" | tail -n +2; done
}
job_list_gather "$VERIFIED" gather
agree=$(awk -F, '/^#/ { next } !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
                 { n++; a += $c["agree"] } END { printf "%d of %d", a, n }' "$VERIFIED")
echo "continuation-verify: $VERIFIED: $agree points verified"
exit $rc
