#!/usr/bin/env bash
# Bad input against undefined behaviour: builds `norm` with the fuzz
# build's instrumentation (clang 14; AddressSanitizer, UndefinedBehavior-
# Sanitizer with float-cast-overflow, every report fatal) and runs every
# golden case that expects a failure (the bad-input ones) and the readers'
# worst cases (tests/limits_test.py, without the memory cap, which ASan's
# shadow memory cannot live under). Fails when a case's output differs
# from its expected one or when any sanitizer reported anything.
# Usage: tools/sanitize.sh [BUILD_DIR=build-fuzz]
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build-fuzz}
case $dir in /*) ;; *) dir=$PWD/$dir ;; esac  # ctest gives an absolute one
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14 \
  -DNORM_FUZZ=ON -DNORM_BUILD_TESTS=OFF -DNORM_BUILD_BENCH=OFF -DNORM_BUILD_PYTHON=OFF -DNORM_BUILD_EXAMPLES=OFF >/dev/null
cmake --build "$dir" --target norm
norm=$dir/tools/norm/norm
logs=$dir/sanitize-logs
rm -rf "$logs"
mkdir -p "$logs"
# reports go to files as well as to stderr, so that none can be missed
export ASAN_OPTIONS="detect_leaks=1:log_path=$logs/asan"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:log_path=$logs/ubsan"
cases=0 failed=0
for d in tests/golden/*/; do
  grep -q '^exit: [1-9]' "$d/expected" || continue
  cases=$((cases + 1))
  if ! cmake -DNORM="$norm" -DDIR="$PWD/$d" -P tests/golden_case.cmake > "$logs/case.out" 2>&1; then
    failed=$((failed + 1))
    echo "sanitize: golden case $(basename "$d") failed:" >&2
    head -40 "$logs/case.out" >&2
  fi
done
NORM_LIMITS_NO_CAP=1 python3 tests/limits_test.py "$norm" "$PWD" "$dir/limits-test" > "$logs/limits.out" 2>&1 ||
  { failed=$((failed + 1)); echo "sanitize: the readers' worst cases failed:" >&2; grep FAIL "$logs/limits.out" >&2; }
if ls "$logs"/asan* "$logs"/ubsan* > /dev/null 2>&1; then
  echo "sanitize: sanitizer reports:" >&2
  head -60 "$logs"/asan* "$logs"/ubsan* 2>/dev/null >&2
  exit 1
fi
[ "$failed" -eq 0 ] || { echo "sanitize: $failed of $cases golden bad-input cases (or the limits) failed" >&2; exit 1; }
echo "sanitize: $cases golden bad-input cases and $(grep -c '^ok' "$logs/limits.out") worst-case inputs: no sanitizer report"
