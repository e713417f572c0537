#!/usr/bin/env python3
"""Do two neatm results folders hold the same results, timing aside?

    same_results.py DIR_A DIR_B

The same files (lock files aside: .neatm-lock is how runs share a folder, not a result), each
the same byte for byte except for what measures time: generations.csv's generation_seconds
and wall_seconds columns, run.txt's ms_per_generation line and the checksums that cover it,
summary.json's ms_per_generation fields. Exit 0 if so; else 1, naming every file that differs.
"""
import json
import os
import sys

TIMING_COLUMNS = {"generation_seconds", "wall_seconds"}
TIMING_LINES = ("ms_per_generation ", "generations.csv ", "checksum ")


def files_of(root):
    found = set()
    for dirpath, _, names in os.walk(root):
        for name in names:
            if name != ".neatm-lock":
                found.add(os.path.relpath(os.path.join(dirpath, name), root))
    return found


def csv_without_timing(text):
    rows = [line.split(",") for line in text.splitlines()]
    keep = [i for i, name in enumerate(rows[0]) if name not in TIMING_COLUMNS] if rows else []
    return [[row[i] for i in keep] for row in rows]


def run_txt_without_timing(text):
    return [line for line in text.splitlines() if not line.startswith(TIMING_LINES)]


def json_without_timing(value):
    if isinstance(value, dict):
        return {k: json_without_timing(v) for k, v in value.items() if k != "ms_per_generation"}
    if isinstance(value, list):
        return [json_without_timing(v) for v in value]
    return value


def comparable(path):
    with open(path, encoding="utf-8") as f:
        text = f.read()
    name = os.path.basename(path)
    if name == "generations.csv":
        return csv_without_timing(text)
    if name == "run.txt":
        return run_txt_without_timing(text)
    if name == "summary.json":
        return json_without_timing(json.loads(text))
    return text


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    a, b = argv[1], argv[2]
    files_a, files_b = files_of(a), files_of(b)
    problems = ["only in %s: %s" % (a, f) for f in sorted(files_a - files_b)]
    problems += ["only in %s: %s" % (b, f) for f in sorted(files_b - files_a)]
    for f in sorted(files_a & files_b):
        if comparable(os.path.join(a, f)) != comparable(os.path.join(b, f)):
            problems.append("differs: %s" % f)
    if not files_a:
        problems.append("no files in %s" % a)
    for p in problems:
        print(p, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
