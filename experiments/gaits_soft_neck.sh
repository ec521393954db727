#!/usr/bin/env bash
# The gait table again with the stance neck spring at half the paper's value
# (k_neck 500 instead of 1000 N m/rad): the one departure from the paper's fixed
# set that makes the fast gaits' period-1 cycles stable (docs/orbit.md, "The neck
# spring decides"). Writes experiments/gaits/soft-neck/gallop-U.ini.
#
# Every speed starts from the paper-valued table's gait at that speed
# (experiments/gaits/gallop-U.ini; 7.8 m/s from unstable/gallop-7.8.ini), sets
# k_neck with --set, and searches the six per-speed unknowns in a box around that
# gait's values (angles +-0.15 rad, target velocities +-0.4 m/s), rewarding a
# steady stride (--steady 20). Every other parameter stays the table's.
#
# A speed is done when its gait passes as in experiments/gaits.sh: `horse check`
# after 5 s and over the 45 cycles after 40 s, within 2 % of its speed. Until then
# its search goes on, EXTEND generations at a time from its own checkpoint, up to
# MAX_GENERATIONS; then the chain moves on, and the file and `horse check` say how
# it stands.
#
# Resumable: a speed whose gait passes is skipped; one with a checkpoint continues
# from it. Settings from the environment (defaults in brackets):
#   HORSE [build/horse], SEED [1], THREADS [all cores], POPULATION [16],
#   GENERATIONS [8], EXTEND [8], MAX_GENERATIONS [32], EVAL_TIME [30],
#   K_NECK [500], SPEEDS [the table's].
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
horse=${HORSE:-$root/build/horse}
case $horse in /*) ;; *) horse=$PWD/$horse ;; esac
cd "$root"
from=experiments/gaits
dir=experiments/gaits/soft-neck
# shellcheck disable=SC2207 # a list of plain numbers
speeds=(${SPEEDS:-$(. experiments/figure_gaits.sh && echo "$TABLE_SPEEDS")})
seed=${SEED:-1}
population=${POPULATION:-16}
generations=${GENERATIONS:-8}
extend=${EXTEND:-8}
max_generations=${MAX_GENERATIONS:-32}
eval_time=${EVAL_TIME:-30}
k_neck=${K_NECK:-500}
threads=()
[ -n "${THREADS:-}" ] && threads=(--threads "$THREADS")
mkdir -p "$dir"

# value KEY FILE: the number after "KEY =" in a gait file
value() { awk -v k="$1" '$1 == k && $2 == "=" { print $3; exit }' "$2"; }
# box CENTRE HALF LO HI: "min:max", the interval clipped to [LO, HI]
box() { awk -v c="$1" -v h="$2" -v lo="$3" -v hi="$4" 'BEGIN {
    a = c - h; b = c + h; if (a < lo) a = lo; if (b > hi) b = hi
    printf "%.4f:%.4f", a, b }'; }

# passes GAIT: as in experiments/gaits.sh
# shellcheck source=experiments/gait_passes.sh
. experiments/gait_passes.sh
# The generations a gait file records ("the best after G generations").
generations_of() { sed -n 's/.*the best after \([0-9]*\) generations.*/\1/p' "$1" | head -n 1; }

for u in "${speeds[@]}"; do
    out=$dir/gallop-$u.ini
    if [ -f "$out" ] && passes "$out"; then
        echo "== $u m/s: $out passes, skipped"
        continue
    fi
    base=$from/gallop-$u.ini
    [ -f "$base" ] || base=$from/unstable/gallop-$u.ini
    if [ ! -f "$base" ]; then
        echo "gaits_soft_neck: no gait at $u m/s to start from" >&2
        exit 2
    fi
    genes=()
    for k in hind1_angle hind2_angle fore1_angle fore2_angle; do
        genes+=(--gene "gait.$k=$(box "$(value "$k" "$base")" 0.15 -1.5 1.5)")
    done
    for k in v_target_hind v_target_fore; do
        genes+=(--gene "gait.$k=$(box "$(value "$k" "$base")" 0.4 0 20)")
    done
    g=$generations
    # A failing gait without its checkpoint: the search starts again and runs on
    # past the generations it had (the same seed gives the same first ones).
    if [ -f "$out" ] && [ ! -f "$out.ckpt" ]; then
        had=$(generations_of "$out")
        rm -f "$out"
        [ -n "$had" ] && [ "$had" -ge "$g" ] && g=$((had + extend))
    fi
    # An interrupted search: resume it to at least the generations it holds.
    if [ -f "$out.ckpt" ]; then
        held=$(awk '$1 == "generations_done" { print $2 }' "$out.ckpt")
        while [ -n "$held" ] && [ "$g" -lt "$held" ]; do g=$((g + extend)); done
    fi
    while :; do
        resume=()
        [ -f "$out.ckpt" ] && resume=(--resume)
        echo "== $u m/s from $base, $g generations${resume:+ (resuming)}"
        "$horse" search --speed "$u" --out "$out" --base "$base" \
            --set "controller.k_neck=$k_neck" --seed "$seed" \
            --population "$population" --generations "$g" \
            --eval-time "$eval_time" --steady 20 "${genes[@]}" "${threads[@]}" "${resume[@]}"
        if passes "$out"; then
            echo "== $u m/s passes after $g generations"
            break
        fi
        if [ "$g" -ge "$max_generations" ]; then
            echo "== $u m/s: no gait that passes after $g generations; going on" >&2
            break
        fi
        g=$((g + extend))
    done
done
