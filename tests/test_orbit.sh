#!/usr/bin/env bash
# Periodic orbits of the committed gaits (docs/orbit.md):
# (a) with --reference RESULTS.csv: every gait of GAIT_DIR has a row there whose
#     floquet_max_abs (the cycle make reference converged with horse regress's
#     starts) plus its tol_floquet_max_abs is below 1: the record says every
#     committed gait's period-1 cycle is stable. (b)-(f) recompute it for SPEED...;
#     test_regression checks that each row's other columns still fit its gait.
# (b) `horse orbit` converges, to a residual below its tolerance (1e-8 in the
#     state's units), with the trivial multiplier within 1e-3 of 1 along the
#     flow and every other multiplier inside the unit circle;
# (c) a run started from the orbit's --write-start file stays on it: over 5
#     cycles each hind1 touchdown state differs from the previous one by less
#     than 1e-6 (max-norm; m, rad, m/s, rad/s, s), at the orbit's accuracy.
#     For scale, the same gait from its usual airborne start drifts by 1e-3 to
#     1e-1 per cycle after 20 s.
# (d) with --reference RESULTS.csv (tests/reference/results.csv, make reference):
#     max_modulus equals the file's floquet_max_abs within its tol_floquet_max_abs,
#     the numerical regression check of the multipliers (horse regress leaves it
#     to this test, which has the orbit at hand: --no-orbit).
# (e) a small disturbance decays at the dominant multiplier (a consistency
#     check): from the start file with pitch_rate raised by 0.002 rad/s, --follow 40
#     at accuracy 1e-9; the least-squares slope of ln drift over cycles 10-40
#     (the faster modes gone) gives a decay per cycle that must equal max_modulus
#     within 0.03. docs/orbit.md measured 0.002 on an earlier gait. At 6.8 m/s the
#     decay is 0.81936 at 1e-10 and 0.81956 at 1e-9 (23 s instead of 40; at 1e-8
#     it is 0.8068, off by 0.013).
# (f) the Fig. 7 recovery follows the soft ground's multipliers: the start file run on
#     the 698 kN/m ground (--follow 40, the decay fitted over all 40 cycles) approaches
#     the soft ground's cycle by its max_modulus per cycle, within 0.03 (docs/orbit.md:
#     0.8320 against 0.8305 at 5.2 m/s with the paper's neck spring; 0.7924 against
#     0.7876 at 6.8 m/s on the soft-neck table).
# Usage: test_orbit.sh [--reference RESULTS.csv] HORSE_BINARY GAIT_DIR SPEED...
set -u
reference=""
if [ "${1:-}" = --reference ]; then
    reference=$2
    shift 2
fi
horse=$1
dir=$2
shift 2
speeds=("$@")
if [ "${#speeds[@]}" -eq 0 ]; then
    echo "test_orbit.sh: no speeds given" >&2
    exit 2
fi
. "$(dirname "$0")/lib.sh"
tmp=$(mktemp -d)
soft_pid=""
trap '[ -z "$soft_pid" ] || kill "$soft_pid" 2>/dev/null; rm -rf "$tmp"' EXIT

# (a) The reference's record of every gait in the table.
if [ -n "$reference" ]; then
    for gait in "$dir"/gallop-*.ini; do
        stem=$(basename "$gait" .ini)
        if python3 - "$reference" "$stem" <<'EOF'
import csv, sys
rows = [r for r in csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith("#"))
        if r["gait"] == sys.argv[2]]
if not rows or not rows[0]["floquet_max_abs"]:
    print("FAILED: %s has no floquet_max_abs for %s" % (sys.argv[1], sys.argv[2]))
    sys.exit(1)
mu, tol = float(rows[0]["floquet_max_abs"]), float(rows[0]["tol_floquet_max_abs"])
print("%s: floquet_max_abs %.4f +- %.4f in %s" % (sys.argv[2], mu, tol, sys.argv[1]))
if not mu + tol < 1:
    print("FAILED: %s: floquet_max_abs %.4f + tol %.4f is not below 1: its cycle is not "
          "stable by the record" % (sys.argv[2], mu, tol))
    sys.exit(1)
