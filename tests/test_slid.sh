#!/usr/bin/env bash
# The distance a foot slides (docs/figures.md, "slid"): on the friction table's 6.8 m/s
# gait the model's L_slid, summed between the slider's stick-slip events, is the path
# of its L_slip through each stance at 10 kHz (within 0.1 mm), at least the net slip,
# and longer than it in some stance (the fore1 foot slides back); on the no-slip ground
# both are 0.
#   tests/test_slid.sh PATH/TO/horse SOURCE_DIR
set -u
horse=${1:?usage: test_slid.sh PATH/TO/horse SOURCE_DIR}
root=${2:?usage: test_slid.sh PATH/TO/horse SOURCE_DIR}
. "$root/tests/lib.sh"
make_work test_slid
cd "$root" || exit 1

"$horse" simulate experiments/gaits/friction/gallop-6.8.ini --time 4 --rate 10000 --quiet \
    --out "$work/f.csv" || fail "the friction gait's run"
out=$(awk -F, '/^#/ { next } !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
    { for (l = 1; l <= 4; l++) {
          L = substr("hind1hind2fore1fore2", 5 * l - 4, 5)
          if ($c[L "_contact"] == 1) {
              s = $c[L "_slip"]
              if (in_[l]) path[l] += (s > p[l] ? s - p[l] : p[l] - s)
              else path[l] = s < 0 ? -s : s
              in_[l] = 1; p[l] = s
              d = path[l] - $c[L "_slid"]; if (d < 0) d = -d; if (d > worst) worst = d
              n = s < 0 ? -s : s
              if ($c[L "_slid"] < n - 1e-12) below++
              if ($c[L "_slid"] > n + 1e-3) longer++
          } else in_[l] = 0
      } }
    END { printf "%.3e %d %d\n", worst, below, longer }' "$work/f.csv")
read -r worst below longer <<<"$out"
echo "slid against the sampled path: worst $worst m; $below samples below the net; $longer samples 1 mm above it"
check "slid is the sampled path within 0.1 mm (worst $worst m)" awk -v w="$worst" 'BEGIN { exit !(w < 1e-4) }'
check "slid is never below the net slip ($below samples)" test "$below" -eq 0
check "some stance slides more than its net slip ($longer samples by 1 mm)" test "$longer" -gt 0

"$horse" simulate experiments/gaits/soft-neck/gallop-6.8.ini --time 2 --quiet --out "$work/n.csv" ||
    fail "the no-slip gait's run"
nz=$(awk -F, '/^#/ { next } !h { for (i = 1; i <= NF; i++) if ($i ~ /_(slip|slid)$/) c[i] = 1; h = 1; next }
    { for (i in c) if ($i != 0) n++ } END { print n + 0 }' "$work/n.csv")
check "on the no-slip ground slip and slid stay 0 ($nz non-zero values)" test "$nz" -eq 0
report
