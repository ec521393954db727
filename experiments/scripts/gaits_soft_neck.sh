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
# A speed is done when its gait passes as in experiments/scripts/gaits.sh: `horse check`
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

root=$(cd "$(dirname "$0")/../.." && pwd)
horse=${HORSE:-$root/build/horse}
case $horse in /*) ;; *) horse=$PWD/$horse ;; esac
cd "$root"
from=experiments/gaits
dir=experiments/gaits/soft-neck
# shellcheck disable=SC2207 # a list of plain numbers
speeds=(${SPEEDS:-$(. experiments/scripts/figure_gaits.sh && echo "$TABLE_SPEEDS")})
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

# value, box, genes, search_until_passes (and passes)
# shellcheck source=experiments/scripts/gait_search.sh
. experiments/scripts/gait_search.sh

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
    search_until_passes "$u" "$base" "$out" "$eval_time" 20 || echo "== going on" >&2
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
    search_until_passes "$u" "$base" "$out" "$refine_eval_time" 400 || echo "== going on" >&2
done
