#!/usr/bin/env python3
"""Convert MotionBenchMaker Panda problems into pcaprm-scene/1 files (one per problem).

Usage:
  mbm_to_scene.py --out DIR [INPUT ...] [--problems problems.tar.bz2]
                  [--classes a,b] [--first N] [--robot-dir DIR] [--source TEXT]

INPUT is a problem's scene and request files (<class>_panda/sceneNNNN.yaml and
requestNNNN.yaml), a class folder (<class>_panda/, its sceneNNNN.yaml + requestNNNN.yaml), or a
folder of class folders (the tarball's problems/). --problems reads VAMP's problems.tar.bz2 as it
is (tarfile, nothing extracted to disk). Each problem becomes DIR/<class>-NNNN.json, the class
being the folder's name without "_panda" (cage_panda/scene0001.yaml -> cage-0001.json).
--classes keeps the named classes, --first N the N lowest-numbered problems of each class.

The formats (MoveIt messages as YAML, ../shared/reference/mbm-panda/README.md; keys read by
name, in any order):
- scene (moveit_msgs/PlanningScene): world.collision_objects[], each with an id, primitives[]
  {type, dimensions} and as many primitive_poses[] {position, orientation = x y z w}; an optional
  object pose, composed as pose * primitive_pose. box dimensions = the 3 full side lengths
  ("size"); cylinder = [height, radius], axis along the local z, centred; sphere = [radius].
  Quaternions are normalised; a zero or non-finite one is refused. An object with several
  primitives gives the obstacles id, id#1, id#2, ... Meshes and planes are refused (none occur).
  A header.frame_id must be "", "world" or panda_link0 (the robot base, at the world origin).
- request (moveit_msgs/MotionPlanRequest): start_state.joint_state {name, position}, the goal
  goal_constraints[0].joint_constraints [{joint_name, position}] (tolerances are not used: the
  goal is the position). Joints are matched by name against the URDF's chain panda_link0 ->
  panda_link8 (the SRDF group panda_arm) and must lie within its hard limits
  (<limit lower upper>, not the safety controller's). The start's finger joints
  (panda_finger_joint1/2 at 0.065) are fixed joints of the shipped URDF (fingers at +-0.065 m):
  they are not planned and are left out of the scene, after checking that the value is the one
  the URDF fixes them at (the offset of the joint's origin along its axis); any other value
  would describe another hand and is refused. Position, orientation and other constraint kinds
  in the goal are refused.

Output: "robot" names the URDF and SRDF of --robot-dir (default: this repository's
data/robots/panda) relative to the output folder, group panda_arm; obstacles in the file's order;
query init and goal as {"joints": {...}} in the group's order; "reference.source" says where the
problem comes from (--source, with {class} and {number} replaced). Numbers are written as Python
reads them (repr: the shortest text that reads back to the same double), sizes and positions as
in the YAML.

Bad input stops it before anything is written, with exit code 2 and one line on stderr,
"FILE: FIELD: problem" (FIELD a path like /world/collision_objects/3/primitives/0/type; FILE:LINE
for YAML syntax errors): not YAML, a missing or wrong field, a scene without its request or a
request without its scene, an unknown joint or primitive type, a value outside the joint limits,
a frame other than the world, a non-regular file (FIFO, folder, device: refused without being
opened), a file above 16 MB, an empty problem folder. All problems are read and checked first;
then every output is written to a temporary file in DIR and renamed over its target. A start or
goal in collision is not checked here: pcaprm_plan checks it on the exact geometry and names the
bodies. docs/mbm.md has the conventions and the measurements; docs/errors.md lists the messages.
Python 3 standard library plus PyYAML (Debian: python3-yaml).
"""
import argparse
import json
import math
import os
import re
import stat
import sys
import tarfile
import tempfile
import xml.etree.ElementTree as ET

