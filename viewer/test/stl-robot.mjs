// A copy of the Panda whose collision meshes are binary STL triangle soup (three corners per
// triangle, nothing shared: what an STL file holds), for measuring the viewer's file size and
// load time on a robot with STL meshes (docs/viewer.md, "Size and load time").
//
//   node viewer/test/stl-robot.mjs --out /tmp/panda-stl [--subdivide 2]
//
// Writes OUT/panda.urdf (the shipped URDF, collision meshes renamed .obj -> .stl), OUT/panda.srdf,
// OUT/meshes/collision/*.stl and OUT/panda-bookshelf.json (data/examples/panda-bookshelf.json with
// its robot pointing there). --subdivide K splits every triangle into 4^K (midpoints), the same
// surface with more triangles, like a finer CAD export.
import { mkdirSync, readdirSync, readFileSync, writeFileSync, copyFileSync } from 'node:fs';
import path from 'node:path';
import { parseArgs, repoRoot } from './harness.mjs';

const args = parseArgs(process.argv.slice(2), ['out', 'subdivide']);
if (args.out.length !== 1) throw new Error('give --out DIR');
const out = path.resolve(args.out[0]);
const subdivide = Number(args.subdivide[0] ?? 0);
const panda = path.join(repoRoot, 'data/robots/panda');

// OBJ "v" and "f" lines (faces fanned), as triangles of three points each.
function objTriangles(text) {
  const v = [];
  const tris = [];
  for (const line of text.split('\n')) {
    const w = line.trim().split(/\s+/);
    if (w[0] === 'v') v.push(w.slice(1, 4).map(Number));
    else if (w[0] === 'f') {
      const idx = w.slice(1).map((s) => {
        const k = parseInt(s.split('/')[0], 10);
        return k < 0 ? v.length + k : k - 1;
      });
      for (let i = 1; i + 1 < idx.length; i++) tris.push([v[idx[0]], v[idx[i]], v[idx[i + 1]]]);
    }
  }
  return tris;
}

const mid = (a, b) => [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2];
function split(tris) {
  return tris.flatMap(([a, b, c]) => {
    const ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
    return [[a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca]];
  });
}

function binaryStl(tris) {
  const buf = Buffer.alloc(84 + 50 * tris.length);
  buf.write('pcaprm viewer test: STL soup', 0);
  buf.writeUInt32LE(tris.length, 80);
  tris.forEach(([a, b, c], t) => {
    const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    const w = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    const n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
    const len = Math.hypot(...n) || 1;
    const o = 84 + 50 * t;
    [...n.map((x) => x / len), ...a, ...b, ...c].forEach((x, i) => buf.writeFloatLE(x, o + 4 * i));
  });
  return buf;
}

mkdirSync(path.join(out, 'meshes/collision'), { recursive: true });
let total = 0;
for (const f of readdirSync(path.join(panda, 'meshes/collision')).filter((f) => f.endsWith('.obj'))) {
  let tris = objTriangles(readFileSync(path.join(panda, 'meshes/collision', f), 'utf8'));
  for (let k = 0; k < subdivide; k++) tris = split(tris);
  total += tris.length;
  writeFileSync(path.join(out, 'meshes/collision', f.replace(/\.obj$/, '.stl')), binaryStl(tris));
}
writeFileSync(path.join(out, 'panda.urdf'),
  readFileSync(path.join(panda, 'panda.urdf'), 'utf8').replace(/(meshes\/collision\/[^"]*)\.obj"/g, '$1.stl"'));
copyFileSync(path.join(panda, 'panda.srdf'), path.join(out, 'panda.srdf'));
const scene = JSON.parse(readFileSync(path.join(repoRoot, 'data/examples/panda-bookshelf.json'), 'utf8'));
scene.robot.urdf = 'panda.urdf';
scene.robot.srdf = 'panda.srdf';
writeFileSync(path.join(out, 'panda-bookshelf.json'), `${JSON.stringify(scene, null, 1)}\n`);
console.log(`${out}: ${total} STL triangles (subdivided ${subdivide} times)`);
