#!/usr/bin/env bash
# Checks of `horse search`: the result does not depend on the thread count,
# on stopping and resuming, or on a real SIGINT; bad input exits 2.
# usage: tests/test_search.sh PATH/TO/horse
# Ends with a line "N passed, M failed"; exit status 0 only if M is 0.
#
# The gait files are compared without their "; command line:" comment, the
# one line that records how the search was invoked (--threads, --resume).
# The checkpoints hold no such line and are compared byte for byte.
set -u

horse=${1:?usage: test_search.sh PATH/TO/horse}
horse=$(cd "$(dirname "$horse")" && pwd)/$(basename "$horse")
work=$(mktemp -d "${TMPDIR:-/tmp}/test_search.XXXXXX")
trap 'rm -rf "$work"' EXIT

. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

# A tiny search: 4 candidates, 1.5 s each.
tiny=(--speed 5.2 --out gait.ini --population 4 --eval-time 1.5 --seed 7)

# search DIR STATUS DESCRIPTION ARGS...: run in DIR, expect exit STATUS.
search() {
    local dir=$1 want=$2 what=$3
    shift 3
    mkdir -p "$dir"
    (cd "$dir" && "$horse" search "$@" >out 2>err)
    local got=$?
    if [ "$got" -eq "$want" ]; then
        pass
    else
        fail "$what: exit $got, expected $want (horse search $*)"
        sed 's/^/    stderr: /' "$dir/err" >&2
    fi
}


# same DIR_A DIR_B DESCRIPTION: same gait (less the command line) and checkpoint.
same() {
    if [ ! -f "$1/gait.ini" ] || [ ! -f "$2/gait.ini" ]; then
        fail "$3: a gait file is missing"
        return
    fi
    if diff <(grep -v '^; command line:' "$1/gait.ini") \
            <(grep -v '^; command line:' "$2/gait.ini") >"$work/diff"; then
        pass
    else
        fail "$3: gait files differ"
        sed 's/^/    /' "$work/diff" >&2
    fi
    if cmp -s "$1/gait.ini.ckpt" "$2/gait.ini.ckpt"; then pass; else fail "$3: checkpoints differ"; fi
}

# --- the thread count does not change the result
search "$work/t1" 0 "threads 1" "${tiny[@]}" --generations 2 --threads 1
search "$work/t2" 0 "threads 2" "${tiny[@]}" --generations 2 --threads 2
same "$work/t1" "$work/t2" "--threads 1 vs 2"
contains "$work/t1/out" "search 5.2 m/s" "summary line"
contains "$work/t1/gait.ini" "; command line: horse search" "command line recorded"
contains "$work/t1/gait.ini" "; reproduce: horse search --speed 5.2" "reproducing command recorded"
contains "$work/t1/gait.ini" "seed 7" "seed recorded"
contains "$work/t1/gait.ini" "; stability" "stability recorded"
contains "$work/t1/gait.ini.ckpt" "generations_done 2" "checkpoint after generation 2"
# The written gait reads back (simulate accepts it).
if "$horse" simulate "$work/t1/gait.ini" --time 0.05 --quiet; then pass; else fail "gait file does not read back"; fi

# --- stop after 1 generation, resume to 2: the same as 2 at once
search "$work/r" 0 "1 generation" "${tiny[@]}" --generations 1 --quiet
contains "$work/r/gait.ini.ckpt" "generations_done 1" "checkpoint after generation 1"
search "$work/r" 0 "resume to 2" "${tiny[@]}" --generations 2 --resume --quiet
same "$work/t1" "$work/r" "resume vs straight"

# --- a real SIGINT, then --resume: the same as a straight run
gens=6
search "$work/straight" 0 "straight $gens generations" "${tiny[@]}" --generations $gens --quiet
mkdir -p "$work/int"
(
    cd "$work/int" || exit 1
    "$horse" search "${tiny[@]}" --generations $gens --threads 1 >out 2>err &
    pid=$!
    # Wait for the first checkpoint, then interrupt the second generation.
    for _ in $(seq 600); do
        [ -f gait.ini.ckpt ] && break
        sleep 0.05
    done
    kill -INT "$pid"
    wait "$pid"
    echo $? >rc
)
rc=$(cat "$work/int/rc" 2>/dev/null || echo none)
if [ "$rc" = 130 ]; then pass; else fail "SIGINT: exit $rc, expected 130"; fi
contains "$work/int/err" "--resume" "SIGINT message says how to resume"
if [ ! -f "$work/int/gait.ini" ]; then pass; else fail "SIGINT: a gait file was written"; fi
if grep -q '^generations_done [1-5]$' "$work/int/gait.ini.ckpt" 2>/dev/null; then
    pass
else
    fail "SIGINT: the checkpoint is not a partial one"
