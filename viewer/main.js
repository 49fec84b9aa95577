// The page: loads a pcaprm-view/2 file (?path=URL, a dropped file or the file chooser),
// validates it (view.js), builds it (scene.js) and plays the path. Renders on demand only
// (camera moves, frame changes, toggles), so an idle page costs nothing.
// window.pcaprmViewer is the handle the browser test (test/browser-test.mjs) drives.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { parseView, ViewError } from './view.js';
import { applyPoses, boundsOf, buildWorld, groupColours } from './scene.js';

const $ = (id) => document.getElementById(id);
const canvas = $('canvas');
const stage = $('stage');
const slider = $('slider');
const playButton = $('play');
const readout = $('readout');
const errorBox = $('error');
const banner = $('banner');
const tooltip = $('tooltip');

const PLAY_FPS = 30; // frames are `step` control units apart: a constant speed in control space

// ---- three.js set-up ------------------------------------------------------------------------
// preserveDrawingBuffer: the canvas can be read back (saved, or checked by the test) any time.
const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
renderer.shadowMap.enabled = true;
renderer.shadowMap.type = THREE.PCFShadowMap;

const scene = new THREE.Scene();
scene.background = new THREE.Color(0xe9edf1);

// The file's world is z up; three.js objects stay in it and the camera is told so.
const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 100);
camera.up.set(0, 0, 1);
camera.position.set(2, -2, 2);
const controls = new OrbitControls(camera, canvas);
controls.addEventListener('change', requestRender);

const hemisphere = new THREE.HemisphereLight(0xffffff, 0x8f8676, 1.7);
hemisphere.position.set(0, 0, 1); // its "sky" direction: +z, not three's default +y
scene.add(hemisphere);
const sun = new THREE.DirectionalLight(0xffffff, 2.0);
sun.castShadow = true;
sun.shadow.mapSize.set(2048, 2048);
sun.shadow.bias = -0.0004;
sun.shadow.normalBias = 0.01;
scene.add(sun, sun.target);

// ---- state ----------------------------------------------------------------------------------
let view = null; // the validated file
let world = null; // scene.js objects
let frame = 0;
let playing = false;
let loadCount = 0; // a newer load wins over a slower older one
let readyPromise = Promise.resolve('empty');

const layerToggles = {
  ghost: $('show-ghost'),
  wristPath: $('show-wrist-path'),
  roadmapNodes: $('show-roadmap-nodes'),
  roadmapEdges: $('show-roadmap-edges'),
  pcaBox: $('show-pca-box'),
  scene: $('show-scene'),
};

// ---- rendering ------------------------------------------------------------------------------
let renderPending = false;
function requestRender() {
  if (renderPending) return;
  renderPending = true;
  requestAnimationFrame(() => {
    renderPending = false;
    renderNow();
  });
}

function renderNow() {
  renderer.render(scene, camera);
}

function resize() {
  const w = Math.max(1, stage.clientWidth);
  const h = Math.max(1, stage.clientHeight);
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
  for (const m of world?.lineMaterials ?? []) m.resolution.set(w, h);
  requestRender();
}
new ResizeObserver(resize).observe(stage);

// ---- camera framing -------------------------------------------------------------------------
// Candidate directions (from the target to the camera) around the robot's reach, the
// horizontal robot base -> goal wrist, in order of preference: from the sides first, where the
// arm does not stand between the camera and the hand, behind or in front of the robot last.
function candidateDirections() {
  return [-90, 90, -120, 120, -60, 60, -150, 150, -30, 30, 180, 0].map((deg) => aroundReach(deg, 0.55));
}

// The direction `degrees` about z from "behind the robot" (goal wrist -> robot base), rising
// `rise` per unit of horizontal distance. The base: robot shape 0 where it is now, or at pose
// `at` ([x, y, z, ...]).
function aroundReach(degrees, rise, at) {
  const base = at ? new THREE.Vector3(at[0], at[1], at[2]) : world.robot[0].getWorldPosition(new THREE.Vector3());
  const back = base.sub(new THREE.Vector3(...view.goal.wrist)).setZ(0);
  if (back.lengthSq() < 1e-8) back.set(0, -1, 0);
  return back.normalize().applyAxisAngle(new THREE.Vector3(0, 0, 1), THREE.MathUtils.degToRad(degrees))
    .setZ(rise).normalize();
}