MAX_BYTES = 16 * 1024 * 1024          # one YAML file
MAX_DEPTH = 100                       # nesting levels of a YAML file (MoveIt messages: < 10)
MAX_TOTAL_BYTES = 256 * 1024 * 1024   # the problems selected from an archive, read into memory
WORLD_FRAMES = ("", "world", "panda_link0")
GROUP = "panda_arm"
BASE_LINK, TIP_LINK = "panda_link0", "panda_link8"
FIXED_TOL = 1e-9
HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_ROBOT_DIR = os.path.normpath(os.path.join(HERE, "..", "robots", "panda"))
DEFAULT_SOURCE = ("MotionBenchMaker (Chamzas et al., RA-L 2022), {class} problem {number}, "
                  "as distributed with VAMP (resources/panda/problems.tar.bz2, commit f6de6a72)")
PROBLEM_FILE = re.compile(r"^(scene|request)(\d{4})\.yaml$")
CLASS_FOLDER = re.compile(r"^(.+)_panda$")


class Refused(Exception):
    """Bad input: one line for stderr."""


def one_line(e):
    lines = str(e).strip().splitlines()
    return lines[0].rstrip(":") if lines else type(e).__name__


def refuse(file, field, problem):
    raise Refused(f"{file}: {field}: {problem}" if field else f"{file}: {problem}")


# ---------------------------------------------------------------------------------------------
# YAML: PyYAML's safe loader (the C parser when there is one), refusing duplicate keys, and
# reading floats without a dot (1e-05: YAML 1.2, as C++ writers such as yaml-cpp may write them)
# as numbers, not as text (PyYAML follows YAML 1.1 there).
try:
    import yaml
except ImportError:  # pragma: no cover - a missing dependency is one line too
    yaml = None

if yaml is not None:
    _Base = getattr(yaml, "CSafeLoader", yaml.SafeLoader)

    class Loader(_Base):  # pylint: disable=too-many-ancestors
        pass

    def _mapping(loader, node, deep=False):
        keys = set()
        for k, _ in node.value:
            key = loader.construct_object(k, deep=deep)
            if key in keys:
                raise yaml.constructor.ConstructorError(
                    None, None, f"duplicate key '{key}'", k.start_mark)
            keys.add(key)
        return yaml.constructor.SafeConstructor.construct_mapping(loader, node, deep=deep)

    Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _mapping)
    Loader.add_implicit_resolver(
        "tag:yaml.org,2002:float",
        re.compile(r"^[-+]?[0-9]+[eE][-+]?[0-9]+$"), list("-+0123456789"))


def parse_yaml(name, data):
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        refuse(name, None, f"not UTF-8 text (byte {e.start})")
    try:
        # The nesting depth first, from the event stream (iterative): the C composer recurses
        # once per level and a deep enough file would crash the interpreter.
        depth = 0
        for ev in yaml.parse(text, Loader=Loader):
            if isinstance(ev, (yaml.MappingStartEvent, yaml.SequenceStartEvent)):
                depth += 1
                if depth > MAX_DEPTH:
                    raise Refused(f"{name}:{ev.start_mark.line + 1}: not valid YAML for a MoveIt "
                                  f"message: nested deeper than {MAX_DEPTH} levels")
            elif isinstance(ev, (yaml.MappingEndEvent, yaml.SequenceEndEvent)):
                depth -= 1
        doc = yaml.load(text, Loader=Loader)  # nosec: a safe loader
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None) or getattr(e, "context_mark", None)
        problem = getattr(e, "problem", None) or str(e).splitlines()[0]
        where = f"{name}:{mark.line + 1}" if mark is not None else name
        raise Refused(f"{where}: not valid YAML: {problem}") from None
    if not isinstance(doc, dict):
        refuse(name, "/", "expected a YAML mapping (a MoveIt message), got "
               + ("an empty file" if doc is None else type(doc).__name__))
    return doc


