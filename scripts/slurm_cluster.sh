#!/usr/bin/env bash
# A private single-node Slurm cluster for tests and trials, without systemd:
# its own munged (own socket and key), slurmctld and `slurmd -N localhost`, all
# state under one folder. Stops only the daemons it started, by their PIDs.
#
#   scripts/slurm_cluster.sh start DIR   start; prints `export SLURM_CONF=...`
#   scripts/slurm_cluster.sh stop DIR    stop the daemons DIR's pid files name
#
# Needs root (slurmd runs jobs as their user), slurm-wlm and munge
# (scripts/setup.sh installs both). Ports: FLYPATH_SLURM_PORT (default 6817)
# for slurmctld and the next one for slurmd. Exits 77 when Slurm or munge is
# not installed, 1 when the cluster does not come up (the logs are in DIR).
set -euo pipefail

action=${1:-}
dir=${2:-}
[ -n "$action" ] && [ -n "$dir" ] || { echo "usage: $0 start|stop DIR" >&2; exit 2; }

pid_of() { [ -s "$1" ] && cat "$1" || true; }

# Stops one daemon we started: SIGTERM to the pid in its file, then up to 10 s
# for it to exit (slurmd and slurmctld take about 2 s), then SIGKILL.
stop_daemon() {  # PIDFILE NAME
  local pid
  pid=$(pid_of "$1")
  [ -n "$pid" ] || return 0
  # Only if that pid is still the daemon we started (pids are reused).
  if [ -r "/proc/$pid/comm" ] && [ "$(cat "/proc/$pid/comm")" = "$2" ]; then
    kill -TERM "$pid" 2>/dev/null || true
    for _ in $(seq 1 100); do
      [ -d "/proc/$pid" ] || break
      sleep 0.1
    done
    if [ -d "/proc/$pid" ]; then kill -KILL "$pid" 2>/dev/null || true; fi
  fi
  rm -f "$1"
}

stop_all() {
  stop_daemon "$dir/slurmd.pid" slurmd
  stop_daemon "$dir/slurmctld.pid" slurmctld
  stop_daemon "$dir/munged.pid" munged
}

if [ "$action" = stop ]; then
  [ -d "$dir" ] || exit 0
  stop_all
  exit 0
fi
[ "$action" = start ] || { echo "usage: $0 start|stop DIR" >&2; exit 2; }

for program in munged munge slurmctld slurmd sbatch scontrol; do
  command -v "$program" >/dev/null || { echo "SKIPPED: $program is not installed (scripts/setup.sh installs slurm-wlm and munge)"; exit 77; }
done
[ "$(id -u)" -eq 0 ] || { echo "$0: must run as root (slurmd)" >&2; exit 1; }

port=${FLYPATH_SLURM_PORT:-6817}
# Daemons an earlier start in DIR left running (a test killed on the spot)
# hold the ports: stop them by their pid files before those are removed.
[ -d "$dir" ] && stop_all
# A daemon of another cluster (another DIR) on these ports would answer in this
# one's place, with another munge key: sinfo then waits on it for minutes.
if command -v ss >/dev/null; then
  held=$(ss -Hltnp "( sport = :$port or sport = :$((port + 1)) )" 2>/dev/null || true)
  [ -z "$held" ] || { echo "$0: ports $port-$((port + 1)) are in use (FLYPATH_SLURM_PORT picks others): $held" >&2; exit 1; }
fi
rm -rf "$dir"
mkdir -p "$dir/munge" "$dir/ctld" "$dir/spool" "$dir/logs"
dir=$(cd "$dir" && pwd)
trap 'status=$?; if [ $status -ne 0 ]; then stop_all; fi' EXIT

# munged with a key and socket of its own, so that a system munged (or none)
# does not matter. It refuses a key or folder others may write.
munge_key=$dir/munge/munge.key
dd if=/dev/urandom of="$munge_key" bs=1024 count=1 status=none
chmod 700 "$dir/munge"
chmod 400 "$munge_key"
socket=$dir/munge/munge.socket
munged --key-file="$munge_key" --socket="$socket" --pid-file="$dir/munged.pid" \
  --log-file="$dir/logs/munged.log" --seed-file="$dir/munge/munged.seed" --force
for _ in $(seq 1 50); do
  munge -n -S "$socket" 2>/dev/null | unmunge -S "$socket" >/dev/null 2>&1 && break
  sleep 0.1
done
munge -n -S "$socket" | unmunge -S "$socket" >/dev/null || { echo "$0: munged does not answer" >&2; exit 1; }

# The node as slurmd sees it (CPUs, sockets, cores, memory), named localhost:
# this host need not be, hence NodeAddr.
node=$(slurmd -C | head -n 1 | sed -e 's/^NodeName=[^ ]* //')
host=$(hostname -s)
cat >"$dir/slurm.conf" <<CONF
ClusterName=flypath
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$dir/ctld
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/logs/slurmctld.log
SlurmdLogFile=$dir/logs/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
SlurmdTimeout=30
InactiveLimit=0
KillWait=5
NodeName=localhost NodeAddr=127.0.0.1 $node State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$dir/slurm.conf

# -i: ignore state left by an earlier cluster in DIR (there is none: removed above).
slurmctld -i
slurmd -N localhost
for _ in $(seq 1 100); do
  state=$(timeout 5 sinfo -h -n localhost -o %T 2>/dev/null || true)
  case "$state" in idle*|mix*|alloc*) break ;; esac
  sleep 0.1
done
case "$state" in
  idle*|mix*|alloc*) ;;
  *) echo "$0: the node did not come up (state '$state'); logs in $dir/logs" >&2; exit 1 ;;
esac
echo "export SLURM_CONF=$SLURM_CONF"
