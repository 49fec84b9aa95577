// Browser test of the viewer: loads real pcaprm-view/2 files in headless Chromium and checks the
// scene graph against the file, the default camera (the robot is seen), the slider, the error
// reporting of malformed files, and that a screenshot is not blank. One line per check; exit
// code 1 if any fails.
//
//   node viewer/test/browser-test.mjs --view build/viewer-data/t-object-view.json \
//                                     --screenshot build/viewer-t-object.png
//
// --view and --screenshot may be repeated (paired in order). Without --view: every
// build/viewer-data/<name>-view.json, screenshots to build/viewer-<name>.png. CHROMIUM overrides
// /usr/bin/chromium.
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { mkdir, writeFile } from 'node:fs/promises';
import path from 'node:path';
import { launchBrowser, openViewer, parseArgs, repoRoot, servedPath, silhouetteFractions, startServer } from './harness.mjs';

const VIEWPORT = { width: 1280, height: 800 };
// The default camera must show this much of the robot at the start (and of the goal ghost), as
// shares of the canvas. The camera before issue 28 showed 0.55 % of the robot at t-object (the
// arm behind the shelf's back board), 1.0 % at panda-table-pick.
const MIN_ROBOT_PIXELS = 0.02;
const MIN_GOAL_PIXELS = 0.01;

let passed = 0;
let failed = 0;
function report(ok, what, detail = '') {
  if (ok) passed++;
  else failed++;
  console.log(`${ok ? 'ok' : 'not ok'} - ${what}${detail ? `: ${detail}` : ''}`);
}

class CheckFailed extends Error {}
const expect = (condition, message) => {
  if (!condition) throw new CheckFailed(message);
};

// Runs one check; an exception is its failure, reported with the message.
async function check(what, body) {
  try {
    const detail = await body();
    report(true, what, detail ?? '');
    return true;
  } catch (e) {
    report(false, what, e instanceof CheckFailed ? e.message : (e.stack ?? String(e)));
    return false;
  }
}

function resolveInput(file) {
  for (const candidate of [path.resolve(file), path.resolve(repoRoot, file)])
    if (existsSync(candidate)) return candidate;
  throw new Error(`no such file: ${file}`);
}

// Counts of the scene graph by role, computed in the page from the scene itself.
const sceneCounts = (page) => page.evaluate(() => {
  const counts = { robot: 0, scene: 0, ghost: 0, roadmapNodes: 0 };
  window.pcaprmViewer.scene.traverse((o) => {
    const role = o.userData.role;
    if (o.isMesh && role in counts) counts[role]++;
    if (role === 'roadmap' && o.userData.kind === 'nodes')
      counts.roadmapNodes += o.isInstancedMesh ? o.count : o.geometry.getAttribute('position').count;
  });
  return counts;
});

// World pose of every robot mesh ([x, y, z, qx, qy, qz, qw], by userData.index).
const robotWorldPoses = (page) => page.evaluate(() => {
  const { scene, THREE } = window.pcaprmViewer;
  scene.updateMatrixWorld(true);
  const out = [];
  scene.traverse((o) => {
    if (!o.isMesh || o.userData.role !== 'robot') return;
    const p = o.getWorldPosition(new THREE.Vector3());
    const q = o.getWorldQuaternion(new THREE.Quaternion());
    out[o.userData.index] = [p.x, p.y, p.z, q.x, q.y, q.z, q.w];
  });
  return out;
});

const distance = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
// Quaternions q and -q are the same rotation.
const quaternionError = (a, b) => {
  const d = (s) => Math.max(...[3, 4, 5, 6].map((i) => Math.abs(a[i] - s * b[i])));
  return Math.min(d(1), d(-1));
};

// Pixel statistics of a PNG, decoded by the browser itself (no image library needed).
const pixelStats = (page, png) => page.evaluate(async (b64) => {
  const img = new Image();
  img.src = `data:image/png;base64,${b64}`;
  await img.decode();
  const c = document.createElement('canvas');
  c.width = img.width;
  c.height = img.height;
  const ctx = c.getContext('2d');
  ctx.drawImage(img, 0, 0);
  const data = ctx.getImageData(0, 0, c.width, c.height).data;
  const histogram = new Map();
  for (let i = 0; i < data.length; i += 4) {
    const key = ((data[i] >> 3) << 10) | ((data[i + 1] >> 3) << 5) | (data[i + 2] >> 3); // 5 bits each
    histogram.set(key, (histogram.get(key) ?? 0) + 1);
  }
  const pixels = data.length / 4;
  return { width: c.width, height: c.height, colours: histogram.size, dominant: Math.max(...histogram.values()) / pixels };
}, png.toString('base64'));

