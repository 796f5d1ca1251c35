#!/usr/bin/env bash
# A sweep on a real Slurm cluster: brings up a one-node cluster on this
# machine (tools/slurm/test-cluster), submits a 6-shard sweep as a job array
# with its merge job (tools/slurm/submit.sh), waits for both, and checks
# that the merged records equal an unsharded run of the same sweep, record
# for record. Also: a rerun of one shard replaces only its own file, and
# merge names a shard that is missing.
#
# Usage: slurm_test.sh NORM SOURCE-DIR WORK-DIR. Exit 77 (skipped) only when
# Slurm or munge is not installed and NORM_REQUIRE_SLURM is not 1 (.ci/run
# sets it: in CI the packages are installed, so a missing one fails).
set -euo pipefail
norm=$1 src=$2 work=$3
# shellcheck source=tests/cluster_tools.sh
. "$src/tests/cluster_tools.sh"
require slurmctld slurmd munged mungekey sbatch scontrol sinfo python3
rm -rf "$work"
mkdir -p "$work"
# unix socket paths are short: the cluster lives under /tmp
cluster=$(mktemp -d /tmp/norm-slurm.XXXXXX)
trap '"$src/tools/slurm/test-cluster/cluster.sh" stop "$cluster" || true; rm -rf "$cluster"' EXIT
"$src/tools/slurm/test-cluster/cluster.sh" start "$cluster"
export SLURM_CONF=$cluster/slurm.conf

cd "$src"
sweep=(--systems baseline-slow,baseline-fast --seeds 3 --samples 200
       examples/office/scenario-3.yaml examples/office/scenario-5.yaml)
out=$work/slurm
ids=$(NORM=$norm SHARDS=6 TIME=00:10:00 MEM=500M tools/slurm/submit.sh "$out" "${sweep[@]}")
echo "$ids"
merge=$(echo "$ids" | sed -n 's/.*merge \([0-9]*\);.*/\1/p')
array=$(echo "$ids" | sed -n 's/.*shards \([0-9]*\) .*/\1/p')
[ -n "$merge" ] && [ -n "$array" ] || { echo "FAIL: no job ids in: $ids"; exit 1; }

state() { scontrol show job "$1" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | sort -u | tr '\n' ' '; }
for _ in $(seq 300); do
  s=$(state "$merge")
  case $s in
    "COMPLETED ") break ;;
    *FAILED*|*CANCELLED*|*TIMEOUT*|*DEPENDENCY*) break ;;
  esac
  sleep 1
done
echo "array job $array: $(state "$array")"
echo "merge job $merge: $(state "$merge")"
if [ "$(state "$merge")" != "COMPLETED " ]; then
  echo "FAIL: the merge job did not complete"
  tail -n 30 "$out"/logs/*.out "$cluster"/log/*.log || true
  exit 1
fi
for k in $(seq 1 6); do
  [ -s "$out/results-$k-of-6.jsonl" ] || { echo "FAIL: no results-$k-of-6.jsonl"; exit 1; }
  grep -q "shard $k/6 from the Slurm job array" "$out/logs/shard-$k.out" ||
    { echo "FAIL: shard $k did not take its shard from the array"; cat "$out/logs/shard-$k.out"; exit 1; }
done
if ls "$out"/*.partial "$out"/*.tmp 2>/dev/null; then echo "FAIL: partial files left"; exit 1; fi

# The same sweep, unsharded, on this machine.
"$norm" experiment -q --no-report "${sweep[@]}" -o "$work/whole" > /dev/null
python3 "$src/tests/same_records.py" "$out/results.jsonl" "$work/whole/results.jsonl"
grep -q "office-5 | baseline-fast" "$out/table.md" || { echo "FAIL: no table"; exit 1; }

# A rerun of shard 4 (as its array task) replaces only its file.
before=$(md5sum "$out"/results-{1,2,3,5,6}-of-6.jsonl)
rerun=$(NORM=$norm SHARDS=6 sbatch --parsable --array=4 --output="$out/logs/rerun-%a.out" \
        tools/slurm/sweep.sbatch "$out" "${sweep[@]}")
for _ in $(seq 120); do [ "$(state "$rerun")" = "COMPLETED " ] && break; sleep 1; done
[ "$(state "$rerun")" = "COMPLETED " ] || { echo "FAIL: the rerun of shard 4: $(state "$rerun")"; cat "$out"/logs/rerun-4.out; exit 1; }
[ "$before" = "$(md5sum "$out"/results-{1,2,3,5,6}-of-6.jsonl)" ] || { echo "FAIL: the rerun touched other shards"; exit 1; }
grep -q "shard 4/6 from the Slurm job array" "$out/logs/rerun-4.out" || { echo "FAIL: the rerun was not shard 4/6"; cat "$out/logs/rerun-4.out"; exit 1; }
[ "$out/results-4-of-6.jsonl" -nt "$out/results-3-of-6.jsonl" ] || { echo "FAIL: results-4-of-6.jsonl was not rewritten"; exit 1; }
if ls "$out"/results.jsonl.partial "$out"/results-4-of-6.jsonl.* 2>/dev/null; then echo "FAIL: stray files"; exit 1; fi
"$norm" experiment merge "$out"/results-*-of-6.jsonl -o "$work/again.jsonl" > /dev/null
python3 "$src/tests/same_records.py" "$work/again.jsonl" "$work/whole/results.jsonl"

# Merge names a missing shard.
rm "$out/results-2-of-6.jsonl"
if msg=$("$norm" experiment merge "$out"/results-*-of-6.jsonl 2>&1); then echo "FAIL: merge took 5 of 6 shards"; exit 1; fi
echo "$msg" | grep -q "shard 2 of 6 is missing" || { echo "FAIL: merge said: $msg"; exit 1; }
echo "PASS: a 6-shard job array and its merge on Slurm equal the unsharded sweep"
