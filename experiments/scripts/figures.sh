#!/usr/bin/env bash
# make figures: every figure and table of the reproduction from the committed gait table.
#
#   HORSE=build/horse bash experiments/scripts/figures.sh [--jobs N] [--force] [--list] [--data-only]
#
# Builds nothing. Runs the experiments of experiments/ (horse phases, sequence, disturb,
# sweep, cut; then horse table) on the committed gaits GAIT_DIR/gallop-U.ini, then
# the gnuplot scripts of figures/. Everything goes to figures/out/: the figures as
# figN_*.pdf and .png (and the animation fig6_animation.gif), the experiments' CSV files in
# figures/out/data/, the tables (CSV and LaTeX) in figures/out/tables/, one log a job in
# figures/out/logs/.
#
# - Independent jobs run in parallel through experiments/scripts/jobs.sh (GNU parallel),
#   at most --jobs (default: nproc) at a time; every horse command is single-threaded.
#   HORSE_JOBS_ON=ssh:HOSTS or slurm spreads them over machines (README, "More than one
#   machine").
# - Resumable: a job is skipped ("fresh") when its output is newer than every input (its
#   gait files, the binary, the scripts and reference data it reads) and was made by the
#   same command (kept in logs/NAME.cmd); --force redoes all.
# - Deterministic: the simulations are; PDFs get SOURCE_DATE_EPOCH (default 0) as their
#   date.
# - A missing gait file, a failing job or a missing tool stops it with a message and a
#   non-zero exit status (the log of the failed job is shown).
# - --data-only: only the experiments' data the tables and tests/test_bands.sh read (cut,
#   phases, sweep and touchdown of every gait, of the friction table's too; disturb of
#   DISTURB_GAIT if its file exists); no sequence, tables or figures, and FIG_GAIT need
#   not exist.
#
# Environment: HORSE (default build/horse), JOBS (default nproc), SPEEDS (default: those
# of the paper's nine speeds whose gait is in GAIT_DIR; the missing ones are named),
# FIG_GAIT (the gait of Figs. 2-6) and DISTURB_GAIT (Fig. 7), both by default gallop-6.8,
# the paper's speed, or the fastest gait below it when 6.8 m/s has none
# (experiments/scripts/figure_gaits.sh), GAIT_DIR (where the gallop-U.ini files are, default
# experiments/gaits/soft-neck), OUT (default figures/out), BRANCH (the continuation branch that
# fig_continuation plots, default experiments/continuation/gallop-branch.csv), MAP_PAPER and
# MAP_SOFT (the stability maps fig_stability_map draws, experiments/continuation/stability-map-*.csv),
# FRICTION_DIR (the friction table, default experiments/gaits/friction).
set -uo pipefail

cd "$(dirname "$0")/../.." || exit 1
ROOT=$(pwd)

HORSE=${HORSE:-build/horse}
JOBS=${JOBS:-$(nproc 2>/dev/null || echo 2)}
# SPEEDS, FIG_GAIT, DISTURB_GAIT and GAIT_NOTE.
. experiments/scripts/figure_gaits.sh
OUT=${OUT:-figures/out}
DATA=$OUT/data
TABLES=$OUT/tables
LOGS=$OUT/logs
FORCE=0
LIST_ONLY=0
DATA_ONLY=0
export SOURCE_DATE_EPOCH=${SOURCE_DATE_EPOCH:-0}

usage() {
    sed -n '2,36p' "$0" | sed 's/^# \{0,1\}//'
}

while [ $# -gt 0 ]; do
    case "$1" in
    --jobs) JOBS=$2; shift 2 ;;
    --jobs=*) JOBS=${1#--jobs=}; shift ;;
    --force) FORCE=1; shift ;;
    --list) LIST_ONLY=1; shift ;;
    --data-only) DATA_ONLY=1; shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "figures: unknown option '$1'" >&2; usage >&2; exit 2 ;;
    esac
done
case "$JOBS" in
''|*[!0-9]*|0) echo "figures: --jobs must be a whole number >= 1 (got '$JOBS')" >&2; exit 2 ;;
esac

die() {
    echo "figures: $*" >&2
    exit 1
}

# ------------------------------------------------------------ inputs
[ -x "$HORSE" ] || die "$HORSE is not an executable (build it first: make, or set HORSE)"
command -v gnuplot >/dev/null || die "gnuplot is not installed (make deps installs gnuplot-nox)"
terms=$(gnuplot -e 'set terminal' 2>&1)
for t in pdfcairo pngcairo gif; do
    grep -qw "$t" <<<"$terms" || die "gnuplot has no '$t' terminal"
