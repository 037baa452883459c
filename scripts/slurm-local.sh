#!/usr/bin/env bash
# A real one-node Slurm on this machine (munge + slurmctld + slurmd on localhost), for running a
# campaign through campaign/profiles/slurm without a cluster (docs/campaign.md, "Slurm").
# Usage: scripts/slurm-local.sh start|stop|status|env
#   start   installs slurm-wlm and munge with apt-get when missing (root or sudo), writes a
#           minimal slurm.conf for this host into the state folder (one node with its real CPU
#           count and memory as `slurmd -C` reports them, partition "normal", select/cons_tres,
#           proctrack/linuxproc, no accounting, no cgroups), creates a munge key there, starts
#           munged, slurmctld and slurmd and waits until `sinfo` shows the node idle.
#   stop    scontrol shutdown, then stops munged; waits until the daemons are gone.
#   status  the daemons' pids and `sinfo`; exit 0 when the node is up, 1 otherwise.
#   env     prints `export SLURM_CONF=...` for the clients (eval "$(scripts/slurm-local.sh env)").
# State folder: $MICHI_SLURM_DIR (default /tmp/michi-slurm-$USER): slurm.conf, munge key and
# socket, pid files, logs (log/), controller state and slurmd spool. Ports: $MICHI_SLURM_PORT
# (slurmctld, default 16817) and the next one (slurmd), away from a site Slurm's 6817/6818.
# Nothing outside the state folder is touched (the system's /etc/slurm and munge are not used).
# Exit status of start: 0 up; 1 a daemon did not start (the reason and its log are printed).
set -euo pipefail
dir="${MICHI_SLURM_DIR:-/tmp/michi-slurm-${USER:-$(id -un)}}"
port="${MICHI_SLURM_PORT:-16817}"
conf="$dir/slurm.conf"
sock="$dir/munge/munge.socket"
export SLURM_CONF="$conf"

say() { echo "slurm-local: $*"; }
die() { say "$*" >&2; exit 1; }
logtail() { [ -f "$1" ] && tail -n "$2" "$1" >&2 || true; }  # logtail FILE N: to stderr
pid_alive() { [ -f "$1" ] && kill -0 "$(cat "$1")" 2>/dev/null; }
node_state() { sinfo -h -N -o '%T' 2>/dev/null | head -1; }