# ---------------------------------------------------------------------------------------------
# Files: stat first (a FIFO or a device is refused without being opened), then read.
def describe_mode(mode):
    for test, what in ((stat.S_ISDIR, "a folder"), (stat.S_ISFIFO, "a FIFO"),
                       (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"),
                       (stat.S_ISSOCK, "a socket")):
        if test(mode):
            return what
    return "not a regular file"


def stat_file(path):
    try:
        st = os.stat(path)
    except OSError as e:
        refuse(path, None, f"cannot read the file ({e.strerror})")
    if not stat.S_ISREG(st.st_mode):
        refuse(path, None, f"not a regular file ({describe_mode(st.st_mode)})")
    if st.st_size > MAX_BYTES:
        refuse(path, None, f"{st.st_size} bytes, above the {MAX_BYTES} byte limit")
    return st


def read_file(path):
    stat_file(path)
    # Opened without blocking and checked again on the descriptor: a file replaced by a FIFO
    # after the stat must not hang the program.
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0))
    except OSError as e:
        refuse(path, None, f"cannot read the file ({e.strerror})")
    try:
        with os.fdopen(fd, "rb") as f:
            st = os.fstat(f.fileno())
            if not stat.S_ISREG(st.st_mode):
                refuse(path, None, f"not a regular file ({describe_mode(st.st_mode)})")
            data = f.read(MAX_BYTES + 1)
    except OSError as e:
        refuse(path, None, f"cannot read the file ({e.strerror})")
    if len(data) > MAX_BYTES:
        refuse(path, None, f"above the {MAX_BYTES} byte limit")
    return data


# ---------------------------------------------------------------------------------------------
# The robot: the group's joints (the chain panda_link0 -> panda_link8) and their hard limits, the
# fixed joints' values, from the URDF.
def read_robot(urdf):
    data = read_file(urdf)
    try:
        root = ET.fromstring(data)
    except ET.ParseError as e:
        raise Refused(f"{urdf}:{e.position[0]}: malformed XML") from None
    parent_joint = {}
    for j in root.iter("joint"):
        parent, child = j.find("parent"), j.find("child")
        if parent is None or child is None:
            continue
        parent_joint[child.get("link")] = (j, parent.get("link"))
    chain, link, seen = [], TIP_LINK, set()
    while link != BASE_LINK:
        if link not in parent_joint or link in seen:
            refuse(urdf, None, f"no chain of joints from {BASE_LINK} to {TIP_LINK} "
                   f"(the group {GROUP})")
        seen.add(link)
        j, link = parent_joint[link]
        chain.append(j)
    chain.reverse()

    def floats(j, element, attribute, n):
        e = j.find(element)
        text_ = "0 " * n if e is None or e.get(attribute) is None else e.get(attribute)
        try:
            v = [float(x) for x in text_.split()]
        except ValueError:
            v = []
        if len(v) != n or not all(math.isfinite(x) for x in v):
            refuse(urdf, f"<joint name=\"{j.get('name')}\"> <{element} {attribute}>",
                   f"expected {n} finite number{'s' if n > 1 else ''}, got '{text_}'")
        return v

    joints = {}  # the group's movable joints, in chain order: name -> (lower, upper)
    fixed = {}   # fixed joints: name -> the value they are fixed at
    for j in root.iter("joint"):
        if j.get("type") == "fixed":
            xyz, axis = floats(j, "origin", "xyz", 3), floats(j, "axis", "xyz", 3)
            fixed[j.get("name")] = sum(p * q for p, q in zip(xyz, axis))
    for j in chain:
        if j.get("type") == "fixed":
            continue
        limit = j.find("limit")
        if limit is None or limit.get("lower") is None or limit.get("upper") is None:
            refuse(urdf, f"<joint name=\"{j.get('name')}\">", "no <limit lower upper>")
        lower, upper = floats(j, "limit", "lower", 1)[0], floats(j, "limit", "upper", 1)[0]
        joints[j.get("name")] = (lower, upper)
    all_joints = {j.get("name") for j in root.iter("joint")}
    return joints, fixed, all_joints


# ---------------------------------------------------------------------------------------------
# Reading the messages: every access names the field.
def field(name, v, at, key):
    if not isinstance(v, dict):
        refuse(name, at or "/", f"expected a mapping, got {kind(v)}")
    if key not in v:
        refuse(name, at or "/", f"missing field '{key}'")
    return v[key]


