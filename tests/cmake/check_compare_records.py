"""Self-test of benchmarks/compare_records.py: two copies of one run agree (exit 0), a changed
count or a missing run is found (exit 1), a time is not compared, a bad file is refused (exit 2).
Usage: check_compare_records.py COMPARE_RECORDS.py WORK_DIR"""
import json
import pathlib
import subprocess
import sys

tool, work = sys.argv[1], pathlib.Path(sys.argv[2])
work.mkdir(parents=True, exist_ok=True)
runs = [{"task": "t-object", "sampler": "pca", "profile": "strict", "run": i, "seed": 10 + i,
         "samples": 100 + i, "solved": True, "time_s": 0.1 * i} for i in range(3)]


def write(name, rs):
    p = work / name
    p.write_text(json.dumps({"config": {}, "date": name, "host": "x", "runs": rs}))
    return str(p)


def code(a, b, *extra):
    return subprocess.run([sys.executable, tool, a, b, *extra], capture_output=True).returncode


a = write("a.json", runs)
same = write("b.json", [dict(r, time_s=9.0) for r in runs])  # times differ only
changed = write("c.json", [dict(r, samples=r["samples"] + (r["run"] == 1)) for r in runs])
missing = write("d.json", runs[:2])
(work / "bad.json").write_text("{")
checks = [code(a, same) == 0, code(a, changed) == 1, code(a, missing) == 1,
          code(a, str(work / "bad.json")) == 2,
          code(a, write("e.json", [dict(r, sampler="ompl-x") for r in runs]), "--skip-planners",
               "^ompl") == 1]
print("compare-records-ok" if all(checks) else f"FAILED {checks}")
