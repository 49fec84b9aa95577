// Framed screenshots of the viewer for the docs: robot part-way along the path, the goal ghost,
// the roadmap and V_S on, the camera on the hand near the goal.
//
//   node viewer/test/screenshot.mjs                 # docs/viewer-t-object.png, docs/viewer-yellow-can.png
//   node viewer/test/screenshot.mjs --view build/viewer-data/t-object-view.json --out shot.png \
//        [--frame 0.6|last|120] [--camera goal|hand|all|default|DEG:RISE] [--edges on] [--size 1280x800]
//
// --frame: a fraction of the path (0..1, with a point), "last", or a frame index. --camera
// default: the view a file opens with; DEG:RISE: the "goal" framing seen from that direction. Roadmap edges are off unless --edges on
// (at yellow-can they hide the hand).
import { existsSync } from 'node:fs';
import { mkdir, readFile, writeFile } from 'node:fs/promises';
import path from 'node:path';
import { launchBrowser, openViewer, parseArgs, repoRoot, servedPath, startServer } from './harness.mjs';

// [view file, picture, camera direction for "goal" (degrees about z from behind the robot,
// rise; see aroundReach in main.js), picked by eye: at t-object the automatic choice looks
// through the shelf's open back, where a board hides the arm].
const DEFAULTS = [
  ['build/viewer-data/t-object-view.json', 'docs/viewer-t-object.png', '-60:0.45'],
  ['build/viewer-data/yellow-can-view.json', 'docs/viewer-yellow-can.png', '-120:0.55'],
];

const args = parseArgs(process.argv.slice(2), ['view', 'out', 'frame', 'camera', 'edges', 'size']);
const inRepo = (f) => (existsSync(path.resolve(f)) ? path.resolve(f) : path.resolve(repoRoot, f));
const jobs = args.view.length
  ? args.view.map((v, i) => [inRepo(v), path.resolve(args.out[i] ?? `${path.basename(v, '.json')}.png`), args.camera[0] ?? 'goal'])
  : DEFAULTS.map(([v, o, c]) => [path.join(repoRoot, v), path.join(repoRoot, o), args.camera[0] ?? c]);
const [width, height] = (args.size[0] ?? '1280x800').split('x').map(Number);
const frameArg = args.frame[0] ?? '0.62';
const edges = args.edges[0] === 'on';

const server = await startServer();
const browser = await launchBrowser();
let failures = 0;
try {
  const context = await browser.newContext({ viewport: { width, height }, deviceScaleFactor: 1 });
  for (const [file, out, cameraArg] of jobs) {
    const served = servedPath(file) ?? '/__shot__/view.json';
    if (!servedPath(file)) server.memory.set(served, await readFile(file, 'utf8'));
    const page = await openViewer(context, server.origin, served);
    const state = await page.evaluate(() => document.body.dataset.state);
    if (state !== 'loaded') {
      console.error(`${file}: ${state}: ${await page.locator('#error').textContent()}`);
      failures++;
      continue;
    }
    for (const id of ['#show-ghost', '#show-wrist-path', '#show-roadmap-nodes', '#show-pca-box']) {
      const box = page.locator(id);
      if (await box.isEnabled()) await box.setChecked(true);
    }
    await page.locator('#show-roadmap-edges').setChecked(edges);
    const frame = await page.evaluate(([f, camera]) => {
      const v = window.pcaprmViewer;
      const last = v.frameCount - 1;
      const k = f === 'last' ? last : f.includes('.') ? Math.round(Number(f) * last) : Number(f);
      v.setFrame(k);
      if (camera === 'default') v.viewDefault();
      else if (camera === 'all') v.viewAll();
      else if (camera === 'hand') v.viewHand();
      else if (camera.includes(':')) {
        const [degrees, rise] = camera.split(':').map(Number);
        v.viewGoal({ degrees, rise });
      } else v.viewGoal();
      v.renderNow();
      return v.frame;
    }, [frameArg, cameraArg]);
    await mkdir(path.dirname(out), { recursive: true });
    await writeFile(out, await page.screenshot());
    if (page.problems.length) {
      console.error(`${file}: ${page.problems.join('; ')}`);
      failures++;
    }
    console.log(`${path.relative(repoRoot, out)}: frame ${frame}, camera ${cameraArg}, ${width}x${height}`);
    await page.close();
  }
} finally {
  await browser.close();
  await server.close();
}
process.exitCode = failures ? 1 : 0;
