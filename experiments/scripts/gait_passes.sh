# Sourced (bash) by experiments/scripts/gaits.sh and experiments/scripts/gaits_soft_neck.sh.
# passes GAIT: true when the gait is done for the table, with $horse the binary:
# it passes `horse check` (stable, every cycle clean) with a mean speed within 2 %
# of its target (the search's tolerance), and passes it again over the 45
# cycles after 40 s of the same run (as tests/test_gaits.sh: a gait can pass the
# paper's 20 cycles after 5 s and then settle into an unclean period-2 gallop).
passes() {
    local report
    report=$("$horse" check "$1" --also-transient 40 --also-cycles 45) || return 1
    # The first report's speed: the paper's window.
    awk '/^mean_speed:/ && !seen { e = $0; sub(/.*error /, "", e); sub(/ %.*/, "", e)
                                  ok = (e + 0 <= 2 && e + 0 >= -2); seen = 1 }
         END { exit !ok }' <<<"$report"
}
