#!/usr/bin/env bash
# Command-line checks of the horse binary: exit statuses, messages, outputs.
# usage: tests/test_cli.sh PATH/TO/horse
# Ends with a line "N passed, M failed"; exit status 0 only if M is 0.
set -u

horse=${1:?usage: test_cli.sh PATH/TO/horse}
here=$(cd "$(dirname "$0")" && pwd)
example="$here/../experiments/gaits/example-5.2.ini"
work=$(mktemp -d "${TMPDIR:-/tmp}/test_cli.XXXXXX")
trap 'rm -rf "$work"' EXIT

. "$here/lib.sh"

# run STATUS DESCRIPTION -- ARGS...: expect exit STATUS; keeps stdout/stderr in $work/out, $work/err
run() { local want=$1 what=$2; shift 3; run_horse "$want" "$what" "$@"; }


# --- usage errors
run 2 "no arguments" --
contains "$work/err" "usage: horse" "no arguments prints usage"
run 2 "unknown subcommand" -- gallop-please
contains "$work/err" "unknown subcommand" "unknown subcommand message"
run 2 "unknown top-level option" -- --frobnicate
run 2 "unknown simulate option" -- simulate "$example" --frobnicate
contains "$work/err" "--frobnicate" "unknown option named"
contains "$work/err" "usage: horse simulate" "unknown option prints usage"
run 2 "unknown params option" -- params --frobnicate
run 2 "simulate without a gait file" -- simulate
run 2 "bad --time" -- simulate "$example" --time abc
run 2 "bad --rate" -- simulate "$example" --rate 0
run 2 "bad --integrator" -- simulate "$example" --integrator rk4
contains "$work/err" "merson" "bad --integrator lists the names"
run 2 "bad --accuracy" -- simulate "$example" --accuracy 2
run 2 "bad --set" -- simulate "$example" --set gait.speed=fast
contains "$work/err" "speed" "bad --set names the key"
run 2 "help for an unknown subcommand" -- help gallop-please

# --- help
run 0 "--help" -- --help
contains "$work/out" "simulate" "--help lists simulate"
run 0 "help" -- help
for sub in simulate params; do
    run 0 "$sub --help" -- "$sub" --help
    contains "$work/out" "usage: horse $sub" "$sub --help"
    run 0 "help $sub" -- help "$sub"
    contains "$work/out" "usage: horse $sub" "help $sub"
done

# --- params
run 0 "params" -- params
contains "$work/out" "gait.v_target_hind" "params lists gait keys"
contains "$work/out" "sim.integrator" "params lists sim keys"
run 0 "params --markdown" -- params --markdown
contains "$work/out" "| \`controller.gv_hind\` |" "markdown table row"

# --- bad gait files: exit 2, message names the problem, no output written
run 2 "missing gait file" -- simulate "$work/no-such.ini" --out "$work/missing.csv"
contains "$work/err" "no-such.ini" "missing file named"
if ls "$work"/missing.csv* >/dev/null 2>&1; then fail "missing gait file created output"; else pass; fi

sed 's/^v_target_fore.*/v_target_fore = 4.5x/' "$example" >"$work/bad.ini"
run 2 "malformed gait" -- simulate "$work/bad.ini" --out "$work/bad.csv"
contains "$work/err" "v_target_fore" "malformed gait names the key"
contains "$work/err" "bad.ini:" "malformed gait names the file"
if ls "$work"/bad.csv* >/dev/null 2>&1; then fail "malformed gait created output"; else pass; fi

grep -v '^fore2_angle' "$example" >"$work/missing-key.ini"
run 2 "gait without a required key" -- simulate "$work/missing-key.ini"
contains "$work/err" "fore2_angle" "missing key named"

printf '[gait]\nspeed = 5\n[wings]\nspan = 2\n' >"$work/section.ini"
run 2 "unknown section" -- simulate "$work/section.ini"
contains "$work/err" "[wings]" "unknown section named"

# --- a short run of the example
"$horse" simulate "$example" --time 0.2 --out "$work/X.csv" >"$work/out" 2>"$work/err"
status=$?
if [ "$status" -eq 0 ] || [ "$status" -eq 3 ]; then pass; else
    fail "short simulate: exit $status, expected 0 or 3"
    sed 's/^/    stderr: /' "$work/err" >&2
