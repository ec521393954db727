#!/usr/bin/env bash
# One job of a job list (experiments/scripts/jobs.sh): its command, run from the
# clone's top folder, with all it prints in LOGDIR/NAME.log; on success (exit 0 and
# TARGET made) the command goes to LOGDIR/NAME.cmd, the stamp by which a pipeline knows
# the job is done (experiments/scripts/figures.sh's freshness check).
#
#   job.sh LOGDIR NAME TARGET COMMAND
#
# Prints one line, "done   NAME (S s)" or "FAILED NAME (exit N): COMMAND" and the
# log's last lines; exits with the command's status (1 when it made no TARGET).
set -u
logdir=$1 name=$2 target=$3 cmd=$4
cd "$(dirname "$0")/../.." || exit 1
log="$logdir/$name.log"
stamp="$logdir/$name.cmd"
rm -f "$stamp"
t0=$SECONDS
bash -c "$cmd" >"$log" 2>&1
rc=$?
if [ $rc -eq 0 ] && [ ! -e "$target" ]; then
    echo "job: the command exited 0 but made no $target" >>"$log"
    rc=1
fi
if [ $rc -eq 0 ]; then
    printf '%s\n' "$cmd" >"$stamp"
    echo "done   $name ($((SECONDS - t0)) s)"
else
    echo "FAILED $name (exit $rc): $cmd"
    tail -n 20 "$log" | sed 's/^/    /'
fi
exit $rc