// The first candidate from which about as few shapes of the goal hand as from the best one are
// hidden by obstacles or by the arm at the goal (10 % of the hand's shapes more at most).
function clearestDirection(centre, distance) {
  const hand = handOf(world.ghost);
  const blockers = [...world.obstacles, ...world.ghost.filter((m) => m.userData.group === 'arm')];
  const ray = new THREE.Raycaster();
  const hidden = candidateDirections().map((d) => {
    const eye = centre.clone().addScaledVector(d, distance);
    let n = 0;
    for (const m of hand) {
      const along = m.getWorldPosition(new THREE.Vector3()).sub(eye);
      ray.far = along.length() - 1e-3;
      ray.set(eye, along.normalize());
      if (ray.intersectObjects(blockers, false).length > 0) n++;
    }
    return [d, n];
  });
  const fewest = Math.min(...hidden.map(([, n]) => n));
  return hidden.find(([, n]) => n <= fewest + 0.1 * hand.length)[0];
}

function distanceToFit(radius) {
  const vfov = THREE.MathUtils.degToRad(camera.fov);
  const hfov = 2 * Math.atan(Math.tan(vfov / 2) * camera.aspect);
  return radius / Math.sin(Math.min(vfov, hfov) / 2);
}

function frameSphere(centre, radius, direction = clearestDirection(centre, distanceToFit(radius))) {
  placeCamera(centre, direction, distanceToFit(radius));
}

function handOf(meshes) {
  const hand = meshes.filter((m) => m.userData.group !== 'arm');
  return hand.length ? hand : meshes;
}

function viewAll() {
  if (!world) return;
  const box = boundsOf([world.layers.robot, world.layers.ghost, world.layers.scene]);
  const sphere = box.getBoundingSphere(new THREE.Sphere());
  frameSphere(sphere.center, sphere.radius * 0.75); // a bounding sphere is generous
}

// Close on the hand at the goal.
function viewHand() {
  if (!world) return;
  const sphere = boundsOf(handOf(world.ghost)).getBoundingSphere(new THREE.Sphere());
  frameSphere(sphere.center, Math.max(3 * sphere.radius, 0.25));
}

// Between the two: the hand at the goal, with the arm reaching for it in view. `direction`
// ({degrees, rise}, see aroundReach) overrides the automatic choice.
function viewGoal(direction) {
  if (!world) return;
  const centre = boundsOf(handOf(world.ghost)).getCenter(new THREE.Vector3());
  const base = world.robot[0].getWorldPosition(new THREE.Vector3());
  const reach = centre.distanceTo(base);
  frameSphere(centre.clone().lerp(base, 0.4), 0.75 * reach + 0.1,
    direction ? aroundReach(direction.degrees, direction.rise) : undefined);
}

// The default camera (the view a file opens with): the robot at the start and at the goal, the
// tip's trail and the goal, framed from the candidate direction from which obstacles hide the
// fewest of their sample points (ties: the earlier candidate). Everything from the file's poses,
// not the robot's current frame, so it is the same whenever it is asked for.
const DEFAULT_RISES = [0.55, 1.0, 0.3, 1.8]; // elevation: rise per unit of horizontal distance
const DEFAULT_AZIMUTHS = [-90, 90, -60, 60, -120, 120, -30, 30, -150, 150, 180, 0]; // see aroundReach

// World-space box and centre of robot shape i's geometry at pose p ([x, y, z, qx, qy, qz, qw]).
function shapeBoxAt(i, p) {
  const g = world.robot[i].geometry;
  if (!g.boundingBox) g.computeBoundingBox();
  const m = new THREE.Matrix4().compose(new THREE.Vector3(p[0], p[1], p[2]),
    new THREE.Quaternion(p[3], p[4], p[5], p[6]), new THREE.Vector3(1, 1, 1));
  return g.boundingBox.clone().applyMatrix4(m);
}

// The box to frame and the points whose line of sight counts: every robot shape's centre at the
// start and at the goal, at most 12 points of the tip's trail, the goal's tip.
function defaultSubject() {
  const box = new THREE.Box3();
  const points = [];
  for (const poses of [view.path.poses[0], view.goal.poses]) {
    poses.forEach((p, i) => {
      const b = shapeBoxAt(i, p);
      if (b.isEmpty()) return; // an empty mesh table entry: nothing to see
      box.union(b);
      points.push(b.getCenter(new THREE.Vector3()));
    });
  }
  const trail = view.path.wrist;
  for (const w of trail) box.expandByPoint(new THREE.Vector3(...w));
  const samples = Math.min(12, trail.length);
  for (let k = 0; k < samples; k++) {
    const w = trail[Math.round((k * (trail.length - 1)) / Math.max(1, samples - 1))];
    points.push(new THREE.Vector3(...w));
  }
  points.push(new THREE.Vector3(...view.goal.wrist));
  box.expandByPoint(points[points.length - 1]);
  return { box, points };
}

