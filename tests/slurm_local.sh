#!/usr/bin/env bash
# A one-node Slurm on this machine, for tests/test_jobs.sh: munged, slurmctld and
# slurmd on localhost, with their configuration, state and logs in DIR.
#
#   slurm_local.sh start DIR    start them; waits until the node takes jobs
#   slurm_local.sh stop DIR     stop what start started
#
# Needs root (slurmd runs jobs as their owner) and Debian's slurmctld, slurmd,
# slurm-client and munge. Clients find the cluster through SLURM_CONF=DIR/slurm.conf.
set -u
cmd=${1:?usage: slurm_local.sh start|stop DIR}
dir=${2:?usage: slurm_local.sh start|stop DIR}
PATH=$PATH:/usr/sbin
node=$(hostname -s)

stop() {
    local f
    for f in slurmd slurmctld munged; do
        [ -f "$dir/$f.pid" ] && kill "$(cat "$dir/$f.pid")" 2>/dev/null
    done
    sleep 1
    for f in slurmd slurmctld munged; do
        [ -f "$dir/$f.pid" ] && kill -9 "$(cat "$dir/$f.pid")" 2>/dev/null
        rm -f "$dir/$f.pid"
    done
    return 0
}

case "$cmd" in
stop) stop; exit 0 ;;
start) ;;
*) echo "usage: slurm_local.sh start|stop DIR" >&2; exit 2 ;;
esac

mkdir -p "$dir/state" "$dir/spool" "$dir/munge" || exit 1
chmod 700 "$dir/munge"
# munge: a key of this test's own, so the system's is never read or changed.
dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$dir/munge/munge.key"
munged --force --key-file="$dir/munge/munge.key" --socket="$dir/munge/socket" \
    --pid-file="$dir/munged.pid" --log-file="$dir/munge/log" --seed-file="$dir/munge/seed" ||
    { echo "slurm_local: munged did not start" >&2; exit 1; }
cpus=$(nproc)
cat >"$dir/slurm.conf" <<CONF
ClusterName=horse-test
SlurmctldHost=$node(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/munge
AuthInfo=socket=$dir/munge/socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/pgid
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
SchedulerType=sched/backfill
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$dir/slurm.conf
slurmctld -i || { echo "slurm_local: slurmctld did not start ($dir/slurmctld.log)" >&2; stop; exit 1; }
slurmd || { echo "slurm_local: slurmd did not start ($dir/slurmd.log)" >&2; stop; exit 1; }
for _ in $(seq 60); do
    state=$(sinfo -h -n "$node" -o %t 2>/dev/null)
    case "$state" in idle*|mix*|alloc*) exit 0 ;; esac
    sleep 1
done
echo "slurm_local: the node never became idle (state '$state'; logs in $dir)" >&2
tail -n 5 "$dir/slurmctld.log" "$dir/slurmd.log" >&2
stop
exit 1
