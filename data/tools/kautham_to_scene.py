#!/usr/bin/env python3
"""Convert a Kautham problem file (TX90 + SAH) into a pcaprm-scene/1 JSON file.

Usage: kautham_to_scene.py PROBLEM.xml [--name NAME] [--query N] [--rename OLD=NEW ...]
                           [--stand-in FILE=cylinder:RADIUS:HEIGHT ...] [--path DIR ...]
                           [--out scene.json]     (default: stdout)

Reads the problem XML and the Inventor (.iv) obstacle files it names, from the XML's folder and
then each --path DIR (a path such as "obstacles/stick.iv" is tried as written, then as its base
name). Prints the scene
on stdout; any obstacle it cannot express as a box, cylinder or sphere stops it with exit code 2
and one line naming the file. Python 3 standard library only. docs/scene-format.md, "Converting
a Kautham problem file", states the conventions; in short:

- Millimetres and degrees (Kautham) become metres and radians: x_m = x_mm * 1e-3, like
  include/pcaprm/tasks/task.hpp, so that a converted number equals the hand-built tables' one.
- <Robot robot=".../TX90_RHand.dh"> with <Controls robot=".../TX90_6dof_RHand_thumb4PMD.cntr">
  is model "tx90-sah" (11 controls); its <Home> gives the base position and its yaw (the rotation
  must be about z: the format has no other base rotation).
- An <Obstacle obstacle=FILE scale=S> with <Home X Y Z WX WY WZ TH> places FILE's geometry,
  scaled by S about its origin, rotated by TH degrees about (WX, WY, WZ), at (X, Y, Z):
  world = T(X, Y, Z) R(W, TH) S(S) geometry.
- Inventor nodes: Separator (saves and restores the transform), Transform, Translation,
  Rotation, Scale, Cube (width, height, depth = x, y, z sides), Cylinder (radius, height, axis
  along local y), Sphere (radius), File (read recursively); Material, MaterialBinding, DrawStyle,
  ShapeHints, Complexity, Info are appearance and skipped. Meshes (Coordinate3, IndexedFaceSet,
  ...), VRML 2.0 and any other node are errors.
- Mesh files named by --stand-in (built in: can.wrl and cangoal.wrl) are not read: a primitive
  stands in for them, in the mesh file's own units and frame.
- A pcaprm cylinder's axis is its local z, an Inventor cylinder's local y: the pose gets the
  Inventor rotation times R_x(-90 deg). A rotation that leaves the shape as it is (a vertical
  cylinder's, a sphere's, a box's rotation by quarter turns, with the sides permuted) is dropped
  when it is within 1e-9 of one; a single non-trivial rotation is written as its own axis and
  angle, a composition as axis-angle from the quaternion.
- Obstacle names: the file's base name without extension ("can", "stick"), then "-2", "-3" for
  repeats; a file with several shapes gives "STEM-1", "STEM-2", ...; --rename changes them.
- The first <Query> (or --query N): <Init> and <Goal> are the 11 controls. Planner parameters
  are not converted (the planner profiles set them); they are listed on stderr.

Bad input (docs/errors.md, "The Kautham converter"): one line `error: kautham_to_scene: FILE:
ELEMENT: problem` on stderr, exit code 2, nothing written; never a traceback. The problem file and
every obstacle file must be regular files (checked with os.stat before opening; a FIFO, a device
such as /dev/zero, a directory is refused unopened) of at most 16 MB (MAX_INPUT_BYTES, checked
before reading); XML elements and Inventor groups nest at most 64 deep (MAX_DEPTH); every number
must parse and be finite (1e999, inf and nan are refused by element), and so must every number
written (an overflow in the placement is refused by obstacle). The output is strict JSON
(allow_nan=False); --out writes it atomically with the rules of the C++ programs (a temporary file
in the target's folder renamed over it; a symbolic link is followed; a device, FIFO, socket or
directory is refused).
"""
import argparse
import json
import math
import os
import re
import stat
import sys
import tempfile
import xml.etree.ElementTree as ET
import xml.parsers.expat

MM = 1e-3  # metres per millimetre, as pcaprm::tasks::detail::mm
TOL = 1e-9
MAX_INPUT_BYTES = 16 * 1024 * 1024  # a problem or obstacle file; the shipped ones are < 10 KB
MAX_DEPTH = 64  # XML element and Inventor group nesting; the authors' files nest 5 and 3 deep

ROBOT_FILE = "TX90_RHand.dh"
CONTROLS_FILE = "TX90_6dof_RHand_thumb4PMD.cntr"

# Primitive stand-ins for mesh files the reference does not ship, in the mesh file's own units
# (metres: the problem files load them with scale 1000) and frame (Inventor/VRML convention,
# cylinder axis along local y: the problem files rotate the cans 90 deg about x to stand them up).
# Source: hand-arm-model.md sections 4 and 5 (cans of radius 31.7 mm, height 120.65 mm, centred on
# their placement) as in include/pcaprm/tasks/task.hpp (can_radius, can_height).
BUILTIN_STAND_INS = {
    "can.wrl": ("cylinder", 0.0317, 0.12065),
    "cangoal.wrl": ("cylinder", 0.0317, 0.12065),
}


