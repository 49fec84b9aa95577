// Parsing and validation of pcaprm-view/2 files (docs/viewer.md). No three.js here: the whole
// file is checked before anything is drawn, and the first problem is reported with the JSON
// path of the field, e.g. "path.poses[3] has 25 entries, robot.shapes has 26".

export const FORMAT = 'pcaprm-view/2';
export const SHAPES = ['box', 'capsule', 'cylinder', 'sphere', 'mesh'];

export class ViewError extends Error {
  constructor(message) {
    super(message);
    this.name = 'ViewError';
  }
}

const fail = (message) => {
  throw new ViewError(message);
};

const typeName = (v) => (v === null ? 'null' : Array.isArray(v) ? 'an array' : typeof v);

function object(v, where) {
  if (typeof v !== 'object' || v === null || Array.isArray(v))
    fail(`${where} must be an object, got ${typeName(v)}`);
  return v;
}

// where: the object's JSON path, '' for the file itself.
function field(obj, key, where) {
  if (!(key in obj)) fail(`${where ? `${where}.` : ''}${key} is missing`);
  return obj[key];
}

function string(v, where) {
  if (typeof v !== 'string') fail(`${where} must be a string, got ${typeName(v)}`);
  return v;
}

function boolean(v, where) {
  if (typeof v !== 'boolean') fail(`${where} must be true or false, got ${typeName(v)}`);
  return v;
}

function number(v, where) {
  if (typeof v !== 'number' || !Number.isFinite(v))
    fail(`${where} must be a finite number, got ${JSON.stringify(v) ?? typeName(v)}`);
  return v;
}

function positive(v, where) {
  if (number(v, where) <= 0) fail(`${where} must be > 0, got ${v}`);
  return v;
}

function nonNegative(v, where) {
  if (number(v, where) < 0) fail(`${where} must be >= 0, got ${v}`);
  return v;
}

function index(v, where, size, sizeName) {
  if (!Number.isInteger(v) || v < 0) fail(`${where} must be an integer >= 0, got ${JSON.stringify(v)}`);
  if (size !== undefined && v >= size) fail(`${where} is ${v}, ${sizeName} has ${size}`);
  return v;
}

function array(v, where, length, lengthName) {
  if (!Array.isArray(v)) fail(`${where} must be an array, got ${typeName(v)}`);
  if (length !== undefined && v.length !== length)
    fail(`${where} has ${v.length} entries, ${lengthName ?? `expected ${length}`}`);
  return v;
}

function numbers(v, where, length, lengthName) {
  array(v, where, length, lengthName);
  v.forEach((x, i) => number(x, `${where}[${i}]`));
  return v;
}

const vec3 = (v, where) => numbers(v, where, 3, 'expected 3 ([x, y, z])');

function pose(v, where) {
  numbers(v, where, 7, 'expected 7 ([x, y, z, qx, qy, qz, qw])');
  const norm = Math.hypot(v[3], v[4], v[5], v[6]);
  // The writer rounds quaternions to 1e-7; anything far from unit length is a broken file.
  if (Math.abs(norm - 1) > 1e-3) fail(`${where} has a quaternion of norm ${norm}, expected 1`);
  return v;
}

// Shape fields shared by robot and scene shapes; the pose (scene only) is checked by the caller.
// meshCount: the length of the file's meshes (a mesh shape names one by index).
function shape(s, where, meshCount) {
  object(s, where);
  string(field(s, 'name', where), `${where}.name`);
  const kind = string(field(s, 'shape', where), `${where}.shape`);
  switch (kind) {
    case 'box':
      numbers(field(s, 'size', where), `${where}.size`, 3, 'expected 3 (full sides)');
      s.size.forEach((x, i) => positive(x, `${where}.size[${i}]`));
      break;
    case 'capsule':
    case 'cylinder':
      positive(field(s, 'radius', where), `${where}.radius`);
      // A capsule of height 0 is a sphere, a cylinder of height 0 is nothing.
      if (kind === 'capsule') nonNegative(field(s, 'height', where), `${where}.height`);
      else positive(field(s, 'height', where), `${where}.height`);
      break;
    case 'sphere':
      positive(field(s, 'radius', where), `${where}.radius`);
      break;
    case 'mesh':
      index(field(s, 'mesh', where), `${where}.mesh`, meshCount, 'meshes');
      break;
    default:
      fail(`${where}.shape is ${JSON.stringify(kind)}: expected one of ${SHAPES.join(', ')}`);
  }
  return s;
}

