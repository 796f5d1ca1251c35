#!/usr/bin/env bash
# Prints how the preference analysis grows with the norm base: generated
# bases of 25..400 operators (8 enum and 6 numeric attributes, 10
# conditions each), `norm check --stats` on each, at most LIMIT seconds each.
# Usage: tools/analysis-scaling.sh [LIMIT=60]
set -uo pipefail
cd "$(dirname "$0")/.."
limit=${1:-60}
dir=$(mktemp -d)
printf '| operators | regions | searches | analysis (ms) |\n|---:|---:|---:|---:|\n'
for n in 25 50 100 200 400; do
  build/bench/norm_gen_base "$n" 10 > "$dir/b$n.norm"
  line=$(timeout "$limit" build/tools/norm/norm check --stats "$dir/b$n.norm" 2>&1 | grep 'analysis:')
  if [ -z "$line" ]; then
    printf '| %d | | | more than %d s |\n' "$n" "$limit"
    continue
  fi
  echo "$line" | sed -E 's/.*analysis: ([0-9]+) operators, ([0-9]+) regions, ([0-9]+) searches, ([0-9.]+) ms/| \1 | \2 | \3 | \4 |/'
done
rm -rf "$dir"
