#!/usr/bin/env bash
# experiments/scripts/jobs.sh, the runner of independent jobs (README, "More than one
# machine"): a job list of short gallops run with 2 job slots, or as a Slurm job
# array, writes byte for byte what the same list run one job at a time writes; a
# failing job fails the run, names itself and leaves no stamp.
#
#   tests/test_jobs.sh local PATH/TO/horse    GNU parallel on this machine
#   tests/test_jobs.sh slurm PATH/TO/horse    a one-node Slurm (slurmctld and slurmd on
#                                             this machine), started and stopped here;
#                                             exits 77 (skipped) where Slurm or munge
#                                             is not installed
set -u
mode=${1:?usage: test_jobs.sh local|slurm PATH/TO/horse}
horse=${2:?usage: test_jobs.sh local|slurm PATH/TO/horse}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
horse=$(cd "$(dirname "$horse")" && pwd)/$(basename "$horse")
. "$here/lib.sh"
make_work test_jobs
jobs_sh=$root/experiments/scripts/jobs.sh

# job_list DIR: three short gallops of three gaits, each its own output in DIR.
job_list() {
    local u
    mkdir -p "$1/logs"
    for u in 5.2 6.8 7.8; do
        printf 'sim_%s\t%s\t%s\n' "$u" "$1/run-$u.csv" \
            "$horse simulate experiments/gaits/soft-neck/gallop-$u.ini --time 1.5 --quiet --out $1/run-$u.csv"
    done >"$1/list"
}

# same DIR_A DIR_B WHAT: the outputs are byte-identical.
same() {
    local u
    for u in 5.2 6.8 7.8; do
        if [ -s "$1/run-$u.csv" ] && cmp -s "$1/run-$u.csv" "$2/run-$u.csv"; then
            pass
        else
            fail "$3: run-$u.csv differs from the serial run's (or is missing)"
        fi
    done
}

# The serial run every other is compared with: the same paths, so that even the
# command line each output records is the same.
job_list "$work/out"
check "one job at a time succeeds" bash "$jobs_sh" --jobs 1 "$work/out/list" "$work/out/logs"
mkdir -p "$work/serial"
cp "$work/out"/run-*.csv "$work/serial/"
rm -f "$work/out"/run-*.csv

case "$mode" in
local)
    check "two job slots succeed" bash "$jobs_sh" --jobs 2 "$work/out/list" "$work/out/logs"
    same "$work/serial" "$work/out" "2 job slots"
    check "each job left its stamp" test -f "$work/out/logs/sim_6.8.cmd"

    # A failing job: exit 1, named, no stamp; the others' outputs are whole.
    cp "$work/out/list" "$work/bad.list"
    printf 'broken\t%s\t%s\n' "$work/never.csv" "$horse simulate $work/no-such.ini --out $work/never.csv" >>"$work/bad.list"
    bash "$jobs_sh" --jobs 2 "$work/bad.list" "$work/out/logs" >"$work/bad.out" 2>&1
    check "a failing job fails the run" test $? -eq 1
    contains "$work/bad.out" "FAILED broken" "the failing job is named"
    check "a failing job leaves no stamp" test ! -e "$work/out/logs/broken.cmd"
    check "a failing job leaves no output" test ! -e "$work/never.csv"

    # Bad usage.
    bash "$jobs_sh" --jobs 0 "$work/out/list" "$work/out/logs" 2>"$work/err"
    check "--jobs 0 is bad usage" test $? -eq 2
    HORSE_JOBS_ON=cloud bash "$jobs_sh" "$work/out/list" "$work/out/logs" 2>"$work/err"
    check "an unknown HORSE_JOBS_ON is bad usage" test $? -eq 2
    contains "$work/err" "HORSE_JOBS_ON=cloud" "the bad HORSE_JOBS_ON is named"
    ;;
slurm)
    for tool in slurmctld slurmd sbatch munged; do
        command -v "$tool" >/dev/null || PATH=$PATH:/usr/sbin
        if ! command -v "$tool" >/dev/null; then
            echo "test_jobs slurm: skipped: no $tool here (apt-get install slurmctld slurmd slurm-client munge)"
            exit 77
        fi
    done
    bash "$here/slurm_local.sh" start "$work/slurm" || { fail "a one-node Slurm did not start"; report; exit 1; }
    trap 'bash "$here/slurm_local.sh" stop "$work/slurm"; rm -rf "$work"' EXIT
    export SLURM_CONF=$work/slurm/slurm.conf
    HORSE_JOBS_ON=slurm check "the job array succeeds" \
        bash "$jobs_sh" --jobs 2 "$work/out/list" "$work/out/logs"
    same "$work/serial" "$work/out" "Slurm job array"
    ;;
*)
    echo "usage: test_jobs.sh local|slurm PATH/TO/horse" >&2
    exit 2 ;;
esac
report
