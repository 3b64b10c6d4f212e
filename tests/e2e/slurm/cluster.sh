#!/usr/bin/env bash
# A one-host Slurm cluster for the Slurm tests: munged, slurmctld and slurmd
# as plain daemons on this host (no systemd, no cgroups), configured in DIR.
#
#   cluster.sh start DIR   # writes DIR/slurm.conf, starts the daemons,
#                          # waits for the node; prints `export SLURM_CONF=...`
#   cluster.sh stop DIR    # stops the daemons it started, by their PIDs
#
# Needs root and scripts/setup.sh --slurm (slurm-wlm, munge). Clients read
# /etc/slurm/slurm.conf unless SLURM_CONF names DIR/slurm.conf: export it
# for sbatch, squeue, scontrol and the tests (scripts/test.sh slurm does).
# The packages' own services never start here (apt's policy-rc.d refuses),
# so this starts them: munged as the user munge with its socket folder made
# first, slurmctld and slurmd as root. The node is this host under
# `hostname -s` with the memory `slurmd -C` finds; it offers four CPUs
# whatever the machine has (config_overrides: Slurm only counts them here,
# proctrack/linuxproc and task/none bind nothing), so a learner and two
# actors fit one node on a 2-core machine. No accounting daemon: jobs are
# followed with squeue and scontrol.
set -euo pipefail

usage="usage: cluster.sh start|stop DIR"
action=${1:?$usage}
dir=${2:?$usage}

# The daemons delete their pid files as they exit: stop reads the PIDs
# first, signals them, then waits for each to be gone.
stop_pid_file() {
  local file=$1 pid
  [[ -f $file ]] || return 0
  pid=$(cat "$file")
  kill -TERM "$pid" 2>/dev/null || return 0
  for _ in $(seq 100); do
    kill -0 "$pid" 2>/dev/null || return 0
    sleep 0.1
  done
  kill -KILL "$pid" 2>/dev/null || true
}

case $action in
  start)
    if [[ $(id -u) -ne 0 ]]; then
      echo "cluster.sh: the daemons need root" >&2
      exit 1
    fi
    for tool in munged slurmctld slurmd sinfo; do
      command -v "$tool" >/dev/null || {
        echo "cluster.sh: $tool not found (scripts/setup.sh --slurm)" >&2
        exit 1
      }
    done
    mkdir -p "$dir/state" "$dir/spool"
    dir=$(cd "$dir" && pwd)
    host=$(hostname -s)
    memory=$(slurmd -C | sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p')
    cpus=$(($(nproc) > 4 ? $(nproc) : 4))
    cat >"$dir/slurm.conf" <<EOF
# Written by tests/e2e/slurm/cluster.sh: a one-host cluster.
ClusterName=ponder
SlurmctldHost=$host
SlurmUser=root
AuthType=auth/munge
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
SlurmdParameters=config_overrides
ReturnToService=2
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
# Cancelled tasks get SIGTERM, then SIGKILL this many seconds later.
KillWait=10
# Finished jobs stay visible to scontrol this long.
MinJobAge=600
NodeName=$host CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
    export SLURM_CONF=$dir/slurm.conf
    # munged as munge, with the folder of its socket and pid file; one
    # already answering (another cluster on this host) is left alone.
    if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
      install -d -o munge -g munge -m 0755 /run/munge
      runuser -u munge -- /usr/sbin/munged
      cp /run/munge/munged.pid "$dir/munged.pid"
    fi
    slurmctld
    slurmd
    for _ in $(seq 100); do
      state=$(sinfo -h -n "$host" -o %t 2>/dev/null || true)
      [[ $state == idle* ]] && break
      sleep 0.2
    done
    if [[ $state != idle* ]]; then
      echo "cluster.sh: node $host is '${state:-unknown}', not idle" >&2
      tail -n 20 "$dir/slurmctld.log" "$dir/slurmd.log" >&2 || true
      exit 1
    fi
    echo "export SLURM_CONF=$dir/slurm.conf"
    ;;
  stop)
    dir=$(cd "$dir" && pwd)
    stop_pid_file "$dir/slurmd.pid"
    stop_pid_file "$dir/slurmctld.pid"
    stop_pid_file "$dir/munged.pid"
    rm -f "$dir/munged.pid"
    ;;
  *)
    echo "$usage" >&2
    exit 2
    ;;
esac
