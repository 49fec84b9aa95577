// three.js objects for a validated pcaprm-view/2 file (view.js). Everything is built in the
// file's world frame (z up, metres) under one root group at the identity, so a mesh's world
// pose is exactly the pose the file gives (the camera's up is z instead, see main.js).
// Every drawable gets userData.role ("robot" | "scene" | "ghost" | "roadmap" | "pca-box" |
// "wrist-path") and userData.name, which the browser test counts.
import * as THREE from 'three';
import { Line2 } from 'three/addons/lines/Line2.js';
import { LineGeometry } from 'three/addons/lines/LineGeometry.js';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';

// Robot shapes are coloured by their "group" (any robot: the TX90 + SAH's arm, palm, fingers; a
// URDF robot's link names), in the order the groups first appear in robot.shapes.
const GROUP_PALETTE = [0x8d939c, 0x3f6fb0, 0xd64541, 0x3fa34d, 0xe8912d, 0x8b5fc7, 0x2f8f8f,
  0xb5651d, 0x6b7fd7, 0x9c4f96, 0x7a9a3a, 0xc9a227];
export function groupColours(view) {
  const colours = new Map();
  for (const s of view.robot.shapes)
    if (!colours.has(s.group)) colours.set(s.group, GROUP_PALETTE[colours.size % GROUP_PALETTE.length]);
  return colours;
}
const OBSTACLE_COLOUR = 0xc4bcae;
const GHOST_COLOUR = 0x2bb3d9;
const GOAL_COMPONENT_COLOUR = 0xd6336c;
const OTHER_NODE_COLOUR = 0x6f86a8;
const WRIST_PATH_COLOUR = 0x1b2550;
const PCA_BOX_COLOUR = 0xf2b705;
// Meshes: both sides (a file's winding is not checked), flat faces (no normals in the file).
const MESH_MATERIAL = { side: THREE.DoubleSide, flatShading: true };

// One BufferGeometry per entry of the file's meshes, shared by every shape naming it (robot
// shape, its goal ghost, obstacles). Indexed, no normals of its own: mesh materials are
// flat-shaded (a collision mesh's faces, as an STL file's soup looked).
export function meshGeometries(view) {
  return view.meshes.map((m) => {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(m.vertices, 3));
    g.setIndex(m.triangles); // Uint16 or Uint32 as the vertex count needs
    g.computeBoundingSphere();
    return g;
  });
}

// The shape's geometry in its local frame; cylinders and capsules along local z (three.js
// builds them along y). A mesh's comes from `geometries` (meshGeometries), shared.
export function shapeGeometry(s, geometries) {
  let g;
  switch (s.shape) {
    case 'box':
      return new THREE.BoxGeometry(s.size[0], s.size[1], s.size[2]);
    case 'sphere':
      return new THREE.SphereGeometry(s.radius, 24, 16);
    case 'cylinder':
      g = new THREE.CylinderGeometry(s.radius, s.radius, s.height, 32);
      break;
    case 'capsule': // three's height is the middle section, as in the file
      g = new THREE.CapsuleGeometry(s.radius, s.height, 6, 24);
      break;
    case 'mesh':
      return geometries[s.mesh];
    default: // validateView rejects these; kept so a caller skipping it fails loudly
      throw new Error(`unknown shape ${JSON.stringify(s.shape)}`);
  }
  return g.rotateX(Math.PI / 2);
}

export function setPose(object, p) {
  object.position.set(p[0], p[1], p[2]);
  object.quaternion.set(p[3], p[4], p[5], p[6]);
}

// Puts every robot mesh at the poses of one frame (path.poses[k], goal.poses, ...).
export function applyPoses(meshes, poses) {
  meshes.forEach((m, i) => setPose(m, poses[i]));
}

function tag(object, role, name, extra = {}) {
  object.userData = { role, name, ...extra };
  return object;
}

// A group per toggle of the page; groups carry userData.layer, not a role.
function layer(name) {
  const g = new THREE.Group();
  g.name = name;
  g.userData.layer = name;
  return g;
}

