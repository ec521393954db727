#!/usr/bin/env bash
# Command-line checks of the figure and table subcommands (phases, sequence, disturb,
# sweep, cut, table, touchdown, continue, orbit) and of experiments/scripts/figures.sh: help, bad input (exit 2), outputs
# written whole (no temporary file left), short real runs on a committed gait.
# usage: tests/test_figures_cli.sh PATH/TO/horse
# Ends with a line "N passed, M failed"; exit status 0 only if M is 0.
set -u

horse=${1:?usage: test_figures_cli.sh PATH/TO/horse}
here=$(cd "$(dirname "$0")" && pwd)
root="$here/.."
gait="$root/experiments/gaits/gallop-5.0.ini"
work=$(mktemp -d "${TMPDIR:-/tmp}/test_figures_cli.XXXXXX")
trap 'rm -rf "$work"' EXIT

. "$here/lib.sh"

# run STATUS DESCRIPTION -- ARGS...: expect exit STATUS; stdout/stderr in $work/out, $work/err
run() { local want=$1 what=$2; shift 3; run_horse "$want" "$what" "$@"; }


exists() { # FILE DESCRIPTION
    if [ -s "$1" ]; then pass; else fail "$2: $1 missing or empty"; fi
}

no_tmp() { # DIR DESCRIPTION
    if find "$1" -name '*.tmp.*' | grep -q .; then fail "$2: temporary files left in $1"; else pass; fi
}

# --- help and bad input, every subcommand
for sub in phases sequence disturb sweep cut table; do
    run 0 "$sub --help" -- "$sub" --help
    contains "$work/out" "usage: horse $sub" "$sub --help prints its usage"
    run 0 "help $sub" -- help "$sub"
    run 2 "$sub with an unknown option" -- "$sub" "$gait" --out "$work/x" --frobnicate
    contains "$work/err" "--frobnicate" "$sub names the unknown option"
    run 2 "$sub without a gait file" -- "$sub" --out "$work/x"
done
for sub in phases sequence disturb sweep cut; do
    run 2 "$sub with a missing gait file" -- "$sub" "$work/none.ini" --out "$work/x"
    contains "$work/err" "none.ini" "$sub names the missing gait file"
    run 2 "$sub with a bad --set" -- "$sub" "$gait" --out "$work/x" --set gait.speed=fast
done
run 2 "phases without --out" -- phases "$gait"
run 2 "phases bad --cycles" -- phases "$gait" --out "$work/x" --cycles 0
run 2 "phases --min-cycles > --cycles" -- phases "$gait" --out "$work/x" --cycles 3 --min-cycles 4
run 2 "sequence bad --frames" -- sequence "$gait" --out "$work/x" --frames 1
run 2 "disturb bad --k-after" -- disturb "$gait" --out "$work/x" --k-after soft
run 2 "cut bad --tolerance" -- cut "$gait" --out "$work/x.csv" --tolerance 0
run 2 "cut unknown --disturbance" -- cut "$gait" --out "$work/x.csv" --disturbance shove
contains "$work/err" "shove" "cut names the unknown disturbance"
run 2 "cut --max beyond a cut's range" -- cut "$gait" --out "$work/x.csv" --max 1.5
run 2 "cut --tolerance above half of --max" -- cut "$gait" --out "$work/x.csv" --disturbance step --max 0.1 --tolerance 0.06
run 2 "table --robustness without its file" -- table "$gait" --data "$work/nodata" --out "$work/x" --robustness
run 2 "table without --data" -- table "$gait" --out "$work/x"
run 2 "table with no data" -- table "$gait" --data "$work/nodata" --out "$work/x"
contains "$work/err" "nodata/sweep/gallop-5.0.csv" "table names the missing file"

