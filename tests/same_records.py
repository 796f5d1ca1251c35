#!/usr/bin/env python3
"""Whether two run-record files (JSON Lines of `norm experiment`) hold the
same runs with the same results, record for record and in the same order.
Compared: every field but the run's wall-clock time and which shard ran
it. Usage: same_records.py A.jsonl B.jsonl; exit 0 when equal, 1 (saying
where they part) when not."""
import json
import sys


def load(path):
    out = []
    with open(path) as f:
        for n, line in enumerate(f, 1):
            if not line.strip():
                continue
            r = json.loads(line)
            r.pop("wall", None)
            r.get("sweep", {}).pop("shard", None)
            r.get("sweep", {}).pop("shards", None)
            out.append((n, r))
    return out


def main():
    a, b = load(sys.argv[1]), load(sys.argv[2])
    if len(a) != len(b):
        print(f"same_records: {sys.argv[1]} has {len(a)} records, {sys.argv[2]} {len(b)}")
        return 1
    for (na, ra), (nb, rb) in zip(a, b):
        if ra != rb:
            keys = sorted(k for k in set(ra) | set(rb) if ra.get(k) != rb.get(k))
            print(f"same_records: {sys.argv[1]}:{na} and {sys.argv[2]}:{nb} differ in {', '.join(keys)}")
            return 1
    if not a:
        print("same_records: no records")
        return 1
    print(f"same_records: {len(a)} records equal")
    return 0


if __name__ == "__main__":
    sys.exit(main())
