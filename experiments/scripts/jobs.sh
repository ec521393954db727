#!/usr/bin/env bash
# Runs a list of independent jobs, on this machine, across machines or on a Slurm
# cluster; each job's outputs land in the same files wherever it runs.
#
#   jobs.sh [--jobs N] LIST LOGDIR
#
# LIST has one job a line: NAME, TARGET (the file the job makes last) and COMMAND,
# separated by tabs; each runs from the clone's top folder through
# experiments/scripts/job.sh (its log LOGDIR/NAME.log, its stamp LOGDIR/NAME.cmd). The
# first failure starts no new job; jobs already running finish. Exit status: 0 when
# every job succeeded, 1 otherwise, 2 bad usage.
#
# Where the jobs run, from HORSE_JOBS_ON:
#   local (default)   GNU parallel on this machine, N (--jobs, default nproc) at a time
#   ssh:FILE          GNU parallel over the machines of FILE (its --sshloginfile format:
#                     one [N/]host a line, ':' for this machine), each in this same
#                     folder: the clone must be on a file system all of them share, and
#                     each machine needs the same Simbody (make deps there once)
#   slurm             a Slurm job array (experiments/scripts/slurm_array.sh), one task a
#                     job, at most N running at once; sbatch waits for the array; the
#                     clone must be on a file system the nodes share. SLURM_FLAGS adds
#                     sbatch options (a partition, a time limit)
set -u
cd "$(dirname "$0")/../.." || exit 1
root=$(pwd)
jobs=$(nproc 2>/dev/null || echo 2)
usage() { sed -n '2,23p' "$0" | sed 's/^# \{0,1\}//'; }
while [ $# -gt 0 ]; do
    case "$1" in
    --jobs) jobs=${2:-}; shift 2 || { usage >&2; exit 2; } ;;
    -h|--help) usage; exit 0 ;;
    -*) echo "jobs: unknown option '$1'" >&2; usage >&2; exit 2 ;;
    *) break ;;
    esac
done
[ $# -eq 2 ] || { usage >&2; exit 2; }
list=$1 logdir=$2
case "$jobs" in
''|*[!0-9]*|0) echo "jobs: --jobs must be a whole number >= 1 (got '$jobs')" >&2; exit 2 ;;
esac
[ -f "$list" ] || { echo "jobs: no job list $list" >&2; exit 2; }
[ -d "$logdir" ] || { echo "jobs: no log folder $logdir" >&2; exit 2; }
n=$(grep -c . "$list")
[ "$n" -gt 0 ] || exit 0
case "$list" in /*) ;; *) list=$root/$list ;; esac
case "$logdir" in /*) ;; *) logdir=$root/$logdir ;; esac

on=${HORSE_JOBS_ON:-local}
parallel_run() {
    command -v parallel >/dev/null ||
        { echo "jobs: GNU parallel is not installed (make deps installs it)" >&2; exit 1; }
    local bar=()
    [ -t 2 ] && bar=(--bar)
    parallel --will-cite --halt soon,fail=1 --colsep '\t' "${bar[@]}" "$@" \
        bash "$root/experiments/scripts/job.sh" "$logdir" {1} {2} {3} :::: "$list"
}
case "$on" in
local)
    parallel_run --jobs "$jobs" || exit 1 ;;
ssh:*)
    hosts=${on#ssh:}
    [ -f "$hosts" ] || { echo "jobs: HORSE_JOBS_ON=$on: no file $hosts" >&2; exit 2; }
    parallel_run --sshloginfile "$hosts" --workdir "$root" || exit 1 ;;
slurm)
    command -v sbatch >/dev/null ||
        { echo "jobs: HORSE_JOBS_ON=slurm, but there is no sbatch here" >&2; exit 1; }
    # shellcheck disable=SC2086 # SLURM_FLAGS is a list of options
    sbatch --wait --quiet --array="1-$n%$jobs" --chdir="$root" \
        --output="$logdir/slurm-%a.out" ${SLURM_FLAGS:-} \
        "$root/experiments/scripts/slurm_array.sh" "$list" "$logdir"
    rc=$?
    for ((k = 1; k <= n; k++)); do
        [ -f "$logdir/slurm-$k.out" ] && cat "$logdir/slurm-$k.out" && rm -f "$logdir/slurm-$k.out"
    done
    # A task the array never ran (cancelled, the cluster's limits) has no stamp.
    while IFS=$'\t' read -r name _ cmd; do
        [ -f "$logdir/$name.cmd" ] && [ "$(cat "$logdir/$name.cmd")" = "$cmd" ] ||
            { echo "jobs: $name did not finish on Slurm" >&2; rc=1; }
    done <"$list"
    [ $rc -eq 0 ] || exit 1 ;;
*)
    echo "jobs: HORSE_JOBS_ON=$on: it is local, ssh:FILE or slurm" >&2; exit 2 ;;
esac
