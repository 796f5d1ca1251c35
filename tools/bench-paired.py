#!/usr/bin/env python3
"""Two builds of a Google Benchmark binary, timed in alternation.

This machine's speed drifts by up to 2x within minutes, so a figure from
one run of each build says little. Here each round runs every binary once
(the order flipping from round to round), each run keeps the best of its
repetitions, and the binaries are compared round by round: the median of
the per-round ratios, and their range, against the first binary.

  tools/bench-paired.py --filter 'FrontEnd_Generated/10000/' --rounds 8 \
      OLD/norm_check_bench build/bench/norm_check_bench

Each run is pinned to one core (taskset -c 1), as the docs' figures are.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile


def best_time(binary, flt, reps, min_time, out):
    cmd = ["taskset", "-c", "1", binary, f"--benchmark_filter={flt}",
           f"--benchmark_repetitions={reps}", f"--benchmark_min_time={min_time}",
           f"--benchmark_out={out}", "--benchmark_out_format=json"]
    run = subprocess.run(cmd, capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit(f"bench-paired: {binary} failed ({run.returncode}):\n{run.stderr}")
    with open(out) as f:
        rows = [b for b in json.load(f)["benchmarks"] if b.get("run_type") == "iteration"]
    names = {b["run_name"] for b in rows}
    if len(names) != 1:
        sys.exit(f"bench-paired: the filter must select one benchmark; it selects {len(names)}: "
                 + ", ".join(sorted(names)))
    return min(b["real_time"] for b in rows), rows[0]["time_unit"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--filter", required=True, help="a --benchmark_filter that selects one benchmark")
    ap.add_argument("--rounds", type=int, default=8)
    ap.add_argument("--repetitions", type=int, default=3, help="per run; the best is kept")
    ap.add_argument("--min-time", type=float, default=0.3, help="seconds per repetition")
    ap.add_argument("binaries", nargs="+", help="the first is the baseline")
    a = ap.parse_args()
    if len(a.binaries) < 2:
        ap.error("give at least two binaries")
    if a.rounds < 1 or a.repetitions < 1:
        ap.error("--rounds and --repetitions must be at least 1")
    times = {b: [] for b in a.binaries}
    unit = ""
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "run.json")
        for r in range(a.rounds):
            for b in (a.binaries if r % 2 == 0 else a.binaries[::-1]):
                t, unit = best_time(b, a.filter, a.repetitions, a.min_time, out)
                times[b].append(t)
    base = times[a.binaries[0]]
    for b in a.binaries:
        ratios = [x / y for x, y in zip(times[b], base)]
        print(f"{b}: best {min(times[b]):.1f} {unit}, median {statistics.median(times[b]):.1f} {unit}; "
              f"per round against the first: median {statistics.median(ratios):.3f}, "
              f"range {min(ratios):.3f}-{max(ratios):.3f}")


if __name__ == "__main__":
    main()
