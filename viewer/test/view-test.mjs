// Unit test of view.js (the file's validation), in Node alone: no browser, no three.js. A small
// pcaprm-view/2 file made here, then variants of it, each refused with a message naming the field
// (or accepted). One line per check; exit code 1 if any fails.
//
//   node viewer/test/view-test.mjs
import { FORMAT, parseView, validateView, ViewError } from '../view.js';

let failed = 0;
let passed = 0;
function check(what, ok, detail = '') {
  if (ok) passed++;
  else failed++;
  console.log(`${ok ? 'ok' : 'not ok'} - ${what}${detail ? `: ${detail}` : ''}`);
}

const I = [0, 0, 0, 0, 0, 0, 1];
// Two robot shapes on one mesh table entry (the Panda's fingers), a mesh obstacle on it too, a
// box; two frames.
function small() {
  return {
    format: 'pcaprm-view/2',
    run: { task: 't', sampler: 'pca', profile: 'p', seed: 1, status: 'solved', solved: true, verified: true, self_collision: 'full' },
    units: { length: 'm', pose: '[x, y, z, qx, qy, qz, qw]', controls: 'rad' },
    meshes: [
      { vertices: [0, 0, 0, 0.1, 0, 0, 0, 0.1, 0, 0, 0, 0.1], triangles: [0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3] },
      { vertices: [], triangles: [] },
    ],
    robot: {
      model: 'm',
      shapes: [
        { name: 'left', shape: 'mesh', mesh: 0, link: 1, group: 'left' },
        { name: 'right', shape: 'mesh', mesh: 0, link: 2, group: 'right' },
        { name: 'box', shape: 'box', size: [0.1, 0.1, 0.1], link: 0, group: 'base' },
      ],
    },
    scene: { shapes: [{ name: 'bowl', shape: 'mesh', mesh: 0, pose: I }, { name: 'dust', shape: 'mesh', mesh: 1, pose: I }] },
    path: {
      step: 0.01, frames: 2, s: [0, 0.01], segment: [0, 0], controls: [[0], [0.01]],
      poses: [[I, I, I], [I, I, I]], wrist: [[0, 0, 0], [0, 0, 0]], waypoints: [[0], [0.01]],
    },
    init: { controls: [0], poses: [I, I, I], wrist: [0, 0, 0] },
    goal: { controls: [0.01], poses: [I, I, I], wrist: [0, 0, 0] },
    roadmap: null,
    pca_box: null,
  };
}

// edit(v) changes a fresh copy; the message must contain `needle` (null: accepted).
function variant(what, edit, needle) {
  const v = small();
  edit(v);
  let message = null;
  try {
    validateView(v);
  } catch (e) {
    if (!(e instanceof ViewError)) {
      check(what, false, `threw ${e.stack}`);
      return;
    }
    message = e.message;
  }
  if (needle === null) check(what, message === null, message ?? 'accepted');
  else check(what, message !== null && message.includes(needle), message ?? 'accepted, expected a refusal');
}

// A fine mesh (10^6 triangles on half a million vertices) is checked in less time than
// JSON.parse takes to read it (first, as in the page: before the refused variants below make the
// loops see other types): the loops build no message unless one fails (a message string per
// number, as the nested checks of the rest of the file build, would cost about as much again).
{
  const n = 500_000;
  const v = small();
  v.meshes[0] = { vertices: new Array(3 * n).fill(0.5), triangles: new Array(3 * 2 * n).fill(0).map((_, k) => k % n) };
  const text = JSON.stringify(v);
  let parse = Infinity;
  let validate = Infinity;
  let message = null;
  for (let run = 0; run < 3; run++) { // the fastest of three: a garbage collection lands anywhere
    const t0 = performance.now();
    const parsed = JSON.parse(text);
    const t1 = performance.now();
    try {
      validateView(parsed);
    } catch (e) {
      message = e.message;
    }
    const t2 = performance.now();
    parse = Math.min(parse, t1 - t0);
    validate = Math.min(validate, t2 - t1);
  }
  check('a mesh of 10^6 triangles is accepted', message === null, message ?? '');
  check('... and checked faster than JSON.parse reads it', validate < parse,
    `${validate.toFixed(0)} ms, JSON.parse ${parse.toFixed(0)} ms (${(text.length / 1e6).toFixed(1)} MB)`);
  check('parseView refuses broken JSON', (() => {
    try {
      parseView(text.slice(0, 100));
    } catch (e) {
      return e instanceof ViewError && e.message.startsWith('invalid JSON');
    }
    return false;
  })());
}