// The malformed variants of a real file: [name, text, what the message must contain].
function malformedFiles(text, view) {
  const copy = () => JSON.parse(text);
  const out = [];
  out.push(['broken JSON', text.slice(0, Math.floor(text.length / 2)), 'invalid JSON']);
  let v = copy();
  v.format = 'pcaprm-view/0';
  out.push(['wrong format', JSON.stringify(v), 'format is "pcaprm-view/0", expected "pcaprm-view/2"']);
  v = copy();
  v.format = 'pcaprm-view/1';
  out.push(['the older format', JSON.stringify(v), 'expected "pcaprm-view/2" (an older pcaprm\'s file: write it again with --viewer-out)']);
  // The mesh table: a shape naming no entry, a triangle naming no vertex, a vertex list that is
  // not [x, y, z] triples (on a tetrahedron added for the purpose: a file may have no mesh).
  const m = view.meshes.length;
  const tetra = () => ({ vertices: [0, 0, 0, 0.1, 0, 0, 0, 0.1, 0, 0, 0, 0.1], triangles: [0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3] });
  v = copy();
  v.robot.shapes[0] = { ...v.robot.shapes[0], shape: 'mesh', mesh: m };
  out.push(['a mesh index out of range', JSON.stringify(v), `robot.shapes[0].mesh is ${m}, meshes has ${m}`]);
  v = copy();
  v.meshes.push(tetra());
  v.meshes[m].triangles[7] = 4;
  out.push(['a triangle index out of range', JSON.stringify(v), `meshes[${m}].triangles[7] is 4, meshes[${m}] has 4 vertices`]);
  v = copy();
  v.meshes.push(tetra());
  v.meshes[m].vertices.pop();
  out.push(['mesh vertices not in triples', JSON.stringify(v), `meshes[${m}].vertices has 11 numbers, not a multiple of 3`]);
  v = copy();
  delete v.meshes;
  out.push(['no mesh table', JSON.stringify(v), 'meshes is missing']);
  v = copy();
  const k = Math.min(3, view.path.frames - 1);
  v.path.poses[k].pop();
  const n = view.robot.shapes.length;
  out.push(['poses of the wrong length', JSON.stringify(v), `path.poses[${k}] has ${n - 1} entries, robot.shapes has ${n}`]);
  v = copy();
  v.path.poses[k][2] = v.path.poses[k][2].slice(0, 6);
  out.push(['a pose of 6 numbers', JSON.stringify(v), `path.poses[${k}][2] has 6 entries`]);
  v = copy();
  v.path.frames += 1;
  out.push(['frame count mismatch', JSON.stringify(v), `path.s has ${view.path.frames} entries, path.frames is ${view.path.frames + 1}`]);
  v = copy();
  const list = view.scene.shapes.length ? 'scene' : 'robot'; // a scene may be empty
  v[list].shapes[0].shape = 'torus';
  out.push(['unknown shape', JSON.stringify(v), `${list}.shapes[0].shape is "torus"`]);
  v = copy();
  v.run.seed = 'one';
  out.push(['ill-typed field', JSON.stringify(v), 'run.seed must be an integer >= 0, got "one"']);
  v = copy();
  delete v.goal;
  out.push(['missing field', JSON.stringify(v), 'goal is missing']);
  return out;
}