def kind(v):
    if v is None:
        return "nothing"
    return {bool: "a boolean", int: "a number", float: "a number", str: "text",
            list: "a list", dict: "a mapping"}.get(type(v), type(v).__name__)


def number(name, v, at):
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        refuse(name, at, f"expected a number, got {kind(v)}"
               + (f" '{v}'" if isinstance(v, str) else ""))
    try:
        x = float(v)
    except OverflowError:
        x = math.inf
    if not math.isfinite(x):
        text_ = str(v)
        refuse(name, at, "must be a finite number, got "
               + (text_ if len(text_) <= 40 else text_[:20] + f"... ({len(text_)} digits)"))
    return x


def numbers(name, v, at, n):
    if not isinstance(v, list) or len(v) != n:
        refuse(name, at, f"expected a list of {n} numbers, got "
               + (f"{len(v)}" if isinstance(v, list) else kind(v)))
    return [number(name, x, f"{at}/{i}") for i, x in enumerate(v)]


def text(name, v, at):
    if not isinstance(v, str):
        refuse(name, at, f"expected text, got {kind(v)}")
    return v


def seq(name, v, at):
    if not isinstance(v, list):
        refuse(name, at, f"expected a list, got {kind(v)}")
    return v


def quaternion(name, v, at):
    q = numbers(name, v, at, 4)
    n = math.sqrt(sum(x * x for x in q))
    if n == 0.0:
        refuse(name, at, "must not be zero (x y z w)")
    if not math.isfinite(n):
        refuse(name, at, "its norm overflows")
    return [x / n for x in q]


def q_mul(a, b):
    x1, y1, z1, w1 = a
    x2, y2, z2, w2 = b
    return [w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2]


def q_rotate(q, v):
    x, y, z, w = q
    r = q_mul(q_mul(q, [v[0], v[1], v[2], 0.0]), [-x, -y, -z, w])
    return r[:3]


def pose(name, v, at):
    p = numbers(name, field(name, v, at, "position"), at + "/position", 3)
    q = quaternion(name, field(name, v, at, "orientation"), at + "/orientation")
    return p, q


def check_frame(name, v, at):
    if isinstance(v, dict) and "header" in v:
        h = v["header"]
        frame = text(name, field(name, h, at + "/header", "frame_id"), at + "/header/frame_id") \
            if isinstance(h, dict) and "frame_id" in h else ""
        if frame.lstrip("/") not in WORLD_FRAMES:
            refuse(name, at + "/header/frame_id",
                   f"frame '{frame}' is not the world ('', 'world' or the robot base "
                   f"'{BASE_LINK}', at the world origin)")


DIMENSIONS = {"box": 3, "cylinder": 2, "sphere": 1}