// The distance along `direction` (target -> camera, unit) from the box's centre at which every
// corner of the box is inside the view, with a 10 % margin.
function distanceToFitBox(box, centre, direction) {
  const back = direction.clone().normalize();
  const right = new THREE.Vector3().crossVectors(camera.up, back).normalize();
  const up = new THREE.Vector3().crossVectors(back, right);
  const tanV = Math.tan(THREE.MathUtils.degToRad(camera.fov) / 2) * 0.9;
  const tanH = tanV * camera.aspect;
  let d = 0;
  for (let c = 0; c < 8; c++) {
    const q = new THREE.Vector3(c & 1 ? box.max.x : box.min.x, c & 2 ? box.max.y : box.min.y,
      c & 4 ? box.max.z : box.min.z).sub(centre);
    const z = q.dot(back);
    d = Math.max(d, z + Math.abs(q.dot(right)) / tanH, z + Math.abs(q.dot(up)) / tanV);
  }
  return Math.max(d, 0.05);
}

// For each candidate: [direction, distance, hidden points]; in candidate order.
function defaultCandidates() {
  const { box, points } = defaultSubject();
  const centre = box.getCenter(new THREE.Vector3());
  const ray = new THREE.Raycaster();
  const out = [];
  for (const rise of DEFAULT_RISES) {
    for (const degrees of DEFAULT_AZIMUTHS) {
      const direction = aroundReach(degrees, rise, view.path.poses[0][0]);
      const distance = distanceToFitBox(box, centre, direction);
      const eye = centre.clone().addScaledVector(direction, distance);
      let hidden = 0;
      for (const p of points) {
        const along = p.clone().sub(eye);
        ray.far = along.length() - 1e-3;
        ray.set(eye, along.normalize());
        if (ray.intersectObjects(world.obstacles, false).length > 0) hidden++;
      }
      out.push({ direction, distance, hidden, degrees, rise });
    }
  }
  return { centre, points: points.length, candidates: out };
}

function viewDefault() {
  if (!world) return null;
  const { centre, points, candidates } = defaultCandidates();
  const best = candidates.reduce((a, b) => (b.hidden < a.hidden ? b : a));
  placeCamera(centre, best.direction, best.distance);
  return { degrees: best.degrees, rise: best.rise, hidden: best.hidden, points };
}

function placeCamera(centre, direction, distance) {
  camera.position.copy(centre).addScaledVector(direction, distance);
  camera.near = Math.max(1e-3, distance / 200);
  camera.far = distance * 20;
  camera.updateProjectionMatrix();
  controls.target.copy(centre);
  controls.update();
  requestRender();
}

// The sun's shadow camera has to cover the scene.
function placeSun() {
  const sphere = boundsOf([world.layers.robot, world.layers.scene]).getBoundingSphere(new THREE.Sphere());
  const r = sphere.radius;
  sun.target.position.copy(sphere.center);
  sun.position.copy(sphere.center).add(new THREE.Vector3(0.6, -0.4, 1).normalize().multiplyScalar(2 * r));
  Object.assign(sun.shadow.camera, { left: -r, right: r, top: r, bottom: -r, near: 0.1 * r, far: 4 * r });
  sun.shadow.camera.updateProjectionMatrix();
}

// ---- frames and playback --------------------------------------------------------------------
function setFrame(i) {
  if (!view) return;
  const n = view.path.frames;
  frame = Math.min(n - 1, Math.max(0, Math.round(Number(i) || 0)));
  applyPoses(world.robot, view.path.poses[frame]);
  world.root.updateMatrixWorld(true);
  slider.value = String(frame);
  const s = view.path.s[frame];
  const total = view.path.s[n - 1];
  readout.value = `frame ${frame} / ${n - 1} · s = ${s.toFixed(4)} of ${total.toFixed(4)}` +
    ` · segment ${view.path.segment[frame]}`;
  requestRender();
}

let lastTick = 0;
let carried = 0; // fractional frames left from the last tick
function tick(time) {
  if (!playing) return;
  if (lastTick) carried += ((time - lastTick) / 1000) * PLAY_FPS;
  lastTick = time;
  const steps = Math.floor(carried);
  carried -= steps;
  if (steps > 0) {
    const last = view.path.frames - 1;
    setFrame(Math.min(last, frame + steps));
    if (frame === last) return setPlaying(false);
  }
  requestAnimationFrame(tick);
}

