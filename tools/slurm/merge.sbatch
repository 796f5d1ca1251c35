#!/usr/bin/env bash
# Joins the shards of a sweep once every task of its array has succeeded
# (tools/slurm/submit.sh queues it with --dependency=afterok:ARRAY-JOB):
#   sbatch --dependency=afterok:JOBID tools/slurm/merge.sbatch OUT-DIR N
# Writes OUT-DIR/results.jsonl (every record, in the sweep's order) and
# OUT-DIR/table.md; merge refuses shards of different builds, norm bases,
# scenarios or settings and names any shard that is missing.
#SBATCH --job-name=norm-merge
#SBATCH --time=00:10:00
#SBATCH --mem=1G
#SBATCH --cpus-per-task=1
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: sbatch $0 OUT-DIR N" >&2; exit 2; }
out=$1 n=$2
shopt -s nullglob
shards=("$out"/results-*-of-"$n".jsonl)
[ ${#shards[@]} -gt 0 ] || { echo "merge: no $out/results-*-of-$n.jsonl" >&2; exit 1; }
"${NORM:-norm}" experiment merge "${shards[@]}" -o "$out/results.jsonl" --format markdown > "$out/table.md"
echo "merge: ${#shards[@]} shards joined into $out/results.jsonl and $out/table.md"