def obstacles(name, scene):
    if "robot_model_name" in scene and scene["robot_model_name"] not in ("panda", ""):
        refuse(name, "/robot_model_name", f"robot '{scene['robot_model_name']}' is not the panda")
    world = field(name, scene, "", "world")
    objects = seq(name, field(name, world, "/world", "collision_objects"),
                  "/world/collision_objects")
    out, names = [], set()
    for i, o in enumerate(objects):
        at = f"/world/collision_objects/{i}"
        oid = text(name, field(name, o, at, "id"), at + "/id")
        if not oid:
            refuse(name, at + "/id", "must not be empty")
        check_frame(name, o, at)
        for k in ("meshes", "planes"):
            if o.get(k):
                refuse(name, f"{at}/{k}", f"{k} are not converted (boxes, cylinders, spheres)")
        prims = seq(name, field(name, o, at, "primitives"), at + "/primitives")
        poses = seq(name, field(name, o, at, "primitive_poses"), at + "/primitive_poses")
        if len(prims) != len(poses):
            refuse(name, at + "/primitive_poses",
                   f"{len(poses)} poses for {len(prims)} primitives")
        if not prims:
            refuse(name, at + "/primitives", "no primitive (an empty object)")
        base = pose(name, o["pose"], at + "/pose") if "pose" in o else None
        for k, (prim, pp) in enumerate(zip(prims, poses)):
            pat = f"{at}/primitives/{k}"
            shape = text(name, field(name, prim, pat, "type"), pat + "/type")
            if shape == "mesh":
                refuse(name, pat + "/type", "meshes are not converted (boxes, cylinders, spheres)")
            if shape not in DIMENSIONS:
                refuse(name, pat + "/type",
                       f"unknown primitive type '{shape}' (box, cylinder, sphere)")
            dims = numbers(name, field(name, prim, pat, "dimensions"), pat + "/dimensions",
                           DIMENSIONS[shape])
            raw = prim["dimensions"]
            for d, x in enumerate(dims):
                if x <= 0:
                    refuse(name, f"{pat}/dimensions/{d}", f"must be > 0, got {raw[d]}")
            p, q = pose(name, pp, f"{at}/primitive_poses/{k}")
            if base is not None:
                bp, bq = base
                p = [a + b for a, b in zip(bp, q_rotate(bq, p))]
                q = q_mul(bq, q)
            obstacle_name = oid if k == 0 else f"{oid}#{k}"
            if obstacle_name in names:
                refuse(name, at + "/id", f"duplicate obstacle name '{obstacle_name}'")
            names.add(obstacle_name)
            ob = {"name": obstacle_name, "shape": shape}
            if shape == "box":
                ob["size"] = dims
            elif shape == "cylinder":
                ob["height"], ob["radius"] = dims
            else:
                ob["radius"] = dims[0]
            ob["pose"] = {"position": p, "rotation": {"quaternion_xyzw": q}}
            out.append(ob)
    return out


def check_limits(name, at, joint, x, robot):
    lo, hi = robot[0][joint]
    if not lo <= x <= hi:
        refuse(name, at, f"{joint} = {x!r} is outside the URDF's limits [{lo!r}, {hi!r}]")


def query(name, request, robot):
    joints, fixed, all_joints = robot
    if "group_name" in request and request["group_name"] != GROUP:
        refuse(name, "/group_name", f"group '{request['group_name']}' is not {GROUP}")
    at = "/start_state/joint_state"
    js = field(name, field(name, request, "", "start_state"), "/start_state", "joint_state")
    names = seq(name, field(name, js, at, "name"), at + "/name")
    values = seq(name, field(name, js, at, "position"), at + "/position")
    if len(names) != len(values):
        refuse(name, at + "/position", f"{len(values)} positions for {len(names)} joint names")
    start = {}
    for i, (j, v) in enumerate(zip(names, values)):
        j = text(name, j, f"{at}/name/{i}")
        x = number(name, v, f"{at}/position/{i}")
        if j in start or (j in fixed and j in names[:i]):
            refuse(name, f"{at}/name/{i}", f"joint '{j}' given twice")
        if j in joints:
            check_limits(name, f"{at}/position/{i}", j, x, robot)
            start[j] = x
        elif j in fixed:
            # A fixed joint of the URDF (the fingers): not planned, left out of the scene, but the
            # value must be the one the URDF fixes it at.
            if abs(x - fixed[j]) > FIXED_TOL:
                refuse(name, f"{at}/position/{i}",
                       f"{j} = {x!r}, but the URDF fixes this joint at {fixed[j]!r}")
        elif j in all_joints:
            refuse(name, f"{at}/name/{i}", f"joint '{j}' is not in the group {GROUP}")
        else:
            refuse(name, f"{at}/name/{i}", f"unknown joint '{j}' (the URDF's {GROUP} joints: "
                   + ", ".join(joints) + ")")
    for j in joints:
        if j not in start:
            refuse(name, at + "/name", f"missing joint '{j}'")
    goals = seq(name, field(name, request, "", "goal_constraints"), "/goal_constraints")
    if not goals:
        refuse(name, "/goal_constraints", "no goal")
    g = goals[0]
    gat = "/goal_constraints/0"
    if not isinstance(g, dict):
        refuse(name, gat, f"expected a mapping, got {kind(g)}")
    for k in sorted(g):
        if k not in ("joint_constraints", "name") and g[k]:
            refuse(name, f"{gat}/{k}", "only joint goals are converted (joint_constraints); "
                   f"{k} are not")
    jcs = seq(name, field(name, g, gat, "joint_constraints"), gat + "/joint_constraints")
    goal = {}
    for i, c in enumerate(jcs):
        cat = f"{gat}/joint_constraints/{i}"
        j = text(name, field(name, c, cat, "joint_name"), cat + "/joint_name")
        x = number(name, field(name, c, cat, "position"), cat + "/position")
        if j not in joints:
            refuse(name, cat + "/joint_name", f"unknown joint '{j}' (the URDF's {GROUP} joints: "
                   + ", ".join(joints) + ")")
        if j in goal:
            refuse(name, cat + "/joint_name", f"joint '{j}' given twice")
        check_limits(name, cat + "/position", j, x, robot)
        goal[j] = x
    for j in joints:
        if j not in goal:
            refuse(name, gat + "/joint_constraints", f"missing joint '{j}'")
    return ({j: start[j] for j in joints}, {j: goal[j] for j in joints})


