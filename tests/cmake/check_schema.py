"""Validates the shipped task files and the first JSON example of docs/scene-format.md against
data/scene.schema.json, and checks that the schema refuses a few files the reader refuses.
Usage: check_schema.py SCHEMA DATA_DIR SCENE_FORMAT_MD (DATA_DIR/tasks/*.json, DATA_DIR/examples/*.json)"""
import copy
import json
import pathlib
import re
import sys

import jsonschema

schema = json.loads(pathlib.Path(sys.argv[1]).read_text())
validator = jsonschema.Draft202012Validator(schema)
data = pathlib.Path(sys.argv[2])
files = (sorted(data.glob("tasks/*.json")) + sorted(data.glob("examples/*.json")) +
         sorted(data.glob("mbm/*/*.json")) +
         sorted((data.parent / "tests" / "data" / "scenes").glob("*.json")))
assert files, "no task files"
docs = pathlib.Path(sys.argv[3]).read_text()
example = json.loads(re.search(r"```json\n(.*?)```", docs, re.S).group(1))
good = [(str(f), json.loads(f.read_text())) for f in files] + [("docs example", example)]
for name, scene in good:
    errors = list(validator.iter_errors(scene))
    assert not errors, f"{name}: {errors[0].message} at {list(errors[0].path)}"
# The schema refuses what the reader refuses.
bad = []
s = copy.deepcopy(example); s["obstacles"][0]["shape"] = "cone"; bad.append(("unknown shape", s))
s = copy.deepcopy(example); s["obstacles"][0]["size"][1] = -0.1; bad.append(("negative size", s))
s = copy.deepcopy(example); s["query"]["goal"]["controls"][3] = 1.5; bad.append(("control > 1", s))
s = copy.deepcopy(example); s["obstacle"] = s.pop("obstacles"); bad.append(("unknown field", s))
s = copy.deepcopy(example); s["robot"]["base"]["yaw"] = 1.0; bad.append(("yaw and yaw_deg", s))
s = copy.deepcopy(example); s["obstacles"][0] = {"name": "m", "shape": "mesh", "pose": {"position": [0, 0, 0]}}
bad.append(("mesh without a file", s))
s = copy.deepcopy(example); s["query"]["goal"] = {"wrist": {"position": [0, 0, 1], "branch": 9}, "hand": [0.5] * 5}
bad.append(("wrist branch 9", s))
s = copy.deepcopy(example); s["planner"]["settings"]["colour"] = "red"; bad.append(("unknown setting", s))
s = copy.deepcopy(example); s["planner"]["settings"]["k_vs"] = 1.5; bad.append(("k_vs 1.5", s))
s = copy.deepcopy(example); s["planner"]["profiles"]["fast"] = {"settings": {"k_vs": 5}}; bad.append(("profile fast", s))
s = copy.deepcopy(example); s["planner"]["profiles"]["strict"]["gaussian"] = {}; bad.append(("profile rows gaussian", s))
# A URDF robot's file (the Panda's example): the schema refuses what the reader refuses there too.
panda = json.loads((data / "examples" / "panda-bookshelf.json").read_text())
s = copy.deepcopy(panda); del s["robot"]["srdf"]; bad.append(("group without an SRDF", s))
s = copy.deepcopy(panda); s["robot"]["joints"] = ["panda_joint1"]; bad.append(("group and joints", s))
s = copy.deepcopy(panda); s["query"]["goal"] = {"pose": [1, 2, 3]}; bad.append(("unknown query form", s))
s = copy.deepcopy(panda); s["query"]["goal"] = {"tip": {"rotation": {"axis": [0, 0, 1], "angle": 0}}}
bad.append(("tip without a position", s))
s = copy.deepcopy(panda); s["robot"]["allowed_collisions"] = [["panda_hand"]]
bad.append(("allowed pair of one name", s))
s = copy.deepcopy(panda); s["robot"]["allowed_collisions"] = {"panda_hand": "Can1"}
bad.append(("allowed pairs as an object", s))
for name, scene in bad:
    assert list(validator.iter_errors(scene)), f"the schema accepts a scene with a {name}"
print(f"{len(good)} scene files follow the schema; {len(bad)} bad ones are refused")