// extended: also the checks that do not depend on the file's content beyond its shape (malformed
// variants, the other ways in, missing three.js, a mesh obstacle): run for the first file only,
// since each costs a page load.
async function testFile(browser, server, file, screenshot, extended) {
  const name = path.basename(file);
  const text = readFileSync(file, 'utf8');
  const view = JSON.parse(text);
  const served = servedPath(file) ?? `/__test__/${encodeURIComponent(name)}`;
  if (served.startsWith('/__test__/')) server.memory.set(served, text);
  const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1 });

  try {
    const page = await openViewer(context, server.origin, served);
    const loaded = await check(`${name}: loads (state "loaded", no error shown, no page or console errors)`, async () => {
      const state = await page.evaluate(() => document.body.dataset.state);
      const error = await page.locator('#error');
      const errorText = (await error.isVisible()) ? await error.textContent() : '';
      expect(state === 'loaded', `state is "${state}"${errorText ? `, error: ${errorText}` : ''}`);
      expect(!errorText, `error element shown: ${errorText}`);
      expect(page.problems.length === 0, page.problems.join('; '));
      const frames = await page.evaluate(() => window.pcaprmViewer.frameCount);
      expect(frames === view.path.frames, `frameCount ${frames}, file has ${view.path.frames}`);
      return `${frames} frames`;
    });
    if (!loaded) return;

    // Issue 28, item 8: the camera a file opens with frames the robot with nothing in front: the
    // robot at the start and the goal ghost cover enough of the canvas, counted in a render with
    // each in one flat colour (harness.mjs).
    await check(`${name}: the default camera shows the robot (>= ${100 * MIN_ROBOT_PIXELS} % of the canvas) and the goal (>= ${100 * MIN_GOAL_PIXELS} %)`, async () => {
      const s = await silhouetteFractions(page);
      const chosen = await page.evaluate(() => {
        const { candidates } = window.pcaprmViewer.defaultCandidates();
        const best = candidates.reduce((a, b) => (b.hidden < a.hidden ? b : a));
        return `${best.degrees} deg, rise ${best.rise}, ${best.hidden} sample points hidden`;
      });
      const pct = (x) => `${(100 * x).toFixed(2)} %`;
      expect(s.robot >= MIN_ROBOT_PIXELS, `the robot covers ${pct(s.robot)} of the canvas (camera: ${chosen})`);
      expect(s.goal >= MIN_GOAL_PIXELS, `the goal ghost covers ${pct(s.goal)} of the canvas (camera: ${chosen})`);
      return `robot ${pct(s.robot)}, goal ${pct(s.goal)} of ${s.width}x${s.height}; camera ${chosen}`;
    });

    // The camera files opened with before (now the "whole scene" button: the whole scene's
    // sphere, seen from where the fewest hand shapes are hidden) looks at the back of t-object's
    // shelf with the arm behind it: the count above must see that.
    if (view.run.task === 't-object') {
      await check(`${name}: the same count fails the camera before issue 28 ("whole scene")`, async () => {
        await page.evaluate(() => window.pcaprmViewer.viewAll());
        const s = await silhouetteFractions(page);
        await page.evaluate(() => window.pcaprmViewer.viewDefault());
        expect(s.robot < MIN_ROBOT_PIXELS, `the robot covers ${(100 * s.robot).toFixed(2)} % from "whole scene"`);
        return `robot ${(100 * s.robot).toFixed(2)} %, goal ${(100 * s.goal).toFixed(2)} % from "whole scene"`;
      });
    }

    await check(`${name}: one geometry per mesh table entry, shared by its shapes and ghosts`, async () => {
      const r = await page.evaluate(() => {
        const { world, view } = window.pcaprmViewer;
        const byEntry = new Map(); // entry -> the geometries drawing it
        const add = (m, s) => {
          if (s.shape !== 'mesh') return;
          if (!byEntry.has(s.mesh)) byEntry.set(s.mesh, new Set());
          byEntry.get(s.mesh).add(m.geometry);
        };
        world.robot.forEach((m, i) => add(m, view.robot.shapes[i]));
        world.ghost.forEach((m, i) => add(m, view.robot.shapes[i]));
        world.obstacles.forEach((m, i) => add(m, view.scene.shapes[i]));
        const geometries = new Set([...byEntry.values()].flatMap((g) => [...g]));
        const wrong = [...byEntry.entries()].filter(([k, g]) => {
          const [geometry] = [...g];
          return g.size !== 1 || geometry.index.count !== view.meshes[k].triangles.length ||
            geometry.getAttribute('position').count !== view.meshes[k].vertices.length / 3;
        }).map(([k]) => k);
        const shapes = [...view.robot.shapes, ...view.scene.shapes].filter((s) => s.shape === 'mesh').length;
        return { entries: byEntry.size, geometries: geometries.size, wrong, shapes };
      });
      expect(r.wrong.length === 0, `mesh table entries ${r.wrong.join(', ')}: not one geometry of the entry's vertices and triangles`);
      expect(r.geometries === r.entries, `${r.geometries} geometries for ${r.entries} mesh table entries`);
      return `${r.shapes} mesh shapes (and their ghosts), ${r.entries} entries, ${r.geometries} geometries`;
    });

    await check(`${name}: the legend lists the file's robot groups`, async () => {
      const groups = [...new Set(view.robot.shapes.map((s) => s.group))];
      const items = await page.locator('#legend li').allTextContents();
      expect(items.length === groups.length + 3, `${items.length} legend items, the file has ${groups.length} groups (+3 overlays)`);
      groups.forEach((g, i) => expect(items[i] === g, `legend item ${i} is "${items[i]}", expected "${g}"`));
      return groups.join(', ');
    });

    await check(`${name}: scene graph matches the file`, async () => {
      const c = await sceneCounts(page);
      const want = { robot: view.robot.shapes.length, scene: view.scene.shapes.length, ghost: view.robot.shapes.length };
      for (const [role, n] of Object.entries(want)) expect(c[role] === n, `${c[role]} ${role} meshes, the file has ${n} shapes`);
      if (view.roadmap) {
        expect(c.roadmapNodes === view.roadmap.wrist.length, `${c.roadmapNodes} roadmap points, roadmap.wrist has ${view.roadmap.wrist.length}`);
      } else {
        expect(c.roadmapNodes === 0, `${c.roadmapNodes} roadmap points without a roadmap`);
      }
      const pca = await page.evaluate(() => window.pcaprmViewer.count('pca-box'));
      expect((pca > 0) === (view.pca_box !== null), `${pca} pca-box meshes, pca_box is ${view.pca_box === null ? 'null' : 'set'}`);
      return `robot ${c.robot}, scene ${c.scene}, ghost ${c.ghost}, roadmap points ${c.roadmapNodes}, pca box ${pca > 0 ? 'yes' : 'no'}`;
    });

    await check(`${name}: the slider moves the robot to path.poses[last]`, async () => {
      const last = view.path.frames - 1;
      if (last === 0) return 'one frame only (not solved): nothing to move';
      const before = await robotWorldPoses(page);
      const first = view.path.poses[0];
      before.forEach((p, i) => expect(distance(p, first[i]) < 1e-6, `frame 0: ${view.robot.shapes[i].name} at ${p.slice(0, 3)}, file ${first[i].slice(0, 3)}`));
      const slider = page.locator('#slider');
      await slider.focus();
      await page.keyboard.press('End'); // a real key on the range input: its input event
      const frame = await page.evaluate(() => window.pcaprmViewer.frame);
      expect(frame === last, `frame ${frame} after End, expected ${last}`);
      const after = await robotWorldPoses(page);
      const want = view.path.poses[last];
      // The hand shape that moves most along the path.
      let hand = -1;
      view.robot.shapes.forEach((s, i) => {
        if (s.group !== 'arm' && (hand < 0 || distance(first[i], want[i]) > distance(first[hand], want[hand]))) hand = i;
      });
      expect(hand >= 0, 'no hand shape (group other than "arm") in robot.shapes');
      const moved = distance(before[hand], after[hand]);
      expect(moved > 0.01, `${view.robot.shapes[hand].name} moved ${moved.toFixed(4)} m, want > 0.01`);
      let worst = 0;
      after.forEach((p, i) => {
        const e = Math.max(distance(p, want[i]), quaternionError(p, want[i]));
        expect(e <= 1e-6, `${view.robot.shapes[i].name} at the last frame differs from path.poses[${last}][${i}] by ${e}`);
        worst = Math.max(worst, e);
      });
      return `${view.robot.shapes[hand].name} moved ${moved.toFixed(3)} m; all ${after.length} shapes within ${worst.toExponential(1)} of the file`;
    });

    if (view.path.frames > 2) {
      await check(`${name}: Play advances the frames, Pause stops them`, async () => {
        await page.locator('#slider').focus();
        await page.keyboard.press('Home');
        await page.locator('#play').click();
        await page.waitForFunction(() => window.pcaprmViewer.frame > 2, null, { timeout: 10000 });
        await page.locator('#play').click();
        const paused = await page.evaluate(() => window.pcaprmViewer.frame);
        await page.waitForTimeout(300);
        const later = await page.evaluate(() => window.pcaprmViewer.frame);
        expect(later === paused, `frame went on from ${paused} to ${later} after Pause`);
        const label = await page.locator('#play').textContent();
        expect(label === 'Play', `the button says "${label}" after Pause`);
        return `paused at frame ${paused}`;
      });
    }

    await check(`${name}: the toggles hide and show their objects`, async () => {
      const visible = (role) => page.evaluate((r) => {
        let any = false;
        window.pcaprmViewer.scene.traverse((o) => {
          if (o.userData.role === r) {
            let shown = true;
            for (let p = o; p; p = p.parent) shown &&= p.visible;
            any ||= shown;
          }
        });
        return any;
      }, role);
      const toggles = [['#show-ghost', 'ghost']];
      if (view.pca_box) toggles.push(['#show-pca-box', 'pca-box']);
      if (view.roadmap) toggles.push(['#show-roadmap-nodes', 'roadmap']);
      for (const [id, role] of toggles) {
        await page.locator(id).setChecked(true);
        expect(await visible(role), `${role} hidden with ${id} checked`);
        await page.locator(id).setChecked(false);
        expect(!(await visible(role)), `${role} still shown with ${id} unchecked`);
        await page.locator(id).setChecked(true);
      }
      return toggles.map(([id]) => id).join(', ');
    });

    await check(`${name}: screenshot at a mid-path frame is not blank`, async () => {
      const mid = Math.floor((view.path.frames - 1) / 2);
      await page.locator('#slider').fill(String(mid));
      const frame = await page.evaluate(() => window.pcaprmViewer.frame);
      expect(frame === mid, `frame ${frame} after filling the slider with ${mid}`);
      await page.evaluate(() => window.pcaprmViewer.renderNow());
      const canvas = await pixelStats(page, await page.locator('#canvas').screenshot());
      expect(canvas.colours >= 64, `the canvas has ${canvas.colours} colours`);
      expect(canvas.dominant < 0.9, `one colour covers ${(100 * canvas.dominant).toFixed(1)}% of the canvas`);
      let saved = '';
      if (screenshot) {
        await mkdir(path.dirname(path.resolve(screenshot)), { recursive: true });
        await writeFile(screenshot, await page.screenshot());
        saved = `, saved ${path.relative(process.cwd(), path.resolve(screenshot)) || screenshot}`;
      }
      expect(page.problems.length === 0, page.problems.join('; '));
      return `frame ${mid}, canvas ${canvas.width}x${canvas.height}, ${canvas.colours} colours, largest ${(100 * canvas.dominant).toFixed(1)}%${saved}`;
    });
    await page.close();

    if (!extended) return;

    // Malformed files, served from memory: the error element must name the problem.
    const cases = malformedFiles(text, view);
    cases.push(['missing file (404)', null, 'HTTP 404']);
    for (const [what, body, needle] of cases) {
      await check(`${name}: ${what} shows an error naming it`, async () => {
        const url = `/__test__/bad-${cases.findIndex((c) => c[0] === what)}.json`;
        if (body !== null) server.memory.set(url, body);
        const bad = await openViewer(context, server.origin, url);
        try {
          const state = await bad.evaluate(() => document.body.dataset.state);
          const error = bad.locator('#error');
          expect(state === 'error', `state is "${state}"`);
          expect(await error.isVisible(), 'the error element is not visible');
          const message = await error.textContent();
          expect(message.includes(needle), `message "${message}" does not contain "${needle}"`);
          const uncaught = bad.problems.filter((p) => p.startsWith('page error'));
          expect(uncaught.length === 0, uncaught.join('; '));
          return message.replace(/^Could not load \S+: /, '');
        } finally {
          server.memory.delete(url);
          await bad.close();
        }
      });
    }

    // Other ways in: a URL relative to the page, the file chooser, a dropped file; and the
    // warning banner of runs that are not solved or not verified.
    if (!served.startsWith('/__test__/')) {
      await check(`${name}: a ?path= relative to the page loads`, async () => {
        const relative = `..${served}`; // the page is /viewer/
        const page2 = await openViewer(context, server.origin, relative);
        try {
          const state = await page2.evaluate(() => document.body.dataset.state);
          expect(state === 'loaded', `state is "${state}" for ?path=${relative}`);
          return `?path=${relative}`;
        } finally {
          await page2.close();
        }
      });
    }

    const unsolved = JSON.parse(text);
    Object.assign(unsolved.run, { solved: false, verified: false, status: 'timeout' });
    unsolved.path = {
      step: view.path.step, frames: 1, s: [0], segment: [0], controls: [view.init.controls],
      poses: [view.init.poses], wrist: [view.init.wrist], waypoints: [view.init.controls],
    };
    const unverified = JSON.parse(text);
    unverified.run.verified = false;
    const blank = await openViewer(context, server.origin, null);
    try {
      await check(`${name}: no ?path= shows the empty state`, async () => {
        const state = await blank.evaluate(() => document.body.dataset.state);
        expect(state === 'empty', `state is "${state}"`);
        expect(await blank.locator('#empty').isVisible(), 'the empty hint is not visible');
      });
      await check(`${name}: an unsolved run chosen with the file input loads with a warning`, async () => {
        await blank.locator('#file-input').setInputFiles({
          name: 'unsolved.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(unsolved)),
        });
        await blank.waitForFunction(() => document.body.dataset.state !== 'loading');
        await blank.evaluate(() => window.pcaprmViewer.ready);
        const state = await blank.evaluate(() => document.body.dataset.state);
        expect(state === 'loaded', `state is "${state}": ${await blank.locator('#error').textContent()}`);
        const banner = blank.locator('#banner');
        expect(await banner.isVisible(), 'no warning banner');
        const message = await banner.textContent();
        expect(message.includes('Not solved'), `banner "${message}"`);
        const frames = await blank.evaluate(() => window.pcaprmViewer.frameCount);
        expect(frames === 1, `frameCount is ${frames}, want 1`);
        expect(await blank.locator('#play').isDisabled(), 'Play is enabled with one frame');
        return message;
      });
      await check(`${name}: a dropped unverified run loads with a warning`, async () => {
        await blank.evaluate((body) => {
          const dt = new DataTransfer();
          dt.items.add(new File([body], 'unverified.json', { type: 'application/json' }));
          document.getElementById('stage').dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
        }, JSON.stringify(unverified));
        await blank.waitForFunction(() => document.body.dataset.state !== 'loading');
        await blank.evaluate(() => window.pcaprmViewer.ready);
        const state = await blank.evaluate(() => document.body.dataset.state);
        expect(state === 'loaded', `state is "${state}": ${await blank.locator('#error').textContent()}`);
        const message = await blank.locator('#banner').textContent();
        expect(await blank.locator('#banner').isVisible() && message.includes('NOT verified'), `banner "${message}"`);
        const file = await blank.locator('#run-info').textContent();
        expect(file.includes('unverified.json'), `run info "${file}" does not name the file`);
        expect(blank.problems.length === 0, blank.problems.join('; '));
        return message;
      });
    } finally {
      await blank.close();
    }

    // Without (cd viewer && npm ci) the module graph cannot load: the page must say so.
    await check(`${name}: missing three.js shows an error naming npm ci`, async () => {
      const page2 = await context.newPage();
      try {
        await page2.route('**/node_modules/three/**', (route) => route.fulfill({ status: 404, body: 'not found' }));
        await page2.goto(`${server.origin}/viewer/?path=${encodeURIComponent(served)}`);
        await page2.waitForFunction(() => document.body.dataset.state === 'error');
        const message = await page2.locator('#error').textContent();
        expect(await page2.locator('#error').isVisible() && message.includes('npm ci'), `error "${message}"`);
        return message;
      } finally {
        await page2.close();
      }
    });

    // The outlines of mesh table entries (scene.js's creaseEdges): the edges THREE.EdgesGeometry
    // finds, on a tetrahedron (6, all creases), a flat square of two triangles (its 4 sides, not
    // the diagonal) and a welded cube (12, not the 6 face diagonals).
    await check(`${name}: mesh outlines are the crease and boundary edges`, async () => {
      const page2 = await openViewer(context, server.origin, served);
      try {
        const r = await page2.evaluate(async () => {
          const { creaseEdges } = await import('./scene.js');
          const { THREE } = window.pcaprmViewer;
          const geometry = (v, t) => {
            const g = new THREE.BufferGeometry();
            g.setAttribute('position', new THREE.Float32BufferAttribute(v, 3));
            g.setIndex(t);
            return g;
          };
          const cube = [];
          for (let k = 0; k < 8; k++) cube.push(k & 1, (k >> 1) & 1, (k >> 2) & 1);
          const shapes = {
            tetrahedron: geometry([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1], [0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3]),
            square: geometry([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0], [0, 1, 2, 0, 2, 3]),
            cube: geometry(cube, [0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4, 2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5]),
          };
          return Object.fromEntries(Object.entries(shapes).map(([k, g]) =>
            [k, [creaseEdges(g).getAttribute('position').count / 2, new THREE.EdgesGeometry(g, 25).getAttribute('position').count / 2]]));
        });
        for (const [k, want] of Object.entries({ tetrahedron: 6, square: 4, cube: 12 }))
          expect(r[k][0] === want && r[k][1] === want, `${k}: ${r[k][0]} edges, THREE.EdgesGeometry ${r[k][1]}, want ${want}`);
        return Object.entries(r).map(([k, [n]]) => `${k} ${n}`).join(', ');
      } finally {
        await page2.close();
      }
    });

    // "mesh" obstacles: two tetrahedra naming one new mesh table entry load as two more scene
    // meshes of one geometry; an empty entry (a mesh smaller than the writer's rounding) too.
    await check(`${name}: "mesh" obstacles sharing a mesh table entry load`, async () => {
      const v = JSON.parse(text);
      const k = v.meshes.length;
      v.meshes.push({ vertices: [0, 0, 0, 0.1, 0, 0, 0, 0.1, 0, 0, 0, 0.1], triangles: [0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3] });
      v.meshes.push({ vertices: [], triangles: [] });
      v.scene.shapes.push(
        { name: 'test-tetrahedron', shape: 'mesh', pose: [0, 0, 0.5, 0, 0, 0, 1], mesh: k },
        { name: 'test-tetrahedron-2', shape: 'mesh', pose: [0, 0.3, 0.5, 0, 0, 0, 1], mesh: k },
        { name: 'test-empty', shape: 'mesh', pose: [0, 0, 0, 0, 0, 0, 1], mesh: k + 1 });
      const url = '/__test__/mesh.json';
      server.memory.set(url, JSON.stringify(v));
      const page2 = await openViewer(context, server.origin, url);
      try {
        const state = await page2.evaluate(() => document.body.dataset.state);
        expect(state === 'loaded', `state is "${state}": ${await page2.locator('#error').textContent()}`);
        const c = await sceneCounts(page2);
        expect(c.scene === v.scene.shapes.length, `${c.scene} scene meshes, want ${v.scene.shapes.length}`);
        const shared = await page2.evaluate(() => {
          const o = window.pcaprmViewer.world.obstacles;
          return o[o.length - 3].geometry === o[o.length - 2].geometry && o[o.length - 3].geometry.index.count === 12;
        });
        expect(shared, 'the two tetrahedra do not share one geometry of 4 triangles');
        expect(page2.problems.length === 0, page2.problems.join('; '));
        return `${c.scene} scene meshes, the tetrahedra on one geometry`;
      } finally {
        server.memory.delete(url);
        await page2.close();
      }
    });
  } finally {
    await context.close();
  }
}

