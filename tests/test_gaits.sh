#!/usr/bin/env bash
# Every committed gait of the gait table (experiments/gaits/gallop-U.ini):
# passes `horse check` (20 clean cycles, no trend: the paper's footnote 5),
# gallops in the transverse order, has the hind target velocity above its
# speed and the fore target below it (section 4.3), reaches its speed within
# 2 %, and keeps galloping for 60 s, stably and cleanly to the end. One 60 s
# `check` run a gait tests both windows (--also-transient: the 20 cycles after 5 s
# are those of a run that stops there).
# Usage: test_gaits.sh HORSE_BINARY GAIT_DIR SPEED...  (the speeds of the table,
# m/s, as in the file names; CMakeLists.txt lists them)
#    or: test_gaits.sh HORSE_BINARY GAIT_DIR --every  (every gallop-U.ini in GAIT_DIR, for
# a table that grows as its searches find gaits: the friction table)
set -u
horse=$1
dir=$2
shift 2
speeds=("$@")
if [ "${speeds[*]}" = "--every" ]; then
    speeds=()
    for f in "$dir"/gallop-*.ini; do
        [ -f "$f" ] || continue
        u=${f##*/gallop-}
        speeds+=("${u%.ini}")
    done
    if [ "${#speeds[@]}" -eq 0 ]; then
        echo "FAILED: no gallop-U.ini in $dir"
        exit 1
    fi
    echo "test_gaits.sh: the gaits of $dir: ${speeds[*]} m/s"
fi
if [ "${#speeds[@]}" -eq 0 ]; then
    echo "test_gaits.sh: no speeds given" >&2
    exit 2
fi
. "$(dirname "$0")/lib.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

for u in "${speeds[@]}"; do
    gait=$dir/gallop-$u.ini
    if [ ! -f "$gait" ]; then
        fail "$gait is missing from the gait table"
        continue
    fi
    # The paper's 20 cycles after 5 s, and the 45 after 40 s of the same 60 s run:
    # still a stable, clean gallop at the end. The paper's window does not show where
    # a slowly converging gait ends up (a 5.2 m/s candidate passed it and then
    # settled, after 16 s, into a period-2 gallop with every other stride unclean).
    "$horse" check "$gait" --also-transient 40 --also-cycles 45 --json > "$tmp/check.json"
    status=$?
    if [ ! -s "$tmp/check.json" ]; then
        fail "$u m/s: horse check exit $status, no result"
        continue
    fi
    if python3 - "$tmp/check.json" "$gait" "$u" <<'EOF'
import configparser, json, sys
check = json.load(open(sys.argv[1]))
ini = configparser.ConfigParser(inline_comment_prefixes=(';',))
ini.read(sys.argv[2])
u = float(sys.argv[3])
bad = []
for w, what in ((check, "not stable over the 20 cycles after 5 s (the paper's test)"),
                (check["also"], "not a stable clean gallop over 40-60 s (the 45 cycles after 40 s)")):
    if w["exit_status"] != 0:
        bad.append("%s: exit %d, %d of %d cycles clean: %s"
                   % (what, w["exit_status"], w["clean_cycles"], w["n_cycles"], w["verdict"]))
cycles = check["cycles"]
# Transverse gallop: hind1, then hind2 with or before fore1, then fore2.
for c in cycles:
    td = c["touchdown_time"]
    if not (c["clean"] and 0 <= td[0] < td[1] <= td[2] + 1e-3 and td[2] < td[3]):
        bad.append("cycle %d is not a transverse gallop stride: %s" % (c["cycle"], td))
hind = float(ini["gait"]["v_target_hind"])
fore = float(ini["gait"]["v_target_fore"])
if not hind > u > fore:
    bad.append("targets: hind %.3f, speed %.3f, fore %.3f (hind must exceed, fore stay below)" % (hind, u, fore))
if check["mean_speed"] is not None and abs(check["mean_speed"] - u) > 0.02 * u:
    bad.append("mean speed %.3f m/s is more than 2 %% from %.1f" % (check["mean_speed"], u))
for b in bad:
    print("FAILED: %s m/s: %s" % (sys.argv[3], b))
sys.exit(1 if bad else 0)
EOF
    then pass; else fail "(the lines above)"; fi
done
report
