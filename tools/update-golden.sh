#!/usr/bin/env bash
# Regenerates the expected output of golden cases from the tool itself.
# Usage: tools/update-golden.sh [CASE...]   (all cases when none given)
# Review `git diff tests/golden` before committing: never edit by hand.
set -euo pipefail
cd "$(dirname "$0")/.."
norm=build/tools/norm/norm
cases=("$@")
[ ${#cases[@]} -eq 0 ] && cases=($(ls tests/golden))
for c in "${cases[@]}"; do
  cmake -DNORM="$PWD/$norm" -DDIR="$PWD/tests/golden/$c" -DUPDATE=1 -P tests/golden_case.cmake
done
echo "updated ${#cases[@]} case(s)"
