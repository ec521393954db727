#!/usr/bin/env bash
# make robustness-branch: the robustness searches of fig_robustness (horse cut for a
# ground-stiffness cut, a forward and a backward push and a step down; the same
# criterion and defaults as the table's) along a family of gallops: at speeds between the
# table's gaits (a gait from horse gait --speed U, which starts on the family's verified
# stable cycle) and at the table's own gaits, so that whether robustness varies smoothly
# with speed can be seen (docs/figures.md, "Robustness along the branch"). Each item is
# a job of experiments/scripts/jobs.sh.
#
#   HORSE=build/horse OUT=R.csv bash experiments/scripts/robustness_branch.sh ITEM...
#
# ITEM: u-U (the family's gait at nominal speed U, m/s, from horse gait with its default
# table, branch and verified file) or a gait file (one of the table's). OUT: one row an
# item, in speed order, with how each search's first failure failed (fell, or unstable: no
# stable clean window within the deadline). Resumable: an item whose searches
# (OUT.points/ITEM/, every trial in their comments) are there is not run again;
# OUT.points/u-U.ini keeps the gait.
set -uo pipefail
cd "$(dirname "$0")/../.." || exit 1
HORSE=${HORSE:-build/horse}
OUT=${OUT:-experiments/continuation/robustness-branch-paper.csv}
JOBS=${JOBS:-$(nproc 2>/dev/null || echo 2)}
WHAT=robustness-branch
die() { echo "$WHAT: $*" >&2; exit 1; }
. experiments/scripts/job_list.sh
KINDS="stiffness push pull step"

# --one ITEM GAIT DIR: one item's four searches into DIR/ITEM/ (a job's command).
if [ "${1:-}" = --one ]; then
    item=$2 gait=$3 dir=$4
    mkdir -p "$dir/$item" || exit 1
    for k in $KINDS; do
        "$HORSE" cut "$gait" --disturbance "$k" --out "$dir/$item/$k.csv" || exit 1
    done
    exit 0
fi

[ $# -ge 1 ] || die "usage: robustness_branch.sh u-U|GAIT.ini..."
[ -x "$HORSE" ] || die "$HORSE is not an executable (make)"
dir=${OUT%.csv}.points
job_list_begin "$dir"
for arg in "$@"; do
    case "$arg" in
    u-*)
        u=${arg#u-}
        [[ "$u" =~ ^[0-9]+(\.[0-9]+)?$ ]] || die "$arg: not a speed"
        item=$arg gait=$dir/$arg.ini
        make_gait="$HORSE gait --speed $u --out $gait >/dev/null && " ;;
    *.ini)
        [ -f "$arg" ] || die "$arg does not exist"
        item=table-$(basename "$arg" .ini) gait=$arg make_gait="" ;;
    *) die "$arg is neither u-U nor a gait file" ;;
    esac
    [ -f "$dir/$item/step.csv" ] && continue
    job_list_add "$item" "$dir/$item/step.csv" "${make_gait}bash $0 --one $item $gait $dir"
done
job_list_run $# "about 30 s of one core each"
rc=$?
args=("$@")     # gather is a function: its own $@ is empty
gather() {
    echo "# written by: experiments/scripts/robustness_branch.sh ${args[*]}"
    echo "# each item: horse cut GAIT --disturbance stiffness|push|pull|step (defaults); u-U: GAIT from horse gait --speed U; table-NAME: the table's gait"
    echo "item,gait,u_m_per_s,baseline_stable,cut_pct,cut_paper_pct,push_m_s,pull_m_s,step_cm,cut_failed_by,push_failed_by,pull_failed_by,step_failed_by"
    for d in "$dir"/*/; do
        item=$(basename "$d")
        [ -f "$d/step.csv" ] || continue
        # One row from the four searches' data lines, by column name.
        awk -F, -v item="$item" '
            /^# written by: horse cut / { gait = $0; sub(/^# written by: horse cut /, "", gait); sub(/ .*/, "", gait) }
            /^#/ { next }
            FNR == 1 || !h[FILENAME]++ { delete c; for (i = 1; i <= NF; i++) c[$i] = i; next }
            !("disturbance" in c) { u = $c["speed_m_s"]; base = $c["baseline_stable"]
                                      cut = 100 * $c["largest_cut"]; cutp = 100 * $c["largest_cut_paper"]
                                      fb["stiffness"] = $c["failed_by"]; next }
            { v[$c["disturbance"]] = $c["largest"]; fb[$c["disturbance"]] = $c["failed_by"] }
            END { printf "%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s\n", item, gait, u, base, cut, cutp,
                         v["push"], v["pull"], 100 * v["step"], fb["stiffness"], fb["push"], fb["pull"], fb["step"] }' \
            "$d/stiffness.csv" "$d/push.csv" "$d/pull.csv" "$d/step.csv"
    done | sort -t, -k3,3g
}
job_list_gather "$OUT" gather
echo "$WHAT: $OUT: $(($(grep -vc '^#' "$OUT") - 1)) items"
exit $rc