function setPlaying(on) {
  playing = Boolean(on && view && view.path.frames > 1);
  playButton.textContent = playing ? 'Pause' : 'Play';
  if (!playing) return;
  if (frame === view.path.frames - 1) setFrame(0); // play again from the start
  lastTick = 0;
  carried = 0;
  requestAnimationFrame(tick);
}

// ---- page state -----------------------------------------------------------------------------
function setState(state) {
  document.body.dataset.state = state;
  $('empty').hidden = state !== 'empty';
}

function clearWorld() {
  setPlaying(false);
  if (world) world.dispose();
  world = null;
  view = null;
  frame = 0;
  slider.max = '0';
  slider.value = '0';
  slider.disabled = playButton.disabled = true;
  readout.value = '–';
  $('run-info').replaceChildren();
  banner.hidden = true;
  requestRender();
}

function showError(source, e) {
  clearWorld();
  const what = e instanceof ViewError ? e.message : `internal error: ${e?.message ?? e}`;
  errorBox.textContent = `Could not load ${source}: ${what}`;
  errorBox.hidden = false;
  if (!(e instanceof ViewError)) console.error(e); // a bug of the viewer, not of the file
  setState('error');
}

function showRunInfo(v, source) {
  const r = v.run;
  const items = [
    ['task', r.task], ['sampler', r.sampler], ['profile', r.profile], ['seed', r.seed],
    ['status', r.status, r.solved ? 'good' : 'bad'],
    ['verified', r.verified ? 'yes' : 'no', r.verified ? 'good' : 'bad'],
    ['self-collision', r.self_collision], ['frames', v.path.frames], ['file', source],
  ];
  $('run-info').replaceChildren(...items.map(([k, value, cls]) => {
    const div = document.createElement('div');
    const dt = document.createElement('dt');
    const dd = document.createElement('dd');
    dt.textContent = k;
    dd.textContent = String(value);
    if (cls) dd.className = cls;
    div.append(dt, dd);
    return div;
  }));
  const warnings = [];
  if (!r.solved) warnings.push(`Not solved (status: ${r.status}): the path shown is the start configuration alone.`);
  else if (!r.verified) warnings.push('Solved but NOT verified: the strict re-check found a collision on this path.');
  banner.textContent = warnings.join(' ');
  banner.hidden = warnings.length === 0;
}

function show(v, source) {
  clearWorld();
  view = v;
  world = buildWorld(v);
  showLegend(v);
  scene.add(world.root);
  for (const [key, box] of Object.entries(layerToggles)) {
    const group = world.layers[key];
    const available = group.children.length > 0;
    box.disabled = !available;
    box.parentElement.classList.toggle('unavailable', !available);
    box.parentElement.title = available ? '' : 'not in this file';
    group.visible = box.checked;
  }
  showRunInfo(v, source);
  slider.max = String(v.path.frames - 1);
  slider.disabled = false;
  playButton.disabled = v.path.frames < 2;
  errorBox.hidden = true;
  resize();
  placeSun();
  setFrame(0);
  viewDefault();
}

// Loads a URL (relative to the page, or absolute) or a File; resolves to the resulting state.
async function load(source) {
  const token = ++loadCount;
  const label = typeof source === 'string' ? source : source.name;
  setState('loading');
  errorBox.hidden = true;
  try {
    let text;
    if (typeof source === 'string') {
      const url = new URL(source, location.href);
      let response;
      try {
        response = await fetch(url);
      } catch (e) {
        throw new ViewError(`could not fetch ${url}: ${e.message}`);
      }
      if (!response.ok) throw new ViewError(`could not fetch ${url}: HTTP ${response.status} ${response.statusText}`);
      text = await response.text();
    } else {
      text = await source.text();
    }
    if (token !== loadCount) return document.body.dataset.state;
    show(parseView(text), label);
    setState('loaded');
  } catch (e) {
    if (token !== loadCount) return document.body.dataset.state;
    showError(label, e);
  }
  return document.body.dataset.state;
}

function startLoad(source) {
  readyPromise = load(source);
  return readyPromise;
}

