// How long the viewer takes to show a view file, in headless Chromium (software WebGL, as the
// browser test): per file, the median over --runs of
//   load:  window.pcaprmViewer.load(url) until it resolves (fetch, JSON.parse, validation, the
//          three.js objects, the default camera), then one frame rendered and read back;
//   built: the part until load() resolves (the rest is the first frame: shaders, shadows);
//   parse: JSON.parse of the same text alone (part of built); then, again one by one on the
//   page's modules: validate (view.js, without the parse), build (scene.js's three.js objects),
//   camera (the default camera's choice; before issue 28 viewAll); again: a second frame (the
//   first compiles the shaders).
// A fresh page per run (nothing cached: the server sends no-store).
//
//   node viewer/test/load-time.mjs --view build/viewer-data/panda-bookshelf-view.json [--runs 5]
//        [--root DIR]   (serve DIR instead of the repository: another checkout's viewer/)
import { existsSync, statSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { launchBrowser, parseArgs, repoRoot, startServer } from './harness.mjs';

const args = parseArgs(process.argv.slice(2), ['view', 'runs', 'root']);
const runs = Number(args.runs[0] ?? 5);
const root = path.resolve(args.root[0] ?? repoRoot);
const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};

const server = await startServer(root);
const browser = await launchBrowser();
try {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
  for (const file of args.view) {
    const f = existsSync(path.resolve(file)) ? path.resolve(file) : path.resolve(repoRoot, file);
    const url = `/__load__/${path.basename(f)}`;
    server.memory.set(url, await readFile(f, 'utf8'));
    const load = [];
    const parse = [];
    const built = [];
    const parts = { validate: [], build: [], camera: [], again: [] };
    let state = '';
    for (let r = 0; r < runs; r++) {
      const page = await context.newPage();
      await page.goto(`${server.origin}/viewer/`);
      await page.waitForFunction(() => window.pcaprmViewer && document.body.dataset.state === 'empty');
      const t = await page.evaluate(async (u) => {
        const v = window.pcaprmViewer;
        const t0 = performance.now();
        const s = await v.load(u);
        const t01 = performance.now();
        v.renderNow();
        const gl = v.renderer.getContext();
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4)); // waits for the frame
        const t1 = performance.now();
        v.renderNow();
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
        const again = performance.now() - t1; // a frame with the shaders compiled
        // The parts again, one by one (the page's own modules: the same instances).
        const text = await (await fetch(u)).text();
        const { parseView } = await import('./view.js');
        const { buildWorld } = await import('./scene.js');
        const p0 = performance.now();
        JSON.parse(text);
        const p1 = performance.now();
        const parsed = parseView(text);
        const p2 = performance.now();
        buildWorld(parsed).dispose();
        const p3 = performance.now();
        (v.viewDefault ?? v.viewAll)(); // before issue 28 the page opened with viewAll
        const p4 = performance.now();
        return { load: t1 - t0, built: t01 - t0, again, parse: p1 - p0, validate: p2 - p1 - (p1 - p0), build: p3 - p2, camera: p4 - p3, state: s };
      }, url);
      state = t.state;
      load.push(t.load);
      parse.push(t.parse);
      built.push(t.built);
      for (const k of Object.keys(parts)) parts[k].push(t[k]);
      await page.close();
    }
    const mb = (statSync(f).size / 1e6).toFixed(3);
    console.log(`${path.relative(process.cwd(), f)}: ${mb} MB, state ${state}, load ${median(load).toFixed(0)} ms ` +
      `(runs ${load.map((x) => x.toFixed(0)).join(' ')}; of which until built ${median(built).toFixed(0)} ms, ` +
      `JSON.parse ${median(parse).toFixed(0)} ms, ` +
      `${Object.entries(parts).map(([k, x]) => `${k} ${median(x).toFixed(0)} ms`).join(', ')})`);
  }
} finally {
  await browser.close();
  await server.close();
}
