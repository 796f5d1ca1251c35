#!/usr/bin/env bash
# `norm export soar` then `norm import soar` from the command line: the
# folder holds the productions, schema.norm and README.md; the base read
# back runs the thesis's perception frames to the same decisions as the
# source (`norm run --format=jsonl`, the decision fields compared; the
# timing and the variable names of the bindings left out); `norm check`
# reads the exported .soar file too.
# Usage: soar_cli_test.sh NORM SOURCE-DIR WORK-DIR
set -euo pipefail
norm=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
for base in social-speed social-speed-complete social-speed-stable; do
  out="$work/$base"
  "$norm" export soar "$src/norms/$base.norm" -o "$out" > "$work/export.txt"
  grep -q "Soar productions for 9 operators" "$work/export.txt" || fail "$base: export said $(cat "$work/export.txt")"
  for f in "$base.soar" schema.norm README.md; do [ -s "$out/$f" ] || fail "$base: no $f"; done
  grep -q '^sp {propose\*pursuit' "$out/$base.soar" || fail "$base: no proposal of pursuit"
  grep -q '`^io.input-link.agent`' "$out/README.md" || fail "$base: the README gives no input-link layout"
  "$norm" import soar "$out/$base.soar" --schema "$out/schema.norm" -o "$out/back.norm" 2> "$work/import.txt" ||
    fail "$base: import: $(cat "$work/import.txt")"
  grep -q "9 operators" "$work/import.txt" || fail "$base: import said $(cat "$work/import.txt")"
  if grep -q "warning" "$work/import.txt"; then fail "$base: import warned: $(cat "$work/import.txt")"; fi
  frames="$src/tests/golden/run-thesis/facts.jsonl"
  strip() { python3 -c 'import json,sys
for line in sys.stdin:
    d = json.loads(line); d.pop("nanos", None); d.pop("bindings", None); print(json.dumps(d, sort_keys=True))'; }
  "$norm" run "$src/norms/$base.norm" --facts "$frames" --format=jsonl | strip > "$work/a.jsonl"
  "$norm" run "$out/back.norm" --facts "$frames" --format=jsonl | strip > "$work/b.jsonl"
  [ "$(wc -l < "$work/a.jsonl")" -gt 5 ] || fail "$base: too few decisions"
  diff "$work/a.jsonl" "$work/b.jsonl" > /dev/null || fail "$base: the imported base decides otherwise: $(diff "$work/a.jsonl" "$work/b.jsonl" | head -5)"
  "$norm" check "$out/$base.soar" --schema "$out/schema.norm" 2> "$work/check.txt" || fail "$base: check: $(cat "$work/check.txt")"
done
echo "soar export and import: three bases, the same decisions on $(wc -l < "$frames") frames"
