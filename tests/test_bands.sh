#!/usr/bin/env bash
# Tolerance bands: the reproduction's results against the paper's numbers.
#
#   test_bands.sh [--known] [--check-only] [--tex FILE] HORSE GAIT_DIR OUT SPEED...
#
# First runs experiments/scripts/figures.sh --data-only (horse cut, phases and sweep of every
# gait, horse disturb of the Fig. 7 gait) with GAIT_DIR and OUT. figures.sh skips every job
# whose output in OUT/data is fresh, so after `make figures` (OUT = figures/out) this
# costs nothing; from a clean clone it runs the experiments (JOBS at a time, default
# nproc). --check-only skips that step and reads OUT/data as it is.
#
# Then checks every band below on OUT/data and prints one line per check:
#   PASS / FAIL / KNOWN (a failing check of a band listed in KNOWN below).
# Exit status (default mode): 0 when no check fails outside KNOWN, 1 otherwise.
# With --known: 0 when every band in KNOWN still fails somewhere (the difference is
# still there), 1 when one no longer fails, so that a difference that disappears is
# noticed and taken off the list (here and in paper/reproduction.tex).
# --tex FILE also writes the results as a LaTeX table (booktabs) for the report.
#
# The speeds are those of the gait table (CMakeLists.txt, HORSE_TABLE_SPEEDS), and 5.2,
# 6.8 and 7.4 m/s (the paper's disturbance experiments) when their gaits exist. The
# band gait_table fails, naming them, while any of the paper's nine speeds has no gait.
#
# The bands. Sources: the paper (Herr & McMahon 2001) and the other references of
# paper/sources.md, which lists every number below with its full citation. Band
# widths that the paper does not give ("width: ours") were fixed before the final
# gait table was run; a band is never widened to make a result pass.
#   freq        stride frequency within +-5 % of 1 / 0.447 s = 2.237 Hz: the model's
#               total cycle time "approximately" the sum of its two retraction delays,
#               37 ms + 0.41 s (paper sec. 3.1). Width: ours.
#   freq_range  stride frequency varies by less than 10 % over the speeds,
#               (max - min) / min < 0.10: galloping animals change it by less than 10 %
#               while speed doubles (Heglund & Taylor 1988, paper sec. 3.1).
#   stride      relative stride length s/l0 within 20 % of Alexander's 2.3 U^0.6 at the
#               gait's Froude number (Alexander 1976 [lit], the paper's Fig. 8b).
#               Width: ours.
#   onset_L     kinematic retraction onset of each limb L within 15 percentage points
#               of the horse's 80, 60, 70, 70 % (hind1 of aerial time, hind2, fore1,
#               fore2 of their intervals; paper Figs. 2-5). The
#               kinematic onset is compared, because the horse's onsets were read from
#               film (docs/figures.md). Width: ours.
#   penetration foot penetration 0.1-0.6 cm: the cycle-mean deepest penetration at least
#               0.1 cm and the deepest of all at most 0.6 cm, around the paper's
#               "~0.3 cm" (paper Fig. 1 caption). Width: ours.
#   k_leg       k_leg = F_max / delta_l (eq. 3) within 22-40 kN/m, trotting horses of
#               this size (Farley, Glasheen & McMahon 1993, paper sec. 2.4.3).
#   gait_table  a committed gait at each of the paper's nine speeds, 5.0-7.8 m/s (paper
#               Table 1).
#   disturb     at 6.8 m/s (or, while 6.8 m/s has no gait, at the gait make figures
#               draws Fig. 7 with, named in the result), after the Fig. 7 cut (964 -> 698 kN/m at 3 s), a new stable
#               limit cycle starts within 10 cycles (paper Fig. 7: "at 8 seconds, or 10
#               galloping cycles after"). Stable: the strict criterion of
#               horse check (no trend, p < .05, and every cycle clean); the trend test
#               alone is printed for information.
#   cut20       at 5.2, 6.8 and 7.4 m/s a 20 % cut of the ground stiffness is survived
#               (a stable 20-cycle window within 20 cycles; paper sec. 2.4.4).
#               Strict criterion, as for disturb.
#   co_fit      the C_o that makes our cost of transport C_o / (t_c u) (eq. A2) equal the
#               horse reference (docs/figures.md) lies within Table 2's measured
#               C_o +- s.e.m. at the measured speeds around u (Kram & Taylor 1990, the
#               paper's Table 2: 5.0 0.174+-0.015, 6.0 0.179+-0.007, 7.0 0.184+-0.008
#               J/N). The same band as horse table's fit_in_band.
# How the feet meet the ground (horse touchdown, 25 s runs, the stances after 5 s):
#   touchdown   each limb's mean foot speed along the ground at touchdown at most
#               1.0 m/s, on the gait table: the paper's feet meet the ground at "zero
#               relative velocity" (sections 2.2.2 and 4.4). Width: ours.
#   friction    the largest |Fx| / Fz of a stance (while Fz > 10 % of body weight) at
#               most 1.0 on the gait table's no-slip ground: a hoof gets about 1 or
#               less (paper/sources.md; no measured hoof-on-turf value was found).
# The friction table (FRICTION_DIR, default experiments/gaits/friction: ground.mu 0.8,
# searched for slow feet; experiments/scripts/gaits_friction.sh), when it holds gaits.
# Its gaits depart from the paper, each file's header naming how (docs/parameters.md):
# an earlier fore1 -> hind1 clock (0.360-0.409 s, the paper's 0.41), a stiffer hind
# eq. 2 gain (337-1500 N s, the paper's 79.4), a retraction target above V_target per
# limb (0 in the paper), and from 7.2 m/s a landing length short of full extension
# (at 7.4 m/s hind1's shorter still, at 7.8 m/s hind1's alone). Its bands:
#   friction_table  a gait at each of the paper's nine speeds.
#   f_touchdown the touchdown band on the friction table, and no stance slides 1 cm or
#               more (each stance's distance slid: the path of the foot's anchor, both
#               ways, not its net displacement).
#   f_friction  its largest |Fx| / Fz at most ground.mu + 0.01 (the Coulomb limit
#               holds through the gallop; 0.01 for the 10 % threshold's sampling).
#   f_onset_L   its kinematic retraction onsets, as onset_L.
set -u