install_missing() {
  local missing=()
  command -v slurmctld >/dev/null && command -v slurmd >/dev/null && command -v sbatch >/dev/null \
    || missing+=(slurm-wlm)
  command -v munged >/dev/null || missing+=(munge)
  [ ${#missing[@]} -eq 0 ] && return 0
  say "installing ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" \
    || die "apt-get install ${missing[*]} failed"
}

write_conf() {
  mkdir -p "$dir"/{log,state,spool,munge}
  chmod 700 "$dir/munge"
  local host node user
  host="$(hostname -s)"
  user="$(id -un)"
  # The node as slurmd sees it: CPUs, sockets, cores, threads, RealMemory (MB).
  node="$(slurmd -C 2>/dev/null | head -1)"
  [[ "$node" == NodeName=* ]] || die "slurmd -C gave no node description: '$node'"
  node="${node#NodeName=* }"
  cat > "$conf" <<EOF
# Written by scripts/slurm-local.sh for $host: a one-node Slurm on localhost.
ClusterName=michi-local
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=$user
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$sock
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
PlugStackConfig=$dir/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
MpiDefault=none
SwitchType=switch/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
ReturnToService=2
SlurmdTimeout=60
InactiveLimit=0
MinJobAge=60
KillWait=5
NodeName=$host NodeAddr=127.0.0.1 $node State=UNKNOWN
PartitionName=normal Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
  : > "$dir/plugstack.conf"
  if [ ! -s "$dir/munge/munge.key" ]; then
    if command -v mungekey >/dev/null; then
      mungekey --create --keyfile="$dir/munge/munge.key" --force >/dev/null
    else
      dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
    fi
  fi
  chmod 400 "$dir/munge/munge.key"
}

start() {
  install_missing
  if pid_alive "$dir/slurmctld.pid" && [ "$(node_state)" = idle ]; then
    say "already running ($conf)"; return 0
  fi
  write_conf
  if ! pid_alive "$dir/munge/munged.pid"; then
    munged --force --socket="$sock" --key-file="$dir/munge/munge.key" \
      --pid-file="$dir/munge/munged.pid" --log-file="$dir/log/munged.log" \
      --seed-file="$dir/munge/munged.seed" \
      || { logtail "$dir/log/munged.log" 5; die "munged did not start"; }
  fi
  munge -n -S "$sock" | unmunge -S "$sock" >/dev/null 2>&1 || die "munge does not answer on $sock"
  pid_alive "$dir/slurmctld.pid" || slurmctld -f "$conf" \
    || { logtail "$dir/log/slurmctld.log" 5; die "slurmctld did not start"; }
  pid_alive "$dir/slurmd.pid" || slurmd -f "$conf" \
    || { logtail "$dir/log/slurmd.log" 5; die "slurmd did not start"; }
  local state=""
  for _ in $(seq 1 60); do
    state="$(node_state)"
    [ "$state" = idle ] && break
    if ! pid_alive "$dir/slurmctld.pid" || ! pid_alive "$dir/slurmd.pid"; then
      sleep 1
      pid_alive "$dir/slurmctld.pid" || { logtail "$dir/log/slurmctld.log" 8; die "slurmctld exited"; }
      pid_alive "$dir/slurmd.pid" || { logtail "$dir/log/slurmd.log" 8; die "slurmd exited"; }
    fi
    sleep 0.5
  done
  # A node left "down" or "drained" by an earlier run of the same state folder.
  if [ "$state" != idle ]; then
    scontrol update NodeName="$(hostname -s)" State=RESUME >/dev/null 2>&1 || true
    sleep 2
    state="$(node_state)"
  fi
  [ "$state" = idle ] || { logtail "$dir/log/slurmd.log" 8; die "node state '$state', not idle after 30 s"; }
  say "up: node $(hostname -s) idle; export SLURM_CONF=$conf"
}

stop() {
  if pid_alive "$dir/slurmctld.pid" || pid_alive "$dir/slurmd.pid"; then
    scontrol shutdown >/dev/null 2>&1 || true
  fi
  local f
  for _ in $(seq 1 40); do
    pid_alive "$dir/slurmctld.pid" || pid_alive "$dir/slurmd.pid" || break
    sleep 0.25
  done
  for f in "$dir/slurmd.pid" "$dir/slurmctld.pid"; do  # still there: by their own pid
    pid_alive "$f" && kill "$(cat "$f")" 2>/dev/null || true
  done
  if pid_alive "$dir/munge/munged.pid"; then
    munged --stop --socket="$sock" >/dev/null 2>&1 || kill "$(cat "$dir/munge/munged.pid")" 2>/dev/null || true
  fi
  for _ in $(seq 1 20); do
    pid_alive "$dir/munge/munged.pid" || pid_alive "$dir/slurmctld.pid" || pid_alive "$dir/slurmd.pid" || break
    sleep 0.25
  done
  say "stopped"
}

status() {
  local up=1 f
  for f in munge/munged slurmctld slurmd; do
    if pid_alive "$dir/$f.pid"; then say "$(basename "$f") running, pid $(cat "$dir/$f.pid")"
    else say "$(basename "$f") not running"; up=0; fi
  done
  [ -f "$conf" ] && sinfo 2>/dev/null || true
  [ "$up" = 1 ] && [ "$(node_state)" = idle -o "$(node_state)" = mixed -o "$(node_state)" = allocated ]
}

case "${1:-}" in
  start) start ;;
  stop) stop ;;
  status) status ;;
  env) echo "export SLURM_CONF=$conf" ;;
  *) sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'; exit 2 ;;
esac