check('FORMAT is pcaprm-view/2', FORMAT === 'pcaprm-view/2', FORMAT);
variant('the small file is accepted (a shared entry, an empty entry)', () => {}, null);
variant('pcaprm-view/1 is refused, saying to write it again', (v) => { v.format = 'pcaprm-view/1'; },
  'format is "pcaprm-view/1", expected "pcaprm-view/2" (an older pcaprm\'s file: write it again with --viewer-out)');
variant('an inline mesh (pcaprm-view/1 style) is refused', (v) => {
  v.robot.shapes[0] = { name: 'left', shape: 'mesh', vertices: [[0, 0, 0]], triangles: [[0, 0, 0]], link: 1, group: 'left' };
}, 'robot.shapes[0].mesh is missing');
variant('no mesh table', (v) => { delete v.meshes; }, 'meshes is missing');
variant('a mesh table that is not an array', (v) => { v.meshes = {}; }, 'meshes must be an array, got object');
variant('an entry that is not an object', (v) => { v.meshes[1] = [1, 2, 3]; }, 'meshes[1] must be an object, got an array');
variant('an entry without triangles', (v) => { delete v.meshes[0].triangles; }, 'meshes[0].triangles is missing');
variant('vertices not in triples', (v) => { v.meshes[0].vertices.pop(); },
  'meshes[0].vertices has 11 numbers, not a multiple of 3');
variant('vertices nested (pcaprm-view/1 style)', (v) => { v.meshes[0].vertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]; },
  'meshes[0].vertices[0] must be a finite number, got [0,0,0]');
variant('a vertex coordinate that is not a number', (v) => { v.meshes[0].vertices[4] = 'x'; },
  'meshes[0].vertices[4] must be a finite number, got "x"');
variant('a vertex coordinate that is null', (v) => { v.meshes[0].vertices[5] = null; },
  'meshes[0].vertices[5] must be a finite number, got null');
variant('triangles not in triples', (v) => { v.meshes[0].triangles.push(0); },
  'meshes[0].triangles has 13 numbers, not a multiple of 3');
variant('a triangle index out of range', (v) => { v.meshes[0].triangles[7] = 4; },
  'meshes[0].triangles[7] is 4, meshes[0] has 4 vertices');
variant('a triangle index into an empty entry', (v) => { v.meshes[1].triangles = [0, 0, 0]; },
  'meshes[1].triangles[0] is 0, meshes[1] has 0 vertices');
variant('a negative triangle index', (v) => { v.meshes[0].triangles[2] = -1; },
  'meshes[0].triangles[2] must be an integer >= 0, got -1');
variant('a fractional triangle index', (v) => { v.meshes[0].triangles[2] = 1.5; },
  'meshes[0].triangles[2] must be an integer >= 0, got 1.5');
variant('a robot shape naming no entry', (v) => { v.robot.shapes[1].mesh = 2; }, 'robot.shapes[1].mesh is 2, meshes has 2');
variant('a scene shape naming no entry', (v) => { v.scene.shapes[0].mesh = 7; }, 'scene.shapes[0].mesh is 7, meshes has 2');
variant('a mesh index that is not an integer', (v) => { v.scene.shapes[0].mesh = '0'; },
  'scene.shapes[0].mesh must be an integer >= 0, got "0"');
variant('an empty mesh table when no shape is a mesh', (v) => {
  v.meshes = [];
  v.robot.shapes = v.robot.shapes.map((s) => ({ name: s.name, shape: 'sphere', radius: 0.05, link: s.link, group: s.group }));
  v.scene.shapes = [];
}, null);
variant('the rest of the file is still checked: a pose list of the wrong length', (v) => { v.path.poses[1].pop(); },
  'path.poses[1] has 2 entries, robot.shapes has 3');

console.log(`# ${passed} passed, ${failed} failed`);
process.exitCode = failed ? 1 : 0;
