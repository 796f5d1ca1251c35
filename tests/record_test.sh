#!/usr/bin/env bash
# The robot is in `norm sim --record`; `norm experiment --traces
# --trace-people` writes everyone's position each cycle beside the CSV; a
# sweep writes one CSV per table with snake_case keys.
# Usage: record_test.sh NORM SOURCE-DIR WORK-DIR
set -euo pipefail
norm=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
"$norm" sim "$src/examples/office/scenario-0.yaml" --duration 2 --every 0.5 --record "$work/rec.jsonl" 2> /dev/null
python3 - "$work/rec.jsonl" <<'PY' || fail "--record"
import json, sys
lines = [json.loads(l) for l in open(sys.argv[1])]
assert len(lines) == 4, len(lines)
for l in lines:
    r = l["robot"]
    assert r["radius"] == 0.3 and r["vx"] == 0 and "x" in r and "heading" in r, r
    assert len(l["people"]) > 10
PY
"$norm" sim "$src/examples/office/scenario-0.yaml" --duration 1 --no-robot --record "$work/none.jsonl" 2> /dev/null
grep -q '"robot"' "$work/none.jsonl" && fail "--no-robot still records a robot"
"$norm" experiment -q --no-report --traces --trace-people --systems norms --seeds 1 --samples 200 \
  -o "$work/exp" "$src/examples/office/scenario-3.yaml" > /dev/null
people=$(ls "$work"/exp/traces/*-people.jsonl)
python3 - "$people" "${people%-people.jsonl}.csv" <<'PY' || fail "--trace-people"
import csv, json, sys
frames = [json.loads(l) for l in open(sys.argv[1])]
rows = list(csv.DictReader(open(sys.argv[2])))
assert abs(len(frames) - len(rows)) <= 1, (len(frames), len(rows))   # one a control cycle
assert sum(1 for p in frames[0]["people"] if p.get("followed")) == 1
moved = max(abs(a["x"] - b["x"]) + abs(a["y"] - b["y"]) for a, b in zip(frames[0]["people"], frames[-1]["people"]))
assert moved > 1.0, moved
last = rows[-1]
assert abs(float(last["x"]) - frames[-1]["robot"]["x"]) < 0.5
PY
for t in table3 social decisions; do
  head -1 "$work/exp/$t.csv" | grep -q '^scenario,system,runs,[a-z_]*,' || fail "$t.csv: snake_case keys"
  [ "$(grep -c . "$work/exp/$t.csv")" = 2 ] || fail "$t.csv: one row"
done
grep -q ',violation_share,' "$work/exp/table3.csv" && grep -q ',violation_share_std' "$work/exp/table3.csv" ||
  fail "table3.csv: means and their standard deviations"
if "$norm" experiment -q --no-report --trace-people -o "$work/x" "$src/examples/office/scenario-3.yaml" 2> "$work/err"; then
  fail "--trace-people without --traces ran"
fi
grep -q -- "--trace-people goes with --traces" "$work/err" || fail "message"
echo "record: ok"
