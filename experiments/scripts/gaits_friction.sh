#!/usr/bin/env bash
# The gait table on ground with friction: ground.mu = 0.8, a Coulomb limit on the
# horizontal ground spring (the hoof on turf is about as grippy, paper/sources.md),
# searched for feet that meet the ground at its speed, as the paper's mechanism
# has it (sections 2.2.2 and 4.4). Writes experiments/gaits/friction/gallop-U.ini.
#
# Every speed starts from the soft-neck table's gait at that speed
# (experiments/gaits/soft-neck/gallop-U.ini), or from its seed
# (experiments/gaits/friction/seeds/gallop-U.ini: a gait moved by hand to the best
# point of a probe grid of horse touchdown runs) where there is one, sets
# ground.mu with --set, and searches the six per-speed unknowns in a box around
# that gait's values (angles +-0.15 rad and target velocities +-0.5 m/s around a
# soft-neck gait, +-0.12 and +-0.3 around a seed, +-0.08 and +-0.3 around a neighbour, its targets moved
# by the difference in speed) with a fitness that also rewards
# feet that land slowly along the ground and do not slide (--touchdown 200) and a
# steady stride (--steady 20). Its touchdown term scores every limb's mean speed
# above 0.9 m/s, summed (--touchdown-over 0.9): a gait passes only when all four
# land slowly, and the worst limb alone, which the gaits below 7.2 m/s were searched
# with, left hind1 where it was while hind2 or fore1 was the worst (added for 7.2 m/s).
# DEPARTURES adds genes of parameters the paper fixes; its default: the hind limbs'
# eq. 2 gain G_v (the paper's 79.4 N s) in [79.4, 1500] ([79.4, 600] up to 7.4 m/s; the
# 7.8 m/s gait needed 1500, docs/search.md), the fore1 -> hind1 clock (the
# paper's 0.41 s) in [0.33, 0.41] s, each limb's retraction target offset above
# V_target, hind in [0, 1.5] and fore in [0, 2.5] m/s (0 in the paper), the hind1 ->
# fore1 clock (the paper's 37 ms) in [0, 60] ms, and the leg length at landing (the
# model's 0.75 m, the slider's full length) in [0.72, 0.75] m: a shorter leg lands
# later, after a longer retraction (added for 7.2 m/s, where hind1's retraction was too
# short; the gaits below 7.2 m/s were found without it), and hind1's own landing length
# in [0.72, 0.75] m (added for 7.8 m/s, after the 7.4 m/s gait found it);
# and, not departures, the hind leg spring within the paper's 7-15 kN/m, the fore leg
# spring within its 15-30 kN/m (added for 7.8 m/s: at 7.4 m/s 28 kN/m instead of 24.45
# landed hind1 slower, docs/search.md), the hip
# torque clip (the prototype's 451 N m) in [250, 451] N m and the fore eq. 2 gain (a
# prototype value, the paper gives none) in [300, 1500] N s.
# Probes on the 6.8 m/s gait found that more hind1 lead
# falls unless G_v hind grows with it, and that a fore foot held at
# V_target_fore < U lands moving forward. A departure a gait takes is recorded in
# its file (the genes it found).
#
# A speed is done when its gait passes experiments/scripts/gaits.sh's test (horse check
# after 5 s and after 40 s, within 2 % of its speed) AND, in a 25 s horse
# touchdown run on its own ground, every limb's mean foot speed along the ground
# at touchdown is at most TD_MAX m/s and no stance slides SLIP_MAX m or more (the
# distance slid, horse touchdown's slid_m: the path, both ways).
# Until then its search goes on in experiments/gaits/friction/search/ (the best
# gait so far, gallop-U.ini, and its checkpoint gallop-U.ini.ckpt), EXTEND
# generations at a time, up to MAX_GENERATIONS; a gait that passes is copied into
# the table, experiments/gaits/friction/gallop-U.ini, which holds no other.
#
# Resumable: a speed that passes is skipped; one with a checkpoint continues from
# it. Settings from the environment (defaults in brackets):
#   HORSE [build/horse], SEED [1], THREADS [all cores], POPULATION [16],
#   GENERATIONS [8], EXTEND [8], MAX_GENERATIONS [48], EVAL_TIME [20], MU [0.8],
#   TOUCHDOWN [200], TOUCHDOWN_OVER [0.9; empty: the worst limb's speed], TD_MAX [1.0],
#   SLIP_MAX [0.01],
#   DEPARTURES [the thirteen above; space-separated KEY=MIN:MAX],
#   SPEEDS [the paper's nine, outward from 6.8: 6.8 7.2 7.4 7.8 6.4 6.0 5.6 5.2 5.0],
#   CHAIN_START [6.8]: a speed without a seed starts from the friction gait nearest to
#   it between it and CHAIN_START, as the
#   soft-neck table was searched from speed to speed. Two chains can run side by side:
#   SPEEDS="7.2 7.4 7.8" and SPEEDS="6.4 6.0 5.6 5.2 5.0" (they write different files).
set -euo pipefail