# ---------------------------------------------------------------------------------------------
# Collecting the problems: (class, number) -> {"scene": (name, bytes), "request": (name, bytes)}.
class Problems:
    def __init__(self):
        self.items = {}

    def add(self, cls, num, what, name, loader):
        entry = self.items.setdefault((cls, num), {})
        if what in entry:
            also = "" if entry[what][0] == name else f" (also as {entry[what][0]})"
            refuse(name, None, f"{cls} problem {num} given twice{also}")
        entry[what] = (name, loader)


def class_of(path):
    folder = os.path.basename(os.path.dirname(os.path.abspath(path)))
    m = CLASS_FOLDER.match(folder)
    if not m:
        refuse(path, None, "cannot tell the problem's class: the folder must be named "
               "<class>_panda (as in problems.tar.bz2)")
    return m.group(1)


def add_file(problems, path):
    stat_file(path)
    m = PROBLEM_FILE.match(os.path.basename(path))
    if not m:
        refuse(path, None, "not a problem file (sceneNNNN.yaml or requestNNNN.yaml)")
    problems.add(class_of(path), m.group(2), m.group(1), path, lambda: read_file(path))


def add_folder(problems, path, nested=True):
    try:
        entries = sorted(os.listdir(path))
    except OSError as e:
        refuse(path, None, f"cannot read the folder ({e.strerror})")
    found = False
    for e in entries:
        if PROBLEM_FILE.match(e):
            add_file(problems, os.path.join(path, e))
            found = True
    if not found and nested:
        for e in entries:
            sub = os.path.join(path, e)
            if CLASS_FOLDER.match(e) and os.path.isdir(sub):
                found = add_folder(problems, sub, nested=False) or found
    if not found:
        refuse(path, None, "no problem files (<class>_panda/sceneNNNN.yaml + requestNNNN.yaml)")
    return found


def add_tarball(problems, path):
    stat_file_any_size(path)
    try:
        tar = tarfile.open(path, "r:*")
        members = tar.getmembers()
    except tarfile.ReadError:
        refuse(path, None, "not a readable tar archive (not a tar file, plain or gzip, bzip2 "
               "or xz compressed, or a damaged one)")
    except (tarfile.TarError, OSError, EOFError, ValueError) as e:
        refuse(path, None, f"not a readable tar archive ({one_line(e)})")
    found = False
    for m in members:
        base = m.name.rstrip("/").split("/")
        mm = PROBLEM_FILE.match(base[-1])
        cm = CLASS_FOLDER.match(base[-2]) if len(base) >= 2 else None
        if not mm or not cm:
            continue
        name = f"{path}:{m.name}"
        if not m.isfile():
            what = ("a symbolic link" if m.issym() else "a hard link" if m.islnk() else
                    "a folder" if m.isdir() else "a FIFO" if m.isfifo() else
                    "a device" if m.isdev() else "an entry of an unknown type")
            refuse(name, None, f"not a regular file ({what} in the archive)")
        if m.size > MAX_BYTES:
            refuse(name, None, f"{m.size} bytes, above the {MAX_BYTES} byte limit")
        problems.add(cm.group(1), mm.group(2), mm.group(1), name, TarMember(tar, m, name))
        found = True
    if not found:
        refuse(path, None, "no problem files (<class>_panda/sceneNNNN.yaml + requestNNNN.yaml)")


