#!/usr/bin/env bash
# Starts or stops a one-node Slurm cluster (munged, slurmctld, slurmd) on
# localhost, everything under DIR, configured from slurm.conf.in beside this
# script. For tests: it needs slurm-wlm and munge (tools/install-deps.sh).
#
#   tools/slurm/test-cluster/cluster.sh start DIR   # then: export SLURM_CONF=DIR/slurm.conf
#   tools/slurm/test-cluster/cluster.sh stop DIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
cmd=${1:-} dir=${2:-}
[ -n "$cmd" ] && [ -n "$dir" ] || { sed -n '2,8p' "$0" >&2; exit 2; }
export SLURM_CONF=$dir/slurm.conf

free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }

start() {
  mkdir -p "$dir"/{munge,state,spool,log}
  chmod 755 "$dir" "$dir/munge"
  mungekey --create --keyfile="$dir/munge/munge.key" --force
  munged --force --socket="$dir/munge/munge.socket" --key-file="$dir/munge/munge.key" \
    --pid-file="$dir/munge/munged.pid" --seed-file="$dir/munge/munged.seed" --log-file="$dir/log/munged.log"
  local host cpus mem ctld slurmd
  host=$(hostname -s)
  cpus=$(nproc)
  # what the node may hand out: half its memory, in MB
  mem=$(awk '/MemTotal/ {print int($2 / 2048)}' /proc/meminfo)
  ctld=$(free_port)
  slurmd=$(free_port)
  while [ "$slurmd" = "$ctld" ]; do slurmd=$(free_port); done
  sed -e "s|@DIR@|$dir|g" -e "s|@HOST@|$host|g" -e "s|@CPUS@|$cpus|g" -e "s|@MEMORY@|$mem|g" \
      -e "s|@CTLD_PORT@|$ctld|g" -e "s|@SLURMD_PORT@|$slurmd|g" -e "s|@USER@|$(id -un)|g" \
      "$here/slurm.conf.in" > "$dir/slurm.conf"
  slurmctld -c
  slurmd
  # up when the node is idle
  for _ in $(seq 60); do
    if sinfo -h -o '%T' 2>/dev/null | grep -qx idle; then echo "cluster: up ($host, $cpus cpus, ports $ctld/$slurmd)"; return 0; fi
    sleep 0.5
  done
  echo "cluster: the node did not come up; logs in $dir/log" >&2
  tail -n 20 "$dir"/log/*.log >&2 || true
  return 1
}

stop() {
  [ -f "$dir/slurm.conf" ] && scontrol shutdown >/dev/null 2>&1 || true
  for _ in $(seq 20); do
    alive=0
    for p in "$dir/slurmctld.pid" "$dir/slurmd.pid"; do
      [ -f "$p" ] && kill -0 "$(cat "$p")" 2>/dev/null && alive=1
    done
    [ $alive = 0 ] && break
    sleep 0.5
  done
  for p in "$dir/slurmctld.pid" "$dir/slurmd.pid" "$dir/munge/munged.pid"; do
    [ -f "$p" ] && kill "$(cat "$p")" 2>/dev/null || true
  done
  echo "cluster: stopped"
}

case $cmd in
  start) start ;;
  stop) stop ;;
  *) echo "cluster.sh: start or stop, not $cmd" >&2; exit 2 ;;
esac