const CREASE_DEGREES = 25; // an edge is drawn where its faces turn more than this

// The crease and boundary edges of an indexed mesh geometry (the file's meshes: welded, so an
// edge is a pair of vertex indices), as THREE.EdgesGeometry finds them but without hashing
// positions into strings: on a mesh of 10^5 triangles, a tenth of the time.
export function creaseEdges(geometry, degrees = CREASE_DEGREES) {
  const p = geometry.getAttribute('position').array;
  const index = geometry.index.array;
  const n = p.length / 3;
  const cos = Math.cos(THREE.MathUtils.degToRad(degrees));
  const normals = new Float64Array(index.length); // per triangle, unit (0 if degenerate)
  for (let t = 0; t < index.length; t += 3) {
    const a = 3 * index[t], b = 3 * index[t + 1], c = 3 * index[t + 2];
    const ux = p[b] - p[a], uy = p[b + 1] - p[a + 1], uz = p[b + 2] - p[a + 2];
    const vx = p[c] - p[a], vy = p[c + 1] - p[a + 1], vz = p[c + 2] - p[a + 2];
    const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    const len = Math.hypot(nx, ny, nz);
    if (len > 0) {
      normals[t] = nx / len;
      normals[t + 1] = ny / len;
      normals[t + 2] = nz / len;
    }
  }
  const open = new Map(); // edge (lower index * n + higher) -> the first triangle that has it
  const out = [];
  const emit = (i, j) => out.push(p[3 * i], p[3 * i + 1], p[3 * i + 2], p[3 * j], p[3 * j + 1], p[3 * j + 2]);
  for (let t = 0; t < index.length; t += 3) {
    if (normals[t] === 0 && normals[t + 1] === 0 && normals[t + 2] === 0) continue; // no area
    for (let e = 0; e < 3; e++) {
      const i = index[t + e], j = index[t + ((e + 1) % 3)];
      const key = i < j ? i * n + j : j * n + i;
      const other = open.get(key);
      if (other === undefined) {
        open.set(key, t);
        continue;
      }
      open.delete(key); // a third triangle on this edge starts it again
      const dot = normals[t] * normals[other] + normals[t + 1] * normals[other + 1] + normals[t + 2] * normals[other + 2];
      if (dot <= cos) emit(i, j);
    }
  }
  for (const key of open.keys()) emit(Math.floor(key / n), key % n); // boundary edges
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(out, 3));
  return g;
}

// Dark edges make flat-lit boxes readable; a child, so it follows the mesh's pose. One edge
// geometry per geometry (a shared mesh's too) and one material per colour.
function outline(mesh, colour, world) {
  let edges = world.edges.get(mesh.geometry);
  if (!edges) {
    edges = world.meshGeometries.includes(mesh.geometry) ? creaseEdges(mesh.geometry)
      : new THREE.EdgesGeometry(mesh.geometry, CREASE_DEGREES);
    world.edges.set(mesh.geometry, edges);
  }
  let material = world.outlineMaterials.get(colour);
  if (!material) {
    const c = new THREE.Color(colour).multiplyScalar(0.55);
    world.outlineMaterials.set(colour, (material = new THREE.LineBasicMaterial({ color: c, transparent: true, opacity: 0.6 })));
  }
  const lines = new THREE.LineSegments(edges, material);
  mesh.add(tag(lines, mesh.userData.role, `${mesh.userData.name} outline`, { kind: 'outline' }));
}

function solid(colour, extra = {}) {
  return new THREE.MeshStandardMaterial({ color: colour, roughness: 0.65, metalness: 0.05, ...extra });
}

