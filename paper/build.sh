#!/usr/bin/env bash
# make paper: paper/reproduction.pdf from paper/reproduction.tex and what make figures
# wrote. Runs no simulation.
#
#   bash paper/build.sh        (make paper runs make figures first)
#
# Environment: FIGURES_OUT (the figures directory, default figures/out), HORSE (default
# build/horse), GAIT_DIR (default experiments/gaits/soft-neck), SPEEDS, DISTURB_GAIT, FIG_GAIT:
# as experiments/scripts/figures.sh, with the same defaults (experiments/scripts/figure_gaits.sh).
#
# Generated into paper/build/ (with LaTeX's own files):
#   numbers.tex  the numbers the text quotes (figures/numbers.sh)
#   gaits.tex    the gaits of the figures, the speeds the gait table lacks, the
#                continuation branch's numbers (BRANCH, as experiments/scripts/figures.sh)
#   bands.tex    the tolerance bands and their results (tests/test_bands.sh --check-only)
#   jobs.txt     the command of every figure job (experiments/scripts/figures.sh --list)
set -euo pipefail

# verdict_note FILE: one sentence from make gait-verdicts' FILE: how many cycles are
# stable by their simulated multipliers, the moduli's range, and the borderline trend tests.
verdict_note() {
    [ -f "$1" ] || { echo "not computed (make gait-verdicts)"; return; }
    awk -F, '/^#/ { next } !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
        { n++; a = $(c["max_modulus_a"]); b = $(c["max_modulus_b"]); m = a > b ? a : b
          if (n == 1 || m < lo) lo = m; if (n == 1 || m > hi) hi = m
          if ($(c["scan_verdict"]) == "stable") s++
          if ($(c["borderline"]) == "yes") { p = $(c["p_5s"]) < $(c["p_40s"]) ? $(c["p_5s"]) " after 5\\,s" : $(c["p_40s"]) " after 40\\,s"
                                          bl = bl (bl ? ", " : "") $(c["speed_m_per_s"]) "\\,m/s (p = " p ")" } }
        END { printf "%d of %d cycles stable by their multipliers from simulation (largest moduli %.2f--%.2f); the trend test is borderline (0.025 $\\le$ p $<$ 0.1) at %s", s, n, lo, hi, bl ? bl : "none" }' "$1"
}
cd "$(dirname "$0")/.."

OUT=${FIGURES_OUT:-figures/out}
HORSE=${HORSE:-build/horse}
. experiments/scripts/figure_gaits.sh
B=paper/build
T0=$SECONDS

command -v pdflatex >/dev/null || { echo "paper: pdflatex is missing (make paper-deps installs it)" >&2; exit 1; }
missing=()
for f in tables/table_params.tex tables/table_gaits.tex tables/table_mechanics.tex \
    tables/table_cost.tex tables/table_ground.tex tables/table_onsets.tex tables/gaits.csv \
    tables/table_robustness.tex tables/table_touchdown.tex \
    fig2_hind1_aerial.pdf fig3_hind.pdf fig4_hind_fore.pdf fig5_fore.pdf fig6_sequence.pdf \
    fig7_disturbance.pdf fig8_stride.pdf fig9_cost.pdf fig_robustness.pdf fig_continuation.pdf fig_aerial.pdf fig_touchdown.pdf \
    fig_stability_map.pdf; do
    [ -f "$OUT/$f" ] || missing+=("$OUT/$f")
