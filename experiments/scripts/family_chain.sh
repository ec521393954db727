#!/usr/bin/env bash
# make family-soft-neck: a family of gallops at every 0.1 m/s from a gait table, by a
# chain of local refinements (docs/orbit.md, "A family of gallops"). The table's gaits are
# its members (links to them). In increasing speed, each new speed U gets the six
# unknowns interpolated between its nearest members so far (horse gait --branch none,
# so a member found at the last speed seeds the next), the other keys as the table holds
# them. A candidate is kept when it passes the paper's test after 5 s and after 40 s
# (horse check --also-transient 40 --also-cycles 45) with its mean speed within 2 % of
# U. Otherwise a local search around it (horse search, the six unknowns within
# +-0.06 rad and +-0.25 m/s of the candidate's, 16 a generation, 8 generations, 20 s
# runs, the steadiness term at 2), then once more in boxes twice as wide, checked the
# same way. A speed where neither passes is left out, with the evidence in the log.
#
#   HORSE=build/horse TABLE=DIR FAMILY=DIR bash experiments/scripts/family_chain.sh [U...]
#
# U: the speeds (default 5.0, 5.1, ..., 7.8 m/s, one decimal). FAMILY/chain.csv: one row a
# speed (how its member came: table, interpolated, refined, wide, or none; the check's
# windows). FAMILY/chain/ keeps the candidates, the searches and their checkpoints.
# Resumable: a speed with a member is not run again; an interrupted search resumes from
# its checkpoint. Sequential (each speed seeds the next); a search uses every core.
set -uo pipefail
cd "$(dirname "$0")/../.." || exit 1
HORSE=${HORSE:-build/horse}
TABLE=${TABLE:-experiments/gaits/soft-neck}
FAMILY=${FAMILY:-experiments/gaits/soft-neck-family}
die() { echo "family-chain: $*" >&2; exit 1; }
[ -x "$HORSE" ] || die "$HORSE is not an executable (make)"
[ -d "$TABLE" ] || die "no table $TABLE"
work=$FAMILY/chain
mkdir -p "$work" || die "cannot create $work"
log=$FAMILY/chain.csv
[ -f "$log" ] || echo "speed_m_per_s,member,how,mean_speed_m_per_s,clean_5s,p_5s,clean_40s,p_40s,check" >"$log" ||
    die "cannot write $log"
trap 'echo "family-chain: interrupted; the members found are kept (rerun to continue)" >&2; exit 130' INT TERM

# The table's gaits are members as they are.
for g in "$TABLE"/gallop-*.ini; do
    [ -f "$g" ] || continue
    m=$FAMILY/$(basename "$g")
    [ -e "$m" ] || ln -s "$(realpath --relative-to="$FAMILY" "$g")" "$m" || die "cannot link $m"
done

# check_row G U: horse check's two windows as CSV fields; exit 0 when G passes both with
# its mean speed within 2 % of U.
check_row() {
    local json=$work/check.json.$$ rc
    "$HORSE" check "$1" --also-transient 40 --also-cycles 45 --json >"$json" 2>/dev/null
    rc=$?
    python3 - "$json" "$2" "$rc" <<'EOF'
import json, sys
try:
    c = json.load(open(sys.argv[1]))
except ValueError:
    print("nan,0/0,nan,0/0,nan,no result (exit %s)" % sys.argv[3]); sys.exit(1)
a = c.get("also", {})
u = float(sys.argv[2])
def pmin(w):
    p = w.get("p_values") or {}
    return min(p.values()) if p else float("nan")
v = c.get("mean_speed", float("nan"))
ok = sys.argv[3] == "0" and abs(v - u) <= 0.02 * u
why = "passes" if ok else ("exit %s" % sys.argv[3] if sys.argv[3] != "0" else "speed off by more than 2 %")
print("%.4f,%d/%d,%.3g,%d/%d,%.3g,%s" % (v, c.get("clean_cycles", 0), c.get("n_cycles", 0), pmin(c),
      a.get("clean_cycles", 0), a.get("n_cycles", 0), pmin(a), why))
sys.exit(0 if ok else 1)
EOF
    rc=$?
    rm -f "$json"
    return $rc
}

# search BASE U OUT SCALE SEED: the local search around BASE's unknowns, boxes times SCALE.
search() {
    local base=$1 u=$2 out=$3 scale=$4 seed=$5 genes=() key v d resume=()
    for key in hind1_angle hind2_angle fore1_angle fore2_angle v_target_hind v_target_fore; do
        v=$(awk -v k="$key" '/^\[/ { s = ($0 ~ /^\[gait\]/) } s && $1 == k { print $3; exit }' "$base")
        [ -n "$v" ] || { echo "family-chain: $base has no gait.$key" >&2; return 1; }
        case "$key" in *angle) d=0.06 ;; *) d=0.25 ;; esac
        genes+=(--gene "gait.$key=$(awk -v v="$v" -v d="$d" -v s="$scale" 'BEGIN { printf "%.6f:%.6f", v - s * d, v + s * d }')")
    done
    [ -f "$out.ckpt" ] && resume=(--resume)
    "$HORSE" search --speed "$u" --base "$base" --out "$out" --seed "$seed" --population 16 \
        --generations 8 --eval-time 20 --steady 2 "${genes[@]}" "${resume[@]}" --quiet
}

speeds=("$@")
[ ${#speeds[@]} -gt 0 ] || speeds=($(awk 'BEGIN { for (k = 50; k <= 78; k++) printf "%.1f\n", k / 10 }'))
for u in "${speeds[@]}"; do
    [[ "$u" =~ ^[0-9]+\.[0-9]$ ]] || die "$u: a speed with one decimal, m/s"
    m=$FAMILY/gallop-$u.ini
    if [ -e "$m" ]; then
        grep -q "^$u," "$log" || { row=$(check_row "$m" "$u"); echo "$u,$(basename "$m"),table,$row" >>"$log"; }
        continue
    fi
    t0=$SECONDS
    cand=$work/gallop-$u.interpolated.ini
    "$HORSE" gait --speed "$u" --table "$FAMILY" --branch none --out "$cand" >/dev/null ||
        die "$u m/s: horse gait --branch none failed"
    how=interpolated best=$cand
    if ! row=$(check_row "$cand" "$u"); then
        echo "family-chain: $u m/s: the interpolated unknowns do not hold ($row); a local search"
        how=refined best=$work/gallop-$u.search.ini
        search "$cand" "$u" "$best" 1 1 || die "$u m/s: horse search failed"
        if ! row=$(check_row "$best" "$u"); then
            echo "family-chain: $u m/s: the search's best does not hold ($row); boxes twice as wide"
            how=wide best=$work/gallop-$u.wide.ini
            search "$cand" "$u" "$best" 2 2 || die "$u m/s: horse search failed"
            row=$(check_row "$best" "$u") || how=none
        fi
    fi
    if [ "$how" = none ]; then
        echo "$u,,none,$row" >>"$log"
        echo "family-chain: $u m/s: no member ($row), $((SECONDS - t0)) s"
        continue
    fi
    cp "$best" "$m.tmp" && mv "$m.tmp" "$m" || die "cannot write $m"
    echo "$u,$(basename "$m"),$how,$row" >>"$log"
    echo "family-chain: $u m/s: $how, $((SECONDS - t0)) s"
done
echo "family-chain: $FAMILY: $(ls "$FAMILY"/gallop-*.ini | wc -l) members; $log"