fi
search "$work/int" 0 "resume after SIGINT" "${tiny[@]}" --generations $gens --threads 1 --resume --quiet
same "$work/straight" "$work/int" "SIGINT + resume vs straight"

# --- resume refuses a checkpoint of another search
search "$work/r" 2 "resume with another seed" "${tiny[@]}" --generations 2 --resume --seed 8
contains "$work/r/err" "seed" "mismatch names the seed"
search "$work/r" 2 "resume with another gene set" "${tiny[@]}" --generations 2 --resume \
    --gene controller.back_target=0:0.5
search "$work/r" 2 "resume with another population" --speed 5.2 --out gait.ini --population 5 \
    --eval-time 1.5 --seed 7 --generations 2 --resume
search "$work/none" 2 "resume without a checkpoint" "${tiny[@]}" --generations 2 --resume
search "$work/r" 2 "resume with a steadiness weight" "${tiny[@]}" --generations 2 --resume \
    --steady 5
contains "$work/r/err" "--steady 0, not 5" "mismatch names the steadiness weight"

# --- the steadiness term (--steady): recorded in the checkpoint and the gait, and
# refused on resume without it. 4 s candidates: the second half holds 4 strides.
search "$work/s" 0 "steady search" --speed 5.2 --out gait.ini --population 4 --eval-time 4 \
    --seed 7 --generations 1 --steady 5 --quiet
contains "$work/s/gait.ini.ckpt" "steady 0x1.4p+2" "checkpoint records the weight"
contains "$work/s/gait.ini" "--steady 5 --gene" "reproducing command has --steady"
contains "$work/s/gait.ini" "the sum includes steadiness 5 x D" "fitness comment names the term"
search "$work/s" 2 "resume without --steady" --speed 5.2 --out gait.ini --population 4 \
    --eval-time 4 --seed 7 --generations 2 --resume
contains "$work/s/err" "--steady 5, not 0" "mismatch names the missing weight"
# A damaged optional line is refused as damage, not read as a missing option.
for damaged in "steady x" "steady -5" "steady 5 5" "steady"; do
    mkdir -p "$work/sd"
    cp "$work/s/gait.ini" "$work/s/gait.ini.ckpt" "$work/sd/"
    sed -i "s/^steady .*/$damaged/" "$work/sd/gait.ini.ckpt"
    search "$work/sd" 2 "resume from a checkpoint with '$damaged'" --speed 5.2 --out gait.ini \
        --population 4 --eval-time 4 --seed 7 --generations 2 --steady 5 --resume
    contains "$work/sd/err" "is not a complete search checkpoint" "'$damaged' named as damage"
done

# --- --touchdown-over: each limb's touchdown speed above V counts, not only the
# worst limb's. On a friction-table gait, the first generation's candidates do
# not depend on the fitness, so the base candidate (candidate 0) is the same gait
# under each: its fitness must fall with V = 0 (u = the sum of the four limbs'
# speeds, more than the worst one) and rise with V = 20 m/s (u = 0).
fgait=$(cd "$(dirname "$0")/.." && pwd)/experiments/gaits/friction/gallop-5.2.ini
td=(--speed 5.2 --out gait.ini --base "$fgait" --population 4 --eval-time 4 --seed 7
    --generations 1 --touchdown 200 --quiet
    --gene gait.hind2_angle=0.8:1 --gene gait.fore1_angle=1.1:1.4) # boxes that hold the base's
search "$work/td" 0 "touchdown search" "${td[@]}"
search "$work/td0" 0 "touchdown search, --touchdown-over 0" "${td[@]}" --touchdown-over 0
search "$work/td20" 0 "touchdown search, --touchdown-over 20" "${td[@]}" --touchdown-over 20
contains "$work/td0/gait.ini.ckpt" "touchdown_over 0x0p+0" "checkpoint records --touchdown-over"
contains "$work/td20/gait.ini" "--touchdown-over 20 --gene" "reproducing command has --touchdown-over"
contains "$work/td20/gait.ini" "G's u: the sum over the limbs" "fitness comment names the sum"
base_fitness() { printf '%.17g' "$(awk '$1 == "candidate" && $2 == 0 { print $3 }' "$1/gait.ini.ckpt")"; }
f_worst=$(base_fitness "$work/td") f_sum=$(base_fitness "$work/td0") f_none=$(base_fitness "$work/td20")
if awk -v a="$f_sum" -v b="$f_worst" -v c="$f_none" 'BEGIN { exit !(a < b && b < c) }'; then
    pass
else
    fail "base candidate's fitness: --touchdown-over 0 $f_sum, worst limb $f_worst, --touchdown-over 20 $f_none (expected increasing)"
fi
search "$work/td0" 2 "resume with another --touchdown-over" "${td[@]}" --generations 2 --resume \
    --touchdown-over 0.5
