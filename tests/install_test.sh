#!/usr/bin/env bash
# norm as a user outside the source tree gets it: `cmake --install` into a
# temporary prefix, then
#  - the prefix holds the command, the public headers (and no internal
#    one), the libraries, the package config, the pkg-config file, the
#    Python module and the data (stdlib, norms, office scenarios);
#  - examples/embed builds out of tree with find_package(norm) and runs;
#  - a program builds with `pkg-config --cflags --libs norm` alone;
#  - the installed command's defaults work from another directory, and a
#    norm without its data says where it looked;
#  - the installed Python module imports and decides;
#  - as a subproject, norm keeps to itself (build type, tests, includes).
#
# Usage: install_test.sh BUILD-DIR SOURCE-DIR WORK-DIR [PYTHON]
set -euo pipefail
build=$1 src=$2 work=$3 python=${4:-python3}
rm -rf "$work"
mkdir -p "$work/elsewhere"
fail() { echo "FAIL: $*"; exit 1; }
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" > "$work/install.log"

for f in bin/norm include/norm/agent.h include/norm/compile.h include/norm/value.h \
         lib/cmake/norm/normConfig.cmake lib/cmake/norm/normConfigVersion.cmake lib/cmake/norm/normTargets.cmake \
         share/norm/stdlib/std/perception.norm share/norm/norms/social-speed.norm \
         share/norm/examples/office/scenario-0.yaml share/norm/examples/office/office-map.yaml; do
  [ -e "$prefix/$f" ] || fail "not installed: $f"
done
libdir=$(cd "$prefix" && dirname "$(find . -name libnorm_runtime.a | head -1)")
[ -n "$libdir" ] && [ -e "$prefix/$libdir/libnorm_rete.a" ] || fail "the libraries are not installed"
[ -e "$prefix/$libdir/pkgconfig/norm.pc" ] || fail "no pkg-config file"
headers=$(cd "$prefix/include" && find . -type f | sort | tr '\n' ' ')
[ "$headers" = "./norm/agent.h ./norm/compile.h ./norm/value.h " ] || fail "installed headers: $headers"

# find_package(norm), out of the source tree.
cmake -S "$src/examples/embed" -B "$work/embed" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix" > "$work/embed-configure.log" || { cat "$work/embed-configure.log"; fail "configure"; }
cmake --build "$work/embed" > "$work/embed-build.log" || { cat "$work/embed-build.log"; fail "build"; }
grep -qE -- "-I$src( |\$)" "$work/embed/build.ninja" && fail "the out-of-tree build sees the source tree"
(cd "$work/elsewhere" && "$work/embed/norm_embed_example" "$prefix/share/norm/norms/social-speed-complete.norm") \
  > "$work/embed.out"
grep -q "distance 4.5 m: pursuit .*max-speed 1 m/s" "$work/embed.out" || { cat "$work/embed.out"; fail "embed output"; }

# pkg-config alone.
PKG_CONFIG_PATH="$prefix/$libdir/pkgconfig" pkg-config --exists norm || fail "pkg-config does not find norm"
# shellcheck disable=SC2046
c++ -O1 -o "$work/embed-pc" "$src/examples/embed/embed.cc" \
    $(PKG_CONFIG_PATH="$prefix/$libdir/pkgconfig" pkg-config --cflags --libs norm) || fail "pkg-config build"
"$work/embed-pc" "$prefix/share/norm/norms/social-speed.norm" | grep -q "pursuit" || fail "pkg-config program"

# Defaults from another directory: the norms and the scenarios of the prefix.
cd "$work/elsewhere"
"$prefix/bin/norm" experiment -q --no-report --systems baseline-fast --seeds 1 --samples 200 -o out \
  > "$work/experiment.out" 2>&1 || { cat "$work/experiment.out"; fail "norm experiment with defaults"; }
[ "$(grep -c . out/results.jsonl)" = 6 ] || fail "six scenarios expected"
"$prefix/bin/norm" experiment -q --no-report --systems norms --seeds 1 --samples 200 -o one \
  "$prefix/share/norm/examples/office/scenario-1.yaml" > /dev/null 2>&1 || fail "an absolute scenario"
# A norm binary without its data folder names the places it looked.
mkdir -p "$work/lonely/bin"
cp "$prefix/bin/norm" "$work/lonely/bin/"
if "$work/lonely/bin/norm" experiment -q -o x > "$work/lonely.out" 2>&1; then fail "no data, yet it ran"; fi
grep -q "the default \`examples/office/scenario-0.yaml\` was not found; looked in:" "$work/lonely.out" ||
  { cat "$work/lonely.out"; fail "message"; }
grep -q "$work/lonely/share/norm/examples/office/scenario-0.yaml" "$work/lonely.out" || fail "where it looked"
NORM_DATA_DIR="$prefix/share/norm" "$work/lonely/bin/norm" experiment -q --no-report --systems baseline-slow \
  --seeds 1 --samples 200 -o y "$prefix/share/norm/examples/office/scenario-3.yaml" > /dev/null 2>&1 ||
  fail "NORM_DATA_DIR"

# The installed Python module.
pydir=$(cd "$prefix" && find . -name 'norm*.so' -path '*python3*' | head -1)
if [ -n "$pydir" ]; then
  PYTHONPATH="$prefix/$(dirname "$pydir")" "$python" -c "
import norm
net = norm.compile('$prefix/share/norm/norms/social-speed.norm')
a = norm.Agent(net)
a.set_frame({'environment': {'topology': 'open', 'density': 'sparse'},
             'agent': [{'id': 1, 'target': True, 'interaction': 'following', 'distance': 6.0}]})
assert a.step().selected == 'pursuit'
" || fail "the installed Python module"
else
  grep -q "norm_python\|Python" "$build/CMakeCache.txt" && grep -q "NORM_BUILD_PYTHON:BOOL=ON" "$build/CMakeCache.txt" &&
    fail "the Python module is built but not installed"
fi
# As a subproject (add_subdirectory): the parent's build type is its own,
# neither doctest nor Google Benchmark is needed, no tests or benchmarks are
# added, and the parent's targets see include/ but not the source root.
mkdir -p "$work/parent"
cat > "$work/parent/CMakeLists.txt" <<PARENT
cmake_minimum_required(VERSION 3.25)
project(parent LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
add_subdirectory($src norm)
add_executable(app $src/examples/embed/embed.cc)
target_link_libraries(app PRIVATE norm::compiler)
PARENT
cmake -S "$work/parent" -B "$work/parent/build" -G Ninja -DCMAKE_DISABLE_FIND_PACKAGE_doctest=ON \
      -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON > "$work/parent.log" 2>&1 || { cat "$work/parent.log"; fail "subproject"; }
cache=$work/parent/build/CMakeCache.txt
grep -q "^CMAKE_BUILD_TYPE:STRING=$" "$cache" || fail "the subproject set the parent's build type"
for o in TESTS BENCH EXAMPLES PYTHON; do grep -q "^NORM_BUILD_$o:BOOL=OFF" "$cache" || fail "NORM_BUILD_$o is on in a subproject"; done
grep -q "^NORM_INSTALL:BOOL=OFF" "$cache" || fail "install rules on in a subproject"
app_flags=$(grep -A8 "^build CMakeFiles/app.dir/" "$work/parent/build/build.ninja" | grep "INCLUDES" || true)
echo "$app_flags" | grep -q -- "-I$src/include" || fail "the parent's target does not see include/: $app_flags"
echo "$app_flags" | grep -qE -- "-I$src( |\$)" && fail "the parent's target sees the source root: $app_flags"
echo "install: ok ($prefix)"
