#!/usr/bin/env bash
# The boundary of the stable region of a stability map (experiments/scripts/stability_map.sh):
# in each column, every pair of neighbouring values (in value order) of which one is
# stable and the other not, with what the stable cycle turns into.
#
#   bash experiments/scripts/stability_boundary.sh MAP.csv > BOUNDARY.csv
#
# Columns: column, speed (m/s), value_stable, value_not (the bracket, the key's unit),
# value_mid, verdict_not (unstable, unverified, fell, failed), kind (the leading
# multiplier's kind: of the unstable side when it is verified, else of the stable
# side), modulus_stable, modulus_not, type: Neimark-Sacker (a complex pair crosses
# |mu| = 1), flip (-1), fold (+1), falls (the horse falls near the cycle), footfalls
# (no period-1 gallop: the discrete state at a touchdown changes), unverified.
set -uo pipefail
[ $# -eq 1 ] && [ -f "$1" ] || { echo "stability-boundary: usage: stability_boundary.sh MAP.csv" >&2; exit 2; }
echo "# written by: experiments/scripts/stability_boundary.sh $1"
echo "column,speed_m_per_s,value_stable,value_not,value_mid,verdict_not,kind,modulus_stable,modulus_not,type"
awk -F, '
    /^#/ { next }
    !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
    {
        col = $c["column"]
        if (col != last) { last = col; prev = "" }
        v = $c["verdict"]
        if (prev != "" && (v == "stable") != (pv == "stable")) {
            st = v == "stable"
            vs = st ? $c["value"] : pval; vn = st ? pval : $c["value"]
            ms = st ? $c["max_modulus_a"] : pmod; mn = st ? pmod : $c["max_modulus_a"]
            nv = st ? pv : v
            kind = nv == "unstable" ? (st ? pkind : $c["kind_a"]) : (st ? $c["kind_a"] : pkind)
            type = nv == "fell" ? "falls" : nv == "failed" ? "footfalls" : nv == "unverified" ? "unverified" \
                 : kind == "complex" ? "Neimark-Sacker" : kind == "real -" ? "flip" : "fold"
            printf "%s,%s,%s,%s,%.6g,%s,%s,%s,%s,%s\n", col, $c["speed_m_per_s"], vs, vn, (vs + vn) / 2, nv, kind, ms, mn, type
        }
        prev = 1; pv = v; pval = $c["value"]; pmod = $c["max_modulus_a"]; pkind = $c["kind_a"]
    }' "$1"