// The index of the first entry that is not a finite number, or -1.
function firstNonFinite(a) {
  for (let k = 0; k < a.length; k++) if (!Number.isFinite(a[k])) return k;
  return -1;
}

// The index of the first entry that is not an integer in [0, n), or -1.
function firstNotBelow(a, n) {
  for (let k = 0; k < a.length; k++) {
    const x = a[k];
    if (!(Number.isInteger(x) && x >= 0 && x < n)) return k;
  }
  return -1;
}

// The mesh table: each entry {vertices: [x0, y0, z0, x1, ...], triangles: [i0, j0, k0, ...]},
// flat. Plain loops, the message built only on failure: a fine mesh has 10^6 numbers and more.
function meshes(list) {
  array(list, 'meshes');
  list.forEach((m, i) => {
    const where = `meshes[${i}]`;
    object(m, where);
    const v = array(field(m, 'vertices', where), `${where}.vertices`);
    if (v.length % 3 !== 0)
      fail(`${where}.vertices has ${v.length} numbers, not a multiple of 3 ([x, y, z] per vertex)`);
    const bad = firstNonFinite(v);
    if (bad >= 0) number(v[bad], `${where}.vertices[${bad}]`);
    const t = array(field(m, 'triangles', where), `${where}.triangles`);
    if (t.length % 3 !== 0)
      fail(`${where}.triangles has ${t.length} numbers, not a multiple of 3 (3 vertex indices per triangle)`);
    const n = v.length / 3;
    const k = firstNotBelow(t, n);
    if (k >= 0) {
      index(t[k], `${where}.triangles[${k}]`);
      fail(`${where}.triangles[${k}] is ${t[k]}, ${where} has ${n} vertices`);
    }
  });
  return list;
}

// World poses of every robot shape, as in path.poses[k], init.poses and goal.poses.
function robotPoses(v, where, shapeCount) {
  array(v, where, shapeCount, `robot.shapes has ${shapeCount}`);
  v.forEach((p, i) => pose(p, `${where}[${i}]`));
  return v;
}

function configuration(c, where, shapeCount, controlCount) {
  object(c, where);
  numbers(field(c, 'controls', where), `${where}.controls`, controlCount,
    `init.controls has ${controlCount}`);
  robotPoses(field(c, 'poses', where), `${where}.poses`, shapeCount);
  vec3(field(c, 'wrist', where), `${where}.wrist`);
  return c;
}

function run(r) {
  object(r, 'run');
  for (const key of ['task', 'sampler', 'profile', 'status', 'self_collision'])
    string(field(r, key, 'run'), `run.${key}`);
  index(field(r, 'seed', 'run'), 'run.seed');
  boolean(field(r, 'solved', 'run'), 'run.solved');
  boolean(field(r, 'verified', 'run'), 'run.verified');
}

function path(p, shapeCount, controlCount) {
  object(p, 'path');
  positive(field(p, 'step', 'path'), 'path.step');
  const frames = field(p, 'frames', 'path');
  if (!Number.isInteger(frames) || frames < 1)
    fail(`path.frames must be an integer >= 1, got ${JSON.stringify(frames)}`);
  const perFrame = `path.frames is ${frames}`;
  numbers(field(p, 's', 'path'), 'path.s', frames, perFrame);
  array(field(p, 'segment', 'path'), 'path.segment', frames, perFrame)
    .forEach((k, i) => index(k, `path.segment[${i}]`));
  array(field(p, 'controls', 'path'), 'path.controls', frames, perFrame)
    .forEach((c, i) => numbers(c, `path.controls[${i}]`, controlCount, `init.controls has ${controlCount}`));
  array(field(p, 'poses', 'path'), 'path.poses', frames, perFrame)
    .forEach((f, i) => robotPoses(f, `path.poses[${i}]`, shapeCount));
  array(field(p, 'wrist', 'path'), 'path.wrist', frames, perFrame)
    .forEach((w, i) => vec3(w, `path.wrist[${i}]`));
  array(field(p, 'waypoints', 'path'), 'path.waypoints')
    .forEach((c, i) => numbers(c, `path.waypoints[${i}]`, controlCount, `init.controls has ${controlCount}`));
}

