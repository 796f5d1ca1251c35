#!/usr/bin/env bash
# Prints how the preference analysis grows with the norm base: generated
# bases of 25..800 operators (8 enum and 6 numeric attributes, 10
# conditions each), `norm check --stats` on each, at most LIMIT seconds each.
# (The default budget, 2,000,000 steps, stops the 800-operator analysis
# about a third of the way: give BUDGET=10000000 to see it whole.)
# Usage: tools/analysis-scaling.sh [LIMIT=60] [BUDGET=2000000]
set -uo pipefail
cd "$(dirname "$0")/.."
limit=${1:-60}
budget=${2:-2000000}
dir=$(mktemp -d)
printf '| operators | mode | regions | searches | steps | analysis (ms) | within the budget |\n|---:|---|---:|---:|---:|---:|---|\n'
for n in 25 50 100 200 400 800; do
  build/bench/norm_gen_base "$n" 10 > "$dir/b$n.norm"
  out=$(timeout "$limit" build/tools/norm/norm check --stats --analysis-budget "$budget" "$dir/b$n.norm" 2>&1)
  line=$(echo "$out" | grep 'analysis:')
  complete=yes
  echo "$out" | grep -q 'stopped after' && complete="no: budget spent"
  if [ -z "$line" ]; then
    printf '| %d | | | more than %d s |\n' "$n" "$limit"
    continue
  fi
  echo "$line" | sed -E "s/.*analysis: ([0-9]+) operators, ([0-9]+) regions, ([0-9]+) searches, ([0-9]+) steps( \(and [0-9]+ of the chatter lint\))?, ([0-9.]+) ms, ([a-z]+)/| \1 | \7 | \2 | \3 | \4 | \6 | $complete |/"
done
rm -rf "$dir"
