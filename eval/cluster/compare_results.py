#!/usr/bin/python3
"""Exit 0 when two evaluation folders hold the same results up to timings.

    compare_results.py DIR_A DIR_B

Compares DIR/results.json (every field but the timings: frames[].methods[].timing_ms and the
summary's ms/cpu figures) and DIR/results.csv (every column but ms_*). Prints the first
difference and exits 1 otherwise; exits 2 on a missing or unreadable file."""
import csv
import json
import os
import sys


def strip_json(path):
    with open(path) as f:
        j = json.load(f)
    for frame in j.get("frames", []):
        for result in frame.get("methods", {}).values():
            result.pop("timing_ms", None)
    for s in j.get("summary", {}).values():
        for key in ("ms_total_median", "cpu_ms_total_median"):
            s.pop(key, None)
        for key in ("ms_total", "cpu_ms_total"):
            s.get("sums", {}).pop(key, None)
    return j


def strip_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[1]
    keep = [i for i, name in enumerate(header) if not name.startswith("ms_")]
    return [rows[0]] + [[r[i] for i in keep] for r in rows[1:]]


def first_difference(a, b, where="results.json"):
    if type(a) is not type(b):
        return f"{where}: {a!r} vs {b!r}"
    if isinstance(a, dict):
        for k in sorted(set(a) | set(b)):
            if k not in a or k not in b:
                return f"{where}.{k}: only in {'B' if k not in a else 'A'}"
            d = first_difference(a[k], b[k], f"{where}.{k}")
            if d:
                return d
        return None
    if isinstance(a, list):
        if len(a) != len(b):
            return f"{where}: {len(a)} vs {len(b)} items"
        for i, (x, y) in enumerate(zip(a, b)):
            d = first_difference(x, y, f"{where}[{i}]")
            if d:
                return d
        return None
    return None if a == b else f"{where}: {a!r} vs {b!r}"


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    a, b = sys.argv[1:]
    try:
        ja, jb = (strip_json(os.path.join(d, "results.json")) for d in (a, b))
        ca, cb = (strip_csv(os.path.join(d, "results.csv")) for d in (a, b))
    except (OSError, ValueError, IndexError) as e:
        print(f"compare_results: {e}", file=sys.stderr)
        return 2
    d = first_difference(ja, jb) or first_difference(ca, cb, "results.csv")
    if d:
        print(f"compare_results: {a} and {b} differ: {d}", file=sys.stderr)
        return 1
    print(f"compare_results: {a} and {b}: same results ({len(ja['frames'])} frames, "
          f"{len(ca) - 2} rows; timings not compared)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