done

GAITS=()
missing=()
for u in $SPEEDS; do
    f=$GAIT_DIR/gallop-$u.ini
    if [ -f "$f" ]; then GAITS+=("$f"); else missing+=("$f"); fi
done
if [ ${#missing[@]} -gt 0 ]; then
    echo "figures: SPEEDS names gaits that do not exist:" >&2
    printf '  %s\n' "${missing[@]}" >&2
    exit 1
fi
[ ${#GAITS[@]} -gt 0 ] || die "no gait file gallop-U.ini in $GAIT_DIR"
[ -z "$GAIT_NOTE" ] || echo "figures: note: $GAIT_NOTE"
if [ $DATA_ONLY = 0 ]; then
    for g in "$FIG_GAIT" "$DISTURB_GAIT"; do
        [ -f "$GAIT_DIR/$g.ini" ] || die "$GAIT_DIR/$g.ini (FIG_GAIT / DISTURB_GAIT) does not exist"
    done
    case " ${GAITS[*]} " in
    *" $GAIT_DIR/$FIG_GAIT.ini "*) ;;
    *) die "FIG_GAIT=$FIG_GAIT is not among the speeds SPEEDS=\"$SPEEDS\"" ;;
    esac
fi

mkdir -p "$DATA/phases" "$DATA/sweep" "$DATA/cut" "$DATA/push" "$DATA/pull" "$DATA/step" \
    "$DATA/sequence" "$DATA/disturb" "$DATA/touchdown" \
    "$TABLES" "$LOGS" || die "cannot create $OUT"

# ------------------------------------------------------------ jobs
# A job: name, target (its last output), inputs (space-separated), command.
J_NAME=()
J_TARGET=()
J_INPUTS=()
J_CMD=()

add_job() {
    J_NAME+=("$1")
    J_TARGET+=("$2")
    J_INPUTS+=("$3")
    J_CMD+=("$4")
}

stem() {
    local b=${1##*/}
    echo "${b%.ini}"
}

# Longest first: the work-precision study of the integrators (horse precision;
# docs/figures.md), the longest single job, so that it does not run alone at the end;
# then the cut searches, Fig. 7 and the single runs. PRECISION_GAITS: gait stems,
# default gallop-5.2; 2.5-3.5 minutes of one core each (CI's time:
# PRECISION_GAITS="gallop-5.2 gallop-6.8" adds the figures' gait).
PRECISION_GAITS=${PRECISION_GAITS:-gallop-5.2}
if [ $DATA_ONLY = 0 ]; then
    for s in $PRECISION_GAITS; do
        [ -f "$GAIT_DIR/$s.ini" ] || die "$GAIT_DIR/$s.ini (PRECISION_GAITS) does not exist"
        add_job "precision $s" "$DATA/precision/$s.csv" "$GAIT_DIR/$s.ini $HORSE" \
            "$HORSE precision $GAIT_DIR/$s.ini --out $DATA/precision"
    done
fi
for g in "${GAITS[@]}"; do
    s=$(stem "$g")
    add_job "cut $s" "$DATA/cut/$s.csv" "$g $HORSE" \
        "$HORSE cut $g --out $DATA/cut/$s.csv"
done
# The robustness map: the same search for a push, a pull and a step down.
ROBUST_KINDS="push pull step"
if [ $DATA_ONLY = 0 ]; then
    for g in "${GAITS[@]}"; do
        s=$(stem "$g")
        for k in $ROBUST_KINDS; do
            add_job "$k $s" "$DATA/$k/$s.csv" "$g $HORSE" \
                "$HORSE cut $g --disturbance $k --out $DATA/$k/$s.csv"
        done
    done
fi
if [ $DATA_ONLY = 0 ] || [ -f "$GAIT_DIR/$DISTURB_GAIT.ini" ]; then
add_job "disturb $DISTURB_GAIT" "$DATA/disturb/$DISTURB_GAIT/disturb_summary.csv" \
    "$GAIT_DIR/$DISTURB_GAIT.ini $HORSE" \
    "$HORSE disturb $GAIT_DIR/$DISTURB_GAIT.ini --out $DATA/disturb/$DISTURB_GAIT"
fi
for g in "${GAITS[@]}"; do
    s=$(stem "$g")
    add_job "phases $s" "$DATA/phases/$s/phases_cycles.csv" "$g $HORSE" \
        "$HORSE phases $g --out $DATA/phases/$s"
    add_job "sweep $s" "$DATA/sweep/$s.csv" "$g $HORSE" \
        "$HORSE sweep $g --out $DATA/sweep/$s.csv"
done
# How the feet meet the ground (fig_touchdown, table_touchdown; tests/test_bands.sh's
# touchdown bands read the table, so it is made with --data-only too): every gait, 25 s
# each; and one stride of FIG_GAIT's ground forces at 10 kHz, which resolves the impact at
# touchdown (experiments/scripts/one_stride.awk cuts it out of a 6.5 s run).
add_job "touchdown" "$TABLES/table_touchdown.tex" "${GAITS[*]} $HORSE" \
    "$HORSE touchdown ${GAITS[*]} --csv $TABLES/table_touchdown.csv --tex $TABLES/table_touchdown.tex"
if [ $DATA_ONLY = 0 ]; then
    add_job "touchdown stride $FIG_GAIT" "$DATA/touchdown/stride.csv" \
        "$GAIT_DIR/$FIG_GAIT.ini $HORSE experiments/scripts/one_stride.awk" \
        "$HORSE simulate $GAIT_DIR/$FIG_GAIT.ini --time 6.5 --rate 10000 --quiet --out $DATA/touchdown/run.csv && awk -F, -v after=5 -f experiments/scripts/one_stride.awk $DATA/touchdown/run.csv > $DATA/touchdown/stride.csv.tmp && mv $DATA/touchdown/stride.csv.tmp $DATA/touchdown/stride.csv && rm -f $DATA/touchdown/run.csv"
fi
# The friction table (FRICTION_DIR, default experiments/gaits/friction: ground.mu 0.8,
# searched for feet that meet the ground at its speed; experiments/scripts/gaits_friction.sh):
# how its feet land (table_touchdown_friction, fig_touchdown) and its retraction onsets
# (tests/test_bands.sh). Skipped while the directory holds no gait.
FRICTION_DIR=${FRICTION_DIR:-experiments/gaits/friction}
FRICTION_GAITS=()
for u in $PAPER_SPEEDS; do
    [ -f "$FRICTION_DIR/gallop-$u.ini" ] && FRICTION_GAITS+=("$FRICTION_DIR/gallop-$u.ini")
done
if [ ${#FRICTION_GAITS[@]} -gt 0 ]; then
    mkdir -p "$DATA/friction/phases" || die "cannot create $DATA/friction"
    add_job "touchdown friction" "$TABLES/table_touchdown_friction.tex" "${FRICTION_GAITS[*]} $HORSE" \
        "$HORSE touchdown ${FRICTION_GAITS[*]} --csv $TABLES/table_touchdown_friction.csv --tex $TABLES/table_touchdown_friction.tex --tex-label touchdown-friction"
    for g in "${FRICTION_GAITS[@]}"; do
        s=$(stem "$g")
        add_job "phases friction $s" "$DATA/friction/phases/$s/phases_cycles.csv" "$g $HORSE" \
            "$HORSE phases $g --out $DATA/friction/phases/$s"
    done
fi
[ $DATA_ONLY = 1 ] ||
add_job "sequence $FIG_GAIT" "$DATA/sequence/$FIG_GAIT/animation_segments.csv" \
    "$GAIT_DIR/$FIG_GAIT.ini $HORSE" \
    "$HORSE sequence $GAIT_DIR/$FIG_GAIT.ini --out $DATA/sequence/$FIG_GAIT"
N_SIM=${#J_NAME[@]}

# The tables need every sweep, cut, push, pull, step and phases job (and run only
# without --data-only).
table_inputs="$HORSE ${GAITS[*]} tests/reference/results.csv"
for g in "${GAITS[@]}"; do
    s=$(stem "$g")
    table_inputs+=" $DATA/sweep/$s.csv $DATA/cut/$s.csv $DATA/phases/$s/phases_cycles.csv"
    for k in $ROBUST_KINDS; do table_inputs+=" $DATA/$k/$s.csv"; done
done
add_job "table" "$TABLES/table_robustness.csv" "$table_inputs" \
    "$HORSE table ${GAITS[*]} --data $DATA --out $TABLES --robustness tests/reference/results.csv"
N_TABLE=${#J_NAME[@]}

# The figures, after the tables.
GP_COMMON="figures/common.gp"
# The PDFs' date (experiments/scripts/pdf_date.sh).
PDF_DATE="bash experiments/scripts/pdf_date.sh"
# gp_cmd SCRIPT [PDF]: the command of one figure job.
gp_cmd() {
    local c="gnuplot -e \"data='$DATA'; tables='$TABLES'; out='$OUT'; gait='$FIG_GAIT'; disturb_gait='$DISTURB_GAIT'\" $1"
    [ $# -lt 2 ] || c+=" && $PDF_DATE $2"
    echo "$c"
}
ph=$DATA/phases/$FIG_GAIT/phases_cycles.csv
add_job "fig2" "$OUT/fig2_hind1_aerial.png" "figures/fig2_hind1_aerial.gp figures/limb_angles.gp $GP_COMMON $ph" "$(gp_cmd figures/fig2_hind1_aerial.gp $OUT/fig2_hind1_aerial.pdf)"
add_job "fig3" "$OUT/fig3_hind.png" "figures/fig3_hind.gp figures/limb_angles.gp $GP_COMMON $ph" "$(gp_cmd figures/fig3_hind.gp $OUT/fig3_hind.pdf)"
add_job "fig4" "$OUT/fig4_hind_fore.png" "figures/fig4_hind_fore.gp figures/limb_angles.gp $GP_COMMON $ph" "$(gp_cmd figures/fig4_hind_fore.gp $OUT/fig4_hind_fore.pdf)"
add_job "fig5" "$OUT/fig5_fore.png" "figures/fig5_fore.gp figures/limb_angles.gp $GP_COMMON $ph" "$(gp_cmd figures/fig5_fore.gp $OUT/fig5_fore.pdf)"
sq=$DATA/sequence/$FIG_GAIT/animation_segments.csv
add_job "fig6" "$OUT/fig6_sequence.png" "figures/fig6_sequence.gp $GP_COMMON $sq" "$(gp_cmd figures/fig6_sequence.gp $OUT/fig6_sequence.pdf)"
add_job "fig6 animation" "$OUT/fig6_animation.gif" "figures/fig6_animation.gp $GP_COMMON $sq" "$(gp_cmd figures/fig6_animation.gp)"
add_job "fig7" "$OUT/fig7_disturbance.png" "figures/fig7_disturbance.gp $GP_COMMON figures/ref/fig7_disturbance.csv $DATA/disturb/$DISTURB_GAIT/disturb_summary.csv" "$(gp_cmd figures/fig7_disturbance.gp $OUT/fig7_disturbance.pdf)"
add_job "fig8" "$OUT/fig8_stride.png" "figures/fig8_stride.gp $GP_COMMON figures/ref/fig8a_heglund.csv figures/ref/fig8a_wickler.csv figures/ref/fig8b_alexander.csv figures/ref/paper_model.csv $TABLES/table_gaits.csv" "$(gp_cmd figures/fig8_stride.gp $OUT/fig8_stride.pdf)"
add_job "fig9" "$OUT/fig9_cost.png" "figures/fig9_cost.gp $GP_COMMON figures/ref/fig9_horse_cost.csv figures/ref/table1_co.csv figures/ref/table2_co.csv $TABLES/table_gaits.csv" "$(gp_cmd figures/fig9_cost.gp $OUT/fig9_cost.pdf)"
add_job "fig aerial" "$OUT/fig_aerial.png" "figures/fig_aerial.gp $GP_COMMON $TABLES/table_gaits.csv experiments/gaits/fastest/summary.csv" "$(gp_cmd figures/fig_aerial.gp $OUT/fig_aerial.pdf)"
fig_td_inputs="figures/fig_touchdown.gp $GP_COMMON figures/ref/touchdown_horses.csv $TABLES/table_touchdown.csv $DATA/touchdown/stride.csv"
[ ${#FRICTION_GAITS[@]} -eq 0 ] || fig_td_inputs+=" $TABLES/table_touchdown_friction.csv"
add_job "fig touchdown" "$OUT/fig_touchdown.png" "$fig_td_inputs" "$(gp_cmd figures/fig_touchdown.gp $OUT/fig_touchdown.pdf)"
# The same searches along the paper-valued family (make robustness-branch), committed data.
ROBUST_BRANCH=${ROBUST_BRANCH:-experiments/continuation/robustness-branch-paper.csv}
ROBUST_FAMILY=${ROBUST_FAMILY:-experiments/continuation/robustness-family-soft-neck.csv}
add_job "fig robustness" "$OUT/fig_robustness.png" "figures/fig_robustness.gp $GP_COMMON $TABLES/table_robustness.csv$([ -f "$ROBUST_BRANCH" ] && echo " $ROBUST_BRANCH")$([ -f "$ROBUST_FAMILY" ] && echo " $ROBUST_FAMILY")" "gnuplot -e \"tables='$TABLES'; out='$OUT'; branch='$ROBUST_BRANCH'; family='$ROBUST_FAMILY'\" figures/fig_robustness.gp && $PDF_DATE $OUT/fig_robustness.pdf"
# The continuation branch is committed data (make continuation, about an hour): the
# figure only plots it.
BRANCH=${BRANCH:-experiments/continuation/gallop-branch.csv}
# Its checked points (make continuation-verify), drawn apart when the file exists.
VERIFIED=${VERIFIED:-experiments/continuation/gallop-branch-verified.csv}
# Points estimated again after settling onto the cycle (make continuation-settle).
SETTLED=${SETTLED:-experiments/continuation/gallop-branch-settled.csv}
if [ -f "$BRANCH" ]; then
    add_job "fig continuation" "$OUT/fig_continuation.png" "figures/fig_continuation.gp $GP_COMMON $BRANCH$([ -f "$VERIFIED" ] && echo " $VERIFIED")$([ -f "$SETTLED" ] && echo " $SETTLED")" \
        "gnuplot -e \"out='$OUT'; branch='$BRANCH'; verified='$VERIFIED'; settled='$SETTLED'\" figures/fig_continuation.gp && $PDF_DATE $OUT/fig_continuation.pdf"
else
    echo "figures: note: $BRANCH does not exist (make continuation): no fig_continuation" >&2
fi
# The soft-neck table's family (make family-soft-neck) along its branch, each point settled
# and fitted (make continuation-soft-neck): the same figure for that family.
SOFT_BRANCH=${SOFT_BRANCH:-experiments/continuation/soft-neck-branch.csv}
SOFT_SETTLED=${SOFT_SETTLED:-experiments/continuation/soft-neck-branch-settled.csv}
# and its 29 members' own cycles, settled and fitted (make gait-verdicts VERDICT_TABLE=soft-neck-family).
SOFT_MEMBERS=${SOFT_MEMBERS:-experiments/continuation/verdicts-soft-neck-family.csv}
if [ -f "$SOFT_BRANCH" ] && [ -f "$SOFT_SETTLED" ]; then
    add_job "fig continuation soft neck" "$OUT/fig_continuation_soft_neck.png" "figures/fig_continuation.gp $GP_COMMON $SOFT_BRANCH $SOFT_SETTLED$([ -f "$SOFT_MEMBERS" ] && echo " $SOFT_MEMBERS")" \
        "gnuplot -e \"out='$OUT'; name='fig_continuation_soft_neck'; family='The soft-neck family'; umin=4.8; umax=8.0; branch='$SOFT_BRANCH'; verified='/nonexistent'; settled='$SOFT_SETTLED'; members='$SOFT_MEMBERS'\" figures/fig_continuation.gp && $PDF_DATE $OUT/fig_continuation_soft_neck.pdf"
else
    echo "figures: note: $SOFT_BRANCH or $SOFT_SETTLED does not exist (make continuation-soft-neck): no fig_continuation_soft_neck" >&2
fi
# The stability maps are committed data too (make stability-map, about 1.5 hours on 2 cores).
MAP_PAPER=${MAP_PAPER:-experiments/continuation/stability-map-paper.csv}
MAP_SOFT=${MAP_SOFT:-experiments/continuation/stability-map-soft-neck.csv}
if [ -f "$MAP_PAPER" ] && [ -f "$MAP_SOFT" ]; then
    add_job "fig stability map" "$OUT/fig_stability_map.png" "figures/fig_stability_map.gp $GP_COMMON $MAP_PAPER ${MAP_PAPER%.csv}-boundary.csv $MAP_SOFT ${MAP_SOFT%.csv}-boundary.csv" \
        "gnuplot -e \"out='$OUT'; map_paper='$MAP_PAPER'; map_soft='$MAP_SOFT'\" figures/fig_stability_map.gp && $PDF_DATE $OUT/fig_stability_map.pdf"
else
    echo "figures: note: $MAP_PAPER or $MAP_SOFT does not exist (make stability-map): no fig_stability_map" >&2
fi
prec_inputs="figures/fig_precision.gp $GP_COMMON"
for s in $PRECISION_GAITS; do prec_inputs+=" $DATA/precision/$s.csv"; done
add_job "fig precision" "$OUT/fig_precision.png" "$prec_inputs" "gnuplot -e \"data='$DATA'; out='$OUT'; precision_gaits='$PRECISION_GAITS'\" figures/fig_precision.gp && $PDF_DATE $OUT/fig_precision.pdf"
N_ALL=${#J_NAME[@]}
if [ $DATA_ONLY = 1 ]; then
    N_TABLE=$N_SIM
    N_ALL=$N_SIM
fi

if [ $LIST_ONLY = 1 ]; then
    for ((k = 0; k < N_ALL; k++)); do
        printf '%-20s -> %s\n    %s\n' "${J_NAME[k]}" "${J_TARGET[k]}" "${J_CMD[k]}"
    done
    exit 0
fi

# Up to date: the target exists and is newer than every input, and the job's last
# successful command (LOGS/NAME.cmd) is this one (so another GAIT_DIR, SPEEDS or gait
# counts as a change).
job_stem() {
    echo "${J_NAME[$1]}" | tr ' ' '_'
}
fresh() {
    local target=$1 inputs=$2 k=$3 f stamp
    [ $FORCE = 0 ] || return 1
    [ -f "$target" ] || return 1
    stamp=$LOGS/$(job_stem "$k").cmd
    [ -f "$stamp" ] && [ "$(cat "$stamp")" = "${J_CMD[k]}" ] || return 1
    for f in $inputs; do
        [ -e "$f" ] || return 1
        [ "$target" -nt "$f" ] || return 1
    done
    return 0
}

# ------------------------------------------------------------ running
# Each stage's stale jobs go to one job list, which experiments/scripts/jobs.sh runs
# (GNU parallel, JOBS at a time; HORSE_JOBS_ON spreads them over machines or a Slurm
# cluster, README "More than one machine"). Interrupted or failed, the finished jobs
# are kept: a rerun continues.
T0=$SECONDS
DONE=0
SKIPPED=0

# Run jobs [from, to).
run_range() {
    local from=$1 to=$2 k f list=$LOGS/stage-$1.jobs missing=0 rc
    : >"$list" || die "cannot write $list"
    for ((k = from; k < to; k++)); do
        if fresh "${J_TARGET[k]}" "${J_INPUTS[k]}" "$k"; then
            SKIPPED=$((SKIPPED + 1))
            echo "fresh  ${J_NAME[k]}"
            continue
        fi
        for f in ${J_INPUTS[k]}; do
            if [ ! -e "$f" ]; then
                echo "FAILED ${J_NAME[k]}: its input $f does not exist"
                missing=1
                continue 2
            fi
        done
        printf '%s\t%s\t%s\n' "$(job_stem "$k")" "${J_TARGET[k]}" "${J_CMD[k]}" >>"$list"
        DONE=$((DONE + 1))
    done
    [ $missing = 0 ] || die "failed: a job's input is missing (logs in $LOGS/)"
    bash experiments/scripts/jobs.sh --jobs "$JOBS" "$list" "$LOGS"
    rc=$?
    rm -f "$list"
    [ $rc -eq 0 ] || die "failed (logs in $LOGS/; rerun to continue)"
}
trap 'echo "figures: interrupted; finished jobs are kept (rerun to continue)" >&2; exit 130' INT TERM

echo "figures: ${#GAITS[@]} gaits (${SPEEDS// /, } m/s), $HORSE, $JOBS parallel jobs, into $OUT/"
run_range 0 "$N_SIM"
run_range "$N_SIM" "$N_TABLE"
run_range "$N_TABLE" "$N_ALL"

# ------------------------------------------------------------ summary
echo "figures: $DONE jobs run, $SKIPPED up to date, $((SECONDS - T0)) s"
[ $DATA_ONLY = 0 ] || exit 0
echo "figures:"
for f in "$OUT"/fig*.pdf "$OUT"/fig*.png "$OUT"/fig*.gif "$TABLES"/*.csv "$TABLES"/*.tex; do
    [ -f "$f" ] && printf '  %-48s %8d bytes\n' "$f" "$(stat -c %s "$f")"
done
if [ -f "$DATA/disturb/$DISTURB_GAIT/disturb_summary.csv" ]; then
    echo "figures: Fig. 7 ($DISTURB_GAIT):"
    grep -v '^#' "$DATA/disturb/$DISTURB_GAIT/disturb_summary.csv" | sed 's/^/  /'
fi
