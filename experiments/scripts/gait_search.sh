# Sourced (bash) by experiments/scripts/gaits_soft_neck.sh and experiments/scripts/fastest_gallop.sh:
# the helpers of a chain of gait searches. search_until_passes reads the caller's
# horse, seed, population, generations, extend, max_generations, threads (an array),
# set_args and box_genes (arrays), and optionally extra_args (an array of more search
# options) and pass_fn (the name of the test a gait must pass; default passes).

# value KEY FILE: the number after "KEY =" in a gait file
value() { awk -v k="$1" '$1 == k && $2 == "=" { print $3; exit }' "$2"; }
# box CENTRE HALF LO HI: "min:max", the interval clipped to [LO, HI]
box() { awk -v c="$1" -v h="$2" -v lo="$3" -v hi="$4" 'BEGIN {
    a = c - h; b = c + h; if (a < lo) a = lo; if (b > hi) b = hi
    printf "%.4f:%.4f", a, b }'; }

# passes GAIT: as in experiments/scripts/gaits.sh
# shellcheck source=experiments/scripts/gait_passes.sh
. experiments/scripts/gait_passes.sh
# The generations a gait file records ("the best after G generations").
generations_of() { sed -n 's/.*the best after \([0-9]*\) generations.*/\1/p' "$1" | head -n 1; }

# search_until_passes U BASE OUT EVAL_TIME STEADY: horse search at U m/s from BASE
# into OUT, with the caller's set_args and box_genes, until OUT passes (status 0) or
# max_generations are spent (status 1), resuming from OUT's checkpoint.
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
            ${extra_args[@]+"${extra_args[@]}"} "${resume[@]}"
        if "${pass_fn:-passes}" "$out"; then
            echo "== $u m/s passes after $g generations"
            return
        fi
        if [ "$g" -ge "$max_generations" ]; then
            echo "== $u m/s: no gait that passes after $g generations" >&2
            return 1
        fi
        g=$((g + extend))
    done
}

# genes BASE HALF_ANGLE HALF_SPEED [SHIFT]: the six per-speed --gene options, a box
# around BASE's values (angles in rad, target velocities in m/s), the target velocities'
# centred SHIFT m/s (default 0) above BASE's: a base searched at another speed moves its
# targets with the speed, as horse search moves the base candidate's.
genes() {
    local k
    for k in hind1_angle hind2_angle fore1_angle fore2_angle; do
        printf -- '--gene\ngait.%s=%s\n' "$k" "$(box "$(value "$k" "$1")" "$2" -1.5 1.5)"
    done
    for k in v_target_hind v_target_fore; do
        printf -- '--gene\ngait.%s=%s\n' "$k" \
            "$(box "$(awk -v v="$(value "$k" "$1")" -v d="${4:-0}" 'BEGIN { printf "%.10g", v + d }')" "$3" 0 20)"
    done
}
