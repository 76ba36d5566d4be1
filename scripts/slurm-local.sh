#!/usr/bin/env bash
# A single-node Slurm cluster on this machine for `bipednav sweep --slurm` and its test (label
# slurm): Debian 12's slurm-wlm and munge, run as root.
#   bash scripts/slurm-local.sh up      munge key (generated if missing), /etc/slurm/slurm.conf
#                                       (ours, marked; a foreign one is never touched), munged,
#                                       slurmctld and slurmd on localhost; waits until the node is idle
#   bash scripts/slurm-local.sh down    stops the daemons this script started (by their pid files),
#                                       removes our slurm.conf and the state folder
#   bash scripts/slurm-local.sh status  exit 0 when the cluster answers
# The node offers every core (ProctrackType=proctrack/linuxproc, TaskPlugin=task/none: no cgroups
# needed, so it runs in containers) in one partition, `local`, the default.
# State, logs and pid files: $BIPEDNAV_SLURM_STATE (default /var/lib/bipednav-slurm).
set -euo pipefail

STATE=${BIPEDNAV_SLURM_STATE:-/var/lib/bipednav-slurm}
CONF=/etc/slurm/slurm.conf
MARK="# Written by bipednav scripts/slurm-local.sh"
MUNGE_KEY=/etc/munge/munge.key

die() { echo "slurm-local: $*" >&2; exit 1; }

need_root() {
  [ "$(id -u)" -eq 0 ] || die "run as root (the daemons and /etc/slurm need it)"
  for p in slurmctld slurmd munged sinfo scontrol; do
    command -v "$p" >/dev/null || die "$p is missing: bash scripts/install-deps.sh installs slurm-wlm and munge"
  done
}

answering() { timeout 5 scontrol ping 2>/dev/null | grep -q "is UP"; }

# Starts a daemon unless its pid file names a live process.
start() {  # name pidfile command...
  local name=$1 pidfile=$2
  shift 2
  if [ -f "$pidfile" ] && kill -0 "$(cat "$pidfile")" 2>/dev/null; then return; fi
  "$@" || die "$name did not start (log in $STATE/$name.log)"
}

stop() {  # name pidfile
  local pidfile=$2 pid
  [ -f "$pidfile" ] || return 0
  pid=$(cat "$pidfile")
  if kill -0 "$pid" 2>/dev/null; then
    kill "$pid"
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -0 "$pid" 2>/dev/null && kill -9 "$pid"
  fi
  rm -f "$pidfile"
}

write_conf() {
  local host cpus
  host=$(hostname -s)
  cpus=$(nproc)
  if [ -f "$CONF" ] && ! grep -qF "$MARK" "$CONF"; then
    die "$CONF exists and is not ours; not touching it"
  fi
  mkdir -p /etc/slurm "$STATE/ctld" "$STATE/d"
  cat > "$CONF.tmp" <<CONF
$MARK (single-node test cluster); \`down\` removes it.
ClusterName=bipednav-local
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MinJobAge=600
SlurmctldPort=6817
SlurmdPort=6818
StateSaveLocation=$STATE/ctld
SlurmdSpoolDir=$STATE/d
SlurmctldPidFile=$STATE/slurmctld.pid
SlurmdPidFile=$STATE/slurmd.pid
SlurmctldLogFile=$STATE/slurmctld.log
SlurmdLogFile=$STATE/slurmd.log
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  mv "$CONF.tmp" "$CONF"
}

up() {
  need_root
  if answering; then
    echo "slurm-local: a cluster already answers"
  else
    write_conf
    if [ ! -s "$MUNGE_KEY" ]; then
      mkdir -p /etc/munge
      mungekey --create --keyfile="$MUNGE_KEY" --force
    fi
    chown munge:munge "$MUNGE_KEY" && chmod 0400 "$MUNGE_KEY"
    mkdir -p /run/munge /var/log/munge /var/lib/munge && chown munge:munge /run/munge /var/log/munge /var/lib/munge
    if ! munge -n </dev/null >/dev/null 2>&1; then
      runuser -u munge -- munged --pid-file=/run/munge/munged.pid || die "munged did not start"
      cp /run/munge/munged.pid "$STATE/munged.pid"
    fi
    start slurmctld "$STATE/slurmctld.pid" slurmctld -i
    start slurmd "$STATE/slurmd.pid" slurmd
  fi
  for _ in $(seq 60); do
    state=$(sinfo -h -o %T 2>/dev/null | head -1 || true)
    case "$state" in
      idle*|mixed*|allocated*) echo "slurm-local: up: node $(hostname -s), $(nproc) CPUs, partition local ($state)"; return 0 ;;
      down*|drain*) scontrol update nodename="$(hostname -s)" state=resume >/dev/null 2>&1 || true ;;
    esac
    sleep 0.5
  done
  die "the node did not become idle (logs in $STATE)"
}

down() {
  need_root
  stop slurmd "$STATE/slurmd.pid"
  stop slurmctld "$STATE/slurmctld.pid"
  stop munged "$STATE/munged.pid"
  if [ -f "$CONF" ] && grep -qF "$MARK" "$CONF"; then rm -f "$CONF"; fi
  rm -rf "$STATE"
  echo "slurm-local: down"
}

case "${1:-}" in
  up) up ;;
  down) down ;;
  status) answering ;;
  *) echo "usage: $0 up|down|status" >&2; exit 2 ;;
esac
