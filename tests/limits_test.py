#!/usr/bin/env python3
"""Every reader's worst case under a memory cap: each input below is small
or cheap to write but asks a reader for much (10 M people, a 20000 x 20000
map, a checkerboard of walls, a frame of 300 k objects, a 2 MiB record, an
endless /dev/zero). Under `ulimit -v 1 GiB` and a 60 s bound, norm must
refuse each with a clear error naming the limit and the file (exit 1 or 2),
never crash, hang or run out of memory. The limits are in docs/limits.md.

One input within the limits is read too: 99,999 walls, which must be
accepted within the same bound (the distance field coarsens its cells
rather than take minutes).

Usage: limits_test.py NORM SOURCE-DIR WORK-DIR"""
import os
import subprocess
import sys

norm, src, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
NORMS = os.path.join(src, "norms/social-speed.norm")
CAP_KB = 1 << 20  # 1 GiB of address space


def path(name):
    return os.path.join(work, name)


def write(name, data):
    with open(path(name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())
    return path(name)


def scenario_with(extra, name):
    return write(name, "name: t\nrobot:\n  start: [0, 0]\nperson:\n  path: [[1, 1], [2, 2]]\n" + extra)


def map_scenario(name, pgm):
    write(name + ".pgm", pgm)
    write(name + "-map.yaml", f"image: {name}.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n")
    return scenario_with(f"occupancy: {name}-map.yaml\n", name + ".yaml")


def checkerboard(n):
    row_a = bytes([0, 255] * (n // 2))
    row_b = bytes([255, 0] * (n // 2))
    return f"P5\n{n} {n}\n255\n".encode() + (row_a + row_b) * (n // 2)


def cases():
    agents = "".join(f'  <agent x="1" y="1" n="100000" dx="4" dy="4"/>\n' for _ in range(100))
    yield ("pedsim: 100 groups of 100 k people", [norm, "sim", write("crowd.xml", f"<scenario>\n{agents}</scenario>\n")],
           "ask for 10000000 people, over the limit of 100000")
    waypoints = "".join(f'<waypoint id="w{i}" x="{i}" y="0" r="1"/>' for i in range(50))
    visits = "".join(f'<addwaypoint id="w{i}"/>' for i in range(50))
    yield ("pedsim: 100 k people with 50 waypoints each",
           [norm, "sim", write("visits.xml", f'<scenario>{waypoints}<agent x="1" y="1" n="100000" dx="4" dy="4">'
                                             f'{visits}</agent></scenario>')],
           "5000000 waypoints in all, over the limit of 4000000")
    yield ("pedsim: 1.1 M elements", [norm, "sim", write("elements.xml", "<scenario>" + "<a/>" * 1_100_000 + "</scenario>")],
           "more than the limit of 1000000 elements")
    laughs = "".join(f'<!ENTITY l{i} "' + f"&l{i - 1};" * 10 + '">' for i in range(1, 12))
    yield ("pedsim: entities that expand to 10^11 bytes",
           [norm, "sim", write("laughs.xml", f'<?xml version="1.0"?><!DOCTYPE s [<!ENTITY l0 "lol">{laughs}]>'
                                             f'<scenario><waypoint id="&l11;" x="1" y="1"/></scenario>')],
           "amplification")
    yield ("pedsim: a 17 MiB file", [norm, "sim", write("big.xml", "<scenario>" + " " * (17 << 20) + "</scenario>")],
           "over the limit of 16777216")
    yield ("map: a 20000 x 20000 header in 19 bytes", [norm, "sim", map_scenario("huge", b"P5\n20000 20000\n255\n")],
           "the image is 20000 x 20000 cells, over the limit of 16777216")
    yield ("map: a 1 x 16 M image", [norm, "sim", map_scenario("thin", b"P5\n1 16777216\n255\n" + bytes(16777216))],
           "over the limit of 20000 a side")
    yield ("map: 4000 x 4000 with no pixels", [norm, "sim", map_scenario("empty", b"P5\n4000 4000\n255\n")],
           "the image data is truncated")
    yield ("map: a 1000 x 1000 checkerboard", [norm, "sim", map_scenario("checker", checkerboard(1000))],
           "more than the limit of 100000 wall segments")
    yield ("map: a 25 MB checkerboard", [norm, "sim", map_scenario("checker25", checkerboard(5000))],
           "the image is 5000 x 5000 cells, over the limit of 16777216")
    yield ("scenario: 1.25 M YAML nodes", [norm, "sim", scenario_with("walls:\n" + "- [0, 0, 1, 1]\n" * 250_000, "nodes.yaml")],
           "more than the limit of 1000000 YAML nodes")
    walls = "".join(f"- [{10 + (i % 300) * 0.17:.2f}, {10 + (i // 300) * 0.17:.2f}, "
                    f"{10.1 + (i % 300) * 0.17:.2f}, {10 + (i // 300) * 0.17:.2f}]\n" for i in range(99_999))
    yield ("scenario: 99,999 walls, within the limit, read in bounded time",
           [norm, "sim", scenario_with("walls:\n" + walls, "many-walls.yaml"), "--duration", "0.001"], "", (0,))
    yield ("scenario: 150 k walls", [norm, "sim", scenario_with("walls:\n" + "- [0, 0, 1, 1]\n" * 150_000, "walls.yaml")],
           "150000 wall segments, over the limit of 100000")
    yield ("scenario: 150 k people", [norm, "sim", scenario_with("walls: [[-9, -9, 9, -9]]\npedestrians:\n" + "- {start: [3, 3]}\n" * 150_000, "people.yaml")],
           "more than the limit of 100000 people")
    yield ("frame: a 33 MiB line", [norm, "run", NORMS, "--facts", write("long.jsonl", '{"agent": "' + "x" * (33 << 20) + '"}\n')],
           "over the limit of 33554432 bytes for one frame")
    yield ("frame: 300 k objects", [norm, "run", NORMS, "--facts", write("objects.jsonl", '{"agent": [' + ",".join(["{}"] * 300_000) + "]}\n")],
           "the frame has 300000 objects, over the limit of 250000")
    yield ("frame: 3 M values", [norm, "run", NORMS, "--facts", write("values.jsonl", "[" + ",".join(["0"] * 3_000_000) + "]\n")],
           "more than the limit of 2000000 values")
    yield ("merge: a 2 MiB record", [norm, "experiment", "merge", write("long.jsonl.rec", '{"a": "' + "x" * (2 << 20) + '"}\n')],
           "over the limit of 1048576 bytes for one record")
    yield ("check: a 9 MiB norm file", [norm, "check", write("big.norm", "norm big\n" + "#" * (9 << 20) + "\n")],
           "the limit is 8.0 MiB")
    big_normc = path("big.normc")
    with open(big_normc, "wb") as f:
        f.truncate(65 << 20)  # sparse: 65 MiB that take no disk
    yield ("run: a 65 MiB .normc", [norm, "run", big_normc, "--facts", "/dev/null"], "over the limit of 67108864")
    yield ("experiment --thesis: a 2 MiB table", [norm, "experiment", "-q", "--thesis", write("thesis.csv", "#" * (2 << 20) + "\n")],
           "over the limit of 1048576")
    yield ("matrix --compare: a 17 MiB matrix", [norm, "matrix", NORMS, "--compare", write("compare.md", " " * (17 << 20))],
           "over the limit of 16777216")
    for cmd in (["sim"], ["experiment", "-q"], ["check"], ["experiment", "merge"]):
        yield (f"{' '.join(cmd)} /dev/zero", [norm, *cmd, "/dev/zero"], "/dev/zero")
    yield ("run --facts /dev/zero", [norm, "run", NORMS, "--facts", "/dev/zero"], "it is a character device")
    yield ("sim --duration inf", [norm, "sim", os.path.join(src, "examples/office/scenario-1.yaml"), "--duration", "inf"],
           "--duration must be a finite number")


def main():
    failed = []
    for case in cases():
        name, cmd, want = case[:3]
        ok_rc = case[3] if len(case) > 3 else (1, 2)
        # NORM_LIMITS_NO_CAP: a sanitizer build (tools/sanitize.sh), whose
        # shadow memory does not fit under the cap
        cap = "" if os.environ.get("NORM_LIMITS_NO_CAP") == "1" else f"ulimit -v {CAP_KB}; "
        shell = cap + "exec \"$@\""
        try:
            p = subprocess.run(["bash", "-c", shell, "limits", *cmd], stdout=subprocess.DEVNULL,
                               stderr=subprocess.PIPE, timeout=60, cwd=src)
        except subprocess.TimeoutExpired:
            failed.append(f"{name}: no answer in 60 s")
            continue
        err = p.stderr.decode(errors="replace")
        if p.returncode not in ok_rc:
            failed.append(f"{name}: exit {p.returncode} (want {' or '.join(map(str, ok_rc))}): {err[-500:]}")
        elif want not in err:
            failed.append(f"{name}: the error does not say `{want}`: {err[-500:]}")
        else:
            print(f"ok   {name}: {(err.strip().splitlines() or ['(no message)'])[0][:150]}")
    for f in failed:
        print("FAIL", f)
    sys.exit(1 if failed else 0)


main()
