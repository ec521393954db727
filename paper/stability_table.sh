#!/usr/bin/env bash
# The rows of the report's stability-map table from a map and its boundary
# (experiments/scripts/stability_map.sh, stability_boundary.sh): for each column (a
# speed), the ranges of k_neck where the period-1 cycle is stable, each end either a
# bisected boundary (its midpoint, +-25 N m/rad, and what is lost there) or the end of
# the grid, and the largest modulus at the table's own value K.
#
#   bash paper/stability_table.sh MAP.csv BOUNDARY.csv K
set -uo pipefail
[ $# -eq 3 ] && [ -f "$1" ] && [ -f "$2" ] || { echo "stability-table: usage: stability_table.sh MAP.csv BOUNDARY.csv K" >&2; exit 2; }
awk -F, -v K="$3" '
    FNR == 1 { f++ }
    /^#/ { next }
    f == 1 && !h1 { for (i = 1; i <= NF; i++) b[$i] = i; h1 = 1; next }
    f == 1 { key = $b["column"] SUBSEP $b["value_stable"] SUBSEP $b["value_not"]
             type[key] = $b["type"]; next }
    f == 2 && !h2 { for (i = 1; i <= NF; i++) c[$i] = i; h2 = 1; next }
    f == 2 { col = $c["column"]
             if (!(col in seen)) { seen[col] = 1; order[++nc] = col; speed[col] = $c["speed_m_per_s"] }
             k = ++nv[col]; val[col, k] = $c["value"]; ver[col, k] = $c["verdict"]
             if ($c["value"] == K && $c["bisected"] == 0) mod[col] = ver[col, k] ~ /^(fell|failed)$/ ? ver[col, k] : sprintf("%.3f (%s)", $c["max_modulus_a"], ver[col, k]) }
    function short(t) { return t == "Neimark-Sacker" ? "NS" : t == "flip" ? "flip" : t == "fold" ? "fold" : t == "falls" ? "falls" : t == "footfalls" ? "footfalls" : t }
    END {
        for (j = 1; j <= nc; j++) {
            col = order[j]; out = ""
            for (k = 1; k <= nv[col]; k++) {
                if (ver[col, k] != "stable" || (k > 1 && ver[col, k - 1] == "stable")) continue
                # A run of stable values from k to e.
                e = k; while (e < nv[col] && ver[col, e + 1] == "stable") e++
                if (k == 1) lo = "$\\le$" val[col, k]
                else lo = sprintf("%g (%s)", (val[col, k] + val[col, k - 1]) / 2, short(type[col, val[col, k], val[col, k - 1]]))
                if (e == nv[col]) hi = "$\\ge$" val[col, e]
                else hi = sprintf("%g (%s)", (val[col, e] + val[col, e + 1]) / 2, short(type[col, val[col, e], val[col, e + 1]]))
                out = out (out ? "; " : "") lo "--" hi
            }
            printf "%.2f & %s & %s \\\\\n", speed[col], out ? out : "none", col in mod ? mod[col] : "--"
        }
    }' "$2" "$1" | sort -n
