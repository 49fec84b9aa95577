#!/usr/bin/env python3
"""Side-by-side check of two runs of one benchmark (bench_table1 or bench_mbm --json): the same
runs with the same records, field by field, times aside (every field ending in _s, and the
files' date and host). What a refactor must leave unchanged (docs/benchmarks.md, "One stack").

  compare_records.py BEFORE.json AFTER.json [--skip-planners REGEX]

--skip-planners leaves out the runs of planners whose result depends on time (bench_mbm's OMPL
planners stop at a time budget). Exit 0 when the records agree, 1 when not (the first
differences printed), 2 on bad input."""
import argparse
import json
import re
import sys


def load(path):
    try:
        with open(path) as f:
            runs = json.load(f)["runs"]
    except (OSError, ValueError, KeyError, TypeError) as e:
        print(f"error: {path}: not a benchmark's JSON records ({e})", file=sys.stderr)
        sys.exit(2)
    return runs


def key(r):
    return (r.get("task", r.get("problem")), r.get("sampler", r.get("planner")),
            r.get("profile", ""), r["run"], r["seed"])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("before")
    ap.add_argument("after")
    ap.add_argument("--skip-planners", default=None)
    a = ap.parse_args()
    skip = re.compile(a.skip_planners) if a.skip_planners else None
    runs = []
    for path in (a.before, a.after):
        rs = [r for r in load(path)
              if not (skip and skip.search(str(r.get("planner", r.get("sampler", "")))))]
        runs.append({key(r): r for r in rs})
    before, after = runs
    bad = []
    if set(before) != set(after):
        bad.append(f"different runs: {len(set(before) - set(after))} only before, "
                   f"{len(set(after) - set(before))} only after")
    fields = 0
    for k in sorted(set(before) & set(after), key=str):
        b, c = before[k], after[k]
        for f in sorted(set(b) | set(c)):
            if f.endswith("_s"):
                continue
            fields += 1
            if b.get(f) != c.get(f):
                bad.append(f"{k}: {f}: {b.get(f)!r} before, {c.get(f)!r} after")
    print(f"{len(set(before) & set(after))} runs, {fields} fields compared (times aside): "
          f"{'the same' if not bad else str(len(bad)) + ' differences'}")
    for line in bad[:20]:
        print("  " + line)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