# Bands whose failure is a known difference of this reproduction, with its likely
# cause. Keep in step with the list of differences in paper/reproduction.tex.
declare -A KNOWN=(
    [onset_hind1]="hind1 starts retracting at 89-94 % of the aerial time at 5.0-5.6 and 7.2-7.6 m/s, later than the horse's 80 %, and at 96-99 % at 6.0, 6.4 and 6.8 m/s and 95.0 % at 7.8 m/s, just outside the band: the search rewards a margin between retraction and touchdown only up to 20 ms, and the gaits of the soft-neck table came out with 0-17 ms (the least over a 30 s search run), 0 and 2.5 ms at 6.4 and 6.0 m/s"
    [onset_hind2]="hind2 starts retracting when hind1 passes the perpendicular to the rump (the paper's trigger), which comes at 37-50 % of the time between the hind footfalls, not the horse's 60 %: our hind1 reaches the perpendicular early in its stance"
    [onset_fore1]="fore1 starts 37 ms after hind1 (the paper's delay) and hind1 starts only a few ms before it lands, so fore1 starts soon after hind1's footfall, 24-43 % into the hind1-fore1 interval; the paper's own delays give the same unless hind1 retracts more than 60 ms before it lands"
    [onset_fore2]="fore2 starts retracting when fore1 passes the perpendicular to the body (the paper's trigger); as a fraction of the time between the fore footfalls that is 67-71 % up to 6.4 m/s, inside the band, and 45-46 % at 6.8-7.8 m/s, below it, where the fore2 aerial targets of the widened range (1.04-1.10 rad) put the fore2 foot further forward so that it lands later"
    [touchdown]="on the no-slip ground of the gait table the feet do not meet it at its speed: from 6.0 m/s hind1 lands moving forward at 3-5 m/s, and fore1 at 1.6-2.8 m/s at every speed (table_touchdown): hind1 starts retracting a few ms before it lands, and eq. 2 holds a fore foot at V_target_fore < U, so that it lands moving forward at about U - V_target_fore cos(angle)"
    [friction]="the no-slip ground supplies whatever horizontal force the legs ask for, up to 2-6 times the vertical force, at the impact of touchdown and at lift-off"
    [f_onset_hind2]="on the friction table hind2 starts retracting at the paper's trigger too (hind1 perpendicular to the rump), 35-44 % of the time between the hind footfalls at 5.0-7.8 m/s against the horse's 60 %, as on the gait table (onset_hind2)"
    [f_onset_fore1]="the friction table's fore1 starts 33-41 ms after hind1 (21-25 ms at 5.0-5.6 m/s), and hind1 now starts 16-24 ms before it lands, so fore1 starts 5-21 ms after hind1's footfall: 17-29 % of the hind1-fore1 interval at 6.0-7.8 m/s and 6-10 % at 5.0-5.6 m/s against the horse's 70 %; it needs that long a lead to land slowly (docs/search.md)"
    [f_onset_fore2]="on the friction table fore2 starts at the paper's trigger (fore1 perpendicular to the body), 46-55 % of the time between the fore footfalls at 5.0-7.8 m/s against the horse's 70 %, as on the gait table at 6.8-7.8 m/s (45-46 %, onset_fore2)"
    [f_touchdown]="measured as the distance slid (the path of the foot's anchor, both ways), fore1 slides 10.8-14.9 mm in its largest stance at 5.2-6.8 m/s, hind1 10.1 mm at 7.2 and hind2 10.2 mm at 7.8 m/s, against a band of 10 mm: the table was searched against the net displacement (4.8-8.9 mm for fore1, 9.1 mm for hind2 at 7.8 m/s), and at 7.2 m/s against its value at the last 1 kHz sample in contact (9.7 mm), where at the lift-off event hind1's net is 10.1 mm; it is to be searched again with the path in its criterion (experiments/scripts/gaits_friction.sh)"
    [co_fit]="the C_o that brings our cost of transport onto the horse reference lies below Table 2's error bars at every speed but 7.8 m/s: the reference is Taylor et al.'s incremental cost, quoted from memory, which is below a horse's gross cost (docs/figures.md), and our contact times are short"
)