function roadmap(r) {
  if (r === null) return;
  object(r, 'roadmap');
  const nodes = array(field(r, 'wrist', 'roadmap'), 'roadmap.wrist');
  nodes.forEach((w, i) => vec3(w, `roadmap.wrist[${i}]`));
  array(field(r, 'edges', 'roadmap'), 'roadmap.edges').forEach((e, i) => {
    array(e, `roadmap.edges[${i}]`, 2, 'expected 2 node indices');
    e.forEach((k, j) => index(k, `roadmap.edges[${i}][${j}]`, nodes.length, 'roadmap.wrist'));
  });
  array(field(r, 'goal_component', 'roadmap'), 'roadmap.goal_component')
    .forEach((k, i) => index(k, `roadmap.goal_component[${i}]`, nodes.length, 'roadmap.wrist'));
}

function pcaBox(b) {
  if (b === null) return;
  object(b, 'pca_box');
  index(field(b, 'set_size', 'pca_box'), 'pca_box.set_size');
  vec3(field(b, 'centre', 'pca_box'), 'pca_box.centre');
  array(field(b, 'axes', 'pca_box'), 'pca_box.axes', 3, 'expected 3 axis vectors').forEach((a, i) => {
    vec3(a, `pca_box.axes[${i}]`);
    const norm = Math.hypot(...a);
    if (Math.abs(norm - 1) > 1e-3) fail(`pca_box.axes[${i}] has norm ${norm}, expected 1`);
  });
  vec3(field(b, 'half_widths', 'pca_box'), 'pca_box.half_widths')
    .forEach((h, i) => nonNegative(h, `pca_box.half_widths[${i}]`));
  if ('controls' in b) {
    const c = object(b.controls, 'pca_box.controls');
    numbers(field(c, 'centre', 'pca_box.controls'), 'pca_box.controls.centre');
    numbers(field(c, 'half_widths', 'pca_box.controls'), 'pca_box.controls.half_widths',
      c.centre.length, `pca_box.controls.centre has ${c.centre.length}`);
  }
}

// Checks an already parsed file; returns it unchanged or throws a ViewError.
export function validateView(v) {
  object(v, 'the file');
  const format = field(v, 'format', '');
  if (format !== FORMAT) {
    // pcaprm-view/1 inlined every mesh shape's triangles; its writer is gone.
    const older = format === 'pcaprm-view/1' ? ' (an older pcaprm\'s file: write it again with --viewer-out)' : '';
    fail(`format is ${JSON.stringify(format)}, expected ${JSON.stringify(FORMAT)}${older}`);
  }
  run(field(v, 'run', ''));
  const meshCount = meshes(field(v, 'meshes', '')).length;

  const robot = object(field(v, 'robot', ''), 'robot');
  const shapes = array(field(robot, 'shapes', 'robot'), 'robot.shapes');
  if (shapes.length === 0) fail('robot.shapes is empty');
  shapes.forEach((s, i) => {
    const where = `robot.shapes[${i}]`;
    shape(s, where, meshCount);
    index(field(s, 'link', where), `${where}.link`);
    string(field(s, 'group', where), `${where}.group`);
  });

  const scene = object(field(v, 'scene', ''), 'scene');
  array(field(scene, 'shapes', 'scene'), 'scene.shapes').forEach((s, i) => {
    const where = `scene.shapes[${i}]`;
    shape(s, where, meshCount);
    pose(field(s, 'pose', where), `${where}.pose`);
  });

  const n = shapes.length;
  const init = object(field(v, 'init', ''), 'init');
  const controlCount = numbers(field(init, 'controls', 'init'), 'init.controls').length;
  configuration(init, 'init', n, controlCount);
  configuration(field(v, 'goal', ''), 'goal', n, controlCount);
  path(field(v, 'path', ''), n, controlCount);
  roadmap(field(v, 'roadmap', ''));
  pcaBox(field(v, 'pca_box', ''));
  return v;
}

// Parses and validates the text of a view file.
export function parseView(text) {
  let v;
  try {
    v = JSON.parse(text);
  } catch (e) {
    fail(`invalid JSON: ${e.message}`);
  }
  return validateView(v);
}
