#!/usr/bin/env bash
# The fastest gallop (the paper's footnote 6). From the table's 7.8 m/s gait
# (experiments/gaits/soft-neck/gallop-7.8.ini) the target speed goes up by STEP, each
# speed searched from the last gait that passed, as experiments/scripts/gaits_soft_neck.sh
# searches the table: the same fixed parameters, the six per-speed genes in a box of
# +-0.15 rad and +-0.4 m/s around the base's, 30 s candidates, --steady 20, seed 1,
# population 16, 8 generations and 8 more at a time up to MAX_GENERATIONS, until the gait
# passes (experiments/scripts/gait_passes.sh: stable and clean after 5 s and after 40 s, within
# 2 % of its speed).
#
# It stops at the first speed with no gait that passes, or at the first gait with an
# aerial phase between its hind and fore contacts (horse sweep's hind_fore_gap_s > 0,
# the phase footnote 6 expects), or after MAX_SPEED. Writes
# experiments/gaits/fastest/gallop-U.ini and, after every speed (temporary file, then
# rename), experiments/gaits/fastest/summary.csv: one row a speed, from horse sweep of
# its gait (20 cycles after 5 s) and whether it passes.
#
# Resumable: a speed whose gait passes is not searched again. Settings from the
# environment (defaults in brackets): HORSE [build/horse], THREADS [all cores],
# STEP [0.2], MAX_SPEED [9.0], MAX_GENERATIONS [16].
set -euo pipefail

root=$(cd "$(dirname "$0")/../.." && pwd)
horse=${HORSE:-$root/build/horse}
case $horse in /*) ;; *) horse=$PWD/$horse ;; esac
cd "$root"
dir=experiments/gaits/fastest
base=experiments/gaits/soft-neck/gallop-7.8.ini
step=${STEP:-0.2}
max_speed=${MAX_SPEED:-9.0}
seed=1
population=16
generations=8
extend=8
max_generations=${MAX_GENERATIONS:-16}
threads=()
[ -n "${THREADS:-}" ] && threads=(--threads "$THREADS")
mkdir -p "$dir"

# value, box, genes, search_until_passes (and passes)
# shellcheck source=experiments/scripts/gait_search.sh
. experiments/scripts/gait_search.sh

summary=$dir/summary.csv
columns=speed_m_s,passes,mean_speed_m_s,clean_cycles,stride_duration_sd_s,aerial_gathered_s,aerial_second_s,hind_fore_gap_s,max_hind_fore_gap_s
# row GAIT PASSES: the summary row of one gait, from horse sweep
row() {
    local sweep
    sweep=$(mktemp)
    if ! "$horse" sweep "$1" --out "$sweep" > /dev/null 2>&1; then
        rm -f "$sweep"
        echo "$(value speed "$1"),$2,,,,,,,"
        return
    fi
    awk -F, -v p="$2" -v want="$columns" '
        /^#/ { next }
        !h { for (i = 1; i <= NF; i++) col[$i] = i; h = 1; next }
        { n = split(want, w, ","); line = ""
          for (i = 1; i <= n; i++) {
              v = (w[i] == "passes") ? p : $(col[w[i]])
              line = line (i > 1 ? "," : "") v }
          print line }' "$sweep"
    rm -f "$sweep"
}

rows=()
u=$(awk -v s="$(value speed "$base")" -v d="$step" 'BEGIN { printf "%.1f", s + d }')
while awk -v u="$u" -v m="$max_speed" 'BEGIN { exit !(u <= m + 1e-9) }'; do
    out=$dir/gallop-$u.ini
    set_args=()
    mapfile -t box_genes < <(genes "$base" 0.15 0.4)
    ok=1
    if [ -f "$out" ] && passes "$out"; then
        echo "== $u m/s: $out passes, skipped"
    else
        search_until_passes "$u" "$base" "$out" 30 20 || ok=0
    fi
    rows+=("$(row "$out" "$ok")")
    {
        echo "# written by: experiments/scripts/fastest_gallop.sh (STEP $step, MAX_SPEED $max_speed, MAX_GENERATIONS $max_generations)"
        echo "# each gait by horse sweep (20 cycles after 5 s); passes: experiments/scripts/gait_passes.sh"
        echo "$columns"
        printf '%s\n' "${rows[@]}"
    } > "$summary.tmp"
    mv "$summary.tmp" "$summary"
    if [ "$ok" -eq 0 ]; then
        echo "== the fastest gallop: no gait passes at $u m/s; the last that passed is $base"
        break
    fi
    gap=$(awk -F, 'END { print $8 }' "$summary")
    if awk -v g="$gap" 'BEGIN { exit !(g > 0) }'; then
        echo "== $u m/s: an aerial phase between the hind and fore contacts ($gap s)"
        break
    fi
    base=$out
    u=$(awk -v s="$u" -v d="$step" 'BEGIN { printf "%.1f", s + d }')
done
