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
# A REFINE speed's first gait goes to period-2/gallop-U.ini instead: at 7.8 m/s it
# passes, but its period-1 cycle has lost stability by a period doubling (a real
# multiplier -1.033, docs/orbit.md) and it gallops on a period-2 orbit. A second,
# narrow search from it (angles +-0.05 rad, target velocities +-0.15 m/s, 60 s
# candidates, --steady 400 so that the stride-duration spread dominates the
# fitness) writes gallop-U.ini, whose period-1 cycle is stable.
#
# Resumable: a speed whose gait passes is skipped; one with a checkpoint continues
# from it. Settings from the environment (defaults in brackets):
#   HORSE [build/horse], SEED [1], THREADS [all cores], POPULATION [16],
#   GENERATIONS [8], EXTEND [8], MAX_GENERATIONS [32], EVAL_TIME [30],
#   K_NECK [500], SPEEDS [the table's], REFINE [7.8; empty for none],
#   REFINE_EVAL_TIME [60].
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
refine=${REFINE-7.8}
refine_eval_time=${REFINE_EVAL_TIME:-60}
threads=()
[ -n "${THREADS:-}" ] && threads=(--threads "$THREADS")
mkdir -p "$dir" "$dir/period-2"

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

# search_until_passes U BASE OUT EVAL_TIME STEADY: horse search at U m/s from BASE
# into OUT, with the caller's set_args and box_genes, until OUT passes or
# MAX_GENERATIONS are spent, resuming from OUT's checkpoint.
search_until_passes() {
    local u=$1 base=$2 out=$3 eval_time=$4 steady=$5
    local g=$generations had held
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
            "${set_args[@]}" --seed "$seed" --population "$population" --generations "$g" \
            --eval-time "$eval_time" --steady "$steady" "${box_genes[@]}" "${threads[@]}" \
            "${resume[@]}"
        if passes "$out"; then
            echo "== $u m/s passes after $g generations"
            return
        fi
        if [ "$g" -ge "$max_generations" ]; then
            echo "== $u m/s: no gait that passes after $g generations; going on" >&2
            return
        fi
        g=$((g + extend))
    done
}

# genes BASE HALF_ANGLE HALF_SPEED: the six per-speed --gene options, a box
# around BASE's values (angles in rad, target velocities in m/s)
genes() {
    local k
    for k in hind1_angle hind2_angle fore1_angle fore2_angle; do
        printf -- '--gene\ngait.%s=%s\n' "$k" "$(box "$(value "$k" "$1")" "$2" -1.5 1.5)"
    done
    for k in v_target_hind v_target_fore; do
        printf -- '--gene\ngait.%s=%s\n' "$k" "$(box "$(value "$k" "$1")" "$3" 0 20)"
    done
}

for u in "${speeds[@]}"; do
    out=$dir/gallop-$u.ini
    case " $refine " in *" $u "*) out=$dir/period-2/gallop-$u.ini ;; esac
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
    set_args=(--set "controller.k_neck=$k_neck")
    mapfile -t box_genes < <(genes "$base" 0.15 0.4)
    search_until_passes "$u" "$base" "$out" "$eval_time" 20
done

# The second, narrow search of each REFINE speed, from its first gait in period-2/.
for u in $refine; do
    out=$dir/gallop-$u.ini
    base=$dir/period-2/gallop-$u.ini
    if [ -f "$out" ] && passes "$out"; then
        echo "== $u m/s: $out passes, skipped"
        continue
    fi
    if [ ! -f "$base" ]; then
        echo "gaits_soft_neck: $u m/s is in REFINE but $base is missing" >&2
        exit 2
    fi
    set_args=()
    mapfile -t box_genes < <(genes "$base" 0.05 0.15)
    search_until_passes "$u" "$base" "$out" "$refine_eval_time" 400
done
