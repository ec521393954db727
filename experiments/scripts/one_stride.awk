# One stride out of a `horse simulate` CSV, for fig_touchdown: the rows from the first
# hind1 touchdown (hind1_contact 0 -> 1) at or after `after` seconds to the next one,
# with the time from the first sample in contact (ms) and each limb's contact and ground
# force (N).
#   awk -F, -v after=5 -f experiments/scripts/one_stride.awk RUN.csv > STRIDE.csv
# Exits 1, printing nothing, when the CSV has no whole stride after `after`.
BEGIN { FS = ","; n_limbs = split("hind1 hind2 fore1 fore2", limb, " "); state = 0 }
/^#/ { next }
!header {
    for (i = 1; i <= NF; i++) col[$i] = i
    if (!("t" in col) || !("hind1_contact" in col)) exit 1
    header = 1
    next
}
{
    c = $(col["hind1_contact"]) + 0
    landed = (c == 1 && prev == 0)
    prev = c
    if (state == 0 && landed && $(col["t"]) >= after) { state = 1; t0 = $(col["t"]) }
    else if (state == 1 && landed) { state = 2; exit 0 }
    if (state == 1) {
        line = sprintf("%.4f", 1e3 * ($(col["t"]) - t0))
        for (k = 1; k <= n_limbs; k++)
            line = line sprintf(",%d,%s,%s", $(col[limb[k] "_contact"]), $(col[limb[k] "_fx"]), $(col[limb[k] "_fz"]))
        rows[++n] = line
    }
}
END {
    if (state != 2) exit 1
    head = "t_ms"
    for (k = 1; k <= n_limbs; k++) head = head "," limb[k] "_contact," limb[k] "_fx_n," limb[k] "_fz_n"
    print "# one stride of " FILENAME ": the first hind1 touchdown at or after " after " s to the next"
    print head
    for (i = 1; i <= n; i++) print rows[i]
}
