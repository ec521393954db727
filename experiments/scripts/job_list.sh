# Sourced by the scripts that compute one job an item through experiments/scripts/jobs.sh
# and gather the items' results into one CSV (stability_map, settle_scan, crossing_scan,
# continuation_verify, robustness_branch, gait_verdicts). The caller sets WHAT (its name
# in messages) and JOBS, and defines die.
#
#   job_list_begin DIR        DIR/logs made; an empty list of this run's own (two runs on
#                             one folder must not share it)
#   job_list_add NAME TARGET COMMAND
#   job_list_run N NOTE       "WHAT: k of N to compute, JOBS at a time (NOTE)", then the
#                             jobs; the list removed; jobs.sh's status
#   job_list_gather OUT FUNC  FUNC's output into OUT: a temporary file, then renamed
#   gait_value GAIT SECTION KEY
#                             the gait file's value of SECTION.KEY, or the model's
#                             default ($HORSE params) where the file has none; dies
#                             when neither names one

job_list_begin() {
    JOB_DIR=$1
    mkdir -p "$JOB_DIR/logs" || die "cannot create $JOB_DIR"
    JOB_LIST=$JOB_DIR/jobs.$$
    : >"$JOB_LIST" || die "cannot write $JOB_LIST"
}

job_list_add() {
    printf '%s\t%s\t%s\n' "$1" "$2" "$3" >>"$JOB_LIST"
}

job_list_run() {
    local rc
    echo "$WHAT: $(grep -c . "$JOB_LIST") of $1 to compute, $JOBS at a time ($2)"
    bash experiments/scripts/jobs.sh --jobs "$JOBS" "$JOB_LIST" "$JOB_DIR/logs"
    rc=$?
    rm -f "$JOB_LIST"
    return $rc
}

job_list_gather() {
    local tmp=$1.tmp.$$
    "$2" >"$tmp" && mv "$tmp" "$1" || { rm -f "$tmp"; die "cannot write $1"; }
}

gait_value() {
    local v
    v=$(awk -v s="[$2]" -v k="$3" '/^\[/ { in_s = ($1 == s) } in_s && $1 == k { print $3; exit }' "$1")
    [ -n "$v" ] || v=$("$HORSE" params 2>/dev/null | awk -v k="$2.$3" '$1 == k { print $2; exit }')
    [ -n "$v" ] || die "$1: no $2.$3, and horse params names no default"
    printf '%s\n' "$v"
}