done
if [ ${#missing[@]} -gt 0 ]; then
    echo "paper: missing (make figures writes them):" >&2
    printf '  %s\n' "${missing[@]}" >&2
    exit 1
fi

mkdir -p "$B"
# Which gaits the figures use, and what the gait table lacks (experiments/scripts/figure_gaits.sh).
{
    echo "% written by paper/build.sh; do not edit"
    echo "\\newcommand{\\FigGait}{$FIG_GAIT}"
    echo "\\newcommand{\\DisturbGaitName}{$DISTURB_GAIT}"
    ms=${MISSING_SPEEDS:-none}
    echo "\\newcommand{\\MissingSpeeds}{${ms// /, }}"
    echo "\\newcommand{\\GaitNote}{${GAIT_NOTE:-}}"
    # The friction table (experiments/gaits/friction, make gaits-friction): which speeds
    # it holds and how its feet land (horse touchdown --csv, written by make figures);
    # while it holds none, the best candidate of its searches (search/gallop-U.ini).
    fdir=${FRICTION_DIR:-experiments/gaits/friction}
    ftab=$OUT/tables/table_touchdown_friction.csv
    fnote=""
    [ -f "$ftab" ] && fnote=$(awk -F, '/^#/ { next } !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
        { u = $(c["speed_m_s"]); if (!(u in seen)) { seen[u] = 1; us = us (us ? ", " : "") u }
          v = $(c["td_vx_m_s_mean"]); if (v < 0) v = -v; if (n == 0 || v > vmax) vmax = v
          sl = $(c["slip_m_max"]); if (n == 0 || sl > smax) smax = sl; n++ }
        END { if (n) printf "The friction table holds gaits at %s\\,m/s (Table~\\ref{tab:touchdown-friction}): their feet land at most %.2f\\,m/s along the ground (the largest mean over a limb'"'"'s stances) and slide at most %.1f\\,mm in a stance.", us, vmax, 1000 * smax }' "$ftab")
    if [ -z "$fnote" ]; then
        fnote=$(for f in "$fdir"/search/gallop-*.ini; do [ -f "$f" ] && awk -v f="${f##*/}" '
            /worst limb.s mean foot/ { getline l; if (match(l, /[0-9.]+ m\/s/)) v = substr(l, RSTART, RLENGTH - 4)
                                       getline l2; if (match(l "" l2, /stance [0-9.]+ mm/)) s = substr(l "" l2, RSTART + 7, RLENGTH - 10) }
            /^speed = / { u = $3 }
            END { if (v != "") printf "%s m/s: %s m/s, %s mm; ", u, v, s }' "$f" || true; done)
        if [ -n "$fnote" ]; then
            fnote="No gait has passed these criteria yet. The best candidates of the searches so far (worst limb's mean foot speed along the ground at touchdown, largest slip of a stance, as each search scored them): ${fnote%; }."
        else
            fnote="No gait has passed these criteria yet."
        fi
    fi
    echo "\\newcommand{\\FrictionTableNote}{$fnote}"
    # The friction table's stride frequency at each speed (the 20 cycles after 5 s that
    # horse phases averaged, make figures), beside the paper's 1/0.447 s: its clocks are
    # searched per speed, so claim (ii) does not hold for it.
    ff=""
    for f in "$OUT"/data/friction/phases/gallop-*/phases_cycles.csv; do
        [ -f "$f" ] || continue
        u=${f%/phases_cycles.csv}; u=${u##*/gallop-}
        ff+=$(awk -F, -v u="$u" '/^#/ { next } !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
            { t += $(c["duration_s"]); n++ } END { if (n) printf "%s: %.2f; ", u, n / t }' "$f")
    done
    # Its verdicts both ways (make gait-verdicts): the trend test's p, borderline within a
    # factor 2 of 0.05, and the cycle's multiplier from simulation.
    fv=$(verdict_note experiments/continuation/verdicts-friction.csv)
    echo "\\newcommand{\\FrictionVerdicts}{$fv}"
    echo "\\newcommand{\\SoftFamilyVerdicts}{$(verdict_note experiments/continuation/verdicts-soft-neck-family.csv)}"
    if [ -n "$ff" ]; then ff="${ff%; }\\,Hz"; else ff="not measured (make figures)"; fi
    echo "\\newcommand{\\FrictionFreqs}{$ff}"
    # The soft-neck family's branch (make continuation-soft-neck): its points, how far it
    # got, and its points settled and fitted from simulation: the verified stable ranges
    # of U (between neighbouring stable points, as horse gait --family soft-neck reads them).
    sb=${SOFT_BRANCH:-experiments/continuation/soft-neck-branch.csv}
    ss=${SOFT_SETTLED:-experiments/continuation/soft-neck-branch-settled.csv}
    sn="not computed (make continuation-soft-neck)"
    [ -f "$sb" ] && [ -f "$ss" ] && sn=$(awk -F, '
        FNR == 1 { f++ } /^# the branch ended/ && f == 1 { sub(/^# the branch ended /, ""); why = $0; next }
        /^#/ { next }
        f == 1 && !h1 { for (i = 1; i <= NF; i++) b[$i] = i; h1 = 1; next }
        f == 1 { n++; u[n - 1] = $(b["u_m_per_s"]); v[n - 1] = $(b["mean_speed_m_per_s"]); next }
        f == 2 && !h2 { for (i = 1; i <= NF; i++) c[$i] = i; h2 = 1; next }
        f == 2 && $(c["item"]) ~ /^point-/ { k = substr($(c["item"]), 7) + 0; seen[k] = 1; m++
            d = $(c["verdict"]); if (d == "stable") { st[k] = 1; ns++ } else if (d == "unstable") nu++; else nv++
            a = $(c["max_modulus_a"]); if (d == "stable" || d == "unstable") { if (!lo || a < lo) lo = a; if (a > hi) hi = a } }
        END { for (k = 0; k + 1 < n; k++) if (st[k] && st[k + 1]) { j = k + 1; while (j + 1 < n && st[j + 1]) j++
                  r = r (r ? ", " : "") sprintf("%.2f--%.2f", u[k], u[j]); k = j - 1 }
              if (why == "") why = sprintf("its computation stopped at U = %.2f\\,m/s", u[n - 1])
              gsub(/[_%&#$]/, "\\\\&", why)
              printf "%d points from $U$ = %.2f to %.2f\\,m/s (mean speeds %.2f--%.2f\\,m/s; %s); of %d settled and fitted, %d stable, %d unstable and %d unverified (the two estimates part), largest moduli %.2f--%.2f; verified stable for $U$ in %s\\,m/s",
                     n, u[0], u[n - 1], v[0], v[n - 1], why, m, ns, nu, nv, lo, hi, r ? r : "no range" }' "$sb" "$ss")
    echo "\\newcommand{\\SoftBranchNote}{$sn}"
    # The largest Floquet multiplier modulus of each gait (tests/reference/results.csv,
    # make reference; horse orbit), "--" where no period-1 orbit was found.
    ref=tests/reference/results.csv
    fl="--"
    [ -f "$ref" ] && fl=$(awk -F, '/^#/ { next } !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
        { v = ("floquet_max_abs" in c) ? $(c["floquet_max_abs"]) : ""
          s = s (s ? ", " : "") $1 " " (v == "" ? "--" : sprintf("%.3f", v)) }
        END { gsub(/_/, "\\_", s); print s }' "$ref")
    echo "\\newcommand{\\FloquetList}{$fl}"
    # The continuation branch (make continuation; horse continue): its span, its
    # largest-multiplier range, where that is >= 1, and why the branch ended.
    br=${BRANCH:-experiments/continuation/gallop-branch.csv}
    [ -f "$br" ] || { echo "paper: $br is missing (make continuation writes it)" >&2; exit 1; }
    awk -F, '/^# the branch ended/ { sub(/^# the branch ended /, ""); why = $0; next }
        /^#/ { next }
        !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
        { n++; v = $(c["mean_speed_m_per_s"]); m = $(c["max_modulus"]); u = $(c["u_m_per_s"])
          re = $(c["lead_re"]); im = $(c["lead_im"])
          if (n == 1) { v0 = v; lo = m; hi = m } ; v1 = v
          if (n > 1 && loss == "" && mp < 1 && m >= 1)
              loss = sprintf("between the points at U = %.3f and %.3f m/s (mean speeds %.3f and %.3f m/s), where the largest modulus goes from %.3f to %.3f through %s", up, u, vp, v, mp, m,
                             im > 1e-9 ? "a complex pair" : re < 0 ? "a real multiplier beyond $-1$" : "a real multiplier beyond $+1$")
          up = u; vp = v; mp = m
          if (m < lo) lo = m; if (m > hi) hi = m
          if (m >= 1) un = un (un ? ", " : "") sprintf("%.2f", v) }
        END { if (why == "") why = sprintf("where the computation stopped, at U = %.2f m/s", u)
              gsub(/[_%&#$]/, "\\\\&", why)
              printf "\\newcommand{\\BranchPoints}{%d}\n", n
              printf "\\newcommand{\\BranchSpeedFrom}{%.2f}\n", v0
              printf "\\newcommand{\\BranchSpeedTo}{%.2f}\n", v1
              printf "\\newcommand{\\BranchModLow}{%.3f}\n", lo
              printf "\\newcommand{\\BranchModHigh}{%.3f}\n", hi
              printf "\\newcommand{\\BranchUnstable}{%s}\n", un ? un : "none"
              printf "\\newcommand{\\BranchLoss}{%s}\n", loss ? loss : "nowhere: every point is below 1"
              printf "\\newcommand{\\BranchEnd}{%s}\n", why }' "$br"
    # Its points checked (make continuation-verify): the simulated estimates.
    vf=${VERIFIED:-experiments/continuation/gallop-branch-verified.csv}
    if [ ! -f "$vf" ]; then
        echo "paper: note: $vf is missing (make continuation-verify writes it): the report says the branch is not checked" >&2
        vf=/dev/null
    fi
    awk -F, '/^#/ { next }
        !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
        { n++; ag = $(c["agree"]); m = $(c["max_modulus_sim_a"]); v = $(c["mean_speed_m_per_s"])
          if (!ag) { bad = bad (bad ? ", " : "") sprintf("%.2f", v); pv = ""; next }
          # The FD estimates against the verified value.
          sp = $(c["spread"]); d = $(c["accurate_minus_sim_a"]); if (d < 0) d = -d
          if (sp > spmax) spmax = sp; if (d > dmax) dmax = d
          # Crossings of 1 between consecutive verified points, at the interpolated speed.
          if (pv != "" && (pm < 1) != (m < 1)) {
              x = pv + (1 - pm) / (m - pm) * (v - pv)
              cross = cross (cross ? "; " : "") sprintf("%s at %.2f\\,m/s", m >= 1 ? "lost" : "regained", x)
          }
          pv = v; pm = m
          a++
          if (a == 1) { lo = m; hi = m }
          if (m < lo) lo = m; if (m > hi) hi = m
          if (m >= 1) un = un (un ? ", " : "") sprintf("%.2f", v)
          else st = st (st ? ", " : "") sprintf("%.2f", v) }
        END { printf "\\newcommand{\\VerifiedPoints}{%d}\n", n
              printf "\\newcommand{\\VerifiedAgree}{%d}\n", a
              printf "\\newcommand{\\VerifiedModLow}{%.3f}\n", lo
              printf "\\newcommand{\\VerifiedModHigh}{%.3f}\n", hi
              printf "\\newcommand{\\VerifiedUnstable}{%s}\n", un ? un : "none"
              printf "\\newcommand{\\VerifiedDisagree}{%s}\n", bad ? bad : "none"
              printf "\\newcommand{\\VerifiedFDSpread}{%.2f}\n", spmax
              printf "\\newcommand{\\VerifiedFDOff}{%.2f}\n", dmax
              printf "\\newcommand{\\VerifiedCrossings}{%s}\n", cross ? cross : "none" }' "$vf"
    # The crossings on the 0.02 m/s grid (make continuation-crossings), in U.
    cf=${CROSSINGS:-experiments/continuation/gallop-crossings.csv}
    [ -f "$cf" ] || cf=/dev/null
    awk -F, '/^#/ { next } !h { h = 1; next }
        { u = $1; m = $2
          if (n++ && (pm < 1) != (m < 1))
              x = x (x ? ", " : "") sprintf("%.3f", pu + (1 - pm) / (m - pm) * (u - pu))
          pu = u; pm = m }
        END { printf "\\newcommand{\\GridCrossings}{%s}\n", x ? x : "not computed" }' "$cf"
} >"$B/gaits.tex.tmp"
mv "$B/gaits.tex.tmp" "$B/gaits.tex"
# The stability maps' tables (make stability-map): one row a speed; and their numbers.
mp=experiments/continuation/stability-map-paper.csv ms=experiments/continuation/stability-map-soft-neck.csv
{
    echo "% written by paper/build.sh from the stability maps; do not edit"
    for f in "$mp:MapPaperColumns" "$ms:MapSoftColumns"; do
        awk -F, -v name="${f##*:}" '/^#/ { next } !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
            !($c["speed_m_per_s"] in seen) { seen[$c["speed_m_per_s"]] = 1; l = l (l ? ", " : "") sprintf("%.1f", $c["speed_m_per_s"]) }
            END { printf "\\newcommand{\\%s}{%s}\n", name, l ? l : "none (make stability-map)" }' "${f%%:*}" 2>/dev/null ||
            echo "\\newcommand{\\${f##*:}}{none (make stability-map)}"
    done
    # The upper complex-pair (NS) boundary of the paper-valued family at 6.0 and 7.2 m/s.
    for u in 6.0:MapNSSix 7.2:MapNSSevenTwo; do
        awk -F, -v u="${u%%:*}" -v name="${u##*:}" '/^#/ { next } !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
            $c["speed_m_per_s"] == u && $c["type"] == "Neimark-Sacker" && $c["value_stable"] < $c["value_not"] { v = $c["value_mid"] }
            END { printf "\\newcommand{\\%s}{%s}\n", name, v != "" ? v "\\,N\\,m/rad" : "(not mapped)" }' "${mp%.csv}-boundary.csv" 2>/dev/null ||
            echo "\\newcommand{\\${u##*:}}{(not mapped)}"
    done
} >"$B/map.tex.tmp" && mv "$B/map.tex.tmp" "$B/map.tex"
for m in paper:1000 soft-neck:500; do
    f=experiments/continuation/stability-map-${m%%:*}.csv
    if [ -f "$f" ] && [ -f "${f%.csv}-boundary.csv" ]; then
        bash paper/stability_table.sh "$f" "${f%.csv}-boundary.csv" "${m##*:}" >"$B/map-${m%%:*}.tex.tmp" &&
            mv "$B/map-${m%%:*}.tex.tmp" "$B/map-${m%%:*}.tex" || exit 1
    else
        echo "\\multicolumn{3}{l}{not computed (make stability-map)} \\\\" >"$B/map-${m%%:*}.tex"
    fi
done
bash figures/numbers.sh "$OUT" "$DISTURB_GAIT" >"$B/numbers.tex.tmp"
mv "$B/numbers.tex.tmp" "$B/numbers.tex"
# The bands' verdicts go into the report whatever they are; the test is ctest's job.
# shellcheck disable=SC2086
bash tests/test_bands.sh --check-only --tex "$B/bands.tex" "$HORSE" "$GAIT_DIR" "$OUT" $SPEEDS \
    >"$B/bands.log" 2>&1 || true
[ -f "$B/bands.tex" ] || { echo "paper: tests/test_bands.sh wrote no $B/bands.tex (see $B/bands.log)" >&2; exit 1; }
HORSE=$HORSE GAIT_DIR=$GAIT_DIR OUT=$OUT SPEEDS=$SPEEDS DISTURB_GAIT=$DISTURB_GAIT FIG_GAIT=$FIG_GAIT \
    bash experiments/scripts/figures.sh --list | fold -w 96 >"$B/jobs.txt"

figdir=$(cd "$OUT" && pwd)
gendir=$(cd "$B" && pwd)
# A deterministic PDF: pdfTeX takes its dates from SOURCE_DATE_EPOCH.
export SOURCE_DATE_EPOCH=${SOURCE_DATE_EPOCH:-0} FORCE_SOURCE_DATE=1
for pass in 1 2 3; do
    if ! pdflatex -interaction=nonstopmode -halt-on-error -jobname=reproduction \
        -output-directory "$B" \
        "\\def\\figdir{$figdir}\\def\\gendir{$gendir}\\input{paper/reproduction.tex}" \
        >"$B/pdflatex.out" 2>&1; then
        echo "paper: pdflatex failed (pass $pass); the end of $B/reproduction.log:" >&2
        tail -n 30 "$B/reproduction.log" >&2
        exit 1
    fi
    grep -q 'Rerun to get\|Label(s) may have changed' "$B/reproduction.log" || break
done
cp "$B/reproduction.pdf" paper/reproduction.pdf
warn=$(grep -c '^LaTeX Warning\|^Overfull' "$B/reproduction.log" || true)
echo "paper: paper/reproduction.pdf ($(stat -c %s paper/reproduction.pdf) bytes, pdflatex run $pass times, $warn warnings in $B/reproduction.log, $((SECONDS - T0)) s) from $OUT"
