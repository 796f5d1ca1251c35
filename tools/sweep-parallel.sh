#!/usr/bin/env bash
# Runs a norm experiment sweep as N shards with GNU parallel on this
# machine's cores (or, with PARALLEL_HOSTS=host1,host2, over ssh on others
# that have the same checkout at the same path), then merges them.
#
#   tools/sweep-parallel.sh N OUT-DIR [norm experiment options and scenarios]
#
# Writes OUT-DIR/results-K-of-N.jsonl per shard, OUT-DIR/results.jsonl
# (every record, in the sweep's order) and OUT-DIR/table.md.
set -euo pipefail
[ $# -ge 2 ] || { sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
n=$1 out=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
norm=${NORM:-$here/../build/tools/norm/norm}
jobs=${JOBS:-$(nproc)}  # shards at once, one core each
mkdir -p "$out/logs"
hosts=()
[ -n "${PARALLEL_HOSTS:-}" ] && hosts=(-S "$PARALLEL_HOSTS" --workdir "$PWD")
# --halt now,fail=1: one failed shard stops the sweep (and the merge does not run)
parallel --halt now,fail=1 -j "$jobs" "${hosts[@]}" --joblog "$out/logs/parallel.log" \
  "$norm" experiment -q --no-report -j 1 --shard {}/"$n" -o "$out" "$@" '>' "$out/logs/shard-{}.out" \
  ::: $(seq 1 "$n")
shards=()
for k in $(seq 1 "$n"); do shards+=("$out/results-$k-of-$n.jsonl"); done
"$norm" experiment merge "${shards[@]}" -o "$out/results.jsonl" --format markdown > "$out/table.md"
echo "sweep-parallel: $n shards joined into $out/results.jsonl and $out/table.md"
