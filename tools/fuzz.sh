#!/usr/bin/env bash
# Fuzzes the front end (and, through it, lowering and the runtime) with
# libFuzzer for a bounded time; TARGET=normc fuzzes the .normc reader,
# TARGET=scenario the scenario readers (YAML and pedsim XML) and the crowd,
# TARGET=json the JSON readers of frames and run records, TARGET=pgm the
# map reader's PGM parser.
# Usage: [TARGET=front_end|normc|scenario|json|pgm] tools/fuzz.sh [SECONDS=60] [BUILD_DIR=build-fuzz] [RUNS] [MIN_RUNS]
# With RUNS, the run is reproducible: a fixed seed and that many inputs (the
# test suite does this, so CI does not depend on luck); SECONDS is a bound,
# and the run fails when it executed fewer than MIN_RUNS inputs (default:
# RUNS, so a run the time bound cut short fails instead of passing quietly).
# Seeds: every golden test input, the shipped norms and the stdlib. Each run
# starts from a fresh corpus (BUILD_DIR/corpus-TARGET, emptied first; pass
# KEEP_CORPUS=1 to let it grow across runs) and an emptied
# BUILD_DIR/artifacts-TARGET. It fails when libFuzzer fails (a crash, leak,
# timeout or out-of-memory, written to the artifacts) or exits non-zero.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
dir=${2:-build-fuzz}
runs=${3:-}
extra=()
[ -n "$runs" ] && extra=(-seed=1 -runs="$runs")
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14 \
  -DNORM_FUZZ=ON -DNORM_BUILD_TESTS=OFF -DNORM_BUILD_BENCH=OFF -DNORM_BUILD_PYTHON=OFF -DNORM_BUILD_EXAMPLES=OFF >/dev/null
target=${TARGET:-front_end}
cmake --build "$dir" --target "norm_${target}_fuzz"
[ "${KEEP_CORPUS:-0}" = 1 ] || rm -rf "$dir/corpus-$target"
rm -rf "$dir/seeds-$target" "$dir/artifacts-$target"
mkdir -p "$dir/corpus-$target" "$dir/seeds-$target" "$dir/artifacts-$target"
i=0
if [ "$target" = normc ]; then
  # seeds: the shipped norms and golden inputs, compiled by a normal build
  # of norm (build/, as tools/build.sh makes it, or one made here)
  tool=build/tools/norm/norm
  if [ ! -x "$tool" ]; then
    cmake -S . -B "$dir-tool" -G Ninja -DNORM_BUILD_TESTS=OFF -DNORM_BUILD_BENCH=OFF -DNORM_BUILD_PYTHON=OFF >/dev/null
    cmake --build "$dir-tool" --target norm >/dev/null
    tool="$dir-tool/tools/norm/norm"
  fi
  for f in norms/*.norm tests/golden/rete-*/input.norm; do
    "$tool" build "$f" -o "$dir/seeds-$target/seed-$i.normc" >/dev/null 2>&1 && i=$((i + 1))
  done
elif [ "$target" = scenario ]; then
  for f in examples/office/*.yaml examples/pedsim/*.xml tests/golden/scenario-*/input.yaml tests/golden/pedsim-*/input.xml; do
    [ -f "$f" ] && cp "$f" "$dir/seeds-$target/seed-$i" && i=$((i + 1))
  done
elif [ "$target" = json ]; then
  # one line a seed: the golden tests' perception frames and run records
  for f in tests/golden/run-*/*.jsonl tests/golden/experiment-merge*/*.jsonl; do
    [ -f "$f" ] || continue
    while IFS= read -r line; do
      [ -n "$line" ] && printf '%s' "$line" > "$dir/seeds-$target/seed-$i" && i=$((i + 1))
    done < "$f"
  done
elif [ "$target" = pgm ]; then
  printf 'P5\n4 3\n255\n\0\377\0\377\377\0\377\0\0\0\377\377' > "$dir/seeds-$target/seed-0"
  printf 'P2\n# a comment\n3 2\n255\n0 255 0\n255 0 255\n' > "$dir/seeds-$target/seed-1"
  printf 'P5\n2 2\n1\n\0\1\1\0' > "$dir/seeds-$target/seed-2"
else
  for f in tests/golden/*/input.norm tests/golden/*/*/*.norm norms/*.norm stdlib/std/*.norm; do
    [ -f "$f" ] && cp "$f" "$dir/seeds-$target/seed-$i.norm" && i=$((i + 1))
  done
fi
cd "$dir"
log="fuzz-$target.log"
status=0
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  "./fuzz/norm_${target}_fuzz" "corpus-$target" "seeds-$target" -max_total_time="$seconds" -timeout=10 \
  -rss_limit_mb=2048 -max_len=65536 -artifact_prefix="artifacts-$target/" -print_final_stats=1 "${extra[@]}" \
  >"$log" 2>&1 || status=$?
grep -E "^#[0-9]+ *(INITED|DONE)|stat::|ERROR|SUMMARY|Test unit written|deadly" "$log" || true
# libFuzzer writes crash-*, leak-*, timeout-* or oom-* files for each failure.
if ls "artifacts-$target"/* >/dev/null 2>&1; then
  echo "fuzz: failures found in $dir/artifacts-$target:" >&2
  ls "artifacts-$target" >&2
  exit 1
fi
if [ "$status" -ne 0 ]; then
  echo "fuzz: the fuzzer exited with status $status (log: $dir/$log)" >&2
  tail -20 "$log" >&2
  exit 1
fi
executed=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
min=${4:-$runs}
if [ -z "$executed" ]; then
  echo "fuzz: no final statistics in $dir/$log" >&2
  exit 1
fi
if [ -n "$min" ] && [ "$executed" -lt "$min" ]; then
  echo "fuzz: only $executed inputs executed, fewer than the $min required (raise SECONDS?)" >&2
  exit 1
fi
echo "fuzz: $target: no crash, leak or hang in $executed inputs (${runs:-unbounded} runs, at most ${seconds}s)"
