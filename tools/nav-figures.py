#!/usr/bin/env python3
"""The navigator's figures of docs/navigation.md, from a sweep's records.

Usage: tools/nav-figures.py OUT-DIR
where OUT-DIR is what `norm experiment -q --no-report --traces -o OUT-DIR`
wrote (results.jsonl and traces/). Prints markdown: per scenario and
system, means over the seeds of the RMS speed change per control cycle
(whole run, and its jitter: what is left after a 1 s moving average of the
changes), the mean jerk and acceleration energy, the peak jerk, the
effective sample size, the share of cycles with |jerk| within 10 % of the
smoother's bound, and contacts by kind; then the ratio of baseline-slow's
acceleration energy to baseline-fast's per scenario.
"""
import collections
import csv
import json
import math
import os
import sys


def jitter(v):
    dv = [v[i] - v[i - 1] for i in range(1, len(v))]
    w = 10  # 1 s at 20 Hz
    out = []
    for i in range(len(dv)):
        win = dv[max(0, i - w):i + w + 1]
        out.append(dv[i] - sum(win) / len(win))
    return math.sqrt(sum(x * x for x in out) / max(1, len(out)))


def at_bound(v, dt, bound):
    a = [(v[i] - v[i - 1]) / dt for i in range(1, len(v))]
    j = [(a[i] - a[i - 1]) / dt for i in range(1, len(a))]
    return 100.0 * sum(abs(x) > 0.9 * bound for x in j) / max(1, len(j))


def main():
    out = sys.argv[1]
    bound = float(sys.argv[2]) if len(sys.argv) > 2 else 1.0
    rows = collections.defaultdict(list)
    for line in open(os.path.join(out, "results.jsonl")):
        r = json.loads(line)
        m = r["metrics"]
        path = os.path.join(out, "traces", f"{r['scenario']}-{r['system']}-{r['seed']}.csv")
        v = [float(q["v"]) for q in csv.DictReader(open(path))]
        m = dict(m, jitter=jitter(v), at_bound=at_bound(v, 0.05, bound))
        rows[(r["scenario"], r["system"])].append(m)
    cols = [("speed_change", "speed change (m/s)", 4), ("jitter", "of it jitter (m/s)", 4),
            ("jerk_mean_square", "mean squared jerk ((m/s³)²)", 3), ("accel_mean_square", "mean squared accel. ((m/s²)²)", 4),
            ("peak_jerk", "peak jerk (m/s3)", 2), ("ess", "ESS (of 1,000)", 0),
            ("at_bound", "at the jerk bound (%)", 1), ("contacts_robot_moving", "contacts: robot moving", 0),
            ("contacts_people_moving", "contacts: person walking in", 0), ("wall_contacts", "wall contacts", 0)]
    print("| scenario | system | runs | " + " | ".join(c[1] for c in cols) + " |")
    print("|---|---|---:|" + "---:|" * len(cols))
    for (sc, sy), ms in sorted(rows.items()):
        mean = lambda k: sum(m[k] for m in ms) / len(ms)
        print(f"| {sc} | {sy} | {len(ms)} | " + " | ".join(f"{mean(k):.{d}f}" for k, _, d in cols) + " |")
    print()
    # Two ratios: of the thesis's energy (the sum over the run: baseline-slow's
    # runs are longer) and of the mean square (per second of run).
    print("| scenario | baseline-slow / baseline-fast acceleration energy (sum) | the same, mean square |")
    print("|---|---:|---:|")
    for sc in sorted({k[0] for k in rows}):
        f = rows.get((sc, "baseline-fast")); s = rows.get((sc, "baseline-slow"))
        if f and s:
            ratio = lambda key: (sum(m[key] for m in s) / len(s)) / (sum(m[key] for m in f) / len(f))
            print(f"| {sc} | {ratio('accel_energy'):.2f} | {ratio('accel_mean_square'):.2f} |")


if __name__ == "__main__":
    main()
