#!/usr/bin/env bash
# A one-node Slurm cluster of its own in a folder, for the tests and the corpus benchmark
# (docs/design.md section 18): munged, slurmctld and slurmd (Debian's slurmctld, slurmd,
# slurm-client and munge, listed in tools/setup.sh) on free ports, with a private munge socket,
# state, spool, logs and pid files in DIR, cgroup-free and without accounting.
#
#   source tools/local_slurm.sh
#   local_slurm_start DIR     # exports SLURM_CONF=DIR/slurm.conf; returns once the node is idle
#   local_slurm_stop DIR      # stops the three daemons by their pids
#   local_slurm_installed     # true when the daemons are installed
#
# Run as root (SlurmUser=root): the daemons and the jobs run as the calling user.

local_slurm_installed() {
  command -v slurmctld >/dev/null && command -v slurmd >/dev/null && command -v munged >/dev/null &&
    command -v sbatch >/dev/null && command -v squeue >/dev/null
}

# A TCP port nothing listens on.
local_slurm_free_port() {
  python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

local_slurm_start() {
  local dir="$1"
  mkdir -p "$dir"/{munge,state,spool,logs}
  dir="$(cd "$dir" && pwd)"
  local host ctld_port slurmd_port
  host="$(hostname -s)"
  ctld_port="$(local_slurm_free_port)"
  slurmd_port="$(local_slurm_free_port)"
  while [ "$slurmd_port" = "$ctld_port" ]; do slurmd_port="$(local_slurm_free_port)"; done
  # munged: a private key (mode 400, owned by us) and a socket folder everyone may traverse.
  chmod 755 "$dir/munge"
  head -c 1024 /dev/urandom > "$dir/munge/munge.key"
  chmod 400 "$dir/munge/munge.key"
  munged --force --socket="$dir/munge/munge.socket" --key-file="$dir/munge/munge.key" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/logs/munged.log" --seed-file="$dir/munge/munged.seed" ||
    { echo "local_slurm: munged did not start (see $dir/logs/munged.log)" >&2; return 1; }
  cat > "$dir/slurm.conf" <<CONF
ClusterName=graspsim-local
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/logs/slurmctld.log
SlurmdLogFile=$dir/logs/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
MpiDefault=none
ReturnToService=2
MessageTimeout=3
MinJobAge=60
MaxArraySize=10001
MaxJobCount=20000
NodeName=$host NodeAddr=127.0.0.1 CPUs=2 RealMemory=1000 State=UNKNOWN
PartitionName=local Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="$dir/slurm.conf"
  slurmctld -D -c -f "$SLURM_CONF" > "$dir/logs/slurmctld.out" 2>&1 &
  echo $! > "$dir/slurmctld.daemon.pid"
  slurmd -D -f "$SLURM_CONF" > "$dir/logs/slurmd.out" 2>&1 &
  echo $! > "$dir/slurmd.daemon.pid"
  local i
  for i in $(seq 1 100); do
    if sinfo --noheader --format=%T 2>/dev/null | grep -q '^idle'; then return 0; fi
    sleep 0.1
  done
  echo "local_slurm: the node did not come up in 10 s; logs in $dir/logs" >&2
  tail -n 5 "$dir/logs/slurmctld.log" "$dir/logs/slurmd.log" >&2 2>/dev/null
  return 1
}

local_slurm_stop() {
  local dir="$1" f pid
  for f in "$dir/slurmd.daemon.pid" "$dir/slurmctld.daemon.pid" "$dir/munge/munged.pid"; do
    [ -f "$f" ] || continue
    pid="$(cat "$f")"
    [ -n "$pid" ] && kill "$pid" 2>/dev/null
  done
  for f in "$dir/slurmd.daemon.pid" "$dir/slurmctld.daemon.pid" "$dir/munge/munged.pid"; do
    [ -f "$f" ] || continue
    pid="$(cat "$f")"
    for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null
    rm -f "$f"
  done
  return 0
}
