#!/usr/bin/env bash
# `norm test --format=junit` writes JUnit XML that the schema of the format
# (tests/junit.xsd) accepts, with the counts of what ran: passing files, a
# failing test, a file that does not compile, -k, and a folder.
# Usage: junit_test.sh NORM SOURCE-DIR WORK-DIR
set -euo pipefail
norm=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work/suite"
fail() { echo "FAIL: $*"; exit 1; }
cp "$src/norms/social-speed.norm" "$work/suite/"
cat "$src/norms/social-speed.norm" > "$work/suite/wrong.norm"
cat >> "$work/suite/wrong.norm" <<'NORM'
test "a wrong expectation & <escapes>" {
  given (environment ^topology open ^density sparse)
        (agent ^id 1 ^target true ^interaction following ^distance 6 m)
  expect follow
}
NORM
printf 'operator x (state ^y 1) --> z\n' > "$work/suite/broken.norm"
validate() { xmllint --noout --schema "$src/tests/junit.xsd" "$1" 2> "$1.lint" || { cat "$1.lint"; fail "$1: invalid"; }; }

# A folder: three files, one with a failure, one that does not compile.
if "$norm" test --format=junit "$work/suite" > "$work/all.xml"; then fail "a failing suite exited 0"; fi
validate "$work/all.xml"
n=$(grep -c "<testsuite " "$work/all.xml")
[ "$n" = 3 ] || fail "3 suites expected, got $n"
grep -q '<testsuites name="norm test" tests="42" failures="1" errors="1">' "$work/all.xml" ||
  fail "counts: $(grep '<testsuites' "$work/all.xml")"
grep -q 'name="a wrong expectation &amp; &lt;escapes&gt;"' "$work/all.xml" || fail "escaping"
grep -q '<failure message=".*wrong.norm:[0-9]*:[0-9]*: ' "$work/all.xml" || fail "the failure's location"
grep -q '<error message="the file does not compile" type="compile">.*broken.norm:1:' "$work/all.xml" ||
  fail "the compile error"
# -k: only the selected tests, still valid.
"$norm" test --format=junit -k outranks "$work/suite/social-speed.norm" > "$work/k.xml"
validate "$work/k.xml"
[ "$(grep -c "<testcase " "$work/k.xml")" = 1 ] || fail "-k outranks selects one test"
echo "junit: ok"
