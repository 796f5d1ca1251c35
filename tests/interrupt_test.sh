#!/usr/bin/env bash
# An interrupted sweep loses nothing: for each of SIGINT, SIGTERM and SIGHUP
# sent mid-sweep, norm exits 128+signal, every finished run's record is a
# whole line of results.jsonl.partial, the finished runs' traces are
# written, the earlier sweep's results.jsonl is untouched and its stale
# report is gone. `--resume` then runs only the rest, and the records equal
# those of an uninterrupted sweep. A sweep killed with SIGKILL mid-line
# resumes too (the cut record is run again), and --resume refuses a
# .partial of another sweep.
#
# Usage: interrupt_test.sh NORM SOURCE-DIR WORK-DIR
set -euo pipefail
norm=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
cd "$src"
sweep=(--systems baseline-fast,norms --seeds 6 --samples 200 -j 2 --no-report --traces
       examples/office/scenario-3.yaml examples/office/scenario-5.yaml)
fail() { echo "FAIL: $*"; exit 1; }
"$norm" experiment -q "${sweep[@]}" -o "$work/whole" > /dev/null 2>&1
runs=$(grep -c . "$work/whole/results.jsonl")
# another sweep (one seed fewer): what an earlier sweep left in the folder
"$norm" experiment -q "${sweep[@]/6/5}" -o "$work/earlier" > /dev/null 2>&1

# Starts the sweep into $1 and sends signal $2 once two runs have finished.
# Job control on (set -m): a script's background job otherwise starts with
# SIGINT ignored, and norm leaves an ignored signal ignored.
interrupt() {
  local out=$1 sig=$2
  set -m
  "$norm" experiment -q "${sweep[@]}" -o "$out" > /dev/null 2> "$out.err" &
  local pid=$!
  set +m
  for _ in $(seq 600); do
    [ -f "$out/results.jsonl.partial" ] && [ "$(grep -c . "$out/results.jsonl.partial")" -ge 2 ] && break
    sleep 0.05
  done
  kill "-$sig" "$pid"
  local rc=0
  wait "$pid" || rc=$?
  echo "$rc"
}

for sig in INT TERM HUP; do
  out=$work/$sig
  mkdir -p "$out"
  # what an earlier sweep left: its results and its report
  cp "$work/earlier/results.jsonl" "$out/results.jsonl"
  echo '<html>an earlier sweep</html>' > "$out/report.html"
  rc=$(interrupt "$out" "$sig")
  want=$((128 + $(kill -l "$sig")))
  [ "$rc" = "$want" ] || { cat "$out.err"; fail "SIG$sig: exit $rc, not $want"; }
  grep -q "interrupted by SIG$sig after" "$out.err" || fail "SIG$sig: no message saying so"
  cmp -s "$out/results.jsonl" "$work/earlier/results.jsonl" || fail "SIG$sig: the earlier results.jsonl was changed"
  [ ! -e "$out/report.html" ] || fail "SIG$sig: the earlier sweep's report is still there"
  ls "$out" | grep -q '\.tmp$' && fail "SIG$sig: a .tmp file is left"
  done_runs=$(grep -c . "$out/results.jsonl.partial")
  [ "$done_runs" -ge 2 ] && [ "$done_runs" -lt "$runs" ] || fail "SIG$sig: $done_runs of $runs runs in .partial"
  python3 - "$out/results.jsonl.partial" "$out/traces" <<'PY' || fail "SIG$sig: the .partial is not whole records"
import json, os, sys
text = open(sys.argv[1]).read()
assert text.endswith("\n"), "the last line is not whole"
for line in text.splitlines():
    r = json.loads(line)
    assert "metrics" in r and "sweep" in r, line[:80]
    trace = os.path.join(sys.argv[2], f"{r['scenario']}-{r['system']}-{r['seed']}.csv")
    assert os.path.getsize(trace) > 0, "no trace for a finished run: " + trace
PY
  "$norm" experiment -q "${sweep[@]}" -o "$out" --resume > /dev/null 2> "$out.resume"
  grep -q -- "--resume: $done_runs of this sweep's $runs runs are done already" "$out.resume" ||
    { cat "$out.resume"; fail "SIG$sig: --resume did not take the $done_runs finished runs"; }
  python3 tests/same_records.py "$out/results.jsonl" "$work/whole/results.jsonl"
  [ ! -e "$out/results.jsonl.partial" ] || fail "SIG$sig: the .partial is left after the sweep ended"
  [ "$(ls "$out/traces" | wc -l)" = "$runs" ] || fail "SIG$sig: not every run has its trace"
done

# SIGKILL: nothing runs at the end; a record cut in the middle is run again.
out=$work/KILL
mkdir -p "$out"
"$norm" experiment -q "${sweep[@]}" -o "$out" > /dev/null 2>&1 &
pid=$!
for _ in $(seq 600); do
  [ -f "$out/results.jsonl.partial" ] && [ "$(grep -c . "$out/results.jsonl.partial")" -ge 2 ] && break
  sleep 0.05
done
kill -9 "$pid"
wait "$pid" 2>/dev/null || true
head -c 300 "$work/whole/results.jsonl" >> "$out/results.jsonl.partial"  # as if killed mid-write
"$norm" experiment -q "${sweep[@]}" -o "$out" --resume > /dev/null 2> "$out.resume"
grep -q "is a record cut short" "$out.resume" || { cat "$out.resume"; fail "SIGKILL: the cut record was not named"; }
python3 tests/same_records.py "$out/results.jsonl" "$work/whole/results.jsonl"

# An ignored SIGHUP (nohup) stays ignored: the sweep goes on to the end.
out=$work/nohup
mkdir -p "$out"
(
  trap '' HUP
  "$norm" experiment -q "${sweep[@]}" -o "$out" > /dev/null 2> "$out.err" &
  pid=$!
  for _ in $(seq 600); do
    [ -f "$out/results.jsonl.partial" ] && [ "$(grep -c . "$out/results.jsonl.partial")" -ge 1 ] && break
    sleep 0.05
  done
  kill -HUP "$pid"
  rc=0
  wait "$pid" || rc=$?
  [ "$rc" = 0 ] || fail "an ignored SIGHUP stopped the sweep (exit $rc)"
)
python3 tests/same_records.py "$out/results.jsonl" "$work/whole/results.jsonl"

# --resume with another sweep's .partial (other seeds): refused, the file kept.
out=$work/other
mkdir -p "$out"
head -2 "$work/earlier/results.jsonl" > "$out/results.jsonl.partial"
rc=0
"$norm" experiment -q "${sweep[@]}" -o "$out" --resume > /dev/null 2> "$out.err" || rc=$?
[ "$rc" = 1 ] || fail "another sweep's .partial: exit $rc, not 1"
grep -q "this record is of another sweep" "$out.err" || { cat "$out.err"; fail "another sweep's .partial: no message"; }
[ "$(grep -c . "$out/results.jsonl.partial")" = 2 ] || fail "another sweep's .partial was changed"
echo "interrupt: SIGINT, SIGTERM, SIGHUP and SIGKILL each resumed to the $runs records of the whole sweep"
