#!/usr/bin/env bash
# One shard of a norm experiment sweep: a task of a Slurm job array.
#
# tools/slurm/submit.sh submits it together with the merge job; by hand:
#   sbatch --array=1-6 tools/slurm/sweep.sbatch OUT-DIR [norm experiment options and scenarios]
# Each task runs `norm experiment --shard auto`: norm takes K and N from
# SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT (with SHARDS=N set, N is
# that and K the task id: rerun shard 4 of 6 with
#   SHARDS=6 sbatch --array=4 tools/slurm/sweep.sbatch OUT-DIR ...the same arguments...)
# and writes
# OUT-DIR/results-K-of-N.jsonl (whole, or not at all: a killed task leaves
# only results-K-of-N.jsonl.partial, which merge is never given).
#
# The knobs (sbatch's command-line options override them):
#SBATCH --job-name=norm-sweep
#SBATCH --time=01:00:00
#SBATCH --mem=2G
#SBATCH --cpus-per-task=1
#   (and, where the cluster wants one: #SBATCH --partition=NAME)
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: sbatch --array=1-N $0 OUT-DIR [norm experiment arguments]" >&2; exit 2; }
out=$1
shift
# NORM: the norm binary (submit.sh passes its absolute path); else `norm` on PATH.
shard=auto
[ -n "${SHARDS:-}" ] && shard=auto/$SHARDS
exec "${NORM:-norm}" experiment --shard "$shard" -q --no-report -j "${SLURM_CPUS_PER_TASK:-1}" -o "$out" "$@"