EOF
        then pass; else fail "(the lines above)"; fi
    done
fi

# Bad input is refused before any shooting: exit 2, the option named, nothing printed.
for args in "--strides 3" "--strides 0" "--strides 2 --average 4"; do
    # shellcheck disable=SC2086 # the options split on purpose
    "$horse" orbit "$dir/gallop-${speeds[0]}.ini" $args > "$tmp/out" 2> "$tmp/err"
    status=$?
    if [ "$status" -eq 2 ] && grep -q -- "--strides" "$tmp/err" && [ ! -s "$tmp/out" ]; then
        pass
    else
        fail "horse orbit $args: exit $status (want 2, a message naming --strides, no output)"
    fi
done

# decay_check FOLLOW.json ORBIT.json WHAT: the decay per cycle of a --follow run equals the
# orbit's max_modulus within 0.03.
decay_check() {
    python3 - "$1" "$2" "$u" "$3" <<'EOF'
import json, sys
decay = json.load(open(sys.argv[1]))["decay_per_cycle"]
mu = json.load(open(sys.argv[2]))["max_modulus"]
u, what = sys.argv[3], sys.argv[4]
print("%s m/s: %s decays by %.4f per cycle; max_modulus %.4f; difference %+.4f"
      % (u, what, decay, mu, decay - mu))
if not abs(decay - mu) <= 0.03:
    print("FAILED: %s m/s: %s: decay %.4f per cycle is not the dominant multiplier's %.4f "
          "within 0.03" % (u, what, decay, mu))
    sys.exit(1)
EOF
}

for u in "${speeds[@]}"; do
    # A speed left early (a failure above) leaves its soft-ground shooting behind.
    if [ -n "$soft_pid" ]; then kill "$soft_pid" 2>/dev/null; wait "$soft_pid"; soft_pid=""; fi
    gait=$dir/gallop-$u.ini
    if [ ! -f "$gait" ]; then
        fail "$gait is missing from the gait table"
        continue
    fi
    start=$tmp/start-$u.ini
    # (f)'s soft-ground cycle needs nothing from (b)-(e): it runs beside them, on a
    # second core when there is one (the longest shooting of this test).
    soft=(--set ground.k_z=698000 --set ground.k_x=698000)
    "$horse" orbit "$gait" "${soft[@]}" --json > "$tmp/soft.json" &
    soft_pid=$!
    "$horse" orbit "$gait" --json --write-start "$start" > "$tmp/orbit.json"
    status=$?
    if [ "$status" -eq 0 ]; then pass; else fail "$u m/s: horse orbit exit $status"; continue; fi
    python3 - "$tmp/orbit.json" "$u" "$reference" <<'EOF' && pass || fail "(the lines above)"
import csv, json, math, sys
o = json.load(open(sys.argv[1]))
u = sys.argv[2]
bad = []
if sys.argv[3]:
    rows = [r for r in csv.DictReader(l for l in open(sys.argv[3]) if not l.startswith("#"))
            if r["gait"] == "gallop-" + u]
    if not rows:
        bad.append("%s has no row for gallop-%s (make reference)" % (sys.argv[3], u))
    elif not rows[0].get("floquet_max_abs"):
        # make reference leaves the cell empty when an orbit did not converge.
        print("note: %s has no floquet_max_abs for gallop-%s: not compared" % (sys.argv[3], u))
    else:
        want, tol = float(rows[0]["floquet_max_abs"]), float(rows[0]["tol_floquet_max_abs"])
        if not abs(o["max_modulus"] - want) <= tol:
            bad.append("floquet_max_abs moved from %.9g (%s) to %.9g: |difference| %.3e > "
                       "tolerance %.3e" % (want, sys.argv[3], o["max_modulus"],
                                           abs(o["max_modulus"] - want), tol))
if not o["converged"] or not o["residual"] < o["tolerance"] or o["tolerance"] > 1e-8:
    bad.append("residual %g, tolerance %g" % (o["residual"], o["tolerance"]))
