#!/usr/bin/python3
"""Merges the results.csv files of several rounds of one raytrace-bench plan into one: for each
case, the whole row of the round whose median time is the median of the rounds' medians.

    bench/merge_rounds.py OUT.csv ROUND.csv ROUND.csv [ROUND.csv ...]

On a shared machine a slow spell of a minute falls on one round of a case and is outvoted by the
others (scripts/bench-lavapipes --rounds runs the rounds of both lavapipes in turn). A row is
kept whole, so its min, max, runs and load average stay those of the round it came from. Every
round must be the same plan from the same build on the same drivers (its plan, commit and driver
columns); a case that some rounds skipped (--max-case-minutes) takes the median of the rounds
that ran it. Rows keep the first round's order. OUT.csv is written whole or not at all.
Exit codes: 0 done, 1 the output could not be written, 2 bad input (the message names the file
and line)."""
import csv
import os
import sys
import tempfile

# What a case is; every other column is what was measured.
CASE = ["plan", "group", "scene", "width", "height", "spheres", "lights", "peer", "device", "driver",
        "threads", "method", "accel", "reference_method", "spp", "threshold"]


class BadInput(Exception):
    pass


def read_round(path):
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            header = reader.fieldnames
            if not header:
                raise BadInput(f"{path}: empty: no header line")
            missing = [c for c in CASE + ["commit", "median_ms"] if c not in header]
            if missing:
                raise BadInput(f"{path}:1: not a raytrace-bench results.csv: no column {', '.join(missing)}")
            rows = []
            for row in reader:
                try:
                    median = float(row["median_ms"])
                except (TypeError, ValueError):
                    raise BadInput(f"{path}:{reader.line_num}: median_ms is {row['median_ms']!r}, not a number")
                rows.append((tuple(row[c] for c in CASE), median, row))
            return header, rows
    except OSError as e:
        raise BadInput(f"{path}: {e.strerror}")


def merge(paths):
    rounds = [(path,) + read_round(path) for path in paths]
    first_path, header, first_rows = rounds[0]
    for path, other_header, rows in rounds[1:]:
        if other_header != header:
            raise BadInput(f"{path}:1: its columns differ from {first_path}'s")
    builds = {(row["plan"], row["commit"]): path for path, _, rows in rounds for _, _, row in rows}
    if len(builds) > 1:
        (a, a_path), (b, b_path) = list(builds.items())[:2]
        raise BadInput(f"{b_path}: plan {b[0]} at commit {b[1]}, but {a_path} is plan {a[0]} at commit "
                       f"{a[1]}: rounds must be one plan from one build")
    drivers = {path: {row["driver"] for _, _, row in rows} for path, _, rows in rounds}
    for path, _, _ in rounds[1:]:
        if drivers[path] != drivers[first_path]:
            here = "; ".join(sorted(drivers[path] - drivers[first_path])) or "none"
            there = "; ".join(sorted(drivers[first_path] - drivers[path])) or "none"
            raise BadInput(f"{path}: driver {here}, where {first_path} has {there}: merge one driver's rounds")
    order, candidates = [], {}
    for _, _, rows in rounds:
        for case, median, row in rows:
            if case not in candidates:
                order.append(case)
                candidates[case] = []
            candidates[case].append((median, row))
    merged = []
    for case in order:
        ranked = sorted(candidates[case], key=lambda c: c[0])
        merged.append(ranked[(len(ranked) - 1) // 2][1])
    return header, merged


def write_atomically(path, header, rows):
    folder = os.path.dirname(os.path.abspath(path))
    descriptor, temporary = tempfile.mkstemp(prefix=".merge_rounds.", dir=folder)
    try:
        with os.fdopen(descriptor, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=header, lineterminator="\n")
            writer.writeheader()
            writer.writerows(rows)
        os.replace(temporary, path)
    except BaseException:
        os.unlink(temporary)
        raise


def main(argv):
    if argv[:1] in (["-h"], ["--help"]):
        print(__doc__)
        return 0
    if len(argv) < 3:
        print("usage: bench/merge_rounds.py OUT.csv ROUND.csv ROUND.csv [ROUND.csv ...]", file=sys.stderr)
        return 2
    out, paths = argv[0], argv[1:]
    try:
        header, rows = merge(paths)
    except BadInput as e:
        print(f"merge_rounds.py: {e}", file=sys.stderr)
        return 2
    try:
        write_atomically(out, header, rows)
    except OSError as e:
        print(f"merge_rounds.py: {out}: cannot write: {e.strerror}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
