#!/usr/bin/env bash
# Builds and runs every test (unit, golden, bad input, a short fuzz run).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