class TarMember:
    """A problem file in the archive, read by prefetch() (in archive order: a bz2 stream cannot
    seek back, so reading members out of order would decompress the archive again each time)."""

    def __init__(self, tar, member, name):
        self.tar, self.member, self.name, self.data = tar, member, name, None

    def __call__(self):
        return self.data


def prefetch(loaders):
    members = sorted((x for x in loaders if isinstance(x, TarMember)),
                     key=lambda x: (id(x.tar), x.member.offset_data))
    total = sum(x.member.size for x in members)
    if total > MAX_TOTAL_BYTES:
        refuse(members[0].tar.name, None, f"the selected problems hold {total} bytes, above the "
               f"{MAX_TOTAL_BYTES} byte limit (select fewer: --classes, --first)")
    for x in members:
        try:
            x.data = x.tar.extractfile(x.member).read(MAX_BYTES + 1)
        except (tarfile.TarError, OSError, EOFError, ValueError) as e:
            refuse(x.name, None, f"cannot read it from the archive ({one_line(e)})")


def stat_file_any_size(path):
    try:
        st = os.stat(path)
    except OSError as e:
        refuse(path, None, f"cannot read the file ({e.strerror})")
    if not stat.S_ISREG(st.st_mode):
        refuse(path, None, f"not a regular file ({describe_mode(st.st_mode)})")


# ---------------------------------------------------------------------------------------------
def dumps(x):
    return json.dumps(x, separators=(",", ":"), allow_nan=False, ensure_ascii=False)


def scene_text(name, robot_json, obs, init, goal, source):
    lines = ["{", f' "format": "pcaprm-scene/1",', f' "name": {dumps(name)},',
             f' "robot": {dumps(robot_json)},', ' "obstacles": [']
    lines += ["  " + dumps(o) + ("," if i + 1 < len(obs) else "") for i, o in enumerate(obs)]
    lines += [" ],", ' "query": {', f'  "init": {dumps({"joints": init})},',
              f'  "goal": {dumps({"joints": goal})}', " },",
              f' "reference": {dumps({"source": source})}', "}"]
    return "\n".join(lines) + "\n"


