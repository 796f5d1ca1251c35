#!/usr/bin/env bash
# Submits a norm experiment sweep to Slurm: a job array of N shards, then a
# merge job that runs once all of them have succeeded (afterok). Prints the
# two job ids.
#
#   tools/slurm/submit.sh OUT-DIR [norm experiment options and scenarios]
#   SHARDS=12 PARTITION=batch TIME=02:00:00 tools/slurm/submit.sh results/ --seeds 10
#
# The knobs, from the environment:
SHARDS=${SHARDS:-6}          # tasks in the array: the sweep's runs are dealt round-robin over them
PARTITION=${PARTITION:-}     # "" : the cluster's default partition
TIME=${TIME:-01:00:00}       # wall-clock limit of each shard
MEM=${MEM:-2G}               # memory of each shard
CPUS=${CPUS:-1}              # cores of each shard (its runs at once)
NORM=${NORM:-}               # the norm binary; default: build/tools/norm/norm beside this script, else on PATH
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
[ $# -ge 1 ] || { sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
out=$1
shift
if [ -z "$NORM" ]; then
  if [ -x "$here/../../build/tools/norm/norm" ]; then NORM=$here/../../build/tools/norm/norm
  else NORM=$(command -v norm) || { echo "submit: no norm binary: set NORM" >&2; exit 2; }; fi
fi
NORM=$(cd "$(dirname "$NORM")" && pwd)/$(basename "$NORM")
export NORM SHARDS
mkdir -p "$out/logs"
opts=(--parsable --time="$TIME" --mem="$MEM" --cpus-per-task="$CPUS")
[ -n "$PARTITION" ] && opts+=(--partition="$PARTITION")
array=$(sbatch "${opts[@]}" --array=1-"$SHARDS" --output="$out/logs/shard-%a.out" \
          "$here/sweep.sbatch" "$out" "$@")
array=${array%%;*}
merge=$(sbatch --parsable --time=00:10:00 --mem=1G ${PARTITION:+--partition="$PARTITION"} \
          --dependency=afterok:"$array" --output="$out/logs/merge.out" "$here/merge.sbatch" "$out" "$SHARDS")
merge=${merge%%;*}
echo "submitted: shards $array (1-$SHARDS), merge $merge; results in $out/results.jsonl and $out/table.md"
