"""CTest layering_folder_order: no header of include/pcaprm includes one of a folder above its own.

The folders, bottom to top (docs/design.md, "Folders"): a header may include headers of its own
folder and of the folders below it, never above. Subfolders belong to their folder
(robots/tx90_sah is robots, apps/impl is apps). The umbrella pcaprm.hpp is the core's: it may
include the core folders (up to planner) and nothing above.

    python3 check_layering.py INCLUDE_DIR        prints every violation, exits 1 if any
    python3 check_layering.py --self-test        checks that a tree with an upward include and
                                                 one with an unknown folder are refused
"""
import os
import re
import sys
import tempfile

# Bottom to top. The base headers (error.hpp, random.hpp) are below everything.
ORDER = [
    "(base)",     # error.hpp, random.hpp
    "io",         # bounded file reading
    "settings",   # the settings registry's machinery
    "space",      # configuration spaces
    "pca",        # incremental PCA
    "region",     # regions, boxes, balls
    "neighbors",  # nanoflann adaptor
    "validity",   # checker concepts, motion validators
    "roadmap",    # Boost.Graph roadmap
    "sampling",   # the strategies
    "planner",    # region PRM (the core ends here)
    "geometry",   # shapes, meshes, bounds, the analytic narrow phase, covering spheres
    "robots",     # the robot protocol, robots/tx90_sah
    "urdf",       # robots from URDF + SRDF
    "collision",  # the FCL checkers, the lanes tier, certified motions
    "tasks",      # the paper's tasks
    "scenarios",  # synthetic problems
    "ompl",       # OMPL adaptors
    "apps",       # file formats, programs' plumbing, planning setups
]
BASE = {"error.hpp", "random.hpp"}
UMBRELLA = {"pcaprm.hpp": "planner"}  # top-level umbrella: the highest folder it may include

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def folder_of(rel):
    """The folder of a path relative to include/pcaprm, or None for an unknown one."""
    parts = rel.split("/")
    if len(parts) == 1:
        if parts[0] in BASE:
            return "(base)"
        return None
    return parts[0] if parts[0] in ORDER else None


def check(root):
    problems = []
    for d, _, files in os.walk(root):
        for f in sorted(files):
            if not f.endswith((".hpp", ".ipp", ".h")):
                continue
            path = os.path.join(d, f)
            rel = os.path.relpath(path, root).replace(os.sep, "/")
            if rel in UMBRELLA:
                mine = UMBRELLA[rel]
            else:
                mine = folder_of(rel)
                if mine is None:
                    problems.append(f"{rel}: in a folder the layering does not know "
                                    f"(add it to ORDER in {os.path.basename(__file__)})")
                    continue
            with open(path, encoding="utf-8") as text:
                for n, line in enumerate(text, 1):
                    m = INCLUDE.match(line)
                    if not m:
                        continue
                    inc = m.group(1)
                    target = (inc[len("pcaprm/"):] if inc.startswith("pcaprm/")
                              else os.path.normpath(os.path.join(os.path.dirname(rel), inc))
                              .replace(os.sep, "/"))
                    theirs = folder_of(target)
                    if theirs is None:
                        problems.append(f"{rel}:{n}: includes \"{inc}\", in no known folder")
                    elif ORDER.index(theirs) > ORDER.index(mine):
                        problems.append(f"{rel}:{n}: includes \"{inc}\": {theirs}/ is above "
                                        f"{mine}/ in the folder order")
    return problems


def self_test():
    with tempfile.TemporaryDirectory() as t:
        def write(rel, text):
            p = os.path.join(t, rel)
            os.makedirs(os.path.dirname(p), exist_ok=True)
            with open(p, "w", encoding="utf-8") as f:
                f.write(text)
        write("error.hpp", "#pragma once\n")
        write("space/box_space.hpp", '#include "../error.hpp"\n')
        write("robots/robot.hpp", '#include "../geometry/shapes.hpp"\n')
        write("geometry/shapes.hpp", '#include "../error.hpp"\n')
        assert check(t) == [], check(t)
        write("geometry/shapes.hpp", '#include "pcaprm/collision/fcl_checker.hpp"\n')
        up = check(t)
        assert len(up) == 1 and "collision/ is above geometry/" in up[0], up
        write("geometry/shapes.hpp", "\n")
        write("gadgets/x.hpp", "\n")
        unknown = check(t)
        assert len(unknown) == 1 and "a folder the layering does not know" in unknown[0], unknown
    print("self-test ok")


if __name__ == "__main__":
    if sys.argv[1:] == ["--self-test"]:
        self_test()
        sys.exit(0)
    problems = check(sys.argv[1])
    for p in problems:
        print(p)
    if problems:
        print(f"layering: {len(problems)} includes run up the folder order")
        sys.exit(1)
    print("layering-ok: no include runs up the folder order")