class ConversionError(Exception):
    pass


def file_kind(mode):
    for test, kind in ((stat.S_ISDIR, "a directory"), (stat.S_ISCHR, "a character device"),
                       (stat.S_ISBLK, "a block device"), (stat.S_ISFIFO, "a FIFO"),
                       (stat.S_ISSOCK, "a socket")):
        if test(mode):
            return kind
    return "not a file"


def read_input(path, what, via=None):
    """The bytes of an input file: a regular file of at most MAX_INPUT_BYTES. os.stat first, so a
    FIFO or a device is refused without being opened (opening a FIFO blocks until a writer comes;
    /dev/zero never ends); the file is then opened non-blocking and checked again (fstat), in case
    it was replaced in between, and read up to the limit."""
    where = f"{via}: {path}" if via else path
    try:
        st = os.stat(path)
    except OSError as e:
        raise ConversionError(f"{where}: cannot read the {what}: {e.strerror}")
    if not stat.S_ISREG(st.st_mode):
        raise ConversionError(f"{where}: not a regular file ({file_kind(st.st_mode)}): refusing to read the {what}")
    if st.st_size > MAX_INPUT_BYTES:
        raise ConversionError(f"{where}: {st.st_size} bytes, above the {MAX_INPUT_BYTES} byte limit for the {what}")
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    except OSError as e:
        raise ConversionError(f"{where}: cannot read the {what}: {e.strerror}")
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise ConversionError(f"{where}: not a regular file ({file_kind(st.st_mode)}): refusing to read the {what}")
        chunks, size = [], 0
        while size <= MAX_INPUT_BYTES:
            chunk = os.read(fd, min(1 << 20, MAX_INPUT_BYTES + 1 - size))
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
    except OSError as e:
        raise ConversionError(f"{where}: cannot read the {what}: {e.strerror}")
    finally:
        os.close(fd)
    if size > MAX_INPUT_BYTES:
        raise ConversionError(f"{where}: more than {MAX_INPUT_BYTES} bytes, the limit for the {what}")
    return b"".join(chunks)


def finite(text, where):
    """A number of the input: parses, and is finite (float('1e999') is inf: refused)."""
    try:
        x = float(text)
    except (TypeError, ValueError):
        raise ConversionError(f"{where}: '{text}' is not a number")
    if not math.isfinite(x):
        raise ConversionError(f"{where}: '{text}' is not a finite number")
    return x


def check_finite(values, where, what):
    """Numbers computed from the input (a placement can overflow: 1e300 mm scaled by 1e300)."""
    for x in values:
        if not math.isfinite(x):
            raise ConversionError(f"{where}: {what} is not finite ({x}; a number of the file overflows)")


# ---------------------------------------------------------------------------------------------
# Small linear algebra: 3x3 matrices as lists of rows, affine maps as (L, t).

def mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def mat_vec(a, v):
    return [sum(a[i][k] * v[k] for k in range(3)) for i in range(3)]


def identity():
    return [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]


def diag(s):
    return [[s[0], 0.0, 0.0], [0.0, s[1], 0.0], [0.0, 0.0, s[2]]]


def transpose(a):
    return [[a[j][i] for j in range(3)] for i in range(3)]