// ---- controls -------------------------------------------------------------------------------
slider.addEventListener('input', () => {
  setPlaying(false);
  setFrame(slider.value);
});
playButton.addEventListener('click', () => setPlaying(!playing));
$('view-default').addEventListener('click', viewDefault);
$('view-all').addEventListener('click', viewAll);
$('view-hand').addEventListener('click', viewHand);
$('view-goal').addEventListener('click', () => viewGoal()); // not the event as a direction
for (const [key, box] of Object.entries(layerToggles)) {
  box.addEventListener('change', () => {
    if (world) world.layers[key].visible = box.checked;
    requestRender();
  });
}
window.addEventListener('keydown', (e) => {
  if (e.key === ' ' && (e.target === document.body || e.target === slider)) {
    e.preventDefault();
    setPlaying(!playing);
  }
});

$('file-input').addEventListener('change', (e) => {
  const file = e.target.files[0];
  if (file) startLoad(file);
  e.target.value = ''; // choosing the same file again reloads it
});

const dropHint = $('drop-hint');
window.addEventListener('dragover', (e) => {
  e.preventDefault();
  dropHint.hidden = false;
});
window.addEventListener('dragleave', (e) => {
  if (!e.relatedTarget) dropHint.hidden = true; // left the window
});
window.addEventListener('drop', (e) => {
  e.preventDefault();
  dropHint.hidden = true;
  const file = e.dataTransfer?.files[0];
  if (file) startLoad(file);
});

// Names of robot shapes and obstacles under the pointer.
const raycaster = new THREE.Raycaster();
const pointer = new THREE.Vector2();
canvas.addEventListener('pointermove', (e) => {
  if (!world || e.buttons) {
    tooltip.hidden = true;
    return;
  }
  const rect = canvas.getBoundingClientRect();
  pointer.set(((e.clientX - rect.left) / rect.width) * 2 - 1, -((e.clientY - rect.top) / rect.height) * 2 + 1);
  raycaster.setFromCamera(pointer, camera);
  const targets = [...world.robot, ...(world.layers.scene.visible ? world.obstacles : [])];
  const hit = raycaster.intersectObjects(targets, false)[0];
  if (!hit) {
    tooltip.hidden = true;
    return;
  }
  const u = hit.object.userData;
  tooltip.textContent = u.role === 'robot' ? `robot: ${u.name} (${u.group}, link ${u.link})` : `obstacle: ${u.name}`;
  tooltip.style.left = `${e.clientX - stage.getBoundingClientRect().left + 14}px`;
  tooltip.style.top = `${e.clientY - stage.getBoundingClientRect().top + 10}px`;
  tooltip.hidden = false;
});
canvas.addEventListener('pointerleave', () => {
  tooltip.hidden = true;
});

// ---- legend ---------------------------------------------------------------------------------
// The file's robot groups (TX90 + SAH: arm, palm, fingers; a URDF robot: its links), then the
// overlays.
function showLegend(view) {
  const legend = [
    ...(view ? [...groupColours(view).entries()] : []),
    ['goal ghost', 0x2bb3d9], ['roadmap: goal component', 0xd6336c], ['V_S on the wrist', 0xf2b705],
  ];
  $('legend').replaceChildren(...legend.map(([name, colour]) => {
    const li = document.createElement('li');
    const swatch = document.createElement('span');
    swatch.className = 'swatch';
    swatch.style.background = `#${colour.toString(16).padStart(6, '0')}`;
    li.append(swatch, name);
    return li;
  }));
}
showLegend(null);

// ---- test handle ----------------------------------------------------------------------------
window.pcaprmViewer = {
  get ready() { return readyPromise; }, // resolves to "loaded", "error" or "empty"
  get state() { return document.body.dataset.state; },
  get frameCount() { return view ? view.path.frames : 0; },
  get frame() { return frame; },
  get view() { return view; },
  get world() { return world; },
  scene,
  camera,
  controls,
  renderer,
  THREE,
  setFrame,
  play: () => setPlaying(true),
  pause: () => setPlaying(false),
  load: startLoad,
  viewDefault,
  defaultCandidates: () => (world ? defaultCandidates() : null),
  viewAll,
  viewHand,
  viewGoal,
  frameSphere: (centre, radius, direction) =>
    frameSphere(new THREE.Vector3(...centre), radius, direction && new THREE.Vector3(...direction).normalize()),
  renderNow,
  // Meshes in the scene graph with userData.role === role.
  count(role) {
    let n = 0;
    scene.traverse((o) => { if (o.isMesh && o.userData.role === role) n++; });
    return n;
  },
};

const initial = new URLSearchParams(location.search).get('path');
if (initial) startLoad(initial);
else setState('empty');
