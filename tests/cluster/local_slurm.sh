#!/usr/bin/env bash
# A single-node Slurm cluster on this machine, for the farm recipe's test. Sourced:
#   source tests/cluster/local_slurm.sh; local_slurm_start DIR; ...; local_slurm_stop
# Everything lives under DIR (munge key and socket, slurm.conf, spool and state folders,
# logs); nothing under /etc is touched. Clients find the cluster through SLURM_CONF, which
# local_slurm_start exports. Needs Debian's slurm-wlm and munge, and root (slurmd starts
# the jobs).

local_slurm_start() {
  local dir=$1 cpus
  cpus=$(nproc)
  mkdir -p "$dir"/{munge,spool,state,log}
  chmod 0700 "$dir/munge"
  # munge: the credential service Slurm authenticates with, on a key and socket of our own.
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
  chmod 0400 "$dir/munge/munge.key"
  munged --force --key-file="$dir/munge/munge.key" --socket="$dir/munge/socket" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/log/munged.log" --seed-file="$dir/munge/seed"
  cat >"$dir/slurm.conf" <<CONF
ClusterName=plume-test
SlurmctldHost=$(hostname)(127.0.0.1)
AuthType=auth/munge
AuthInfo=socket=$dir/munge/socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$((20000 + RANDOM % 20000))
SlurmdPort=$((40000 + RANDOM % 20000))
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
SlurmdTimeout=30
MinJobAge=300
NodeName=$(hostname) NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=farm Nodes=$(hostname) Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$dir/slurm.conf
  LOCAL_SLURM_DIR=$dir
  slurmctld -f "$SLURM_CONF"
  slurmd -f "$SLURM_CONF"
  # Wait until the node is idle: the controller has heard from slurmd.
  local tries=0
  until sinfo -h -o '%T' 2>/dev/null | grep -qx 'idle'; do
    tries=$((tries + 1))
    if [ "$tries" -gt 60 ]; then
      echo "local_slurm: the node did not come up; logs in $dir/log" >&2
      tail -n 20 "$dir"/log/*.log >&2
      return 1
    fi
    sleep 1
  done
}

local_slurm_stop() {
  local dir=${LOCAL_SLURM_DIR:-}
  [ -n "$dir" ] || return 0
  local pidfile pid pids=() tries
  for pidfile in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munge/munged.pid"; do
    [ -f "$pidfile" ] || continue
    pid=$(cat "$pidfile")
    kill "$pid" 2>/dev/null && pids+=("$pid")
  done
  # slurmctld saves its state as it stops: wait for it (up to 10 s), so the folder can go.
  for pid in "${pids[@]}"; do
    for ((tries = 0; tries < 100; tries++)); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.1
    done
  done
}