def axis_angle_matrix(axis, angle):
    n = math.sqrt(sum(x * x for x in axis))
    if n == 0.0:
        if angle == 0.0:
            return identity()
        raise ConversionError("rotation axis (0, 0, 0) with a non-zero angle")
    x, y, z = (c / n for c in axis)
    c, s = math.cos(angle), math.sin(angle)
    C = 1.0 - c
    return [[c + x * x * C, x * y * C - z * s, x * z * C + y * s],
            [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
            [z * x * C - y * s, z * y * C + x * s, c + z * z * C]]


def compose(a, b):
    """a after b. An affine map is (L, t, u): x -> L x + t, where u is the uniform scale of L if
    L is a rotation times a uniform scale (kept exactly, so that sizes carry no rounding of the
    rotation's entries), else None."""
    (la, ta, ua), (lb, tb, ub) = a, b
    u = ua * ub if ua is not None and ub is not None else None
    return mat_mul(la, lb), [x + y for x, y in zip(mat_vec(la, tb), ta)], u


def uniform(s):
    return s[0] if s[0] == s[1] == s[2] else None


IDENTITY_MAP = (identity(), [0.0, 0.0, 0.0], 1.0)


def matrix_to_axis_angle(r):
    """Axis (unit) and angle in [0, pi] of a rotation matrix, via its quaternion."""
    tr = r[0][0] + r[1][1] + r[2][2]
    if tr > 0:
        s = math.sqrt(tr + 1.0) * 2
        w, x, y, z = 0.25 * s, (r[2][1] - r[1][2]) / s, (r[0][2] - r[2][0]) / s, (r[1][0] - r[0][1]) / s
    elif r[0][0] > r[1][1] and r[0][0] > r[2][2]:
        s = math.sqrt(1.0 + r[0][0] - r[1][1] - r[2][2]) * 2
        w, x, y, z = (r[2][1] - r[1][2]) / s, 0.25 * s, (r[0][1] + r[1][0]) / s, (r[0][2] + r[2][0]) / s
    elif r[1][1] > r[2][2]:
        s = math.sqrt(1.0 + r[1][1] - r[0][0] - r[2][2]) * 2
        w, x, y, z = (r[0][2] - r[2][0]) / s, (r[0][1] + r[1][0]) / s, 0.25 * s, (r[1][2] + r[2][1]) / s
    else:
        s = math.sqrt(1.0 + r[2][2] - r[0][0] - r[1][1]) * 2
        w, x, y, z = (r[1][0] - r[0][1]) / s, (r[0][2] + r[2][0]) / s, (r[1][2] + r[2][1]) / s, 0.25 * s
    if w < 0:
        w, x, y, z = -w, -x, -y, -z
    n = math.sqrt(x * x + y * y + z * z)
    return [x / n, y / n, z / n], 2.0 * math.atan2(n, w)


def close(a, b):
    return all(abs(a[i][j] - b[i][j]) <= TOL for i in range(3) for j in range(3))


# ---------------------------------------------------------------------------------------------
# Inventor ASCII reader (the subset the Kautham obstacle files use).

TOKEN = re.compile(r'#[^\n]*|"(?:[^"\\]|\\.)*"|[{}\[\],]|[^\s{}\[\],"#]+')
APPEARANCE = {"Material", "MaterialBinding", "DrawStyle", "ShapeHints", "Complexity", "Info",
              "LightModel", "BaseColor", "PackedColor", "Texture2", "Font", "Label",
              "NormalBinding"}
MESH = {"Coordinate3", "Coordinate4", "IndexedFaceSet", "FaceSet", "IndexedTriangleStripSet",
        "TriangleStripSet", "QuadMesh", "IndexedLineSet", "LineSet", "PointSet", "Normal",
        "VertexProperty", "IndexedNurbsSurface", "NurbsSurface"}


def tokenize(text, where):
    lines = text.splitlines()
    if lines and lines[0].startswith("#VRML V2"):
        raise ConversionError(f"{where}: VRML 2.0 files are not supported (only Inventor / VRML 1.0)")
    return [t for t in TOKEN.findall(text) if not t.startswith("#")]


def parse_nodes(tokens, pos, where, closing=None, depth=0, group=None):
    """Nodes up to the closing brace (or the end): a list of (type, fields, children, def_name)."""
    if depth > MAX_DEPTH:
        raise ConversionError(f"{where}: {group}: groups nested more than {MAX_DEPTH} deep")
    nodes = []
    while pos < len(tokens):
        tok = tokens[pos]
        if tok == "}":
            if closing is None:
                raise ConversionError(f"{where}: unbalanced '}}'")
            return nodes, pos + 1
        def_name = None
        if tok in ("DEF", "USE"):
            if tok == "USE":
                raise ConversionError(f"{where}: USE is not supported")
            if pos + 2 >= len(tokens):
                raise ConversionError(f"{where}: DEF without a node")
            def_name, pos = tokens[pos + 1], pos + 2
            tok = tokens[pos]
        if pos + 1 >= len(tokens) or tokens[pos + 1] != "{":
            raise ConversionError(f"{where}: expected '{{' after '{tok}'")
        node_type, pos = tok, pos + 2
        if node_type in ("Separator", "Group", "TransformSeparator"):
            children, pos = parse_nodes(tokens, pos, where, closing="}", depth=depth + 1,
                                        group=node_type)
            nodes.append((node_type, {}, children, def_name))
            continue
        fields, pos = parse_fields(tokens, pos, where, node_type)
        nodes.append((node_type, fields, [], def_name))
    if closing is not None:
        raise ConversionError(f"{where}: missing '}}'")
    return nodes, pos


def parse_fields(tokens, pos, where, node_type):
    """Fields of a non-group node: name -> list of value tokens (brackets flattened)."""
    fields, name, depth = {}, None, 0
    while pos < len(tokens):
        tok = tokens[pos]
        pos += 1
        if tok == "}" and depth == 0:
            return fields, pos
        if tok == "{":
            raise ConversionError(f"{where}: unexpected node inside {node_type}")
        if tok == "[":
            depth += 1
        elif tok == "]":
            depth -= 1
        elif tok == ",":
            pass
        elif re.match(r"^[a-z][A-Za-z0-9_]*$", tok) and depth == 0:  # field names are lowerCamel
            name = tok
            fields[name] = []
        elif name is None:
            raise ConversionError(f"{where}: value '{tok}' without a field in {node_type}")
        else:
            fields[name].append(tok)
    raise ConversionError(f"{where}: missing '}}' after {node_type}")


def numbers(fields, key, count, default, where, node_type):
    if key not in fields:
        return list(default)
    vals = [finite(v, f"{where}: {node_type}.{key}") for v in fields[key]]
    if len(vals) != count:
        raise ConversionError(f"{where}: {node_type}.{key}: expected {count} numbers, got {len(vals)}")
    return vals


def check_fields(fields, known, where, node_type):
    for k in fields:
        if k not in known:
            raise ConversionError(f"{where}: {node_type}: field '{k}' is not supported")


def transform_node(node_type, fields, where):
    """The affine map (L, t) of a transform node, and the rotations it contains."""
    if node_type == "Translation":
        check_fields(fields, {"translation"}, where, node_type)
        return (identity(), numbers(fields, "translation", 3, (0, 0, 0), where, node_type), 1.0), []
    if node_type == "Rotation":
        check_fields(fields, {"rotation"}, where, node_type)
        r = numbers(fields, "rotation", 4, (0, 0, 1, 0), where, node_type)
        return (axis_angle_matrix(r[:3], r[3]), [0.0, 0.0, 0.0], 1.0), [(r[:3], r[3])]
    if node_type == "Scale":
        check_fields(fields, {"scaleFactor"}, where, node_type)
        s = numbers(fields, "scaleFactor", 3, (1, 1, 1), where, node_type)
        return (diag(s), [0.0, 0.0, 0.0], uniform(s)), []
    check_fields(fields, {"translation", "rotation", "scaleFactor", "scaleOrientation", "center"},
                 where, node_type)
    t = numbers(fields, "translation", 3, (0, 0, 0), where, node_type)
    r = numbers(fields, "rotation", 4, (0, 0, 1, 0), where, node_type)
    s = numbers(fields, "scaleFactor", 3, (1, 1, 1), where, node_type)
    so = numbers(fields, "scaleOrientation", 4, (0, 0, 1, 0), where, node_type)
    c = numbers(fields, "center", 3, (0, 0, 0), where, node_type)
    # Inventor: T(t) T(c) R(r) R(so) S(s) R(so)^-1 T(-c)
    rso = axis_angle_matrix(so[:3], so[3])
    if uniform(s) is not None:  # the scale orientation does not matter
        lin = mat_mul(axis_angle_matrix(r[:3], r[3]), diag(s))
    else:
        lin = mat_mul(axis_angle_matrix(r[:3], r[3]), mat_mul(rso, mat_mul(diag(s), transpose(rso))))
    m = compose((identity(), [t[i] + c[i] for i in range(3)], 1.0), (lin, [0.0, 0.0, 0.0], uniform(s)))
    m = compose(m, (identity(), [-x for x in c], 1.0))
    return m, [(r[:3], r[3])]


def shapes_of(path, stand_ins, seen, via=None, depth=0):
    """Primitive shapes of one obstacle file, each (kind, dims, (L, t, u), rotations, def_name,
    file), in the file's own frame and units. via: the element that names the file."""
    base = os.path.basename(path)
    if base in stand_ins:
        kind, *dims = stand_ins[base]
        return [(kind, dims, IDENTITY_MAP, [], None, base)]
    if os.path.realpath(path) in seen:
        raise ConversionError(f"{path}: the file includes itself")
    if depth > MAX_DEPTH:
        raise ConversionError(f"{path}: File nodes nested more than {MAX_DEPTH} deep")
    if not os.path.lexists(path):
        raise ConversionError(f"{via + ': ' if via else ''}{path}: cannot read the obstacle file (no such "
                              f"file; looked in the XML's folder and each --path); if it is a mesh, let "
                              f"a primitive stand in for it with --stand-in {base}=...")
    text = read_input(path, "obstacle file", via).decode("utf-8", errors="replace")
    tokens = tokenize(text, path)
    nodes, _ = parse_nodes(tokens, 0, path)
    out = []
    walk(nodes, IDENTITY_MAP, [], path, stand_ins, seen | {os.path.realpath(path)}, out, depth)
    return out


def walk(nodes, m, rots, where, stand_ins, seen, out, depth=0):
    for node_type, fields, children, def_name in nodes:
        if node_type in ("Separator", "TransformSeparator"):
            walk(children, m, list(rots), where, stand_ins, seen, out, depth)
        elif node_type == "Group":
            m, rots = walk(children, m, rots, where, stand_ins, seen, out, depth)
        elif node_type in ("Transform", "Translation", "Rotation", "Scale"):
            t, r = transform_node(node_type, fields, where)
            m, rots = compose(m, t), rots + r
        elif node_type == "Cube":
            check_fields(fields, {"width", "height", "depth"}, where, node_type)
            dims = [numbers(fields, k, 1, (2,), where, node_type)[0] for k in ("width", "height", "depth")]
            out.append(("box", dims, m, list(rots), def_name, where))
        elif node_type == "Cylinder":
            check_fields(fields, {"radius", "height", "parts"}, where, node_type)
            if fields.get("parts", ["ALL"]) != ["ALL"]:
                raise ConversionError(f"{where}: Cylinder.parts {fields['parts']}: only ALL is a solid")
            dims = [numbers(fields, k, 1, d, where, node_type)[0] for k, d in (("radius", (1,)), ("height", (2,)))]
            out.append(("cylinder", dims, m, list(rots), def_name, where))
        elif node_type == "Sphere":
            check_fields(fields, {"radius"}, where, node_type)
            out.append(("sphere", numbers(fields, "radius", 1, (1,), where, node_type), m, list(rots), def_name, where))
        elif node_type == "File":
            name = " ".join(fields.get("name", [])).strip('"')
            sub = os.path.join(os.path.dirname(where), name)
            for kind, dims, sm, srots, sdef, swhere in shapes_of(sub, stand_ins, seen,
                                                                 f'{where}: File {{ name "{name}" }}',
                                                                 depth + 1):
                out.append((kind, dims, compose(m, sm), rots + srots, sdef, swhere))
        elif node_type in APPEARANCE:
            pass
        elif node_type in MESH:
            raise ConversionError(f"{where}: {node_type}: a mesh, which pcaprm-scene/1 cannot express "
                                  f"(boxes, cylinders, spheres only); write its parts as primitives by "
                                  f"hand, or let one primitive stand in for the whole file with "
                                  f"--stand-in {os.path.basename(where)}=box:X:Y:Z (or cylinder:R:H, sphere:R)")
        else:
            raise ConversionError(f"{where}: Inventor node {node_type} is not supported")
    return m, rots


# ---------------------------------------------------------------------------------------------
# A placed shape as a pcaprm obstacle.

def column(l, j):
    return [l[0][j], l[1][j], l[2][j]]


def norm(v):
    return math.sqrt(sum(x * x for x in v))


def place(kind, dims, m, rots, where):
    """pcaprm obstacle fields (shape, sizes in mm, centre in mm, rotation) of a shape whose local
    frame maps to the world by m = (L, t)."""
    lin, centre, u = m
    cols = [column(lin, j) for j in range(3)]
    lens = [abs(u)] * 3 if u is not None else [norm(c) for c in cols]
    if min(lens) == 0.0:
        raise ConversionError(f"{where}: {kind} scaled to zero")
    for i in range(3):
        for j in range(i + 1, 3):
            if abs(sum(a * b for a, b in zip(cols[i], cols[j]))) > TOL * lens[i] * lens[j]:
                raise ConversionError(f"{where}: {kind} sheared by its transforms (not expressible)")
    rot = [[cols[j][i] / lens[j] for j in range(3)] for i in range(3)]
    det = (rot[0][0] * (rot[1][1] * rot[2][2] - rot[1][2] * rot[2][1])
           - rot[0][1] * (rot[1][0] * rot[2][2] - rot[1][2] * rot[2][0])
           + rot[0][2] * (rot[1][0] * rot[2][1] - rot[1][1] * rot[2][0]))
    if det < 0:  # a mirror: the primitives are symmetric, flip the local x axis
        for i in range(3):
            rot[i][0] = -rot[i][0]
    if kind == "box":
        size = [dims[j] * lens[j] for j in range(3)]
        # A quarter-turn rotation only permutes the sides.
        perm = [[abs(abs(rot[i][j]) - 1.0) <= TOL for j in range(3)] for i in range(3)]
        if all(sum(row) == 1 for row in perm) and all(abs(rot[i][j]) <= TOL or perm[i][j]
                                                     for i in range(3) for j in range(3)):
            size = [size[row.index(True)] for row in perm]
            return "box", {"size": size}, centre, None
        return "box", {"size": size}, centre, rotation_of(rot, rots)
    if kind == "cylinder":
        if abs(lens[0] - lens[2]) > TOL * lens[0]:
            raise ConversionError(f"{where}: cylinder scaled unevenly across its axis (an elliptic "
                                  f"cylinder, not expressible)")
        radius, height = dims[0] * lens[0], dims[1] * lens[1]
        # Inventor's axis is local y, pcaprm's local z: rot * R_x(-90 deg).
        rz = [[r[0], -r[2], r[1]] for r in rot]
        if abs(abs(rz[2][2]) - 1.0) <= TOL:  # vertical: the rotation about the axis is invisible
            return "cylinder", {"radius": radius, "height": height}, centre, None
        return "cylinder", {"radius": radius, "height": height}, centre, rotation_of(rz, rots + [([1, 0, 0], -math.pi / 2)])
    if kind == "sphere":
        if max(lens) - min(lens) > TOL * max(lens):
            raise ConversionError(f"{where}: sphere scaled unevenly (an ellipsoid, not expressible)")
        return "sphere", {"radius": dims[0] * lens[0]}, centre, None
    raise ConversionError(f"{where}: unknown stand-in shape {kind}")


def rotation_of(rot, rots):
    """{"axis", "angle"} of a rotation matrix: the one non-trivial rotation of the chain as written,
    if there is exactly one and it is the whole rotation; else from the matrix."""
    nontrivial = [(a, ang) for a, ang in rots if abs(math.remainder(ang, 2 * math.pi)) > TOL]
    if len(nontrivial) == 1 and close(axis_angle_matrix(*nontrivial[0]), rot):
        axis, angle = nontrivial[0]
        n = norm(axis)
        axis = [x / n for x in axis]
    else:
        axis, angle = matrix_to_axis_angle(rot)
    if abs(angle) <= TOL:
        return None
    return {"axis": [float(x) for x in axis], "angle": angle}


# ---------------------------------------------------------------------------------------------
# The problem file.

def attr_float(el, key, where):
    v = el.get(key)
    if v is None:
        raise ConversionError(f"{where}: <{el.tag}> has no attribute {key}")
    x = finite(v, f"{where}: <{el.tag} {key}=\"{v}\">")
    return x


def home_of(el, where):
    home = el.find("Home")
    if home is None:
        raise ConversionError(f"{where}: <{el.tag}> has no <Home>")
    pos = [attr_float(home, k, where) for k in ("X", "Y", "Z")]
    axis = [attr_float(home, k, where) for k in ("WX", "WY", "WZ")]
    return pos, axis, math.radians(attr_float(home, "TH", where))


def find_file(folders, name):
    """The obstacle file: NAME, then its base name, in each folder in turn."""
    for folder in folders:
        for cand in (os.path.join(folder, name), os.path.join(folder, os.path.basename(name))):
            if os.path.exists(cand):
                return cand
    return os.path.join(folders[0], os.path.basename(name))


def parse_problem(xml_path):
    """The problem file's root element. The nesting depth is checked first by expat, which keeps
    no tree (a deep file cannot exhaust the recursion or the memory of what reads the tree)."""
    data = read_input(xml_path, "problem file")
    depth = [0]
    scan = xml.parsers.expat.ParserCreate()

    def start(tag, _attrs):
        depth[0] += 1
        if depth[0] > MAX_DEPTH:
            raise ConversionError(f"{xml_path}:{scan.CurrentLineNumber}: <{tag}>: elements nested "
                                  f"more than {MAX_DEPTH} deep")

    def end(_tag):
        depth[0] -= 1

    scan.StartElementHandler, scan.EndElementHandler = start, end
    try:
        scan.Parse(data, True)
        return ET.fromstring(data)
    except (xml.parsers.expat.ExpatError, ET.ParseError) as e:
        raise ConversionError(f"{xml_path}: cannot read the problem file: {e}")


def convert(xml_path, name, query_index, renames, stand_ins, search=()):
    root = parse_problem(xml_path)
    folder = os.path.dirname(os.path.abspath(xml_path))
    if root.tag != "Problem":
        raise ConversionError(f"{xml_path}: the root element is <{root.tag}>, not <Problem>")

    robots = root.findall("Robot")
    if len(robots) != 1:
        raise ConversionError(f"{xml_path}: {len(robots)} <Robot> elements; pcaprm-scene/1 has one robot")
    robot = robots[0]
    if os.path.basename(robot.get("robot", "")) != ROBOT_FILE:
        raise ConversionError(f"{xml_path}: robot '{robot.get('robot')}' is not {ROBOT_FILE} (tx90-sah)")
    if finite(robot.get("scale", "1"), f"{xml_path}: <Robot scale>") != 1.0:
        raise ConversionError(f"{xml_path}: robot scale {robot.get('scale')}: only 1 is supported")
    controls = root.find("Controls")
    if controls is None or os.path.basename(controls.get("robot", "")) != CONTROLS_FILE:
        raise ConversionError(f"{xml_path}: the controls file is not {CONTROLS_FILE}, so the "
                              f"query's controls are not tx90-sah's 11 controls")
    bpos, baxis, byaw = home_of(robot, xml_path)
    if abs(math.remainder(byaw, 2 * math.pi)) > TOL:
        n = norm(baxis)
        if n == 0 or abs(baxis[0]) > TOL * n or abs(baxis[1]) > TOL * n:
            raise ConversionError(f"{xml_path}: robot base rotation about {baxis}: only rotations "
                                  f"about z are supported")
        if baxis[2] < 0:
            byaw = -byaw
    else:
        byaw = 0.0

    obstacles, counts = [], {}
    for el in root.findall("Obstacle"):
        ref = el.get("obstacle", "")
        where = f"{xml_path}: <Obstacle obstacle=\"{ref}\">"
        scale = attr_float(el, "scale", where) if el.get("scale") is not None else 1.0
        if scale <= 0:
            raise ConversionError(f"{where}: scale {scale} must be > 0")
        pos, axis, angle = home_of(el, where)
        home = compose((axis_angle_matrix(axis, angle), pos, 1.0), (diag([scale] * 3), [0.0, 0.0, 0.0], scale))
        path = find_file([folder, *search], ref)
        shapes = shapes_of(path, stand_ins, frozenset(), where)
        if not shapes:
            raise ConversionError(f"{where}: no shapes in {path}")
        stem = os.path.splitext(os.path.basename(ref))[0]
        for k, (kind, dims, m, rots, def_name, swhere) in enumerate(shapes, start=1):
            shape, fields, centre, rotation = place(kind, dims, compose(home, m), [(axis, angle)] + rots, swhere)
            check_finite([x for v in fields.values() for x in (v if isinstance(v, list) else [v])]
                         + [x * MM for x in centre] + [x * MM for x in fields.get("size", [])],
                         where, f"the {shape}'s size or position")
            if rotation:
                check_finite(rotation["axis"] + [rotation["angle"]], where, f"the {shape}'s rotation")
            if def_name and def_name != "root":
                label = def_name
            else:
                label = stem if len(shapes) == 1 else f"{stem}-{k}"
            counts[label] = counts.get(label, 0) + 1
            if counts[label] > 1:
                label = f"{label}-{counts[label]}"
            obstacles.append((label, shape, fields, centre, rotation))

    names = [renames.get(o[0], o[0]) for o in obstacles]
    unused = set(renames) - {o[0] for o in obstacles}
    if unused:
        raise ConversionError(f"--rename: no obstacle named {', '.join(sorted(unused))} "
                              f"(names: {', '.join(o[0] for o in obstacles)})")
    if len(set(names)) != len(names):
        raise ConversionError(f"--rename: duplicate obstacle names {names}")

    queries = root.findall("Planner/Queries/Query")
    if not queries:
        raise ConversionError(f"{xml_path}: no <Query>")
    if not 0 <= query_index < len(queries):
        raise ConversionError(f"{xml_path}: --query {query_index}: the file has {len(queries)} queries")
    query = {}
    for tag, key in (("Init", "init"), ("Goal", "goal")):
        el = queries[query_index].find(tag)
        if el is None:
            raise ConversionError(f"{xml_path}: query {query_index} has no <{tag}>")
        vals = [finite(v, f"{xml_path}: <{tag}>") for v in (el.text or "").split()]
        if len(vals) != 11 or el.get("dim", "11") != "11":
            raise ConversionError(f"{xml_path}: <{tag}>: expected 11 controls, got {len(vals)}")
        bad = [v for v in vals if not 0.0 <= v <= 1.0]
        if bad:
            raise ConversionError(f"{xml_path}: <{tag}>: control {bad[0]} outside [0, 1]")
        query[key] = vals

    params = {p.get("name"): (p.text or "").strip() for p in root.findall("Planner/Parameters/Parameter")}
    if params:
        print("kautham_to_scene: planner parameters kept as reference.authors_file only: "
              + "; ".join(f"{k} = {v}" for k, v in params.items()), file=sys.stderr)
    reference = {"source": "the Kautham problem file " + os.path.basename(xml_path)
                 + ", converted by data/tools/kautham_to_scene.py"}
    authors = authors_file(params)
    if authors:
        reference["authors_file"] = authors

    base = [c * MM for c in bpos]
    check_finite(base + [byaw], f"{xml_path}: <Robot>", "the base position")
    return render(name or os.path.splitext(os.path.basename(xml_path))[0],
                  base, byaw, obstacles, names, query, reference)


def authors_file(params):
    """The problem file's PRM-PCA parameters as a scene file's reference.authors_file (metres), or
    None when one is missing or not a number."""
    keys = {"delta_r": ("Distance Goal", MM), "delta_i": ("Distance Sampling PCA Goal", MM),
            "k_vs": ("Num Sampling Free PCA", None), "k_ms": ("Num Sampling Free RW", None),
            "max_samples": ("Max. Samples", None), "neighbours": ("Max. Neighs", None),
            "lambda_sigma": ("Lambda", 1.0)}
    out = {}
    for key, (name, scale) in keys.items():
        try:
            v = float(params[name].rstrip('"'))
        except (KeyError, ValueError, AttributeError):
            return None
        if not math.isfinite(v) or (scale is None and not -2**63 <= v < 2**63):
            return None  # reference only: a non-finite value is left out, as a missing one
        out[key] = int(v) if scale is None else v * scale
    return out


def render(name, base, yaw, obstacles, names, query, reference=None):
    """The scene text in the layout of data/tasks/*.json (one obstacle a line, round-trip numbers)."""
    def dumps(v):
        return json.dumps(v, separators=(",", ":"), allow_nan=False)  # strict JSON, never NaN

    lines = ["{", ' "format": "pcaprm-scene/1",', f' "name": {dumps(name)},',
             f' "robot": {dumps({"model": "tx90-sah", "base": {"position": base, "yaw": yaw}})},',
             ' "obstacles": [']
    rows = []
    for label, (_, shape, fields, centre, rotation) in zip(names, obstacles):
        o = {"name": label, "shape": shape}
        for k, v in fields.items():
            o[k] = [x * MM for x in v] if isinstance(v, list) else v * MM
        pose = {"position": [c * MM for c in centre]}
        if rotation:
            pose["rotation"] = rotation
        o["pose"] = pose
        rows.append("  " + dumps(o))
    lines.append(",\n".join(rows))
    lines += [" ],", ' "query": {',
              f'  "init": {dumps({"controls": query["init"]})},',
              f'  "goal": {dumps({"controls": query["goal"]})}',
              " }" + ("," if reference else "")]
    if reference:
        lines.append(f' "reference": {dumps(reference)}')
    lines.append("}")
    return "\n".join(lines) + "\n"


def output_target(path):
    """The file a write to path replaces: path, or the end of its chain of symbolic links."""
    target = path
    for _ in range(40):
        if not os.path.islink(target):
            return target
        link = os.readlink(target)
        target = link if os.path.isabs(link) else os.path.join(os.path.dirname(target), link)
    raise ConversionError(f"{path}: more than 40 symbolic links (a loop?): refusing to write")


def check_output(path, problem):
    """--out: the rules of include/pcaprm/apps/atomic_file.hpp, checked before converting."""
    if path == "":
        raise ConversionError("--out '': the output file name is empty")
    target = output_target(path)
    name = path if target == path else f"{path} (a link to {target})"
    try:
        st = os.stat(target)
        if not stat.S_ISREG(st.st_mode):
            raise ConversionError(f"{name}: not a regular file ({file_kind(st.st_mode)}): refusing to write")
        if os.path.samefile(target, problem):
            raise ConversionError(f"--out {path} names the input problem file {problem}: refusing to overwrite it")
    except FileNotFoundError:
        pass  # a new file (or a problem file that is missing: reported when it is read)
    except OSError as e:
        raise ConversionError(f"{name}: cannot write: {e.strerror}")
    folder = os.path.dirname(target) or "."
    if not os.path.isdir(folder):
        raise ConversionError(f"cannot write {name}: folder {folder} does not exist")
    return target


def write_atomically(path, text):
    """A temporary file in the target's folder (a short name: it fits wherever the target's
    fits), flushed, renamed over the target."""
    target = output_target(path)
    folder = os.path.dirname(target) or "."
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", dir=folder)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        try:
            os.chmod(tmp, stat.S_IMODE(os.stat(target).st_mode))
        except FileNotFoundError:
            umask = os.umask(0)
            os.umask(umask)
            os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, target)
    except BaseException as e:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        if isinstance(e, OSError):
            raise ConversionError(f"{path}: cannot write: {e.strerror}")
        raise