contains "$work/td0/err" "--touchdown-over 0, not --touchdown-over 0.5" "mismatch names the value"
search "$work/td0" 2 "resume without --touchdown-over" "${td[@]}" --generations 2 --resume
contains "$work/td0/err" "not no --touchdown-over" "mismatch names the missing option"

# --- --set: a fixed parameter of the base, kept in the gait, the reproducing
# command and the checkpoint's fingerprint of the base
search "$work/set" 0 "search with --set" "${tiny[@]}" --generations 1 \
    --set controller.k_neck=500 --quiet
contains "$work/set/gait.ini" "k_neck = 500 ;" "the gait carries the --set value"
contains "$work/set/gait.ini" "--set controller.k_neck=500 --seed" "reproducing command has --set"
contains "$work/set/gait.ini" "then --set controller.k_neck=500" "base comment names --set"
search "$work/set" 2 "resume with another --set" "${tiny[@]}" --generations 2 --resume \
    --set controller.k_neck=600
contains "$work/set/err" "other base parameters" "mismatch names the base"
search "$work/set" 2 "resume without --set" "${tiny[@]}" --generations 2 --resume
search "$work/set" 0 "resume with the same --set" "${tiny[@]}" --generations 2 --resume \
    --set controller.k_neck=500 --quiet

# --- bad input
search "$work/bad" 2 "no --speed" --out gait.ini
contains "$work/bad/err" "--speed" "missing --speed named"
search "$work/bad" 2 "no --out" --speed 5.2
contains "$work/bad/err" "--out" "missing --out named"
search "$work/bad" 2 "unknown option" --speed 5.2 --out gait.ini --frobnicate
contains "$work/bad/err" "--frobnicate" "unknown option named"
search "$work/bad" 2 "bad speed" --speed fast --out gait.ini
search "$work/bad" 2 "bad population" --speed 5.2 --out gait.ini --population 3
search "$work/bad" 2 "bad threads" --speed 5.2 --out gait.ini --threads 0
search "$work/bad" 2 "bad seed" --speed 5.2 --out gait.ini --seed -1
search "$work/bad" 2 "bad steadiness weight" --speed 5.2 --out gait.ini --steady -1
contains "$work/bad/err" "--steady" "bad --steady named"
search "$work/bad" 2 "--touchdown-over without --touchdown" --speed 5.2 --out gait.ini \
    --touchdown-over 0.9
contains "$work/bad/err" "--touchdown-over needs --touchdown" "the missing weight named"
search "$work/bad" 2 "bad --touchdown-over" --speed 5.2 --out gait.ini --touchdown 1 \
    --touchdown-over -1
search "$work/bad" 2 "gene without range" --speed 5.2 --out gait.ini --gene controller.back_target
search "$work/bad" 2 "gene without colon" --speed 5.2 --out gait.ini --gene controller.back_target=0.1
search "$work/bad" 2 "gene bad number" --speed 5.2 --out gait.ini --gene controller.back_target=0:x
search "$work/bad" 2 "gene min >= max" --speed 5.2 --out gait.ini --gene controller.back_target=0.5:0.5
search "$work/bad" 2 "gene out of range" --speed 5.2 --out gait.ini --gene controller.back_target=0:3
contains "$work/bad/err" "allowed range" "out-of-range gene gives the range"
search "$work/bad" 2 "unknown gene" --speed 5.2 --out gait.ini --gene controller.nope=0:1
search "$work/bad" 2 "integer gene" --speed 5.2 --out gait.ini \
    --gene controller.early_touchdown_starts_clock=0:1
search "$work/bad" 2 "speed as a gene" --speed 5.2 --out gait.ini --gene gait.speed=4:6
search "$work/bad" 2 "gene twice" --speed 5.2 --out gait.ini \
    --gene controller.back_target=0:0.5 --gene controller.back_target=0:0.4
search "$work/bad" 2 "--set unknown key" --speed 5.2 --out gait.ini --set controller.nope=1
contains "$work/bad/err" "nope" "unknown --set key named"
search "$work/bad" 2 "--set out of range" --speed 5.2 --out gait.ini --set controller.k_neck=-1
contains "$work/bad/err" "allowed range" "out-of-range --set gives the range"
search "$work/bad" 2 "--set without value" --speed 5.2 --out gait.ini --set
search "$work/bad" 2 "unreadable base" --speed 5.2 --out gait.ini --base "$work/no-such.ini"
contains "$work/bad/err" "no-such.ini" "unreadable base named"
if ls "$work/bad"/gait.ini* >/dev/null 2>&1; then fail "bad input wrote output"; else pass; fi
search "$work/bad" 0 "--help" --help
contains "$work/bad/out" "usage: horse search" "--help prints usage"

report