# --- horse continue: bad input is refused before any shooting
g52="$root/experiments/gaits/gallop-5.2.ini"
run 0 "continue --help" -- continue --help
contains "$work/out" "usage: horse continue" "continue --help prints its usage"
run 2 "continue with one gait" -- continue "$gait" --out "$work/b.csv"
contains "$work/err" "at least two gait files" "continue wants a family"
run 2 "continue without --out" -- continue "$gait" "$g52"
contains "$work/err" "--out" "continue names the missing --out"
run 2 "continue with an unknown option" -- continue "$gait" "$g52" --out "$work/b.csv" --frobnicate
contains "$work/err" "--frobnicate" "continue names the unknown option"
run 2 "continue with a missing gait file" -- continue "$gait" "$work/none.ini" --out "$work/b.csv"
contains "$work/err" "none.ini" "continue names the missing gait file"
run 2 "continue with a bad --step" -- continue "$gait" "$g52" --out "$work/b.csv" --step 0
contains "$work/err" "--step" "continue names the bad --step"
sed 's/^k_leg_hind = .*/k_leg_hind = 9000 ; N\/m/' "$g52" > "$work/other-family.ini"
run 2 "continue with gaits of two families" -- continue "$gait" "$work/other-family.ini" --out "$work/b.csv"
contains "$work/err" "controller.k_leg_hind differs" "continue names the differing fixed parameter"
run 2 "continue with two gaits of one speed" -- continue "$gait" "$gait" --out "$work/b.csv"
contains "$work/err" "the same gait.speed" "continue refuses a repeated speed"
run 2 "continue --from off the family" -- continue "$gait" "$g52" --out "$work/b.csv" --from 5.1
contains "$work/err" "not the speed of any gait" "continue names the bad --from"
run 2 "continue --resume without the file" -- continue "$gait" "$g52" --out "$work/none.csv" --resume
contains "$work/err" "none.csv" "continue --resume names the missing branch file"
printf 'point,u_m_per_s,period_s\n0,5.2,0.447\n1,oops,0.447\n' > "$work/bad-branch.csv"
run 2 "continue --resume from a malformed branch" -- continue "$gait" "$g52" --out "$work/bad-branch.csv" --resume
contains "$work/err" "bad-branch.csv" "continue --resume names the malformed branch file"
if [ -e "$work/b.csv" ]; then fail "continue wrote a branch on bad input"; else pass; fi
# A branch that ended is not computed again: --resume says so and exits 0 at once.
{
    printf 'point,u_m_per_s,mean_speed_m_per_s,period_s,stride_length_m,max_modulus,lead_re,lead_im,residual,newton_steps,jacobians'
    for i in $(seq 1 26); do printf ',x0_%d' "$i"; done; printf '\n'
    for k in 0 1; do
        printf '%d,5.%d,5.2,0.447,2.3,0.8,-0.8,0.1,1e-7,3,1' "$k" "$((2 + k))"
        for i in $(seq 1 26); do printf ',0.01'; done; printf '\n'
    done
    echo "# the branch ended after point 1: a test reason"
} > "$work/ended.csv"
cp "$work/ended.csv" "$work/ended-before.csv"
run 0 "continue --resume on an ended branch" -- continue "$gait" "$g52" --from 5.2 --to 7.8 --out "$work/ended.csv" --resume
contains "$work/out" "nothing to resume: the branch ended after point 1: a test reason" "continue --resume names why the branch ended"
if cmp -s "$work/ended.csv" "$work/ended-before.csv"; then pass; else fail "continue --resume changed an ended branch"; fi

# --- horse orbit: bad input is refused before any simulation
run 0 "orbit --help" -- orbit --help
contains "$work/out" "--average N" "orbit --help documents --average"
run 2 "orbit with --average 0" -- orbit "$gait" --average 0
contains "$work/err" "--average: '0'" "orbit names the bad --average"
run 2 "orbit with an unknown option" -- orbit "$gait" --frobnicate
contains "$work/err" "--frobnicate" "orbit names the unknown option"
run 2 "orbit with a missing gait file" -- orbit "$work/none.ini"
contains "$work/err" "none.ini" "orbit names the missing gait file"
run 2 "orbit --follow with --write-start" -- orbit "$gait" --follow 3 --write-start "$work/s.ini"
if [ -e "$work/s.ini" ]; then fail "orbit wrote a start file on bad input"; else pass; fi

