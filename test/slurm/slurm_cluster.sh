#!/usr/bin/env bash
# A single-node Slurm cluster on this machine, for the sweep engine's end-to-end test: MUNGE,
# slurmctld and slurmd from Debian's packages (slurm-wlm, munge), configured in a folder of the
# test's own (no system files changed but MUNGE's key, which the munge package creates).
#   slurm_cluster.sh start DIR   writes DIR/slurm.conf, starts the daemons, waits until the node
#                                is idle; prints the line to source: export SLURM_CONF=DIR/slurm.conf
#   slurm_cluster.sh stop DIR    stops what `start` started (by the pid files in DIR)
# Needs root (the daemons run as root: SlurmUser=root). Ports: 6817/6818 unless
# EMUSIM_SLURM_PORT_BASE is set (the controller takes it, the node daemon the next one).
set -euo pipefail
cmd=${1:-} dir=${2:-}
if [[ -z "$cmd" || -z "$dir" ]]; then echo "usage: slurm_cluster.sh start|stop DIR" >&2; exit 2; fi

stop() {
  local f pid
  for f in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munged.pid"; do
    [[ -s "$f" ]] || continue
    pid=$(cat "$f")
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
    rm -f "$f"
  done
}

start() {
  [[ "$(id -u)" -eq 0 ]] || { echo "slurm_cluster.sh: needs root (the test daemons run as root)" >&2; exit 1; }
  for p in slurmctld slurmd munged sbatch; do
    command -v "$p" > /dev/null || { echo "slurm_cluster.sh: $p not found (apt-get install slurm-wlm munge)" >&2; exit 1; }
  done
  mkdir -p "$dir/state" "$dir/spool" "$dir/munge"
  dir=$(cd "$dir" && pwd)
  local base=${EMUSIM_SLURM_PORT_BASE:-6817} host cpus
  host=$(hostname -s)
  cpus=$(nproc)
  cat > "$dir/slurm.conf" <<CONF
# Written by test/slurm/slurm_cluster.sh: one node, this machine.
ClusterName=emusim-test
SlurmctldHost=$host
SlurmctldPort=$base
SlurmdPort=$((base + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ReturnToService=2
MaxArraySize=10001
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=emusim Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  # MUNGE: its own socket and pid file in DIR, the system key (created by the munge package).
  munged --force --socket="$dir/munge/munge.socket" --pid-file="$dir/munged.pid" \
         --log-file="$dir/munged.log" --seed-file="$dir/munge/munge.seed" 2> "$dir/munged.err" || {
    cat "$dir/munged.err" >&2; exit 1; }
  # Slurm's munge plugins find the socket through the AuthInfo option.
  sed -i "s|^AuthType=auth/munge|AuthType=auth/munge\nAuthInfo=socket=$dir/munge/munge.socket|" "$dir/slurm.conf"
  slurmctld -f "$dir/slurm.conf"
  slurmd -f "$dir/slurm.conf"
  export SLURM_CONF=$dir/slurm.conf
  local state=""
  for _ in $(seq 100); do
    state=$(sinfo -h -o %t 2> /dev/null | head -1 || true)
    [[ "$state" == idle ]] && break
    sleep 0.2
  done
  if [[ "$state" != idle ]]; then
    echo "slurm_cluster.sh: the node did not become idle (state '$state'); logs in $dir" >&2
    tail -5 "$dir/slurmctld.log" "$dir/slurmd.log" >&2 || true
    stop
    exit 1
  fi
  echo "export SLURM_CONF=$dir/slurm.conf"
}

case "$cmd" in
  start) start ;;
  stop) stop ;;
  *) echo "usage: slurm_cluster.sh start|stop DIR" >&2; exit 2 ;;
esac
