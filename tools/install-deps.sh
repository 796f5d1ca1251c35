#!/usr/bin/env bash
# Installs what norm needs to build and test, from Debian 12's packages only.
set -euo pipefail
pkgs=(
  build-essential cmake ninja-build ccache pkg-config
  antlr4 libantlr4-runtime-dev     # the parser generator and its C++ runtime
  libfmt-dev libcli11-dev nlohmann-json3-dev libeigen3-dev
  libyaml-dev                      # scenario files
  libexpat1-dev libpng-dev         # pedsim XML scenarios; PNG maps (as map_server reads them)
  doctest-dev libbenchmark-dev     # tests and benchmarks
  clang-14 libclang-rt-14-dev      # the libFuzzer target
  llvm-14-dev                      # the optional JIT (NORM_ENABLE_JIT: on when found)
  chromium                         # the report's test in a headless browser
  slurm-wlm munge parallel         # sweeps on a one-node Slurm cluster and under GNU parallel (tests/cluster/*)
  python3                          # the cluster tests' record comparison, tools/results.sh
  python3-dev pybind11-dev python3-pytest   # the Python module (python/) and its tests
  libxml2-utils                    # xmllint: `norm test --format=junit` checked against tests/junit.xsd
)
# npm brings the report's plotting library (experiment/report/package.json);
# a machine that has npm from elsewhere keeps it.
command -v npm >/dev/null || pkgs+=(npm)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO=sudo
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: every Debian package is installed"
else
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# The versions pinned in package-lock.json, into experiment/report/node_modules.
cd "$(dirname "$0")/../experiment/report"
if [ ! -f node_modules/uplot/dist/uPlot.iife.min.js ]; then
  npm ci --no-audit --no-fund --loglevel=error
fi
