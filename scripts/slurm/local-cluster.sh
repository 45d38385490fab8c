#!/usr/bin/env bash
# A single-node Slurm on this machine (munged + slurmctld + slurmd on localhost), so that the
# sweep's job-array recipe (submit-sweep.sh) runs for real without a cluster. Needs root and
# the packages slurm-wlm and munge (scripts/install-deps.sh). Everything it makes lives in one
# folder; the system's /etc/slurm is not touched.
#   scripts/slurm/local-cluster.sh start     prints the line to export SLURM_CONF
#   scripts/slurm/local-cluster.sh stop
# Environment: PUSHSIM_SLURM_DIR (default /tmp/pushsim-slurm) holds the config, the state,
# the logs and the munge socket.
set -euo pipefail
dir=${PUSHSIM_SLURM_DIR:-/tmp/pushsim-slurm}
cmd=${1:-}

if [ "$(id -u)" -ne 0 ]; then
  echo "local-cluster: needs root (slurmd runs jobs as their users, munged and slurmctld own their files)" >&2
  exit 2
fi
for tool in munged slurmctld slurmd sinfo; do
  command -v "$tool" >/dev/null || { echo "local-cluster: $tool is missing; run scripts/install-deps.sh" >&2; exit 2; }
done

stop_daemon() {  # by the pid file each daemon wrote, never by name
  local pidfile=$1
  if [ -f "$pidfile" ]; then
    local pid
    pid=$(cat "$pidfile")
    if kill -0 "$pid" 2>/dev/null; then
      kill "$pid"
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    fi
    rm -f "$pidfile"
  fi
}

case "$cmd" in
  start)
    mkdir -p "$dir"/{state,spool,munge}
    host=$(hostname -s)
    cpus=$(nproc)
    # munged wants its socket folder its own, searchable by all, writable by none else
    chown munge:munge "$dir/munge"
    chmod 0755 "$dir/munge"
    if [ ! -f "$dir/munge/munge.key" ]; then
      runuser -u munge -- mungekey --create --keyfile="$dir/munge/munge.key"
    fi
    cat >"$dir/slurm.conf" <<CONF
# written by scripts/slurm/local-cluster.sh: one node, $host, with its $cpus CPUs
ClusterName=pushsim
SlurmctldHost=$host
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
# no cgroups in a container: processes are tracked by their parent, tasks are not bound
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
    runuser -u munge -- munged --socket="$dir/munge/munge.socket" --key-file="$dir/munge/munge.key" \
      --pid-file="$dir/munge/munged.pid" --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed"
    export SLURM_CONF="$dir/slurm.conf"
    slurmctld -f "$SLURM_CONF"
    slurmd -f "$SLURM_CONF"
    # the node reports in within seconds
    for _ in $(seq 100); do
      state=$(sinfo -h -N -o '%T' 2>/dev/null | head -1 || true)
      [ "$state" = idle ] && break
      sleep 0.2
    done
    if [ "${state:-}" != idle ]; then
      echo "local-cluster: the node is '${state:-unknown}', not idle; see $dir/slurmctld.log and $dir/slurmd.log" >&2
      exit 1
    fi
    echo "export SLURM_CONF=$dir/slurm.conf"
    ;;
  stop)
    stop_daemon "$dir/slurmd.pid"
    stop_daemon "$dir/slurmctld.pid"
    stop_daemon "$dir/munge/munged.pid"
    ;;
  *)
    echo "usage: $0 start|stop" >&2
    exit 2
    ;;
esac
