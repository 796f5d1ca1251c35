#!/usr/bin/env bash
# A sweep with GNU parallel on the local cores (tools/sweep-parallel.sh):
# 6 shards, merged, must equal an unsharded run of the same sweep record
# for record. And a shard killed mid-run leaves no results file under its
# name, only complete lines in its .partial, so merge names it missing.
#
# Usage: parallel_test.sh NORM SOURCE-DIR WORK-DIR. Exit 77 (skipped) only
# when GNU parallel is not installed and NORM_REQUIRE_SLURM is not 1.
set -euo pipefail
norm=$1 src=$2 work=$3
# shellcheck source=tests/cluster_tools.sh
. "$src/tests/cluster_tools.sh"
require parallel python3
rm -rf "$work"
mkdir -p "$work"
cd "$src"
sweep=(--systems baseline-slow,norms --seeds 3 --samples 200
       examples/office/scenario-3.yaml examples/office/scenario-5.yaml)
NORM=$norm JOBS=2 tools/sweep-parallel.sh 6 "$work/parallel" "${sweep[@]}"
"$norm" experiment -q --no-report "${sweep[@]}" -o "$work/whole" > /dev/null
python3 tests/same_records.py "$work/parallel/results.jsonl" "$work/whole/results.jsonl"

# Kill shard 1 of 2 of a longer sweep once it has finished a run.
long=(--systems baseline-slow,baseline-fast,norms --seeds 4 examples/office/scenario-1.yaml)
"$norm" experiment -q --no-report -j 1 "${long[@]}" --shard 1/2 -o "$work/killed" > /dev/null 2>&1 &
pid=$!
for _ in $(seq 600); do
  [ -s "$work/killed/results-1-of-2.jsonl.partial" ] && break
  sleep 0.1
done
kill -9 "$pid"
wait "$pid" 2>/dev/null || true
[ -s "$work/killed/results-1-of-2.jsonl.partial" ] || { echo "FAIL: no run finished before the kill"; exit 1; }
[ ! -e "$work/killed/results-1-of-2.jsonl" ] || { echo "FAIL: a killed shard left results-1-of-2.jsonl"; exit 1; }
python3 -c '
import json, sys
lines = open(sys.argv[1]).read().split("\n")
assert lines[-1] == "", "the last line is not whole"
for l in lines[:-1]:
    r = json.loads(l)
    assert r["sweep"]["shard"] == 1 and "metrics" in r
print(f"partial: {len(lines) - 1} whole records")' "$work/killed/results-1-of-2.jsonl.partial"
"$norm" experiment -q --no-report -j 2 "${long[@]}" --shard 2/2 -o "$work/killed" > /dev/null 2>&1
if msg=$("$norm" experiment merge "$work/killed/results-2-of-2.jsonl" 2>&1); then echo "FAIL: merge took half a sweep"; exit 1; fi
echo "$msg" | grep -q "shard 1 of 2 is missing" || { echo "FAIL: merge said: $msg"; exit 1; }
echo "PASS: 6 shards under GNU parallel equal the unsharded sweep; a killed shard is missing, not half there"