known_mode=0
check_only=0
tex=""
while [ $# -gt 0 ]; do
    case "$1" in
    --known) known_mode=1; shift ;;
    --check-only) check_only=1; shift ;;
    --tex) tex=$2; shift 2 ;;
    --) shift; break ;;
    -*) echo "test_bands.sh: unknown option '$1'" >&2; exit 2 ;;
    *) break ;;
    esac
done
if [ $# -lt 4 ]; then
    echo "usage: test_bands.sh [--known] [--check-only] [--tex FILE] HORSE GAIT_DIR OUT SPEED..." >&2
    exit 2
fi
root=$(cd "$(dirname "$0")/.." && pwd)
# Paths relative to the repository when inside it, as make figures names them: the
# commands figures.sh records for its freshness check must be the same from ctest.
relroot() {
    local p=$1
    case $p in /*) ;; *) p=$PWD/$p ;; esac
    case $p in "$root"/*) echo "${p#"$root"/}" ;; *) echo "$p" ;; esac
}
horse=$(relroot "$1")
gait_dir=$(relroot "$2")
out=$(relroot "$3")
[ -z "$tex" ] || tex=$(relroot "$tex")
shift 3
cd "$root" || exit 1
data=$out/data

# The speeds: the table's, and those the disturbance bands need.
speeds=()
for u in "$@" 5.2 6.8 7.4; do
    case " ${speeds[*]} " in *" $u "*) ;; *) speeds+=("$u") ;; esac
done
# In numeric order.
mapfile -t speeds < <(printf '%s\n' "${speeds[@]}" | sort -g)

# ------------------------------------------------------------ results
R_BAND=()
R_STATUS=()
R_TEXT=()
R_EVAL=()
record() {   # band status text [evaluated: 1, or 0 when its data is missing]
    R_BAND+=("$1")
    R_STATUS+=("$2")
    R_TEXT+=("$3")
    R_EVAL+=("${4:-1}")
}
# is EXPR: awk's truth of a numeric expression (false for nan or an empty value).
is() {
    awk "BEGIN { exit !($1) }" 2>/dev/null
}
# csv FILE COLUMN [KEYCOL KEYVAL]: the value in COLUMN of the first data row (or of the
# first row whose KEYCOL is KEYVAL); empty when the file or the column is missing.
csv() {
    [ -f "$1" ] || return 0
    awk -F, -v col="$2" -v kc="${3:-}" -v kv="${4:-}" '
        /^#/ { next }
        !head { for (i = 1; i <= NF; i++) { idx[$i] = i } head = 1; next }
        { if (kc == "" || $(idx[kc]) == kv) { if (col in idx) print $(idx[col]); exit } }' "$1"
}
num() {   # a value fit for awk: a number, or "nan"
    case "$1" in
    ''|nan|-nan|inf|-inf) echo nan ;;
    *) echo "$1" ;;
    esac
}
fmt() {   # fmt FORMAT VALUE
    awk -v v="$2" "BEGIN { if (v == \"nan\" || v == \"\") print \"nan\"; else printf \"$1\", v }"
}

# ------------------------------------------------------------ the gaits
present=()
for u in "${speeds[@]}"; do
    [ -f "$gait_dir/gallop-$u.ini" ] && present+=("$u")
done
# The table's goal is the paper's nine speeds; the disturbance gait is chosen as make
# figures chooses it (the paper's 6.8 m/s, or the fastest gait below it).
GAIT_DIR=$gait_dir
SPEEDS="${present[*]}"
unset FIG_GAIT DISTURB_GAIT
. "$root/experiments/scripts/figure_gaits.sh"
table_missing=()
for u in $PAPER_SPEEDS; do
    [ -f "$gait_dir/gallop-$u.ini" ] || table_missing+=("$u")
done
if [ ${#table_missing[@]} -eq 0 ]; then
    record gait_table PASS "a gait at each of the paper's nine speeds ($PAPER_SPEEDS m/s)"
else
    record gait_table FAIL "no gait in $gait_dir at ${table_missing[*]} m/s of the paper's nine speeds: the bands at those speeds (and the cut20 checks at 6.8 and 7.4 m/s) are not checked"
fi

if [ $check_only = 0 ] && [ ${#present[@]} -gt 0 ]; then
    echo "test_bands: experiments/scripts/figures.sh --data-only on ${present[*]} m/s into $out (fresh jobs are skipped)"
    HORSE=$horse GAIT_DIR=$gait_dir OUT=$out SPEEDS="${present[*]}" DISTURB_GAIT=$DISTURB_GAIT \
        bash "$root/experiments/scripts/figures.sh" --data-only
    rc=$?
    [ $rc -eq 0 ] || record experiments FAIL "experiments/scripts/figures.sh --data-only exit $rc (see its output above and $out/logs/); the bands check the data that exists" 0
fi

# ------------------------------------------------------------ per-speed bands
f_lo=$(awk 'BEGIN { printf "%.4f", 0.95 / 0.447 }')
f_hi=$(awk 'BEGIN { printf "%.4f", 1.05 / 0.447 }')
freqs=()
limbs=(hind1 hind2 fore1 fore2)
horse_onset=(80 60 70 70)
# onset_bands ONSETS.csv PREFIX WHO: the onset_L checks of one horse phases run.
onset_bands() {
    local onsets=$1 prefix=$2 who=$3 i L kin ctl h st
    for i in 0 1 2 3; do
        L=${limbs[i]}
        if [ ! -f "$onsets" ]; then
            record "${prefix}onset_$L" FAIL "$who: $onsets is missing (horse phases did not finish)" 0
            continue
        fi
        kin=$(num "$(csv "$onsets" kinematic_onset_mean_pct limb "$L")")
        ctl=$(num "$(csv "$onsets" onset_mean_pct limb "$L")")
        h=${horse_onset[i]}
        if is "$kin >= $h - 15 && $kin <= $h + 15"; then st=PASS; else st=FAIL; fi
        record "${prefix}onset_$L" $st "$who: $L kinematic onset $(fmt %.0f "$kin") % (controller $(fmt %.0f "$ctl") %), horse $h %, band +-15 points"
    done
}
for u in "${present[@]}"; do
    s=gallop-$u
    sweep=$data/sweep/$s.csv
    if [ ! -f "$sweep" ]; then
        for b in freq stride penetration k_leg co_fit; do
            record "$b" FAIL "$u m/s: $sweep is missing (horse sweep did not finish)" 0
        done
    else
        f=$(num "$(csv "$sweep" stride_frequency_hz)")
        freqs+=("$f")
        if is "$f >= $f_lo && $f <= $f_hi"; then st=PASS; else st=FAIL; fi
        record freq $st "$u m/s: stride frequency $(fmt %.3f "$f") Hz, band [$f_lo, $f_hi] Hz"

        r=$(num "$(csv "$sweep" relative_stride_length)")
        a=$(num "$(csv "$sweep" alexander_relative_stride_length)")
        d=$(awk -v r="$r" -v a="$a" 'BEGIN { if (r == "nan" || a == "nan") print "nan"; else printf "%.1f", 100 * (r / a - 1) }')
        if is "$d >= -20 && $d <= 20"; then st=PASS; else st=FAIL; fi
        record stride $st "$u m/s: s/l0 $(fmt %.2f "$r") against Alexander's $(fmt %.2f "$a"): $d %, band +-20 %"

        pm=$(num "$(csv "$sweep" penetration_cm)")
        px=$(num "$(csv "$sweep" max_penetration_cm)")
        if is "$pm >= 0.1 && $px <= 0.6"; then st=PASS; else st=FAIL; fi
        record penetration $st "$u m/s: penetration $(fmt %.2f "$pm") cm (cycle mean), $(fmt %.2f "$px") cm (deepest), band 0.1-0.6 cm"

        k=$(num "$(csv "$sweep" k_leg_n_per_m)")
        if is "$k >= 22000 && $k <= 40000"; then st=PASS; else st=FAIL; fi
        record k_leg $st "$u m/s: k_leg $(fmt %.1f "$(awk -v k="$k" 'BEGIN { print (k == "nan") ? "nan" : k / 1000 }')") kN/m, band 22-40 kN/m"

        # Table 2's band at the mean speed: the two measured speeds around it (the end
        # one beyond them), min(mean - sem) to max(mean + sem); as experiments/cli/table.c.
        um=$(num "$(csv "$sweep" mean_speed_m_s)")
        co=$(num "$(csv "$sweep" co_match_horse_j_per_n)")
        band=$(awk -v u="$um" 'BEGIN {
            s[0] = 5.0; c[0] = 0.174; e[0] = 0.015
            s[1] = 6.0; c[1] = 0.179; e[1] = 0.007
            s[2] = 7.0; c[2] = 0.184; e[2] = 0.008
            if (u == "nan") { print "nan nan"; exit }
            k = 0; while (k < 1 && u > s[k + 1]) k++
            a = k; b = k + 1
            if (u <= s[0]) a = b = 0
            if (u >= s[2]) a = b = 2
            lo = c[a] - e[a]; if (c[b] - e[b] < lo) lo = c[b] - e[b]
            hi = c[a] + e[a]; if (c[b] + e[b] > hi) hi = c[b] + e[b]
            printf "%.3f %.3f", lo, hi }')
        lo=${band% *}
        hi=${band#* }
        if is "$co >= $lo && $co <= $hi"; then st=PASS; else st=FAIL; fi
        record co_fit $st "$u m/s: C_o fit $(fmt %.3f "$co") J/N at u = $(fmt %.2f "$um") m/s, Table 2 band [$lo, $hi] J/N"
    fi

    onset_bands "$data/phases/$s/onsets.csv" "" "$u m/s"

    case "$u" in
    5.2|6.8|7.4)
        cut=$data/cut/$s.csv
        if [ ! -f "$cut" ]; then
            record cut20 FAIL "$u m/s: $cut is missing (horse cut did not finish)" 0
        else
            sv=$(num "$(csv "$cut" survived_20pct)")
            rc20=$(csv "$cut" recovery_cycles_20pct)
            base=$(csv "$cut" baseline_stable)
            lc=$(num "$(csv "$cut" largest_cut)")
            svp=$(csv "$cut" survived_20pct_paper)
            if is "$sv == 1"; then st=PASS; else st=FAIL; fi
            record cut20 $st "$u m/s: 20 % cut survived $sv (recovery cycle $rc20; baseline stable $base; largest cut $(fmt %.0f "$(awk -v c="$lc" 'BEGIN { print (c == "nan") ? "nan" : 100 * c }')") %; by the trend test alone: $svp)"
        fi
        ;;
    esac
done

# Stride frequency over the speeds.
if [ ${#freqs[@]} -ge 2 ]; then
    spread=$(printf '%s\n' "${freqs[@]}" | awk '
        $1 == "nan" { bad = 1 } $1 != "nan" { if (n == 0 || $1 < lo) lo = $1; if (n == 0 || $1 > hi) hi = $1; n++ }
        END { if (bad || n < 2) print "nan"; else printf "%.1f %.3f %.3f", 100 * (hi - lo) / lo, lo, hi }')
    p=${spread%% *}
    if is "$p < 10"; then st=PASS; else st=FAIL; fi
    record freq_range $st "${#freqs[@]} speeds: stride frequency from $(echo "$spread" | awk '{ print $2 " to " $3 }') Hz, a change of $p %, band < 10 %"
else
    record freq_range FAIL "fewer than two gaits with a horse sweep row: the change over speed cannot be checked" 0
fi

# The Fig. 7 disturbance: at 6.8 m/s, or at the gait make figures uses in its place.
sum=$data/disturb/$DISTURB_GAIT/disturb_summary.csv
du=${DISTURB_GAIT#gallop-}
if [ "$du" = 6.8 ]; then dnote=""; else dnote=" (in place of the paper's 6.8 m/s, which has no gait)"; fi
if [ -f "$gait_dir/$DISTURB_GAIT.ini" ]; then
    if [ ! -f "$sum" ]; then
        record disturb FAIL "$sum is missing (horse disturb did not finish)" 0
    else
        fell=$(csv "$sum" fell)
        rec=$(csv "$sum" recovered)
        cyc=$(num "$(csv "$sum" recovery_cycle)")
        cycp=$(csv "$sum" recovery_cycle_paper)
        if is "$fell == 0 && $rec == 1 && $cyc >= 0 && $cyc <= 10"; then st=PASS; else st=FAIL; fi
        record disturb $st "$du m/s$dnote: fell $fell, new stable limit cycle from cycle $cyc after the cut (-1: none within 30), band <= 10 cycles; by the trend test alone: cycle $cycp"
    fi
fi

# ------------------------------------------------------------ the feet and the ground
# touchdown_bands TABLE.csv PREFIX WHO MU: the touchdown (and, with MU, slip) and
# friction checks of one horse touchdown table; MU empty for the no-slip ground.
touchdown_bands() {
    local file=$1 prefix=$2 who=$3 mu=$4 u L v sl fr st bad
    if [ ! -f "$file" ]; then
        record "${prefix}touchdown" FAIL "$who: $file is missing (horse touchdown did not finish)" 0
        record "${prefix}friction" FAIL "$who: $file is missing (horse touchdown did not finish)" 0
        return
    fi
    while IFS=, read -r u L v sl fr; do
        v=$(num "$v"); sl=$(num "$sl"); fr=$(num "$fr")
        bad=$(awk -v v="$v" -v s="$sl" -v m="$mu" 'BEGIN { if (v == "nan") { print 1; exit }
            if (v < 0) v = -v; print (v > 1.0 || (m != "" && (s == "nan" || s >= 0.01))) ? 1 : 0 }')
        if [ "$bad" = 0 ]; then st=PASS; else st=FAIL; fi
        if [ -n "$mu" ]; then
            record "${prefix}touchdown" $st "$who $u m/s: $L lands at $(fmt %.2f "$v") m/s along the ground (mean), slides at most $(fmt %.1f "$(awk -v s="$sl" 'BEGIN { print (s == "nan") ? "nan" : 1000 * s }')") mm a stance (the path); band |v| <= 1.0 m/s, slid < 10 mm"
            if is "$fr <= $mu + 0.01"; then st=PASS; else st=FAIL; fi
            record "${prefix}friction" $st "$who $u m/s: $L friction demand $(fmt %.2f "$fr") (largest |Fx|/Fz), band <= mu + 0.01 = $(awk -v m="$mu" 'BEGIN { print m + 0.01 }')"
        else
            record "${prefix}touchdown" $st "$who $u m/s: $L lands at $(fmt %.2f "$v") m/s along the ground (mean); band |v| <= 1.0 m/s"
            if is "$fr <= 1.0"; then st=PASS; else st=FAIL; fi
            record "${prefix}friction" $st "$who $u m/s: $L friction demand $(fmt %.2f "$fr") (largest |Fx|/Fz), band <= 1.0"
        fi
    done < <(awk -F, '/^#/ { next } !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
        { print $c["speed_m_s"] "," $c["limb"] "," $c["td_vx_m_s_mean"] "," $c["slid_m_max"] "," $c["friction_max"] }' "$file")
}
touchdown_bands "$out/tables/table_touchdown.csv" "" "gait table" ""

friction_dir=${FRICTION_DIR:-experiments/gaits/friction}
f_present=()
f_missing=()
for u in $PAPER_SPEEDS; do
    if [ -f "$friction_dir/gallop-$u.ini" ]; then f_present+=("$u"); else f_missing+=("$u"); fi
done
if [ ${#f_present[@]} -eq 0 ]; then
    record friction_table FAIL "no friction gait yet in $friction_dir at any of the paper's nine speeds"
else
    if [ ${#f_missing[@]} -eq 0 ]; then
        record friction_table PASS "a friction gait at each of the paper's nine speeds"
    else
        record friction_table FAIL "friction gaits at ${f_present[*]} m/s; none yet at ${f_missing[*]} m/s"
    fi
    f_mu=$(awk '$1 == "mu" && $2 == "=" { print $3; exit }' "$friction_dir/gallop-${f_present[0]}.ini")
    touchdown_bands "$out/tables/table_touchdown_friction.csv" f_ "friction table" "${f_mu:-0}"
    for u in "${f_present[@]}"; do
        onset_bands "$data/friction/phases/gallop-$u/onsets.csv" f_ "friction table $u m/s"
    done
fi

# ------------------------------------------------------------ report
n_fail=0
n_known=0
n_pass=0
declare -A band_failed=() band_checked=()
for k in "${!R_BAND[@]}"; do
    b=${R_BAND[k]}
    st=${R_STATUS[k]}
    [ "${R_EVAL[k]}" = 1 ] && band_checked[$b]=1
    if [ "$st" = FAIL ] && [ "${R_EVAL[k]}" = 1 ]; then
        band_failed[$b]=1
        if [ -n "${KNOWN[$b]+x}" ]; then
            st=KNOWN
            R_STATUS[k]=KNOWN
        fi
    fi
    case $st in
    PASS) n_pass=$((n_pass + 1)) ;;
    FAIL) n_fail=$((n_fail + 1)) ;;
    KNOWN) n_known=$((n_known + 1)) ;;
    esac
    printf '%-5s %-12s %s\n' "$st" "$b" "${R_TEXT[k]}"
done
for b in "${!KNOWN[@]}"; do
    echo "known difference $b: ${KNOWN[$b]}"
done
echo "test_bands: $n_pass passed, $n_fail failed, $n_known known differences"

if [ -n "$tex" ]; then
    # One row a check; % and _ escaped for LaTeX.
    {
        echo "% written by tests/test_bands.sh from $data; do not edit"
        echo "\\begin{longtable}{@{}llp{0.68\\textwidth}@{}}"
        echo "\\toprule band & result & check \\\\ \\midrule \\endhead"
        for k in "${!R_BAND[@]}"; do
            printf '%s & %s & %s \\\\\n' "${R_BAND[k]}" "${R_STATUS[k]}" "${R_TEXT[k]}"
        done
        echo "\\bottomrule"
        echo "\\end{longtable}"
    } | sed -e 's/_/\\_/g' -e 's/%/\\%/g' -e 's/^\\% written/% written/' -e 's/+-/$\\pm$/g' \
            -e 's/->/$\\to$/g' -e 's/<=/$\\le$/g' -e 's/ < / $<$ /g' >"$tex.tmp" && mv "$tex.tmp" "$tex"
fi

if [ $known_mode = 1 ]; then
    gone=0
    for b in "${!KNOWN[@]}"; do
        if [ -z "${band_checked[$b]+x}" ]; then
            echo "FAILED: the known difference '$b' could not be checked: its data is missing (see above)"
            gone=1
        elif [ -z "${band_failed[$b]+x}" ]; then
            echo "FAILED: the known difference '$b' has disappeared (every check of it passes):"
            echo "        take it off KNOWN in tests/test_bands.sh and off the list in paper/reproduction.tex"
            gone=1
        else
            echo "still there: known difference $b"
        fi
    done
    exit $gone
fi
[ $n_fail -eq 0 ]