def parse_stand_in(text):
    m = re.match(r"^([^=]+)=(box|cylinder|sphere):(.*)$", text)
    if not m:
        raise argparse.ArgumentTypeError(f"'{text}': expected FILE=box:X:Y:Z, FILE=cylinder:R:H or FILE=sphere:R")
    kind = m.group(2)
    try:
        dims = [float(x) for x in m.group(3).split(":")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}': sizes must be numbers")
    need = {"box": 3, "cylinder": 2, "sphere": 1}[kind]
    if len(dims) != need or not all(math.isfinite(d) and d > 0 for d in dims):
        raise argparse.ArgumentTypeError(f"'{text}': {kind} needs {need} finite sizes > 0")
    return m.group(1), (kind, *dims)


def parse_rename(text):
    old, sep, new = text.partition("=")
    if not sep or not old or not new:
        raise argparse.ArgumentTypeError(f"'{text}': expected OLD=NEW")
    return old, new


def main(argv=None):
    ap = argparse.ArgumentParser(description="Convert a Kautham problem file (TX90 + SAH) to pcaprm-scene/1 JSON.")
    ap.add_argument("problem", help="Kautham problem file (.xml); its obstacle files are read from its folder")
    ap.add_argument("--name", help="the scene's name (default: the file's name without .xml)")
    ap.add_argument("--query", type=int, default=0, help="index of the <Query> to convert (default 0)")
    ap.add_argument("--rename", type=parse_rename, action="append", default=[], metavar="OLD=NEW",
                    help="rename an obstacle (repeatable)")
    ap.add_argument("--path", action="append", default=[], metavar="DIR",
                    help="also look for obstacle files in DIR (repeatable; after the XML's folder)")
    ap.add_argument("--out", metavar="FILE",
                    help="write the scene to FILE atomically (default: stdout); a symbolic link is "
                         "followed; a device, FIFO, socket or directory is refused")
    ap.add_argument("--stand-in", type=parse_stand_in, action="append", default=[],
                    metavar="FILE=SHAPE:SIZES",
                    help="primitive for a mesh file, in its own units and frame (Inventor axes: "
                         "cylinder axis along local y); built in: can.wrl, cangoal.wrl")
    args = ap.parse_args(argv)
    stand_ins = dict(BUILTIN_STAND_INS)
    stand_ins.update(dict(args.stand_in))
    try:
        if args.out is not None:
            check_output(args.out, args.problem)
        text = convert(args.problem, args.name, args.query, dict(args.rename), stand_ins, args.path)
        json.loads(text)  # the output is one strict JSON document, or nothing is written
        if args.out is not None:
            write_atomically(args.out, text)
        else:
            try:
                sys.stdout.write(text)
                sys.stdout.flush()
            except OSError as e:  # > /dev/full
                raise ConversionError(f"stdout: cannot write the scene: {e.strerror}")
    except ConversionError as e:
        print(f"error: kautham_to_scene: {e}", file=sys.stderr)
        return 2
    except Exception as e:  # never a traceback: one line, exit 2
        print(f"error: kautham_to_scene: {args.problem}: cannot convert the problem file "
              f"({type(e).__name__}: {e})", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
