#!/usr/bin/env python3
"""Convert MotionBenchMaker problems into pcaprm-scene/1 files (one per problem), for any robot
given by its URDF and SRDF (default: the Panda of data/robots/panda).

Usage:
  mbm_to_scene.py --out DIR [INPUT ...] [--problems problems.tar.bz2]
                  [--classes a,b] [--first N] [--robot-dir DIR | --urdf FILE --srdf FILE]
                  [--source TEXT]

INPUT is a problem's scene and request files (<class>_<robot>/sceneNNNN.yaml and
requestNNNN.yaml), a class folder (<class>_<robot>/, its sceneNNNN.yaml + requestNNNN.yaml), or
a folder of class folders (the tarball's problems/). --problems reads VAMP's problems.tar.bz2 as
it is (tarfile, nothing extracted to disk). Each problem becomes DIR/<class>-NNNN.json, the class
being the folder's name up to its last "_" (cage_panda/scene0001.yaml -> cage-0001.json,
table_pick_ur5/... -> table_pick-NNNN.json). --classes keeps the named classes, --first N the N
lowest-numbered problems of each class.

The robot: --urdf FILE --srdf FILE (both), or --robot-dir DIR, a folder with exactly one .urdf
and one .srdf file; neither: this repository's data/robots/panda (panda.urdf, panda.srdf).

The formats (MoveIt messages as YAML, ../shared/reference/mbm-panda/README.md; keys read by
name, in any order):
- scene (moveit_msgs/PlanningScene): world.collision_objects[], each with an id, primitives[]
  {type, dimensions} and as many primitive_poses[] {position, orientation = x y z w}; an optional
  object pose, composed as pose * primitive_pose. box dimensions = the 3 full side lengths
  ("size"); cylinder = [height, radius], axis along the local z, centred; sphere = [radius].
  Quaternions are normalised; a zero or non-finite one is refused. An object with several
  primitives gives the obstacles id, id#1, id#2, ... Meshes and planes are refused (none occur).
  A header.frame_id must be "", "world" or the URDF's root link (the robot base, at the world
  origin: panda_link0 for the Panda). robot_model_name, when given and not empty, must be the
  URDF's <robot name>.
- allowed_collision_matrix (optional): entry_names, entry_values[i] (a list of booleans, or
  {enabled: [...]}; symmetric), default_entry_names/default_entry_values, with MoveIt's meaning
  (true: the collision is allowed; the matrix decides a pair of its names, else the defaults).
  The allowed pairs that matter go to the scene's robot object as "allowed_collisions"
  [[a, b], ...]: a URDF link with an obstacle (each obstacle of the object: id, id#1, ...), and
  two URDF links the SRDF does not already disable; obstacle pairs are dropped. Names that are
  neither a URDF link nor an obstacle of the scene are skipped with one warning line on stderr
  naming the scene file (MoveIt skips unknown names too). The 700 Panda problems' matrices allow
  exactly the SRDF's 34 disabled pairs: they add nothing.
- request (moveit_msgs/MotionPlanRequest): group_name, an SRDF group (<chain>, <joint>, <link>,
  nested <group>, resolved as the C++ loader does; absent: the SRDF's first group);
  start_state.joint_state {name, position}, the goal goal_constraints[0].joint_constraints
  [{joint_name, position}] (tolerances are not used: the goal is the position). The group's
  joints (movable, not mimic; for a chain the parent joints of the links from tip_link up to
  base_link, in chain order) are matched by name and must lie within the URDF's hard limits
  (<limit lower upper>, not the safety controller's; continuous joints [-pi, pi]). The start's
  other movable joints (revolute, continuous, prismatic) are held at their values: the scene's
  robot "fixed" {joint: value}, within the limits; a movable joint outside the group and absent
  from the start is held at MoveIt's default, 0 when within its limits, else the middle of
  them (written in "fixed" too); a mimic joint follows its joint (its start value is not used).
  A fixed joint of the URDF in the start (the Panda's finger joints panda_finger_joint1/2 at
  0.065: fixed in the shipped URDF, fingers at +-0.065 m) is left out of the scene, after checking
  that the value is the one the URDF fixes it at (the offset of the joint's origin along its
  axis); any other value would describe another hand and is refused. Position, orientation and
  other constraint kinds in the goal are refused.

Output: "robot" names the URDF and SRDF relative to the output folder, the group, then "fixed"
and "allowed_collisions" when there are any (never for the Panda's problems); obstacles in the
file's order; query init and goal as {"joints": {...}} in the group's order; "reference.source"
says where the problem comes from (--source, with {class} and {number} replaced). Numbers are
written as Python reads them (repr: the shortest text that reads back to the same double), sizes
and positions as in the YAML.

Bad input stops it before anything is written, with exit code 2 and one line on stderr,
"FILE: FIELD: problem" (FIELD a path like /world/collision_objects/3/primitives/0/type; FILE:LINE
for YAML syntax errors): not YAML, a missing or wrong field, a scene without its request or a
request without its scene, an unknown joint, group or primitive type, a value outside the joint
limits, a frame other than the world, a robot_model_name other than the URDF's, an asymmetric
allowed collision matrix, a non-regular file (FIFO, folder, device: refused without being
opened), a file above 16 MB, an empty problem folder, --urdf without --srdf. All problems are
read and checked first; then every output is written to a temporary file in DIR and renamed over
its target (warnings are printed only then). A start or goal in collision is not checked here:
pcaprm_plan checks it on the exact geometry and names the bodies. docs/mbm.md has the
conventions and the measurements; docs/errors.md lists the messages. Python 3 standard library
plus PyYAML (Debian: python3-yaml).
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
WORLD_FRAMES = ("", "world")         # and the URDF's root link
FIXED_TOL = 1e-9
HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_ROBOT_DIR = os.path.normpath(os.path.join(HERE, "..", "robots", "panda"))
DEFAULT_SOURCE = ("MotionBenchMaker (Chamzas et al., RA-L 2022), {class} problem {number}, "
                  "as distributed with VAMP (resources/panda/problems.tar.bz2, commit f6de6a72)")
PROBLEM_FILE = re.compile(r"^(scene|request)(\d{4})\.yaml$")
CLASS_FOLDER = re.compile(r"^(.+)_[^_]+$")  # <class>_<robot>: cage_panda -> cage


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
# The robot, from the URDF and the SRDF: its name and root link, the joints (kind, limits, the
# value a fixed joint is fixed at), the links in the loader's order, the SRDF's groups and its
# disabled link pairs. A group's joints are resolved when a request names the group.
MOVABLE = ("revolute", "continuous", "prismatic")


class Robot:
    def __init__(self, urdf, srdf):
        self.urdf, self.srdf = urdf, srdf
        self.name, self.root = "", ""
        self.joints = {}        # name -> {"type", "parent", "child", "limits", "fixed", "mimic"}
        self.parent_joint = {}  # child link -> joint name
        self.links = []         # the loader's order: depth-first from the root, document order
        self.groups = {}        # SRDF group name -> its <group> element (the first of that name)
        self.group_order = []   # the SRDF's group names, in the file's order
        self.disabled = set()   # SRDF <disable_collisions>: frozenset({link1, link2})
        self._resolved = {}

    def movable(self, j):
        return self.joints[j]["type"] in MOVABLE

    def group_joints(self, group):
        """The group's joints (movable, not mimic) in the loader's order: name -> (lower, upper).
        As the loader (robots::load_urdf_robot): a <chain> gives the parent joints of the links
        from tip_link up to, not including, base_link; a <joint> that joint; a <link> its parent
        joint; a nested <group> its own."""
        if group not in self._resolved:
            members, visiting = set(), []

            def collect(g):
                if g in visiting:
                    refuse(self.srdf, None, f"<group name=\"{g}\"> contains itself (through "
                           + ", ".join(visiting) + ")")
                visiting.append(g)
                for e in self.groups[g]:
                    if e.tag == "chain":
                        base, tip = e.get("base_link"), e.get("tip_link")
                        link, seen = tip, set()
                        while link != base:
                            if link not in self.parent_joint or link in seen:
                                refuse(self.urdf, None, f"no chain of joints from {base} to "
                                       f"{tip} (the group {group})")
                            seen.add(link)
                            members.add(link)
                            link = self.joints[self.parent_joint[link]]["parent"]
                    elif e.tag == "joint":
                        if e.get("name") not in self.joints:
                            refuse(self.srdf, f"<group name=\"{g}\">",
                                   f"unknown joint '{e.get('name')}'")
                        members.add(self.joints[e.get("name")]["child"])
                    elif e.tag == "link":
                        if e.get("name") not in self.links:
                            refuse(self.srdf, f"<group name=\"{g}\">",
                                   f"unknown link '{e.get('name')}'")
                        members.add(e.get("name"))
                    elif e.tag == "group":
                        if e.get("name") not in self.groups:
                            refuse(self.srdf, f"<group name=\"{g}\">",
                                   f"unknown group '{e.get('name')}'")
                        collect(e.get("name"))
                visiting.pop()

            collect(group)
            joints = {}
            for link in self.links:
                j = self.parent_joint.get(link)
                if link in members and j is not None and self.movable(j) \
                        and not self.joints[j]["mimic"]:
                    joints[j] = self.joints[j]["limits"]
            self._resolved[group] = joints
        return self._resolved[group]

    def held_default(self, j):
        """MoveIt's default value of a joint (RobotState::setToDefaultValues): 0 when it lies
        within the limits, else the middle of the limits."""
        lo, hi = self.joints[j]["limits"]
        return 0.0 if lo <= 0.0 <= hi else (lo + hi) / 2


def parse_xml(path):
    data = read_file(path)
    try:
        return ET.fromstring(data)
    except ET.ParseError as e:
        raise Refused(f"{path}:{e.position[0]}: malformed XML") from None


def read_robot(urdf, srdf):
    root = parse_xml(urdf)
    robot = Robot(urdf, srdf)
    robot.name = root.get("name") or ""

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

    links = [e.get("name") for e in root.findall("link")]
    children = {}  # parent link -> its child joints, in document order
    for j in root.findall("joint"):
        name, kind_ = j.get("name"), j.get("type")
        parent, child = j.find("parent"), j.find("child")
        info = {"type": kind_, "parent": None, "child": None, "limits": None, "fixed": None,
                "mimic": j.find("mimic") is not None}
        if parent is not None and child is not None:
            info["parent"], info["child"] = parent.get("link"), child.get("link")
            robot.parent_joint[info["child"]] = name
            children.setdefault(info["parent"], []).append(name)
        if kind_ == "fixed":
            # The value a fixed joint stands at: the offset of its origin along its axis.
            xyz, axis = floats(j, "origin", "xyz", 3), floats(j, "axis", "xyz", 3)
            info["fixed"] = sum(p * q for p, q in zip(xyz, axis))
        elif kind_ == "continuous":
            info["limits"] = (-math.pi, math.pi)  # as the loader: continuous joints in [-pi, pi]
        elif kind_ in MOVABLE:
            limit = j.find("limit")
            if limit is None or limit.get("lower") is None or limit.get("upper") is None:
                refuse(urdf, f"<joint name=\"{name}\">", "no <limit lower upper>")
            info["limits"] = (floats(j, "limit", "lower", 1)[0], floats(j, "limit", "upper", 1)[0])
        robot.joints[name] = info
    roots = [link for link in links if link not in robot.parent_joint]
    if len(roots) != 1:
        refuse(urdf, None, ("no root link (every link is the child of a joint)" if not roots else
                            f"{len(roots)} root links ({', '.join(roots[:8])}"
                            + (", ..." if len(roots) > 8 else "") + "): a URDF is one tree"))
    robot.root = roots[0]
    order, stack, seen = [], [robot.root], set()
    while stack:
        link = stack.pop()
        if link in seen:
            refuse(urdf, None, f"link '{link}' is reached twice from the root (a URDF is a tree)")
        seen.add(link)
        order.append(link)
        stack.extend(reversed([robot.joints[j]["child"] for j in children.get(link, [])]))
    robot.links = order

    s = parse_xml(srdf)
    for g in s.findall("group"):
        name = g.get("name")
        if name and name not in robot.groups:
            robot.groups[name] = list(g)
            robot.group_order.append(name)
    for d in s.findall("disable_collisions"):
        robot.disabled.add(frozenset((d.get("link1"), d.get("link2"))))
    return robot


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


def check_frame(name, v, at, robot):
    if isinstance(v, dict) and "header" in v:
        h = v["header"]
        frame = text(name, field(name, h, at + "/header", "frame_id"), at + "/header/frame_id") \
            if isinstance(h, dict) and "frame_id" in h else ""
        if frame.lstrip("/") not in WORLD_FRAMES + (robot.root,):
            refuse(name, at + "/header/frame_id",
                   f"frame '{frame}' is not the world ('', 'world' or the robot base "
                   f"'{robot.root}', at the world origin)")


DIMENSIONS = {"box": 3, "cylinder": 2, "sphere": 1}


def obstacles(name, scene, robot):
    """The scene's obstacles, and the obstacle names of each collision object's id."""
    if "robot_model_name" in scene and scene["robot_model_name"] not in (robot.name, ""):
        refuse(name, "/robot_model_name", f"robot '{scene['robot_model_name']}' is not the "
               f"{robot.name} (the URDF's <robot name>)")
    world = field(name, scene, "", "world")
    objects = seq(name, field(name, world, "/world", "collision_objects"),
                  "/world/collision_objects")
    out, names, ids = [], set(), {}
    for i, o in enumerate(objects):
        at = f"/world/collision_objects/{i}"
        oid = text(name, field(name, o, at, "id"), at + "/id")
        if not oid:
            refuse(name, at + "/id", "must not be empty")
        check_frame(name, o, at, robot)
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
            ids.setdefault(oid, []).append(obstacle_name)
            ob = {"name": obstacle_name, "shape": shape}
            if shape == "box":
                ob["size"] = dims
            elif shape == "cylinder":
                ob["height"], ob["radius"] = dims
            else:
                ob["radius"] = dims[0]
            ob["pose"] = {"position": p, "rotation": {"quaternion_xyzw": q}}
            out.append(ob)
    return out, ids


def boolean(name, v, at):
    if not isinstance(v, bool):
        refuse(name, at, f"expected true or false, got {kind(v)}")
    return v


def allowed_collisions(name, scene, robot, ids):
    """The scene's allowed_collision_matrix (moveit_msgs/AllowedCollisionMatrix) as the pairs the
    scene file needs: [link, obstacle] and [link, link] pairs whose collision is allowed, the
    link pairs the SRDF disables left out (the loader skips those already). entry_values[i] is
    a list of booleans, or {enabled: [...]} as MoveIt writes it; the matrix must be symmetric.
    A default entry (default_entry_names[k], default_entry_values[k] true) allows that name's
    collisions with everything the matrix does not decide (both names in entry_names), as in
    MoveIt. Returns the pairs and the names that are neither a URDF link nor an obstacle of the
    scene (skipped, as MoveIt skips unknown names: the caller warns)."""
    if "allowed_collision_matrix" not in scene:
        return [], []
    at = "/allowed_collision_matrix"
    acm = scene["allowed_collision_matrix"]
    if not isinstance(acm, dict):
        refuse(name, at, f"expected a mapping, got {kind(acm)}")
    links = set(robot.links)

    def names_of(key):
        v = seq(name, acm.get(key, []), f"{at}/{key}")
        out = []
        for i, x in enumerate(v):
            x = text(name, x, f"{at}/{key}/{i}")
            if x in out:
                refuse(name, f"{at}/{key}/{i}", f"name '{x}' given twice")
            out.append(x)
        return out

    entries = names_of("entry_names")
    rows = seq(name, acm.get("entry_values", []), f"{at}/entry_values")
    if len(rows) != len(entries):
        refuse(name, f"{at}/entry_values", f"{len(rows)} rows for {len(entries)} entry names")
    matrix, where = [], []
    for i, row in enumerate(rows):
        rat = f"{at}/entry_values/{i}"
        if isinstance(row, dict):
            rat += "/enabled"
            row = field(name, row, f"{at}/entry_values/{i}", "enabled")
        row = seq(name, row, rat)
        if len(row) != len(entries):
            refuse(name, rat, f"{len(row)} values for {len(entries)} entry names")
        matrix.append([boolean(name, x, f"{rat}/{j}") for j, x in enumerate(row)])
        where.append(rat)
    for i in range(len(entries)):
        for j in range(i):
            if matrix[i][j] != matrix[j][i]:
                refuse(name, f"{where[i]}/{j}",
                       f"({entries[i]}, {entries[j]}) is {str(matrix[i][j]).lower()}, but "
                       f"({entries[j]}, {entries[i]}) at {where[j]}/{i} is "
                       f"{str(matrix[j][i]).lower()} (the matrix must be symmetric)")
    defaults = names_of("default_entry_names")
    dvalues = seq(name, acm.get("default_entry_values", []), f"{at}/default_entry_values")
    if len(dvalues) != len(defaults):
        refuse(name, f"{at}/default_entry_values",
               f"{len(dvalues)} values for {len(defaults)} default entry names")
    dvalues = [boolean(name, x, f"{at}/default_entry_values/{k}") for k, x in enumerate(dvalues)]

    unknown = []
    for x in entries + defaults:
        if x not in links and x not in ids and x not in unknown:
            unknown.append(x)
    index = {x: i for i, x in enumerate(entries)}
    default = dict(zip(defaults, dvalues))

    def allowed(a, b):
        # MoveIt's AllowedCollisionMatrix::getAllowedCollision: the matrix decides a pair of
        # its names; else the default entries (both given: allowed only if both allow).
        if a in index and b in index:
            return matrix[index[a]][index[b]]
        if a in default and b in default:
            return default[a] and default[b]
        return default.get(a, default.get(b, False))

    pairs, done = [], set()

    def add(a, b):
        # [link, obstacle] or [link, link]; obstacle with obstacle never matters.
        if a not in links:
            a, b = b, a
        if a not in links or (b in links and frozenset((a, b)) in robot.disabled):
            return
        for bb in ([b] if b in links else ids[b]):
            key = frozenset((a, bb))
            if key not in done:
                done.add(key)
                pairs.append([a, bb])

    known = [x for x in entries if x not in unknown]
    for i, a in enumerate(known):
        for b in known[i + 1:]:
            if allowed(a, b):
                add(a, b)
    everything = robot.links + list(ids)
    for a in defaults:
        if a in unknown or not default[a]:
            continue
        for b in everything:
            if b != a and not (a in index and b in index) and allowed(a, b):
                add(a, b)
    return pairs, unknown


def check_limits(name, at, joint, x, limits):
    lo, hi = limits
    if not lo <= x <= hi:
        refuse(name, at, f"{joint} = {x!r} is outside the URDF's limits [{lo!r}, {hi!r}]")


def query(name, request, robot):
    """The group, its start and goal, and the values the other movable joints are held at."""
    if "group_name" in request:
        group = text(name, request["group_name"], "/group_name")
        if group not in robot.groups:
            refuse(name, "/group_name", f"group '{group}' is not a group of the robot (the "
                   "SRDF's groups: " + (", ".join(robot.group_order) or "none") + ")")
    elif robot.group_order:
        group = robot.group_order[0]  # no group_name: the SRDF's first group
    else:
        refuse(name, "/", "missing field 'group_name' (and the SRDF has no group)")
    joints = robot.group_joints(group)
    if not joints:
        refuse(name, "/group_name", f"group '{group}' has no movable joint (the URDF's joints of "
               "the SRDF group are fixed or mimic joints)")
    at = "/start_state/joint_state"
    js = field(name, field(name, request, "", "start_state"), "/start_state", "joint_state")
    names = seq(name, field(name, js, at, "name"), at + "/name")
    values = seq(name, field(name, js, at, "position"), at + "/position")
    if len(names) != len(values):
        refuse(name, at + "/position", f"{len(values)} positions for {len(names)} joint names")
    start, held, seen = {}, {}, set()
    for i, (j, v) in enumerate(zip(names, values)):
        j = text(name, j, f"{at}/name/{i}")
        x = number(name, v, f"{at}/position/{i}")
        if j in seen:
            refuse(name, f"{at}/name/{i}", f"joint '{j}' given twice")
        if j in robot.joints:
            seen.add(j)
        info = robot.joints.get(j)
        if j in joints:
            check_limits(name, f"{at}/position/{i}", j, x, joints[j])
            start[j] = x
        elif info is not None and info["type"] == "fixed":
            # A fixed joint of the URDF (the Panda's fingers): not planned, left out of the
            # scene, but the value must be the one the URDF fixes it at.
            if abs(x - info["fixed"]) > FIXED_TOL:
                refuse(name, f"{at}/position/{i}",
                       f"{j} = {x!r}, but the URDF fixes this joint at {info['fixed']!r}")
        elif info is not None and robot.movable(j):
            # A movable joint outside the group: held at the start's value (a mimic joint
            # follows its joint, as in MoveIt: its value here is not used).
            if not info["mimic"]:
                check_limits(name, f"{at}/position/{i}", j, x, info["limits"])
                held[j] = x
        elif info is not None:
            refuse(name, f"{at}/name/{i}", f"joint '{j}' is not in the group {group} and is a "
                   f"{info['type']} joint (only revolute, continuous and prismatic joints are "
                   "held at a value)")
        else:
            refuse(name, f"{at}/name/{i}", f"unknown joint '{j}' (the URDF's {group} joints: "
                   + ", ".join(joints) + ")")
    for j in joints:
        if j not in start:
            refuse(name, at + "/name", f"missing joint '{j}'")
    # Every movable joint outside the group, in the loader's order: the start's value, else
    # MoveIt's default (0 within the limits, else the middle of the limits).
    fixed = {}
    for link in robot.links:
        j = robot.parent_joint.get(link)
        if j is not None and j not in joints and robot.movable(j) and not robot.joints[j]["mimic"]:
            fixed[j] = held[j] if j in held else robot.held_default(j)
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
            refuse(name, cat + "/joint_name", f"unknown joint '{j}' (the URDF's {group} joints: "
                   + ", ".join(joints) + ")")
        if j in goal:
            refuse(name, cat + "/joint_name", f"joint '{j}' given twice")
        check_limits(name, cat + "/position", j, x, joints[j])
        goal[j] = x
    for j in joints:
        if j not in goal:
            refuse(name, gat + "/joint_constraints", f"missing joint '{j}'")
    return group, {j: start[j] for j in joints}, {j: goal[j] for j in joints}, fixed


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
               "<class>_<robot> (as cage_panda in problems.tar.bz2)")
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
        refuse(path, None, "no problem files (<class>_<robot>/sceneNNNN.yaml + requestNNNN.yaml)")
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
        refuse(path, None, "no problem files (<class>_<robot>/sceneNNNN.yaml + requestNNNN.yaml)")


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
    urdf, srdf = robot_files(args)
    robot = read_robot(urdf, srdf)
    rel = lambda p: os.path.relpath(os.path.abspath(p), os.path.abspath(out)).replace(os.sep, "/")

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
    texts, warnings = [], []
    for cls, num in keys:
        entry = problems.items[(cls, num)]
        for what, other in (("scene", "request"), ("request", "scene")):
            if what not in entry:
                refuse(entry[other][0], None, f"{other} without its {what} "
                       f"({what}{num}.yaml missing)")
        sname, sload = entry["scene"]
        rname, rload = entry["request"]
        scene = parse_yaml(sname, size_checked(sname, sload()))
        obs, ids = obstacles(sname, scene, robot)
        allowed, unknown = allowed_collisions(sname, scene, robot, ids)
        group, init, goal, fixed = query(rname, parse_yaml(rname, size_checked(rname, rload())),
                                         robot)
        if unknown:
            warnings.append(f"{sname}: warning: /allowed_collision_matrix: {len(unknown)} "
                            f"name{'s' if len(unknown) > 1 else ''} neither a link of the URDF "
                            "nor an obstacle of the scene, skipped: " + ", ".join(unknown[:8])
                            + (f" and {len(unknown) - 8} more" if len(unknown) > 8 else ""))
        robot_json = {"urdf": rel(urdf), "srdf": rel(srdf), "group": group}
        if fixed:
            robot_json["fixed"] = fixed
        if allowed:
            robot_json["allowed_collisions"] = allowed
        source = args.source.replace("{class}", cls).replace("{number}", num)
        name = f"{cls}-{num}"
        texts.append((os.path.join(out, name + ".json"),
                      scene_text(name, robot_json, obs, init, goal, source)))
    write_all(texts)
    for w in warnings:
        print(w, file=sys.stderr)
    return texts


def robot_files(args):
    """The URDF and SRDF: --urdf and --srdf, or the one .urdf and one .srdf of --robot-dir."""
    if args.urdf is not None or args.srdf is not None:
        if args.robot_dir is not None:
            raise Refused("mbm_to_scene.py: --robot-dir with --urdf/--srdf (give one or the "
                          "other)")
        if args.srdf is None:
            raise Refused("mbm_to_scene.py: --urdf without --srdf (give both, or --robot-dir DIR)")
        if args.urdf is None:
            raise Refused("mbm_to_scene.py: --srdf without --urdf (give both, or --robot-dir DIR)")
        return args.urdf, args.srdf
    folder = DEFAULT_ROBOT_DIR if args.robot_dir is None else args.robot_dir
    try:
        st = os.stat(folder)
    except OSError:
        refuse(folder, None, "--robot-dir: the folder does not exist")
    if not stat.S_ISDIR(st.st_mode):
        refuse(folder, None, "--robot-dir: not a folder")
    try:
        entries = sorted(os.listdir(folder))
    except OSError as e:
        refuse(folder, None, f"--robot-dir: cannot read the folder ({e.strerror})")
    found = []
    for ext in (".urdf", ".srdf"):
        files = [e for e in entries if e.endswith(ext)]
        if len(files) != 1:
            refuse(folder, None, f"--robot-dir: {len(files) or 'no'} {ext} file"
                   + ("s (" + ", ".join(files[:8]) + (", ..." if len(files) > 8 else "") + ")"
                      if len(files) > 1 else "")
                   + " (the folder must hold one .urdf and one .srdf; or give --urdf and --srdf)")
        found.append(os.path.join(folder, files[0]))
    return found[0], found[1]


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
    p = Parser(description="Convert MotionBenchMaker problems into pcaprm-scene/1 files.")
    p.add_argument("inputs", nargs="*", metavar="INPUT",
                   help="sceneNNNN.yaml and requestNNNN.yaml files, or <class>_<robot> folders")
    p.add_argument("--problems", metavar="TARBALL", help="VAMP's problems.tar.bz2")
    p.add_argument("--out", required=True, metavar="DIR", help="the output folder (must exist)")
    p.add_argument("--classes", help="comma-separated classes to keep (e.g. cage,box)")
    p.add_argument("--first", type=int, metavar="N", help="the first N problems of each class")
    p.add_argument("--robot-dir", metavar="DIR",
                   help="the robot's folder: one .urdf and one .srdf file (default: "
                        "data/robots/panda)")
    p.add_argument("--urdf", metavar="FILE", help="the robot's URDF (with --srdf)")
    p.add_argument("--srdf", metavar="FILE", help="the robot's SRDF (with --urdf)")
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
