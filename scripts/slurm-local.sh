#!/usr/bin/env bash
# A single-node Slurm cluster on this host, for the tests of `dragon map` job arrays.
#
#   scripts/slurm-local.sh DIR [COMMAND [ARG...]]
#
# Writes DIR/slurm.conf for this host (its CPUs, proctrack/linuxproc, task/none, no
# accounting), generates a munge key and starts munged (as the munge user when run as root),
# slurmctld and slurmd, each in the foreground with its log, spool, state and pid files under
# DIR. Once `sinfo` shows the node idle it prints `ready SLURM_CONF=DIR/slurm.conf` on stdout
# and then runs COMMAND with SLURM_CONF exported, or, without one, waits until its standard
# input closes (so a test that holds the pipe decides how long the cluster lives). On exit, for
# whatever reason, it stops the three daemons again. Exit status: COMMAND's, 0 when waiting on
# stdin, 1 when the cluster did not come up (the daemons' logs are then printed on stderr).
set -euo pipefail

if [ $# -lt 1 ]; then
  echo "usage: $0 DIR [COMMAND [ARG...]]" >&2
  exit 2
fi
dir=$(mkdir -p "$1" && cd "$1" && pwd)
shift

for tool in munged mungekey slurmctld slurmd sinfo; do
  if ! PATH="$PATH:/usr/sbin:/sbin" command -v "$tool" >/dev/null; then
    echo "slurm-local: $tool not found; install the Debian packages slurm-wlm and munge" >&2
    exit 1
  fi
done
export PATH="$PATH:/usr/sbin:/sbin"

host=$(hostname -s)
cpus=$(nproc)
user=$(id -un)
rm -rf "$dir/munge" "$dir/state" "$dir/spool" "$dir/log" "$dir/run"
mkdir -p "$dir/munge" "$dir/state" "$dir/spool" "$dir/log" "$dir/run"

# Two free TCP ports for slurmctld and slurmd, so that clusters of parallel test runs and a
# system Slurm do not meet.
read -r ctld_port slurmd_port < <(python3 - <<'PY'
import socket
socks = [socket.socket() for _ in range(2)]
for s in socks:
    s.bind(("127.0.0.1", 0))
print(*(s.getsockname()[1] for s in socks))
PY
)

# munged refuses to run as root and checks that its key and directories belong to its user.
munge_user=$user
if [ "$(id -u)" -eq 0 ] && getent passwd munge >/dev/null; then
  munge_user=munge
fi
socket="$dir/munge/munge.socket.2"
mungekey --create --keyfile="$dir/munge/munge.key" >/dev/null 2>&1 ||
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
# Clients reach the socket through this directory; the key stays readable by munged only.
chmod 711 "$dir/munge"
chmod 600 "$dir/munge/munge.key"
chown -R "$munge_user" "$dir/munge"

cat >"$dir/slurm.conf" <<CONF
# Written by scripts/slurm-local.sh for a one-node cluster on $host.
ClusterName=dragon-local
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
KillWait=30
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$dir/slurm.conf"

pids=()
stop() {
  local status=$?
  trap - EXIT INT TERM
  # Jobs first: a job step outlives a stopped slurmd.
  if [ ${#pids[@]} -ge 3 ] && kill -0 "${pids[1]}" 2>/dev/null; then
    scancel --quiet --user="$user" 2>/dev/null || true
    for _ in $(seq 50); do
      [ -z "$(squeue --noheader --user="$user" 2>/dev/null)" ] && break
      sleep 0.2
    done
  fi
  # Then slurmd, slurmctld and munged, in the reverse order of their start.
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do
    kill -TERM "${pids[i]}" 2>/dev/null || true
  done
  for pid in "${pids[@]}"; do
    for _ in $(seq 100); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.1
    done
    kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
  exit "$status"
}
trap stop EXIT
trap 'exit 143' INT TERM

logs() {
  for f in "$dir"/log/*.log; do
    [ -f "$f" ] || continue
    echo "----- $f" >&2
    tail -n 40 "$f" >&2
  done
}

as_munge=()
[ "$munge_user" = "$user" ] || as_munge=(runuser -u "$munge_user" --)
"${as_munge[@]}" munged --foreground --socket="$socket" --key-file="$dir/munge/munge.key" \
  --pid-file="$dir/munge/munged.pid" --log-file="$dir/munge/munged.log" \
  --seed-file="$dir/munge/munged.seed" >"$dir/log/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 50); do
  [ -S "$socket" ] && break
  sleep 0.1
done
if [ ! -S "$socket" ]; then
  echo "slurm-local: munged did not open $socket" >&2
  cat "$dir/log/munged.out" "$dir/munge/munged.log" >&2 2>/dev/null || true
  exit 1
fi

slurmctld -D -i -f "$SLURM_CONF" >"$dir/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$host" >"$dir/log/slurmd.out" 2>&1 &
pids+=($!)

state=""
for _ in $(seq 60); do
  state=$(sinfo --noheader --nodes="$host" --format=%T 2>/dev/null || true)
  [ "$state" = "idle" ] && break
  sleep 0.5
done
if [ "$state" != "idle" ]; then
  echo "slurm-local: node $host is not idle after 30 s (sinfo: ${state:-no answer})" >&2
  logs
  exit 1
fi
echo "ready SLURM_CONF=$SLURM_CONF"

if [ $# -gt 0 ]; then
  "$@"
else
  cat >/dev/null || true
fi
