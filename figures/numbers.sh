#!/usr/bin/env bash
# The numbers the report's text quotes, as LaTeX macros, from what make figures wrote:
#
#   bash figures/numbers.sh [OUT [DISTURB_GAIT]] > numbers.tex
#
# OUT: the figures directory (default figures/out); reads OUT/tables/gaits.csv and
# table_cost.csv (horse table) and OUT/data/disturb/DISTURB_GAIT/disturb_summary.csv
# (horse disturb; default gallop-6.8). Each macro is a number formatted for the text, or "--" where the data has
# none (nan). Ranges are over the gaits of gaits.csv. paper/build.sh runs it.
set -euo pipefail
out=${1:-figures/out}
dg=${2:-gallop-6.8}
gaits=$out/tables/gaits.csv
summary=$out/data/disturb/$dg/disturb_summary.csv
cost=$out/tables/table_cost.csv
for f in "$gaits" "$summary" "$cost"; do
    [ -f "$f" ] || { echo "numbers.sh: $f is missing (make figures writes it)" >&2; exit 1; }
done

echo "% written by figures/numbers.sh from $gaits and $summary; do not edit"
awk -F, '
function isnan(v) { return v == "" || v == "nan" || v == "-nan" }
function def(name, text) { printf "\\newcommand{\\%s}{%s}\n", name, text }
# range(COL, SCALE, FMT): "a--b" (or "a" when equal) over the gaits; min and max too.
function span(col, scale, fmt,    g, v, lo, hi, n, a, b) {
    n = 0
    for (g = 1; g <= ng; g++) {
        v = val[g, col]
        if (isnan(v)) continue
        v *= scale
        if (n == 0 || v < lo) lo = v
        if (n == 0 || v > hi) hi = v
        n++
    }
    if (n == 0) { MIN = MAX = "--"; return "--" }
    MIN = sprintf(fmt, lo); MAX = sprintf(fmt, hi)
    return MIN == MAX ? MIN : MIN "--" MAX
}
function defspan(name, col, scale, fmt,    r) {
    r = span(col, scale, fmt)
    if (index(fmt, "+") && MIN != "--") {   # signed: math minus, "a to b"
        MIN = "$" MIN "$"; MAX = "$" MAX "$"
        r = MIN == MAX ? MIN : MIN " to " MAX
    }
    def(name, r); def(name "Min", MIN); def(name "Max", MAX)
}
FNR == 1 { file++ }
/^#/ { next }
file == 1 && !h1 { for (i = 1; i <= NF; i++) col1[$i] = i; h1 = 1; next }
file == 1 { ng++; for (c in col1) val[ng, c] = $(col1[c]); next }
file == 2 && !h2 { for (i = 1; i <= NF; i++) col2[$i] = i; h2 = 1; next }
file == 2 { for (c in col2) dis[c] = $(col2[c]); next }
file == 3 && !h3 { for (i = 1; i <= NF; i++) col3[$i] = i; h3 = 1; next }
file == 3 { nfit++; infit += ($(col3["fit_in_band"]) == 1); next }
END {
    def("NumGaits", ng)
    list = ""; stable = 0
    for (g = 1; g <= ng; g++) {
        list = list (g > 1 ? ", " : "") sprintf("%.1f", val[g, "speed_m_s"])
        stable += (val[g, "stable"] == 1 && val[g, "clean_cycles"] == val[g, "cycles"])
    }
    def("SpeedList", list)
    def("SpeedFirst", sprintf("%.1f", val[1, "speed_m_s"]))
    def("SpeedLast", sprintf("%.1f", val[ng, "speed_m_s"]))
    def("NumStable", stable)
    def("BodyMass", sprintf("%.0f", val[1, "body_mass_kg"]))
    defspan("MeanSpeed", "mean_speed_m_s", 1, "%.2f")

    defspan("Freq", "stride_frequency_hz", 1, "%.3f")
    span("stride_frequency_hz", 1, "%.6f")
    def("FreqChange", MIN == "--" ? "--" : sprintf("%.1f", 100 * (MAX - MIN) / MIN))
    def("PaperFreq", sprintf("%.3f", 1 / 0.447))
    defspan("StrideRel", "relative_stride_length", 1, "%.2f")
    for (g = 1; g <= ng; g++) {
        a = val[g, "alexander_relative_stride_length"]; r = val[g, "relative_stride_length"]
        val[g, "alexander_dev"] = (isnan(a) || isnan(r)) ? "nan" : 100 * (r / a - 1)
    }
    defspan("StrideDev", "alexander_dev", 1, "%+.0f")
    defspan("Froude", "froude", 1, "%.2f")
    defspan("Contact", "contact_time_s", 1000, "%.0f")
    defspan("Aerial", "aerial_time_s", 1000, "%.0f")
    defspan("AerialGathered", "aerial_gathered_s", 1000, "%.0f")
    defspan("AerialSecond", "aerial_second_s", 1000, "%.0f")
    defspan("HindForeGap", "hind_fore_gap_s", 1000, "%+.0f")
    # A least-squares line of the gap against mean speed over the gaits from 6 m/s up
    # (below it the gap is flat): its slope and the speed where it would reach 0.
    sn = sx = sy = sxx = sxy = 0
    for (g = 1; g <= ng; g++) {
        x = val[g, "mean_speed_m_s"]; y = val[g, "hind_fore_gap_s"]
        if (isnan(x) || isnan(y) || x < 6) continue
        sn++; sx += x; sy += y; sxx += x * x; sxy += x * y
    }
    slope = (sn >= 2 && sn * sxx - sx * sx > 0) ? (sn * sxy - sx * sy) / (sn * sxx - sx * sx) : "nan"
    def("HindForeGapSlope", slope == "nan" ? "--" : sprintf("%.0f", 1000 * slope))
    def("HindForeGapZero", (slope == "nan" || slope <= 0) ? "--" : sprintf("%.0f", (sx - sy / slope) / sn))

    defspan("Kleg", "k_leg_n_per_m", 0.001, "%.1f")
    defspan("Kvert", "k_vert_n_per_m", 0.001, "%.1f")
    defspan("Pen", "max_penetration_cm", 1, "%.2f")
    defspan("PeakForce", "max_peak_fz_bw", 1, "%.1f")
    defspan("Friction", "max_friction", 1, "%.1f")

    defspan("Cot", "cost_of_transport", 1, "%.3f")
    defspan("HorseCot", "horse_cost_of_transport", 1, "%.3f")
    defspan("CoUsed", "co_table1_j_per_n", 1, "%.3f")
    defspan("CoFit", "co_match_horse_j_per_n", 1, "%.3f")

    defspan("Cut", "cut_largest_cut", 100, "%.0f")
    defspan("CutPaper", "cut_largest_cut_paper", 100, "%.0f")
    n20 = 0; nb = 0
    for (g = 1; g <= ng; g++) {
        n20 += (val[g, "cut_survived_20pct"] == 1)
        nb += (val[g, "cut_baseline_stable"] == 1)
    }
    def("CutTwentyCount", n20)
    def("CutBaselineCount", nb)

    split("hind1 hind2 fore1 fore2", limb, " ")
    split("HindOne HindTwo ForeOne ForeTwo", lname, " ")
    split("80 60 70 70", horse, " ")
    for (i = 1; i <= 4; i++) {
        defspan("Onset" lname[i], "kinematic_onset_" limb[i] "_pct", 1, "%.0f")
        defspan("CtrlOnset" lname[i], "onset_" limb[i] "_pct", 1, "%.0f")
        # Against the horse (paper, Figs. 2-5) and the band of tests/test_bands.sh.
        lo = MIN + 0; hi = MAX + 0
        rel = MIN == "--" ? "not measured against" : \
              hi < horse[i] - 15 ? "more than 15 points before" : \
              lo > horse[i] + 15 ? "more than 15 points after" : \
              (lo >= horse[i] - 15 && hi <= horse[i] + 15) ? "within 15 points of" : "partly more than 15 points from"
        def("Onset" lname[i] "Rel", rel)
    }

    span("cost_of_transport", 1, "%.6f"); c1 = MIN; c2 = MAX
    span("horse_cost_of_transport", 1, "%.6f")
    def("CotRel", c1 == "--" ? "not comparable with" : c1 + 0 > MAX + 0 ? "above" : c2 + 0 < MIN + 0 ? "below" : "around")
    def("CoFitInBand", infit + 0)
    def("CoFitOutBand", nfit - infit)

    def("DisturbGait", "'"$dg"'")
    def("DisturbSpeed", sprintf("%.1f", dis["speed_m_s"]))
    def("DisturbCutPct", sprintf("%.1f", 100 * dis["cut_fraction"]))
    def("DisturbCutTime", sprintf("%.2f", dis["cut_time_s"]))
    def("DisturbFell", dis["fell"] == 1 ? "fell" : "stayed up")
    def("DisturbRecovered", dis["recovered"] == 1 ? "found" : "did not find")
    def("DisturbCycle", dis["recovery_cycle"] >= 0 ? dis["recovery_cycle"] : "--")
    def("DisturbTime", isnan(dis["recovery_time_s"]) ? "--" : sprintf("%.1f", dis["recovery_time_s"]))
    def("DisturbRecoveredPaper", dis["recovered_paper"] == 1 ? "found" : "did not find")
    def("DisturbCyclePaper", dis["recovery_cycle_paper"] >= 0 ? dis["recovery_cycle_paper"] : "--")
    def("DisturbFreqBefore", isnan(dis["frequency_before_hz"]) ? "--" : sprintf("%.3f", dis["frequency_before_hz"]))
    def("DisturbFreqAfter", isnan(dis["frequency_after_hz"]) ? "--" : sprintf("%.3f", dis["frequency_after_hz"]))
}' "$gaits" "$summary" "$cost"
