#!/usr/bin/env python3
"""Readers linear in their input: each reader, driven through the product's
own command, reads 10 k and then 100 k elements (pedsim <waypoint>s, YAML
keys, merge records, objects in one norm-run frame). 10x the input must
cost less than 30x the time (a quadratic reader costs 100x). The target is
2 s for 100 k elements: above it the test warns; it fails only above twice
that, since timings on a shared 2-core machine vary by +-40 % (merge, the
slowest, reads 123 MB in 1.3-2.0 s there). Prints a table of the figures.

Usage: reader_growth.py NORM SOURCE-DIR WORK-DIR"""
import json
import os
import subprocess
import sys
import time

norm, src, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)


def pedsim(n):
    path = os.path.join(work, f"pedsim-{n}.xml")
    with open(path, "w") as f:
        f.write('<?xml version="1.0"?>\n<scenario>\n')
        f.write('  <obstacle x1="-1" y1="-1" x2="30" y2="-1"/>\n')
        for i in range(n - 3):
            f.write(f'  <waypoint id="w{i}" x="{i % 25}" y="{(i // 25) % 25}" r="1"/>\n')
        f.write('  <agent x="1" y="1" n="1" dx="0" dy="0"><addwaypoint id="w1"/></agent>\n</scenario>\n')
    return [norm, "sim", path, "--duration", "0.001"], 0


def yaml_keys(n):
    # a scenario whose `robot` mapping has n keys: every one but `start`
    # is unknown, so each is reported (did-you-mean and all)
    path = os.path.join(work, f"keys-{n}.yaml")
    with open(path, "w") as f:
        f.write("name: keys\nwalls: [[-5, -5, 5, -5]]\nrobot:\n  start: [0, 0]\n")
        for i in range(n - 1):
            f.write(f"  key{i}: {i}\n")
        f.write("person:\n  path: [[1, 1], [2, 2]]\n")
    return [norm, "sim", path, "--duration", "0.001"], 1


def merge_records(n, template):
    path = os.path.join(work, f"records-{n}.jsonl")
    with open(path, "w") as f:
        for i in range(n):
            r = dict(template)
            r["seed"] = i + 1
            r["sweep"] = dict(template["sweep"], run=i, runs=n, shard=1, shards=1)
            f.write(json.dumps(r) + "\n")
    return [norm, "experiment", "merge", path, "--format", "csv"], 0


def frame_objects(n):
    path = os.path.join(work, f"frame-{n}.jsonl")
    agents = [{"id": i, "target": i == 0, "interaction": "following", "distance": (i % 50) / 10} for i in range(n)]
    with open(path, "w") as f:
        f.write(json.dumps({"time": 0.05, "environment": {"topology": "open", "density": "sparse"},
                            "agent": agents}) + "\n")
    return [norm, "run", os.path.join(src, "norms/social-speed.norm"), "--facts", path], 0


def timed(cmd, want_rc):
    best = None
    for _ in range(2):  # the better of two: the machine may be busy
        t0 = time.monotonic()
        p = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, timeout=300)
        dt = time.monotonic() - t0
        if p.returncode != want_rc:
            sys.exit(f"FAIL: {' '.join(cmd)}: exit {p.returncode}, not {want_rc}\n{p.stderr.decode()[-2000:]}")
        best = dt if best is None else min(best, dt)
    return best


def template_record():
    out = os.path.join(work, "one")
    subprocess.run([norm, "experiment", "-q", "--no-report", "--systems", "norms", "--seeds", "1", "--samples", "64",
                    os.path.join(src, "examples/office/scenario-3.yaml"), "-o", out],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=src)
    with open(os.path.join(out, "results.jsonl")) as f:
        return json.loads(f.readline())


def main():
    tpl = template_record()
    readers = [("pedsim elements", pedsim), ("YAML keys", yaml_keys),
               ("merge records", lambda n: merge_records(n, tpl)), ("frame objects", frame_objects)]
    failed = []
    print(f"{'reader':<16} {'10 k (s)':>9} {'100 k (s)':>10} {'ratio':>6}")
    for name, make in readers:
        small = timed(*make(10_000))
        big = timed(*make(100_000))
        ratio = big / max(small, 1e-3)
        print(f"{name:<16} {small:>9.3f} {big:>10.3f} {ratio:>6.1f}")
        if big > 4.0:
            failed.append(f"{name}: 100 k take {big:.2f} s, over twice the 2 s target")
        elif big > 2.0:
            print(f"warning: {name}: 100 k take {big:.2f} s, over the 2 s target (a busy machine?)")
        if ratio > 30:
            failed.append(f"{name}: 10x the input costs {ratio:.0f}x the time (not linear)")
    if failed:
        sys.exit("FAIL: " + "; ".join(failed))


main()