fi
contains "$work/out" "status:" "summary printed"
contains "$work/out" "realtime_factor:" "summary has the realtime factor"
if ls "$work"/X.csv.tmp* >/dev/null 2>&1; then fail "temporary CSV left behind"; else pass; fi
if [ "$status" -eq 0 ]; then
    if [ -f "$work/X.csv" ]; then pass; else fail "no X.csv after a completed run"; fi
    header=$(head -n 1 "$work/X.csv" 2>/dev/null)
    required="t com_x com_z com_vx com_vz pitch pitch_rate body_x body_z back_angle neck_angle ground_k"
    for l in hind1 hind2 fore1 fore2; do
        for c in contact phase fx fz angle angle_vertical length foot_x foot_z foot_vx foot_vz slip slid hip_torque leg_force; do
            required="$required ${l}_$c"
        done
    done
    required="$required e_kinetic e_gravity e_elastic work_actuators dissipated_ground"
    required="$required dissipated_stops dissipated_friction energy_balance"
    missing=""
    for col in $required; do
        case ",$header," in *",$col,"*) ;; *) missing="$missing $col" ;; esac
    done
    if [ -z "$missing" ]; then pass; else fail "CSV header lacks:$missing"; fi
    ncols=$(echo "$header" | tr ',' '\n' | wc -l)
    if [ "$ncols" -eq 80 ]; then pass; else fail "CSV header has $ncols columns, expected 80 (12 + 4 x 15 + 8)"; fi
    rows=$(($(wc -l <"$work/X.csv") - 1))
    # 1000 Hz over 0.2 s, the first sample at t = 0
    if [ "$rows" -ge 200 ] && [ "$rows" -le 202 ]; then pass; else fail "CSV has $rows rows"; fi
    badrow=$(awk -F, -v n="$ncols" 'NR > 1 && NF != n { print NR; exit }' "$work/X.csv")
    if [ -z "$badrow" ]; then pass; else fail "CSV row $badrow has the wrong number of fields"; fi
fi

# --json: one object with the summary's fields
"$horse" simulate "$example" --time 0.05 --json >"$work/out" 2>"$work/err"
status=$?
if [ "$status" -eq 0 ] || [ "$status" -eq 3 ]; then pass; else fail "--json run: exit $status"; fi
for key in status reason t_end distance mean_speed steps realizations events wall_time realtime_factor; do
    contains "$work/out" "\"$key\":" "--json has $key"
done
if [ "$(wc -l <"$work/out")" -eq 1 ]; then pass; else fail "--json is not one line"; fi

# --quiet: nothing on stdout
"$horse" simulate "$example" --time 0.02 --quiet >"$work/out" 2>"$work/err"
if [ ! -s "$work/out" ]; then pass; else fail "--quiet printed on stdout"; fi

# --- the option table: one wording for every subcommand's bad options
for sub in check sweep; do
    out=()
    [ "$sub" = sweep ] && out=(--out "$work/o.csv")
    run 2 "$sub: a missing value" -- "$sub" "$example" "${out[@]}" --transient
    contains "$work/err" "--transient needs a value" "$sub: a missing value is named"
    contains "$work/err" "usage: horse $sub" "$sub: a missing value prints usage"
    run 2 "$sub: a value out of range" -- "$sub" "$example" "${out[@]}" --cycles=2
    contains "$work/err" "--cycles: '2' is not a whole number in [3," "$sub: the range is named"
done
run 2 "cut: a value out of range" -- cut "$example" --out "$work/o.csv" --window 2
contains "$work/err" "--window: '2' is not a whole number in [3, 200]" "cut: the range is named"
run 2 "cut: a missing value" -- cut "$example" --out "$work/o.csv" --cut-time
contains "$work/err" "--cut-time needs a value" "cut says needs a value, as the others"
run 2 "simulate --time=x" -- simulate "$example" --time=x
contains "$work/err" "--time: 'x' is not a time in (0, 1e6] s" "simulate --time names its range"
run 2 "check: two gait files" -- check "$example" "$example"
contains "$work/err" "one gait file only" "check: one gait file only"
if ls "$work"/o.csv* >/dev/null 2>&1; then fail "a bad command line wrote output"; else pass; fi

# search, disturb, precision and bench: exit 2, the option named, nothing written
# bad CASE-NAME OPTION OUTPUT -- ARGS...: OPTION in stderr and no OUTPUT* afterwards
bad() {
    local what=$1 option=$2 output=$3
    shift 3
    run 2 "$what" "$@"
    contains "$work/err" "$option" "$what: the option is named"
    if ls "$output"* >/dev/null 2>&1; then fail "$what: wrote $(basename "$output")"; else pass; fi
}
s_args=(search --speed 6.8 --eval-time 1 --population 4 --generations 1 --out "$work/s.ini")
bad "search: unknown option" "--frobnicate" "$work/s.ini" -- "${s_args[@]}" --frobnicate
contains "$work/err" "unknown option '--frobnicate'" "search: the table's wording"
bad "search: a missing value" "--threads needs a value" "$work/s.ini" -- "${s_args[@]}" --threads
bad "search: out of range" "--population: '3' is not a count in [4, 1e5]" "$work/s.ini" -- \
    "${s_args[@]}" --population 3
bad "search: a malformed number" "--speed: 'fast' is not a speed in (0, 20] m/s" "$work/s.ini" -- \
    "${s_args[@]}" --speed fast