def convert(args):
    if yaml is None:
        raise Refused("mbm_to_scene.py: PyYAML is missing (Debian: apt-get install python3-yaml)")
    out = args.out
    try:
        st = os.stat(out)
    except OSError:
        refuse(out, None, "--out: the folder does not exist")
    if not stat.S_ISDIR(st.st_mode):
        refuse(out, None, "--out: not a folder")
    if args.first is not None and args.first < 1:
        refuse("--first", None, f"must be >= 1, got {args.first}")
    if not args.inputs and not args.problems:
        raise Refused("mbm_to_scene.py: nothing to convert (give problem files, folders or "
                      "--problems problems.tar.bz2)")
    urdf = os.path.join(args.robot_dir, "panda.urdf")
    srdf = os.path.join(args.robot_dir, "panda.srdf")
    for f in (urdf, srdf):
        if not os.path.exists(f):
            refuse(f, None, "missing (--robot-dir names the folder of panda.urdf and panda.srdf)")
    robot = read_robot(urdf)
    stat_file(srdf)
    rel = lambda p: os.path.relpath(os.path.abspath(p), os.path.abspath(out)).replace(os.sep, "/")
    robot_json = {"urdf": rel(urdf), "srdf": rel(srdf), "group": GROUP}

    problems = Problems()
    for path in args.inputs:
        try:
            st = os.stat(path)
        except OSError as e:
            refuse(path, None, f"cannot read the file ({e.strerror})")
        if stat.S_ISDIR(st.st_mode):
            add_folder(problems, path)
        else:
            add_file(problems, path)
    if args.problems:
        add_tarball(problems, args.problems)

    keys = sorted(problems.items)
    if args.classes:
        wanted = [c for c in args.classes.split(",") if c]
        present = sorted({c for c, _ in keys})
        for c in wanted:
            if c not in present:
                refuse("--classes", None, f"no problems of class '{c}' (found: "
                       + ", ".join(present) + ")")
        keys = [k for k in keys if k[0] in wanted]
    if args.first is not None:
        kept, count = [], {}
        for k in keys:
            count[k[0]] = count.get(k[0], 0) + 1
            if count[k[0]] <= args.first:
                kept.append(k)
        keys = kept

    # Read and check everything, then write.
    prefetch([loader for k in keys for _, loader in problems.items[k].values()])
    texts = []
    for cls, num in keys:
        entry = problems.items[(cls, num)]
        for what, other in (("scene", "request"), ("request", "scene")):
            if what not in entry:
                refuse(entry[other][0], None, f"{other} without its {what} "
                       f"({what}{num}.yaml missing)")
        sname, sload = entry["scene"]
        rname, rload = entry["request"]
        obs = obstacles(sname, parse_yaml(sname, size_checked(sname, sload())))
        init, goal = query(rname, parse_yaml(rname, size_checked(rname, rload())), robot)
        source = args.source.replace("{class}", cls).replace("{number}", num)
        name = f"{cls}-{num}"
        texts.append((os.path.join(out, name + ".json"),
                      scene_text(name, robot_json, obs, init, goal, source)))
    write_all(texts)
    return texts


def size_checked(name, data):
    if len(data) > MAX_BYTES:
        refuse(name, None, f"above the {MAX_BYTES} byte limit")
    return data


def write_all(texts):
    temps = []
    try:
        for target, body in texts:
            fd, tmp = tempfile.mkstemp(dir=os.path.dirname(target) or ".",
                                       prefix="." + os.path.basename(target) + ".",
                                       suffix=".tmp")
            temps.append((tmp, target))
            with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as f:
                f.write(body)
                f.flush()
                os.fsync(f.fileno())
        for tmp, target in temps:
            os.replace(tmp, target)
    except OSError as e:
        for tmp, _ in temps:
            if os.path.exists(tmp):
                os.unlink(tmp)
        raise Refused(f"{e.filename or 'output'}: cannot write ({e.strerror})") from None


class Parser(argparse.ArgumentParser):
    def error(self, message):
        raise Refused(f"mbm_to_scene.py: {message}")


def main(argv=None):
    p = Parser(description="Convert MotionBenchMaker Panda problems into pcaprm-scene/1 files.")
    p.add_argument("inputs", nargs="*", metavar="INPUT",
                   help="sceneNNNN.yaml and requestNNNN.yaml files, or <class>_panda folders")
    p.add_argument("--problems", metavar="TARBALL", help="VAMP's problems.tar.bz2")
    p.add_argument("--out", required=True, metavar="DIR", help="the output folder (must exist)")
    p.add_argument("--classes", help="comma-separated classes to keep (e.g. cage,box)")
    p.add_argument("--first", type=int, metavar="N", help="the first N problems of each class")
    p.add_argument("--robot-dir", default=DEFAULT_ROBOT_DIR, metavar="DIR",
                   help="the folder of panda.urdf and panda.srdf (default: data/robots/panda)")
    p.add_argument("--source", default=DEFAULT_SOURCE,
                   help="reference.source text; {class} and {number} are replaced")
    try:
        args = p.parse_args(argv)
        texts = convert(args)
    except Refused as e:
        print(one_line(e), file=sys.stderr)
        return 2
    except Exception as e:  # pylint: disable=broad-except
        # Not bad input but a fault of this script: still one line, exit 2, nothing written (the
        # outputs are renamed into place only after everything was read).
        print(f"mbm_to_scene.py: internal error: {type(e).__name__}: {e}", file=sys.stderr)
        return 2
    print(f"{len(texts)} scene files written to {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