async function main() {
  const args = parseArgs(process.argv.slice(2), ['view', 'screenshot']);
  let views = args.view.map(resolveInput);
  let shots = args.screenshot;
  if (views.length === 0) {
    const dir = path.join(repoRoot, 'build/viewer-data');
    // *-view.json: the CTests also leave path files (*-path.json) there.
    views = existsSync(dir) ? readdirSync(dir).filter((f) => f.endsWith('-view.json')).sort().map((f) => path.join(dir, f)) : [];
    if (views.length === 0) throw new Error(`no --view given and no view files in ${dir}`);
    shots = views.map((f) => path.join(repoRoot, 'build', `viewer-${path.basename(f, '-view.json')}.png`));
  }
  if (shots.length > views.length) throw new Error('more --screenshot than --view arguments');

  const server = await startServer();
  const browser = await launchBrowser();
  try {
    const webgl = await (async () => {
      const page = await browser.newPage();
      const r = await page.evaluate(() => {
        const gl = document.createElement('canvas').getContext('webgl2');
        if (!gl) return null;
        const info = gl.getExtension('WEBGL_debug_renderer_info');
        return gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER);
      });
      await page.close();
      return r;
    })();
    console.log(`# ${browser.version()}, WebGL 2: ${webgl ?? 'none'}`);
    for (const [i, file] of views.entries()) await testFile(browser, server, file, shots[i], i === 0);
  } finally {
    await browser.close();
    await server.close();
  }
  console.log(`# ${passed} passed, ${failed} failed`);
  process.exitCode = failed ? 1 : 0;
}

main().catch((e) => {
  console.error(`browser test: ${e.stack ?? e}`);
  process.exitCode = 2;
});
