#!/usr/bin/env bash
# The gait search at every galloping speed of the paper (section 2.4.3):
# experiments/gaits/gallop-U.ini for U = 5.0 ... 7.8 m/s, and 7.6 m/s, a step of
# the chain the paper does not have: from 7.4 m/s no search found a 7.8 m/s gait
# that passes (docs/search.md). `make gaits` runs it.
#
# The slowest speed comes first and also searches the parameters the paper
# holds fixed across speeds (back and neck targets, the eq. 2 gains G_v, the
# stance leg stiffnesses within the paper's ranges). Every later speed
# searches only the six per-speed unknowns, with --base the result of the
# speed before it: the fixed parameters are copied unchanged down the chain,
# and the neighbouring gait seeds one candidate of the first generation.
#
# Long (hours). Resumable: a speed whose gait file exists is skipped, and a
# search with a checkpoint continues from it (--resume); rerun after an
# interrupt. Settings from the environment (defaults in brackets):
#   HORSE [build/horse], SEED [1], THREADS [all cores], EVAL_TIME [14],
#   POPULATION [24], GENERATIONS [16]           every speed but the first,
#   FIRST_POPULATION [40], FIRST_GENERATIONS [30]  the first speed.
# EVAL_TIME 14 s covers the 5 s transient and the 20 cycles of `horse check`.
#   EXTEND [16], MAX_GENERATIONS [48]: a speed whose gait fails `horse check` is
#   searched on, EXTEND generations at a time, up to MAX_GENERATIONS.
# Some speeds were searched with other settings (eval_time_at, generations_at and
# genes_at below, as their files' "reproduce" lines say); those override the
# environment at that speed.
set -euo pipefail

root=$(cd "$(dirname "$0")/../.." && pwd)
horse=${HORSE:-$root/build/horse}
case $horse in /*) ;; *) horse=$PWD/$horse ;; esac
# Relative paths, so the gait files' comments do not name this checkout.
cd "$root"
dir=experiments/gaits
# The table's speeds, as the figures and bands know them (TABLE_SPEEDS).
# shellcheck disable=SC2207 # a list of plain numbers
speeds=($(. experiments/scripts/figure_gaits.sh && echo "$TABLE_SPEEDS"))

seed=${SEED:-1}
eval_time=${EVAL_TIME:-14}
population=${POPULATION:-24}
generations=${GENERATIONS:-16}
first_population=${FIRST_POPULATION:-40}
first_generations=${FIRST_GENERATIONS:-30}
extend=${EXTEND:-16}
max_generations=${MAX_GENERATIONS:-48}
threads=()
[ -n "${THREADS:-}" ] && threads=(--threads "$THREADS")

# Per-speed settings of the committed table. 30 s evaluations: a 14 s search at
# 5.2 m/s found a gait that passed after 5 s and drifted into an unclean period-2
# gallop after 16 s. From 6.8 m/s the fore target angles may reach 1.3 rad: every
# gait from 5.2 to 6.4 m/s put fore1 on the default range's edge (0.89-0.9 rad), and
# with that edge the 6.8 m/s search failed (docs/search.md).
declare -A eval_time_at=([5.2]=30 [6.8]=30 [7.2]=30 [7.4]=30 [7.6]=30 [7.8]=30)
declare -A generations_at=([5.2]=24 [6.8]=24 [7.2]=24 [7.4]=24 [7.6]=24 [7.8]=24)
# From 7.6 m/s the hind angles too (at 7.8 m/s the best 40-generation candidate of
# the narrower range had hind2 at 0.877 of 0.9 rad).
wide_fore="--gene gait.fore1_angle=-0.3:1.3 --gene gait.fore2_angle=-0.3:1.3"
wide_hind="--gene gait.hind1_angle=-0.3:1.3 --gene gait.hind2_angle=-0.3:1.3"
declare -A genes_at=([6.8]="$wide_fore" [7.2]="$wide_fore" [7.4]="$wide_fore"
                     [7.6]="$wide_hind $wide_fore" [7.8]="$wide_hind $wide_fore")

# Fixed across speeds, settled at the slowest one (ranges: docs/search.md).
fixed_genes=(
    --gene controller.back_target=0.0:0.5
    --gene controller.neck_target=-0.1:0.5
    --gene controller.gv_hind=20:600
    --gene controller.gv_fore=100:1500
    --gene controller.k_leg_hind=7000:15000
    --gene controller.k_leg_fore=15000:30000
    --gene controller.retract_stop_angle=-0.8:-0.1
    --gene controller.hind1_extend_angle=-0.2:0.5
)

if [ ! -x "$horse" ]; then
    echo "gaits: $horse is not built (run make)" >&2
    exit 1
fi
mkdir -p "$dir"

# passes GAIT: when a speed is done (horse check after 5 s and after 40 s, within 2 %).
# shellcheck source=experiments/scripts/gait_passes.sh
. experiments/scripts/gait_passes.sh
# The gait without its command-line comment (which names --resume and
# --threads): what decides whether a speed's result changed.
gait_text() { [ -f "$1" ] && grep -v '^; command line:' "$1"; }

previous=""
base_changed=0
for u in "${speeds[@]}"; do
    out=$dir/gallop-$u.ini
    # A search made on another base is stale: start this speed afresh.
    if [ "$base_changed" -eq 1 ]; then
        echo "gaits: $u m/s: its base changed, searching afresh"
        rm -f "$out" "$out.ckpt"
    fi
    before=$(gait_text "$out" || true)
    if [ -z "$previous" ]; then
        args=(--population "$first_population" --generations "$first_generations" "${fixed_genes[@]}")
    else
        args=(--population "$population" --generations "${generations_at[$u]:-$generations}"
              --base "$previous")
    fi
    # shellcheck disable=SC2206 # word-split on purpose: "--gene a --gene b"
    args+=(${genes_at[$u]:-})
    # A speed counts as done when its gait passes. Until then
    # the search is extended by `extend` generations at a time (resuming its
    # own checkpoint), up to max_generations; the chain then goes on either
    # way, and the file's comments and `horse check` tell the result.
    if [ -f "$out" ] && passes "$out"; then
        echo "gaits: $u m/s: $out exists and passes (horse check after 5 s and 40 s, within 2 % of its speed), skipped"
    else
        g=${args[3]}
        while :; do
            resume=()
            [ -f "$out.ckpt" ] && resume=(--resume)
            echo "gaits: $u m/s -> $out, $g generations${resume:+ (resuming)}"
            status=0
            gen_args=("${args[@]}")
            gen_args[3]=$g
            "$horse" search --speed "$u" --out "$out" --seed "$seed" \
                --eval-time "${eval_time_at[$u]:-$eval_time}" \
                "${gen_args[@]}" "${threads[@]}" "${resume[@]}" || status=$?
            if [ "$status" -ne 0 ]; then
                echo "gaits: the search at $u m/s stopped (exit $status); rerun to continue" >&2
                exit "$status"
            fi
            if passes "$out"; then
                echo "gaits: $u m/s passes (horse check after 5 s and 40 s, within 2 % of its speed) after $g generations"
                break
            fi
            if [ "$g" -ge "$max_generations" ]; then
                echo "gaits: $u m/s does NOT pass (horse check after 5 s and 40 s, 2 % of its speed) after $g generations; going on" >&2
                break
            fi
            g=$((g + extend > max_generations ? max_generations : g + extend))
        done
    fi
    [ "$before" != "$(gait_text "$out")" ] && base_changed=1
    previous=$out
done
echo "gaits: every speed done; the stability result of each is in its file's comments"