# --- short real runs (2 s transient: the strides the search scores; few cycles)
d="$work/data"
# An output file's folder must exist (as for cp); a command's own --out DIR is made.
mkdir -p "$d/sweep" "$d/cut" "$d/push" "$d/pull" "$d/step" "$work/td"
run 0 "sequence" -- sequence "$gait" --transient 2 --frames 10 --out "$d/sequence"
for f in sequence.csv sequence_segments.csv animation.csv animation_segments.csv; do
    exists "$d/sequence/$f" "sequence writes $f"
done
rows=$(grep -vc '^#' "$d/sequence/sequence.csv")
[ "$rows" -eq 10 ] && pass || fail "sequence.csv: $rows lines, expected a header and 9 phases"
run 0 "phases" -- phases "$gait" --transient 2 --cycles 4 --min-cycles 3 --out "$d/phases/gallop-5.0"
for f in phases_aerial.csv phases_hind.csv phases_hind_fore.csv phases_fore.csv onsets.csv phases_cycles.csv; do
    exists "$d/phases/gallop-5.0/$f" "phases writes $f"
done
contains "$d/phases/gallop-5.0/onsets.csv" "fig5,fore,fore2" "onsets.csv has the fig5 row"
run 0 "sweep" -- sweep "$gait" --transient 2 --cycles 4 --out "$d/sweep/gallop-5.0.csv"
contains "$d/sweep/gallop-5.0.csv" "stride_frequency_hz" "sweep header names its columns"
run 0 "cut" -- cut "$gait" --cut-time 1 --window 3 --max-cycles 2 --tolerance 0.3 --out "$d/cut/gallop-5.0.csv"
contains "$d/cut/gallop-5.0.csv" "largest_cut" "cut header"
for k in push pull step; do
    run 0 "cut --disturbance $k" -- cut "$gait" --disturbance "$k" --cut-time 1 --window 3 --max-cycles 2 --max 0.2 --tolerance 0.1 --out "$d/$k/gallop-5.0.csv"
    contains "$d/$k/gallop-5.0.csv" "gallop-5.0,5,$k," "cut --disturbance $k writes its row"
done
# The forked trials are the runs from t = 0, bit for bit: with --no-fork every trial
# line and row is the same (a cut of the stiffness and a push, the two kinds of
# change; the soft-neck 6.8 m/s gait survives some and not others of both).
long_gait="$root/experiments/gaits/soft-neck/gallop-6.8.ini"
for k in stiffness push; do
    short=(--disturbance "$k" --cut-time 1 --window 3 --max-cycles 2 --max 0.8 --tolerance 0.2)
    run 0 "cut --disturbance $k --no-fork" -- cut "$long_gait" "${short[@]}" --no-fork --out "$work/direct-$k.csv"
    run 0 "cut --disturbance $k, forked" -- cut "$long_gait" "${short[@]}" --out "$work/forked-$k.csv"
    if [ "$(grep -c '^# trial' "$work/forked-$k.csv")" -ge 3 ] &&
        cmp -s <(sed 1d "$work/direct-$k.csv") <(sed 1d "$work/forked-$k.csv"); then
        pass
    else
        fail "cut --disturbance $k: the forked trials differ from --no-fork's (or fewer than 3 trials)"
        diff <(sed 1d "$work/direct-$k.csv") <(sed 1d "$work/forked-$k.csv") | head -5 >&2
    fi
