#!/usr/bin/env python3
"""Writes a copy of a scene file with N small boxes added far from the robot (issue 19, item 6:
the FCL checker's broad phase; docs/benchmarks.md, "Obstacle count (broad phase)").

    python3 benchmarks/add_far_obstacles.py data/tasks/t-object.json 5000 /tmp/t-object-far.json

The boxes (sides 1-4 cm, random yaw) are spread uniformly in a 10 m cube centred 50 m from the
origin along x (--distance), from a fixed seed (--seed), named far-0, far-1, ... The scene's
other fields are copied unchanged; "name" gets "+N-far". The output must not be in data/.
"""
import argparse
import json
import math
import random
import sys


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scene")
    ap.add_argument("count", type=int)
    ap.add_argument("out")
    ap.add_argument("--distance", type=float, default=50.0)
    ap.add_argument("--seed", type=int, default=19)
    a = ap.parse_args()
    if not 0 <= a.count <= 1_000_000:
        print(f"error: count {a.count}: must be in [0, 1000000]", file=sys.stderr)
        return 2
    with open(a.scene, encoding="utf-8") as f:
        scene = json.load(f)
    rng = random.Random(a.seed)
    for k in range(a.count):
        scene["obstacles"].append({
            "name": f"far-{k}",
            "shape": "box",
            "size": [rng.uniform(0.01, 0.04) for _ in range(3)],
            "pose": {"position": [a.distance + rng.uniform(-5, 5), rng.uniform(-5, 5),
                                  rng.uniform(-5, 5)],
                     "rotation": {"axis": [0.0, 0.0, 1.0], "angle": rng.uniform(-math.pi, math.pi)}},
        })
    scene["name"] = f"{scene.get('name', 'scene')}+{a.count}-far"
    with open(a.out, "w", encoding="utf-8") as f:
        json.dump(scene, f, indent=1)
        f.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