bad "search: a bad seed" "--seed: '-1' is not a whole number" "$work/s.ini" -- "${s_args[@]}" --seed -1
bad "search: --gene without a value" "--gene needs section.key=min:max" "$work/s.ini" -- \
    "${s_args[@]}" --gene
d_args=(disturb "$example" --out "$work/d")
bad "disturb: unknown option" "--frobnicate" "$work/d" -- "${d_args[@]}" --frobnicate
bad "disturb: a missing value" "--cut-time needs a value" "$work/d" -- "${d_args[@]}" --cut-time
bad "disturb: out of range" "--window: '2' is not a whole number in [3, 200]" "$work/d" -- \
    "${d_args[@]}" --window 2
bad "disturb: a malformed number" "--k-after: '1x' is not a stiffness" "$work/d" -- \
    "${d_args[@]}" --k-after 1x
p_args=(precision "$example" --out "$work/p" --steps none --integrators merson --accuracies 1e-3)
bad "precision: unknown option" "--frobnicate" "$work/p" -- "${p_args[@]}" --frobnicate
bad "precision: a missing value" "--reference needs a value" "$work/p" -- "${p_args[@]}" --reference
bad "precision: out of range" "--reference: '0.1' is not an accuracy in [1e-12, 1e-4]" "$work/p" -- \
    "${p_args[@]}" --reference 0.1
bad "precision: a bad list" "--accuracies: '1e-3,x' is not 'none' or a comma-separated list" \
    "$work/p" -- "${p_args[@]}" --accuracies 1e-3,x
b_args=(bench "$example" --strides 1 --runs 1 --json-out "$work/b.json")
bad "bench: unknown option" "--frobnicate" "$work/b.json" -- "${b_args[@]}" --frobnicate
bad "bench: a missing value" "--runs needs a value" "$work/b.json" -- "${b_args[@]}" --runs
bad "bench: out of range" "--strides: '0' is not a whole number in [1, 1000]" "$work/b.json" -- \
    "${b_args[@]}" --strides 0
bad "bench: a malformed number" "--runs: '2x' is not a whole number in [1, 64]" "$work/b.json" -- \
    "${b_args[@]}" --runs 2x

# --- the output rate changes nothing but the rows: samples are interpolated
# between the integrator's own steps, so the 500 Hz record is every other row
# of the 1 kHz one, and the run's physical summary is the same.
"$horse" simulate "$example" --time 1.5 --rate 1000 --out "$work/r1000.csv" --json > "$work/s1000.json"
"$horse" simulate "$example" --time 1.5 --rate 500 --out "$work/r500.csv" --json > "$work/s500.json"
if awk 'NR == 1 || NR % 2 == 0' "$work/r1000.csv" | cmp -s - "$work/r500.csv"; then
    pass
else
    fail "the 500 Hz CSV is not every other row of the 1 kHz CSV"
fi
physics() { sed 's/"wall_time": [^,]*,//; s/"realtime_factor": [^,]*,//; s/"csv": [^,]*,//; s/"rows": [^,]*,//' "$1"; }
if [ "$(physics "$work/s1000.json")" = "$(physics "$work/s500.json")" ]; then
    pass
else
    fail "the summary's physical numbers differ between 1 kHz and 500 Hz: $(physics "$work/s1000.json") / $(physics "$work/s500.json")"
fi

# --- check's second window: the first report is the one a run without it
# prints (the run goes on, its steps do not change), the second is the one a run
# with that window alone prints.
run 2 "check: --also-cycles alone" -- check "$example" --also-cycles 5
contains "$work/err" "--also-cycles needs --also-transient" "check: --also-cycles alone is named"
gallop="$here/../experiments/gaits/soft-neck/gallop-5.2.ini"
"$horse" check "$gallop" --transient 1 --cycles 4 --json > "$work/c_first.json"
"$horse" check "$gallop" --transient 3 --cycles 5 --json > "$work/c_second.json"
"$horse" check "$gallop" --transient 1 --cycles 4 --also-transient 3 --also-cycles 5 --json \
    > "$work/c_both.json"
if python3 - "$work/c_first.json" "$work/c_second.json" "$work/c_both.json" <<'EOF'
import json, sys
first, second, both = (json.load(open(f)) for f in sys.argv[1:])
also = both.pop("also")
run_end = ("t_end", "time_limit", "strides_total")   # the run's, not the window's
bad = [k for k in first if k not in run_end and first[k] != both[k]]
bad += ["also." + k for k in second if second[k] != also[k]]
if bad or not first["cycles"] or not also["cycles"]:
    print("FAILED: check --also-transient: the windows differ from their own runs in %s" % bad)
    sys.exit(1)
EOF
then pass; else fail "check --also-transient changes a window's report"; fi

report