done
# Interrupted while its trials are forked (the template is a child of horse cut): SIGINT
# to horse cut alone, and to its whole process group (Ctrl-C), exit 130 with no output
# and no process of the run left behind. (From /proc: a fresh Debian has no pgrep.)
has_child() {
    local f ppid
    for f in /proc/[0-9]*/stat; do
        read -r _ _ _ ppid _ < "$f" 2>/dev/null && [ "$ppid" = "$1" ] && return 0
    done
    return 1
}
procs_naming() {
    local f c
    for f in /proc/[0-9]*/cmdline; do
        c=$(tr '\0' ' ' < "$f" 2>/dev/null) && [[ $c == *"$1"* ]] && { f=${f#/proc/}; echo "${f%/cmdline}"; }
    done
}
for target in process group; do
    out="$work/interrupted-$target.csv"
    setsid "$horse" cut "$long_gait" --disturbance push --cut-time 1 --out "$out" >/dev/null 2>&1 &
    pid=$!
    for _ in $(seq 600); do
        has_child "$pid" && break
        sleep 0.1
    done
    if ! has_child "$pid"; then
        fail "cut interrupted ($target): no forked trials within 60 s"
        kill "$pid" 2>/dev/null
        wait "$pid"
        continue
    fi
    if [ "$target" = group ]; then kill -INT -- "-$pid"; else kill -INT "$pid"; fi
    wait "$pid"
    status=$?
    sleep 0.5
    left=$(procs_naming "$out")
    if [ "$status" -eq 130 ] && [ ! -e "$out" ] && [ -z "$left" ]; then
        pass
    else
        fail "cut interrupted ($target): exit $status (want 130), output $( [ -e "$out" ] && echo left || echo none), processes left: $left"
        [ -z "$left" ] || kill $left
    fi
done
printf 'gait,floquet_max_abs\ngallop-5.0,0.5\n' > "$work/results.csv"
run 0 "table" -- table "$gait" --data "$d" --out "$work/tables" --robustness "$work/results.csv"
contains "$work/tables/table_robustness.csv" ",0.500" "table_robustness takes the modulus from --robustness"
for t in gaits.csv table_cost.tex table_mechanics.tex table_ground.tex table_onsets.tex table_params.tex table_gaits.tex table_robustness.tex; do
    exists "$work/tables/$t" "table writes $t"
done
contains "$work/tables/table_cost.tex" "\\toprule" "LaTeX table uses booktabs"
no_tmp "$work" "every output renamed into place"

# --- touchdown: help, bad input, a short run with its CSV and LaTeX table
run 0 "touchdown --help" -- touchdown --help
contains "$work/out" "usage: horse touchdown" "touchdown --help prints its usage"
run 2 "touchdown with an unknown option" -- touchdown "$gait" --frobnicate
contains "$work/err" "--frobnicate" "touchdown names the unknown option"
run 2 "touchdown without a gait file" -- touchdown
run 2 "touchdown with a missing gait file" -- touchdown "$work/none.ini" --csv "$work/td/none.csv"
contains "$work/err" "none.ini" "touchdown names the missing gait file"
[ ! -e "$work/td/none.csv" ] && pass || fail "touchdown wrote a CSV for a missing gait file"
run 2 "touchdown with --after past --time" -- touchdown "$gait" --time 2 --after 3
run 1 "touchdown with no stance after --after" -- touchdown "$gait" --time 0.6 --after 0.5 --csv "$work/td/empty.csv"
[ ! -e "$work/td/empty.csv" ] && pass || fail "touchdown wrote a CSV without stances"
run 0 "touchdown" -- touchdown "$gait" --time 3 --after 1 --csv "$work/td/td.csv" --tex "$work/td/td.tex"
contains "$work/td/td.csv" "gallop-5.0,5," "touchdown writes a row per limb"
contains "$work/td/td.csv" "td_vx_m_s_mean" "touchdown CSV header"
contains "$work/td/td.tex" "\\toprule" "touchdown LaTeX table uses booktabs"
contains "$work/out" "fore2" "touchdown prints every limb"
no_tmp "$work/td" "touchdown outputs renamed into place"

# --- figures.sh: a missing gait is an error, not a skip
HORSE="$horse" SPEEDS="5.0 9.9" bash "$root/experiments/scripts/figures.sh" >"$work/out" 2>"$work/err"
got=$?
[ "$got" -ne 0 ] && pass || fail "figures.sh with a missing gait exited 0"
contains "$work/err" "gallop-9.9.ini" "figures.sh names the missing gait"
HORSE="$work/no-horse" bash "$root/experiments/scripts/figures.sh" >"$work/out" 2>"$work/err"
[ $? -ne 0 ] && pass || fail "figures.sh without a binary exited 0"

report