m = o["multipliers"]
t = o["trivial_index"]
if abs(m[t][0] - 1) > 1e-3 or abs(m[t][1]) > 1e-3 or o["trivial_alignment"] < 0.99:
    bad.append("trivial multiplier %s, alignment %g" % (m[t], o["trivial_alignment"]))
worst = max(math.hypot(*z) for j, z in enumerate(m) if j != t)
if not worst < 1 or abs(worst - o["max_modulus"]) > 1e-8:   # JSON has 9 digits
    bad.append("largest non-trivial modulus %g (max_modulus %g)" % (worst, o["max_modulus"]))
if len(m) != o["dimension"]:
    bad.append("%d multipliers for dimension %d" % (len(m), o["dimension"]))
print("%s m/s: residual %.2e, period %.9f s, max_modulus %.6f, %d multipliers"
      % (u, o["residual"], o["period"], o["max_modulus"], len(m)))
for b in bad:
    print("FAILED: %s m/s: %s" % (u, b))
sys.exit(1 if bad else 0)
EOF
    "$horse" orbit "$start" --follow 5 --json > "$tmp/follow.json"
    status=$?
    if [ "$status" -eq 0 ]; then pass; else fail "$u m/s: --follow from the start file, exit $status"; continue; fi
    python3 - "$tmp/follow.json" "$u" <<'EOF' && pass || fail "(the lines above)"
import json, sys
f = json.load(open(sys.argv[1]))
u = sys.argv[2]
drift = [c["drift"] for c in f["cycles"]]
print("%s m/s: drift per cycle from the orbit's start: %s" % (u, " ".join("%.1e" % d for d in drift)))
if not max(drift) < 1e-6:
    print("FAILED: %s m/s: a run from the orbit's start drifts by %g in a cycle (bound 1e-6)"
          % (u, max(drift)))
    sys.exit(1)
EOF
    # (e) The decay of a small disturbance against the dominant multiplier.
    pitch_rate=$(awk '/^\[/ { in_state = ($0 ~ /^\[state\]/) }
                      in_state && $1 == "pitch_rate" { print $3 + 0.002; exit }' "$start")
    if [ -z "$pitch_rate" ]; then fail "$u m/s: no [state] pitch_rate in $start"; continue; fi
    "$horse" orbit "$start" --follow 40 --fit-from 10 --set state.pitch_rate="$pitch_rate" \
        --accuracy 1e-9 --json > "$tmp/decay.json"
    status=$?
    if [ "$status" -eq 0 ]; then pass; else fail "$u m/s: --follow from a disturbed start, exit $status"; continue; fi
    decay_check "$tmp/decay.json" "$tmp/orbit.json" \
        "a 0.002 rad/s pitch-rate disturbance (cycles 10-40)" && pass || fail "(the lines above)"
    # (f) Fig. 7 on the cycle: the stiff ground's cycle state with the soft ground under
    # it (the section is in the air, so this is the paper's cut) approaches the soft
    # ground's cycle at that cycle's dominant multiplier. The soft cycle at the
    # default accuracy, 1e-10, as in (b): at 1e-8 its largest modulus at 6.8 m/s came
    # out 0.818-0.842, depending on where Newton started, against 0.788 at 1e-10. The
    # run after the cut at 1e-8 (CI's time): its decay moves by 1e-4 from 1e-10.
    wait "$soft_pid"
    status=$?
    soft_pid=""
    if [ "$status" -eq 0 ]; then pass; else fail "$u m/s: horse orbit on the soft ground, exit $status"; continue; fi
    "$horse" orbit "$start" "${soft[@]}" --accuracy 1e-8 --follow 40 --json > "$tmp/cut.json"
    status=$?
    if [ "$status" -eq 0 ]; then pass; else fail "$u m/s: --follow after the cut, exit $status"; continue; fi
    decay_check "$tmp/cut.json" "$tmp/soft.json" \
        "the Fig. 7 cut (964 -> 698 kN/m) made on the cycle (cycles 1-40)" \
        && pass || fail "(the lines above)"
done
report