function buildRobot(view, world) {
  const materials = new Map();
  const colours = groupColours(view);
  view.robot.shapes.forEach((s, i) => {
    const colour = colours.get(s.group);
    const key = `${colour} ${s.shape === 'mesh'}`;
    if (!materials.has(key)) materials.set(key, solid(colour, s.shape === 'mesh' ? MESH_MATERIAL : {}));
    const geometry = shapeGeometry(s, world.meshGeometries);
    const mesh = new THREE.Mesh(geometry, materials.get(key));
    tag(mesh, 'robot', s.name, { index: i, group: s.group, link: s.link });
    mesh.castShadow = mesh.receiveShadow = true;
    outline(mesh, colour, world);
    world.layers.robot.add(mesh);
    world.robot.push(mesh);

    // The goal ghost shares the geometry: one translucent colour, no depth writes so the
    // robot behind it stays visible.
    const ghost = new THREE.Mesh(geometry, s.shape === 'mesh' ? world.ghostMeshMaterial : world.ghostMaterial);
    tag(ghost, 'ghost', s.name, { index: i, group: s.group, link: s.link });
    ghost.renderOrder = 2;
    world.layers.ghost.add(ghost);
    world.ghost.push(ghost);
  });
  applyPoses(world.robot, view.path.poses[0]);
  applyPoses(world.ghost, view.goal.poses);
}

function buildObstacles(view, world) {
  const material = solid(OBSTACLE_COLOUR, { roughness: 0.85 });
  const meshMaterial = solid(OBSTACLE_COLOUR, { roughness: 0.85, ...MESH_MATERIAL });
  view.scene.shapes.forEach((s, i) => {
    const mesh = new THREE.Mesh(shapeGeometry(s, world.meshGeometries), s.shape === 'mesh' ? meshMaterial : material);
    tag(mesh, 'scene', s.name, { index: i });
    setPose(mesh, s.pose);
    mesh.castShadow = mesh.receiveShadow = true;
    outline(mesh, OBSTACLE_COLOUR, world);
    world.layers.scene.add(mesh);
    world.obstacles.push(mesh);
  });
}

// A thick polyline (Line2: WebGL lines are 1 px wide); the page keeps its resolution current.
function fatLine(points, colour, width, world) {
  const geometry = new LineGeometry();
  geometry.setPositions(points.flat());
  const material = new LineMaterial({ color: colour, linewidth: width });
  world.lineMaterials.push(material);
  return new Line2(geometry, material);
}

function buildWristPath(view, world) {
  const w = view.path.wrist;
  // LineGeometry needs two points at least: a one-frame path is drawn as its start marker.
  if (w.length >= 2) {
    world.layers.wristPath.add(tag(fatLine(w, WRIST_PATH_COLOUR, 4, world), 'wrist-path', 'wrist path'));
  }
  const marker = new THREE.SphereGeometry(0.012, 16, 12);
  for (const [name, p, colour] of [
    ['wrist at start', view.init.wrist, WRIST_PATH_COLOUR],
    ['wrist at goal', view.goal.wrist, GHOST_COLOUR],
  ]) {
    const m = new THREE.Mesh(marker, solid(colour));
    m.position.set(p[0], p[1], p[2]);
    world.layers.wristPath.add(tag(m, 'wrist-path', name));
  }
}

function buildRoadmap(view, world) {
  const r = view.roadmap;
  if (!r) return;
  const inGoal = new Set(r.goal_component);
  const node = new THREE.SphereGeometry(0.006, 12, 8);
  const nodes = (indices, name, material) => {
    if (indices.length === 0) return;
    const m = new THREE.InstancedMesh(node, material, indices.length);
    const t = new THREE.Matrix4();
    indices.forEach((k, i) => {
      const p = r.wrist[k];
      m.setMatrixAt(i, t.makeTranslation(p[0], p[1], p[2]));
    });
    m.computeBoundingSphere();
    world.layers.roadmapNodes.add(tag(m, 'roadmap', name, { kind: 'nodes', nodes: indices }));
  };
  const all = r.wrist.map((_, k) => k);
  nodes(all.filter((k) => inGoal.has(k)), 'goal component', solid(GOAL_COMPONENT_COLOUR));
  nodes(all.filter((k) => !inGoal.has(k)), 'other components',
    solid(OTHER_NODE_COLOUR, { transparent: true, opacity: 0.55 }));

  const edges = (list, name, colour, opacity) => {
    if (list.length === 0) return;
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(
      list.flatMap(([u, v]) => [...r.wrist[u], ...r.wrist[v]]), 3));
    const line = new THREE.LineSegments(g, new THREE.LineBasicMaterial({
      color: colour, transparent: true, opacity, depthWrite: false,
    }));
    world.layers.roadmapEdges.add(tag(line, 'roadmap', name, { kind: 'edges' }));
  };
  // Edges never join two components, so one end tells.
  edges(r.edges.filter(([u]) => inGoal.has(u)), 'goal component edges', GOAL_COMPONENT_COLOUR, 0.7);
  edges(r.edges.filter(([u]) => !inGoal.has(u)), 'other edges', OTHER_NODE_COLOUR, 0.35);
}