root=$(cd "$(dirname "$0")/../.." && pwd)
horse=${HORSE:-$root/build/horse}
case $horse in /*) ;; *) horse=$PWD/$horse ;; esac
cd "$root"
from=experiments/gaits/soft-neck
dir=experiments/gaits/friction
# shellcheck disable=SC2206 # a list of plain numbers
speeds=(${SPEEDS:-6.8 7.2 7.4 7.8 6.4 6.0 5.6 5.2 5.0})
seed=${SEED:-1}
population=${POPULATION:-16}
generations=${GENERATIONS:-8}
extend=${EXTEND:-8}
max_generations=${MAX_GENERATIONS:-48}
eval_time=${EVAL_TIME:-20}
mu=${MU:-0.8}
td_max=${TD_MAX:-1.0}
slip_max=${SLIP_MAX:-0.01}
# shellcheck disable=SC2206 # KEY=MIN:MAX words
departures=(${DEPARTURES-controller.gv_hind=79.4:1500 controller.delay_fore1_to_hind1=0.33:0.41 controller.retract_v_offset_hind1=0:1.5 controller.retract_v_offset_hind2=0:1.5 controller.retract_v_offset_fore1=0:2.5 controller.retract_v_offset_fore2=0:2.5 controller.k_leg_hind=7000:15000 controller.hip_torque_limit=250:451 controller.gv_fore=300:1500 controller.delay_hind1_to_fore1=0:0.06 controller.leg_long_length=0.72:0.75 controller.hind1_long_length=0.72:0.75 controller.k_leg_fore=15000:30000})
threads=()
[ -n "${THREADS:-}" ] && threads=(--threads "$THREADS")
extra_args=(--touchdown "${TOUCHDOWN:-200}")
touchdown_over=${TOUCHDOWN_OVER-0.9}
[ -n "$touchdown_over" ] && extra_args+=(--touchdown-over "$touchdown_over")
for d in "${departures[@]}"; do
    extra_args+=(--gene "$d")
done
mkdir -p "$dir/search"

# value, box, genes, search_until_passes (and passes)
# shellcheck source=experiments/scripts/gait_search.sh
. experiments/scripts/gait_search.sh

# passes_friction GAIT: the table's test, then the touchdown criteria.
passes_friction() {
    passes "$1" || return 1
    local csv
    csv=$(mktemp)
    if ! "$horse" touchdown "$1" --time 25 --after 5 --csv "$csv" > /dev/null; then
        rm -f "$csv"
        return 1
    fi
    awk -F, -v vmax="$td_max" -v smax="$slip_max" '
        /^#/ { next }
        !header { for (i = 1; i <= NF; i++) col[$i] = i; header = 1; next }
        { v = $col["td_vx_m_s_mean"]; if (v < 0) v = -v
          if (v > vmax || $col["slid_m_max"] >= smax) bad = 1; n++ }
        END { exit bad || n != 4 }' "$csv"
    local ok=$?
    rm -f "$csv"
    return $ok
}
pass_fn=passes_friction

# nearest_friction_gait U: the table's friction gait (one that passed) closest to U among the
# speeds from U to CHAIN_START (exclusive of U), or nothing. The table grows
# outward from CHAIN_START, each speed from its neighbour, as the soft-neck one did.
chain_start=${CHAIN_START:-6.8}
nearest_friction_gait() {
    local f
    for f in "$dir"/gallop-*.ini; do
        if [ -f "$f" ]; then echo "$f"; fi   # an empty table must not fail the pipe
    done | awk -v u="$1" -v s="$chain_start" '
        { v = $0; sub(/.*gallop-/, "", v); sub(/[.]ini$/, "", v); v += 0
          lo = u < s ? u : s; hi = u < s ? s : u; d = v > u ? v - u : u - v
          if (v != u && v >= lo && v <= hi && (best == "" || d < bd)) { best = $0; bd = d } }
        END { if (best != "") print best }'
}

status=0
for u in "${speeds[@]}"; do
    table=$dir/gallop-$u.ini
    out=$dir/search/gallop-$u.ini
    if [ -f "$table" ] && passes_friction "$table"; then
        echo "== $u m/s: $table passes; skipped"
        continue
    fi
    base=$from/gallop-$u.ini
    half=(0.15 0.5)
    # A seed (a gait moved by hand to the best point of a probe grid), or else the
    # friction gait nearest to U on the way to the chain's start, replaces the
    # soft-neck start, with a smaller box around it.
    near=$(nearest_friction_gait "$u")
    if [ -f "$dir/seeds/gallop-$u.ini" ]; then
        base=$dir/seeds/gallop-$u.ini
        half=(0.12 0.3)
    elif [ -n "$near" ]; then
        base=$near
        # the targets' box moves with the speed from the neighbour's
        half=(0.08 0.3 "$(value speed "$near" | awk -v u="$u" '{ printf "%.10g", u - $1 }')")
    fi
    set_args=(--set "ground.mu=$mu")
    mapfile -t box_genes < <(genes "$base" "${half[@]}")
    # The table holds only gaits that pass: the search works in search/.
    if search_until_passes "$u" "$base" "$out" "$eval_time" 20; then
        cp "$out" "$table.tmp" && mv "$table.tmp" "$table"
        echo "== $u m/s: $table written"
    else
        status=1
    fi
done
exit $status