function buildPcaBox(view, world) {
  const b = view.pca_box;
  if (!b) return;
  // A zero half-width (a degenerate V_S) would make a flat box; keep it visible.
  const size = b.half_widths.map((h) => Math.max(2 * h, 1e-4));
  const box = new THREE.BoxGeometry(...size);
  const [a0, a1, a2] = b.axes.map((a) => new THREE.Vector3(...a));
  const rotation = new THREE.Matrix4().makeBasis(a0, a1, a2);
  const group = new THREE.Group();
  group.position.set(...b.centre);
  group.quaternion.setFromRotationMatrix(rotation);
  const fill = new THREE.Mesh(box, new THREE.MeshBasicMaterial({
    color: PCA_BOX_COLOUR, transparent: true, opacity: 0.12, depthWrite: false, side: THREE.DoubleSide,
  }));
  fill.renderOrder = 3;
  const name = `V_S on the wrist (|S| = ${b.set_size})`;
  const frame = new THREE.LineSegments(new THREE.EdgesGeometry(box),
    new THREE.LineBasicMaterial({ color: PCA_BOX_COLOUR }));
  group.add(tag(fill, 'pca-box', name), tag(frame, 'pca-box', `${name} edges`));
  world.layers.pcaBox.add(group);
}

// Builds everything; returns the root and handles the page needs.
export function buildWorld(view) {
  const world = {
    root: new THREE.Group(),
    layers: {
      robot: layer('robot'),
      scene: layer('scene'),
      ghost: layer('ghost'),
      wristPath: layer('wrist path'),
      roadmapNodes: layer('roadmap nodes'),
      roadmapEdges: layer('roadmap edges'),
      pcaBox: layer('pca box'),
    },
    robot: [],
    ghost: [],
    obstacles: [],
    lineMaterials: [],
    meshGeometries: meshGeometries(view),
    edges: new Map(),
    outlineMaterials: new Map(),
  };
  const ghost = { color: GHOST_COLOUR, transparent: true, opacity: 0.25, depthWrite: false, roughness: 0.5 };
  world.ghostMaterial = new THREE.MeshStandardMaterial(ghost);
  world.ghostMeshMaterial = new THREE.MeshStandardMaterial({ ...ghost, flatShading: true });
  world.root.name = 'pcaprm view';
  buildRobot(view, world);
  buildObstacles(view, world);
  buildWristPath(view, world);
  buildRoadmap(view, world);
  buildPcaBox(view, world);
  for (const g of Object.values(world.layers)) world.root.add(g);
  world.root.updateMatrixWorld(true);
  world.dispose = () => {
    disposeTree(world.root);
    for (const g of world.meshGeometries) g.dispose(); // a table entry no shape names, too
  };
  return world;
}

export function disposeTree(root) {
  const seen = new Set();
  root.traverse((o) => {
    for (const r of [o.geometry, ...[o.material].flat()]) {
      if (r && !seen.has(r)) {
        seen.add(r);
        r.dispose();
      }
    }
  });
  root.removeFromParent();
}

// The world-space box around a set of objects (for framing the camera).
export function boundsOf(objects) {
  const box = new THREE.Box3();
  for (const o of objects) box.expandByObject(o);
  return box;
}
